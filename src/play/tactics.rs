//! Tactics: players that choose a maneuver from a game state.
//!
//! * `hold` never rolls (keeps its bank: a fixed turn or straight line);
//! * `random` picks uniformly;
//! * `greedy` maximises its own shaped reward one maneuver ahead with the other
//!   aircraft held where it is (not moved);
//! * `mg` is the paper's one-step matrix game: the 3 x 3 payoff matrix of its own shaped
//!   reward at the next state, solved exactly, and a maneuver sampled from the maxmin
//!   mixed strategy (docs/model.md, "Tactics");
//! * `mg2`, `mg3` are MG-k, the k-step recursive matrix game of Austin et al.: the
//!   value of a state `k` maneuvers deep is the shaped reward there, and each level
//!   above takes the value of the matrix game of its children. MG-1 is MG;
//! * `smcts`, `smcts-g`, `smcts-m` are the paper's SMCTS with random, greedy and matrix
//!   playouts (M_tree = 9, UCB1 c = 0.2, K_sim = 10, gamma = 0.8, max child), with every
//!   knob settable: `smcts-m:policy=rm,iterations=5000,final=mixed` (see
//!   [`Tactic::with_option`]).
//!
//! All randomness comes from the [`Rng`] passed in; ties are broken at random.

use core::fmt;
use core::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::engine::game::Player;
use crate::engine::grammar;
use crate::engine::rng::Rng;
use crate::engine::search::{
    Budget, Clock, FinalMove, NoClock, PlayoutPolicy, Search, SearchConfig, SearchReport, options,
};
use crate::engine::solver::{Strategy, solve_3x3};
use crate::error::{Error, Result, excerpt};
use crate::model::aircraft::Maneuver;
use crate::model::dogfight::{Dogfight, DogfightState};

/// Deepest MG-k recursion accepted (9^k leaf evaluations per decision).
pub const MAX_MG_DEPTH: u8 = 3;

/// A tactic: how a player chooses its maneuver.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Tactic {
    /// Never rolls.
    Hold,
    /// Uniformly random maneuvers.
    Random,
    /// One step ahead against a static opponent.
    Greedy,
    /// The paper's one-step matrix game.
    Mg,
    /// The k-step recursive matrix game (k in 1..=3; k = 1 is MG).
    MgK(u8),
    /// Simultaneous-move MCTS with this configuration.
    Smcts(SearchConfig),
}

/// A tactic of the menu: its name, label and help, and the tactic the name stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TacticKind {
    /// Its name (`"smcts-m"`).
    pub name: &'static str,
    /// A short label (`"SMCTS-M"`).
    pub label: &'static str,
    /// One line of help.
    pub help: &'static str,
    /// The tactic (a search tactic with the paper's preset).
    pub tactic: Tactic,
}

const fn smcts_with(playout: PlayoutPolicy) -> Tactic {
    Tactic::Smcts(SearchConfig {
        playout,
        ..SearchConfig::PAPER_M
    })
}

/// Every tactic name, in menu order: the one list the parser, the writer, the
/// description, the TypeScript `TacticName` type and help texts read.
pub const TACTICS: [TacticKind; 10] = [
    TacticKind {
        name: "hold",
        label: "Hold",
        help: "Never rolls: keeps its bank (a fixed turn or a straight line).",
        tactic: Tactic::Hold,
    },
    TacticKind {
        name: "random",
        label: "Random",
        help: "Picks left, hold or right uniformly at random.",
        tactic: Tactic::Random,
    },
    TacticKind {
        name: "greedy",
        label: "Greedy",
        help: "Best shaped reward one maneuver ahead, the other aircraft held still.",
        tactic: Tactic::Greedy,
    },
    TacticKind {
        name: "mg",
        label: "MG",
        help: "The paper's one-step matrix game, solved exactly; samples its maxmin strategy.",
        tactic: Tactic::Mg,
    },
    TacticKind {
        name: "mg2",
        label: "MG-2",
        help: "Two-step recursive matrix game (9^2 leaves per decision).",
        tactic: Tactic::MgK(2),
    },
    TacticKind {
        name: "mg3",
        label: "MG-3",
        help: "Three-step recursive matrix game (9^3 leaves per decision).",
        tactic: Tactic::MgK(3),
    },
    TacticKind {
        name: "smcts",
        label: "SMCTS",
        help: "Simultaneous-move MCTS with random playouts.",
        tactic: smcts_with(PlayoutPolicy::Random),
    },
    TacticKind {
        name: "smcts-g",
        label: "SMCTS-G",
        help: "Simultaneous-move MCTS with greedy playouts.",
        tactic: smcts_with(PlayoutPolicy::Greedy),
    },
    TacticKind {
        name: "smcts-m",
        label: "SMCTS-M",
        help: "Simultaneous-move MCTS with matrix-game playouts (the paper).",
        tactic: smcts_with(PlayoutPolicy::Matrix),
    },
    TacticKind {
        name: "smcts-eg",
        label: "SMCTS-EG",
        help: "Simultaneous-move MCTS with epsilon-greedy playouts.",
        tactic: smcts_with(PlayoutPolicy::EpsilonGreedy { epsilon: 0.1 }),
    },
];

impl Tactic {
    /// Every name [`Tactic::from_str`] accepts (besides `mg-k`), for help texts and
    /// errors: the names of [`TACTICS`].
    pub fn names() -> Vec<&'static str> {
        TACTICS.iter().map(|t| t.name).collect()
    }

    /// The names of the search tactics.
    pub fn search_names() -> Vec<&'static str> {
        TACTICS
            .iter()
            .filter(|t| t.tactic.is_search())
            .map(|t| t.name)
            .collect()
    }

    /// The paper's SMCTS with the given playout (M_tree = 9, UCB1 c = 0.2, K_sim = 10,
    /// gamma = 0.8, max child).
    pub fn smcts(playout: PlayoutPolicy) -> Tactic {
        smcts_with(playout)
    }

    /// Checks an SMCTS configuration (other tactics are always valid).
    pub fn validate(&self) -> Result<()> {
        match self {
            Tactic::Smcts(c) => c.validate(),
            Tactic::MgK(k) if *k == 0 || *k > MAX_MG_DEPTH => Err(Error::range(
                "tactic mg-k depth",
                f64::from(*k),
                format!("k must be in [1, {MAX_MG_DEPTH}]"),
            )),
            _ => Ok(()),
        }
    }

    /// Is this a search tactic?
    pub fn is_search(&self) -> bool {
        matches!(self, Tactic::Smcts(_))
    }

    /// Sets one SMCTS option by name: `policy` (ucb1, thompson, ucb1-tuned, exp3, rm),
    /// `c`, `ties` (UCB1 / UCB1-Tuned's tie window), `c1`, `c2`, `explore` (EXP3 / RM
    /// exploration gamma), `playout` (random,
    /// epsilon-greedy, greedy, matrix), `epsilon`, `final` (max, robust, robust-max,
    /// secure, mixed, nash), `a` (secure's width), `nodes`, `iterations`, `time-ms`,
    /// `discount` (gamma), `horizon` (K_sim), `reuse` (true / false), `memory-mb` (the
    /// tree's memory ceiling, MiB). Setting a budget key replaces the preset budget (so
    /// `iterations=5000` alone means 5000 iterations with no node cap); budget keys set
    /// together combine. Errors name the key as it was written.
    pub fn with_option(self, key: &str, value: &str) -> Result<Tactic> {
        let Tactic::Smcts(c) = self else {
            return Err(Error::Inconsistent {
                field: excerpt(key),
                rule: format!("is an SMCTS option; tactic {} has no options", self.name()),
            });
        };
        let Some(spec) = options::option(key) else {
            return Err(Error::Inconsistent {
                field: excerpt(key.trim()),
                rule: format!(
                    "is not an SMCTS option (one of {})",
                    options::keys().join(", ")
                ),
            });
        };
        Ok(Tactic::Smcts(spec.apply(&c, key, value)?))
    }

    /// Sets the options of a `key=value,key=value` list in order (what follows the `:`
    /// of a tactic string), each as [`Tactic::with_option`]. A key given twice (in any
    /// case or spelling: `explore` and `exploration` are one key) is refused, as in a
    /// game spec.
    pub fn with_options(self, list: &str) -> Result<Tactic> {
        let mut t = self;
        for pair in grammar::options(list, "", options::canonical_key)? {
            t = t.with_option(pair.key, pair.value)?;
        }
        Ok(t)
    }

    /// Chooses a maneuver for `me` in `state` (a terminal state gets `Hold`).
    pub fn decide(
        &self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
        rng: &mut Rng,
    ) -> Maneuver {
        if state.status.is_terminal() {
            return Maneuver::Hold;
        }
        match *self {
            Tactic::Hold => Maneuver::Hold,
            Tactic::Random => Maneuver::ALL[rng.below(3) as usize],
            Tactic::Greedy => greedy(game, state, me, rng),
            Tactic::Mg | Tactic::MgK(_) => match self.mg_matrix(game, state, me) {
                Some(m) => sample(&m, rng),
                None => Maneuver::Hold,
            },
            Tactic::Smcts(config) => {
                let mut pilot = SmctsPilot::new(config, Box::new(NoClock));
                pilot.decide(game, state, me, rng)
            }
        }
    }

    /// The 3 x 3 payoff matrix MG or MG-k solves at `state` for `me` (rows `me`'s
    /// maneuvers, columns the other's); `None` for the other tactics.
    pub fn mg_matrix(
        &self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
    ) -> Option<[[f64; 3]; 3]> {
        match *self {
            Tactic::Mg => Some(one_step_matrix(game, state, me)),
            Tactic::MgK(k) => {
                let k = k.clamp(1, MAX_MG_DEPTH);
                Some(payoff_matrix(game, state, me, |c| {
                    mg_value(game, c, me, k - 1)
                }))
            }
            _ => None,
        }
    }

    /// What MG or MG-k reasons from at `state` for `me`: its payoff matrix, the maxmin
    /// mixed strategy it samples its maneuver from and the matrix's value; `None` for
    /// the other tactics and at a terminal state (where no matrix is solved).
    pub fn mg_reasoning(
        &self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
    ) -> Option<MgReasoning> {
        if state.status.is_terminal() {
            return None;
        }
        let matrix = self.mg_matrix(game, state, me)?;
        let (strategy, value) = match solve_3x3(&matrix) {
            Ok(sol) => (sol.row.as_slice().to_vec(), Some(sol.value)),
            Err(_) => (Strategy::uniform(3).as_slice().to_vec(), None),
        };
        Some(MgReasoning {
            matrix,
            strategy,
            value,
        })
    }

    /// A pilot for this tactic: a search tactic gets its own tree (kept between
    /// decisions with `reuse`) and reads time budgets from `clock`.
    pub fn pilot(&self, clock: Box<dyn Clock + Send>) -> Result<Box<dyn Pilot + Send>> {
        self.validate()?;
        Ok(match *self {
            Tactic::Smcts(config) => {
                if config.budget.nodes.is_none()
                    && config.budget.iterations.is_none()
                    && !clock.is_real()
                {
                    return Err(Error::Inconsistent {
                        field: "budget.time_ms".into(),
                        rule: "a time budget alone needs a clock".into(),
                    });
                }
                Box::new(SmctsPilot::new(config, clock))
            }
            t => Box::new(t),
        })
    }

    /// The canonical name (`"mg2"` etc.): the menu's name of the tactic, then for a
    /// search tactic the fewest options that read back to it.
    pub fn name(&self) -> String {
        let kind = TACTICS.iter().find(|k| match (k.tactic, self) {
            (Tactic::Smcts(a), Tactic::Smcts(b)) => {
                core::mem::discriminant(&a.playout) == core::mem::discriminant(&b.playout)
            }
            (a, b) => a == *b,
        });
        let Some(kind) = kind else {
            return match self {
                Tactic::MgK(k) => format!("mg{k}"),
                _ => "hold".into(),
            };
        };
        let pairs = self.option_pairs();
        if pairs.is_empty() {
            return kind.name.to_string();
        }
        let text: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
        format!("{}:{}", kind.name, text.join(","))
    }

    /// The options of the tactic's name as `(key, value)` pairs, what follows its `:`
    /// (empty for a preset and for tactics without options): the fewest that, read
    /// after the name's preset, give this tactic, else every option that applies.
    pub fn option_pairs(&self) -> Vec<(&'static str, String)> {
        let Tactic::Smcts(c) = self else {
            return Vec::new();
        };
        let base = TACTICS.iter().find_map(|k| match k.tactic {
            Tactic::Smcts(b)
                if core::mem::discriminant(&b.playout) == core::mem::discriminant(&c.playout) =>
            {
                Some(b)
            }
            _ => None,
        });
        base.and_then(|b| options::short_pairs(c, &b))
            .unwrap_or_else(|| options::all_pairs(c))
    }
}

impl fmt::Display for Tactic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for Tactic {
    type Err = Error;
    fn from_str(s: &str) -> Result<Tactic> {
        // Options keep their spelling (for messages); each key is read case-blind.
        let (name, opts) = grammar::Spec::split(s);
        if let Some(opts) = opts {
            let tactic: Tactic = name.parse()?;
            return tactic.with_options(opts);
        }
        let t = name.to_ascii_lowercase();
        if let Some(kind) = TACTICS.iter().find(|k| k.name == t) {
            return Ok(kind.tactic);
        }
        let unknown = || {
            Error::parse(
                "tactic",
                s,
                format!("one of {}", Tactic::names().join(", ")),
            )
        };
        let k = t
            .strip_prefix("mg-")
            .or_else(|| t.strip_prefix("mg"))
            .ok_or_else(unknown)?;
        let k: u8 = k.parse().map_err(|_| unknown())?;
        if k == 0 || k > MAX_MG_DEPTH {
            return Err(Error::range(
                "tactic mg-k depth",
                f64::from(k),
                format!("k must be in [1, {MAX_MG_DEPTH}]"),
            ));
        }
        Ok(Tactic::MgK(k))
    }
}

/// The 3 x 3 matrix `P[j][k] = value(T(s, own j, other k))` from `me`'s side: rows are
/// my maneuvers, columns the other aircraft's.
pub fn payoff_matrix(
    game: &Dogfight,
    state: &DogfightState,
    me: Player,
    mut value: impl FnMut(&DogfightState) -> f64,
) -> [[f64; 3]; 3] {
    // The nine successors share their tracks, so compute them together.
    let next = game.successors(state);
    let mut p = [[0.0; 3]; 3];
    for (j, row) in p.iter_mut().enumerate() {
        for (k, cell) in row.iter_mut().enumerate() {
            *cell = match me {
                Player::One => value(&next[j][k]),
                Player::Two => value(&next[k][j]),
            };
        }
    }
    p
}

/// MG's one-step payoff matrix of `me`'s shaped reward `R^s` at the next state.
pub fn one_step_matrix(game: &Dogfight, state: &DogfightState, me: Player) -> [[f64; 3]; 3] {
    payoff_matrix(game, state, me, |next| game.shaped_reward(next, me))
}

/// MG-k's value of `state` for `me` with `depth` maneuvers of look-ahead left.
pub fn mg_value(game: &Dogfight, state: &DogfightState, me: Player, depth: u8) -> f64 {
    if depth == 0 || state.status.is_terminal() {
        return game.shaped_reward(state, me);
    }
    let m = payoff_matrix(game, state, me, |c| mg_value(game, c, me, depth - 1));
    match solve_3x3(&m) {
        Ok(sol) => sol.value,
        // Entries are finite shaped rewards, so the solver cannot refuse them; a safe
        // fallback keeps the search total anyway.
        Err(_) => m.iter().flatten().copied().fold(f64::INFINITY, f64::min),
    }
}

/// MG's reasoning at one decision ([`Tactic::mg_reasoning`]).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MgReasoning {
    /// The payoff matrix from the decider's side: rows its maneuvers (left, hold,
    /// right), columns the other aircraft's.
    pub matrix: [[f64; 3]; 3],
    /// The decider's maxmin mixed strategy over its maneuvers (sampled to decide).
    pub strategy: Vec<f64>,
    /// The matrix game's value for the decider (`None` if it could not be solved,
    /// when the strategy is uniform).
    pub value: Option<f64>,
}

/// The maxmin mixed strategy of a 3 x 3 payoff matrix (uniform if it could not be solved).
pub fn maxmin_strategy(m: &[[f64; 3]; 3]) -> Strategy {
    solve_3x3(m)
        .map(|s| s.row)
        .unwrap_or_else(|_| Strategy::uniform(3))
}

fn sample(m: &[[f64; 3]; 3], rng: &mut Rng) -> Maneuver {
    let i = maxmin_strategy(m).sample_with(rng.unit());
    Maneuver::from_index(i).unwrap_or(Maneuver::Hold)
}

fn greedy(game: &Dogfight, state: &DogfightState, me: Player, rng: &mut Rng) -> Maneuver {
    let scores = Maneuver::ALL.map(|m| game.shaped_reward(&game.step_one_moving(state, me, m), me));
    Maneuver::ALL[rng.argmax_tie_random(&scores)]
}

/// A player in a game: a tactic, possibly with state kept between decisions
/// (a search tree that is reused, say).
pub trait Pilot {
    /// Chooses `me`'s maneuver in `state`.
    fn decide(
        &mut self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
        rng: &mut Rng,
    ) -> Maneuver;
    /// Told the joint maneuver actually flown, after both have decided.
    fn observe(&mut self, _joint: [Maneuver; 2]) {}
    /// The report of the last decision's search, for search tactics.
    fn last_report(&self) -> Option<&SearchReport> {
        None
    }
    /// A name for reports.
    fn name(&self) -> String;
}

impl Pilot for Tactic {
    fn decide(
        &mut self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
        rng: &mut Rng,
    ) -> Maneuver {
        Tactic::decide(self, game, state, me, rng)
    }
    fn name(&self) -> String {
        Tactic::name(self)
    }
}

/// An SMCTS player: one search per decision, or one tree kept across decisions with
/// `reuse` (the subtree of the joint maneuver flown becomes the next root).
pub struct SmctsPilot {
    config: SearchConfig,
    clock: Box<dyn Clock + Send>,
    tree: Option<Search<Dogfight>>,
    report: Option<SearchReport>,
}

impl SmctsPilot {
    /// A pilot searching with `config`, reading time budgets from `clock`.
    pub fn new(config: SearchConfig, clock: Box<dyn Clock + Send>) -> SmctsPilot {
        SmctsPilot {
            config,
            clock,
            tree: None,
            report: None,
        }
    }

    /// The tree of the last decision (kept only with `reuse`, or until the next
    /// decision).
    pub fn tree(&self) -> Option<&Search<Dogfight>> {
        self.tree.as_ref()
    }
}

impl Pilot for SmctsPilot {
    fn decide(
        &mut self,
        game: &Dogfight,
        state: &DogfightState,
        me: Player,
        rng: &mut Rng,
    ) -> Maneuver {
        if state.status.is_terminal() {
            return Maneuver::Hold;
        }
        let seed = rng.next_u64();
        let keep = self.config.reuse
            && self
                .tree
                .as_ref()
                .is_some_and(|t| t.root_state() == state && t.game() == game);
        if !keep {
            match Search::new(game.clone(), *state, self.config, seed) {
                Ok(t) => self.tree = Some(t),
                Err(_) => return Maneuver::Hold,
            }
        }
        let Some(tree) = self.tree.as_mut() else {
            return Maneuver::Hold;
        };
        tree.reseed(seed);
        tree.restart_budget();
        let clock: &dyn Clock = &*self.clock;
        if tree.complete(clock).is_err() {
            // Only a time budget without a clock gets here: search a minimal tree.
            let _ = tree.set_budget(Budget::PAPER);
            let _ = tree.complete(clock);
        }
        if self.config.final_move == FinalMove::RobustMax {
            continue_until_robust_max(tree, me, clock);
        }
        let a = tree.best(me);
        self.report = Some(tree.report());
        Maneuver::from_index(a).unwrap_or(Maneuver::Hold)
    }

    fn observe(&mut self, joint: [Maneuver; 2]) {
        if self.config.reuse {
            if let Some(t) = self.tree.as_mut() {
                t.advance(joint[0].index(), joint[1].index());
            }
        } else {
            self.tree = None;
        }
    }

    fn last_report(&self) -> Option<&SearchReport> {
        self.report.as_ref()
    }

    fn name(&self) -> String {
        Tactic::Smcts(self.config).name()
    }
}

/// Robust-max: continue the search (up to the same budget again) until one action has
/// both the highest mean and the most visits.
fn continue_until_robust_max(tree: &mut Search<Dogfight>, me: Player, clock: &dyn Clock) {
    let b = tree.config().budget;
    let extended = Budget {
        nodes: b.nodes.map(|n| n.saturating_mul(2)),
        iterations: b.iterations.map(|n| n.saturating_mul(2)),
        time_ms: b.time_ms.map(|t| t * 2.0),
    };
    if tree.set_budget(extended).is_err() {
        return;
    }
    let config = *tree.config();
    loop {
        let (_, settled) = tree.root_stats().final_distribution(me, &config);
        if settled {
            break;
        }
        if tree.run(16, clock).done {
            break;
        }
    }
    let _ = tree.set_budget(b);
}
