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

use super::config::SelectionPolicy;
use super::policy::ActionTerms;
use super::report::{NashReport, RootStats};
use crate::engine::game::Player;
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

/// Most snapshots one merge reads: the most workers a page's pool runs.
pub const MAX_MERGED_SNAPSHOTS: usize = 64;

/// Most visits a snapshot from outside may count: exact as JS numbers, so that the sums
/// of [`MAX_MERGED_SNAPSHOTS`] of them cannot overflow.
const MAX_VISITS: u64 = (1 << 53) - 1;

/// Joint actions a node can have.
const JOINT_SLOTS: usize = crate::engine::game::MAX_ACTIONS * crate::engine::game::MAX_ACTIONS;

impl TreeSnapshot {
    /// Checks a snapshot that came from outside (JS): at most [`MAX_SNAPSHOT_NODES`]
    /// nodes, the root first and depth 0, every other node after its parent and one
    /// level below it, distinct joint actions among siblings, visits within 2^53,
    /// values in [0, 1], and the counting of every node (`shown children's visits +
    /// hiddenVisits = visits - ended`, `shown children + hiddenChildren = children`).
    /// Errors name the node (`nodes[4].hiddenVisits`).
    pub fn validate(&self) -> Result<()> {
        let n = self.nodes.len();
        if n == 0 || n > MAX_SNAPSHOT_NODES as usize {
            return Err(Error::range(
                "nodes",
                n as f64,
                format!("must hold 1 to {MAX_SNAPSHOT_NODES} nodes"),
            ));
        }
        let bad = |i: usize, field: &str, rule: String| Error::Inconsistent {
            field: format!("nodes[{i}].{field}"),
            rule,
        };
        let mut shown_visits = vec![0u64; n];
        let mut shown_children = vec![0u32; n];
        // (parent, a1, a2) of every node but the root: a joint action is one child.
        let mut seen = std::collections::HashSet::with_capacity(n);
        for (i, t) in self.nodes.iter().enumerate() {
            for (field, v) in [("visits", t.visits), ("ended", t.ended)] {
                if v > MAX_VISITS {
                    return Err(Error::range(
                        format!("nodes[{i}].{field}"),
                        v as f64,
                        "must be an integer in [0, 2^53 - 1]",
                    ));
                }
            }
            if !(0.0..=1.0).contains(&t.value) {
                return Err(Error::range(
                    format!("nodes[{i}].value"),
                    t.value,
                    "must be a number in [0, 1]",
                ));
            }
            if t.ended > t.visits {
                return Err(bad(i, "ended", "must be at most visits".into()));
            }
            match (i, t.parent) {
                (0, None) if t.depth == 0 => {}
                (0, _) => return Err(bad(0, "parent", "the root has none and depth 0".into())),
                (_, None) => return Err(bad(i, "parent", "only nodes[0] has none".into())),
                (_, Some(p)) => {
                    let p = p as usize;
                    if p >= i {
                        return Err(bad(i, "parent", "must come before the node".into()));
                    }
                    if t.depth != self.nodes[p].depth + 1 {
                        return Err(bad(i, "depth", "must be its parent's depth + 1".into()));
                    }
                    let (a1, a2) = (usize::from(t.a1), usize::from(t.a2));
                    let k = crate::engine::game::MAX_ACTIONS;
                    if a1 >= k || a2 >= k {
                        return Err(bad(i, "a1", format!("actions must be below {k}")));
                    }
                    if !seen.insert((p, a1, a2)) {
                        return Err(bad(
                            i,
                            "a1",
                            format!("[{a1}, {a2}] is already a child of nodes[{p}]"),
                        ));
                    }
                    shown_visits[p] += t.visits;
                    shown_children[p] += 1;
                }
            }
        }
        for (i, t) in self.nodes.iter().enumerate() {
            if shown_visits[i].checked_add(t.hidden_visits) != Some(t.visits - t.ended) {
                return Err(bad(
                    i,
                    "hiddenVisits",
                    "shown children's visits + hiddenVisits must be visits - ended".into(),
                ));
            }
            if shown_children[i].checked_add(t.hidden_children) != Some(t.children) {
                return Err(bad(
                    i,
                    "hiddenChildren",
                    "shown children + hiddenChildren must be children".into(),
                ));
            }
            if t.children as usize > JOINT_SLOTS {
                return Err(bad(i, "children", format!("at most {JOINT_SLOTS}")));
            }
        }
        Ok(())
    }
}

/// One node of a merge: the sums of the nodes of the same path in every snapshot.
struct MergedNode {
    parent: Option<u32>,
    a: [u8; 2],
    depth: u32,
    visits: u64,
    ended: u64,
    value_sum: f64,
    /// The value of the first snapshot's node: kept as it was when no other has the
    /// node (a mean re-derived from its sum may differ in the last bit).
    first: f64,
    /// Snapshots that have the node.
    sources: u32,
    terminal: bool,
    /// The most expanded children any one search reports here.
    children: u32,
    /// Merged children, by joint action (`a1 * MAX_ACTIONS + a2`).
    kids: Vec<(u8, u32)>,
}

/// Merges snapshots of searches of the same position (root-parallel workers): nodes
/// are matched by their joint-action path from the root; visits, ended visits and
/// value sums add. The result is cut to `limits` like a search's own snapshot, but
/// keeps the most visited nodes (a child never has more visits than its parent, so
/// they form the top of the merged tree), shown breadth-first with children in
/// joint-action order; what it leaves out is counted in the parents' hidden counts, so
/// the counting of [`TreeSnapshot`] holds for every node. Which joint actions a
/// search left out of its snapshot is not known, so a merged node's `children` is the
/// most that any one search expanded there, or its shown children if more.
/// `iterations`, `treeNodes` and `rootVisits` add (the nodes of every tree); `maxDepth`
/// is the deepest. Reads at most [`MAX_MERGED_SNAPSHOTS`] snapshots, each checked.
pub fn merge_snapshots(snaps: &[TreeSnapshot], limits: &TreeLimits) -> Result<TreeSnapshot> {
    limits.validate()?;
    if snaps.is_empty() || snaps.len() > MAX_MERGED_SNAPSHOTS {
        return Err(Error::range(
            "snapshots",
            snaps.len() as f64,
            format!("must hold 1 to {MAX_MERGED_SNAPSHOTS} snapshots"),
        ));
    }
    for (k, s) in snaps.iter().enumerate() {
        s.validate()
            .map_err(|e| e.within(&format!("snapshots[{k}]")))?;
    }
    let mut merged: Vec<MergedNode> = Vec::new();
    let mut at: Vec<u32> = Vec::new();
    for s in snaps {
        at.clear();
        for t in &s.nodes {
            let id = match t.parent {
                None => {
                    if merged.is_empty() {
                        merged.push(MergedNode::new(None, [0, 0], 0));
                    }
                    0
                }
                Some(p) => {
                    let p = at[p as usize];
                    let slot = t.a1 * crate::engine::game::MAX_ACTIONS as u8 + t.a2;
                    let found = merged[p as usize].kids.iter().find(|k| k.0 == slot);
                    match found {
                        Some(&(_, c)) => c,
                        None => {
                            let c = merged.len() as u32;
                            let depth = merged[p as usize].depth + 1;
                            merged.push(MergedNode::new(Some(p), [t.a1, t.a2], depth));
                            merged[p as usize].kids.push((slot, c));
                            c
                        }
                    }
                }
            };
            at.push(id);
            merged[id as usize].add(t);
        }
    }
    // A rank that does not depend on the snapshots' order: breadth-first, children in
    // joint-action order. It breaks the ties of the cut.
    for m in &mut merged {
        m.kids.sort_unstable();
    }
    let mut rank = vec![0u32; merged.len()];
    let mut order: Vec<u32> = vec![0];
    let mut cursor = 0;
    while cursor < order.len() {
        let id = order[cursor] as usize;
        rank[id] = cursor as u32;
        order.extend(merged[id].kids.iter().map(|k| k.1));
        cursor += 1;
    }
    let shown = top_nodes(&merged, &rank, limits);
    let mut index = vec![u32::MAX; merged.len()];
    let mut out: Vec<TreeNode> = Vec::with_capacity(shown.len());
    // Breadth-first over the chosen nodes, children in joint-action order.
    order.clear();
    order.push(0);
    cursor = 0;
    while cursor < order.len() {
        let id = order[cursor] as usize;
        index[id] = cursor as u32;
        let m = &merged[id];
        let kids = &m.kids;
        let mut shown_visits = 0u64;
        let mut shown_children = 0u32;
        for &(_, c) in kids {
            if shown[c as usize] {
                shown_visits += merged[c as usize].visits;
                shown_children += 1;
                order.push(c);
            }
        }
        let children = m.children.max(kids.len() as u32);
        out.push(TreeNode {
            parent: m.parent.map(|p| index[p as usize]),
            a1: m.a[0],
            a2: m.a[1],
            depth: m.depth,
            visits: m.visits,
            ended: m.ended,
            value: if m.sources == 1 {
                m.first
            } else {
                mean_or_neutral(m.value_sum, m.visits)
            },
            terminal: m.terminal,
            children,
            hidden_children: children - shown_children,
            hidden_visits: (m.visits - m.ended).saturating_sub(shown_visits),
        });
        cursor += 1;
    }
    let sum = |f: fn(&TreeSnapshot) -> u64| snaps.iter().map(f).fold(0u64, u64::saturating_add);
    Ok(TreeSnapshot {
        nodes: out,
        iterations: sum(|s| s.iterations),
        tree_nodes: sum(|s| s.tree_nodes),
        max_depth: snaps.iter().map(|s| s.max_depth).max().unwrap_or(0),
        root_visits: sum(|s| s.root_visits),
        limits: *limits,
    })
}

impl MergedNode {
    fn new(parent: Option<u32>, a: [u8; 2], depth: u32) -> Self {
        MergedNode {
            parent,
            a,
            depth,
            visits: 0,
            ended: 0,
            value_sum: 0.0,
            first: 0.5,
            sources: 0,
            terminal: false,
            children: 0,
            kids: Vec::new(),
        }
    }

    /// Adds one snapshot's node of this path.
    fn add(&mut self, t: &TreeNode) {
        if self.sources == 0 {
            self.first = t.value;
        }
        self.sources += 1;
        self.visits += t.visits;
        self.ended += t.ended;
        self.value_sum += t.value * t.visits as f64;
        self.terminal |= t.terminal;
        self.children = self.children.max(t.children);
    }
}

/// Which merged nodes a snapshot cut to `limits` shows: best first from the root (the
/// most visited, then the first in breadth-first `rank`), at most `max_nodes`, none
/// deeper than `max_depth` or with fewer than `min_visits` visits (the root always).
fn top_nodes(merged: &[MergedNode], rank: &[u32], limits: &TreeLimits) -> Vec<bool> {
    use core::cmp::Reverse;
    use std::collections::BinaryHeap;
    let mut shown = vec![false; merged.len()];
    let mut heap = BinaryHeap::new();
    heap.push((merged[0].visits, Reverse(0u32), 0u32));
    let mut count = 0;
    while let Some((_, _, id)) = heap.pop() {
        if count >= limits.max_nodes as usize {
            break;
        }
        shown[id as usize] = true;
        count += 1;
        for &(_, c) in &merged[id as usize].kids {
            let m = &merged[c as usize];
            if m.depth <= limits.max_depth && m.visits >= limits.min_visits {
                heap.push((m.visits, Reverse(rank[c as usize]), c));
            }
        }
    }
    shown
}

impl NodeDetail {
    /// A node opened from its statistics: the policy's terms, the value matrix, its
    /// Nash solution (none at a terminal node) and the node's mean, all derived from
    /// `stats`, so that a merged node is derived exactly as a search's own.
    pub(super) fn of_stats(
        path: Vec<[usize; 2]>,
        ended: u64,
        terminal: bool,
        policy: &SelectionPolicy,
        stats: RootStats,
    ) -> NodeDetail {
        NodeDetail {
            depth: path.len() as u32,
            path,
            visits: stats.visits,
            ended,
            value: mean_or_neutral(stats.value[0], stats.visits),
            terminal,
            policy: policy.name().into(),
            players: [0, 1].map(|p| super::policy::action_terms(policy, &stats.marginals[p])),
            matrix: if terminal {
                Vec::new()
            } else {
                stats.value_matrix(Player::One)
            },
            joint_visits: stats.visit_rows(),
            nash: if terminal { None } else { stats.nash_report() },
            stats,
        }
    }
}

/// Merges the details of the node of the same path opened in searches of the same
/// position (root-parallel workers): their statistics add (as the root's do) and the
/// policy's terms, the value matrix and its Nash solution are derived again from the
/// sums under `policy`. Reads at most [`MAX_MERGED_SNAPSHOTS`] details, each checked;
/// all must have the same path.
pub fn merge_node_details(details: &[NodeDetail], policy: &SelectionPolicy) -> Result<NodeDetail> {
    if details.is_empty() || details.len() > MAX_MERGED_SNAPSHOTS {
        return Err(Error::range(
            "details",
            details.len() as f64,
            format!("must hold 1 to {MAX_MERGED_SNAPSHOTS} details"),
        ));
    }
    let first = &details[0];
    if first.path.len() > MAX_PATH {
        return Err(Error::range(
            "details[0].path",
            first.path.len() as f64,
            format!("at most {MAX_PATH} joint actions"),
        ));
    }
    let mut stats: Option<RootStats> = None;
    let mut ended = 0u64;
    let mut terminal = false;
    for (k, d) in details.iter().enumerate() {
        let within = |e: Error| e.within(&format!("details[{k}]"));
        d.stats.validate().map_err(|e| within(e.within("stats")))?;
        if d.path != first.path {
            return Err(within(Error::Inconsistent {
                field: "path".into(),
                rule: "every detail must be of the same node (details[0]'s path)".into(),
            }));
        }
        if d.ended > d.stats.visits {
            return Err(within(Error::Inconsistent {
                field: "ended".into(),
                rule: "must be at most stats.visits".into(),
            }));
        }
        ended = ended.saturating_add(d.ended);
        terminal |= d.terminal;
        match &mut stats {
            None => stats = Some(d.stats.clone()),
            Some(s) => s.merge(&d.stats).map_err(within)?,
        }
    }
    let stats = stats.expect("at least one detail");
    Ok(NodeDetail::of_stats(
        first.path.clone(),
        ended,
        terminal,
        policy,
        stats,
    ))
}

/// Numbers before the nodes of a packed snapshot ([`TreeSnapshot::pack`]):
/// `iterations, treeNodes, maxDepth, rootVisits, limits.maxNodes, limits.minVisits,
/// limits.maxDepth, node count`.
pub const PACKED_HEADER: usize = 8;
/// Numbers per node of a packed snapshot: `parent (-1 for the root), a1, a2, depth,
/// visits, ended, value, terminal (0 or 1), children, hiddenChildren, hiddenVisits`.
pub const PACKED_NODE: usize = 11;

impl TreeSnapshot {
    /// The snapshot as one array of numbers (header, then the nodes in order; see
    /// [`PACKED_HEADER`] and [`PACKED_NODE`]): what a worker posts, copied at the cost
    /// of a memcpy where thousands of small objects cost milliseconds each way.
    pub fn pack(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(PACKED_HEADER + PACKED_NODE * self.nodes.len());
        out.extend_from_slice(&[
            self.iterations as f64,
            self.tree_nodes as f64,
            f64::from(self.max_depth),
            self.root_visits as f64,
            f64::from(self.limits.max_nodes),
            self.limits.min_visits as f64,
            f64::from(self.limits.max_depth),
            self.nodes.len() as f64,
        ]);
        for t in &self.nodes {
            out.extend_from_slice(&[
                t.parent.map_or(-1.0, f64::from),
                f64::from(t.a1),
                f64::from(t.a2),
                f64::from(t.depth),
                t.visits as f64,
                t.ended as f64,
                t.value,
                if t.terminal { 1.0 } else { 0.0 },
                f64::from(t.children),
                f64::from(t.hidden_children),
                t.hidden_visits as f64,
            ]);
        }
        out
    }

    /// A packed snapshot read back and checked ([`TreeSnapshot::validate`]): every
    /// number an integer in its range (the value in [0, 1]), the length the header's
    /// node count says. Errors name the index (`[19]`) or the node's field.
    pub fn unpack(data: &[f64]) -> Result<TreeSnapshot> {
        let int = |k: usize, max: u64| -> Result<u64> {
            let x = data[k];
            if x.fract() == 0.0 && (0.0..=max as f64).contains(&x) {
                Ok(x as u64)
            } else {
                Err(Error::range(
                    format!("[{k}]"),
                    x,
                    format!("must be an integer in [0, {max}]"),
                ))
            }
        };
        if data.len() < PACKED_HEADER {
            return Err(Error::Inconsistent {
                field: "length".into(),
                rule: format!("a packed snapshot has at least {PACKED_HEADER} numbers"),
            });
        }
        let count = int(7, u64::from(MAX_SNAPSHOT_NODES))? as usize;
        if data.len() != PACKED_HEADER + PACKED_NODE * count {
            return Err(Error::Inconsistent {
                field: "length".into(),
                rule: format!(
                    "{count} nodes take {} numbers, not {}",
                    PACKED_HEADER + PACKED_NODE * count,
                    data.len()
                ),
            });
        }
        let u32_max = u64::from(u32::MAX);
        let limits = TreeLimits {
            max_nodes: int(4, u32_max)? as u32,
            min_visits: int(5, MAX_VISITS)?,
            max_depth: int(6, u32_max)? as u32,
        };
        limits.validate()?;
        let mut nodes = Vec::with_capacity(count);
        for i in 0..count {
            let b = PACKED_HEADER + PACKED_NODE * i;
            let parent = if data[b] == -1.0 {
                None
            } else {
                Some(int(b, u32_max)? as u32)
            };
            let value = data[b + 6];
            if !(0.0..=1.0).contains(&value) {
                return Err(Error::range(
                    format!("[{}]", b + 6),
                    value,
                    "must be a number in [0, 1]",
                ));
            }
            nodes.push(TreeNode {
                parent,
                a1: int(b + 1, u64::from(u8::MAX))? as u8,
                a2: int(b + 2, u64::from(u8::MAX))? as u8,
                depth: int(b + 3, u32_max)? as u32,
                visits: int(b + 4, MAX_VISITS)?,
                ended: int(b + 5, MAX_VISITS)?,
                value,
                terminal: int(b + 7, 1)? == 1,
                children: int(b + 8, u32_max)? as u32,
                hidden_children: int(b + 9, u32_max)? as u32,
                hidden_visits: int(b + 10, MAX_VISITS)?,
            });
        }
        let snap = TreeSnapshot {
            nodes,
            iterations: int(0, MAX_VISITS)?,
            tree_nodes: int(1, MAX_VISITS)?,
            max_depth: int(2, u32_max)? as u32,
            root_visits: int(3, MAX_VISITS)?,
            limits,
        };
        snap.validate()?;
        Ok(snap)
    }
}
