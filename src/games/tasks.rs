//! What `dogfight game` and the browser do with a game named by its spec: solve it,
//! measure a baseline's or a search's strategy, follow a search's convergence, play a
//! tournament. Each is dispatched on the spec's game type here, once, so that the CLI
//! and the wasm bindings call the same composition and hold only their own
//! presentation. The core reads no clock: a caller that times passes one.

use crate::engine::game::Player;
use crate::engine::search::{Clock, SearchConfig};
use crate::error::Result;

use super::exact::{Baseline, NashConv};
use super::searched::{
    Convergence, ConvergencePoint, TournamentResult, game_search, search_nash_conv,
};
use super::{ExactGame, GameSpec, GameVisitor};

/// A game solved by backward induction ([`solve`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Solved {
    /// The game's value to player 1.
    pub value: f64,
    /// Non-terminal game-tree nodes (histories) per depth.
    pub nodes_per_depth: Vec<u128>,
    /// Those of them whose stage game has no pure saddle point.
    pub no_saddle_per_depth: Vec<u128>,
    /// Distinct non-terminal states solved.
    pub states: usize,
    /// The largest gap of a stage game's solution (its accuracy).
    pub max_gap: f64,
    /// Each player's strategy at the root: the actions played, by name, with their
    /// probabilities.
    pub root: [Vec<(String, f64)>; 2],
    /// The root's stage game: its successors' values to player 1.
    pub root_stage: Vec<Vec<f64>>,
}

/// Solves `spec`'s game exactly.
///
/// # Errors
///
/// When the game is too large to solve.
pub fn solve(spec: &GameSpec) -> Result<Solved> {
    struct Solve;
    impl GameVisitor for Solve {
        type Output = Result<Solved>;
        fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
            let sol = super::exact::solve(game)?;
            let root = game.initial_state();
            let (row, col) = sol
                .table
                .get(&root)
                .map(|s| (s.solution.row.clone(), s.solution.col.clone()))
                .unwrap_or_default();
            let named = |p: &[f64], pl: Player| -> Vec<(String, f64)> {
                p.iter()
                    .enumerate()
                    .filter(|(_, x)| **x > 0.0)
                    .map(|(a, x)| (game.state_action_name(&root, pl, a), *x))
                    .collect()
            };
            Ok(Solved {
                value: sol.value,
                states: sol.states(),
                max_gap: sol.max_gap,
                root: [named(&row, Player::One), named(&col, Player::Two)],
                root_stage: sol.stage_game(game, &root),
                nodes_per_depth: sol.nodes_per_depth,
                no_saddle_per_depth: sol.no_saddle_per_depth,
            })
        }
    }
    spec.visit(Solve)
}

/// NashConv of a baseline strategy in `spec`'s game, by exact best response.
///
/// # Errors
///
/// As [`Baseline::nash_conv`].
pub fn baseline_nash_conv(spec: &GameSpec, baseline: Baseline) -> Result<NashConv> {
    struct Measure(Baseline);
    impl GameVisitor for Measure {
        type Output = Result<NashConv>;
        fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
            self.0.nash_conv(game)
        }
    }
    spec.visit(Measure(baseline))
}

/// A search from a game's initial state, measured ([`search_nash_conv`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Searched {
    /// Iterations run.
    pub iterations: u64,
    /// Tree nodes below the root.
    pub nodes: u64,
    /// Did the tree stop growing at its memory ceiling?
    pub ceiling_reached: bool,
    /// NashConv of the strategy the search leaves.
    pub nash_conv: NashConv,
    /// Milliseconds of the search alone, on the `timer` given.
    pub search_ms: f64,
}

/// Searches `spec`'s game from its initial state under `config`, seeded by `seed`,
/// completed on `clock` (the one a time budget reads), and measures the strategy it
/// leaves exactly; `timer` times the search alone.
///
/// # Errors
///
/// When the configuration is refused, or as [`search_nash_conv`].
pub fn search_nash_conv_of(
    spec: &GameSpec,
    config: &SearchConfig,
    seed: u64,
    clock: &dyn Clock,
    timer: &dyn Clock,
) -> Result<Searched> {
    struct Measure<'a>(&'a SearchConfig, u64, &'a dyn Clock, &'a dyn Clock);
    impl GameVisitor for Measure<'_> {
        type Output = Result<Searched>;
        fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
            let Measure(config, seed, clock, timer) = self;
            let start = timer.now_ms();
            let mut search = game_search(game, config, seed)?;
            search.complete(clock)?;
            let search_ms = timer.now_ms() - start;
            let nash_conv = search_nash_conv(&search)?;
            Ok(Searched {
                iterations: search.iterations(),
                nodes: search.nodes_below_root(),
                ceiling_reached: search.ceiling_reached(),
                nash_conv,
                search_ms,
            })
        }
    }
    spec.visit(Measure(config, seed, clock, timer))
}

/// [`super::searched::converge`] on `spec`'s game.
///
/// # Errors
///
/// As [`super::searched::converge`].
pub fn converge(
    spec: &GameSpec,
    config: &SearchConfig,
    seed: u64,
    clock: &dyn Clock,
    max_seconds: Option<f64>,
    each: &mut dyn FnMut(&ConvergencePoint),
) -> Result<Convergence> {
    struct Converge<'a>(
        &'a SearchConfig,
        u64,
        &'a dyn Clock,
        Option<f64>,
        &'a mut dyn FnMut(&ConvergencePoint),
    );
    impl GameVisitor for Converge<'_> {
        type Output = Result<Convergence>;
        fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
            let Converge(config, seed, clock, max_seconds, each) = self;
            super::searched::converge(game, config, seed, clock, max_seconds, each)
        }
    }
    spec.visit(Converge(config, seed, clock, max_seconds, each))
}

/// [`super::searched::tournament`] on `spec`'s game.
///
/// # Errors
///
/// As [`super::searched::tournament`].
pub fn tournament(
    spec: &GameSpec,
    configs: [SearchConfig; 2],
    games: u32,
    seed: u64,
    each: &mut dyn FnMut(u32),
) -> Result<TournamentResult> {
    struct Play<'a>([SearchConfig; 2], u32, u64, &'a mut dyn FnMut(u32));
    impl GameVisitor for Play<'_> {
        type Output = Result<TournamentResult>;
        fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
            let Play(configs, games, seed, each) = self;
            super::searched::tournament(game, configs, games, seed, each)
        }
    }
    spec.visit(Play(configs, games, seed, each))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::search::{Budget, NoClock};

    #[test]
    fn each_task_runs_on_a_spec() {
        let spec: GameSpec = "goofspiel:cards=3".parse().unwrap();
        let s = solve(&spec).unwrap();
        assert_eq!(s.nodes_per_depth[0], 1);
        assert_eq!(s.root_stage.len(), 3);
        let p: f64 = s.root[0].iter().map(|(_, x)| x).sum();
        assert!((p - 1.0).abs() < 1e-9, "{:?}", s.root);
        let solved = baseline_nash_conv(&spec, Baseline::Solved).unwrap();
        assert!(solved.nash_conv.abs() < 1e-9);
        let config = SearchConfig {
            budget: Budget {
                iterations: Some(64),
                ..super::super::searched::GAME_SEARCH.budget
            },
            ..super::super::searched::GAME_SEARCH
        };
        let m = search_nash_conv_of(&spec, &config, 3, &NoClock, &NoClock).unwrap();
        assert_eq!((m.iterations, m.search_ms), (64, 0.0));
        let mut seen = 0;
        let run = converge(&spec, &config, 3, &NoClock, None, &mut |_| seen += 1).unwrap();
        assert_eq!(run.points.len(), seen);
        assert_eq!(run.points.last().unwrap().nash_conv, m.nash_conv.nash_conv);
    }
}
