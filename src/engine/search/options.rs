//! Every SMCTS option, declared once: [`OPTIONS`] holds each option's key, aliases,
//! kind, range, label, help and how it reads and writes a [`SearchConfig`]. The tactic
//! parser and writer (`Tactic::with_option`, `Tactic::name`), the JS decoder, the page's
//! description (`describe()`), the `TacticOptions` TypeScript type and the CLI's search
//! flags are all read from this table, so adding an option is adding one row.

use super::config::{Budget, FinalMove, PlayoutPolicy, SearchConfig, SelectionPolicy};
use super::discount::Discount;
use crate::error::{Error, Range, Result, excerpt};

/// What values an option takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OptionKind {
    /// One of the names of [`OptionSpec::choices`].
    Choice,
    /// A number (in [`OptionSpec::range`]).
    Number,
    /// A whole number (in [`OptionSpec::range`]).
    Integer,
    /// `true` or `false`.
    Boolean,
}

impl OptionKind {
    /// As the description names it.
    pub fn name(self) -> &'static str {
        match self {
            OptionKind::Choice => "choice",
            OptionKind::Number => "number",
            OptionKind::Integer => "integer",
            OptionKind::Boolean => "boolean",
        }
    }
}

/// One option's value as a configuration holds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OptionValue {
    /// A choice's name.
    Text(&'static str),
    /// A number.
    Number(f64),
    /// A whole number.
    Integer(u64),
    /// A flag.
    Bool(bool),
}

impl OptionValue {
    /// As a tactic string writes it (what the parser reads back).
    pub fn text(&self) -> String {
        match self {
            OptionValue::Text(s) => (*s).to_string(),
            OptionValue::Number(x) => x.to_string(),
            OptionValue::Integer(n) => n.to_string(),
            OptionValue::Bool(b) => b.to_string(),
        }
    }
}

/// One value of a choice option.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChoiceSpec {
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
pub struct OptionSpec {
    /// The key in a tactic string (`time-ms`).
    pub key: &'static str,
    /// Other keys the parser reads.
    pub aliases: &'static [&'static str],
    /// The CLI's flag (`--secure-a`), without the dashes.
    pub flag: &'static str,
    /// What values it takes.
    pub kind: OptionKind,
    /// The values of a choice (empty otherwise).
    pub choices: fn() -> Vec<ChoiceSpec>,
    /// The allowed interval of a number (the very constant validation checks).
    pub range: Option<Range>,
    /// Whether the preset's value (the paper's SMCTS-M) is the option's default; not
    /// for `nodes`, whose paper value 9 is the budget only while no budget is set.
    pub paper_default: bool,
    /// A parameter of the selection policy: refused under a policy without it.
    pub of_policy: bool,
    /// A group for layout.
    pub group: &'static str,
    /// A label.
    pub label: &'static str,
    /// Its unit (empty when none).
    pub unit: &'static str,
    /// One line of help.
    pub help: &'static str,
    /// Its value in a configuration (`None`: not set, or not applicable there).
    pub get: fn(&SearchConfig) -> Option<OptionValue>,
    /// Sets it (the value already of the option's kind); an error names the choice.
    pub set: fn(&mut SearchConfig, OptionValue) -> Result<()>,
}

fn no_choices() -> Vec<ChoiceSpec> {
    Vec::new()
}

fn num(v: OptionValue) -> f64 {
    match v {
        OptionValue::Number(x) => x,
        OptionValue::Integer(n) => n as f64,
        _ => f64::NAN,
    }
}

fn int(v: OptionValue) -> u64 {
    match v {
        OptionValue::Integer(n) => n,
        _ => 0,
    }
}

fn text(v: OptionValue) -> &'static str {
    match v {
        OptionValue::Text(s) => s,
        _ => "",
    }
}

fn u32_of(v: OptionValue) -> u32 {
    u32::try_from(int(v)).unwrap_or(u32::MAX)
}

/// The first budget key set replaces the paper's `M_tree = 9` (so `iterations=5000`
/// alone is 5000 iterations with no node cap); budget keys set together combine.
fn budget(c: &mut SearchConfig) -> &mut Budget {
    if c.budget == Budget::PAPER {
        c.budget = Budget::default();
    }
    &mut c.budget
}

/// A row's defaults: a number of every kind, none of the policy's.
const ROW: OptionSpec = OptionSpec {
    key: "",
    aliases: &[],
    flag: "",
    kind: OptionKind::Number,
    choices: no_choices,
    range: None,
    paper_default: true,
    of_policy: false,
    group: "",
    label: "",
    unit: "",
    help: "",
    get: |_| None,
    set: |_, _| Ok(()),
};

/// Every SMCTS option, in the canonical order of tactic strings: a policy before its
/// parameters, a playout before its epsilon, a final move before its width, `nodes`
/// after the other budgets (a leading `nodes=9` would be the paper's budget and so be
/// replaced by the next budget key).
pub const OPTIONS: [OptionSpec; 17] = [
    OptionSpec {
        key: "policy",
        flag: "policy",
        kind: OptionKind::Choice,
        choices: policy_choices,
        group: "policy",
        label: "Selection policy",
        help: "How each player picks its action at a tree node from its own statistics (the paper: UCB1).",
        get: |c| Some(OptionValue::Text(c.policy.name())),
        set: |c, v| {
            c.policy = SelectionPolicy::from_name(text(v))?;
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "c",
        flag: "c",
        range: Some(SelectionPolicy::C),
        of_policy: true,
        group: "policy",
        label: "Exploration c",
        help: "UCB1's exploration constant on rewards in [0, 1] (the paper's 0.2); UCB1-Tuned's multiplier (1).",
        get: |c| match c.policy {
            SelectionPolicy::Ucb1 { c, .. } | SelectionPolicy::Ucb1Tuned { c, .. } => {
                Some(OptionValue::Number(c))
            }
            _ => None,
        },
        set: |c, v| {
            if let SelectionPolicy::Ucb1 { c, .. } | SelectionPolicy::Ucb1Tuned { c, .. } =
                &mut c.policy
            {
                *c = num(v);
            }
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "ties",
        flag: "ties",
        range: Some(SelectionPolicy::TIES),
        of_policy: true,
        group: "policy",
        label: "Tie window",
        help: "UCB1 and UCB1-Tuned: actions whose index is within this of the best (rewards in [0, 1]) count as tied and one is drawn at random; 0, the paper's, breaks only exact ties.",
        get: |c| match c.policy {
            SelectionPolicy::Ucb1 { ties, .. } | SelectionPolicy::Ucb1Tuned { ties, .. } => {
                Some(OptionValue::Number(ties))
            }
            _ => None,
        },
        set: |c, v| {
            if let SelectionPolicy::Ucb1 { ties, .. } | SelectionPolicy::Ucb1Tuned { ties, .. } =
                &mut c.policy
            {
                *ties = num(v);
            }
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "c1",
        flag: "c1",
        range: Some(SelectionPolicy::PRIOR),
        of_policy: true,
        group: "policy",
        label: "Prior c1",
        help: "First Beta prior parameter of Thompson sampling.",
        get: |c| match c.policy {
            SelectionPolicy::Thompson { c1, .. } => Some(OptionValue::Number(c1)),
            _ => None,
        },
        set: |c, v| {
            if let SelectionPolicy::Thompson { c1, .. } = &mut c.policy {
                *c1 = num(v);
            }
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "c2",
        flag: "c2",
        range: Some(SelectionPolicy::PRIOR),
        of_policy: true,
        group: "policy",
        label: "Prior c2",
        help: "Second Beta prior parameter of Thompson sampling.",
        get: |c| match c.policy {
            SelectionPolicy::Thompson { c2, .. } => Some(OptionValue::Number(c2)),
            _ => None,
        },
        set: |c, v| {
            if let SelectionPolicy::Thompson { c2, .. } = &mut c.policy {
                *c2 = num(v);
            }
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "explore",
        aliases: &["exploration"],
        flag: "explore",
        range: Some(SelectionPolicy::EXPLORE),
        of_policy: true,
        group: "policy",
        label: "Exploration gamma",
        help: "Probability of a uniformly random action mixed into EXP3 or regret matching.",
        get: |c| match c.policy {
            SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } => {
                Some(OptionValue::Number(gamma))
            }
            _ => None,
        },
        set: |c, v| {
            if let SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } =
                &mut c.policy
            {
                *gamma = num(v);
            }
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "playout",
        flag: "playout",
        kind: OptionKind::Choice,
        choices: playout_choices,
        group: "playout",
        label: "Playout",
        help: "How a playout picks moves; it also names the kind (smcts, smcts-eg, smcts-g, smcts-m).",
        get: |c| Some(OptionValue::Text(c.playout.name())),
        set: |c, v| {
            c.playout = PlayoutPolicy::from_name(text(v))?;
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "epsilon",
        flag: "epsilon",
        range: Some(PlayoutPolicy::EPSILON),
        group: "playout",
        label: "Epsilon",
        help: "Probability of a random move instead of the greedy one in a playout.",
        get: |c| match c.playout {
            PlayoutPolicy::EpsilonGreedy { epsilon } => Some(OptionValue::Number(epsilon)),
            _ => None,
        },
        set: |c, v| {
            c.playout = PlayoutPolicy::EpsilonGreedy { epsilon: num(v) };
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "final",
        aliases: &["final-move"],
        flag: "final",
        kind: OptionKind::Choice,
        choices: final_choices,
        group: "final",
        label: "Final move",
        help: "How the root's statistics become the move (the paper: max child).",
        get: |c| Some(OptionValue::Text(c.final_move.name())),
        set: |c, v| {
            c.final_move = FinalMove::from_name(text(v))?;
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "a",
        flag: "secure-a",
        range: Some(FinalMove::SECURE_A),
        group: "final",
        label: "Secure width a",
        help: "The secure child maximises q - a / sqrt(n).",
        get: |c| match c.final_move {
            FinalMove::Secure { a } => Some(OptionValue::Number(a)),
            _ => None,
        },
        set: |c, v| {
            c.final_move = FinalMove::Secure { a: num(v) };
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "iterations",
        flag: "iterations",
        kind: OptionKind::Integer,
        range: Some(Budget::ITERATIONS),
        group: "budget",
        label: "Iterations",
        help: "Iteration budget per decision (empty: not set).",
        get: |c| c.budget.iterations.map(OptionValue::Integer),
        set: |c, v| {
            budget(c).iterations = Some(int(v));
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "time-ms",
        flag: "time-ms",
        range: Some(Budget::TIME_MS),
        group: "budget",
        label: "Time",
        unit: "ms",
        help: "Wall-time budget per decision (empty: not set); results then depend on the machine.",
        get: |c| c.budget.time_ms.map(OptionValue::Number),
        set: |c, v| {
            budget(c).time_ms = Some(num(v));
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "nodes",
        flag: "nodes",
        kind: OptionKind::Integer,
        range: Some(Budget::NODES),
        paper_default: false,
        group: "budget",
        label: "Nodes (M_tree)",
        help: "Tree size cap below the root. With every budget empty the paper's M_tree = 9 applies; setting any budget replaces it.",
        get: |c| c.budget.nodes.map(|n| OptionValue::Integer(n.into())),
        set: |c, v| {
            budget(c).nodes = Some(u32_of(v));
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "discount",
        aliases: &["gamma"],
        flag: "discount",
        range: Some(Discount::GAMMA),
        group: "discount",
        label: "Discount gamma",
        help: "Playout discount per maneuver (the paper's 0.8).",
        get: |c| Some(OptionValue::Number(c.discount.gamma)),
        set: |c, v| {
            c.discount.gamma = num(v);
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "horizon",
        aliases: &["k-sim"],
        flag: "horizon",
        kind: OptionKind::Integer,
        range: Some(Discount::HORIZON),
        group: "discount",
        label: "Horizon K_sim",
        unit: "maneuvers",
        help: "Playout length (the paper's 10).",
        get: |c| Some(OptionValue::Integer(c.discount.horizon.into())),
        set: |c, v| {
            c.discount.horizon = u32_of(v);
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "reuse",
        flag: "reuse",
        kind: OptionKind::Boolean,
        group: "reuse",
        label: "Reuse tree",
        help: "Keep the subtree of the joint maneuver flown as the next root.",
        get: |c| Some(OptionValue::Bool(c.reuse)),
        set: |c, v| {
            c.reuse = v == OptionValue::Bool(true);
            Ok(())
        },
        ..ROW
    },
    OptionSpec {
        key: "memory-mb",
        aliases: &["memory"],
        flag: "memory-mb",
        kind: OptionKind::Integer,
        range: Some(SearchConfig::MEMORY_MB),
        group: "budget",
        label: "Memory ceiling",
        unit: "MiB",
        help: "The tree stops growing at this size and the search goes on without expanding.",
        get: |c| Some(OptionValue::Integer(c.memory_mb.into())),
        set: |c, v| {
            c.memory_mb = u32_of(v);
            Ok(())
        },
        ..ROW
    },
];

/// The row of a key as the parser reads it (case-blind, `_` as `-`, or an alias).
pub fn option(key: &str) -> Option<&'static OptionSpec> {
    let typed = key.trim().to_ascii_lowercase().replace('_', "-");
    OPTIONS
        .iter()
        .find(|o| o.key == typed || o.aliases.contains(&typed.as_str()))
}

/// An option key as the parser reads it (case-blind, `_` as `-`, aliases as their
/// key): two spellings of one option compare equal.
pub fn canonical_key(key: &str) -> String {
    match option(key) {
        Some(o) => o.key.to_string(),
        None => key.trim().to_ascii_lowercase().replace('_', "-"),
    }
}

/// Every option key, in the table's order.
pub fn keys() -> Vec<&'static str> {
    OPTIONS.iter().map(|o| o.key).collect()
}

impl OptionSpec {
    /// `text` read as this option's kind; the error names `typed` (the key as written).
    pub fn read(&self, typed: &str, text: &str) -> Result<OptionValue> {
        let t = text.trim();
        Ok(match self.kind {
            OptionKind::Choice => {
                // The choice's own table names it, with the same text: leak nothing.
                let choices = (self.choices)();
                let lower = t.to_ascii_lowercase();
                match choices
                    .iter()
                    .find(|c| c.value == lower || c.aliases.contains(&lower.as_str()))
                {
                    Some(c) => OptionValue::Text(c.value),
                    None => {
                        let names: Vec<&str> = choices.iter().map(|c| c.value).collect();
                        return Err(Error::parse(
                            self.key,
                            text,
                            format!("one of {}", names.join(", ")),
                        ));
                    }
                }
            }
            OptionKind::Number => OptionValue::Number(
                t.parse::<f64>()
                    .map_err(|_| Error::parse(typed, text, "a number"))?,
            ),
            OptionKind::Integer => OptionValue::Integer(
                t.parse::<u64>()
                    .map_err(|_| Error::parse(typed, text, "a non-negative integer"))?,
            ),
            OptionKind::Boolean => OptionValue::Bool(match t.to_ascii_lowercase().as_str() {
                "true" | "yes" | "1" | "on" => true,
                "false" | "no" | "0" | "off" => false,
                _ => return Err(Error::parse(typed, text, "true or false")),
            }),
        })
    }

    /// `c` with this option set to `text`, then validated; errors name `typed`, the key
    /// as written.
    pub fn apply(&self, c: &SearchConfig, typed: &str, text: &str) -> Result<SearchConfig> {
        self.applies(c, typed)?;
        self.apply_value(c, typed, self.read(typed, text)?)
    }

    /// `c` with this option set to `value` (already of the option's kind, as
    /// [`OptionSpec::read`] gives it), then validated; errors name `typed`, the key as
    /// written. For callers whose values come typed (a JSON number, a CLI flag's `f64`).
    pub fn apply_value(
        &self,
        c: &SearchConfig,
        typed: &str,
        value: OptionValue,
    ) -> Result<SearchConfig> {
        self.applies(c, typed)?;
        let mut next = *c;
        (self.set)(&mut next, value)?;
        // Every earlier option was checked when it was set, so whatever fails now is
        // this key's value: name it as the user wrote it, not as the field is called.
        next.validate().map_err(|e| e.with_field(typed.trim()))?;
        Ok(next)
    }

    /// An error naming `typed` if this option is a parameter of a policy other than
    /// `c`'s.
    fn applies(&self, c: &SearchConfig, typed: &str) -> Result<()> {
        if self.of_policy && (self.get)(c).is_none() {
            return Err(Error::Inconsistent {
                field: excerpt(typed),
                rule: format!("does not apply to policy {}", c.policy.name()),
            });
        }
        Ok(())
    }
}

/// The options that, read in order after `base`'s preset, give `c`: each option in the
/// table's order, written only where it differs from what the preset and the options
/// so far give. `None` if that does not read back to `c`.
pub fn short_pairs(c: &SearchConfig, base: &SearchConfig) -> Option<Vec<(&'static str, String)>> {
    let mut cur = *base;
    let mut out = Vec::new();
    for o in &OPTIONS {
        let want = (o.get)(c);
        if let Some(v) = want
            && want != (o.get)(&cur)
        {
            let text = v.text();
            cur = o.apply(&cur, o.key, &text).ok()?;
            out.push((o.key, text));
        }
    }
    (cur == *c).then_some(out)
}

/// Every option of `c` that applies there, in the table's order (what reads back as
/// `c` from any preset).
pub fn all_pairs(c: &SearchConfig) -> Vec<(&'static str, String)> {
    OPTIONS
        .iter()
        .filter_map(|o| (o.get)(c).map(|v| (o.key, v.text())))
        .collect()
}

/// The menu of one alias table (`SelectionPolicy::ALL` and the like): each value as the
/// core writes it, the spellings it also reads, and its label and help.
fn choices<T>(
    all: &[(T, &'static [&'static str])],
    name: fn(&T) -> &'static str,
    label: fn(&T) -> (&'static str, &'static str),
) -> Vec<ChoiceSpec> {
    all.iter()
        .map(|(v, aliases)| {
            let (label, help) = label(v);
            ChoiceSpec {
                value: name(v),
                aliases,
                label,
                help,
            }
        })
        .collect()
}

fn policy_choices() -> Vec<ChoiceSpec> {
    choices(&SelectionPolicy::ALL, SelectionPolicy::name, |p| {
        let i = policy_info(p);
        (i.short, i.help)
    })
}

fn playout_choices() -> Vec<ChoiceSpec> {
    choices(&PlayoutPolicy::ALL, PlayoutPolicy::name, playout_label)
}

fn final_choices() -> Vec<ChoiceSpec> {
    choices(&FinalMove::ALL, FinalMove::name, final_label)
}

/// What a page says of a selection policy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolicyInfo {
    /// Its name in a menu of its own ("Regret matching plus (RM+)").
    pub label: &'static str,
    /// Its short name, in legends and beside other options ("RM+").
    pub short: &'static str,
    /// One line of help.
    pub help: &'static str,
    /// What its per-action score is, in a step-by-step view of one selection.
    pub score: &'static str,
    /// How the score becomes the action.
    pub rule: &'static str,
    /// Whether the action is drawn at random from the scores.
    pub random: bool,
}

/// What a page says of `p`.
pub fn policy_info(p: &SelectionPolicy) -> PolicyInfo {
    const UCB: (&str, &str) = (
        "UCB index (mean q + exploration bonus)",
        "the highest index",
    );
    const DRAWN: (&str, &str) = ("probability", "drawn at random with these probabilities");
    let (label, short, help, (score, rule), random) = match p {
        SelectionPolicy::Ucb1 { .. } => (
            "UCB1 (DUCT)",
            "UCB1",
            "The mean plus c times an exploration bonus (DUCT; the paper's).",
            UCB,
            false,
        ),
        SelectionPolicy::Thompson { .. } => (
            "Thompson sampling",
            "Thompson sampling",
            "Each action scored by a draw from a Beta posterior of its mean.",
            ("draw from its Beta posterior", "the highest draw"),
            false,
        ),
        SelectionPolicy::Ucb1Tuned { .. } => (
            "UCB1-Tuned",
            "UCB1-Tuned",
            "UCB1 with the bonus scaled by each action's observed variance.",
            UCB,
            false,
        ),
        // This project's variants, named as such: neither is the published algorithm.
        SelectionPolicy::Exp3 { .. } => (
            "Variance-reduced EXP3 (EXP3-VR)",
            "EXP3-VR",
            "This project's variance-reduced EXP3: exponential weights of importance-weighted rewards, each action with a running-mean baseline.",
            DRAWN,
            true,
        ),
        SelectionPolicy::RegretMatching { .. } => (
            "Regret matching plus (RM+)",
            "RM+",
            "This project's regret matching plus: samples in proportion to positive, baseline-corrected regrets; its t-weighted average strategy converges to a Nash equilibrium.",
            DRAWN,
            true,
        ),
    };
    PolicyInfo {
        label,
        short,
        help,
        score,
        rule,
        random,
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

/// Where an option applies and its defaults there, derived from the table: the values
/// of another choice option under which it is set (`c` under policies ucb1 and
/// ucb1-tuned) when that is not every value, with its value under each.
pub fn dependence(o: &OptionSpec) -> Option<(&'static str, Vec<(&'static str, OptionValue)>)> {
    let paper = SearchConfig::PAPER_M;
    OPTIONS
        .iter()
        .filter(|x| x.kind == OptionKind::Choice && x.key != o.key)
        .find_map(|x| {
            let choices = (x.choices)();
            let under: Vec<(&'static str, OptionValue)> = choices
                .iter()
                .filter_map(|ch| {
                    let mut cfg = paper;
                    (x.set)(&mut cfg, OptionValue::Text(ch.value)).ok()?;
                    (o.get)(&cfg).map(|v| (ch.value, v))
                })
                .collect();
            (!under.is_empty() && under.len() < choices.len()).then_some((x.key, under))
        })
}

/// An option's default: the paper's SMCTS-M's value, or where it does not apply
/// there its value under the first value of the option it depends on; `None`: unset.
pub fn default_of(o: &OptionSpec) -> Option<OptionValue> {
    if !o.paper_default {
        return None;
    }
    (o.get)(&SearchConfig::PAPER_M).or_else(|| dependence(o).map(|(_, under)| under[0].1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_and_aliases_name_one_option_each() {
        let mut all: Vec<&str> = Vec::new();
        for o in &OPTIONS {
            all.push(o.key);
            all.extend(o.aliases);
        }
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "a key or alias given to two options");
        let mut flags: Vec<&str> = OPTIONS.iter().map(|o| o.flag).collect();
        flags.sort_unstable();
        flags.dedup();
        assert_eq!(flags.len(), OPTIONS.len());
    }

    #[test]
    fn every_choice_option_has_choices_and_no_other_does() {
        for o in &OPTIONS {
            assert_eq!(
                o.kind == OptionKind::Choice,
                !(o.choices)().is_empty(),
                "{}",
                o.key
            );
            assert_eq!(
                o.range.is_some(),
                matches!(o.kind, OptionKind::Number | OptionKind::Integer),
                "{}",
                o.key
            );
        }
    }
}
