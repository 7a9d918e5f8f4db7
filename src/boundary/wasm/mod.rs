//! WebAssembly bindings: thin wrappers over the core, nothing else, one file per
//! concern (errors, engagement, search, study, games); here what they all share:
//! marshalling, the clock and heartbeat, seeds, the description.
//!
//! This is the only module that uses `wasm-bindgen`. Every input from JS is decoded
//! with serde and validated by the core; errors become JS `Error`s whose message names
//! the field and the rule, and no input can panic (a panic would kill the instance).
//! Angles are radians, lengths metres, times seconds, as in the core.

use serde::Serialize;
use wasm_bindgen::prelude::*;

mod engagement;
mod errors;
mod games;
mod search;
mod study;

pub use engagement::*;
pub use errors::*;
pub use games::*;
pub use search::*;
pub use study::*;

use crate::boundary::decode;
use crate::engine::game::Player;
use crate::engine::rng::Rng;
use crate::engine::search::{Clock, SearchConfig};
use crate::model::aircraft::{AircraftState, Maneuver};
use crate::model::dogfight::Dogfight;
use crate::play::engagement::Match;
use crate::play::runner::streams;
use crate::play::tactics::Tactic;

/// The TypeScript types that no tsify derive writes: those no Rust type stands for,
/// and the mixed solution (generic in Rust, over the solver's fixed-size strategies and
/// vectors, and in JS always arrays); every other type of the declarations is generated
/// from the Rust types (tsify derives on the core's types).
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
/** A zero-sum game solved in mixed strategies: its value to the row player (who
 * maximises) and both players' optimal strategies, by action index. */
export interface MixedSolution { value: number; row: number[]; col: number[]; }
/** The Nash solution of a search's root value matrix (value for player 1, normalised). */
export type NashReport = MixedSolution;
/** What `solveMatrixGame` gives. */
export type MatrixSolution = MixedSolution;
"#;

/// `TacticName` and `TacticOptions`, generated from the tactic and option tables
/// (`describe::typescript()`; `tests/it/describe.rs` holds the file to it).
#[wasm_bindgen(typescript_custom_section)]
const TACTIC_TYPES: &'static str = include_str!("../tactics.d.ts");

/// Installs the panic hook (when the `console_error_panic_hook` feature is on) once,
/// when the module is instantiated. Private: the glue calls it, no user does.
#[wasm_bindgen(start, private)]
fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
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
    decode::decode(field, &json_of(field, &v)?).map_err(js_err)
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

thread_local! {
    /// The joint maneuvers the game in play has flown, while `runGames` plays one: what
    /// its heartbeat is called with.
    static FLOWN: core::cell::Cell<Option<u32>> = const { core::cell::Cell::new(None) };
}

/// Calls the heartbeat if one is set and it last beat at least [`HEARTBEAT_MS`] ago,
/// with the maneuvers the game in play has flown when a study plays one.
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
        let _ = match FLOWN.get() {
            Some(k) => f.call1(&JsValue::NULL, &JsValue::from(k)),
            None => f.call0(&JsValue::NULL),
        };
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
        FLOWN.set(None);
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

/// A seed from a JS value: an integer in [0, 2^53 - 1].
fn seed_arg(v: &JsValue) -> Result<u64, JsValue> {
    integer_of("seed", v, 0, crate::boundary::decode::MAX_SEED)
}

/// JavaScript's `Number.MAX_SAFE_INTEGER`.
const MAX_SAFE_INTEGER: u64 = (1 << 53) - 1;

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
    let d = js_sys::JSON::parse(crate::boundary::describe::DESCRIPTION_JSON)?;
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
                &f64::from(crate::engine::search::MAX_MEMORY_MB).into(),
            )?;
        }
    }
    Ok(d)
}
