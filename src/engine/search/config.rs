//! Search configuration: selection policy, playout, final move, budget, discounting.

use serde::{Deserialize, Serialize};

use super::discount::Discount;
use crate::error::{Bound, Error, Result, check_range};

/// Per-player selection policy at a tree node (decoupled: each player on its own
/// marginal statistics `n_ij`, `q_ij`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields)]
pub enum SelectionPolicy {
    /// UCB1: `q + c sqrt(ln n / n_j)` (the paper's policy; c = 0.2 on rewards in [0, 1]).
    Ucb1 {
        /// Exploration constant `c` (>= 0).
        c: f64,
    },
    /// Thompson sampling: `Beta(c1 + q n_j, c2 + (1 - q) n_j)` scores (the paper's
    /// `n_i` in the first term read as `n_ij`).
    Thompson {
        /// Prior `c1` (> 0).
        c1: f64,
        /// Prior `c2` (> 0).
        c2: f64,
    },
    /// UCB1-Tuned (Auer et al.): `q + c sqrt(ln n / n_j min(1/4, V_j))` with the
    /// empirical variance bound `V_j`; the Tron winner in Perick et al. 2012.
    Ucb1Tuned {
        /// Multiplier of the exploration term (1 is the original).
        c: f64,
    },
    /// EXP3 with exploration `gamma` (Lisy et al. 2013): sample from
    /// `(1 - gamma) softmax(eta S) + gamma / K`, `eta = gamma / K`, with `S` the
    /// importance-weighted reward sums (with a baseline, for low variance).
    Exp3 {
        /// Exploration probability `gamma` in (0, 1].
        gamma: f64,
    },
    /// Regret matching with exploration `gamma` (Lanctot et al. 2013; Lisy et al. 2013):
    /// sample from `(1 - gamma) RM + gamma / K` with sampled, baseline-corrected
    /// regrets, clipped at zero (regret matching+); its linearly weighted average
    /// strategy converges to a Nash equilibrium of a matrix game.
    #[serde(rename = "rm")]
    RegretMatching {
        /// Exploration probability `gamma` in (0, 1].
        gamma: f64,
    },
}

impl SelectionPolicy {
    /// The paper's UCB1 with c = 0.2.
    pub const PAPER: SelectionPolicy = SelectionPolicy::Ucb1 { c: 0.2 };

    /// The policy of a short name (`ucb1`, `thompson`, `ucb1-tuned`, `exp3`, `rm`) with
    /// its default parameters.
    pub fn from_name(name: &str) -> Result<SelectionPolicy> {
        match name.trim().to_ascii_lowercase().as_str() {
            "ucb1" | "ucb" | "duct" => Ok(SelectionPolicy::Ucb1 { c: 0.2 }),
            "thompson" | "ts" => Ok(SelectionPolicy::Thompson { c1: 1.0, c2: 1.0 }),
            "ucb1-tuned" | "ucb1tuned" | "tuned" => Ok(SelectionPolicy::Ucb1Tuned { c: 1.0 }),
            "exp3" => Ok(SelectionPolicy::Exp3 { gamma: 0.007 }),
            "rm" | "regret-matching" => Ok(SelectionPolicy::RegretMatching { gamma: 0.02 }),
            _ => Err(Error::parse(
                "policy",
                name,
                "one of ucb1, thompson, ucb1-tuned, exp3, rm",
            )),
        }
    }

    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            SelectionPolicy::Ucb1 { .. } => "ucb1",
            SelectionPolicy::Thompson { .. } => "thompson",
            SelectionPolicy::Ucb1Tuned { .. } => "ucb1-tuned",
            SelectionPolicy::Exp3 { .. } => "exp3",
            SelectionPolicy::RegretMatching { .. } => "rm",
        }
    }

    /// Checks the parameters; the error names the field.
    pub fn validate(&self) -> Result<()> {
        match *self {
            SelectionPolicy::Ucb1 { c } | SelectionPolicy::Ucb1Tuned { c } => {
                check_range("policy.c", c, Bound::Closed(0.0), Bound::Closed(1e6))?;
            }
            SelectionPolicy::Thompson { c1, c2 } => {
                check_range("policy.c1", c1, Bound::Open(0.0), Bound::Closed(1e6))?;
                check_range("policy.c2", c2, Bound::Open(0.0), Bound::Closed(1e6))?;
            }
            SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } => {
                check_range("policy.gamma", gamma, Bound::Open(0.0), Bound::Closed(1.0))?;
            }
        }
        Ok(())
    }
}

/// How a playout picks the joint action at each step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields)]
pub enum PlayoutPolicy {
    /// Both players uniformly at random (SMCTS).
    Random,
    /// Each player greedy with probability `1 - epsilon`, else random.
    EpsilonGreedy {
        /// Probability of a random action, in [0, 1].
        epsilon: f64,
    },
    /// Each player maximises its reward one step ahead with the other held still
    /// (SMCTS-G).
    Greedy,
    /// Each player samples from the maxmin strategy of the one-step payoff matrix
    /// (SMCTS-M).
    Matrix,
}

impl PlayoutPolicy {
    /// The playout of a short name (`random`, `epsilon-greedy`, `greedy`, `matrix`).
    pub fn from_name(name: &str) -> Result<PlayoutPolicy> {
        match name.trim().to_ascii_lowercase().as_str() {
            "random" => Ok(PlayoutPolicy::Random),
            "epsilon-greedy" | "eps-greedy" | "egreedy" => {
                Ok(PlayoutPolicy::EpsilonGreedy { epsilon: 0.1 })
            }
            "greedy" => Ok(PlayoutPolicy::Greedy),
            "matrix" | "mg" => Ok(PlayoutPolicy::Matrix),
            _ => Err(Error::parse(
                "playout",
                name,
                "one of random, epsilon-greedy, greedy, matrix",
            )),
        }
    }

    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            PlayoutPolicy::Random => "random",
            PlayoutPolicy::EpsilonGreedy { .. } => "epsilon-greedy",
            PlayoutPolicy::Greedy => "greedy",
            PlayoutPolicy::Matrix => "matrix",
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        if let PlayoutPolicy::EpsilonGreedy { epsilon } = *self {
            check_range(
                "playout.epsilon",
                epsilon,
                Bound::Closed(0.0),
                Bound::Closed(1.0),
            )?;
        }
        Ok(())
    }
}

/// How the root's statistics become a move (paper Section 2, plus two for
/// simultaneous games).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields)]
pub enum FinalMove {
    /// Highest marginal mean `q_ij` (the paper preset: with one visit per child the
    /// robust child is a tie everywhere).
    Max,
    /// Most visits `n_ij`.
    Robust,
    /// An action with both the highest mean and the most visits; the search is
    /// continued (up to the same budget again) until one exists, else robust.
    RobustMax,
    /// Highest lower confidence bound `q_ij - a / sqrt(n_ij)`.
    Secure {
        /// Width `a` of the bound (>= 0).
        a: f64,
    },
    /// Sample from the marginal visit counts (for EXP3 with the exploration samples
    /// removed; for regret matching its average strategy).
    Mixed,
    /// Sample from the Nash strategy of the root's joint-action value matrix.
    Nash,
}

impl FinalMove {
    /// The rule of a short name (`max`, `robust`, `robust-max`, `secure`, `mixed`, `nash`).
    pub fn from_name(name: &str) -> Result<FinalMove> {
        match name.trim().to_ascii_lowercase().as_str() {
            "max" => Ok(FinalMove::Max),
            "robust" => Ok(FinalMove::Robust),
            "robust-max" | "robustmax" => Ok(FinalMove::RobustMax),
            "secure" => Ok(FinalMove::Secure { a: 1.0 }),
            "mixed" => Ok(FinalMove::Mixed),
            "nash" => Ok(FinalMove::Nash),
            _ => Err(Error::parse(
                "final",
                name,
                "one of max, robust, robust-max, secure, mixed, nash",
            )),
        }
    }

    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            FinalMove::Max => "max",
            FinalMove::Robust => "robust",
            FinalMove::RobustMax => "robust-max",
            FinalMove::Secure { .. } => "secure",
            FinalMove::Mixed => "mixed",
            FinalMove::Nash => "nash",
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        if let FinalMove::Secure { a } = *self {
            check_range("final.a", a, Bound::Closed(0.0), Bound::Closed(1e6))?;
        }
        Ok(())
    }
}

/// Largest tree-size budget accepted (nodes below the root).
pub const MAX_NODES: u32 = 50_000_000;
/// Largest iteration budget accepted.
pub const MAX_ITERATIONS: u64 = 10_000_000_000;

/// The default memory ceiling of one search tree, MiB: about 300,000 nodes of the
/// dogfight (see [`super::Search::bytes_per_node`]). Sized so that a phone's pool of
/// workers, each holding a tree per searching side, stays well inside its memory; a
/// bigger tree is a native choice (`memory-mb`).
pub const DEFAULT_MEMORY_MB: u32 = 128;

/// Largest memory ceiling accepted, MiB: within wasm32's 4 GiB address space (with room
/// for a second tree while it is reused and the rest of the instance) there, 64 GiB
/// natively.
#[cfg(target_arch = "wasm32")]
pub const MAX_MEMORY_MB: u32 = 1024;
/// Largest memory ceiling accepted, MiB: within wasm32's 4 GiB address space (with room
/// for a second tree while it is reused and the rest of the instance) there, 64 GiB
/// natively.
#[cfg(not(target_arch = "wasm32"))]
pub const MAX_MEMORY_MB: u32 = 65_536;

/// When a search stops. Any combination; at least one must be set. The search stops
/// when the iteration or time budget is spent; a node cap alone stops it when the tree
/// has that many nodes below the root (the paper's `M_tree`), and combined with another
/// budget it only stops growth: iterations go on without expanding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct Budget {
    /// Tree size `M_tree`: nodes below the root.
    pub nodes: Option<u32>,
    /// Iterations (selection, expansion, playout, backup).
    pub iterations: Option<u64>,
    /// Wall time, ms, read from an injected clock.
    pub time_ms: Option<f64>,
}

impl Budget {
    /// The paper's `M_tree = 9`.
    pub const PAPER: Budget = Budget {
        nodes: Some(9),
        iterations: None,
        time_ms: None,
    };

    /// Checks ranges and that something is set.
    pub fn validate(&self) -> Result<()> {
        if self.nodes.is_none() && self.iterations.is_none() && self.time_ms.is_none() {
            return Err(Error::Inconsistent {
                field: "budget".into(),
                rule: "set at least one of nodes, iterations, time_ms".into(),
            });
        }
        if let Some(n) = self.nodes
            && (n == 0 || n > MAX_NODES)
        {
            return Err(Error::range(
                "budget.nodes",
                f64::from(n),
                format!("must be an integer in [1, {MAX_NODES}]"),
            ));
        }
        if let Some(n) = self.iterations
            && (n == 0 || n > MAX_ITERATIONS)
        {
            return Err(Error::range(
                "budget.iterations",
                n as f64,
                format!("must be an integer in [1, {MAX_ITERATIONS}]"),
            ));
        }
        if let Some(t) = self.time_ms {
            check_range("budget.time_ms", t, Bound::Open(0.0), Bound::Closed(3.6e6))?;
        }
        Ok(())
    }
}

/// Everything that defines one search.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct SearchConfig {
    /// Selection policy (both players use the same one).
    pub policy: SelectionPolicy,
    /// Playout policy.
    pub playout: PlayoutPolicy,
    /// Final move selection.
    pub final_move: FinalMove,
    /// Budget.
    pub budget: Budget,
    /// Playout discount `gamma` and horizon `K_sim`.
    pub discount: Discount,
    /// Keep the subtree of the joint action played as the next root.
    pub reuse: bool,
    /// Memory ceiling of the tree, MiB: once reached the tree stops growing and
    /// iterations go on without expanding, as under a node cap (the report says so).
    pub memory_mb: u32,
}

impl SearchConfig {
    /// The paper's SMCTS-M: M_tree = 9, UCB1 c = 0.2, matrix playouts, K_sim = 10,
    /// gamma = 0.8, max child (the shaping weight w = 0.5 is part of the rules).
    pub const PAPER_M: SearchConfig = SearchConfig {
        policy: SelectionPolicy::PAPER,
        playout: PlayoutPolicy::Matrix,
        final_move: FinalMove::Max,
        budget: Budget::PAPER,
        discount: Discount::PAPER,
        reuse: false,
        memory_mb: DEFAULT_MEMORY_MB,
    };

    /// Checks every part; the error names the field.
    pub fn validate(&self) -> Result<()> {
        self.policy.validate()?;
        self.playout.validate()?;
        self.final_move.validate()?;
        self.budget.validate()?;
        self.discount.validate().map_err(|e| e.within("discount"))?;
        if self.memory_mb == 0 || self.memory_mb > MAX_MEMORY_MB {
            return Err(Error::range(
                "memory_mb",
                f64::from(self.memory_mb),
                format!("must be an integer in [1, {MAX_MEMORY_MB}] (MiB)"),
            ));
        }
        Ok(())
    }
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig::PAPER_M
    }
}
