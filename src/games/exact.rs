//! Exact solution of a game by backward induction, and exact best responses.
//!
//! **Backward induction** ([`solve`]): the value of a state is the value of its stage
//! game, the matrix of its successors' values, solved by [`crate::engine::lp`] (any
//! size); the stage games' optimal strategies form a subgame-perfect equilibrium. A
//! transposition table keyed by state solves each distinct state once.
//!
//! **Counting** ([`ExactSolution::nodes_per_depth`]): the published tables count
//! game-tree nodes, i.e. histories, which the table merges; a forward pass carries
//! each distinct state's number of histories level by level, so the count needs no
//! enumeration of histories (Goofspiel(13) has about 10^19).
//!
//! **NashConv** ([`nash_conv`]): for a strategy profile given state by state, each
//! player's best response against the other's strategy, computed exactly over the
//! game (the best responder sees the state, as both players do in a
//! perfect-information simultaneous-move game, but not the other's simultaneous
//! action), minus what the profile earns it; NashConv is the sum of both gains
//! (OpenSpiel's `nash_conv`), and this project's exploitability is half of it.
//! A profile given along a tree of histories (what a search leaves) is measured by
//! [`nash_conv_of_tree`], which does not merge states while on the tree.

use std::collections::HashMap;

use crate::engine::game::Player;
use crate::engine::lp;
use crate::engine::solver::MixedSolution;
use crate::error::{Error, Result};

use super::ExactGame;

/// Most distinct non-terminal states that [`solve`] and [`nash_conv`] accept.
pub const MAX_STATES: usize = 1_000_000;

/// Most stage-game work `sum m n min(m, n)` (the simplex's pivots times their cost)
/// that [`solve`] accepts: a few seconds.
pub const MAX_WORK: f64 = 2e9;

/// Most successors that counting the histories or a best response visits (about a
/// second): bounds the games whose states fit but whose transitions are too many.
pub const MAX_VISITS: f64 = 1e8;

fn too_many_visits(what: &str) -> Error {
    Error::Inconsistent {
        field: "game".into(),
        rule: format!("{what} would visit more than {MAX_VISITS:e} successors: too large"),
    }
}

/// Two entries of a stage game closer than this (relative to the payoff scale: the
/// game's reward bounds or the stage's largest entry, whichever is larger) are one
/// value when looking for a pure saddle point: the successors' values come out of
/// different LPs and may differ in their last bits where they are equal. A stage whose
/// successors are all terminal has exact rewards for entries, and its saddle test is
/// exact.
const SADDLE_TOLERANCE: f64 = 1e-12;

/// The solved stage game of one state.
#[derive(Clone, Debug, PartialEq)]
pub struct StageSolution {
    /// The state's value to player 1 and both players' optimal strategies.
    pub solution: MixedSolution,
    /// Does the stage game have a pure saddle point?
    pub saddle: bool,
}

/// A solved game.
#[derive(Clone, Debug)]
pub struct ExactSolution<S> {
    /// The game's value to player 1.
    pub value: f64,
    /// Each distinct non-terminal state's stage solution (the subgame-perfect strategy).
    pub table: HashMap<S, StageSolution>,
    /// Non-terminal histories at each depth (depth 0 is the root), saturating at
    /// `u128::MAX` (Oshi-Zumo(50, 3, 1) reaches 1.5e28).
    pub nodes_per_depth: Vec<u128>,
    /// Histories at each depth whose stage game has no pure saddle point.
    pub no_saddle_per_depth: Vec<u128>,
    /// The widest gap of a stage LP (`max (A q) - min (p^T A)`): how exactly the
    /// strategies prove the values.
    pub max_gap: f64,
}

impl<S: std::hash::Hash + Eq> ExactSolution<S> {
    /// Distinct non-terminal states solved.
    pub fn states(&self) -> usize {
        self.table.len()
    }

    /// The value to player 1 of `state` (`None` for a state not reachable from the
    /// initial one).
    pub fn value_of<G: ExactGame<State = S>>(&self, game: &G, state: &S) -> Option<f64> {
        if game.is_terminal(state) {
            Some(game.rewards(state)[0])
        } else {
            self.table.get(state).map(|s| s.solution.value)
        }
    }

    /// The stage game of `state`: its successors' values to player 1, one row per
    /// action of player 1.
    pub fn stage_game<G: ExactGame<State = S>>(&self, game: &G, state: &S) -> Vec<Vec<f64>> {
        let n = game.num_actions(state, Player::Two);
        let mut children = Vec::new();
        game.successors_into(state, &mut children);
        let values: Vec<f64> = children
            .iter()
            .map(|c| self.value_of(game, c).unwrap_or(f64::NAN))
            .collect();
        values.chunks(n).map(<[f64]>::to_vec).collect()
    }
}

struct Budget {
    work: f64,
}

impl Budget {
    fn charge(&mut self, states: usize, m: usize, n: usize) -> Result<()> {
        self.work += (m * n * m.min(n)) as f64;
        if states > MAX_STATES {
            return Err(Error::Inconsistent {
                field: "game".into(),
                rule: format!(
                    "has more than {MAX_STATES} distinct states: too large to solve exactly"
                ),
            });
        }
        if self.work > MAX_WORK {
            return Err(Error::Inconsistent {
                field: "game".into(),
                rule: format!(
                    "its stage games need more than {MAX_WORK:e} units of LP work: too large to solve exactly"
                ),
            });
        }
        Ok(())
    }
}

/// Solves `game` by backward induction.
///
/// # Errors
///
/// When the game has more than [`MAX_STATES`] states, needs more than
/// [`MAX_WORK`] of LP work, or counting its histories more than [`MAX_VISITS`]
/// transitions.
pub fn solve<G: ExactGame>(game: &G) -> Result<ExactSolution<G::State>> {
    let mut table = HashMap::new();
    let mut budget = Budget { work: 0.0 };
    let mut max_gap: f64 = 0.0;
    let root = game.initial_state();
    let value = value_of(game, &root, &mut table, &mut budget, &mut max_gap)?;
    let (nodes_per_depth, no_saddle_per_depth) = count_histories(game, &root, &table)?;
    Ok(ExactSolution {
        value,
        table,
        nodes_per_depth,
        no_saddle_per_depth,
        max_gap,
    })
}

fn value_of<G: ExactGame>(
    game: &G,
    state: &G::State,
    table: &mut HashMap<G::State, StageSolution>,
    budget: &mut Budget,
    max_gap: &mut f64,
) -> Result<f64> {
    if game.is_terminal(state) {
        return Ok(game.rewards(state)[0]);
    }
    if let Some(s) = table.get(state) {
        return Ok(s.solution.value);
    }
    let m = game.num_actions(state, Player::One);
    let n = game.num_actions(state, Player::Two);
    let mut children = Vec::with_capacity(m * n);
    game.successors_into(state, &mut children);
    let mut a = Vec::with_capacity(m * n);
    for c in &children {
        a.push(value_of(game, c, table, budget, max_gap)?);
    }
    budget.charge(table.len() + 1, m, n)?;
    let exact = children.iter().all(|c| game.is_terminal(c));
    let stage = stage_solution(&a, m, n, (!exact).then(|| reward_scale(game)));
    *max_gap = max_gap.max(stage.1);
    let value = stage.0.solution.value;
    table.insert(state.clone(), stage.0);
    Ok(value)
}

/// The largest magnitude of player 1's reward bounds.
fn reward_scale<G: ExactGame>(game: &G) -> f64 {
    let (lo, hi) = game.reward_bounds()[0];
    let s = lo.abs().max(hi.abs());
    if s.is_finite() { s } else { 0.0 }
}

/// The stage game's solution and the LP's gap: entries within [`SADDLE_TOLERANCE`]
/// of `scale` or of the largest entry count as tied in the saddle test (`None`:
/// exactly equal ones only).
fn stage_solution(a: &[f64], m: usize, n: usize, scale: Option<f64>) -> (StageSolution, f64) {
    let tolerance = scale.map_or(0.0, |scale| {
        SADDLE_TOLERANCE * a.iter().fold(scale, |s, x| s.max(x.abs()))
    });
    let sol = lp::solve_valid(a, m, n, tolerance);
    let stage = StageSolution {
        solution: sol.solution,
        saddle: sol.saddle,
    };
    (stage, sol.gap)
}

/// Histories per depth, and those among them without a pure saddle point, by
/// carrying each distinct state's number of histories from level to level.
fn count_histories<G: ExactGame>(
    game: &G,
    root: &G::State,
    table: &HashMap<G::State, StageSolution>,
) -> Result<(Vec<u128>, Vec<u128>)> {
    let mut visits = 0.0;
    let mut nodes = Vec::new();
    let mut no_saddle = Vec::new();
    let mut level: HashMap<G::State, u128> = HashMap::new();
    if !game.is_terminal(root) {
        level.insert(root.clone(), 1);
    }
    let mut children = Vec::new();
    while !level.is_empty() {
        let mut total = 0u128;
        let mut mixed = 0u128;
        let mut next: HashMap<G::State, u128> = HashMap::new();
        for (state, &count) in &level {
            total = total.saturating_add(count);
            if table.get(state).is_some_and(|s| !s.saddle) {
                mixed = mixed.saturating_add(count);
            }
            children.clear();
            game.successors_into(state, &mut children);
            visits += children.len() as f64;
            if visits > MAX_VISITS {
                return Err(too_many_visits("counting the histories"));
            }
            for c in children.drain(..) {
                if !game.is_terminal(&c) {
                    let n = next.entry(c).or_insert(0);
                    *n = n.saturating_add(count);
                }
            }
        }
        nodes.push(total);
        no_saddle.push(mixed);
        level = next;
    }
    Ok((nodes, no_saddle))
}

/// Both players' gains from deviating to a best response, and their sum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NashConv {
    /// What the profile earns each player at the root.
    pub values: [f64; 2],
    /// What each player earns by a best response against the other's strategy.
    pub best_responses: [f64; 2],
    /// `sum_i (best_responses[i] - values[i])` (OpenSpiel's `nash_conv`).
    pub nash_conv: f64,
}

impl NashConv {
    /// This project's exploitability: NashConv / 2 (for a zero-sum game, the mean
    /// of both players' gains).
    pub fn exploitability(&self) -> f64 {
        self.nash_conv / 2.0
    }
}

/// Per state: the profile's values and both best-response values.
#[derive(Clone, Copy)]
struct Values {
    profile: [f64; 2],
    best: [f64; 2],
}

impl Values {
    /// The root's values as both players' gains from a best response.
    fn nash_conv(self) -> NashConv {
        NashConv {
            values: self.profile,
            best_responses: self.best,
            nash_conv: (self.best[0] - self.profile[0]) + (self.best[1] - self.profile[1]),
        }
    }
}

/// NashConv of the profile that plays `strategy(state)` (player 1's and player 2's
/// mixed strategies over their actions) in every state.
///
/// # Errors
///
/// When the game has more than [`MAX_STATES`] states or [`MAX_VISITS`]
/// transitions, or `strategy` gives a
/// strategy of the wrong length, with a negative or non-finite entry or not summing
/// to 1 (within 1e-9).
pub fn nash_conv<G, F>(game: &G, mut strategy: F) -> Result<NashConv>
where
    G: ExactGame,
    F: FnMut(&G::State) -> [Vec<f64>; 2],
{
    let mut memo = HashMap::new();
    let root = game.initial_state();
    let mut never = || false;
    let mut walk = Walk::new(&mut never);
    let v = values_of(game, &root, &mut strategy, &mut memo, &mut walk)?;
    Ok(v.nash_conv())
}

fn check_strategy(p: &[f64], n: usize, player: Player) -> Result<()> {
    let sum: f64 = p.iter().sum();
    if p.len() != n || p.iter().any(|x| !x.is_finite() || *x < 0.0) || (sum - 1.0).abs() > 1e-9 {
        return Err(Error::Inconsistent {
            field: format!("strategy.player{}", player.number()),
            rule: format!("must be {n} non-negative probabilities summing to 1 (got {p:?})"),
        });
    }
    Ok(())
}

/// Successors between two calls of a best response's stop test: a few milliseconds.
const VISITS_PER_LOOK: f64 = 65_536.0;

/// A best response under way: the successors it has visited, and the test that can
/// stop it (looked at every [`VISITS_PER_LOOK`] successors).
struct Walk<'a> {
    visits: f64,
    next_look: f64,
    stop: &'a mut dyn FnMut() -> bool,
    stopped: bool,
}

impl<'a> Walk<'a> {
    fn new(stop: &'a mut dyn FnMut() -> bool) -> Self {
        Walk {
            visits: 0.0,
            next_look: VISITS_PER_LOOK,
            stop,
            stopped: false,
        }
    }

    /// Counts `n` successors; an error past [`MAX_VISITS`] or once the stop test says so
    /// (then `stopped` tells the two apart).
    fn visit(&mut self, n: usize) -> Result<()> {
        self.visits += n as f64;
        if self.visits > MAX_VISITS {
            return Err(too_many_visits("the best response"));
        }
        if self.visits >= self.next_look {
            self.next_look = self.visits + VISITS_PER_LOOK;
            if (self.stop)() {
                self.stopped = true;
                return Err(Error::Inconsistent {
                    field: "best response".into(),
                    rule: "stopped before its end".into(),
                });
            }
        }
        Ok(())
    }
}

fn values_of<G, F>(
    game: &G,
    state: &G::State,
    strategy: &mut F,
    memo: &mut HashMap<G::State, Values>,
    walk: &mut Walk<'_>,
) -> Result<Values>
where
    G: ExactGame,
    F: FnMut(&G::State) -> [Vec<f64>; 2],
{
    if game.is_terminal(state) {
        return Ok(terminal_values(game, state));
    }
    if let Some(v) = memo.get(state) {
        return Ok(*v);
    }
    let profile = strategy(state);
    let v = stage_values(game, state, profile, walk, |_, _, c, walk| {
        values_of(game, c, strategy, memo, walk)
    })?;
    if memo.len() >= MAX_STATES {
        return Err(Error::Inconsistent {
            field: "game".into(),
            rule: format!(
                "has more than {MAX_STATES} distinct states: too large for an exact best response"
            ),
        });
    }
    memo.insert(state.clone(), v);
    Ok(v)
}

fn terminal_values<G: ExactGame>(game: &G, state: &G::State) -> Values {
    let r = game.rewards(state);
    Values {
        profile: r,
        best: r,
    }
}

/// The values of a non-terminal state where the profile plays `[p, q]`, from its
/// successors' values (`child(a1, a2, successor, walk)`).
fn stage_values<G, C>(
    game: &G,
    state: &G::State,
    [p, q]: [Vec<f64>; 2],
    walk: &mut Walk<'_>,
    mut child: C,
) -> Result<Values>
where
    G: ExactGame,
    C: FnMut(usize, usize, &G::State, &mut Walk<'_>) -> Result<Values>,
{
    let m = game.num_actions(state, Player::One);
    let n = game.num_actions(state, Player::Two);
    check_strategy(&p, m, Player::One)?;
    check_strategy(&q, n, Player::Two)?;
    let mut children = Vec::with_capacity(m * n);
    game.successors_into(state, &mut children);
    walk.visit(children.len())?;
    let mut profile = [0.0; 2];
    // Each player's best-response value of each of its own actions, against the
    // other's strategy.
    let mut row_best = vec![0.0; m];
    let mut col_best = vec![0.0; n];
    for (k, c) in children.iter().enumerate() {
        let (i, j) = (k / n, k % n);
        let v = child(i, j, c, walk)?;
        let w = p[i] * q[j];
        profile[0] += w * v.profile[0];
        profile[1] += w * v.profile[1];
        row_best[i] += q[j] * v.best[0];
        col_best[j] += p[i] * v.best[1];
    }
    let best = [
        row_best.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        col_best.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ];
    Ok(Values { profile, best })
}

/// A strategy profile given along a tree of histories (joint-action paths from the
/// initial state), such as the tree a search leaves: a strategy at each of its nodes,
/// uniform off the tree.
pub trait HistoryTree<S> {
    /// A node of the tree.
    type Node: Copy;
    /// The node of the initial state.
    fn root(&self) -> Self::Node;
    /// The child of `node` after the joint action `(a1, a2)`, if the tree has it.
    fn child(&self, node: Self::Node, a1: usize, a2: usize) -> Option<Self::Node>;
    /// Both players' strategies at `node`, whose state is `state`.
    fn strategies(&self, node: Self::Node, state: &S) -> [Vec<f64>; 2];
}

/// NashConv of the profile that plays `tree`'s strategies along its histories and
/// uniformly wherever the tree has no node.
///
/// The best response walks the game with the tree's node alongside the state. Two
/// histories that reach one state may hold different strategies in the tree, so
/// states are not merged while on the tree (its nodes are histories, and each is
/// visited once); once off the tree the profile is uniform, a function of the state
/// alone, so from there states are merged as in [`nash_conv`]. The work is the
/// tree's nodes times their successors plus the distinct states off it.
///
/// # Errors
///
/// As [`nash_conv`].
pub fn nash_conv_of_tree<G, T>(game: &G, tree: &T) -> Result<NashConv>
where
    G: ExactGame,
    T: HistoryTree<G::State>,
{
    tree_nash_conv(
        game,
        tree,
        &mut HashMap::new(),
        &mut Walk::new(&mut || false),
    )
}

/// Best responses to the profiles of one game's growing tree (a search measured at
/// checkpoints): [`nash_conv_of_tree`] each time, but the values off the tree, which
/// are the uniform profile's and so a function of the state alone, are kept from one
/// measurement to the next. The first measurement pays for the game; the later ones
/// mostly for the tree. The values, and so every NashConv, are the same as
/// [`nash_conv_of_tree`]'s to the bit: each is computed once, the same way.
pub struct TreeBestResponse<'g, G: ExactGame> {
    game: &'g G,
    off_tree: HashMap<G::State, Values>,
}

impl<'g, G: ExactGame> TreeBestResponse<'g, G> {
    /// Best responses in `game`, nothing known yet.
    pub fn new(game: &'g G) -> Self {
        TreeBestResponse {
            game,
            off_tree: HashMap::new(),
        }
    }

    /// NashConv of the profile `tree` gives (see [`nash_conv_of_tree`]), or `None`
    /// once `stop` says so (it is asked every few milliseconds of work); what was
    /// computed before the stop is kept.
    ///
    /// # Errors
    ///
    /// As [`nash_conv`].
    pub fn nash_conv_until<T: HistoryTree<G::State>>(
        &mut self,
        tree: &T,
        stop: &mut dyn FnMut() -> bool,
    ) -> Result<Option<NashConv>> {
        let mut walk = Walk::new(stop);
        match tree_nash_conv(self.game, tree, &mut self.off_tree, &mut walk) {
            Ok(v) => Ok(Some(v)),
            Err(_) if walk.stopped => Ok(None),
            Err(e) => Err(e),
        }
    }
}

fn tree_nash_conv<G, T>(
    game: &G,
    tree: &T,
    off_tree: &mut HashMap<G::State, Values>,
    walk: &mut Walk<'_>,
) -> Result<NashConv>
where
    G: ExactGame,
    T: HistoryTree<G::State>,
{
    let root = game.initial_state();
    let v = tree_values_of(game, &root, tree.root(), tree, off_tree, walk)?;
    Ok(v.nash_conv())
}

fn tree_values_of<G, T>(
    game: &G,
    state: &G::State,
    node: T::Node,
    tree: &T,
    memo: &mut HashMap<G::State, Values>,
    walk: &mut Walk<'_>,
) -> Result<Values>
where
    G: ExactGame,
    T: HistoryTree<G::State>,
{
    if game.is_terminal(state) {
        return Ok(terminal_values(game, state));
    }
    let profile = tree.strategies(node, state);
    stage_values(game, state, profile, walk, |a1, a2, c, walk| {
        match tree.child(node, a1, a2) {
            Some(next) => tree_values_of(game, c, next, tree, memo, walk),
            None => values_of(game, c, &mut uniform(game), memo, walk),
        }
    })
}

/// Plays uniformly at random in every state.
pub fn uniform<G: ExactGame>(game: &G) -> impl FnMut(&G::State) -> [Vec<f64>; 2] + '_ {
    move |s| {
        Player::BOTH.map(|pl| {
            let n = game.num_actions(s, pl);
            vec![1.0 / n as f64; n]
        })
    }
}

/// Always plays each player's first action (the lowest bid, the lowest card).
pub fn first_action<G: ExactGame>(game: &G) -> impl FnMut(&G::State) -> [Vec<f64>; 2] + '_ {
    move |s| {
        Player::BOTH.map(|pl| {
            let mut v = vec![0.0; game.num_actions(s, pl)];
            v[0] = 1.0;
            v
        })
    }
}

/// Plays a solution's subgame-perfect strategy (uniform in a state it lacks, which
/// only an unreachable state can be).
pub fn solved<'a, G: ExactGame>(
    game: &'a G,
    solution: &'a ExactSolution<G::State>,
) -> impl FnMut(&G::State) -> [Vec<f64>; 2] + 'a {
    let mut fallback = uniform(game);
    move |s| match solution.table.get(s) {
        Some(st) => [st.solution.row.clone(), st.solution.col.clone()],
        None => fallback(s),
    }
}

/// The strategies whose NashConv `dogfight game exploitability --policy` measures
/// without a search (a search's mean strategy, a function of the history, is
/// measured by [`nash_conv_of_tree`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Baseline {
    /// Uniform in every state.
    Uniform,
    /// The first action in every state.
    First,
    /// The subgame-perfect strategy of [`solve`].
    Solved,
}

impl Baseline {
    /// The names, as parsed.
    pub const NAMES: [&'static str; 3] = ["uniform", "first", "solved"];

    /// The name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// The baseline of this name, `None` for any other text.
    pub fn from_name(name: &str) -> Option<Baseline> {
        match name.trim().to_ascii_lowercase().as_str() {
            "uniform" => Some(Baseline::Uniform),
            "first" => Some(Baseline::First),
            "solved" => Some(Baseline::Solved),
            _ => None,
        }
    }

    /// NashConv of this baseline in `game`.
    ///
    /// # Errors
    ///
    /// When the game is too large to solve (for [`Baseline::Solved`]) or to best
    /// respond in.
    pub fn nash_conv<G: ExactGame>(self, game: &G) -> Result<NashConv> {
        // One boxed strategy type, so that the best response is compiled once per game
        // rather than once per baseline (the .wasm stays within its budget).
        type Strategy<'a, S> = Box<dyn FnMut(&S) -> [Vec<f64>; 2] + 'a>;
        let solution;
        let strategy: Strategy<'_, G::State> = match self {
            Baseline::Uniform => Box::new(uniform(game)),
            Baseline::First => Box::new(first_action(game)),
            Baseline::Solved => {
                solution = solve(game)?;
                Box::new(solved(game, &solution))
            }
        };
        nash_conv(game, strategy)
    }
}
