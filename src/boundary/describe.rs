//! What a page needs to know about the engine, from the engine itself: every tactic,
//! every SMCTS option with its aliases, defaults, range and help, every field of an
//! engagement and a study with its range, unit and help, the paper's presets and cases.
//! The ranges are the very [`Range`] constants validation checks, the aliases the very
//! tables the parsers read, so a form built from this description cannot disagree with
//! the core (`describe()` in the wasm API; pure, tested natively).

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::{Value, json};

use crate::engine::search::options::{self, ChoiceSpec, OPTIONS, OptionValue};
use crate::engine::search::{Budget, DEFAULT_MEMORY_MB, SearchConfig, SelectionPolicy};
use crate::error::Range;
use crate::model::aircraft::{AircraftParams, AircraftState};
use crate::model::rules::{Rules, Shaping, TerminalCheck, WinSet};
use crate::play::engagement::K_GAME;
use crate::play::runner::{InitialConditions, K_GAME_PAPER};
use crate::play::study::{Case, GAMES};
use crate::play::tactics::Tactic;

/// [`describe`]'s result as JSON, what the wasm `describe()` returns: generated from
/// it, and held to it by `tests/it/describe.rs` (`DOGFIGHT_BLESS=1 cargo test --test
/// it describe::` writes it anew).
pub const DESCRIPTION_JSON: &str = include_str!("description.json");

pub use crate::play::explain::SNAPSHOT_STRIDE;

/// What the evaluation of a position is ([`crate::play::evaluation`]).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct EvaluationInfo {
    /// What it is, in words (a chart's label).
    pub label: &'static str,
    /// Maneuvers of look-ahead.
    pub depth: u8,
    /// A change between two maneuvers larger than this is a swing (a key moment).
    pub swing: f64,
}

/// The whole description.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Description {
    /// The crate version.
    pub version: &'static str,
    /// Numbers per frame of snapshots, previews and replays.
    pub snapshot_stride: usize,
    /// Where aircraft 1's and aircraft 2's `x, y, heading, bank` begin in a frame of
    /// snapshots (the frame's time is its first number).
    pub frame_aircraft: [usize; 2],
    /// Every tactic, in menu order.
    pub tactics: Vec<TacticInfo>,
    /// Every SMCTS option, in the canonical order of tactic names.
    pub search_options: Vec<OptionInfo>,
    /// What a page says of each selection policy (menus, legends, a selection step).
    pub policies: Vec<PolicyLabel>,
    /// One aircraft's parameters (`aircraft1`, `aircraft2`).
    pub aircraft: Vec<FieldInfo>,
    /// A start (`start1`, `start2`).
    pub start: Vec<FieldInfo>,
    /// The win set (`rules.winSet`).
    pub win_set: Vec<FieldInfo>,
    /// Numbers per frame of `frameGeometry()`: `t, range, bearing1, angleOff1,
    /// bearing2, angleOff2, inWinSet1, inWinSet2`.
    pub geometry_stride: usize,
    /// The three win conditions, in the order `explainOutcome()` gives them.
    pub win_conditions: Vec<ConditionInfo>,
    /// The evaluation of a position (`Engagement.evaluation()`, the move list's).
    pub evaluation: EvaluationInfo,
    /// Reward shaping (`rules.shaping`).
    pub shaping: Vec<FieldInfo>,
    /// When wins are checked (`rules.check`).
    pub check: Vec<Choice>,
    /// The distribution of drawn starts (`initialConditions`).
    pub initial_conditions: Vec<FieldInfo>,
    /// An engagement's other fields (`seed`, `kGame`).
    pub engagement: Vec<FieldInfo>,
    /// A study's own fields (`games`, `seed`, `kGame`).
    pub study: Vec<FieldInfo>,
    /// Most games a page's study plays (the core takes more natively: `study.games`).
    pub study_games_max: u32,
    /// The paper's presets.
    pub presets: Presets,
    /// The paper's cases (Table 3).
    pub cases: Vec<CaseInfo>,
    /// The base of links into the repository's files (the package's repository, its
    /// main branch): a comparison's `doc` is relative to it.
    pub docs_base: String,
    /// The matrix games' editor (the playground's matrix tab, the matrix widget).
    pub matrix: MatrixInfo,
}

/// What a matrix editor may hold and how its searches are seeded.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MatrixInfo {
    /// Fewest rows (and columns) of an edited game.
    pub min_actions: usize,
    /// Most rows (and columns): the solver's limit.
    pub max_actions: usize,
    /// The searches' seed.
    pub seed: FieldInfo,
}

/// A tactic.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TacticInfo {
    /// Its name (`"smcts-m"`).
    pub name: &'static str,
    /// A short label (`"SMCTS-M"`).
    pub label: &'static str,
    /// Whether it searches (and so takes the search options).
    pub search: bool,
    /// The playout its name stands for (search tactics).
    pub playout: Option<&'static str>,
    /// One line of help.
    pub help: &'static str,
}

/// What a page says of one selection policy.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PolicyLabel {
    /// The policy's name (`"rm"`).
    pub value: &'static str,
    /// Its name in a menu of its own (`"Regret matching plus (RM+)"`).
    pub label: &'static str,
    /// Its short name in legends and beside other options (`"RM+"`).
    pub short: &'static str,
    /// What its per-action score is, in a view of one selection.
    pub score: &'static str,
    /// How the score becomes the action.
    pub rule: &'static str,
    /// Whether the action is drawn at random from the scores.
    pub random: bool,
}

/// One value of a choice.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Choice {
    /// The value, as the core writes it.
    pub value: &'static str,
    /// Other spellings the core reads.
    pub aliases: &'static [&'static str],
    /// A label for menus.
    pub label: &'static str,
    /// One line of help.
    pub help: &'static str,
}

/// One SMCTS option.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct OptionInfo {
    /// The key in a tactic string (`time-ms`).
    pub key: &'static str,
    /// The key in a tactic object (`timeMs`).
    pub js_key: String,
    /// Other keys the core reads.
    pub aliases: &'static [&'static str],
    /// `"choice"`, `"number"`, `"integer"` or `"boolean"`.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(type = "\"choice\" | \"number\" | \"integer\" | \"boolean\"")
    )]
    pub kind: &'static str,
    /// The values of a choice.
    pub choices: Vec<Choice>,
    /// The allowed interval of a number.
    pub range: Option<Range>,
    /// The default (the paper's SMCTS-M, or `null`: not set).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "OptionValue"))]
    pub default: Value,
    /// Defaults that depend on another option's value (`c` is 1 under `policy` =
    /// `ucb1-tuned`).
    pub defaults: Vec<DependentDefault>,
    /// The option applies only while another option has one of these values.
    pub when: BTreeMap<&'static str, Vec<&'static str>>,
    /// A group for layout.
    pub group: &'static str,
    /// A label.
    pub label: &'static str,
    /// Its unit (empty when none).
    pub unit: &'static str,
    /// One line of help.
    pub help: &'static str,
}

/// An option's default while another option has a given value.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DependentDefault {
    /// The other option's key (`policy`).
    pub option: &'static str,
    /// Its value (`ucb1-tuned`).
    pub value: &'static str,
    /// This option's default then.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "OptionValue"))]
    pub default: Value,
}

/// One numeric field of a configuration.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FieldInfo {
    /// The key within its object, as JS spells it (`rollRate`).
    pub key: &'static str,
    /// A label.
    pub label: &'static str,
    /// The core's unit (`m/s`, `rad/s`, `rad`, `s`, `m`, or empty).
    pub unit: &'static str,
    /// True for an angle (the core's unit is radians; a page may show degrees).
    pub angle: bool,
    /// The allowed interval (the core may check more: `dMax > dMin`, a bank within the
    /// aircraft's limit).
    pub range: Range,
    /// The paper's value.
    pub default: f64,
    /// One line of help.
    pub help: &'static str,
}

/// One of the three win conditions of a win set.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ConditionInfo {
    /// `range`, `bearing` or `angleOff`.
    pub key: &'static str,
    /// Its name in words with its symbol (`bearing ψ`).
    pub label: &'static str,
    /// The core's unit (`m` or `rad`).
    pub unit: &'static str,
    /// True for an angle (a page may show degrees).
    pub angle: bool,
    /// The keys of the `winSet` fields it is measured against (strict limits).
    pub limits: Vec<&'static str>,
}

/// The paper's presets.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Presets {
    /// Table 1's aircraft.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<AircraftParams>"))]
    pub aircraft: AircraftParams,
    /// Cases III-IV's slow-rolling aircraft.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<AircraftParams>"))]
    pub slow_roll: AircraftParams,
    /// The paper's rules.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<Rules>"))]
    pub rules: Rules,
    /// The paper's SMCTS-M.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<SearchConfig>"))]
    pub smcts_m: SearchConfig,
    /// The paper's game length.
    pub k_game: u32,
    /// The default memory ceiling of a tree, MiB.
    pub memory_mb: u32,
    /// A search next to the paper's, big enough for a tree deeper than the root.
    pub bigger_search: SearchPreset,
}

/// A search budget a page offers next to the paper's.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SearchPreset {
    /// The button's words: "Bigger search: 2,000 iterations".
    pub label: String,
    /// The preset as a tactic string (the paper's SMCTS-M with this budget); its budget
    /// options are what a page sets.
    pub tactic: String,
    /// The preset's configuration.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<SearchConfig>"))]
    pub config: SearchConfig,
    /// What it is for, and what the paper's `M_tree = 9` means next to it.
    pub note: String,
}

/// Most games a page's study plays: the page keeps every game's result for its table,
/// replays and exports (a few MB at this size); the CLI takes up to `GAMES`.
pub const PAGE_STUDY_GAMES: u32 = 100_000;

/// The bigger search's iterations: enough for a tree several levels deep (with the
/// paper's matrix playouts, in well under a second).
pub const BIGGER_SEARCH_ITERATIONS: u64 = 2_000;

/// The bigger search preset (see [`SearchPreset`]).
pub fn bigger_search() -> SearchPreset {
    let config = SearchConfig {
        budget: Budget {
            nodes: None,
            iterations: Some(BIGGER_SEARCH_ITERATIONS),
            time_ms: None,
        },
        ..SearchConfig::PAPER_M
    };
    let n = crate::play::explain::group_digits(BIGGER_SEARCH_ITERATIONS);
    SearchPreset {
        label: format!("Bigger search: {n} iterations"),
        tactic: Tactic::Smcts(config).name(),
        config,
        note: format!(
            "The paper\u{2019}s M_tree = 9 caps the tree at exactly the root\u{2019}s \
             3 \u{d7} 3 joint actions: its tree is one level deep. Any budget set here \
             replaces that cap; {n} iterations grow a tree several levels deep."
        ),
    }
}

/// One of the paper's cases.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CaseInfo {
    /// `"I"` to `"IV"`.
    pub name: &'static str,
    /// Its menu label (`"Case III: SMCTS-M vs MG, red rolls slower"`).
    pub label: String,
    /// Both tactics' names.
    pub tactics: [String; 2],
    /// Both aircraft.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(type = "[Required<AircraftParams>, Required<AircraftParams>]")
    )]
    pub aircraft: [AircraftParams; 2],
    /// What the paper reports.
    pub finding: &'static str,
}

/// A case's menu label from its tactics and aircraft: "Case III: SMCTS-M vs MG, red
/// rolls slower".
fn case_label(name: &str, tactics: &[Tactic; 2], aircraft: &[AircraftParams; 2]) -> String {
    let label = |t: &Tactic| {
        let n = t.name();
        crate::play::tactics::TACTICS
            .iter()
            .find(|k| k.name == n)
            .map_or(n.clone(), |k| k.label.to_string())
    };
    let [blue, red] = crate::play::explain::PLAYER_NAMES;
    let slower = match aircraft[0].roll_rate.total_cmp(&aircraft[1].roll_rate) {
        core::cmp::Ordering::Less => format!(", {blue} rolls slower"),
        core::cmp::Ordering::Greater => format!(", {red} rolls slower"),
        core::cmp::Ordering::Equal => String::new(),
    };
    format!(
        "Case {name}: {} vs {}{slower}",
        label(&tactics[0]),
        label(&tactics[1])
    )
}

fn field(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    range: Range,
    default: f64,
    help: &'static str,
) -> FieldInfo {
    FieldInfo {
        key,
        label,
        unit,
        angle: unit.starts_with("rad"),
        range,
        default,
        help,
    }
}

/// `text` in camelCase: each of `separators` dropped and the letter after it upper
/// case (`roll_rate` is `rollRate`).
pub fn camel_case(text: &str, separators: &[char]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut upper = false;
    for c in text.chars() {
        if separators.contains(&c) {
            upper = true;
        } else if upper {
            out.push(c.to_ascii_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// The tactic-string key of a tactic-object key: `timeMs` is `time-ms`.
pub fn kebab_case(key: &str) -> String {
    let mut out = String::with_capacity(key.len() + 2);
    for c in key.chars() {
        if c.is_ascii_uppercase() {
            out.push('-');
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// The tactic-object key of a tactic-string key: `time-ms` is `timeMs`.
pub fn js_key(key: &str) -> String {
    camel_case(key, &['-', '_'])
}

/// A choice of the option table as the description lists it.
fn choice(c: &ChoiceSpec) -> Choice {
    Choice {
        value: c.value,
        aliases: c.aliases,
        label: c.label,
        help: c.help,
    }
}

/// One option value as JSON.
fn json_of(v: Option<OptionValue>) -> Value {
    match v {
        None => Value::Null,
        Some(OptionValue::Text(t)) => json!(t),
        Some(OptionValue::Number(x)) => json!(x),
        Some(OptionValue::Integer(n)) => json!(n),
        Some(OptionValue::Bool(b)) => json!(b),
    }
}

/// The value of one SMCTS option in `c`, as a tactic object holds it (`null`: not set,
/// or not applicable to the current policy, playout or final move).
pub fn option_value(c: &SearchConfig, key: &str) -> Value {
    json_of(options::option(key).and_then(|o| (o.get)(c)))
}

/// Every row of the option table, as the description lists it.
fn search_options() -> Vec<OptionInfo> {
    OPTIONS
        .iter()
        .map(|o| {
            let dependence = options::dependence(o);
            let mut when = BTreeMap::new();
            let mut defaults = Vec::new();
            if let Some((on, under)) = &dependence {
                when.insert(*on, under.iter().map(|(v, _)| *v).collect());
                defaults = under
                    .iter()
                    .map(|(value, d)| DependentDefault {
                        option: on,
                        value,
                        default: json_of(Some(*d)),
                    })
                    .collect();
            }
            OptionInfo {
                key: o.key,
                js_key: js_key(o.key),
                aliases: o.aliases,
                kind: o.kind.name(),
                choices: (o.choices)().iter().map(choice).collect(),
                range: o.range,
                default: json_of(options::default_of(o)),
                defaults,
                when,
                group: o.group,
                label: o.label,
                unit: o.unit,
                help: o.help,
            }
        })
        .collect()
}

/// What a page says of each selection policy, in the order of `SelectionPolicy::ALL`.
fn policies() -> Vec<PolicyLabel> {
    SelectionPolicy::ALL
        .iter()
        .map(|(p, _)| {
            let i = options::policy_info(p);
            PolicyLabel {
                value: p.name(),
                label: i.label,
                short: i.short,
                score: i.score,
                rule: i.rule,
                random: i.random,
            }
        })
        .collect()
}

/// The TypeScript declarations of tactic names and tactic objects, generated from the
/// tactic and option tables (`src/boundary/tactics.d.ts` holds them for the wasm
/// module's declarations; `tests/describe.rs` holds the file to this).
pub fn typescript() -> String {
    use crate::engine::search::options::OptionKind;
    let names: Vec<String> = crate::play::tactics::TACTICS
        .iter()
        .map(|t| format!("\"{}\"", t.name))
        .collect();
    let mut out = String::from(
        "// Generated from the tactic and option tables (src/play/tactics.rs,\n\
         // src/engine/search/options.rs) by `describe::typescript()`: do not edit.\n\
         // `DOGFIGHT_BLESS=1 cargo test --test describe` writes it anew.\n\n",
    );
    out +=
        "/** A tactic's name, optionally with options: \"smcts-m:policy=rm,iterations=500\". */\n";
    out += &format!(
        "export type TacticName = {} | (string & {{}});\n\n",
        names.join(" | ")
    );
    out += "/** A tactic as an object: its kind and any SMCTS options by their object keys. */\n";
    out += "export interface TacticOptions {\n";
    out += "  /** The tactic's name (\"smcts-m\"). */\n  kind: TacticName;\n";
    for o in &OPTIONS {
        let ty = match o.kind {
            OptionKind::Choice => {
                let v: Vec<String> = (o.choices)()
                    .iter()
                    .map(|c| format!("\"{}\"", c.value))
                    .collect();
                v.join(" | ")
            }
            OptionKind::Number | OptionKind::Integer => "number".into(),
            OptionKind::Boolean => "boolean".into(),
        };
        out += &format!(
            "  /** {}: {} */\n  {}?: {ty};\n",
            o.label,
            o.help,
            js_key(o.key)
        );
    }
    out += "}\n";
    out
}

/// The description of everything a page needs (what `describe()` returns).
pub fn describe() -> Description {
    let p = AircraftParams::PAPER;
    let w = WinSet::PAPER;
    let sh = Shaping::PAPER;
    let ic = InitialConditions::DEFAULT;
    let tactics = crate::play::tactics::TACTICS
        .iter()
        .map(|k| {
            let playout = match k.tactic {
                Tactic::Smcts(c) => Some(c.playout.name()),
                _ => None,
            };
            TacticInfo {
                name: k.name,
                label: k.label,
                search: playout.is_some(),
                playout,
                help: k.help,
            }
        })
        .collect();
    Description {
        version: env!("CARGO_PKG_VERSION"),
        snapshot_stride: SNAPSHOT_STRIDE,
        frame_aircraft: crate::play::explain::FRAME_AIRCRAFT,
        tactics,
        search_options: search_options(),
        policies: policies(),
        aircraft: vec![
            field(
                "speed",
                "Speed",
                "m/s",
                AircraftParams::SPEED,
                p.speed,
                "Constant airspeed (the paper's 2.5 m/s).",
            ),
            field(
                "rollRate",
                "Roll rate",
                "rad/s",
                AircraftParams::ROLL_RATE,
                p.roll_rate,
                "How fast the bank changes (the paper's 45 deg/s; 22.5 deg/s in Cases III-IV).",
            ),
            field(
                "bankMax",
                "Bank limit",
                "rad",
                AircraftParams::BANK_MAX,
                p.bank_max,
                "Largest bank angle (the paper's 23 deg).",
            ),
            field(
                "dt",
                "Time step",
                "s",
                AircraftParams::DT,
                p.dt,
                "Integration step (the paper's 0.05 s).",
            ),
            field(
                "substeps",
                "Substeps",
                "",
                AircraftParams::SUBSTEPS,
                f64::from(p.substeps),
                "Integration steps per maneuver (the paper's 20: one maneuver is 1 s).",
            ),
        ],
        start: vec![
            field(
                "x",
                "North",
                "m",
                AircraftState::POSITION,
                0.0,
                "Start position, north.",
            ),
            field(
                "y",
                "East",
                "m",
                AircraftState::POSITION,
                0.0,
                "Start position, east.",
            ),
            field(
                "heading",
                "Heading",
                "rad",
                AircraftState::HEADING,
                0.0,
                "Start heading, clockwise from north.",
            ),
            field(
                "bank",
                "Bank",
                "rad",
                AircraftState::bank_range(p.bank_max),
                0.0,
                "Start bank, within the aircraft's bank limit.",
            ),
        ],
        win_set: vec![
            field(
                "dMin",
                "Least range",
                "m",
                WinSet::DISTANCE,
                w.d_min,
                "The win needs the range above this (the paper's 0.1 m).",
            ),
            field(
                "dMax",
                "Greatest range",
                "m",
                WinSet::DISTANCE.above(0.0),
                w.d_max,
                "The win needs the range below this (the paper's 3 m); above the least range.",
            ),
            field(
                "bearingMax",
                "Bearing limit",
                "rad",
                WinSet::ANGLE,
                w.bearing_max,
                "The win needs the bearing (the other aircraft off the nose) below this (the paper's 30 deg).",
            ),
            field(
                "angleOffMax",
                "Angle-off limit",
                "rad",
                WinSet::ANGLE,
                w.angle_off_max,
                "The win needs the angle-off (the difference of headings) below this (the paper's 60 deg); with the bearing limit at most 180 deg.",
            ),
        ],
        geometry_stride: crate::play::explain::GEOMETRY_STRIDE,
        evaluation: EvaluationInfo {
            label: crate::play::evaluation::EVALUATION_LABEL,
            depth: crate::play::evaluation::EVALUATION_DEPTH,
            swing: crate::play::evaluation::SWING,
        },
        win_conditions: crate::play::explain::CONDITIONS
            .iter()
            .map(|&(key, label, limits)| ConditionInfo {
                key,
                label,
                unit: if key == "range" { "m" } else { "rad" },
                angle: key != "range",
                limits: limits.to_vec(),
            })
            .collect(),
        shaping: vec![
            field(
                "weight",
                "Weight w",
                "",
                Shaping::WEIGHT,
                sh.weight,
                "Weight of the terminal reward against the shaping term (the paper's 0.5).",
            ),
            field(
                "dNom",
                "Nominal range",
                "m",
                Shaping::D_NOM,
                sh.d_nom,
                "The range the shaping term prefers (the paper's 2 m).",
            ),
            field(
                "rD",
                "Range scale",
                "m",
                Shaping::R_D,
                sh.r_d,
                "How fast the shaping term falls off away from the nominal range (the paper's 18 m).",
            ),
        ],
        check: vec![
            Choice {
                value: "substep",
                aliases: &[],
                label: "After every substep",
                help: "Wins are checked after every integration substep, so a pass through the win zone counts.",
            },
            Choice {
                value: "decision",
                aliases: &[],
                label: "Between maneuvers only",
                help: "Wins are checked only at the end of each maneuver, as the paper's game states are.",
            },
        ],
        initial_conditions: vec![
            field(
                "halfWidth",
                "Start square half-width",
                "m",
                InitialConditions::HALF_WIDTH,
                ic.half_width,
                "Drawn starts are uniform in a square this far from the centre each way (the paper's 2.5 m).",
            ),
            field(
                "bank",
                "Start bank",
                "rad",
                InitialConditions::BANK,
                ic.bank,
                "The bank of both drawn starts.",
            ),
        ],
        engagement: vec![
            field(
                "seed",
                "Seed",
                "",
                crate::input::SEED,
                0.0,
                "Seeds the drawn start and both tactics' random streams.",
            ),
            field(
                "kGame",
                "Game length K_game",
                "maneuvers",
                K_GAME,
                f64::from(K_GAME_PAPER),
                "Maneuvers before a draw (the paper's 70).",
            ),
        ],
        study: vec![
            field(
                "games",
                "Games M_s",
                "",
                GAMES,
                100.0,
                "Games played; every draw of starts is played twice, the second time swapped.",
            ),
            field(
                "seed",
                "Seed",
                "",
                crate::input::SEED,
                0.0,
                "Seeds every game (results do not depend on threads or order).",
            ),
            field(
                "kGame",
                "Game length K_game",
                "maneuvers",
                K_GAME,
                f64::from(K_GAME_PAPER),
                "Maneuvers before a draw (the paper's 70).",
            ),
        ],
        study_games_max: PAGE_STUDY_GAMES,
        matrix: MatrixInfo {
            min_actions: crate::games::matrix_search::EDITOR_MIN_ACTIONS,
            max_actions: crate::engine::solver::MAX_ACTIONS,
            seed: field(
                "seed",
                "Seed",
                "",
                crate::input::SEED,
                crate::games::matrix_search::DEFAULT_SEED as f64,
                "Seeds every search of the game (the same seed, the same paths).",
            ),
        },
        presets: Presets {
            aircraft: AircraftParams::PAPER,
            slow_roll: AircraftParams::PAPER_SLOW_ROLL,
            rules: Rules::PAPER,
            smcts_m: SearchConfig::PAPER_M,
            k_game: K_GAME_PAPER,
            memory_mb: DEFAULT_MEMORY_MB,
            bigger_search: bigger_search(),
        },
        cases: Case::ALL
            .iter()
            .map(|c| {
                let cfg = c.config(100, 0, TerminalCheck::Substep);
                CaseInfo {
                    name: c.name(),
                    label: case_label(c.name(), &cfg.tactics, &cfg.aircraft),
                    tactics: cfg.tactics.map(|t| t.name()),
                    aircraft: cfg.aircraft,
                    finding: c.paper_finding(),
                }
            })
            .collect(),
        docs_base: format!("{}/blob/main/", env!("CARGO_PKG_REPOSITORY")),
    }
}

/// A tactic in its canonical parsed form: what a page reads instead of parsing tactic
/// strings itself.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ParsedTactic {
    /// The canonical name (`"smcts-m:policy=rm,explore=0.02,..."`).
    pub name: String,
    /// The kind (`"smcts-m"`, `"mg2"`).
    pub kind: String,
    /// Whether it searches.
    pub search: bool,
    /// Every search option's value by its object key (`timeMs`), `null` where not set
    /// or not applicable; empty for other tactics.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(type = "Partial<Record<keyof TacticOptions, OptionValue>>")
    )]
    pub options: BTreeMap<String, Value>,
    /// The options of `name` after its `:` as `[key, value]` pairs (tactic-string keys,
    /// empty for a preset): the fewest that read back to the tactic, what a link writes.
    pub short_pairs: Vec<(String, String)>,
}

/// The canonical parsed form of `t`.
pub fn parse_tactic(t: &Tactic) -> ParsedTactic {
    let name = t.name();
    let kind = name.split(':').next().unwrap_or(&name).to_string();
    let options = match t {
        Tactic::Smcts(c) => OPTIONS
            .iter()
            .map(|o| (js_key(o.key), json_of((o.get)(c))))
            .collect(),
        _ => BTreeMap::new(),
    };
    ParsedTactic {
        name,
        kind,
        search: t.is_search(),
        options,
        short_pairs: t
            .option_pairs()
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
    }
}
