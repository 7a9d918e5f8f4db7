//! WebAssembly bindings: thin wrappers over the core, nothing else.
//!
//! This is the only module that uses `wasm-bindgen`. Every input from JS is decoded
//! with serde and validated by the core; errors become JS `Error`s whose message names
//! the field and the rule, and no input can panic (a panic would kill the instance).
//! Angles are radians, lengths metres, times seconds, as in the core.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::aircraft::{AircraftParams, AircraftState, Maneuver};
use crate::api;
use crate::dogfight::{Dogfight, DogfightState};
use crate::game::Player;
use crate::rng::Rng;
use crate::rules::{Rules, Status};
use crate::runner::{K_GAME_PAPER, streams};
use crate::search::{Clock, SearchConfig};
use crate::tactics::Tactic;

/// Installs the panic hook (when the `console_error_panic_hook` feature is on) once,
/// when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

fn js_err(e: impl core::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_err)
}

/// The JSON text of a JS value (`undefined` is `null`), for the core's decoders, which
/// refuse unknown fields and name the path of a bad one (serde-wasm-bindgen would
/// silently ignore unknown keys). NaN and infinities become `null` and are refused.
fn json_of(field: &str, v: &JsValue) -> Result<String, JsError> {
    if v.is_undefined() {
        return Ok("null".into());
    }
    js_sys::JSON::stringify(v)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| JsError::new(&format!("{field}: not representable as JSON")))
}

fn from_js<T: serde::de::DeserializeOwned>(field: &str, v: JsValue) -> Result<T, JsError> {
    api::decode(field, &json_of(field, &v)?).map_err(js_err)
}

fn seed_of(field: &str, x: f64) -> Result<u64, JsError> {
    api::whole_number(field, x).map_err(js_err)
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Wall time from `Date.now()` (available in browsers, workers and Node).
struct JsClock;

impl Clock for JsClock {
    fn now_ms(&self) -> f64 {
        js_sys::Date::now()
    }
}

#[derive(Serialize)]
struct SolutionDto {
    value: f64,
    row: Vec<f64>,
    col: Vec<f64>,
}

/// Solves a zero-sum matrix game given as the row player's payoff rows
/// (`number[][]`, 1 to 9 rows of equal length 1 to 9, finite entries).
/// Returns `{ value, row, col }`: the game's value and both maxmin mixed strategies.
#[wasm_bindgen(js_name = solveMatrixGame)]
pub fn solve_matrix_game(matrix: JsValue) -> Result<JsValue, JsError> {
    let rows: Vec<Vec<f64>> = from_js("matrix", matrix)?;
    let sol = crate::solver::solve_rows(&rows).map_err(js_err)?;
    to_js(&SolutionDto {
        value: sol.value,
        row: sol.row.as_slice().to_vec(),
        col: sol.col.as_slice().to_vec(),
    })
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct StateDto {
    time: f64,
    maneuvers: u32,
    outcome: &'static str,
    aircraft: [AircraftState; 2],
    relative: [crate::geometry::Relative; 2],
}

/// One engagement between two aircraft that JS steps maneuver by maneuver.
#[wasm_bindgen]
pub struct Engagement {
    game: Dogfight,
    initial: DogfightState,
    state: DogfightState,
    k_game: u32,
    maneuvers: u32,
    seed: u64,
    rngs: [Rng; 2],
    substeps: Vec<[AircraftState; 2]>,
}

#[wasm_bindgen]
impl Engagement {
    /// A new engagement. `config` (all optional): `aircraft1`, `aircraft2`
    /// (`{ speed, rollRate, bankMax, dt, substeps }`), `rules` (`{ winSet, check,
    /// shaping }`), `start1`, `start2` (`{ x, y, heading, bank }`; both or neither: drawn
    /// from `seed` when absent), `seed`, `initialConditions` (`{ halfWidth, bank }`),
    /// `kGame`.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Engagement, JsError> {
        let api::EngagementSetup {
            game,
            initial,
            k_game,
            seed,
        } = api::engagement(&json_of("config", &config)?).map_err(js_err)?;
        Ok(Engagement {
            rngs: [
                Rng::stream(seed, streams::PLAYER1),
                Rng::stream(seed, streams::PLAYER2),
            ],
            substeps: vec![initial.aircraft],
            game,
            initial,
            state: initial,
            k_game,
            maneuvers: 0,
            seed,
        })
    }

    /// The current state: `{ time, maneuvers, outcome, aircraft: [{ x, y, v, heading,
    /// bank }, ...], relative: [{ bearing, angleOff, range }, ...] }`.
    pub fn state(&self) -> Result<JsValue, JsError> {
        to_js(&StateDto {
            time: self.state.time,
            maneuvers: self.maneuvers,
            outcome: self.outcome_code(),
            aircraft: self.state.aircraft,
            relative: [
                self.game.relative(&self.state, Player::One),
                self.game.relative(&self.state, Player::Two),
            ],
        })
    }

    /// `"ongoing"`, `"win1"`, `"win2"` or `"draw"` (no win within `kGame` maneuvers).
    pub fn outcome(&self) -> String {
        self.outcome_code().to_string()
    }
}

impl Engagement {
    fn outcome_code(&self) -> &'static str {
        match self.state.status {
            Status::Won(Player::One) => "win1",
            Status::Won(Player::Two) => "win2",
            Status::Ongoing if self.maneuvers >= self.k_game => "draw",
            Status::Ongoing => "ongoing",
        }
    }
}

#[wasm_bindgen]
impl Engagement {
    /// Flies one maneuver of both aircraft (`"left" | "hold" | "right"`, chosen
    /// simultaneously) and returns the outcome. A finished engagement does not move.
    pub fn step(&mut self, a1: &str, a2: &str) -> Result<String, JsError> {
        let m1: Maneuver = a1
            .parse()
            .map_err(|e: crate::Error| js_err(e.within("a1")))?;
        let m2: Maneuver = a2
            .parse()
            .map_err(|e: crate::Error| js_err(e.within("a2")))?;
        self.substeps.clear();
        if self.outcome_code() == "ongoing" {
            self.state = self
                .game
                .step_recording(&self.state, [m1, m2], &mut self.substeps);
            self.maneuvers += 1;
        }
        Ok(self.outcome_code().to_string())
    }

    /// Both aircraft's substep positions flown by the last `step` (after `reset`: the
    /// initial state), 7 numbers per substep: `t, x1, y1, heading1, x2, y2, heading2`.
    pub fn snapshot(&self) -> js_sys::Float64Array {
        let dt = self.game.params(Player::One).dt;
        let n = self.substeps.len() as u32;
        let first_tick = self.state.tick + 1 - n.min(self.state.tick + 1);
        let mut out = Vec::with_capacity(self.substeps.len() * 7);
        for (k, s) in self.substeps.iter().enumerate() {
            out.push(f64::from(first_tick + k as u32) * dt);
            for a in s {
                out.extend_from_slice(&[a.x, a.y, a.heading]);
            }
        }
        js_sys::Float64Array::from(&out[..])
    }

    /// Back to the initial state (and the tactics' random streams to their start).
    pub fn reset(&mut self) {
        self.state = self.initial;
        self.maneuvers = 0;
        self.rngs = [
            Rng::stream(self.seed, streams::PLAYER1),
            Rng::stream(self.seed, streams::PLAYER2),
        ];
        self.substeps = vec![self.initial.aircraft];
    }

    /// The maneuver `tactic` chooses for `player` (1 or 2) in the current state:
    /// `{ action, report }` (`report` is the search report of search tactics, else
    /// null). `tactic` is a name (`"mg"`, `"smcts-m"`, `"smcts-m:policy=rm,iterations=500"`)
    /// or an object `{ kind: "smcts-m", iterations: 500, policy: "rm", ... }` whose keys are
    /// the tactic options. Time budgets (`timeMs`) read `Date.now()`.
    pub fn decide(&mut self, player: f64, tactic: JsValue) -> Result<JsValue, JsError> {
        if player.fract() != 0.0 {
            return Err(JsError::new(&format!(
                "player = {player} is not allowed: must be 1 or 2"
            )));
        }
        let p = Player::from_number(player as i64).map_err(js_err)?;
        let t = tactic_of(tactic)?;
        let mut pilot = t.pilot(Box::new(JsClock)).map_err(js_err)?;
        let m = pilot.decide(&self.game, &self.state, p, &mut self.rngs[p.index()]);
        #[derive(Serialize)]
        struct Decision<'a> {
            action: &'static str,
            report: Option<&'a crate::search::SearchReport>,
        }
        to_js(&Decision {
            action: m.name(),
            report: pilot.last_report(),
        })
    }
}

/// A tactic from a JS name or `{ kind, ...options }` object.
fn tactic_of(v: JsValue) -> Result<Tactic, JsError> {
    api::tactic(&json_of("tactic", &v)?).map_err(js_err)
}

/// The paper's presets: `{ aircraft, slowRoll, rules, smctsM, kGame }`.
#[wasm_bindgen(js_name = paperPresets)]
pub fn paper_presets() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Presets {
        aircraft: AircraftParams,
        slow_roll: AircraftParams,
        rules: Rules,
        smcts_m: SearchConfig,
        k_game: u32,
    }
    to_js(&Presets {
        aircraft: AircraftParams::PAPER,
        slow_roll: AircraftParams::PAPER_SLOW_ROLL,
        rules: Rules::PAPER,
        smcts_m: SearchConfig::PAPER_M,
        k_game: K_GAME_PAPER,
    })
}

/// Runs the SMCTS engine on a one-shot matrix game (teaching demo): `options` is
/// `{ policy?: "ucb1" | "thompson" | "ucb1-tuned" | "exp3" | "rm", iterations?,
/// final?, seed? }`; returns `{ row, col, exploitability, value, nashRow, nashCol,
/// iterations }`.
#[wasm_bindgen(js_name = matrixSearch)]
pub fn matrix_search(matrix: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let (rows, config, seed) =
        api::matrix_search(&json_of("matrix", &matrix)?, &json_of("options", &options)?)
            .map_err(js_err)?;
    let r = crate::search::matrix::matrix_search(&rows, &config, seed).map_err(js_err)?;
    to_js(&r)
}

/// An SMCTS search from an engagement's current state, run in chunks (anytime use in
/// a worker: `run(n)`, post progress, check for a stop request, repeat).
#[wasm_bindgen]
pub struct Search {
    inner: crate::search::Search<Dogfight>,
    player: Player,
    rng: Rng,
}

#[wasm_bindgen]
impl Search {
    /// A search for `player` (1 or 2) from `engagement`'s current state with an SMCTS
    /// `tactic` (name or `{ kind, ...options }`, as in `Engagement.decide`), seeded by
    /// `seed` (different seeds in different workers, then `merge` the reports).
    #[wasm_bindgen(constructor)]
    pub fn new(
        engagement: &Engagement,
        player: f64,
        tactic: JsValue,
        seed: f64,
    ) -> Result<Search, JsError> {
        if player.fract() != 0.0 {
            return Err(JsError::new(&format!(
                "player = {player} is not allowed: must be 1 or 2"
            )));
        }
        let player = Player::from_number(player as i64).map_err(js_err)?;
        let Tactic::Smcts(config) = tactic_of(tactic)? else {
            return Err(JsError::new(
                "tactic: a Search needs an SMCTS tactic (smcts, smcts-g, smcts-m)",
            ));
        };
        let seed = seed_of("seed", seed)?;
        let inner =
            crate::search::Search::new(engagement.game.clone(), engagement.state, config, seed)
                .map_err(js_err)?;
        Ok(Search {
            inner,
            player,
            rng: Rng::stream(seed, 99),
        })
    }

    /// Runs at most `iterations` more iterations within the budget (time budgets read
    /// `Date.now()`); returns `{ iterations, nodes, elapsedMs, done }`.
    pub fn run(&mut self, iterations: f64) -> Result<JsValue, JsError> {
        let n = seed_of("iterations", iterations)?;
        to_js(&self.inner.run(n, &JsClock))
    }

    /// The final move now (`"left" | "hold" | "right"`), under the tactic's final-move
    /// rule, ties broken at random.
    pub fn best(&mut self) -> String {
        let stats = self.inner.root_stats();
        let a = crate::search::choose(&stats, self.player, self.inner.config(), &mut self.rng);
        Maneuver::from_index(a)
            .unwrap_or(Maneuver::Hold)
            .name()
            .to_string()
    }

    /// The search report (marginals, root value matrix, Nash strategy, principal line).
    pub fn report(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.report())
    }

    /// This search's report merged with `other` (a report of a search of the same
    /// position, e.g. from another worker): statistics add, views are recomputed.
    pub fn merge(&self, other: JsValue) -> Result<JsValue, JsError> {
        let other: crate::search::SearchReport = from_js("other", other)?;
        let mut mine = self.inner.report();
        mine.merge(&other, self.inner.config()).map_err(js_err)?;
        to_js(&mine)
    }
}

fn study_of(v: JsValue) -> Result<crate::study::StudyConfig, JsError> {
    api::study(&json_of("study", &v)?).map_err(js_err)
}

/// Plays games `[from, to)` of a study (a worker's slice) and returns their results.
/// `study`: `{ case?: "I" | "II" | "III" | "IV", p1?, p2?, aircraft1?, aircraft2?,
/// check?, initialConditions?, kGame?, games, seed? }`. Results do not depend on how a
/// study is sliced: game seeds derive from (seed, game index).
#[wasm_bindgen(js_name = runGames)]
pub fn run_games(study: JsValue, from: u32, to: u32) -> Result<JsValue, JsError> {
    let cfg = study_of(study)?;
    if from > to || to > cfg.games {
        return Err(JsError::new(&format!(
            "from/to: need 0 <= from <= to <= games ({}), got [{from}, {to})",
            cfg.games
        )));
    }
    let game = cfg.validate().map_err(js_err)?;
    let results: Result<Vec<_>, _> = (from..to)
        .map(|g| crate::study::play_game_with_clock(&cfg, &game, g, &|| Box::new(JsClock)))
        .collect();
    to_js(&results.map_err(js_err)?)
}

/// Counts, shares with Wilson 95% intervals and mean times to win of game results (the
/// concatenated outputs of `runGames`).
#[wasm_bindgen]
pub fn summarize(results: JsValue) -> Result<JsValue, JsError> {
    let r: Vec<crate::study::GameResult> = from_js("results", results)?;
    to_js(&crate::study::summarize(&r))
}
