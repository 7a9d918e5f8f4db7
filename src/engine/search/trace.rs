//! One iteration recorded phase by phase, as the paper's Algorithm 1 names them:
//! selection, expansion, playout, backup. The record is made by the search's own
//! iteration (`Search::iterate_traced`), not by a second implementation of it.

use serde::{Deserialize, Serialize};

use super::policy::Marginal;

/// One level of the selection: the node, each player's choice and what it chose among.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SelectionStep {
    /// Depth of the node the choice was made at (0 = the root).
    pub depth: u32,
    /// Visits of that node before this iteration.
    pub visits: u64,
    /// Player 1's and player 2's chosen actions.
    pub actions: [usize; 2],
    /// True when Algorithm 1 expanded a random untried joint action here instead of
    /// selecting (UCB and Thompson at a node not fully expanded): no scores then.
    pub untried: bool,
    /// Each player's scores per action, the ones the choice was made on: UCB's indices
    /// (`None` for an untried action: infinite, tried first), Thompson's Beta draws,
    /// EXP3's or regret matching's sampling probabilities.
    pub scores: [Vec<Option<f64>>; 2],
    /// The probability each choice had (1 for the deterministic policies).
    pub probabilities: [f64; 2],
}

/// The node the iteration added.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Expansion {
    /// Its joint action `[a1, a2]` from its parent (the last selection step's node).
    pub actions: [usize; 2],
    /// Its depth.
    pub depth: u32,
    /// A terminal state.
    pub terminal: bool,
}

/// The playout: `K_sim` states from the leaf, their shaped rewards and the discounted,
/// normalised value backed up.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PlayoutTrace {
    /// The joint actions `[a1, a2]` the playout policy flew from the leaf (at most
    /// `K_sim - 1`; fewer when a terminal state was reached).
    pub actions: Vec<[usize; 2]>,
    /// Both players' shaped rewards `R^s_i(s(k))` of each state visited, `s(0)` the leaf.
    pub rewards: Vec<[f64; 2]>,
    /// The paper's `K_sim` (the discount's horizon).
    pub horizon: u32,
    /// The step at which a terminal state was reached, if one was: it pays its reward
    /// for every remaining step.
    pub terminal_at: Option<u32>,
    /// The discounted sums `sum_k gamma^k R^s_i(s(k))` (raw, before normalisation).
    pub discounted: [f64; 2],
    /// The values backed up: the discounted mean normalised onto [0, 1].
    pub value: [f64; 2],
}

/// One player's marginal of the chosen action before and after the backup.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct MarginalChange {
    /// The action.
    pub action: usize,
    /// Visits before.
    pub visits_before: u64,
    /// Mean before (0 when unvisited).
    pub mean_before: f64,
    /// Visits after.
    pub visits_after: u64,
    /// Mean after.
    pub mean_after: f64,
}

impl MarginalChange {
    pub(super) fn new(action: usize, before: &Marginal, after: &Marginal) -> Self {
        MarginalChange {
            action,
            visits_before: before.visits,
            mean_before: before.mean(),
            visits_after: after.visits,
            mean_after: after.mean(),
        }
    }
}

/// The backup at one node of the path, from the leaf up.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct BackupStep {
    /// Depth of the node.
    pub depth: u32,
    /// Its visits after the backup (one more than before).
    pub visits: u64,
    /// Player 1's and player 2's marginal of their chosen action.
    pub players: [MarginalChange; 2],
}

/// One iteration, phase by phase.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct IterationTrace {
    /// The search's iteration count after this one.
    pub iteration: u64,
    /// The path down the tree, from the root.
    pub selection: Vec<SelectionStep>,
    /// The node added; none when the path ended at a terminal state or no node could
    /// be added (the node budget `M_tree` or the memory ceiling).
    pub expansion: Option<Expansion>,
    /// The joint action played out from without a node, when the budget or the
    /// ceiling refused one.
    pub unexpanded: Option<[usize; 2]>,
    /// The playout.
    pub playout: PlayoutTrace,
    /// The backup, from the deepest node of the path up to the root. (The leaf itself,
    /// a new node or a terminal state, also gains a visit and the values.)
    pub backup: Vec<BackupStep>,
    /// The whole line from the root: the selection's joint actions then the playout's
    /// (a dogfight page flies it with `Engagement.preview(line)` as a ghost track).
    pub line: Vec<[usize; 2]>,
}
