//! WebAssembly bindings: thin wrappers over the core, nothing else.
//!
//! This is the only module that uses `wasm-bindgen`. Every input from JS is decoded
//! with serde and validated by the core; errors become JS `Error`s whose message names
//! the field and the rule, and no input can panic (a panic would kill the instance).
//! Angles are radians, lengths metres, times seconds, as in the core.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::aircraft::{AircraftState, Maneuver};
use crate::api;
use crate::dogfight::Dogfight;
use crate::engagement::Match;
use crate::game::Player;
use crate::rng::Rng;
use crate::runner::streams;
use crate::search::{Clock, SearchConfig};
use crate::tactics::Tactic;

/// The TypeScript types that no Rust type stands for; every other type of the
/// declarations is generated from the Rust types (tsify derives on the core's types).
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** Where an engagement stands: `step`, `outcome()` and `state()`. */
export type Outcome = "ongoing" | FinalOutcome;
/** How a game ended: study results, replays, CSV. */
export type FinalOutcome = "win1" | "win2" | "draw";
/** A tactic: a name or an options object. */
export type TacticSpec = TacticName | TacticOptions;
/** One option's value in a description or a parsed tactic. */
export type OptionValue = number | string | boolean | null;
/** One study game replayed: its frames (layout of `Engagement.snapshot()`) and the rest. */
export type GameReplay = GameReplayData & { frames: Float64Array };
/** What every refused input throws: `path` is the field as JS spells it
 * (`aircraft1.rollRate`, `rules.winSet.dMax`, an argument's name), `rule` what it must be. */
export interface DogfightError extends Error { name: "DogfightError"; path: string; rule: string; }
/** The paper's presets (as `describe().presets`). */
export type PaperPresets = Presets;
"#;

/// `TacticName` and `TacticOptions`, generated from the tactic and option tables
/// (`describe::typescript()`; `tests/describe.rs` holds the file to it).
#[wasm_bindgen(typescript_custom_section)]
const TACTIC_TYPES: &'static str = include_str!("tactics.d.ts");

/// Installs the panic hook (when the `console_error_panic_hook` feature is on) once,
/// when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

#[wasm_bindgen(inline_js = "export class DogfightError extends Error {
  constructor(message, path, rule) {
    super(message);
    this.name = 'DogfightError';
    this.path = path;
    this.rule = rule;
  }
}")]
extern "C" {
    /// What every refused input throws: an `Error` with `path` (the field as JS spells
    /// it, `aircraft1.rollRate`, `rules.winSet.dMax`; empty for an input as a whole),
    /// `rule` (what the value must be) and `message` (both in a sentence).
    #[wasm_bindgen(extends = js_sys::Error)]
    type DogfightError;

    #[wasm_bindgen(constructor)]
    fn new(message: &str, path: &str, rule: &str) -> DogfightError;
}

/// True when `error` is a [`DogfightError`], an input the engine refused (rather than
/// a bug or a broken instance).
#[wasm_bindgen(js_name = isDogfightError, unchecked_return_type = "error is DogfightError")]
pub fn is_dogfight_error(error: JsValue) -> bool {
    error.is_instance_of::<DogfightError>()
}

/// The names a function gives its arguments, which decoders put in front of paths
/// (`config.rules.check`): a path is reported within its argument.
const ARGUMENTS: [&str; 13] = [
    "config",
    "study",
    "tactic",
    "options",
    "matrix",
    "report",
    "reports",
    "other",
    "line",
    "results",
    "limits",
    "path",
    "attributes",
];

/// A core field path as JS spells it: each `snake_case` segment in camelCase, within
/// its argument (`config.aircraft1.roll_rate` is `aircraft1.rollRate`). Tactic keys
/// (`p1.time-ms`) keep the spelling of the tactic strings they come from.
fn js_path(path: &str) -> String {
    let inner = ARGUMENTS
        .iter()
        .find_map(|a| path.strip_prefix(a).and_then(|r| r.strip_prefix('.')))
        .unwrap_or(path);
    super::describe::camel_case(inner, &['_'])
}

/// The thrown error of a core error, its path in JS spelling.
fn js_err(e: impl Into<crate::Error>) -> JsValue {
    use crate::Error as E;
    use crate::error::short_number;
    let (path, rule, message) = match e.into() {
        E::OutOfRange { field, value, rule } => {
            let path = js_path(&field);
            let message = format!("{path} = {} is not allowed: {rule}", short_number(value));
            (path, rule, message)
        }
        E::Inconsistent { field, rule } => {
            let path = js_path(&field);
            let message = format!("{path} is not allowed: {rule}");
            (path, rule, message)
        }
        E::Parse {
            field,
            input,
            expected,
        } => {
            let path = js_path(&field);
            let message = format!("{path}: cannot read {input:?}: {expected}");
            (path, expected, message)
        }
        E::Decode { path, message } => {
            let path = js_path(&path);
            let text = if path.is_empty() {
                message.clone()
            } else {
                format!("{path}: {message}")
            };
            (path, message, text)
        }
        E::Solver(e) => ("matrix".to_string(), e.to_string(), format!("matrix: {e}")),
    };
    DogfightError::new(&message, &path, &rule).into()
}

/// A refused argument: `path` and the `rule` it breaks (message `path: rule`).
fn fail(path: &str, rule: &str) -> JsValue {
    DogfightError::new(&format!("{path}: {rule}"), path, rule).into()
}

/// A refused value: message `path = value is not allowed: rule`.
fn fail_value(path: &str, value: impl core::fmt::Display, rule: &str) -> JsValue {
    DogfightError::new(
        &format!("{path} = {value} is not allowed: {rule}"),
        path,
        rule,
    )
    .into()
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    // Only a value the core made is serialized: a failure is a bug, not an input.
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_sys::Error::new(&format!("cannot build the result: {e}")).into())
}

/// A large value the core made (a tree snapshot: thousands of small objects) as JS,
/// through JSON text: `JSON.parse` builds it many times faster than setting each field
/// from wasm, and its objects stringify fast when they come back (`from_js`). Only for
/// values without non-finite numbers (JSON has none).
fn to_js_via_json<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    let text = serde_json::to_string(v)
        .map_err(|e| JsValue::from(js_sys::Error::new(&format!("cannot build the result: {e}"))))?;
    js_sys::JSON::parse(&text)
}

/// The JSON text of a JS value (`undefined` is `null`), for the core's decoders, which
/// refuse unknown fields and name the path of a bad one (serde-wasm-bindgen would
/// silently ignore unknown keys). NaN and infinities become `null` and are refused.
fn json_of(field: &str, v: &JsValue) -> Result<String, JsValue> {
    if v.is_undefined() {
        return Ok("null".into());
    }
    js_sys::JSON::stringify(v)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| fail(field, "not representable as JSON"))
}

fn from_js<T: serde::de::DeserializeOwned>(field: &str, v: JsValue) -> Result<T, JsValue> {
    api::decode(field, &json_of(field, &v)?).map_err(js_err)
}

/// A fresh random seed from the platform's entropy (`crypto.getRandomValues`): an
/// integer in [0, 2^53 - 1], exact as a JS number. The engine is seeded, never random
/// by itself; this is for a page's "new seed" button.
#[wasm_bindgen(js_name = randomSeed)]
pub fn random_seed() -> Result<f64, JsValue> {
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes)
        .map_err(|e| js_sys::Error::new(&format!("no entropy source: {e}")))?;
    Ok((u64::from_le_bytes(bytes) >> 11) as f64)
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Time from `performance.now()` (in browsers, workers and Node); its tick calls the
/// heartbeat of the running call, if it was given one.
struct JsClock;

/// Least time between two heartbeats, ms.
const HEARTBEAT_MS: f64 = 100.0;

thread_local! {
    /// The heartbeat of the call running now (`runGames`, `replayGame`) and when it
    /// last beat.
    static HEARTBEAT: core::cell::RefCell<Option<(js_sys::Function, f64)>> =
        const { core::cell::RefCell::new(None) };
}

thread_local! {
    /// `performance` of the global scope (a page's window, a worker, Node): monotonic
    /// and sub-millisecond, unlike `Date.now()`, which can jump with the system clock.
    static PERFORMANCE: Option<web_sys::Performance> =
        js_sys::Reflect::get(&js_sys::global(), &"performance".into())
            .ok()
            .and_then(|p| p.dyn_into().ok());
}

/// Milliseconds on the monotonic clock (`Date.now()` where there is none).
fn now_ms() -> f64 {
    PERFORMANCE.with(|p| p.as_ref().map_or_else(js_sys::Date::now, |p| p.now()))
}

impl Clock for JsClock {
    fn now_ms(&self) -> f64 {
        now_ms()
    }
    fn tick(&self) {
        beat();
    }
}

/// Calls the heartbeat if one is set and it last beat at least [`HEARTBEAT_MS`] ago.
fn beat() {
    let due = HEARTBEAT.with(|h| {
        let mut h = h.borrow_mut();
        let (f, last) = h.as_mut()?;
        let now = now_ms();
        (now - *last >= HEARTBEAT_MS).then(|| {
            *last = now;
            f.clone()
        })
    });
    // Called outside the borrow: the heartbeat may call back into the module. What it
    // throws is its own business and does not stop the work.
    if let Some(f) = due {
        let _ = f.call0(&JsValue::NULL);
    }
}

/// Sets the heartbeat for the length of one call (cleared when dropped).
struct Heartbeat;

impl Heartbeat {
    fn set(field: &str, f: JsValue) -> Result<Heartbeat, JsValue> {
        if f.is_undefined() || f.is_null() {
            return Ok(Heartbeat);
        }
        let f: js_sys::Function = f
            .dyn_into()
            .map_err(|_| fail(field, "must be a function or undefined"))?;
        HEARTBEAT.with(|h| *h.borrow_mut() = Some((f, now_ms())));
        Ok(Heartbeat)
    }
}

impl Drop for Heartbeat {
    fn drop(&mut self) {
        HEARTBEAT.with(|h| h.borrow_mut().take());
    }
}

/// A number argument from any JS value: a named error for anything that is not a
/// number (BigInt, string, symbol, object, undefined).
fn number_of(field: &str, v: &JsValue) -> Result<f64, JsValue> {
    v.as_f64()
        .ok_or_else(|| fail(field, &format!("must be a number (got {})", type_name(v))))
}

/// An integer argument in `[lo, hi]` from any JS value, refused by name otherwise.
fn integer_of(field: &str, v: &JsValue, lo: u64, hi: u64) -> Result<u64, JsValue> {
    let x = number_of(field, v)?;
    if x.is_finite() && x.fract() == 0.0 && x >= lo as f64 && x <= hi as f64 {
        Ok(x as u64)
    } else {
        Err(fail_value(
            field,
            crate::error::short_number(x),
            &format!("must be an integer in [{lo}, {hi}]"),
        ))
    }
}

/// A string argument from any JS value, refused by name otherwise.
fn string_of(field: &str, v: &JsValue) -> Result<String, JsValue> {
    v.as_string()
        .ok_or_else(|| fail(field, &format!("must be a string (got {})", type_name(v))))
}

/// `typeof v`, with `null` and arrays told apart.
fn type_name(v: &JsValue) -> String {
    if v.is_null() {
        "null".into()
    } else if js_sys::Array::is_array(v) {
        "an array".into()
    } else {
        v.js_typeof().as_string().unwrap_or_default()
    }
}

#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Serialize)]
struct MatrixSolution {
    value: f64,
    row: Vec<f64>,
    col: Vec<f64>,
}

/// Solves a zero-sum matrix game given as the row player's payoff rows
/// (`number[][]`, 1 to 9 rows of equal length 1 to 9, finite entries).
/// Returns `{ value, row, col }`: the game's value and both maxmin mixed strategies.
#[wasm_bindgen(js_name = solveMatrixGame, unchecked_return_type = "MatrixSolution")]
pub fn solve_matrix_game(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
) -> Result<JsValue, JsValue> {
    let rows: Vec<Vec<f64>> = from_js("matrix", matrix)?;
    let sol = crate::solver::solve_rows(&rows).map_err(js_err)?;
    to_js(&MatrixSolution {
        value: sol.value,
        row: sol.row.as_slice().to_vec(),
        col: sol.col.as_slice().to_vec(),
    })
}

/// The state of an engagement.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
struct EngagementState {
    time: f64,
    maneuvers: u32,
    #[tsify(type = "Outcome")]
    outcome: &'static str,
    aircraft: [AircraftState; 2],
    relative: [crate::geometry::Relative; 2],
}

#[wasm_bindgen]
extern "C" {
    /// A JS `EngagementConfig` object, typed so the constructor's argument is optional
    /// in the declarations (`config?: EngagementConfig | null`).
    #[wasm_bindgen(typescript_type = "EngagementConfig")]
    pub type EngagementConfigJs;

    /// An optional number argument, typed `number` in the declarations (any JS value
    /// is still accepted and checked by name).
    #[wasm_bindgen(typescript_type = "number")]
    pub type NumberArg;

    /// An optional heartbeat, typed `() => void` in the declarations.
    #[wasm_bindgen(typescript_type = "(() => void)")]
    pub type HeartbeatArg;

    /// An optional win set, typed in the declarations.
    #[wasm_bindgen(typescript_type = "WinSet")]
    pub type WinSetArg;

    /// Optional tree-snapshot limits, typed in the declarations.
    #[wasm_bindgen(typescript_type = "TreeLimits")]
    pub type TreeLimitsArg;

    /// Optional matrix-search options, typed in the declarations.
    #[wasm_bindgen(typescript_type = "MatrixSearchOptions")]
    pub type MatrixSearchOptionsArg;
}

/// An optional argument as the JS value it was (`undefined` when left out).
fn given<T: Into<JsValue>>(v: Option<T>) -> JsValue {
    v.map_or(JsValue::UNDEFINED, Into::into)
}

/// One engagement between two aircraft that JS steps maneuver by maneuver.
#[wasm_bindgen]
pub struct Engagement {
    m: Match,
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
    pub fn new(config: Option<EngagementConfigJs>) -> Result<Engagement, JsValue> {
        let config: JsValue = config.map_or(JsValue::UNDEFINED, Into::into);
        let api::EngagementSetup {
            game,
            initial,
            k_game,
            seed,
        } = api::engagement(&json_of("config", &config)?).map_err(js_err)?;
        Ok(Engagement {
            substeps: vec![initial.aircraft],
            m: Match::new(game, initial, seed, k_game).map_err(js_err)?,
        })
    }

    /// The current state: `{ time, maneuvers, outcome, aircraft: [{ x, y, v, heading,
    /// bank }, ...], relative: [{ bearing, angleOff, range }, ...] }`.
    #[wasm_bindgen(unchecked_return_type = "EngagementState")]
    pub fn state(&self) -> Result<JsValue, JsValue> {
        to_js(&EngagementState {
            time: self.m.state().time,
            maneuvers: self.m.maneuvers(),
            outcome: self.outcome_code(),
            aircraft: self.m.state().aircraft,
            relative: Player::BOTH.map(|p| self.m.game().relative(self.m.state(), p)),
        })
    }

    /// `"ongoing"`, `"win1"`, `"win2"` or `"draw"` (no win within `kGame` maneuvers).
    #[wasm_bindgen(unchecked_return_type = "Outcome")]
    pub fn outcome(&self) -> String {
        self.outcome_code().to_string()
    }
}

impl Engagement {
    fn outcome_code(&self) -> &'static str {
        self.m.standing().code()
    }
}

#[wasm_bindgen]
impl Engagement {
    /// Flies one maneuver of both aircraft (`"left" | "hold" | "right"`, chosen
    /// simultaneously) and returns the outcome. A finished engagement does not move.
    #[wasm_bindgen(unchecked_return_type = "Outcome")]
    pub fn step(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a2: JsValue,
    ) -> Result<String, JsValue> {
        let [m1, m2] = joint_of(&a1, &a2)?;
        self.substeps.clear();
        self.m.step([m1, m2], Some(&mut self.substeps));
        Ok(self.outcome_code().to_string())
    }

    /// Both aircraft's substeps flown by the last `step` (after `reset`: the initial
    /// state), [`SNAPSHOT_STRIDE`] = 9 numbers per substep: `t, x1, y1, heading1, bank1,
    /// x2, y2, heading2, bank2` (s, m, rad).
    pub fn snapshot(&self) -> js_sys::Float64Array {
        let n = self.substeps.len() as u32;
        let tick = self.m.state().tick;
        let first_tick = tick + 1 - n.min(tick + 1);
        frames(
            &self.substeps,
            first_tick,
            self.m.game().params(Player::One).dt,
        )
    }

    /// `line` (joint maneuvers `[a1, a2]` as indices, a search report's
    /// `principalLine`) spelled out from the current state: `{ steps: [{ after, time,
    /// label, maneuvers }], text }`, `after` the seconds from now to each maneuver's end
    /// (`time` the game time then, `label` its mark on the drawn line, "+1 s") and
    /// `text` the sentence ("1 s: blue right, red left; 2 s: ...").
    #[wasm_bindgen(js_name = spellLine, unchecked_return_type = "SpelledLine")]
    pub fn spell_line(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] line: JsValue,
    ) -> Result<JsValue, JsValue> {
        let line: Vec<[usize; 2]> = from_js("line", line)?;
        let game = self.m.game();
        let spelled = crate::explain::spell_line(&line, game.maneuver_time(), self.m.state().time)
            .map_err(js_err)?;
        to_js(&spelled)
    }

    /// The substeps (same layout as `snapshot`, starting with the current state) of
    /// flying `line` from the current state without changing it: `line` is a list of
    /// joint maneuvers `[a1, a2]` as indices 0 = left, 1 = hold, 2 = right (a search
    /// report's `principalLine`). Stops at a win.
    pub fn preview(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] line: JsValue,
    ) -> Result<js_sys::Float64Array, JsValue> {
        let line: Vec<[usize; 2]> = from_js("line", line)?;
        let game = self.m.game();
        let substeps = u64::from(game.params(Player::One).substeps);
        let most = crate::study::MAX_REPLAY_FRAMES / substeps;
        if line.len() as u64 > most {
            return Err(fail(
                "line",
                &format!(
                    "{} maneuvers is too long: at most {most} at {substeps} substeps each \
                     (a preview holds at most {} substeps)",
                    line.len(),
                    crate::study::MAX_REPLAY_FRAMES
                ),
            ));
        }
        let mut out = vec![self.m.state().aircraft];
        let mut s = *self.m.state();
        for (k, [a1, a2]) in line.iter().enumerate() {
            let m = |a: usize| {
                Maneuver::from_index(a).ok_or_else(|| {
                    fail_value(
                        &format!("line[{k}]"),
                        format!("[{a1}, {a2}]"),
                        "maneuver indices are 0, 1 or 2",
                    )
                })
            };
            let joint = [m(*a1)?, m(*a2)?];
            if s.status.is_terminal() {
                break;
            }
            s = game.step_recording(&s, joint, &mut out);
        }
        Ok(frames(
            &out,
            self.m.state().tick,
            game.params(Player::One).dt,
        ))
    }

    /// Back to the initial state (and the tactics' random streams to their start).
    pub fn reset(&mut self) {
        self.m.reset();
        self.substeps = vec![self.m.initial().aircraft];
    }

    /// The maneuver `tactic` chooses for `player` (1 or 2) in the current state:
    /// `{ action, report }` (`report` is the search report of search tactics, else
    /// null). `tactic` is a name (`"mg"`, `"smcts-m"`, `"smcts-m:policy=rm,iterations=500"`)
    /// or an object `{ kind: "smcts-m", iterations: 500, policy: "rm", ... }` whose keys are
    /// the tactic options. Time budgets (`timeMs`) read `Date.now()`. Without `seed` the
    /// engagement's own random stream for that player is used (as in a native game);
    /// with `seed`, a fresh stream from it (a worker that only sees this position).
    /// Once the engagement is over (a win, or the draw after `kGame` maneuvers) there
    /// is nothing to decide: `{ action: "hold", report: null }`.
    #[wasm_bindgen(unchecked_return_type = "Decision")]
    pub fn decide(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
        seed: Option<NumberArg>,
    ) -> Result<JsValue, JsValue> {
        let seed = given(seed);
        let p = player_of(&player)?;
        let t = tactic_of(tactic)?;
        let mut pilot = within_tree_ceiling(t)
            .pilot(Box::new(JsClock))
            .map_err(js_err)?;
        let m = if seed.is_undefined() || seed.is_null() {
            self.m.decide(p, &mut *pilot)
        } else {
            // A worker that only sees this position: the player's stream of a fresh seed.
            let mut own = Rng::stream(seed_arg(&seed)?, streams::player(p));
            self.m.decide_from(p, &mut *pilot, &mut own)
        };
        to_js(&Decision {
            action: m.name(),
            report: pilot.last_report(),
        })
    }
}

/// A decision: the maneuver and, for search tactics, the report.
#[derive(Serialize, tsify::Tsify)]
struct Decision<'a> {
    #[tsify(type = "Maneuver")]
    action: &'static str,
    report: Option<&'a crate::search::SearchReport>,
}

/// A joint maneuver from the two JS names (`"left" | "hold" | "right"`).
fn joint_of(a1: &JsValue, a2: &JsValue) -> Result<[Maneuver; 2], JsValue> {
    let m = |field: &str, a: &JsValue| {
        string_of(field, a)?
            .parse::<Maneuver>()
            .map_err(|e| js_err(e.with_field(field)))
    };
    Ok([m("a1", a1)?, m("a2", a2)?])
}

/// Player 1 or 2 from a JS value.
fn player_of(player: &JsValue) -> Result<Player, JsValue> {
    let x = number_of("player", player)?;
    if x != 1.0 && x != 2.0 {
        return Err(fail_value("player", x, "must be 1 or 2"));
    }
    Player::from_number(x as i64).map_err(js_err)
}

/// A seed from a JS value: an integer in [0, 2^53 - 1].
fn seed_arg(v: &JsValue) -> Result<u64, JsValue> {
    integer_of("seed", v, 0, crate::api::MAX_SEED)
}

/// JavaScript's `Number.MAX_SAFE_INTEGER`.
const MAX_SAFE_INTEGER: u64 = (1 << 53) - 1;

/// Substeps as a flat `Float64Array`, [`SNAPSHOT_STRIDE`] numbers each, the first at
/// tick `first_tick`.
fn frames(substeps: &[[AircraftState; 2]], first_tick: u32, dt: f64) -> js_sys::Float64Array {
    let mut out = Vec::with_capacity(substeps.len() * SNAPSHOT_STRIDE);
    for (k, s) in substeps.iter().enumerate() {
        out.push(f64::from(first_tick + k as u32) * dt);
        for a in s {
            out.extend_from_slice(&[a.x, a.y, a.heading, a.bank]);
        }
    }
    js_sys::Float64Array::from(&out[..])
}

pub use super::describe::SNAPSHOT_STRIDE;

/// Numbers per substep in `Engagement.snapshot()` and `Engagement.preview()` (9).
#[wasm_bindgen(js_name = snapshotStride)]
pub fn snapshot_stride() -> u32 {
    SNAPSHOT_STRIDE as u32
}

/// A trajectory's frames from JS: a `Float64Array` laid out as `Engagement.snapshot()`,
/// its size checked before it is copied.
fn frames_of(v: &JsValue) -> Result<Vec<f64>, JsValue> {
    use crate::explain::MAX_FRAMES;
    let a = v.dyn_ref::<js_sys::Float64Array>().ok_or_else(|| {
        fail(
            "frames",
            &format!("must be a Float64Array (got {})", type_name(v)),
        )
    })?;
    let n = a.length() as usize;
    if n > MAX_FRAMES * SNAPSHOT_STRIDE {
        return Err(fail(
            "frames",
            &format!(
                "at most {MAX_FRAMES} frames a call (got {}): pass a slice",
                n / SNAPSHOT_STRIDE
            ),
        ));
    }
    Ok(a.to_vec())
}

/// The relative geometry of every frame of `frames` (layout of
/// `Engagement.snapshot()`): [`crate::explain::GEOMETRY_STRIDE`] = 8 numbers per frame,
/// `t, range, bearing1, angleOff1, bearing2, angleOff2, inWinSet1, inWinSet2` (s, m,
/// rad; bearing and angle-off as aircraft k sees the other; the flags 0 or 1 under
/// `winSet`, the paper's by default), computed as the game checks its win sets.
#[wasm_bindgen(js_name = frameGeometry)]
pub fn frame_geometry(
    #[wasm_bindgen(unchecked_param_type = "Float64Array")] frames: JsValue,
    #[wasm_bindgen(js_name = "winSet")] win_set: Option<WinSetArg>,
) -> Result<js_sys::Float64Array, JsValue> {
    let frames = frames_of(&frames)?;
    let win_set: Option<crate::rules::WinSet> = from_js("winSet", given(win_set))?;
    let win_set = win_set.unwrap_or_default();
    let g = crate::explain::frame_geometry(&frames, &win_set).map_err(js_err)?;
    Ok(js_sys::Float64Array::from(&g[..]))
}

/// Why the game of `frames` (layout of `Engagement.snapshot()`, from the start to the
/// end) ended: `{ outcome, winner, time, maneuver, kGame, conditions, closest }`. For a
/// win, `conditions` are the winner's range, bearing and angle-off at the end with
/// their limits (angles in degrees); for a draw or a game still on, `closest` is each
/// player's closest approach to a win (docs/model.md, "Why it ended"). `options`:
/// `{ outcome, winSet?, kGame?, check?, aircraft? }`.
#[wasm_bindgen(js_name = explainOutcome, unchecked_return_type = "Explanation")]
pub fn explain_outcome(
    #[wasm_bindgen(unchecked_param_type = "Float64Array")] frames: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ExplainOptions")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let frames = frames_of(&frames)?;
    let options: crate::explain::ExplainOptions = from_js("options", options)?;
    to_js(&crate::explain::explain_outcome(&frames, &options).map_err(js_err)?)
}

/// The canonical name of a tactic (`"smcts-m:policy=rm,iterations=500"` and the like),
/// or an error naming what is wrong with it: lets a page validate a tactic before use.
#[wasm_bindgen(js_name = checkTactic)]
pub fn check_tactic(
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<String, JsValue> {
    Ok(tactic_of(tactic)?.name())
}

/// `seed` as the engine takes it (an integer in [0, 2^53 - 1]), or an error with `path`
/// "seed" and the rule: lets a page refuse a bad seed attribute up front instead of
/// replacing it with another.
#[wasm_bindgen(js_name = checkSeed)]
pub fn check_seed(
    #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
) -> Result<f64, JsValue> {
    Ok(seed_arg(&seed)? as f64)
}

/// Everything a page needs to know, from the engine itself: every tactic and SMCTS
/// option (aliases, defaults, ranges, help), every field of an engagement and a study
/// (ranges, units, help), the presets and the paper's cases. Forms built from it
/// cannot disagree with the core's validation, which uses the same ranges.
#[wasm_bindgen(unchecked_return_type = "Description")]
pub fn describe() -> Result<JsValue, JsValue> {
    // The description is constant: kept as the JSON that `describe::describe()` makes
    // (tests/it/describe.rs holds the file to it), it costs the module 15 kB of text
    // instead of 50 kB of serialisers.
    let d = js_sys::JSON::parse(super::describe::DESCRIPTION_JSON)?;
    // The one limit that depends on the platform: the JSON is written natively.
    let options: js_sys::Array = js_sys::Reflect::get(&d, &"searchOptions".into())?.into();
    for o in options.iter() {
        if js_sys::Reflect::get(&o, &"key".into())?
            .as_string()
            .as_deref()
            == Some("memory-mb")
        {
            let range = js_sys::Reflect::get(&o, &"range".into())?;
            js_sys::Reflect::set(
                &range,
                &"max".into(),
                &f64::from(crate::search::MAX_MEMORY_MB).into(),
            )?;
        }
    }
    Ok(d)
}

/// A tactic in its canonical parsed form: `{ name, kind, search, options }` where
/// `options` holds every SMCTS option's value by its object key (`timeMs`), `null`
/// where not set; or the error naming what is wrong with it. Pages read this rather
/// than parse tactic strings themselves.
#[wasm_bindgen(js_name = parseTactic, unchecked_return_type = "ParsedTactic")]
pub fn parse_tactic(
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    to_js(&super::describe::parse_tactic(&tactic_of(tactic)?))
}

/// The SMCTS configuration of a search tactic (an error for other tactics).
fn search_config_of(tactic: JsValue) -> Result<SearchConfig, JsValue> {
    match tactic_of(tactic)? {
        Tactic::Smcts(config) => Ok(config),
        _ => Err(fail(
            "tactic",
            "needs an SMCTS tactic (smcts, smcts-g, smcts-m, smcts-eg)",
        )),
    }
}

/// Merges the reports of searches of the same position (root-parallel search, e.g.
/// one per worker): statistics add and the views (marginals, matrix, Nash strategy)
/// are recomputed under `tactic`'s final-move rule.
#[wasm_bindgen(js_name = mergeReports, unchecked_return_type = "SearchReport")]
pub fn merge_reports(
    #[wasm_bindgen(unchecked_param_type = "SearchReport[]")] reports: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    let config = search_config_of(tactic)?;
    let reports: Vec<crate::search::SearchReport> = from_js("reports", reports)?;
    for (k, r) in reports.iter().enumerate() {
        r.validate()
            .map_err(|e| js_err(e.within(&format!("reports[{k}]"))))?;
    }
    let mut it = reports.into_iter();
    let mut merged = it
        .next()
        .ok_or_else(|| fail("reports", "needs at least one report"))?;
    for (k, r) in it.enumerate() {
        merged
            .merge(&r, &config)
            .map_err(|e| js_err(e.within(&format!("reports[{}]", k + 1))))?;
    }
    to_js(&merged)
}

/// Merges the packed tree snapshots (`Search.treeSnapshotPacked`, one `Float64Array`
/// each) of searches of the same position (root-parallel workers) into one
/// `TreeSnapshot`: nodes are matched by their joint-action path from the root, visits
/// and value sums add, and the merged tree is cut to `limits` (as `treeSnapshot`'s,
/// default 2,000 nodes) keeping the most visited nodes; what it leaves out is counted
/// in the parents' `hiddenChildren` and `hiddenVisits`. One snapshot comes back as it
/// was. At most 64 snapshots, each checked.
#[wasm_bindgen(js_name = mergeTreeSnapshots, unchecked_return_type = "TreeSnapshot")]
pub fn merge_tree_snapshots(
    #[wasm_bindgen(unchecked_param_type = "Float64Array[]")] snapshots: JsValue,
    limits: Option<TreeLimitsArg>,
) -> Result<JsValue, JsValue> {
    use crate::search::{MAX_SNAPSHOT_NODES, PACKED_HEADER, PACKED_NODE, TreeSnapshot};
    let limits: Option<crate::search::TreeLimits> = from_js("limits", given(limits))?;
    let limits = limits.unwrap_or_default();
    limits.validate().map_err(|e| js_err(e.within("limits")))?;
    let list = js_sys::Array::from(&bounded_list("snapshots", snapshots)?);
    let most = PACKED_HEADER + PACKED_NODE * MAX_SNAPSHOT_NODES as usize;
    let mut snaps = Vec::with_capacity(list.length() as usize);
    for (k, v) in list.iter().enumerate() {
        let field = format!("snapshots[{k}]");
        let a = v.dyn_ref::<js_sys::Float64Array>().ok_or_else(|| {
            fail(
                &field,
                &format!(
                    "must be a Float64Array from treeSnapshotPacked (got {})",
                    type_name(&v)
                ),
            )
        })?;
        if a.length() as usize > most {
            return Err(fail_value(
                &field,
                format!("{} numbers", a.length()),
                &format!("at most {most}"),
            ));
        }
        let snap = TreeSnapshot::unpack(&a.to_vec()).map_err(|e| js_err(e.within(&field)))?;
        snaps.push(snap);
    }
    to_js_via_json(&crate::search::merge_snapshots(&snaps, &limits).map_err(js_err)?)
}

/// Merges the details (`Search.nodeDetail`) of the node of one path opened in searches
/// of the same position (root-parallel workers): statistics add and the selection
/// policy's terms (`tactic`'s), the value matrix and its Nash solution are derived from
/// the sums. At most 64 details, all of the same path.
#[wasm_bindgen(js_name = mergeNodeDetails, unchecked_return_type = "NodeDetail")]
pub fn merge_node_details(
    #[wasm_bindgen(unchecked_param_type = "NodeDetail[]")] details: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    let config = search_config_of(tactic)?;
    let details: Vec<crate::search::NodeDetail> =
        from_js("details", bounded_list("details", details)?)?;
    to_js(&crate::search::merge_node_details(&details, &config.policy).map_err(js_err)?)
}

/// A JS array of at most [`crate::search::MAX_MERGED_SNAPSHOTS`] items, refused by its
/// length before any item is read.
fn bounded_list(field: &str, v: JsValue) -> Result<JsValue, JsValue> {
    let most = crate::search::MAX_MERGED_SNAPSHOTS;
    if !js_sys::Array::is_array(&v) {
        return Err(fail(
            field,
            &format!("must be an array (got {})", type_name(&v)),
        ));
    }
    let n = js_sys::Array::from(&v).length() as usize;
    if n == 0 || n > most {
        return Err(fail_value(
            field,
            format!("{n} items"),
            &format!("must hold 1 to {most}"),
        ));
    }
    Ok(v)
}

/// The final move of `player` (1 or 2) from a (merged) search report under `tactic`'s
/// final-move rule, ties and mixed strategies drawn from `seed`.
#[wasm_bindgen(js_name = chooseMove, unchecked_return_type = "Maneuver")]
pub fn choose_move(
    #[wasm_bindgen(unchecked_param_type = "SearchReport")] report: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] player: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
) -> Result<String, JsValue> {
    let p = player_of(&player)?;
    let config = search_config_of(tactic)?;
    let report = report_of("report", report)?;
    let mut rng = Rng::stream(seed_arg(&seed)?, streams::FINAL_MOVE);
    Ok(final_move(&report.stats, p, &config, &mut rng))
}

/// The maneuver `player` plays from root statistics under `config`'s final-move rule.
fn final_move(
    stats: &crate::search::RootStats,
    player: Player,
    config: &SearchConfig,
    rng: &mut Rng,
) -> String {
    let a = crate::search::choose(stats, player, config, rng);
    Maneuver::from_index(a)
        .unwrap_or(Maneuver::Hold)
        .name()
        .to_string()
}

/// A search report from JS, decoded and checked (its shapes and counts) like any input.
fn report_of(field: &str, v: JsValue) -> Result<crate::search::SearchReport, JsValue> {
    let r: crate::search::SearchReport = from_js(field, v)?;
    r.validate().map_err(|e| js_err(e.within(field)))?;
    Ok(r)
}

/// A tactic from a JS name or `{ kind, ...options }` object.
fn tactic_of(v: JsValue) -> Result<Tactic, JsValue> {
    api::tactic(&json_of("tactic", &v)?).map_err(js_err)
}

/// The paper's presets: `{ aircraft, slowRoll, rules, smctsM, kGame }`.
#[wasm_bindgen(js_name = paperPresets, unchecked_return_type = "PaperPresets")]
pub fn paper_presets() -> Result<JsValue, JsValue> {
    js_sys::Reflect::get(&describe()?, &"presets".into())
}

/// Runs the SMCTS engine on a one-shot matrix game (teaching demo): `options` is
/// `{ policy?: "ucb1" | "thompson" | "ucb1-tuned" | "exp3" | "rm", iterations?,
/// final?, seed? }`; returns `{ row, col, exploitability, value, nashRow, nashCol,
/// iterations }`.
#[wasm_bindgen(js_name = matrixSearch, unchecked_return_type = "MatrixSearchResult")]
pub fn matrix_search(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
    options: Option<MatrixSearchOptionsArg>,
) -> Result<JsValue, JsValue> {
    let options = given(options);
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
    /// Refused (path `engagement`) once the engagement is over, whatever ended it.
    #[wasm_bindgen(constructor)]
    pub fn new(
        engagement: &Engagement,
        #[wasm_bindgen(unchecked_param_type = "number")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<Search, JsValue> {
        let player = player_of(&player)?;
        let Tactic::Smcts(config) = tactic_of(tactic)? else {
            return Err(fail(
                "tactic",
                "a Search needs an SMCTS tactic (smcts, smcts-g, smcts-m)",
            ));
        };
        let seed = seed_arg(&seed)?;
        let root = *engagement.m.search_root().map_err(js_err)?;
        let inner = crate::search::Search::new(
            engagement.m.game().clone(),
            root,
            within_page(config),
            seed,
        )
        .map_err(js_err)?;
        Ok(Search {
            inner,
            player,
            rng: Rng::stream(seed, streams::FINAL_MOVE),
        })
    }

    /// Runs at most `iterations` more iterations within the budget (time budgets read
    /// `Date.now()`); returns `{ iterations, nodes, elapsedMs, done }`.
    #[wasm_bindgen(unchecked_return_type = "Progress")]
    pub fn run(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] iterations: JsValue,
    ) -> Result<JsValue, JsValue> {
        let n = integer_of("iterations", &iterations, 0, MAX_SAFE_INTEGER)?;
        to_js(&self.inner.run(n, &JsClock))
    }

    /// The final move now (`"left" | "hold" | "right"`), under the tactic's final-move
    /// rule, ties broken at random.
    #[wasm_bindgen(unchecked_return_type = "Maneuver")]
    pub fn best(&mut self) -> String {
        let stats = self.inner.root_stats();
        final_move(&stats, self.player, self.inner.config(), &mut self.rng)
    }

    /// Moves the root to the child of the joint maneuver actually flown (tree reuse,
    /// exact statistics of that child kept); `false` when that child was never
    /// expanded, in which case the search starts afresh from the new position.
    pub fn advance(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a2: JsValue,
    ) -> Result<bool, JsValue> {
        let [m1, m2] = joint_of(&a1, &a2)?;
        Ok(self.inner.advance(m1.index(), m2.index()))
    }

    /// Replaces the search's random stream (one fresh seed per decision of a reused
    /// tree).
    pub fn reseed(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<(), JsValue> {
        let seed = seed_arg(&seed)?;
        self.inner.reseed(seed);
        self.rng = Rng::stream(seed, streams::FINAL_MOVE);
        Ok(())
    }

    /// The search report (marginals, root value matrix, Nash strategy, principal line).
    #[wasm_bindgen(unchecked_return_type = "SearchReport")]
    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.report())
    }

    /// A bounded snapshot of the top of the tree, breadth-first: `{ nodes: [{ parent,
    /// a1, a2, depth, visits, ended, value, terminal, children, hiddenChildren,
    /// hiddenVisits }], iterations, treeNodes, maxDepth, rootVisits, limits }`.
    /// `limits` (all optional): `{ maxNodes (default 2,000, at most 20,000),
    /// minVisits, maxDepth }`; what they leave out is counted in the parent's
    /// `hiddenChildren` and `hiddenVisits`. Its cost is bounded by `maxNodes`, so a
    /// worker can post one with every progress message of its `run` loop.
    #[wasm_bindgen(js_name = treeSnapshot, unchecked_return_type = "TreeSnapshot")]
    pub fn tree_snapshot(&self, limits: Option<TreeLimitsArg>) -> Result<JsValue, JsValue> {
        to_js_via_json(&self.snapshot(limits)?)
    }

    /// The same snapshot as `treeSnapshot`, packed into one `Float64Array` (a header of
    /// 8 numbers, then 11 per node): what a worker posts, for `mergeTreeSnapshots` to
    /// merge and unpack on the page at the cost of a copy.
    #[wasm_bindgen(js_name = treeSnapshotPacked)]
    pub fn tree_snapshot_packed(
        &self,
        limits: Option<TreeLimitsArg>,
    ) -> Result<js_sys::Float64Array, JsValue> {
        Ok(js_sys::Float64Array::from(
            &self.snapshot(limits)?.pack()[..],
        ))
    }

    /// The tree snapshot under `limits` (the default ones when left out).
    fn snapshot(
        &self,
        limits: Option<TreeLimitsArg>,
    ) -> Result<crate::search::TreeSnapshot, JsValue> {
        let limits: Option<crate::search::TreeLimits> = from_js("limits", given(limits))?;
        self.inner
            .tree_snapshot(&limits.unwrap_or_default())
            .map_err(|e| js_err(e.within("limits")))
    }

    /// The node reached by the joint maneuvers of `path` (`[a1, a2]` indices, 0 = left,
    /// 1 = hold, 2 = right; `[]` is the root), opened: `{ path, depth, visits, ended,
    /// value, terminal, policy, players, matrix, jointVisits, nash, stats }` where
    /// `players[p]` is player p + 1's marginal table (per maneuver `visits`, `mean`,
    /// the policy's `score` and its terms: UCB's `exploration` (and UCB1-Tuned's
    /// `variance`), Thompson's `alpha` and `beta`, EXP3's `weight` and `probability`,
    /// regret matching's `regret`, `probability` and `average`), `matrix` player 1's
    /// mean value of each joint child and `nash` its Nash solution. `preview(path)` of
    /// the searched engagement flies the node's line. A path that leads to no expanded
    /// node is refused at its first bad step (`path[k]`).
    #[wasm_bindgen(js_name = nodeDetail, unchecked_return_type = "NodeDetail")]
    pub fn node_detail(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] path: JsValue,
    ) -> Result<JsValue, JsValue> {
        let path: Vec<[usize; 2]> = from_js("path", path)?;
        to_js(&self.inner.node_detail(&path).map_err(js_err)?)
    }

    /// Runs exactly one more iteration, the search's own, and returns what it did
    /// phase by phase (the paper's Algorithm 1): `{ iteration, selection, expansion,
    /// unexpanded, playout, backup, line }`. `selection` is the path down the tree
    /// (per level both players' chosen maneuvers, the scores they chose among and
    /// their probabilities), `expansion` the node added (none at a terminal state or
    /// at the node budget or memory ceiling, then `unexpanded` is the joint maneuver
    /// played out from), `playout` the `K_sim` states flown (`actions`, shaped
    /// `rewards`, the `discounted` sums and the normalised `value` backed up),
    /// `backup` both players' marginal of the chosen maneuver before and after at each
    /// node from the deepest up. `line` is the selection's joint maneuvers then the
    /// playout's: `Engagement.preview(line)` flies it as a ghost track. The budget does
    /// not stop it; a terminal root is refused.
    #[wasm_bindgen(js_name = iterateTraced, unchecked_return_type = "IterationTrace")]
    pub fn iterate_traced(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.iterate_traced().map_err(js_err)?)
    }

    /// This search's report merged with `other` (a report of a search of the same
    /// position, e.g. from another worker): statistics add, views are recomputed.
    #[wasm_bindgen(unchecked_return_type = "SearchReport")]
    pub fn merge(
        &self,
        #[wasm_bindgen(unchecked_param_type = "SearchReport")] other: JsValue,
    ) -> Result<JsValue, JsValue> {
        let other = report_of("other", other)?;
        let mut mine = self.inner.report();
        mine.merge(&other, self.inner.config()).map_err(js_err)?;
        to_js(&mine)
    }
}

thread_local! {
    /// The memory ceiling of every search tree this instance builds, MiB, once a pool
    /// gave its worker a share of the page's (`setTreeMemoryCeiling`).
    static TREE_CEILING_MB: core::cell::Cell<Option<u32>> = const { core::cell::Cell::new(None) };
}

/// A search configuration within this instance's tree ceiling.
fn within_page(config: SearchConfig) -> SearchConfig {
    super::page::within_ceiling(config, TREE_CEILING_MB.with(core::cell::Cell::get))
}

/// A tactic within this instance's tree ceiling (only search tactics have a tree).
fn within_tree_ceiling(t: Tactic) -> Tactic {
    match t {
        Tactic::Smcts(config) => Tactic::Smcts(within_page(config)),
        other => other,
    }
}

/// The bounds of a page's pool of `workers` workers (clamped to `[1, maxWorkers]`):
/// `{ workers, maxWorkers, pageMemoryMb, treeMemoryMb, keepMemoryMb }`. Every worker
/// gives its instance `treeMemoryMb` (`setTreeMemoryCeiling`), so that the page's
/// search trees hold at most `pageMemoryMb` together however many workers it runs; a
/// worker that keeps more than `keepMemoryMb` beyond a fresh instance's memory once
/// its work is given back is replaced (wasm memory never shrinks).
#[wasm_bindgen(js_name = poolLimits, unchecked_return_type = "PoolLimits")]
pub fn pool_limits(
    #[wasm_bindgen(unchecked_param_type = "number")] workers: JsValue,
) -> Result<JsValue, JsValue> {
    let n = integer_of("workers", &workers, 1, MAX_SAFE_INTEGER)?;
    to_js(&super::page::pool_limits(
        u32::try_from(n).unwrap_or(u32::MAX),
    ))
}

/// Caps the memory of every search tree this instance builds from now on at `mb` MiB
/// (a tactic's own `memory-mb` applies when it is lower): a worker's share of its
/// page's memory (`poolLimits(n).treeMemoryMb`).
#[wasm_bindgen(js_name = setTreeMemoryCeiling)]
pub fn set_tree_memory_ceiling(
    #[wasm_bindgen(unchecked_param_type = "number")] mb: JsValue,
) -> Result<(), JsValue> {
    let r = SearchConfig::MEMORY_MB;
    let mb = integer_of("mb", &mb, r.min as u64, r.max as u64)?;
    TREE_CEILING_MB.with(|c| c.set(Some(mb as u32)));
    Ok(())
}

/// The Goofspiel widget's game and the computer's search from its attributes
/// (`{ cards, returns, p2 }`, each a string, `null` or left out), read and checked by
/// the core: `{ spec, cards, tactic, maxCards, maxIterations, maxTimeMs }`, or the
/// refusal naming the attribute (`cards`, `returns`, `p2`, `p2.iterations`). The game
/// is Goofspiel with the point cards in descending order, 5 cards and the point
/// difference unless said otherwise, at most `maxCards`; the computer's tactic is a
/// game search tactic (as `GameMatch.search` reads it) within `maxIterations` and
/// `maxTimeMs` a turn.
#[wasm_bindgen(js_name = goofspielWidget, unchecked_return_type = "WidgetGame")]
pub fn goofspiel_widget(
    #[wasm_bindgen(unchecked_param_type = "WidgetAttributes")] attributes: JsValue,
) -> Result<JsValue, JsValue> {
    let a: Option<super::page::WidgetAttributes> = from_js("attributes", attributes)?;
    to_js(&super::page::goofspiel_widget(&a.unwrap_or_default()).map_err(js_err)?)
}

/// A study from JS, its search tactics within this instance's tree ceiling.
fn study_of(v: JsValue) -> Result<crate::study::StudyConfig, JsValue> {
    let mut cfg = api::study(&json_of("study", &v)?).map_err(js_err)?;
    cfg.tactics = cfg.tactics.map(within_tree_ceiling);
    Ok(cfg)
}

/// Most games one `runGames` call plays: its results stay a few MB.
pub const MAX_GAMES_PER_CALL: u32 = 100_000;

/// Plays games `[from, to)` of a study (a worker's slice) and returns their results.
/// `study`: `{ case?: "I" | "II" | "III" | "IV", p1?, p2?, aircraft1?, aircraft2?,
/// winSet?, shaping?, check?, initialConditions?, kGame?, games, seed? }`; at most
/// [`MAX_GAMES_PER_CALL`] games a call. `heartbeat`, if given, is called at least every
/// few hundred ms of work (between search chunks and games) so that a watchdog can tell
/// a long game from a hung one. Results do not depend on how a study is sliced: game
/// seeds derive from (seed, game index).
#[wasm_bindgen(js_name = runGames, unchecked_return_type = "GameResult[]")]
pub fn run_games(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] from: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] to: JsValue,
    heartbeat: Option<HeartbeatArg>,
) -> Result<JsValue, JsValue> {
    let heartbeat = given(heartbeat);
    let cfg = study_of(study)?;
    let games = u64::from(cfg.games);
    let from = integer_of("from", &from, 0, games)? as u32;
    let to = integer_of("to", &to, u64::from(from), games)? as u32;
    if to - from > MAX_GAMES_PER_CALL {
        return Err(fail_value(
            "to - from",
            to - from,
            &format!("at most {MAX_GAMES_PER_CALL} games a call"),
        ));
    }
    let _beat = Heartbeat::set("heartbeat", heartbeat)?;
    let game = cfg.validate().map_err(js_err)?;
    let results: Result<Vec<_>, _> = (from..to)
        .map(|g| {
            beat();
            crate::study::play_game_with_clock(&cfg, &game, g, &|| Box::new(JsClock))
        })
        .collect();
    to_js(&results.map_err(js_err)?)
}

/// The full trajectory of game `index` of a study, for replaying it: `{ frames,
/// frameStride, maneuvers, outcome, winTime, initial }` where `frames` is a
/// `Float64Array` laid out as `Engagement.snapshot()` (from the initial state to the
/// end) and `maneuvers` the joint maneuvers flown. Every substep is a frame
/// (`frameStride` 1) unless the game could fly more than 200,000 substeps; then every
/// `frameStride`-th substep and the last one. Bit-identical to the game `runGames`
/// played. `heartbeat` as in `runGames`.
#[wasm_bindgen(js_name = replayGame, unchecked_return_type = "GameReplay")]
pub fn replay_game(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] index: JsValue,
    heartbeat: Option<HeartbeatArg>,
) -> Result<JsValue, JsValue> {
    let heartbeat = given(heartbeat);
    let cfg = study_of(study)?;
    let index = integer_of("index", &index, 0, u64::from(cfg.games) - 1)? as u32;
    let _beat = Heartbeat::set("heartbeat", heartbeat)?;
    let rec = crate::study::replay_frames(&cfg, index, &|| Box::new(JsClock)).map_err(js_err)?;
    /// A replay without its frames (added as a `Float64Array`).
    #[derive(Serialize, tsify::Tsify)]
    #[serde(rename_all = "camelCase")]
    struct GameReplayData {
        #[tsify(type = "[Maneuver, Maneuver][]")]
        maneuvers: Vec<[&'static str; 2]>,
        #[tsify(type = "FinalOutcome")]
        outcome: crate::runner::Outcome,
        win_time: Option<f64>,
        initial: [AircraftState; 2],
        frame_stride: u32,
    }
    let out = to_js(&GameReplayData {
        maneuvers: rec
            .maneuvers
            .iter()
            .map(|[a, b]| [a.name(), b.name()])
            .collect(),
        outcome: rec.outcome,
        win_time: rec.win_time,
        initial: rec.initial.aircraft,
        frame_stride: rec.stride,
    })?;
    let dt = cfg.aircraft[0].dt;
    let mut flat = Vec::with_capacity(rec.frames.len() * SNAPSHOT_STRIDE);
    for (tick, s) in &rec.frames {
        flat.push(f64::from(*tick) * dt);
        for a in s {
            flat.extend_from_slice(&[a.x, a.y, a.heading, a.bank]);
        }
    }
    js_sys::Reflect::set(
        &out,
        &"frames".into(),
        &js_sys::Float64Array::from(&flat[..]),
    )
    .map_err(|_| js_sys::Error::new("replay: cannot build the result"))?;
    Ok(out)
}

/// Game results (the concatenated outputs of `runGames`) as CSV: one row per game with
/// the initial states, the same file `dogfight study --csv` writes.
#[wasm_bindgen(js_name = studyCsv)]
pub fn study_csv(
    #[wasm_bindgen(unchecked_param_type = "GameResult[]")] results: JsValue,
) -> Result<String, JsValue> {
    let r: Vec<crate::study::GameResult> = from_js("results", results)?;
    Ok(crate::study::to_csv(&r))
}

/// Counts, shares with Wilson 95% intervals and mean times to win of game results (the
/// concatenated outputs of `runGames`).
#[wasm_bindgen(unchecked_return_type = "Summary")]
pub fn summarize(
    #[wasm_bindgen(unchecked_param_type = "GameResult[]")] results: JsValue,
) -> Result<JsValue, JsValue> {
    let r: Vec<crate::study::GameResult> = from_js("results", results)?;
    to_js(&crate::study::summarize(&r))
}

// --- Matrix mode (the hands-on matrix games of the playground's matrix tab) ---

/// The matrix games of the teaching pages, in picker order: `{ key, label, rows,
/// cols, matrix, note }[]`, `matrix` the row player's payoffs (the column player gets
/// their negative).
#[wasm_bindgen(js_name = matrixPresets, unchecked_return_type = "MatrixPreset[]")]
pub fn matrix_presets() -> Result<JsValue, JsValue> {
    to_js(&crate::search::matrix::PRESETS)
}

#[wasm_bindgen(typescript_custom_section)]
const MATRIX_PRESET_TS: &'static str = r#"
/** A matrix game of `matrixPresets()`: row-player payoffs, action names, a teaching note. */
export interface MatrixPreset { key: string; label: string; rows: string[]; cols: string[]; matrix: number[][]; note: string; }
"#;

#[wasm_bindgen]
impl Engagement {
    /// What MG or MG-k reasons from for `player` here: `{ matrix, strategy, value }`
    /// (the 3 x 3 payoff matrix from `player`'s side, rows its maneuvers left, hold,
    /// right; its maxmin mixed strategy; the matrix's value), or `null` for any other
    /// tactic and once the engagement is over (a win or the draw after `kGame`).
    #[wasm_bindgen(js_name = mgReasoning, unchecked_return_type = "MgReasoning | null")]
    pub fn mg_reasoning(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
    ) -> Result<JsValue, JsValue> {
        let p = player_of(&player)?;
        let t = tactic_of(tactic)?;
        match self.m.mg_reasoning(&t, p) {
            Some(r) => to_js(&r),
            None => Ok(JsValue::NULL),
        }
    }
}

/// A game spec (`"goofspiel:cards=5"`, `"oshi-zumo:coins=10,size=3,min-bid=1"`) from
/// a JS value, parsed by the core.
fn game_spec_of(v: &JsValue) -> Result<crate::games::GameSpec, JsValue> {
    string_of("spec", v)?.parse().map_err(js_err)
}

/// A game search's configuration from a tactic string, as `dogfight game` reads it
/// (the games' defaults first), a time budget allowed: the wasm has a clock.
fn game_search_config_of(v: &JsValue) -> Result<SearchConfig, JsValue> {
    crate::games::searched::search_config_timed("tactic", &string_of("tactic", v)?).map_err(js_err)
}

/// What `gameSearch` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
struct GameSearchResult {
    /// The canonical spec.
    spec: String,
    /// The search's canonical tactic, every option spelled out.
    tactic: String,
    /// Iterations run.
    iterations: u64,
    /// Tree nodes below the root.
    nodes: u64,
    /// Did the tree stop growing at its memory ceiling?
    ceiling_reached: bool,
    /// NashConv of the strategy the search leaves (its mean strategy at every tree
    /// node, uniform off the tree), by exact best response.
    nash_conv: f64,
    /// NashConv / 2.
    exploitability: f64,
}

/// Searches a game from its initial state with a search `tactic` string (as
/// `GameMatch.search` reads it), seeded by `seed`, and measures the strategy it leaves
/// exactly: `{ spec, tactic, iterations, nodes, ceilingReached, nashConv,
/// exploitability }`, the numbers of `dogfight game exploitability SPEC --policy
/// TACTIC`. The best response is bounded as `solveGame`.
#[wasm_bindgen(js_name = gameSearch, unchecked_return_type = "GameSearchResult")]
pub fn game_search(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] tactic: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
) -> Result<JsValue, JsValue> {
    struct Measure(SearchConfig, u64);
    impl crate::games::GameVisitor for Measure {
        type Output = crate::Result<(u64, u64, bool, crate::games::NashConv)>;
        fn visit<G: crate::games::ExactGame>(self, game: &G) -> Self::Output {
            use crate::games::searched::{game_search, search_nash_conv};
            let mut search = game_search(game, &self.0, self.1)?;
            search.complete(&JsClock)?;
            let nc = search_nash_conv(&search)?;
            Ok((
                search.iterations(),
                search.nodes_below_root(),
                search.ceiling_reached(),
                nc,
            ))
        }
    }
    let spec = game_spec_of(&spec)?;
    let config = within_page(game_search_config_of(&tactic)?);
    let seed = seed_arg(&seed)?;
    let (iterations, nodes, ceiling_reached, nc) =
        spec.visit(Measure(config, seed)).map_err(js_err)?;
    to_js(&GameSearchResult {
        spec: spec.to_string(),
        tactic: crate::tactics::Tactic::Smcts(config).name(),
        iterations,
        nodes,
        ceiling_reached,
        nash_conv: nc.nash_conv,
        exploitability: nc.exploitability(),
    })
}

/// What `solveGame` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
struct GameSolution {
    /// The canonical spec, every option spelled out.
    spec: String,
    /// The game's value to player 1.
    value: f64,
    /// Non-terminal game-tree nodes (histories) per depth, as numbers (exact up to
    /// 2^53; larger counts are rounded).
    nodes_per_depth: Vec<f64>,
    /// Those of them whose stage game has no pure saddle point.
    no_saddle_per_depth: Vec<f64>,
    /// Distinct non-terminal states solved.
    states: usize,
}

/// Solves a game exactly by backward induction: `spec` is a game spec string.
/// Returns `{ spec, value, nodesPerDepth, noSaddlePerDepth, states }`. Refused (a
/// `DogfightError` with path `game`) when the game has more than a million distinct
/// states or needs more than the solver's work or visit limits (a few seconds):
/// Goofspiel(5) takes about a millisecond, Oshi-Zumo(10, 3, 1) well under a second.
#[wasm_bindgen(js_name = solveGame, unchecked_return_type = "GameSolution")]
pub fn solve_game(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
) -> Result<JsValue, JsValue> {
    struct Solve;
    impl crate::games::GameVisitor for Solve {
        type Output = crate::Result<(f64, Vec<u128>, Vec<u128>, usize)>;
        fn visit<G: crate::games::ExactGame>(self, game: &G) -> Self::Output {
            let s = crate::games::solve(game)?;
            let states = s.states();
            Ok((s.value, s.nodes_per_depth, s.no_saddle_per_depth, states))
        }
    }
    let spec = game_spec_of(&spec)?;
    let (value, nodes, no_saddle, states) = spec.visit(Solve).map_err(js_err)?;
    let numbers = |v: Vec<u128>| v.into_iter().map(|n| n as f64).collect();
    to_js(&GameSolution {
        spec: spec.to_string(),
        value,
        nodes_per_depth: numbers(nodes),
        no_saddle_per_depth: numbers(no_saddle),
        states,
    })
}

/// What `exploitability` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
struct GameExploitability {
    /// Both players' best-response gains summed (OpenSpiel's `nash_conv`).
    nash_conv: f64,
    /// NashConv / 2.
    exploitability: f64,
}

/// NashConv and exploitability (NashConv / 2) of a strategy in a game, by exact best
/// response: `policy` is `"uniform"`, `"first"` (each player's first action) or
/// `"solved"` (the exact solution's). Bounded as `solveGame`.
#[wasm_bindgen(unchecked_return_type = "GameExploitability")]
pub fn exploitability(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"uniform\" | \"first\" | \"solved\"")] policy: JsValue,
) -> Result<JsValue, JsValue> {
    use crate::games::exact::Baseline;
    struct Measure(Baseline);
    impl crate::games::GameVisitor for Measure {
        type Output = crate::Result<crate::games::NashConv>;
        fn visit<G: crate::games::ExactGame>(self, game: &G) -> Self::Output {
            use crate::games::exact;
            // One boxed strategy type, so that the best response is compiled once per
            // game rather than once per baseline (the .wasm stays within its budget).
            type Strategy<'a, S> = Box<dyn FnMut(&S) -> [Vec<f64>; 2] + 'a>;
            let solution;
            let strategy: Strategy<'_, G::State> = match self.0 {
                Baseline::Uniform => Box::new(exact::uniform(game)),
                Baseline::First => Box::new(exact::first_action(game)),
                Baseline::Solved => {
                    solution = crate::games::solve(game)?;
                    Box::new(exact::solved(game, &solution))
                }
            };
            exact::nash_conv(game, strategy)
        }
    }
    let spec = game_spec_of(&spec)?;
    let name = string_of("policy", &policy)?;
    let baseline = Baseline::from_name(&name).ok_or_else(|| {
        fail_value(
            "policy",
            format!("{:?}", crate::error::excerpt(&name)),
            &format!("must be one of {}", Baseline::NAMES.join(", ")),
        )
    })?;
    let nc = spec.visit(Measure(baseline)).map_err(js_err)?;
    to_js(&GameExploitability {
        nash_conv: nc.nash_conv,
        exploitability: nc.exploitability(),
    })
}

/// A match of any game spec, played joint action by joint action, with the exact
/// solution at hand (solved once, on the first `value()` or `solution()`) and the
/// search to choose a player's move: the browser's Goofspiel mode.
#[wasm_bindgen]
pub struct GameMatch {
    inner: Box<dyn crate::games::session::GameSession>,
}

#[wasm_bindgen]
impl GameMatch {
    /// A match of `spec` (a game spec string) from the game's initial state.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    ) -> Result<GameMatch, JsValue> {
        Ok(GameMatch {
            inner: crate::games::session::new_session(&game_spec_of(&spec)?),
        })
    }

    /// Where the match stands: `{ spec, turn, terminal, actions: [p1, p2] (each
    /// `{ index, name }`), position (Goofspiel: `{ game, pointCard, pointCardsLater,
    /// hands }`), tricks, points, result }`.
    #[wasm_bindgen(unchecked_return_type = "SessionState")]
    pub fn state(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.state())
    }

    /// Plays player 1's action `a1` and player 2's `a2` (indices into
    /// `state().actions`) at once; returns the new state.
    #[wasm_bindgen(unchecked_return_type = "SessionState")]
    pub fn play(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] a2: JsValue,
    ) -> Result<JsValue, JsValue> {
        let max = crate::game::MAX_ACTIONS as u64 - 1;
        let a1 = integer_of("a1", &a1, 0, max)? as usize;
        let a2 = integer_of("a2", &a2, 0, max)? as usize;
        self.inner.play(a1, a2).map_err(js_err)?;
        self.state()
    }

    /// The exact value to player 1 of the current position (its return at the end).
    pub fn value(&mut self) -> Result<f64, JsValue> {
        self.inner.value().map_err(js_err)
    }

    /// The solved stage game of the current position: `{ value, row, col, matrix }`
    /// (both players' Nash mixed strategies by action index, and each joint action's
    /// successor value); `null` once the match is over.
    #[wasm_bindgen(unchecked_return_type = "StageView | null")]
    pub fn solution(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.solution().map_err(js_err)?)
    }

    /// Searches the current position for `player` (1 or 2) with a search `tactic`
    /// string read as `dogfight game` reads it, over the games' defaults (random
    /// playouts to the end without discount, the mixed final move):
    /// `"smcts:policy=rm,iterations=5000"`; a time budget (`time-ms=`) reads
    /// `performance.now()`. Seeded by `seed`: `{ player, action, name, report }`, the
    /// report's action names those of the position. `heartbeat`, if given, is called
    /// at least every few hundred ms of the search (as in `runGames`).
    #[wasm_bindgen(unchecked_return_type = "SessionSearch")]
    pub fn search(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] tactic: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        heartbeat: Option<HeartbeatArg>,
    ) -> Result<JsValue, JsValue> {
        let heartbeat = given(heartbeat);
        let player = player_of(&player)?;
        let config = within_page(game_search_config_of(&tactic)?);
        let seed = seed_arg(&seed)?;
        let _beat = Heartbeat::set("heartbeat", heartbeat)?;
        let r = self
            .inner
            .search(player, config, seed, &JsClock)
            .map_err(js_err)?;
        to_js(&r)
    }
}

/// The core's verdict on a whole study, playing nothing: returns its number of games,
/// or throws what `runGames` would throw for it (lets a page check a study before
/// handing its slices to workers).
#[wasm_bindgen(js_name = checkStudy)]
pub fn check_study(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
) -> Result<u32, JsValue> {
    let cfg = study_of(study)?;
    cfg.validate().map_err(js_err)?;
    Ok(cfg.games)
}
