//! Simultaneous-move Monte Carlo Tree Search (the paper's Algorithm 1, Section 5).
//!
//! A generic engine over [`SimultaneousGame`]: an arena tree (`Vec<Node>` with `u32`
//! ids), children keyed by joint action, per-player marginal statistics at each node
//! (`n_ij`, `q_ij` of Eq. 4), decoupled selection (each player's bandit on its own
//! marginals), expansion, a fixed-horizon discounted playout and backup of both
//! players' rewards.
//!
//! * **Expansion** follows Algorithm 1: a node that is not fully expanded expands a
//!   random untried joint action before any selection happens there. EXP3 and regret
//!   matching instead select first and expand the selected joint action if it is new,
//!   so that every visit is a policy sample (their convergence guarantees need it).
//! * **Budgets** ([`Budget`]): a node cap alone stops the search when the tree has
//!   that many nodes below the root (`M_tree = 9` expands the root's nine joint actions
//!   once each), or when it has stopped growing (as many iterations in a row as the cap,
//!   at least 100, added no node: selection kept returning to terminal states); with an
//!   iteration or time budget the cap only stops growth, and
//!   iterations go on without expanding (a playout from the unexpanded joint action's
//!   state is backed up through the path). Time is read from an injected [`Clock`].
//! * **Memory ceiling** ([`SearchConfig::memory_mb`]): the tree's arenas never hold
//!   more than the ceiling. It is turned into a node cap ([`Search::node_cap`], from
//!   [`Search::bytes_per_node`] at the root's action counts) that acts as the node
//!   budget does: with an iteration or time budget iterations go on without expanding;
//!   a node budget alone stops there. The arenas are reserved once for the most nodes
//!   the budget and the cap allow (so they never reallocate), and tree reuse compacts
//!   the kept subtree in place, so no second copy of the tree is ever made. Every
//!   reservation is fallible: one the allocator refuses (more than the machine or a
//!   wasm32 instance can give) leaves the arenas to grow with the tree, and a growth
//!   it refuses stops the tree there as the ceiling does, never an abort. A node
//!   with more actions than the root (a game may have them) costs more than the cap
//!   assumed: each expansion checks that the child's own tables still fit the
//!   reservation, and the tree is full when one does not ([`Search::arena_bytes`]).
//! * **Actions**: 1 to [`MAX_ACTIONS`] (64) per player; a root outside that is
//!   refused. The matrix playout and the Nash final move solve matrices with the 9 x 9
//!   solver, so they refuse a root with more than [`solver::MAX_ACTIONS`] actions (a
//!   deeper state with more plays out at random, and a Nash final move there falls back
//!   to the robust child).
//! * **Anytime**: [`Search::run`] continues a search by at most `n` iterations and
//!   reports progress; the best move and the report can be read at any point.
//! * **Tree reuse**: [`Search::advance`] keeps the subtree of the joint action played.
//! * **Root-parallel merge**: [`RootStats`] of independent searches add up exactly.

mod config;
mod discount;
pub mod options;
mod playout;
pub mod policy;
mod report;
mod trace;
mod tree;

pub use config::{
    Budget, DEFAULT_MEMORY_MB, FinalMove, MAX_ITERATIONS, MAX_MEMORY_MB, MAX_NODES, PlayoutPolicy,
    SearchConfig, SelectionPolicy,
};
pub use discount::{Discount, normalise_mean, payoff_scale};
pub use playout::Playout;
pub use policy::{ActionTerms, Marginal};
pub use report::{NashReport, PlayerReport, RootStats, SearchReport, choose};
pub use trace::{
    BackupStep, Expansion, IterationTrace, MarginalChange, PlayoutTrace, SelectionStep,
};
pub use tree::{
    DEFAULT_SNAPSHOT_NODES, MAX_MERGED_SNAPSHOTS, MAX_PATH, MAX_SNAPSHOT_NODES, NodeDetail,
    PACKED_HEADER, PACKED_NODE, TreeLimits, TreeNode, TreeSnapshot, merge_node_details,
    merge_snapshots,
};

use crate::engine::game::{MAX_ACTIONS, Player, SimultaneousGame};
use crate::engine::rng::Rng;
use crate::engine::solver;
use crate::error::{Error, Result};

/// Milliseconds from some fixed origin; injected so that the core reads no clock.
pub trait Clock {
    /// The current time, ms.
    fn now_ms(&self) -> f64;
    /// False for a clock that never advances ([`NoClock`]).
    fn is_real(&self) -> bool {
        true
    }
    /// Called between chunks of long work (a search's iterations): lets a host that
    /// watches for hung work see that this one is alive. Must be cheap.
    fn tick(&self) {}
}

/// A clock that never advances: for searches without a time budget.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoClock;

impl Clock for NoClock {
    fn now_ms(&self) -> f64 {
        0.0
    }
    fn is_real(&self) -> bool {
        false
    }
}

impl<F: Fn() -> f64> Clock for F {
    fn now_ms(&self) -> f64 {
        self()
    }
}

const NONE: u32 = u32::MAX;

/// Longest principal line reported.
const MAX_LINE: usize = 64;

#[derive(Clone, Debug)]
struct Node<S> {
    state: S,
    /// Index of this node's joint action in the parent's children (`a1 * n2 + a2`).
    joint: u16,
    n: [u8; 2],
    terminal: bool,
    depth: u32,
    /// Untried joint actions left.
    untried: u16,
    visits: u64,
    /// Sums of normalised rewards `Q_1`, `Q_2`.
    value: [f64; 2],
    /// Offset of the `n1 * n2` child ids in `Search::children` (NONE when terminal).
    children: u32,
    /// Offset of the `n1 + n2` marginals in `Search::marginals`.
    marginals: u32,
}

#[derive(Clone, Copy, Debug)]
struct Step {
    node: u32,
    actions: [u16; 2],
    probs: [f64; 2],
}

/// A node of a search's tree, by id: valid until [`Search::advance`] or
/// [`Search::reset`] renumbers the tree (iterations only add nodes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct NodeId(u32);

/// How far a search has got.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Progress {
    /// Iterations run so far (since creation or the last [`Search::restart_budget`]).
    pub iterations: u64,
    /// Nodes below the root.
    pub nodes: u64,
    /// Time spent, ms (0 without a clock).
    pub elapsed_ms: f64,
    /// True when the budget is spent (or nothing is left to search).
    pub done: bool,
    /// True once the memory ceiling stopped the tree's growth.
    pub ceiling_reached: bool,
}

/// An SMCTS search over a simultaneous-move game.
#[derive(Clone, Debug)]
pub struct Search<G: SimultaneousGame> {
    game: G,
    config: SearchConfig,
    nodes: Vec<Node<G::State>>,
    children: Vec<u32>,
    marginals: Vec<Marginal>,
    rng: Rng,
    iterations: u64,
    max_depth: u32,
    /// Non-terminal nodes with untried joint actions.
    open: u64,
    started_ms: Option<f64>,
    elapsed_ms: f64,
    /// Consecutive iterations that added no node (see [`Search::spent`]).
    stalled: u64,
    path: Vec<Step>,
    playout: Playout<G::State>,
    /// Most nodes below the root that fit in the memory ceiling.
    node_cap: u64,
    /// Largest `n1 * n2` and `n1 + n2` the arenas' growth is planned for.
    block: [usize; 2],
    /// True once an expansion was refused for want of memory.
    ceiling_reached: bool,
    /// True once a child's tables did not fit the arenas' reservation (a node with more
    /// actions than the root's, which the node cap was derived from): no more growth
    /// until the tree is pruned or reset.
    full: bool,
}

impl<G: SimultaneousGame + Clone> Search<G> {
    /// A search from `root` with the given configuration, seeded by `seed`.
    pub fn new(game: G, root: G::State, config: SearchConfig, seed: u64) -> Result<Self> {
        config.validate()?;
        check_actions(&game, &root, &config)?;
        let mut s = Search {
            playout: Playout::new(config.playout, &config.discount),
            game,
            config,
            nodes: Vec::new(),
            children: Vec::new(),
            marginals: Vec::new(),
            rng: Rng::new(seed),
            iterations: 0,
            max_depth: 0,
            open: 0,
            started_ms: None,
            elapsed_ms: 0.0,
            stalled: 0,
            path: Vec::new(),
            node_cap: 0,
            block: [0, 0],
            ceiling_reached: false,
            full: false,
        };
        let (n1, n2) = s.action_counts(&root);
        s.block = [(n1 * n2).max(1), n1 + n2];
        s.node_cap = (u64::from(config.memory_mb) << 20) / s.bytes_per_node() as u64;
        s.node_cap = s.node_cap.saturating_sub(1).max(1);
        s.reserve_arenas();
        s.add_root(root);
        Ok(s)
    }

    /// Reserves, once, room for the most nodes this search can make (the node cap, or
    /// fewer when its budget says so: one node per iteration at most), so that the
    /// arenas never reallocate while the tree grows. Growing by doubling would hold the
    /// old and the new block at once, and in wasm leave the freed ones in the linear
    /// memory for good (measured: 1.74 times the tree). Reserved pages the tree never
    /// reaches are never touched, so they cost address space, not memory.
    ///
    /// The reservation may be refused (a ceiling above what the allocator can give: a
    /// wasm32 instance past its 4 GiB, an operating system that will not promise that
    /// much): it is asked for fallibly, and when refused the arenas grow as the tree
    /// does ([`Search::reserve_node`]), where a refusal stops the growth instead of
    /// aborting.
    fn reserve_arenas(&mut self) {
        let b = &self.config.budget;
        let mut most = self.node_cap;
        if let Some(n) = b.nodes {
            most = most.min(u64::from(n));
        }
        if let (Some(n), None) = (b.iterations, b.time_ms) {
            most = most.min(n);
        }
        let most = usize::try_from(most)
            .unwrap_or(usize::MAX)
            .saturating_add(1);
        let reserved = self.nodes.try_reserve_exact(most).is_ok()
            && self
                .children
                .try_reserve_exact(most.saturating_mul(self.block[0]))
                .is_ok()
            && self
                .marginals
                .try_reserve_exact(most.saturating_mul(self.block[1]))
                .is_ok();
        if !reserved {
            // Whatever part was granted goes back: growing from nothing holds no more
            // than the tree needs.
            self.nodes = Vec::new();
            self.children = Vec::new();
            self.marginals = Vec::new();
        }
    }

    /// Bytes one node below the root costs in the arenas: the node with its state, its
    /// joint-action child ids and both players' marginals (at the root's action counts;
    /// about 460 bytes for the dogfight, 14 KB at 50 x 50 actions).
    pub fn bytes_per_node(&self) -> usize {
        core::mem::size_of::<Node<G::State>>()
            + self.block[0] * core::mem::size_of::<u32>()
            + self.block[1] * core::mem::size_of::<Marginal>()
    }

    /// Bytes the tree's arenas hold (their capacity, used or not): never above the
    /// memory ceiling, whatever the action counts of the nodes below the root.
    pub fn arena_bytes(&self) -> usize {
        self.nodes.capacity() * core::mem::size_of::<Node<G::State>>()
            + self.children.capacity() * core::mem::size_of::<u32>()
            + self.marginals.capacity() * core::mem::size_of::<Marginal>()
    }

    /// The most child ids and marginals the arenas may hold: the node cap's nodes at
    /// the root's action counts, what [`Search::reserve_arenas`] plans for.
    fn arena_limits(&self) -> [usize; 2] {
        let most = self.node_cap as usize + 1;
        [most * self.block[0], most * self.block[1]]
    }

    /// Most nodes below the root under the memory ceiling.
    pub fn node_cap(&self) -> u64 {
        self.node_cap
    }

    /// True once the memory ceiling stopped the tree's growth.
    pub fn ceiling_reached(&self) -> bool {
        self.ceiling_reached
    }

    fn action_counts(&self, state: &G::State) -> (usize, usize) {
        if self.game.is_terminal(state) {
            (0, 0)
        } else {
            (
                self.game
                    .num_actions(state, Player::One)
                    .clamp(1, MAX_ACTIONS),
                self.game
                    .num_actions(state, Player::Two)
                    .clamp(1, MAX_ACTIONS),
            )
        }
    }

    /// The game searched.
    pub fn game(&self) -> &G {
        &self.game
    }

    /// The configuration.
    pub fn config(&self) -> &SearchConfig {
        &self.config
    }

    /// The root's state.
    pub fn root_state(&self) -> &G::State {
        &self.nodes[0].state
    }

    /// Iterations so far.
    pub fn iterations(&self) -> u64 {
        self.iterations
    }

    /// Nodes below the root (the paper's tree size).
    pub fn nodes_below_root(&self) -> u64 {
        self.nodes.len() as u64 - 1
    }

    /// Deepest node, in joint actions below the root.
    pub fn max_depth(&self) -> u32 {
        self.max_depth
    }

    /// Replaces the search's random stream (e.g. one fresh seed per decision).
    pub fn reseed(&mut self, seed: u64) {
        self.rng = Rng::new(seed);
    }

    /// Starts the iteration and time budgets afresh (the tree is kept): for the next
    /// decision of a reused tree.
    pub fn restart_budget(&mut self) {
        self.iterations = 0;
        self.stalled = 0;
        self.started_ms = None;
        self.elapsed_ms = 0.0;
    }

    /// Replaces the budget (e.g. to continue a robust-max search).
    pub fn set_budget(&mut self, budget: Budget) -> Result<()> {
        budget.validate()?;
        self.config.budget = budget;
        Ok(())
    }

    /// Room for one more node in all three arenas, growing each by doubling but never
    /// past what the node cap needs, so that capacity stays within the ceiling. False
    /// when the allocator refuses even the node's own room: the tree is then full.
    fn reserve_node(&mut self, n1: usize, n2: usize) -> bool {
        let [children, marginals] = self.arena_limits();
        grow_within(&mut self.nodes, 1, self.node_cap as usize + 1)
            && grow_within(&mut self.children, n1 * n2, children)
            && grow_within(&mut self.marginals, n1 + n2, marginals)
    }

    /// The root of a new tree. Its tables are one node's (kilobytes), so when even
    /// fallible growth is refused they are reserved as any small allocation is.
    fn add_root(&mut self, root: G::State) {
        let (n1, n2) = self.action_counts(&root);
        if !self.reserve_node(n1, n2) {
            self.nodes.reserve_exact(1);
            self.children.reserve_exact(n1 * n2);
            self.marginals.reserve_exact(n1 + n2);
        }
        self.push_node(root, 0, 0);
    }

    /// Adds a node, or gives its state back when the arenas cannot grow to hold it.
    fn add_node(
        &mut self,
        state: G::State,
        joint: u16,
        depth: u32,
    ) -> core::result::Result<u32, G::State> {
        let (n1, n2) = self.action_counts(&state);
        if self.reserve_node(n1, n2) {
            Ok(self.push_node(state, joint, depth))
        } else {
            Err(state)
        }
    }

    /// Adds a node where the arenas have room for it (no allocation then).
    fn push_node(&mut self, state: G::State, joint: u16, depth: u32) -> u32 {
        let terminal = self.game.is_terminal(&state);
        let (n1, n2) = self.action_counts(&state);
        let id = self.nodes.len() as u32;
        let children = if terminal {
            NONE
        } else {
            let off = self.children.len() as u32;
            self.children.resize(self.children.len() + n1 * n2, NONE);
            off
        };
        let marginals = self.marginals.len() as u32;
        self.marginals
            .resize(self.marginals.len() + n1 + n2, Marginal::default());
        if !terminal {
            self.open += 1;
        }
        self.max_depth = self.max_depth.max(depth);
        self.nodes.push(Node {
            state,
            joint,
            n: [n1 as u8, n2 as u8],
            terminal,
            depth,
            untried: (n1 * n2) as u16,
            visits: 0,
            value: [0.0; 2],
            children,
            marginals,
        });
        id
    }

    /// Adds the child of `node` after `(a1, a2)` and returns its id; or returns its
    /// state, unexpanded, when the child's tables do not fit the arenas' reservation
    /// (then the tree is full: see [`Search::arena_limits`]).
    fn expand(&mut self, node: u32, a1: usize, a2: usize) -> core::result::Result<u32, G::State> {
        let nd = &self.nodes[node as usize];
        let n2 = nd.n[1] as usize;
        let joint = a1 * n2 + a2;
        let state = self.game.transition(&nd.state, a1, a2);
        let depth = nd.depth + 1;
        let slot = nd.children as usize + joint;
        let (c1, c2) = self.action_counts(&state);
        let [children, marginals] = self.arena_limits();
        let blocks = if self.game.is_terminal(&state) {
            0
        } else {
            c1 * c2
        };
        if self.children.len() + blocks > children || self.marginals.len() + c1 + c2 > marginals {
            self.full = true;
            self.ceiling_reached = true;
            return Err(state);
        }
        let child = match self.add_node(state, joint as u16, depth) {
            Ok(child) => child,
            Err(state) => {
                // The allocator refused the room: a ceiling below the configured one.
                self.full = true;
                self.ceiling_reached = true;
                return Err(state);
            }
        };
        self.children[slot] = child;
        let nd = &mut self.nodes[node as usize];
        nd.untried -= 1;
        if nd.untried == 0 {
            self.open -= 1;
        }
        if self.at_ceiling() {
            self.ceiling_reached = true;
        }
        Ok(child)
    }

    fn can_expand(&self) -> bool {
        self.config
            .budget
            .nodes
            .is_none_or(|cap| self.nodes_below_root() < u64::from(cap))
            && self.nodes_below_root() < self.node_cap
            && !self.full
    }

    /// True when the memory ceiling, not the node budget, is what stops growth now.
    fn at_ceiling(&self) -> bool {
        let below = self.nodes_below_root();
        self.full
            && self
                .config
                .budget
                .nodes
                .is_none_or(|cap| below < u64::from(cap))
            || below >= self.node_cap
                && self
                    .config
                    .budget
                    .nodes
                    .is_none_or(|cap| u64::from(cap) > self.node_cap)
    }

    /// Is the budget spent (before running another iteration)?
    fn spent(&self, now: f64) -> bool {
        let b = &self.config.budget;
        if self.nodes[0].terminal {
            return true;
        }
        if let Some(n) = b.iterations
            && self.iterations >= n
        {
            return true;
        }
        if let Some(t) = b.time_ms
            && now - self.started_ms.unwrap_or(now) + self.elapsed_ms >= t
            && self.started_ms.is_some()
        {
            return true;
        }
        if b.iterations.is_none() && b.time_ms.is_none() {
            // A node cap alone: done when reached, or when nothing is left to expand, or
            // when the tree has stopped growing: selection can keep returning to terminal
            // states (a won position, say), where no node can be added, and then the cap
            // would never be reached. "Stopped" means as many iterations in a row as the
            // cap (at least 100) added no node.
            let patience = u64::from(b.nodes.unwrap_or(0)).max(100);
            return !self.can_expand() || self.open == 0 || self.stalled >= patience;
        }
        false
    }

    /// Runs at most `n` more iterations within the budget and reports progress.
    pub fn run(&mut self, n: u64, clock: &dyn Clock) -> Progress {
        let t0 = clock.now_ms();
        if self.started_ms.is_none() {
            self.started_ms = Some(t0);
        }
        let mut done = false;
        let mut now = t0;
        for _ in 0..n {
            if self.config.budget.time_ms.is_some() {
                now = clock.now_ms();
            }
            if self.spent(now) {
                done = true;
                break;
            }
            self.iterate();
        }
        if !done {
            if self.config.budget.time_ms.is_some() {
                now = clock.now_ms();
            }
            done = self.spent(now);
        }
        Progress {
            iterations: self.iterations,
            nodes: self.nodes_below_root(),
            elapsed_ms: now - self.started_ms.unwrap_or(now) + self.elapsed_ms,
            done,
            ceiling_reached: self.ceiling_reached,
        }
    }

    /// Runs until the budget is spent. A time budget needs a real clock: with
    /// [`NoClock`] and only a time budget this is refused.
    pub fn complete(&mut self, clock: &dyn Clock) -> Result<Progress> {
        let b = &self.config.budget;
        if b.iterations.is_none() && b.nodes.is_none() && !clock.is_real() {
            return Err(Error::Inconsistent {
                field: "budget.time_ms".into(),
                rule: "a time budget alone needs a clock (none was given)".into(),
            });
        }
        // Small chunks with a real clock, so that its tick comes often.
        let chunk = if clock.is_real() { 1 << 8 } else { 1 << 12 };
        loop {
            let p = self.run(chunk, clock);
            if p.done {
                return Ok(p);
            }
            clock.tick();
        }
    }

    /// One iteration: selection (with expansion), playout, backup.
    fn iterate(&mut self) {
        self.iterate_with(None);
    }

    /// One iteration recorded phase by phase (the paper's Algorithm 1: selection,
    /// expansion, playout, backup): the same iteration as every other, run by the same
    /// code, so the search afterwards is exactly what one more iteration of `run`
    /// would have made it (same statistics, same random stream). It runs whatever the
    /// budget says (a teacher may step past it), except at a terminal root, where
    /// there is nothing to search. For the dogfight, `trace.line` (the selection's
    /// joint actions then the playout's) is what `Engagement.preview(line)` flies as a
    /// ghost track.
    pub fn iterate_traced(&mut self) -> Result<IterationTrace> {
        if self.nodes[0].terminal {
            return Err(Error::Inconsistent {
                field: "search".into(),
                rule: "the root is a terminal state: there is nothing to search".into(),
            });
        }
        let mut trace = IterationTrace::default();
        self.iterate_with(Some(&mut trace));
        trace.line = trace
            .selection
            .iter()
            .map(|s| s.actions)
            .chain(trace.playout.actions.iter().copied())
            .collect();
        Ok(trace)
    }

    /// The iteration itself; `trace`, when given, is filled as it goes (untraced, each
    /// record is one never-taken branch).
    #[inline(always)]
    fn iterate_with(&mut self, mut trace: Option<&mut IterationTrace>) {
        let nodes_before = self.nodes_below_root();
        let can_expand = self.can_expand();
        let select_first = matches!(
            self.config.policy,
            SelectionPolicy::Exp3 { .. } | SelectionPolicy::RegretMatching { .. }
        );
        let policy = self.config.policy;
        self.path.clear();
        let mut node = 0u32;
        let mut detached: Option<G::State> = None;
        loop {
            let nd = &self.nodes[node as usize];
            if nd.terminal {
                break;
            }
            let [n1, n2] = [nd.n[0] as usize, nd.n[1] as usize];
            if !select_first && nd.untried > 0 && can_expand {
                // Algorithm 1: expand a random untried joint action.
                let pick = self.rng.below(u32::from(nd.untried));
                let base = nd.children as usize;
                let joint = (0..n1 * n2)
                    .filter(|&j| self.children[base + j] == NONE)
                    .nth(pick as usize)
                    .unwrap_or(0);
                let (a1, a2) = (joint / n2, joint % n2);
                self.path.push(Step {
                    node,
                    actions: [a1 as u16, a2 as u16],
                    probs: [1.0, 1.0],
                });
                if let Some(t) = trace.as_deref_mut() {
                    t.selection.push(SelectionStep {
                        depth: nd.depth,
                        visits: nd.visits,
                        actions: [a1, a2],
                        untried: true,
                        scores: [Vec::new(), Vec::new()],
                        probabilities: [1.0, 1.0],
                    });
                }
                let expanded = self.expand(node, a1, a2);
                (node, detached) = self.settle(expanded, trace.as_deref_mut(), [a1, a2]);
                break;
            }
            let m = nd.marginals as usize;
            // Only a trace reads the scores: untraced, nothing is allocated or zeroed.
            let mut scores = if trace.is_some() {
                [vec![0.0f64; n1], vec![0.0f64; n2]]
            } else {
                [Vec::new(), Vec::new()]
            };
            let [s1, s2] = &mut scores;
            let (a1, p1) = policy::select(
                &policy,
                &self.marginals[m..m + n1],
                &mut self.rng,
                trace.is_some().then_some(&mut s1[..]),
            );
            let (a2, p2) = policy::select(
                &policy,
                &self.marginals[m + n1..m + n1 + n2],
                &mut self.rng,
                trace.is_some().then_some(&mut s2[..]),
            );
            self.path.push(Step {
                node,
                actions: [a1 as u16, a2 as u16],
                probs: [p1, p2],
            });
            if let Some(t) = trace.as_deref_mut() {
                let finite = |v: &[f64]| v.iter().map(|&x| x.is_finite().then_some(x)).collect();
                t.selection.push(SelectionStep {
                    depth: nd.depth,
                    visits: nd.visits,
                    actions: [a1, a2],
                    untried: false,
                    scores: [finite(&scores[0]), finite(&scores[1])],
                    probabilities: [p1, p2],
                });
            }
            let child = self.children[nd.children as usize + a1 * n2 + a2];
            if child == NONE {
                let expanded = if can_expand {
                    self.expand(node, a1, a2)
                } else {
                    Err(self.game.transition(&nd.state, a1, a2))
                };
                (node, detached) = self.settle(expanded, trace.as_deref_mut(), [a1, a2]);
                break;
            }
            node = child;
        }
        let playout_trace = trace.as_deref_mut().map(|t| &mut t.playout);
        let values = match &detached {
            Some(s) => self
                .playout
                .run(&self.game, s, &mut self.rng, playout_trace),
            None => self.playout.run(
                &self.game,
                &self.nodes[node as usize].state,
                &mut self.rng,
                playout_trace,
            ),
        };
        if node != NONE {
            let nd = &mut self.nodes[node as usize];
            nd.visits += 1;
            nd.value[0] += values[0];
            nd.value[1] += values[1];
        }
        for step in self.path.iter().rev() {
            let nd = &mut self.nodes[step.node as usize];
            nd.visits += 1;
            nd.value[0] += values[0];
            nd.value[1] += values[1];
            let (m, n1, n2) = (nd.marginals as usize, nd.n[0] as usize, nd.n[1] as usize);
            let [a1, a2] = [step.actions[0] as usize, step.actions[1] as usize];
            let (depth, visits) = (nd.depth, nd.visits);
            let before = [self.marginals[m + a1], self.marginals[m + n1 + a2]];
            policy::update(
                &policy,
                &mut self.marginals[m..m + n1],
                a1,
                step.probs[0],
                values[0],
            );
            policy::update(
                &policy,
                &mut self.marginals[m + n1..m + n1 + n2],
                a2,
                step.probs[1],
                values[1],
            );
            if let Some(t) = trace.as_deref_mut() {
                t.backup.push(BackupStep {
                    depth,
                    visits,
                    players: [
                        MarginalChange::new(a1, &before[0], &self.marginals[m + a1]),
                        MarginalChange::new(a2, &before[1], &self.marginals[m + n1 + a2]),
                    ],
                });
            }
        }
        self.iterations += 1;
        if let Some(t) = trace {
            t.iteration = self.iterations;
        }
        let grew = self.nodes.len() as u64 - 1 > nodes_before;
        self.stalled = if grew { 0 } else { self.stalled + 1 };
    }

    /// Where a selection ends after `(a1, a2)` was tried for expansion: at the new child,
    /// or (`NONE`, unexpanded) at the state the playout starts from.
    fn settle(
        &self,
        expanded: core::result::Result<u32, G::State>,
        trace: Option<&mut IterationTrace>,
        a: [usize; 2],
    ) -> (u32, Option<G::State>) {
        match expanded {
            Ok(child) => {
                self.trace_expansion(trace, child, a);
                (child, None)
            }
            Err(state) => {
                if let Some(t) = trace {
                    t.unexpanded = Some(a);
                }
                (NONE, Some(state))
            }
        }
    }

    fn trace_expansion(&self, trace: Option<&mut IterationTrace>, node: u32, a: [usize; 2]) {
        if let Some(t) = trace {
            let nd = &self.nodes[node as usize];
            t.expansion = Some(Expansion {
                actions: a,
                depth: nd.depth,
                terminal: nd.terminal,
            });
        }
    }

    /// The root's statistics: marginals and the joint-action matrix (mergeable).
    pub fn root_stats(&self) -> RootStats {
        self.node_stats(0)
    }

    fn node_stats(&self, id: u32) -> RootStats {
        let nd = &self.nodes[id as usize];
        let [n1, n2] = [nd.n[0] as usize, nd.n[1] as usize];
        let m = nd.marginals as usize;
        let mut joint_visits = vec![0u64; n1 * n2];
        let mut joint_value = vec![[0.0f64; 2]; n1 * n2];
        if !nd.terminal {
            for j in 0..n1 * n2 {
                let c = self.children[nd.children as usize + j];
                if c != NONE {
                    let cn = &self.nodes[c as usize];
                    joint_visits[j] = cn.visits;
                    joint_value[j] = cn.value;
                }
            }
        }
        RootStats {
            actions: [n1, n2],
            visits: nd.visits,
            value: nd.value,
            marginals: [
                self.marginals[m..m + n1].to_vec(),
                self.marginals[m + n1..m + n1 + n2].to_vec(),
            ],
            joint_visits,
            joint_value,
        }
    }

    /// The root's node, for walking the tree with [`Search::child_node`].
    pub fn root_node(&self) -> NodeId {
        NodeId(0)
    }

    /// The child of `node` after the joint action `(a1, a2)`, if it was expanded.
    pub fn child_node(&self, node: NodeId, a1: usize, a2: usize) -> Option<NodeId> {
        let nd = self.nodes.get(node.0 as usize)?;
        let (n1, n2) = (nd.n[0] as usize, nd.n[1] as usize);
        if nd.terminal || a1 >= n1 || a2 >= n2 {
            return None;
        }
        let c = self.children[nd.children as usize + a1 * n2 + a2];
        (c != NONE).then_some(NodeId(c))
    }

    /// The mean strategy of `player` that the search leaves at `node`: the
    /// distribution of the mixed final move there ([`FinalMove::Mixed`]), i.e. regret
    /// matching's average strategy, EXP3's visit frequencies without the expected
    /// exploration samples, and the other policies' visit frequencies; uniform where the
    /// node has no statistics yet (a leaf, never selected from).
    pub fn mean_strategy(&self, node: NodeId, player: Player) -> Vec<f64> {
        let mixed = SearchConfig {
            final_move: FinalMove::Mixed,
            ..self.config
        };
        self.node_stats(node.0).final_distribution(player, &mixed).0
    }

    /// The statistics of the root's child after the joint action `(a1, a2)`, if it was
    /// expanded: what the root would show after [`Search::advance`] to it.
    pub fn child_stats(&self, a1: usize, a2: usize) -> Option<RootStats> {
        let root = &self.nodes[0];
        let (n1, n2) = (root.n[0] as usize, root.n[1] as usize);
        if root.terminal || a1 >= n1 || a2 >= n2 {
            return None;
        }
        let c = self.children[root.children as usize + a1 * n2 + a2];
        (c != NONE).then(|| self.node_stats(c))
    }

    /// A bounded snapshot of the top of the tree (see [`TreeSnapshot`] and the counting
    /// in `tree.rs`): a breadth-first walk that stops at `limits.max_nodes` shown
    /// nodes, so it reads at most `max_nodes` nodes and their child slots whatever the
    /// tree's size; what it does not show is counted from the shown nodes' marginals.
    pub fn tree_snapshot(&self, limits: &TreeLimits) -> Result<TreeSnapshot> {
        limits.validate()?;
        let most = limits.max_nodes as usize;
        let mut ids: Vec<u32> = Vec::with_capacity(most.min(self.nodes.len()));
        let mut out: Vec<TreeNode> = Vec::with_capacity(ids.capacity());
        let root = &self.nodes[0];
        ids.push(0);
        out.push(self.tree_node(root, None, [0, 0]));
        let mut cursor = 0;
        while cursor < ids.len() {
            let nd = &self.nodes[ids[cursor] as usize];
            let mut shown_visits = 0u64;
            if !nd.terminal {
                let n2 = nd.n[1] as usize;
                let count = nd.n[0] as usize * n2;
                let base = nd.children as usize;
                for j in 0..count {
                    let c = self.children[base + j];
                    if c == NONE {
                        continue;
                    }
                    out[cursor].children += 1;
                    let cn = &self.nodes[c as usize];
                    if out.len() < most
                        && cn.depth <= limits.max_depth
                        && cn.visits >= limits.min_visits
                    {
                        shown_visits += cn.visits;
                        ids.push(c);
                        let a = [(j / n2) as u8, (j % n2) as u8];
                        out.push(self.tree_node(cn, Some(cursor as u32), a));
                    } else {
                        out[cursor].hidden_children += 1;
                    }
                }
            }
            let t = &mut out[cursor];
            t.hidden_visits = (t.visits - t.ended).saturating_sub(shown_visits);
            cursor += 1;
        }
        Ok(TreeSnapshot {
            nodes: out,
            iterations: self.iterations,
            tree_nodes: self.nodes_below_root(),
            max_depth: self.max_depth,
            root_visits: root.visits,
            limits: *limits,
        })
    }

    /// The node reached from the root by the joint actions of `path` (`[a1, a2]` each),
    /// opened: both players' marginal tables with the selection policy's terms, the
    /// joint-value matrix of its children and that matrix's Nash solution. An error
    /// names the first step that leads to no expanded node.
    pub fn node_detail(&self, path: &[[usize; 2]]) -> Result<NodeDetail> {
        if path.len() > MAX_PATH {
            return Err(Error::range(
                "path",
                path.len() as f64,
                format!("at most {MAX_PATH} joint actions"),
            ));
        }
        let mut id = 0u32;
        for (k, &[a1, a2]) in path.iter().enumerate() {
            let nd = &self.nodes[id as usize];
            let [n1, n2] = [nd.n[0] as usize, nd.n[1] as usize];
            if nd.terminal {
                return Err(tree::path_error(k, [a1, a2], "the node before is terminal"));
            }
            if a1 >= n1 || a2 >= n2 {
                return Err(tree::path_error(
                    k,
                    [a1, a2],
                    format_args!("actions must be below [{n1}, {n2}]"),
                ));
            }
            id = self.children[nd.children as usize + a1 * n2 + a2];
            if id == NONE {
                return Err(tree::path_error(k, [a1, a2], "never expanded"));
            }
        }
        let nd = &self.nodes[id as usize];
        let ended = self.tree_node(nd, None, [0, 0]).ended;
        Ok(NodeDetail::of_stats(
            path.to_vec(),
            ended,
            nd.terminal,
            &self.config.policy,
            self.node_stats(id),
        ))
    }

    fn tree_node(&self, nd: &Node<G::State>, parent: Option<u32>, a: [u8; 2]) -> TreeNode {
        let m = nd.marginals as usize;
        let through = policy::passes(&self.marginals[m..m + nd.n[0] as usize]);
        TreeNode {
            parent,
            a1: a[0],
            a2: a[1],
            depth: nd.depth,
            visits: nd.visits,
            ended: nd.visits.saturating_sub(through),
            value: tree::mean_or_neutral(nd.value[0], nd.visits),
            terminal: nd.terminal,
            children: 0,
            hidden_children: 0,
            hidden_visits: 0,
        }
    }

    /// The principal joint-action line: from the root, the most visited child each time.
    pub fn principal_line(&self) -> Vec<[usize; 2]> {
        let mut line = Vec::new();
        let mut id = 0u32;
        while line.len() < MAX_LINE {
            let nd = &self.nodes[id as usize];
            if nd.terminal {
                break;
            }
            let n2 = nd.n[1] as usize;
            let count = nd.n[0] as usize * n2;
            let best = (0..count)
                .filter_map(|j| {
                    let c = self.children[nd.children as usize + j];
                    (c != NONE).then(|| (j, c, self.nodes[c as usize].visits))
                })
                .max_by_key(|&(j, _, v)| (v, core::cmp::Reverse(j)));
            match best {
                Some((j, c, v)) if v > 0 => {
                    line.push([j / n2, j % n2]);
                    id = c;
                }
                _ => break,
            }
        }
        line
    }

    /// The final move of `player` under the configured rule, sampled where the rule is
    /// mixed, with ties broken at random from the search's stream.
    pub fn best(&mut self, player: Player) -> usize {
        let stats = self.root_stats();
        choose(&stats, player, &self.config, &mut self.rng)
    }

    /// The full report of the root (marginals, root matrix, Nash strategy, line).
    pub fn report(&self) -> SearchReport {
        let mut r = SearchReport::new(
            &self.game,
            self.root_stats(),
            &self.config,
            self.iterations,
            self.nodes_below_root(),
            self.max_depth,
            self.principal_line(),
        );
        r.ceiling_reached = self.ceiling_reached;
        r
    }

    /// Tree reuse: after the joint action `(a1, a2)` was played, the subtree below it
    /// becomes the tree (its statistics unchanged); without such a child the tree
    /// restarts from the successor state. Returns true when a subtree was kept.
    pub fn advance(&mut self, a1: usize, a2: usize) -> bool {
        let root = &self.nodes[0];
        let (n1, n2) = (root.n[0] as usize, root.n[1] as usize);
        let child = if root.terminal || a1 >= n1 || a2 >= n2 {
            NONE
        } else {
            self.children[root.children as usize + a1 * n2 + a2]
        };
        if child == NONE {
            let next = if root.terminal {
                root.state.clone()
            } else {
                self.game
                    .transition(&root.state, a1.min(n1 - 1), a2.min(n2 - 1))
            };
            self.reset(next);
            return false;
        }
        self.reroot(child);
        true
    }

    /// Drops the tree and starts from `state`.
    pub fn reset(&mut self, state: G::State) {
        // Cleared, not dropped: the arenas' capacity (within the ceiling) serves the
        // next tree.
        self.nodes.clear();
        self.children.clear();
        self.marginals.clear();
        self.open = 0;
        self.max_depth = 0;
        self.ceiling_reached = false;
        self.full = false;
        self.add_root(state);
        self.restart_budget();
    }

    /// Keeps only the subtree of `new_root`, compacted in place: nodes keep their
    /// relative order (a child is always newer than its parent, so `new_root` becomes
    /// node 0, and every node and block only moves down), so the kept tree needs no
    /// second copy of the arenas, only a 4-byte remap per node.
    fn reroot(&mut self, new_root: u32) {
        let len = self.nodes.len();
        let mut remap = vec![NONE; len];
        // Mark the subtree; then number the kept nodes in id order.
        let mut stack = vec![new_root];
        remap[new_root as usize] = 0;
        while let Some(id) = stack.pop() {
            let o = &self.nodes[id as usize];
            if o.terminal {
                continue;
            }
            let count = o.n[0] as usize * o.n[1] as usize;
            for &c in &self.children[o.children as usize..o.children as usize + count] {
                if c != NONE {
                    remap[c as usize] = 0;
                    stack.push(c);
                }
            }
        }
        let mut next = 0u32;
        for r in remap.iter_mut().skip(new_root as usize) {
            if *r == 0 {
                *r = next;
                next += 1;
            }
        }
        let base_depth = self.nodes[new_root as usize].depth;
        let (mut child_off, mut marg_off) = (0usize, 0usize);
        self.open = 0;
        self.max_depth = 0;
        for old in new_root as usize..len {
            let new = remap[old];
            if new == NONE {
                continue;
            }
            self.nodes.swap(new as usize, old);
            let nd = &mut self.nodes[new as usize];
            let k = nd.n[0] as usize + nd.n[1] as usize;
            self.marginals
                .copy_within(nd.marginals as usize..nd.marginals as usize + k, marg_off);
            nd.marginals = marg_off as u32;
            marg_off += k;
            if !nd.terminal {
                let count = nd.n[0] as usize * nd.n[1] as usize;
                let from = nd.children as usize;
                self.children.copy_within(from..from + count, child_off);
                for c in &mut self.children[child_off..child_off + count] {
                    if *c != NONE {
                        *c = remap[*c as usize];
                    }
                }
                nd.children = child_off as u32;
                child_off += count;
                if nd.untried > 0 {
                    self.open += 1;
                }
            }
            nd.depth -= base_depth;
            if new == 0 {
                nd.joint = 0;
            }
            self.max_depth = self.max_depth.max(nd.depth);
        }
        self.nodes.truncate(next as usize);
        self.children.truncate(child_off);
        self.marginals.truncate(marg_off);
        self.full = false;
        self.ceiling_reached = self.at_ceiling();
        self.restart_budget();
    }
}

/// Makes room for `extra` more items in `v`, doubling its capacity but never past
/// `most` (unless `extra` alone needs more), so that an arena at the node cap holds no
/// slack beyond the ceiling. Asked fallibly: when the doubling is refused, only
/// `extra`; false when that is refused too (never an abort).
fn grow_within<T>(v: &mut Vec<T>, extra: usize, most: usize) -> bool {
    let need = v.len() + extra;
    if need <= v.capacity() {
        return true;
    }
    let target = (v.capacity() * 2).max(need).max(16).min(most.max(need));
    v.try_reserve_exact(target - v.len()).is_ok() || v.try_reserve_exact(extra).is_ok()
}

/// Refuses a root whose action counts the search cannot hold ([`MAX_ACTIONS`] per
/// player), and the parts of `config` that solve the root's matrix with the 9 x 9
/// solver when it has more than [`solver::MAX_ACTIONS`].
fn check_actions<G: SimultaneousGame>(
    game: &G,
    root: &G::State,
    config: &SearchConfig,
) -> Result<()> {
    if game.is_terminal(root) {
        return Ok(());
    }
    let n = Player::BOTH.map(|p| game.num_actions(root, p));
    for (p, &k) in n.iter().enumerate() {
        if !(1..=MAX_ACTIONS).contains(&k) {
            return Err(Error::range(
                format!("actions[{p}]"),
                k as f64,
                format!(
                    "the root's number of actions of player {} must be an integer in [1, {MAX_ACTIONS}]",
                    p + 1
                ),
            ));
        }
    }
    let solved = [
        (
            "playout",
            config.playout == PlayoutPolicy::Matrix,
            "the matrix playout solves",
        ),
        (
            "final",
            config.final_move == FinalMove::Nash,
            "the Nash final move solves",
        ),
    ];
    for (field, uses, what) in solved {
        if uses && n.iter().any(|&k| k > solver::MAX_ACTIONS) {
            return Err(Error::Inconsistent {
                field: field.into(),
                rule: format!(
                    "{what} matrix games with at most {} actions per player, and the root has {} x {}",
                    solver::MAX_ACTIONS,
                    n[0],
                    n[1]
                ),
            });
        }
    }
    Ok(())
}
