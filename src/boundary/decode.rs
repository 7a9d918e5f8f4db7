//! Decoding the configurations that JavaScript (or any JSON) gives: engagements,
//! tactics, studies, matrix searches. Pure and platform-free, so the WebAssembly
//! bindings stay thin and the decoding can be fuzzed natively.
//!
//! Every decoder takes JSON text. Unknown fields are refused, and an error names the
//! dotted path of the offending field (`config.rules.check: unknown variant ...`);
//! values are then validated by the core, whose errors name the field and the rule.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::engine::rng::Rng;
use crate::engine::search::SearchConfig;
use crate::error::{Error, Result};
use crate::model::aircraft::{AircraftParams, AircraftState};
use crate::model::dogfight::{Dogfight, DogfightState};
use crate::model::rules::{Rules, Shaping, TerminalCheck, WinSet};
use crate::play::runner::{InitialConditions, K_GAME_PAPER, streams};
use crate::play::tactics::Tactic;

pub use crate::input::{MAX_SEED, SEED, decode, whole_number};

/// Where an aircraft starts: position (m), heading and bank (rad).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct Start {
    /// North, m.
    pub x: f64,
    /// East, m.
    pub y: f64,
    /// Heading, rad.
    pub heading: f64,
    /// Bank, rad.
    pub bank: f64,
}

/// An engagement's configuration; every field is optional and defaults to the paper.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct EngagementConfig {
    /// Aircraft 1's parameters.
    pub aircraft1: AircraftParams,
    /// Aircraft 2's parameters.
    pub aircraft2: AircraftParams,
    /// Win set, check mode, shaping.
    pub rules: Rules,
    /// Aircraft 1's start (with `start2`; else drawn from `seed`).
    pub start1: Option<Start>,
    /// Aircraft 2's start.
    pub start2: Option<Start>,
    /// Seed of the initial draw and the tactics' random streams.
    pub seed: f64,
    /// The distribution of drawn starts.
    pub initial_conditions: InitialConditions,
    /// Game length, maneuvers.
    pub k_game: u32,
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

/// A validated engagement ready to play.
#[derive(Clone, Debug)]
pub struct EngagementSetup {
    /// The game.
    pub game: Dogfight,
    /// Its initial state.
    pub initial: DogfightState,
    /// Game length, maneuvers.
    pub k_game: u32,
    /// The seed.
    pub seed: u64,
}

/// Decodes and validates an engagement configuration (`null` or `{}` is the paper's).
pub fn engagement(json: &str) -> Result<EngagementSetup> {
    let cfg: EngagementConfig = if json.trim() == "null" {
        EngagementConfig::default()
    } else {
        decode("config", json)?
    };
    crate::play::engagement::check_k_game("kGame", cfg.k_game)?;
    let game = Dogfight::new([cfg.aircraft1, cfg.aircraft2], cfg.rules)?;
    let seed = whole_number("seed", cfg.seed)?;
    let initial = match (cfg.start1, cfg.start2) {
        (Some(a), Some(b)) => {
            let p = game.aircraft();
            let s1 = AircraftState::new(a.x, a.y, a.heading, a.bank, &p[0]);
            let s2 = AircraftState::new(b.x, b.y, b.heading, b.bank, &p[1]);
            game.initial_state(s1, s2)?
        }
        (None, None) => cfg
            .initial_conditions
            .draw(&game, &mut Rng::stream(seed, streams::INITIAL))?,
        _ => {
            return Err(Error::Inconsistent {
                field: "start1/start2".into(),
                rule: "give both or neither".into(),
            });
        }
    };
    Ok(EngagementSetup {
        game,
        initial,
        k_game: cfg.k_game,
        seed,
    })
}

/// Just enough of a JSON value for tactic options (strings, numbers, booleans).
#[derive(Deserialize)]
#[serde(untagged)]
enum OptionValue {
    Bool(bool),
    Num(f64),
    Str(String),
}

impl OptionValue {
    fn text(&self) -> String {
        match self {
            OptionValue::Bool(b) => b.to_string(),
            OptionValue::Num(x) => x.to_string(),
            OptionValue::Str(s) => s.clone(),
        }
    }
}

/// A tactic from JSON: a name (`"smcts-m:policy=rm"`) or an object `{ kind, ...options }`
/// whose camelCase keys are the tactic options (`timeMs` is `time-ms`).
pub fn tactic(json: &str) -> Result<Tactic> {
    if let Ok(name) = serde_json::from_str::<String>(json) {
        return name.parse();
    }
    let map: BTreeMap<String, OptionValue> = decode("tactic", json)?;
    let kind = match map.get("kind") {
        Some(OptionValue::Str(s)) => s.clone(),
        _ => {
            return Err(Error::Inconsistent {
                field: "tactic".into(),
                rule: "must be a name or an object with a string `kind`".into(),
            });
        }
    };
    let mut t: Tactic = kind.parse()?;
    // An object's keys have no order: apply them in the parser's, where a policy comes
    // before its parameters, a playout before its epsilon, a final move before its width.
    let rank = |k: &str| {
        let key = crate::boundary::describe::kebab_case(k);
        crate::engine::search::options::OPTIONS
            .iter()
            .position(|o| o.key == key || o.aliases.contains(&key.as_str()))
            .unwrap_or(usize::MAX)
    };
    let mut keys: Vec<&String> = map.keys().filter(|k| *k != "kind").collect();
    keys.sort_by_key(|k| rank(k));
    // Two spellings of one option (`timeMs` and `time-ms`) are a repeated key, refused
    // as in a tactic string.
    let mut seen: Vec<String> = Vec::new();
    for k in keys {
        let v = &map[k];
        let key = crate::boundary::describe::kebab_case(k);
        let canonical = crate::engine::search::options::canonical_key(&key);
        if seen.contains(&canonical) {
            return Err(Error::repeated(k.as_str()));
        }
        seen.push(canonical);
        // Errors name the key as JS wrote it (`timeMs`, not `time-ms`).
        t = t
            .with_option(&key, &v.text())
            .map_err(|e| e.with_field(k))?;
    }
    Ok(t)
}

/// A study as JS gives it: a paper case or a custom setup.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct StudyConfig {
    #[serde(default)]
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(type = "\"I\" | \"II\" | \"III\" | \"IV\"")
    )]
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
    win_set: Option<WinSet>,
    #[serde(default)]
    shaping: Option<Shaping>,
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(type = "TerminalCheck"))]
    check: Option<String>,
    #[serde(default)]
    initial_conditions: Option<InitialConditions>,
    #[serde(default)]
    k_game: Option<u32>,
    games: u32,
    #[serde(default)]
    seed: f64,
}

/// Decodes and validates a study: `{ case?: "I" | "II" | "III" | "IV", p1?, p2?,
/// aircraft1?, aircraft2?, winSet?, shaping?, check?, initialConditions?, kGame?, games,
/// seed? }`.
pub fn study(json: &str) -> Result<crate::play::study::StudyConfig> {
    let d: StudyConfig = decode("study", json)?;
    let check: TerminalCheck = match &d.check {
        Some(c) => c.parse()?,
        None => TerminalCheck::Substep,
    };
    let seed = whole_number("seed", d.seed)?;
    let named = |field: &str, t: &Option<String>| -> Result<Option<Tactic>> {
        t.as_deref()
            .map(|t| t.parse().map_err(|e: Error| e.within(field)))
            .transpose()
    };
    let tactics = [named("p1", &d.p1)?, named("p2", &d.p2)?];
    let mut cfg =
        crate::play::study::StudyConfig::named(d.case.as_deref(), tactics, d.games, seed, check)?;
    if let Some(a) = d.aircraft1 {
        cfg.aircraft[0] = a;
    }
    if let Some(a) = d.aircraft2 {
        cfg.aircraft[1] = a;
    }
    if let Some(w) = d.win_set {
        cfg.rules.win_set = w;
    }
    if let Some(sh) = d.shaping {
        cfg.rules.shaping = sh;
    }
    if let Some(i) = d.initial_conditions {
        cfg.initial = i;
    }
    if let Some(k) = d.k_game {
        cfg.k_game = k;
    }
    cfg.validate()?;
    Ok(cfg)
}

/// Options of a matrix search: `{ policy?, explore?, ties?, iterations?, final?, seed? }`
/// (regret matching with its own exploration, 100,000 iterations, mixed final move,
/// seed 0 by default; `explore` is gamma for EXP3 / regret matching and c for UCB1 /
/// UCB1-Tuned, `ties` UCB1 / UCB1-Tuned's tie window).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
struct MatrixSearchOptions {
    policy: String,
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    explore: Option<f64>,
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    ties: Option<f64>,
    iterations: f64,
    #[serde(rename = "final")]
    final_move: String,
    seed: f64,
}

impl Default for MatrixSearchOptions {
    fn default() -> Self {
        MatrixSearchOptions {
            policy: "rm".into(),
            explore: None,
            ties: None,
            iterations: 100_000.0,
            final_move: "mixed".into(),
            seed: 0.0,
        }
    }
}

/// Decodes a matrix (`number[][]`) and matrix-search options (`null` for defaults):
/// the rows, the search configuration and the seed.
pub fn matrix_search(matrix: &str, options: &str) -> Result<(Vec<Vec<f64>>, SearchConfig, u64)> {
    let rows: Vec<Vec<f64>> = decode("matrix", matrix)?;
    let o: MatrixSearchOptions = if options.trim() == "null" {
        MatrixSearchOptions::default()
    } else {
        decode("options", options)?
    };
    let iterations = whole_number("iterations", o.iterations)?;
    let config = crate::games::matrix_search::config(
        &o.policy,
        o.explore,
        o.ties,
        &o.final_move,
        iterations,
    )?;
    Ok((rows, config, whole_number("seed", o.seed)?))
}
