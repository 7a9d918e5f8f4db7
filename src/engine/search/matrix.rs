//! The engine on a one-shot matrix game: a teaching demo of what the selection
//! policies converge to (regret matching to a Nash equilibrium; UCB1, i.e. DUCT, not
//! necessarily).

use serde::{Deserialize, Serialize};

use super::{Budget, FinalMove, NoClock, Search, SearchConfig, SelectionPolicy};
use crate::error::{Error, Result};
use crate::game::{MatrixGame, MatrixState, Player};
use crate::solver;

/// Exploitability of the strategy pair `(x, y)` in the zero-sum game with row-player
/// payoffs `a` (row-major `rows x cols`): the mean of what each player would gain by
/// switching to a best response, `(max_i (A y)_i - min_j (x^T A)_j) / 2`. Zero exactly
/// at a Nash equilibrium; in the matrix's own payoff units.
pub fn exploitability(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &[f64]) -> f64 {
    let best_row = solver::col_guarantee(a, rows, cols, y);
    let best_col = solver::row_guarantee(a, rows, cols, x);
    (best_row - best_col) / 2.0
}

/// What [`matrix_search`] found.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct MatrixSearchResult {
    /// Player 1's (row) final mixed strategy.
    pub row: Vec<f64>,
    /// Player 2's (column) final mixed strategy.
    pub col: Vec<f64>,
    /// Exploitability of the pair, in payoff units.
    pub exploitability: f64,
    /// The game's value (exact, from the solver).
    pub value: f64,
    /// The exact Nash strategies, for comparison.
    pub nash_row: Vec<f64>,
    /// The exact Nash column strategy.
    pub nash_col: Vec<f64>,
    /// Iterations run.
    pub iterations: u64,
}

/// The search configuration of a matrix search: `policy` by name (with its
/// exploration parameter `explore`, gamma for EXP3 / regret matching, c for UCB1 /
/// UCB1-Tuned, if given), `iterations`, and the final-move rule whose distribution is
/// reported, by name.
pub fn config(
    policy: &str,
    explore: Option<f64>,
    final_move: &str,
    iterations: u64,
) -> Result<SearchConfig> {
    let mut policy = SelectionPolicy::from_name(policy)?;
    if let Some(x) = explore {
        match &mut policy {
            SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } => {
                *gamma = x
            }
            SelectionPolicy::Ucb1 { c } | SelectionPolicy::Ucb1Tuned { c } => *c = x,
            SelectionPolicy::Thompson { .. } => {
                return Err(Error::Inconsistent {
                    field: "explore".into(),
                    rule: "does not apply to policy thompson".into(),
                });
            }
        }
    }
    let config = SearchConfig {
        policy,
        final_move: FinalMove::from_name(final_move)?,
        budget: Budget {
            iterations: Some(iterations),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    config.validate()?;
    Ok(config)
}

/// Runs the SMCTS engine on the one-shot game `rows` and reports each player's final
/// mixed strategy (the final-move rule's distribution) and its exploitability.
pub fn matrix_search(
    rows: &[Vec<f64>],
    config: &SearchConfig,
    seed: u64,
) -> Result<MatrixSearchResult> {
    let game = MatrixGame::new(rows)?;
    let mut search = Search::new(game.clone(), MatrixState::default(), *config, seed)?;
    search.complete(&NoClock)?;
    let stats = search.root_stats();
    let (x, _) = stats.final_distribution(Player::One, config);
    let (y, _) = stats.final_distribution(Player::Two, config);
    let (m, n) = (game.rows(), game.cols());
    let exact = solver::solve(game.payoff(), m, n)?;
    Ok(MatrixSearchResult {
        exploitability: exploitability(game.payoff(), m, n, &x, &y),
        row: x,
        col: y,
        value: exact.value,
        nash_row: exact.row.as_slice().to_vec(),
        nash_col: exact.col.as_slice().to_vec(),
        iterations: search.iterations(),
    })
}
