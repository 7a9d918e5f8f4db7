//! The SMCTS engine on the benchmark games: a search from the initial state measured
//! by exact best response ([`search_nash_conv`]), its convergence at doubling
//! checkpoints ([`converge`]) and online play between two searches ([`tournament`]).
//!
//! **The strategy a search leaves** is, at each tree node (a history: the joint-action
//! path from the root), each player's mean strategy there ([`Search::mean_strategy`],
//! the distribution of the mixed final move: regret matching's average strategy,
//! EXP3's visit frequencies without the expected exploration samples, UCB1's and the
//! other policies' visit frequencies), and uniform wherever the tree has no node or the
//! node has no statistics yet. It is a function of the history, not of the state, so
//! its NashConv is computed by [`nash_conv_of_tree`], which walks the tree alongside
//! the game.
//!
//! **Game defaults** ([`GAME_SEARCH`]): these games pay only at the end, so a playout
//! is random play with no discount (`gamma = 1`) and the longest horizon (1000), which
//! reaches the end of every game here from any tree node (Oshi-Zumo's horizon is at
//! most 1000 rounds from the root). A terminal state reached at playout step `k` counts
//! `(1000 - k) / 1000` of its reward (the playout's absorbing terminal, see
//! `docs/model.md`): under 2% in Oshi-Zumo(10, 3, 1) and 0.5% in Goofspiel(5). No
//! node cap: the budget is iterations (the tree grows to the memory ceiling). The final
//! move is `mixed` (the mean strategy measured above), what a tournament plays.

use crate::engine::game::Player;
use crate::engine::rng::Rng;
use crate::engine::search::{
    Budget, Clock, DEFAULT_MEMORY_MB, Discount, FinalMove, NodeId, PlayoutPolicy, Search,
    SearchConfig, SelectionPolicy,
};
use crate::engine::stats::wilson;
use crate::error::{Error, Result};

use super::ExactGame;
use super::exact::{HistoryTree, NashConv, TreeBestResponse, nash_conv_of_tree};

/// Iterations of a game search when none are given.
pub const DEFAULT_ITERATIONS: u64 = 10_000;

/// Most games of one [`tournament`].
pub const MAX_TOURNAMENT_GAMES: u32 = 1_000_000;

/// The search's configuration on these games before a tactic's options (see the
/// module's documentation): UCB1 c = 0.2, random playouts to the end without
/// discount, the mixed final move, [`DEFAULT_ITERATIONS`] iterations.
pub const GAME_SEARCH: SearchConfig = SearchConfig {
    policy: SelectionPolicy::PAPER,
    playout: PlayoutPolicy::Random,
    final_move: FinalMove::Mixed,
    budget: Budget {
        nodes: None,
        iterations: Some(DEFAULT_ITERATIONS),
        time_ms: None,
    },
    discount: Discount {
        gamma: 1.0,
        horizon: Discount::HORIZON.max as u32,
    },
    reuse: false,
    memory_mb: DEFAULT_MEMORY_MB,
};

impl<G: ExactGame> HistoryTree<G::State> for Search<G> {
    type Node = NodeId;

    fn root(&self) -> NodeId {
        self.root_node()
    }

    fn child(&self, node: NodeId, a1: usize, a2: usize) -> Option<NodeId> {
        self.child_node(node, a1, a2)
    }

    fn strategies(&self, node: NodeId, _state: &G::State) -> [Vec<f64>; 2] {
        Player::BOTH.map(|p| self.mean_strategy(node, p))
    }
}

/// A search of `game` from its initial state.
///
/// # Errors
///
/// As [`Search::new`].
pub fn game_search<G: ExactGame>(game: &G, config: &SearchConfig, seed: u64) -> Result<Search<G>> {
    Search::new(game.clone(), game.initial_state(), *config, seed)
}

/// NashConv of the strategy `search` leaves (see the module's documentation).
///
/// # Errors
///
/// When the search's root is not the game's initial state, or as [`nash_conv_of_tree`].
pub fn search_nash_conv<G: ExactGame>(search: &Search<G>) -> Result<NashConv> {
    let game = search.game();
    if *search.root_state() != game.initial_state() {
        return Err(Error::Inconsistent {
            field: "search".into(),
            rule: "must be rooted at the game's initial state to be measured".into(),
        });
    }
    nash_conv_of_tree(game, search)
}

/// One checkpoint of [`converge`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergencePoint {
    /// Iterations run so far.
    pub iterations: u64,
    /// Seconds of search so far (the measurements excluded).
    pub seconds: f64,
    /// NashConv of the strategy the search leaves then.
    pub nash_conv: f64,
    /// Nodes below the root then.
    pub nodes: u64,
}

/// The checkpoints of a run of `iterations`: 1, 2, 4, ... below it, then `iterations`.
pub fn doubling_checkpoints(iterations: u64) -> Vec<u64> {
    checkpoints(iterations, 1)
}

/// The checkpoints of a run of `iterations`, `per_doubling` of them for each doubling
/// of the iteration count: the rounded `2^(k / per_doubling)` below it, strictly
/// increasing from 1, then `iterations` (empty for 0).
pub fn checkpoints(iterations: u64, per_doubling: u32) -> Vec<u64> {
    let mut out: Vec<u64> = Vec::new();
    let mut k = 0.0f64;
    loop {
        let n = libm::round(libm::exp2(k / f64::from(per_doubling))) as u64;
        if n >= iterations {
            break;
        }
        if out.last() != Some(&n) {
            out.push(n);
        }
        k += 1.0;
    }
    if iterations > 0 {
        out.push(iterations);
    }
    out
}

/// Iterations between two looks at the clock when a [`converge`] run has a time
/// limit: a few milliseconds of search on these games, so a limit is overshot by little.
pub const CLOCK_CHUNK: u64 = 4096;

/// The time limits a [`converge`] run accepts, in seconds (up to 11.6 days).
pub const CONVERGE_SECONDS: crate::error::Range = crate::error::Range::closed(1e-3, 1e6);

/// A [`converge`] run: the checkpoints measured and those skipped.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// The checkpoints measured, in order.
    pub points: Vec<ConvergencePoint>,
    /// The iteration counts of the checkpoints the search passed but that were not
    /// measured, to stay within the run's time limit.
    pub skipped: Vec<u64>,
}

/// A search measured at one checkpoint of [`converge_with`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured<M> {
    /// Iterations run so far.
    pub iterations: u64,
    /// Seconds of search so far (the measurements excluded).
    pub seconds: f64,
    /// Nodes below the root then.
    pub nodes: u64,
    /// What the measurement gave.
    pub measured: M,
}

/// The convergence driver of every search measured along its run ([`converge`] on the
/// benchmark games, the matrix search's strategy path): runs `search` to each of
/// `checkpoints` (rising; the last is the run's end) without restarting, and measures
/// it there with `measure`, which is handed a stop test and gives `None` when it gave
/// up; `each` sees every point as it is measured. Returns the points measured and the
/// iteration counts of those skipped.
///
/// With `until_ms`, a time on `clock`, the whole run, search and measurements, ends
/// by then: the search looks at the clock every [`CLOCK_CHUNK`] iterations and stops when
/// what is left is what the last measurement took, to be measured there a last time,
/// given up at the limit; a checkpoint before is measured only while that leaves the
/// last one its room. Without a limit, every checkpoint is measured in full, and the
/// run ends early only where the search's own budget does.
///
/// # Errors
///
/// As `measure`.
pub fn converge_with<G: ExactGame, M>(
    search: &mut Search<G>,
    checkpoints: &[u64],
    clock: &dyn Clock,
    until_ms: Option<f64>,
    mut measure: impl FnMut(&Search<G>, &mut dyn FnMut() -> bool) -> Result<Option<M>>,
    mut each: impl FnMut(&Measured<M>),
) -> Result<(Vec<Measured<M>>, Vec<u64>)> {
    let total = checkpoints.last().copied().unwrap_or(0);
    // What the last measurement took: the room the last one is given.
    let mut measuring_ms = 0.0;
    let mut ms = 0.0;
    let mut points = Vec::new();
    let mut skipped = Vec::new();
    for &at in checkpoints {
        let (progress, out_of_time) = loop {
            let left = at - search.iterations();
            let chunk = if until_ms.is_some() {
                left.min(CLOCK_CHUNK)
            } else {
                left
            };
            let t0 = clock.now_ms();
            let progress = search.run(chunk, clock);
            ms += clock.now_ms() - t0;
            let out_of_time = until_ms.is_some_and(|u| clock.now_ms() + measuring_ms >= u);
            if out_of_time || progress.done || progress.iterations >= at {
                break (progress, out_of_time);
            }
        };
        let last = out_of_time || progress.done || progress.iterations >= total;
        // A checkpoint before the last must leave the last one its room.
        let deadline = until_ms.map(|u| if last { u } else { u - measuring_ms });
        let t0 = clock.now_ms();
        let measured = if deadline.is_some_and(|d| clock.now_ms() >= d) {
            None
        } else {
            measure(search, &mut || {
                deadline.is_some_and(|d| clock.now_ms() >= d)
            })?
        };
        let Some(measured) = measured else {
            skipped.push(progress.iterations);
            if last {
                break;
            }
            continue;
        };
        measuring_ms = clock.now_ms() - t0;
        let point = Measured {
            iterations: progress.iterations,
            seconds: ms / 1e3,
            nodes: progress.nodes,
            measured,
        };
        each(&point);
        points.push(point);
        if last {
            break;
        }
    }
    Ok((points, skipped))
}

/// One search of `config`'s iterations from `game`'s initial state, measured at each
/// of [`doubling_checkpoints`] without restarting; `clock` times the search and the
/// measurements, and `each` sees every point as it is measured (for progress). A
/// point's `seconds` are the search's alone.
///
/// The measurements are exact best responses ([`TreeBestResponse`]: the values off
/// the tree are kept from one checkpoint to the next, so the first measurement pays for
/// the game and the later ones mostly for the tree).
///
/// With `max_seconds`, the whole run, search and measurements (which can take longer
/// than the search), ends within that many seconds on `clock`: the search stops when
/// what is left is what the last measurement took (looking at the clock every
/// [`CLOCK_CHUNK`] iterations) and is measured there a last time, given up at the
/// limit. A checkpoint before is measured only while that leaves the last one its
/// room, and given up when it does not; a checkpoint given up or not measured is
/// listed in [`Convergence::skipped`]. The published curves are NashConv after a fixed
/// time, not a fixed iteration count.
///
/// # Errors
///
/// As [`game_search`] and [`search_nash_conv`]; when `max_seconds` is not a positive
/// number; and when the limit ends before a first checkpoint is measured (one exact
/// best response of the game takes longer).
pub fn converge<G: ExactGame>(
    game: &G,
    config: &SearchConfig,
    seed: u64,
    clock: &dyn Clock,
    max_seconds: Option<f64>,
    mut each: impl FnMut(&ConvergencePoint),
) -> Result<Convergence> {
    if let Some(s) = max_seconds {
        CONVERGE_SECONDS.check("seconds", s)?;
    }
    let begun = clock.now_ms();
    // Rooted at the game's initial state, as a measured search must be.
    let mut search = game_search(game, config, seed)?;
    let mut best_response = TreeBestResponse::new(game);
    let total = config.budget.iterations.unwrap_or(DEFAULT_ITERATIONS);
    let (measured, skipped) = converge_with(
        &mut search,
        &doubling_checkpoints(total),
        clock,
        max_seconds.map(|s| begun + s * 1e3),
        // Given up at its deadline, what it computed is kept for the next one.
        |search, stop| best_response.nash_conv_until(search, stop),
        |point| {
            each(&ConvergencePoint {
                iterations: point.iterations,
                seconds: point.seconds,
                nash_conv: point.measured.nash_conv,
                nodes: point.nodes,
            })
        },
    )?;
    let run = Convergence {
        points: measured
            .into_iter()
            .map(|p| ConvergencePoint {
                iterations: p.iterations,
                seconds: p.seconds,
                nash_conv: p.measured.nash_conv,
                nodes: p.nodes,
            })
            .collect(),
        skipped,
    };
    if run.points.is_empty() {
        return Err(Error::Inconsistent {
            field: "seconds".into(),
            rule: format!(
                "{} s ended before a first checkpoint was measured: one exact best response of this game takes longer (give more seconds)",
                max_seconds.unwrap_or(0.0)
            ),
        });
    }
    Ok(run)
}

/// One game of a [`tournament`], from the first search's side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TournamentGame {
    /// The seat the first search played: player 1 in even games, player 2 in odd ones.
    pub seat: Player,
    /// What it earned (its seat's terminal reward).
    pub points: f64,
}

/// What a [`tournament`] found, from the first search's side.
#[derive(Clone, Debug, PartialEq)]
pub struct TournamentResult {
    /// Every game in order.
    pub games: Vec<TournamentGame>,
    /// Games it won (earned more than 0), drew (0) and lost.
    pub wins: u32,
    /// Games drawn.
    pub draws: u32,
    /// Games lost.
    pub losses: u32,
    /// Its mean points per game.
    pub mean_points: f64,
    /// Wilson 95% intervals of its win, draw and loss rates.
    pub intervals: [[f64; 2]; 3],
}

/// Online play of `games` games between two searches (`configs[0]`, the first, and
/// `configs[1]`): at every move each searches from the current state with its own
/// budget and plays its final move, sampled from a stream seeded by `seed` (game `g`
/// draws from `Rng::stream(seed, g)`); the first search plays player 1 in even games
/// and player 2 in odd ones. `each` is told the games done.
///
/// # Errors
///
/// When `games` is 0 or above [`MAX_TOURNAMENT_GAMES`], or a configuration cannot
/// search the game.
pub fn tournament<G: ExactGame>(
    game: &G,
    configs: [SearchConfig; 2],
    games: u32,
    seed: u64,
    mut each: impl FnMut(u32),
) -> Result<TournamentResult> {
    crate::error::Range::integers(1, u64::from(MAX_TOURNAMENT_GAMES))
        .check_int("games", u64::from(games))?;
    for (p, c) in configs.iter().enumerate() {
        c.validate().map_err(|e| e.within(&format!("p{}", p + 1)))?;
    }
    let mut out = Vec::with_capacity(games as usize);
    for g in 0..games {
        let mut rng = Rng::stream(seed, u64::from(g));
        let seat = if g % 2 == 0 { Player::One } else { Player::Two };
        // The configuration of each player of the game.
        let by_player = match seat {
            Player::One => configs,
            Player::Two => [configs[1], configs[0]],
        };
        let mut state = game.initial_state();
        while !game.is_terminal(&state) {
            let mut actions = [0usize; 2];
            for (p, config) in Player::BOTH.iter().zip(&by_player) {
                let mut search = Search::new(game.clone(), state.clone(), *config, rng.next_u64())
                    .map_err(|e| e.within(if *p == seat { "p1" } else { "p2" }))?;
                search.complete(&crate::engine::search::NoClock)?;
                actions[p.index()] = search.best(*p);
            }
            state = game.transition(&state, actions[0], actions[1]);
        }
        out.push(TournamentGame {
            seat,
            points: game.rewards(&state)[seat.index()],
        });
        each(g + 1);
    }
    let count = |f: fn(f64) -> bool| out.iter().filter(|r| f(r.points)).count() as u32;
    let (wins, draws, losses) = (count(|x| x > 0.0), count(|x| x == 0.0), count(|x| x < 0.0));
    let n = u64::from(games);
    Ok(TournamentResult {
        mean_points: mean(out.iter().map(|r| r.points), f64::from(games)),
        intervals: [wins, draws, losses].map(|k| wilson(u64::from(k), n)),
        games: out,
        wins,
        draws,
        losses,
    })
}

/// The mean of `count` values: their sum over `count`, or where the sum overflows
/// (payoffs near f64::MAX) the sum of each over `count`.
fn mean(values: impl Iterator<Item = f64> + Clone, count: f64) -> f64 {
    let m = values.clone().sum::<f64>() / count;
    if m.is_finite() {
        m
    } else {
        values.map(|v| v / count).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checkpoints_double_and_end_at_the_budget() {
        assert!(doubling_checkpoints(0).is_empty());
        assert_eq!(doubling_checkpoints(1), vec![1]);
        assert_eq!(doubling_checkpoints(8), vec![1, 2, 4, 8]);
        assert_eq!(doubling_checkpoints(10), vec![1, 2, 4, 8, 10]);
        assert_eq!(doubling_checkpoints(u64::MAX).len(), 65);
        // The powers of two exactly, whatever the count.
        for n in (0..64).flat_map(|k| [(1u64 << k) - 1, 1 << k, (1 << k) + 1]) {
            let powers: Vec<u64> = core::iter::successors(Some(1u64), |n| n.checked_mul(2))
                .take_while(|&p| p < n)
                .chain((n > 0).then_some(n))
                .collect();
            assert_eq!(doubling_checkpoints(n), powers, "{n}");
        }
    }
}
