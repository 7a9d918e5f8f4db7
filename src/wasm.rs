//! WebAssembly bindings: thin wrappers over the core, nothing else.
//!
//! This is the only module that uses `wasm-bindgen`. Every input from JS is decoded
//! with serde and validated by the core; errors become JS `Error`s whose message names
//! the field and the rule, and no input can panic (a panic would kill the instance).
//! Angles are radians, lengths metres, times seconds, as in the core.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use crate::aircraft::{AircraftParams, AircraftState, Maneuver};
use crate::dogfight::{Dogfight, DogfightState};
use crate::game::Player;
use crate::rng::Rng;
use crate::rules::{Rules, Status};
use crate::runner::{InitialConditions, K_GAME_PAPER, streams};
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

/// Decodes a JS value through its JSON text, so that unknown fields are refused and
/// every error names the path of the offending field (`config.rules.check: unknown
/// variant ...`). NaN and infinities become `null` in JSON and so are refused too.
fn from_js<T: for<'de> Deserialize<'de>>(field: &str, v: JsValue) -> Result<T, JsError> {
    let text = js_sys::JSON::stringify(&v)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| JsError::new(&format!("{field}: not representable as JSON")))?;
    let de = &mut serde_json::Deserializer::from_str(&text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        if path == "." {
            JsError::new(&format!("{field}: {}", e.inner()))
        } else {
            JsError::new(&format!("{field}.{path}: {}", e.inner()))
        }
    })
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
    let rows: Vec<Vec<f64>> = from_js("matrix (expected number[][])", matrix)?;
    let sol = crate::solver::solve_rows(&rows).map_err(js_err)?;
    to_js(&SolutionDto {
        value: sol.value,
        row: sol.row.as_slice().to_vec(),
        col: sol.col.as_slice().to_vec(),
    })
}

/// Where an aircraft starts: position (m), heading and bank (rad).
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
struct StartDto {
    x: f64,
    y: f64,
    heading: f64,
    bank: f64,
}

/// The engagement's configuration; every field is optional and defaults to the paper.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
struct EngagementConfig {
    aircraft1: AircraftParams,
    aircraft2: AircraftParams,
    rules: Rules,
    start1: Option<StartDto>,
    start2: Option<StartDto>,
    seed: f64,
    initial_conditions: InitialConditions,
    k_game: u32,
}

impl Default for EngagementConfig {
    fn default() -> Self {
        EngagementConfig {
            aircraft1: AircraftParams::PAPER,
            aircraft2: AircraftParams::PAPER,
            rules: Rules::PAPER,
            start1: None,
            start2: None,
            seed: 0.0,
            initial_conditions: InitialConditions::DEFAULT,
            k_game: K_GAME_PAPER,
        }
    }
}

fn seed_of(field: &str, x: f64) -> Result<u64, JsError> {
    if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= 9_007_199_254_740_991.0 {
        Ok(x as u64)
    } else {
        Err(JsError::new(&format!(
            "{field} = {x} is not allowed: must be an integer in [0, 2^53 - 1]"
        )))
    }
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
        let cfg: EngagementConfig = if config.is_undefined() || config.is_null() {
            EngagementConfig::default()
        } else {
            from_js("config", config)?
        };
        if cfg.k_game == 0 || cfg.k_game > crate::runner::MAX_K_GAME {
            return Err(JsError::new(&format!(
                "kGame = {} is not allowed: must be an integer in [1, {}]",
                cfg.k_game,
                crate::runner::MAX_K_GAME
            )));
        }
        let game = Dogfight::new([cfg.aircraft1, cfg.aircraft2], cfg.rules).map_err(js_err)?;
        let seed = seed_of("seed", cfg.seed)?;
        let initial = match (cfg.start1, cfg.start2) {
            (Some(a), Some(b)) => {
                let p = game.aircraft();
                let s1 = AircraftState::new(a.x, a.y, a.heading, a.bank, &p[0]);
                let s2 = AircraftState::new(b.x, b.y, b.heading, b.bank, &p[1]);
                game.initial_state(s1, s2).map_err(js_err)?
            }
            (None, None) => cfg
                .initial_conditions
                .draw(&game, &mut Rng::stream(seed, streams::INITIAL))
                .map_err(js_err)?,
            _ => return Err(JsError::new("start1/start2: give both or neither")),
        };
        Ok(Engagement {
            rngs: [
                Rng::stream(seed, streams::PLAYER1),
                Rng::stream(seed, streams::PLAYER2),
            ],
            substeps: vec![initial.aircraft],
            game,
            initial,
            state: initial,
            k_game: cfg.k_game,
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
    if let Some(s) = v.as_string() {
        return s.parse::<Tactic>().map_err(js_err);
    }
    let map: std::collections::BTreeMap<String, serde_json_lite::Value> = from_js("tactic", v)?;
    let kind = match map.get("kind") {
        Some(serde_json_lite::Value::Str(s)) => s.clone(),
        _ => {
            return Err(JsError::new(
                "tactic: expected a name or an object with a string `kind`",
            ));
        }
    };
    let mut t: Tactic = kind.parse().map_err(js_err)?;
    for (k, v) in &map {
        if k == "kind" {
            continue;
        }
        // camelCase keys (timeMs) to the core's names (time-ms).
        let key: String = k
            .chars()
            .flat_map(|c| {
                if c.is_ascii_uppercase() {
                    vec!['-', c.to_ascii_lowercase()]
                } else {
                    vec![c]
                }
            })
            .collect();
        t = t.with_option(&key, &v.text()).map_err(js_err)?;
    }
    Ok(t)
}

/// Just enough of a JSON value for tactic options (strings, numbers, booleans).
mod serde_json_lite {
    use serde::Deserialize;

    #[derive(Deserialize)]
    #[serde(untagged)]
    pub enum Value {
        Bool(bool),
        Num(f64),
        Str(String),
    }

    impl Value {
        pub fn text(&self) -> String {
            match self {
                Value::Bool(b) => b.to_string(),
                Value::Num(x) => x.to_string(),
                Value::Str(s) => s.clone(),
            }
        }
    }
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
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase", default, deny_unknown_fields)]
    struct Options {
        policy: String,
        iterations: f64,
        #[serde(rename = "final")]
        final_move: String,
        seed: f64,
    }
    impl Default for Options {
        fn default() -> Self {
            Options {
                policy: "rm".into(),
                iterations: 100_000.0,
                final_move: "mixed".into(),
                seed: 0.0,
            }
        }
    }
    let rows: Vec<Vec<f64>> = from_js("matrix (expected number[][])", matrix)?;
    let o: Options = if options.is_undefined() || options.is_null() {
        Options::default()
    } else {
        from_js("options", options)?
    };
    let iterations = seed_of("iterations", o.iterations)?;
    let config = SearchConfig {
        policy: crate::search::SelectionPolicy::from_name(&o.policy).map_err(js_err)?,
        final_move: crate::search::FinalMove::from_name(&o.final_move).map_err(js_err)?,
        budget: crate::search::Budget {
            iterations: Some(iterations),
            ..Default::default()
        },
        ..SearchConfig::PAPER_M
    };
    let r = crate::search::matrix::matrix_search(&rows, &config, seed_of("seed", o.seed)?)
        .map_err(js_err)?;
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

/// A study as JS gives it: a paper case or a custom setup.
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct StudyDto {
    #[serde(default)]
    case: Option<String>,
    #[serde(default)]
    p1: Option<String>,
    #[serde(default)]
    p2: Option<String>,
    #[serde(default)]
    aircraft1: Option<AircraftParams>,
    #[serde(default)]
    aircraft2: Option<AircraftParams>,
    #[serde(default)]
    check: Option<String>,
    #[serde(default)]
    initial_conditions: Option<InitialConditions>,
    #[serde(default)]
    k_game: Option<u32>,
    games: u32,
    #[serde(default)]
    seed: f64,
}

fn study_of(v: JsValue) -> Result<crate::study::StudyConfig, JsError> {
    let d: StudyDto = from_js("study", v)?;
    let check: crate::rules::TerminalCheck = match &d.check {
        Some(c) => c.parse().map_err(js_err)?,
        None => crate::rules::TerminalCheck::Substep,
    };
    let seed = seed_of("seed", d.seed)?;
    let mut cfg = match &d.case {
        Some(c) => {
            if d.p1.is_some() || d.p2.is_some() {
                return Err(JsError::new(
                    "study: a case fixes both tactics; leave out p1/p2 or case",
                ));
            }
            c.parse::<crate::study::Case>()
                .map_err(js_err)?
                .config(d.games, seed, check)
        }
        None => crate::study::StudyConfig {
            aircraft: [AircraftParams::PAPER; 2],
            rules: Rules {
                check,
                ..Rules::PAPER
            },
            tactics: [
                d.p1.as_deref()
                    .unwrap_or("mg")
                    .parse()
                    .map_err(|e: crate::Error| js_err(e.within("p1")))?,
                d.p2.as_deref()
                    .unwrap_or("mg")
                    .parse()
                    .map_err(|e: crate::Error| js_err(e.within("p2")))?,
            ],
            initial: InitialConditions::DEFAULT,
            k_game: K_GAME_PAPER,
            games: d.games,
            seed,
        },
    };
    if let Some(a) = d.aircraft1 {
        cfg.aircraft[0] = a;
    }
    if let Some(a) = d.aircraft2 {
        cfg.aircraft[1] = a;
    }
    if let Some(i) = d.initial_conditions {
        cfg.initial = i;
    }
    if let Some(k) = d.k_game {
        cfg.k_game = k;
    }
    cfg.validate().map_err(js_err)?;
    Ok(cfg)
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
