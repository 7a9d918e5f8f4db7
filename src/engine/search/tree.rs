//! What a teacher sees of the tree: a bounded snapshot of its top, and one node opened
//! (both players' marginal tables with the selection policy's terms, the joint-value
//! matrix and its Nash solution).
//!
//! Counting. A node's `visits` counts every iteration whose path reached it. Of those,
//! the ones that went on below it made a selection step there, which added one visit
//! to one marginal of each player: `sum_a1 n_1(a1) = sum_a2 n_2(a2)` is the number of
//! iterations that passed through. The others *ended* at the node: its own first
//! visit (the playout from it when it was expanded) and every visit of a terminal
//! state. Of the passes through, each went to an expanded joint child (adding one to
//! its visits), except the playouts from a joint action that the node cap or the memory
//! ceiling kept unexpanded. So for every node
//! `visits = ended + passes` and `passes = sum of the expanded children's visits +
//! unexpanded playouts`, and a snapshot's `hidden_visits` is `passes` minus the shown
//! children's visits: read from the node's own marginals, never from a walk below it.

use serde::{Deserialize, Serialize};

use super::policy::ActionTerms;
use super::report::{NashReport, RootStats};
use crate::error::{Error, Range, Result};

/// Most nodes a snapshot shows by default.
pub const DEFAULT_SNAPSHOT_NODES: u32 = 2_000;
/// Most nodes a snapshot may show.
pub const MAX_SNAPSHOT_NODES: u32 = 20_000;

/// Which part of the tree a snapshot shows; every field is optional.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct TreeLimits {
    /// Most nodes shown, the root included (breadth-first: the top of the tree first).
    pub max_nodes: u32,
    /// Nodes with fewer visits are aggregated into their parent.
    pub min_visits: u64,
    /// Nodes deeper than this (joint actions below the root) are aggregated.
    pub max_depth: u32,
}

impl Default for TreeLimits {
    fn default() -> Self {
        TreeLimits {
            max_nodes: DEFAULT_SNAPSHOT_NODES,
            min_visits: 1,
            max_depth: u32::MAX,
        }
    }
}

impl TreeLimits {
    /// Allowed `max_nodes`.
    pub const MAX_NODES: Range = Range::integers(1, MAX_SNAPSHOT_NODES as u64);
    /// Allowed `min_visits` (exact as JS numbers).
    pub const MIN_VISITS: Range = Range::integers(0, (1 << 53) - 1);

    /// Checks the limits.
    pub fn validate(&self) -> Result<()> {
        Self::MAX_NODES.check_int("max_nodes", u64::from(self.max_nodes))?;
        Self::MIN_VISITS.check_int("min_visits", self.min_visits)?;
        Ok(())
    }
}

/// One node of a snapshot.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct TreeNode {
    /// Index of the parent in the snapshot's `nodes` (none for the root).
    pub parent: Option<u32>,
    /// Player 1's action of the joint action leading here (0 at the root).
    pub a1: u8,
    /// Player 2's action of the joint action leading here (0 at the root).
    pub a2: u8,
    /// Joint actions below the root.
    pub depth: u32,
    /// Iterations whose path reached this node.
    pub visits: u64,
    /// Of those, the ones that ended here (its first playout; every visit of a terminal).
    pub ended: u64,
    /// Player 1's mean value here, in [0, 1] (0.5 when unvisited).
    pub value: f64,
    /// A terminal state (a win or the end of the game).
    pub terminal: bool,
    /// Expanded joint children (shown or not).
    pub children: u32,
    /// Expanded joint children not shown.
    pub hidden_children: u32,
    /// Visits that went below this node and are not in a shown child: the hidden
    /// children's and the playouts from joint actions left unexpanded. For every node,
    /// `sum of the shown children's visits + hidden_visits = visits - ended`.
    pub hidden_visits: u64,
}

/// A bounded snapshot of the top of the tree, breadth-first (a parent before its
/// children, shallower nodes first).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct TreeSnapshot {
    /// The shown nodes; `nodes[0]` is the root.
    pub nodes: Vec<TreeNode>,
    /// Iterations of the search (since its budget last started).
    pub iterations: u64,
    /// Nodes below the root in the whole tree.
    pub tree_nodes: u64,
    /// Deepest node of the whole tree.
    pub max_depth: u32,
    /// Visits of the root.
    pub root_visits: u64,
    /// The limits used.
    pub limits: TreeLimits,
}

/// Player 1's mean of a value sum over `visits` (0.5 when unvisited: a neutral guess).
pub(super) fn mean_or_neutral(sum: f64, visits: u64) -> f64 {
    if visits == 0 {
        0.5
    } else {
        sum / visits as f64
    }
}

/// Most joint actions in a node's path.
pub const MAX_PATH: usize = 100_000;

/// One node opened: what each player's bandit sees there and the joint-action matrix
/// the two bandits play on.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct NodeDetail {
    /// The joint actions `[a1, a2]` from the root to the node.
    pub path: Vec<[usize; 2]>,
    /// Joint actions below the root.
    pub depth: u32,
    /// Iterations whose path reached the node.
    pub visits: u64,
    /// Of those, the ones that ended here (see [`TreeNode::ended`]).
    pub ended: u64,
    /// Player 1's mean value here, in [0, 1] (0.5 when unvisited).
    pub value: f64,
    /// A terminal state.
    pub terminal: bool,
    /// The selection policy's name.
    pub policy: String,
    /// Each player's marginal table: per action its visits, mean and the selection
    /// policy's score with its terms.
    pub players: [Vec<ActionTerms>; 2],
    /// Player 1's mean value of each joint child (rows its actions; an unexpanded one
    /// gets the node's mean, a neutral guess).
    pub matrix: Vec<Vec<f64>>,
    /// Visits of each joint child (rows player 1's actions; 0 when unexpanded).
    pub joint_visits: Vec<Vec<u64>>,
    /// The Nash solution of `matrix` (none at a terminal node).
    pub nash: Option<NashReport>,
    /// The node's mergeable statistics, as [`RootStats`] (the root's are `root_stats`).
    pub stats: RootStats,
}

/// A path step that leads nowhere: which step and why.
pub(super) fn path_error(k: usize, a: [usize; 2], rule: impl core::fmt::Display) -> Error {
    Error::Inconsistent {
        field: format!("path[{k}]"),
        rule: format!("[{}, {}]: {rule}", a[0], a[1]),
    }
}
