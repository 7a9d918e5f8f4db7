//! What a page needs to know about the engine, from the engine itself: every tactic,
//! every SMCTS option with its aliases, defaults, range and help, every field of an
//! engagement and a study with its range, unit and help, the paper's presets and cases.
//! The ranges are the very [`Range`] constants validation checks, the aliases the very
//! tables the parsers read, so a form built from this description cannot disagree with
//! the core (`describe()` in the wasm API; pure, tested natively).

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::{Value, json};

use crate::aircraft::{AircraftParams, AircraftState};
use crate::engagement::K_GAME;
use crate::error::Range;
use crate::rules::{Discount, Rules, Shaping, TerminalCheck, WinSet};
use crate::runner::{InitialConditions, K_GAME_PAPER};
use crate::search::{
    Budget, DEFAULT_MEMORY_MB, FinalMove, PlayoutPolicy, SearchConfig, SelectionPolicy,
};
use crate::study::{Case, GAMES};
use crate::tactics::{OPTION_KEYS, Tactic};

/// [`describe`]'s result as JSON, what the wasm `describe()` returns: generated from
/// it, and held to it by `tests/it/describe.rs` (`DOGFIGHT_BLESS=1 cargo test --test
/// it describe::` writes it anew).
pub const DESCRIPTION_JSON: &str = include_str!("description.json");

pub use crate::explain::SNAPSHOT_STRIDE;

/// The whole description.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Description {
    /// The crate version.
    pub version: &'static str,
    /// Numbers per frame of snapshots, previews and replays.
    pub snapshot_stride: usize,
    /// Every tactic, in menu order.
    pub tactics: Vec<TacticInfo>,
    /// Every SMCTS option, in the canonical order of tactic names.
    pub search_options: Vec<OptionInfo>,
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
    /// The paper's presets.
    pub presets: Presets,
    /// The paper's cases (Table 3).
    pub cases: Vec<CaseInfo>,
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
    let n = crate::explain::group_digits(BIGGER_SEARCH_ITERATIONS);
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

const TACTICS: [(&str, &str, &str); 10] = [
    (
        "hold",
        "Hold",
        "Never rolls: keeps its bank (a fixed turn or a straight line).",
    ),
    (
        "random",
        "Random",
        "Picks left, hold or right uniformly at random.",
    ),
    (
        "greedy",
        "Greedy",
        "Best shaped reward one maneuver ahead, the other aircraft held still.",
    ),
    (
        "mg",
        "MG",
        "The paper's one-step matrix game, solved exactly; samples its maxmin strategy.",
    ),
    (
        "mg2",
        "MG-2",
        "Two-step recursive matrix game (9^2 leaves per decision).",
    ),
    (
        "mg3",
        "MG-3",
        "Three-step recursive matrix game (9^3 leaves per decision).",
    ),
    (
        "smcts",
        "SMCTS",
        "Simultaneous-move MCTS with random playouts.",
    ),
    (
        "smcts-g",
        "SMCTS-G",
        "Simultaneous-move MCTS with greedy playouts.",
    ),
    (
        "smcts-m",
        "SMCTS-M",
        "Simultaneous-move MCTS with matrix-game playouts (the paper).",
    ),
    (
        "smcts-eg",
        "SMCTS-EG",
        "Simultaneous-move MCTS with epsilon-greedy playouts.",
    ),
];

/// The menu of one alias table (`SelectionPolicy::ALL` and the like): each value as the
/// core writes it, the spellings it also reads, and its label and help.
fn choices<T>(
    all: &[(T, &'static [&'static str])],
    name: impl Fn(&T) -> &'static str,
    label: fn(&T) -> (&'static str, &'static str),
) -> Vec<Choice> {
    all.iter()
        .map(|(v, aliases)| {
            let (label, help) = label(v);
            Choice {
                value: name(v),
                aliases,
                label,
                help,
            }
        })
        .collect()
}

fn policy_label(p: &SelectionPolicy) -> (&'static str, &'static str) {
    match p {
        SelectionPolicy::Ucb1 { .. } => (
            "UCB1",
            "The mean plus c times an exploration bonus (DUCT; the paper's).",
        ),
        SelectionPolicy::Thompson { .. } => (
            "Thompson sampling",
            "Each action scored by a draw from a Beta posterior of its mean.",
        ),
        SelectionPolicy::Ucb1Tuned { .. } => (
            "UCB1-Tuned",
            "UCB1 with the bonus scaled by each action's observed variance.",
        ),
        // This project's variants, named as such: neither is the published algorithm.
        SelectionPolicy::Exp3 { .. } => (
            "EXP3-VR",
            "This project's variance-reduced EXP3: exponential weights of importance-weighted rewards, each action with a running-mean baseline.",
        ),
        SelectionPolicy::RegretMatching { .. } => (
            "RM+",
            "This project's regret matching plus: samples in proportion to positive, baseline-corrected regrets; its t-weighted average strategy converges to a Nash equilibrium.",
        ),
    }
}

fn playout_label(p: &PlayoutPolicy) -> (&'static str, &'static str) {
    match p {
        PlayoutPolicy::Random => ("Random", "Both aircraft maneuver at random (SMCTS)."),
        PlayoutPolicy::EpsilonGreedy { .. } => (
            "Epsilon-greedy",
            "Greedy, but a random maneuver with probability epsilon.",
        ),
        PlayoutPolicy::Greedy => (
            "Greedy",
            "Each aircraft takes the best shaped reward one maneuver ahead (SMCTS-G).",
        ),
        PlayoutPolicy::Matrix => (
            "Matrix game",
            "Each aircraft samples the one-step matrix game's maxmin strategy (SMCTS-M).",
        ),
    }
}

fn final_label(f: &FinalMove) -> (&'static str, &'static str) {
    match f {
        FinalMove::Max => (
            "Max child",
            "The action with the highest mean (the paper's).",
        ),
        FinalMove::Robust => ("Robust child", "The most visited action."),
        FinalMove::RobustMax => (
            "Robust-max child",
            "An action both best and most visited; the search goes on until there is one.",
        ),
        FinalMove::Secure { .. } => (
            "Secure child",
            "The highest lower confidence bound, q - a / sqrt(n).",
        ),
        FinalMove::Mixed => (
            "Mixed (visit counts)",
            "A sample from the visits (EXP3 without its exploration; regret matching's average).",
        ),
        FinalMove::Nash => (
            "Nash of root matrix",
            "A sample from the Nash strategy of the root's joint-action values.",
        ),
    }
}

/// The value of one SMCTS option in `c`, as a tactic object holds it (`null`: not set,
/// or not applicable to the current policy, playout or final move).
pub fn option_value(c: &SearchConfig, key: &str) -> Value {
    match key {
        "policy" => json!(c.policy.name()),
        "c" => match c.policy {
            SelectionPolicy::Ucb1 { c, .. } | SelectionPolicy::Ucb1Tuned { c, .. } => json!(c),
            _ => Value::Null,
        },
        "ties" => match c.policy {
            SelectionPolicy::Ucb1 { ties, .. } | SelectionPolicy::Ucb1Tuned { ties, .. } => {
                json!(ties)
            }
            _ => Value::Null,
        },
        "c1" | "c2" => match c.policy {
            SelectionPolicy::Thompson { c1, c2 } => json!(if key == "c1" { c1 } else { c2 }),
            _ => Value::Null,
        },
        "explore" => match c.policy {
            SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } => {
                json!(gamma)
            }
            _ => Value::Null,
        },
        "playout" => json!(c.playout.name()),
        "epsilon" => match c.playout {
            PlayoutPolicy::EpsilonGreedy { epsilon } => json!(epsilon),
            _ => Value::Null,
        },
        "final" => json!(c.final_move.name()),
        "a" => match c.final_move {
            FinalMove::Secure { a } => json!(a),
            _ => Value::Null,
        },
        "iterations" => json!(c.budget.iterations),
        "time-ms" => json!(c.budget.time_ms),
        "nodes" => json!(c.budget.nodes),
        "discount" => json!(c.discount.gamma),
        "horizon" => json!(c.discount.horizon),
        "reuse" => json!(c.reuse),
        "memory-mb" => json!(c.memory_mb),
        _ => Value::Null,
    }
}

fn search_options() -> Vec<OptionInfo> {
    let paper = SearchConfig::PAPER_M;
    let mut out = Vec::new();
    for (key, aliases) in OPTION_KEYS {
        let mut o = OptionInfo {
            key,
            js_key: js_key(key),
            aliases,
            kind: "number",
            choices: Vec::new(),
            range: None,
            default: option_value(&paper, key),
            defaults: Vec::new(),
            when: BTreeMap::new(),
            group: "",
            label: "",
            unit: "",
            help: "",
        };
        let per_policy = |k: &str| -> Vec<(&'static str, Value)> {
            SelectionPolicy::ALL
                .iter()
                .map(|(p, _)| {
                    let cfg = SearchConfig {
                        policy: *p,
                        ..paper
                    };
                    (p.name(), option_value(&cfg, k))
                })
                .filter(|(_, v)| !v.is_null())
                .collect()
        };
        let policies_with =
            |k: &str| -> Vec<&'static str> { per_policy(k).into_iter().map(|(p, _)| p).collect() };
        match key {
            "policy" => {
                o.kind = "choice";
                o.choices = choices(&SelectionPolicy::ALL, |p| p.name(), policy_label);
                (o.group, o.label) = ("policy", "Selection policy");
                o.help = "How each player picks its action at a tree node from its own statistics (the paper: UCB1).";
            }
            "c" | "ties" | "c1" | "c2" | "explore" => {
                o.range = Some(match key {
                    "c" => SelectionPolicy::C,
                    "ties" => SelectionPolicy::TIES,
                    "explore" => SelectionPolicy::EXPLORE,
                    _ => SelectionPolicy::PRIOR,
                });
                o.defaults = per_policy(key)
                    .into_iter()
                    .map(|(value, default)| DependentDefault {
                        option: "policy",
                        value,
                        default,
                    })
                    .collect();
                o.when.insert("policy", policies_with(key));
                o.group = "policy";
                (o.label, o.help) = match key {
                    "c" => (
                        "Exploration c",
                        "UCB1's exploration constant on rewards in [0, 1] (the paper's 0.2); UCB1-Tuned's multiplier (1).",
                    ),
                    "ties" => (
                        "Tie window",
                        "UCB1 and UCB1-Tuned: actions whose index is within this of the best (rewards in [0, 1]) count as tied and one is drawn at random; 0, the paper's, breaks only exact ties.",
                    ),
                    "c1" => (
                        "Prior c1",
                        "First Beta prior parameter of Thompson sampling.",
                    ),
                    "c2" => (
                        "Prior c2",
                        "Second Beta prior parameter of Thompson sampling.",
                    ),
                    _ => (
                        "Exploration gamma",
                        "Probability of a uniformly random action mixed into EXP3 or regret matching.",
                    ),
                };
            }
            "playout" => {
                o.kind = "choice";
                o.choices = choices(&PlayoutPolicy::ALL, |p| p.name(), playout_label);
                (o.group, o.label) = ("playout", "Playout");
                o.help = "How a playout picks moves; it also names the kind (smcts, smcts-eg, smcts-g, smcts-m).";
            }
            "epsilon" => {
                o.range = Some(PlayoutPolicy::EPSILON);
                o.default = json!(0.1);
                o.when.insert("playout", vec!["epsilon-greedy"]);
                (o.group, o.label) = ("playout", "Epsilon");
                o.help = "Probability of a random move instead of the greedy one in a playout.";
            }
            "final" => {
                o.kind = "choice";
                o.choices = choices(&FinalMove::ALL, |f| f.name(), final_label);
                (o.group, o.label) = ("final", "Final move");
                o.help = "How the root's statistics become the move (the paper: max child).";
            }
            "a" => {
                o.range = Some(FinalMove::SECURE_A);
                o.default = json!(1.0);
                o.when.insert("final", vec!["secure"]);
                (o.group, o.label) = ("final", "Secure width a");
                o.help = "The secure child maximises q - a / sqrt(n).";
            }
            "iterations" => {
                o.kind = "integer";
                o.range = Some(Budget::ITERATIONS);
                (o.group, o.label) = ("budget", "Iterations");
                o.help = "Iteration budget per decision (empty: not set).";
            }
            "time-ms" => {
                o.range = Some(Budget::TIME_MS);
                (o.group, o.label, o.unit) = ("budget", "Time", "ms");
                o.help = "Wall-time budget per decision (empty: not set); results then depend on the machine.";
            }
            "nodes" => {
                o.kind = "integer";
                o.range = Some(Budget::NODES);
                (o.group, o.label) = ("budget", "Nodes (M_tree)");
                o.help = "Tree size cap below the root. With every budget empty the paper's M_tree = 9 applies; setting any budget replaces it.";
            }
            "discount" => {
                o.range = Some(Discount::GAMMA);
                (o.group, o.label) = ("discount", "Discount gamma");
                o.help = "Playout discount per maneuver (the paper's 0.8).";
            }
            "horizon" => {
                o.kind = "integer";
                o.range = Some(Discount::HORIZON);
                (o.group, o.label, o.unit) = ("discount", "Horizon K_sim", "maneuvers");
                o.help = "Playout length (the paper's 10).";
            }
            "reuse" => {
                o.kind = "boolean";
                (o.group, o.label) = ("reuse", "Reuse tree");
                o.help = "Keep the subtree of the joint maneuver flown as the next root.";
            }
            "memory-mb" => {
                o.kind = "integer";
                o.range = Some(SearchConfig::MEMORY_MB);
                o.default = json!(DEFAULT_MEMORY_MB);
                (o.group, o.label, o.unit) = ("budget", "Memory ceiling", "MiB");
                o.help =
                    "The tree stops growing at this size and the search goes on without expanding.";
            }
            _ => {}
        }
        // The paper's nodes = 9 is the budget when none is set: not an option's default.
        if key == "nodes" {
            o.default = Value::Null;
        }
        // An option that applies only under another's value: its default there.
        if let Some((dep, values)) = o.when.iter().next()
            && o.default.is_null()
            && let Ok(t) = format!("smcts-m:{dep}={}", values[0]).parse::<Tactic>()
            && let Tactic::Smcts(c) = t
        {
            o.default = option_value(&c, key);
        }
        out.push(o);
    }
    out
}

/// The description of everything a page needs (what `describe()` returns).
pub fn describe() -> Description {
    let p = AircraftParams::PAPER;
    let w = WinSet::PAPER;
    let sh = Shaping::PAPER;
    let ic = InitialConditions::DEFAULT;
    let tactics = TACTICS
        .iter()
        .map(|&(name, label, help)| {
            let t: Option<Tactic> = name.parse().ok();
            let playout = match t {
                Some(Tactic::Smcts(c)) => Some(c.playout.name()),
                _ => None,
            };
            TacticInfo {
                name,
                label,
                search: playout.is_some(),
                playout,
                help,
            }
        })
        .collect();
    Description {
        version: env!("CARGO_PKG_VERSION"),
        snapshot_stride: SNAPSHOT_STRIDE,
        tactics,
        search_options: search_options(),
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
        geometry_stride: crate::explain::GEOMETRY_STRIDE,
        win_conditions: crate::explain::CONDITIONS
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
                crate::api::SEED,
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
                crate::api::SEED,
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
                    tactics: cfg.tactics.map(|t| t.name()),
                    aircraft: cfg.aircraft,
                    finding: c.paper_finding(),
                }
            })
            .collect(),
    }
}

/// A tactic as a JS object: its kind and any SMCTS options by their object keys (what
/// `decide`, `Search` and `checkTactic` take beside a tactic string). Only its shape
/// matters (for the generated TypeScript); the decoder reads the keys of
/// [`OPTION_KEYS`], which a test holds this struct to.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Default, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TacticOptions {
    /// The tactic's name (`"smcts-m"`).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "TacticName"))]
    pub kind: String,
    /// Selection policy.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(
            optional,
            type = "\"ucb1\" | \"thompson\" | \"ucb1-tuned\" | \"exp3\" | \"rm\""
        )
    )]
    pub policy: Option<String>,
    /// UCB1's exploration constant.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub c: Option<f64>,
    /// UCB1's tie window.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub ties: Option<f64>,
    /// Thompson prior c1.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub c1: Option<f64>,
    /// Thompson prior c2.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub c2: Option<f64>,
    /// EXP3 / regret-matching exploration.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub explore: Option<f64>,
    /// Playout.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(
            optional,
            type = "\"random\" | \"epsilon-greedy\" | \"greedy\" | \"matrix\""
        )
    )]
    pub playout: Option<String>,
    /// Epsilon of the epsilon-greedy playout.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub epsilon: Option<f64>,
    /// Final move.
    #[cfg_attr(
        target_arch = "wasm32",
        tsify(
            optional,
            type = "\"max\" | \"robust\" | \"robust-max\" | \"secure\" | \"mixed\" | \"nash\""
        )
    )]
    pub r#final: Option<String>,
    /// The secure child's width.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub a: Option<f64>,
    /// Iteration budget.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub iterations: Option<f64>,
    /// Time budget, ms.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub time_ms: Option<f64>,
    /// Tree-size budget.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub nodes: Option<f64>,
    /// Playout discount.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub discount: Option<f64>,
    /// Playout horizon.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub horizon: Option<f64>,
    /// Tree reuse.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub reuse: Option<bool>,
    /// Memory ceiling, MiB.
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub memory_mb: Option<f64>,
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
}

/// The canonical parsed form of `t`.
pub fn parse_tactic(t: &Tactic) -> ParsedTactic {
    let name = t.name();
    let kind = name.split(':').next().unwrap_or(&name).to_string();
    let options = match t {
        Tactic::Smcts(c) => OPTION_KEYS
            .iter()
            .map(|(k, _)| (js_key(k), option_value(c, k)))
            .collect(),
        _ => BTreeMap::new(),
    };
    ParsedTactic {
        name,
        kind,
        search: t.is_search(),
        options,
    }
}
