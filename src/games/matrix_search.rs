//! The engine on a one-shot matrix game: a teaching demo of what the selection
//! policies converge to (regret matching to a Nash equilibrium; UCB1, i.e. DUCT, not
//! necessarily). The run is the games' convergence driver
//! ([`super::searched::converge_with`]) on the matrix game, measured at its own
//! checkpoints by the final-move rule's strategies and their exploitability.

use serde::{Deserialize, Serialize};

use super::exact;
use super::searched::converge_with;
use crate::engine::game::{MatrixGame, MatrixState, Player};
use crate::engine::search::options::{self, OptionValue};
use crate::engine::search::{NoClock, Search, SearchConfig, SelectionPolicy, payoff_scale};
use crate::engine::solver;
use crate::error::Result;

/// Exploitability of the strategy pair `(x, y)` (the row and the column player's
/// mixed strategies) in `game`: the games' NashConv / 2 of the exact best responses,
/// `(max_i (A y)_i - min_j (x^T A)_j) / 2`. Zero exactly at a Nash equilibrium; in the
/// matrix's own payoff units, and finite for every finite matrix (at most half its
/// span). Never negative: round-off that makes the two sides cross (they are equal at
/// an equilibrium) is read as 0.
///
/// # Errors
///
/// When `x` or `y` is not a strategy of the game (as [`exact::nash_conv`]).
pub fn exploitability(game: &MatrixGame, x: &[f64], y: &[f64]) -> Result<f64> {
    let measure = |g: &MatrixGame| {
        exact::nash_conv(g, |_| [x.to_vec(), y.to_vec()]).map(|nc| nc.exploitability())
    };
    let largest = game.payoff().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let scale = payoff_scale(largest, 1.0);
    let e = if scale == 1.0 {
        measure(game)?
    } else {
        // Payoffs near +-f64::MAX (whose span overflows) or subnormal: measured on the
        // matrix scaled by an exact power of two, and scaled back.
        let rows: Vec<Vec<f64>> = game
            .payoff()
            .chunks(game.cols())
            .map(|r| r.iter().map(|v| v * scale).collect())
            .collect();
        measure(&MatrixGame::new(&rows)?)? / scale
    };
    Ok(e.max(0.0))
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
    /// Both players' final mixed strategies at checkpoints along the run (about four
    /// per doubling of the iteration count, the last at `iterations`), so that a page
    /// can draw each policy's strategy path on the simplex from one search.
    pub path: Vec<MatrixCheckpoint>,
}

/// Both players' strategies after `iterations` iterations of a matrix search.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct MatrixCheckpoint {
    /// Iterations run so far.
    pub iterations: u64,
    /// Player 1's (row) final mixed strategy then.
    pub row: Vec<f64>,
    /// Player 2's (column) final mixed strategy then.
    pub col: Vec<f64>,
    /// Exploitability of the pair then, in payoff units.
    pub exploitability: f64,
}

/// Checkpoints per doubling of the iteration count: a path of at most
/// `4 * 64 + 1` points, smooth enough to show a cycle.
const CHECKPOINTS_PER_DOUBLING: u32 = 4;

/// The iteration counts of the checkpoints of a run of `iterations`: 1, then about
/// four per doubling, strictly increasing, ending at `iterations` (empty for 0).
pub fn checkpoints(iterations: u64) -> Vec<u64> {
    super::searched::checkpoints(iterations, CHECKPOINTS_PER_DOUBLING)
}

/// Fewest actions a side of an edited game has: with one action a side has no choice
/// to learn, and its simplex is a point. The solver takes one ([`solver::MAX_ACTIONS`]
/// is the other bound).
pub const EDITOR_MIN_ACTIONS: usize = 2;

/// The seed of the pages' matrix searches unless one is given.
pub const DEFAULT_SEED: u64 = 1;

/// What a page says of a payoff matrix beside it, worked out from the matrix: its
/// value, whether it is symmetric and how the solver's equilibrium mixes.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MatrixNote {
    /// The game's value to the row player.
    pub value: f64,
    /// The row player's maxmin strategy.
    pub row: Vec<f64>,
    /// The column player's minmax strategy.
    pub col: Vec<f64>,
    /// Square with `a[j][i] == -a[i][j]`: both players face the same game, so the
    /// value is 0.
    pub symmetric: bool,
    /// Both strategies pure (a saddle point).
    pub pure: bool,
    /// One sentence: "Symmetric, value 0: the row player mixes 3 of 3 actions, the
    /// column player 3 of 3."
    pub text: String,
}

/// Probabilities above this count as played (the solver's round-off is far below).
const SUPPORT_EPS: f64 = 1e-9;

/// The note on the game `rows` (row-player payoffs), solved exactly.
///
/// # Errors
///
/// The solver's refusal of a bad matrix (as [`solver::check_rows`]).
pub fn matrix_note(rows: &[Vec<f64>]) -> Result<MatrixNote> {
    let sol = solver::solve_rows(rows)?.to_mixed();
    let (m, n) = (rows.len(), rows[0].len());
    let symmetric = m == n && (0..m).all(|i| (0..n).all(|j| rows[j][i] == -rows[i][j]));
    let support = |p: &[f64]| p.iter().filter(|&&x| x > SUPPORT_EPS).count();
    let (kr, kc) = (support(&sol.row), support(&sol.col));
    let pure = kr == 1 && kc == 1;
    let how = if pure {
        "a pure equilibrium (a saddle point): each player plays one action".to_string()
    } else {
        format!("the row player mixes {kr} of {m} actions, the column player {kc} of {n}")
    };
    let kind = if symmetric {
        "Symmetric"
    } else {
        "Not symmetric"
    };
    let text = format!("{kind}, value {}: {how}.", payoff_text(sol.value));
    Ok(MatrixNote {
        value: sol.value,
        row: sol.row,
        col: sol.col,
        symmetric,
        pure,
        text,
    })
}

/// A payoff in words: at most 3 decimals, no trailing zeros, a real minus sign.
fn payoff_text(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".to_string(),
        _ => s.replacen('-', "\u{2212}", 1),
    }
}

/// A matrix game to learn from: the row player's payoffs (the column player gets
/// their negative), the action names and a one-line teaching note.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct MatrixPreset {
    /// Stable key (`<smcts-dogfight mode="matrix" game="...">`).
    pub key: &'static str,
    /// Name for a picker.
    pub label: &'static str,
    /// The row player's action names.
    pub rows: &'static [&'static str],
    /// The column player's action names.
    pub cols: &'static [&'static str],
    /// Row-player payoffs, row-major.
    pub matrix: &'static [&'static [f64]],
    /// What the game teaches, in one line.
    pub note: &'static str,
}

const RPS: &[&str] = &["rock", "paper", "scissors"];
const PENNIES: &[&str] = &["heads", "tails"];
const PD: &[&str] = &["cooperate", "defect"];

/// The matrix games of the teaching pages, in picker order.
pub const PRESETS: &[MatrixPreset] = &[
    MatrixPreset {
        key: "rps",
        label: "Rock-paper-scissors",
        rows: RPS,
        cols: RPS,
        matrix: &[&[0.0, -1.0, 1.0], &[1.0, 0.0, -1.0], &[-1.0, 1.0, 0.0]],
        note: "Symmetric, value 0: the only equilibrium plays each action a third of the time.",
    },
    MatrixPreset {
        key: "biased-rps",
        label: "Biased rock-paper-scissors",
        rows: RPS,
        cols: RPS,
        matrix: &[&[0.0, -0.25, 0.5], &[0.25, 0.0, -0.05], &[-0.5, 0.05, 0.0]],
        note: "Uneven stakes move the equilibrium off the centre: 1/16 rock, 10/16 paper, 5/16 scissors.",
    },
    MatrixPreset {
        key: "matching-pennies",
        label: "Matching pennies",
        rows: PENNIES,
        cols: PENNIES,
        matrix: &[&[1.0, -1.0], &[-1.0, 1.0]],
        note: "The row player wins on a match, the column player on a mismatch: 50/50 each.",
    },
    MatrixPreset {
        key: "prisoners-dilemma",
        label: "Prisoner's dilemma (zero-sum reading)",
        rows: PD,
        cols: PD,
        matrix: &[&[3.0, 0.0], &[5.0, 1.0]],
        note: "The row player's dilemma payoffs, the column player gets minus them (the engine's games are zero-sum): defect still dominates for both, (defect, defect) is worth 1, and the gain of cooperating together is gone.",
    },
    MatrixPreset {
        key: "dominated",
        label: "A dominated action",
        rows: &["A", "B", "C"],
        cols: &["X", "Y", "Z"],
        matrix: &[&[2.0, -1.0, 3.0], &[-1.0, 1.0, 2.0], &[1.0, -2.0, 1.5]],
        note: "C pays less than A whatever the column does (and Z costs the column more than X): a learner drops them and mixes A and B 40/60, value 0.2.",
    },
    MatrixPreset {
        key: "asymmetric-pennies",
        label: "Asymmetric pennies",
        rows: PENNIES,
        cols: PENNIES,
        matrix: &[&[2.0, -1.0], &[-1.0, 1.0]],
        note: "A match on heads pays 2: the equilibrium is 40% heads, 60% tails and the game is worth 0.2 to the row player.",
    },
    MatrixPreset {
        key: "penalty-kick",
        label: "Penalty kick",
        rows: &["kick left", "kick right"],
        cols: &["dive left", "dive right"],
        matrix: &[&[0.5, 0.9], &[0.8, 0.3]],
        note: "Payoff = probability of a goal (the keeper gets minus it): the kicker mixes about 56/44.",
    },
    MatrixPreset {
        key: "rpsls",
        label: "Rock-paper-scissors-lizard-Spock",
        rows: &["rock", "paper", "scissors", "lizard", "Spock"],
        cols: &["rock", "paper", "scissors", "lizard", "Spock"],
        matrix: &[
            &[0.0, -1.0, 1.0, 1.0, -1.0],
            &[1.0, 0.0, -1.0, -1.0, 1.0],
            &[-1.0, 1.0, 0.0, 1.0, -1.0],
            &[-1.0, 1.0, -1.0, 0.0, 1.0],
            &[1.0, -1.0, 1.0, -1.0, 0.0],
        ],
        note: "Five actions, each beating two and losing to two: uniform equilibrium, value 0.",
    },
    MatrixPreset {
        key: "saddle",
        label: "Saddle point (pure equilibrium)",
        rows: &["A", "B", "C"],
        cols: &["X", "Y", "Z"],
        matrix: &[&[4.0, 2.0, 3.0], &[1.0, 0.0, -1.0], &[5.0, 1.0, 2.0]],
        note: "A pure equilibrium (A, Y) worth 2: a good learner stops mixing.",
    },
];

/// The search configuration of a matrix search: `policy` by name (with its
/// exploration parameter `explore`, gamma for EXP3 / regret matching, c for UCB1 /
/// UCB1-Tuned, and UCB1 / UCB1-Tuned's tie window `ties`, if given), `iterations`, and
/// the final-move rule whose distribution is reported, by name. Each is set and
/// checked by its row of the option table, so errors name the option as given here.
pub fn config(
    policy: &str,
    explore: Option<f64>,
    ties: Option<f64>,
    final_move: &str,
    iterations: u64,
) -> Result<SearchConfig> {
    let row = |key: &str| options::option(key).expect("an option of the table");
    let mut c = row("policy").apply(&SearchConfig::PAPER_M, "policy", policy)?;
    if let Some(w) = ties {
        c = row("ties").apply_value(&c, "ties", OptionValue::Number(w))?;
    }
    if let Some(x) = explore {
        // One knob for both kinds of exploration: the table keeps UCB's c apart.
        let key = match c.policy {
            SelectionPolicy::Ucb1 { .. } | SelectionPolicy::Ucb1Tuned { .. } => "c",
            _ => "explore",
        };
        c = row(key).apply_value(&c, "explore", OptionValue::Number(x))?;
    }
    c = row("final").apply(&c, "final", final_move)?;
    row("iterations").apply_value(&c, "iterations", OptionValue::Integer(iterations))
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
    let (m, n) = (game.rows(), game.cols());
    let strategies = |search: &Search<MatrixGame>| {
        let stats = search.root_stats();
        let (x, _) = stats.final_distribution(Player::One, config);
        let (y, _) = stats.final_distribution(Player::Two, config);
        (x, y)
    };
    let (measured, _) = converge_with(
        &mut search,
        &checkpoints(config.budget.iterations.unwrap_or(0)),
        &NoClock,
        None,
        |search, _| Ok(Some(strategies(search))),
        |_| {},
    )?;
    let path = measured
        .into_iter()
        .map(|p| {
            let (x, y) = p.measured;
            Ok(MatrixCheckpoint {
                iterations: p.iterations,
                exploitability: exploitability(&game, &x, &y)?,
                row: x,
                col: y,
            })
        })
        .collect::<Result<_>>()?;
    // A budget without an iteration count (or a node cap met first) ends here.
    search.complete(&NoClock)?;
    let (x, y) = strategies(&search);
    let exact = solver::solve(game.payoff(), m, n)?;
    Ok(MatrixSearchResult {
        exploitability: exploitability(&game, &x, &y)?,
        row: x,
        col: y,
        value: exact.value,
        nash_row: exact.row.as_slice().to_vec(),
        nash_col: exact.col.as_slice().to_vec(),
        iterations: search.iterations(),
        path,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checkpoints_double_and_end_at_the_budget() {
        assert!(checkpoints(0).is_empty());
        assert_eq!(checkpoints(1), vec![1]);
        assert_eq!(checkpoints(8), vec![1, 2, 3, 4, 5, 6, 7, 8]);
        let c = checkpoints(100_000);
        assert!(c.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(*c.last().unwrap(), 100_000);
        assert!(c.len() < 70, "{}", c.len());
        assert!(checkpoints(u64::MAX).len() <= 4 * 64 + 1);
    }

    #[test]
    fn the_path_ends_at_the_result_and_rm_nears_the_centre_of_rps() {
        let rows: Vec<Vec<f64>> = PRESETS[0].matrix.iter().map(|r| r.to_vec()).collect();
        let cfg = config("rm", None, None, "mixed", 20_000).unwrap();
        let r = matrix_search(&rows, &cfg, 1).unwrap();
        let last = r.path.last().unwrap();
        assert_eq!(last.iterations, 20_000);
        assert_eq!((&last.row, &last.col), (&r.row, &r.col));
        assert!(
            r.row.iter().all(|p| (p - 1.0 / 3.0).abs() < 0.05),
            "{:?}",
            r.row
        );
    }

    #[test]
    fn every_preset_solves_with_the_equilibrium_its_note_quotes() {
        let mut keys: Vec<&str> = PRESETS.iter().map(|p| p.key).collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), PRESETS.len(), "keys are unique");
        let solve = |key: &str| {
            let p = PRESETS.iter().find(|p| p.key == key).unwrap();
            assert_eq!(p.rows.len(), p.matrix.len(), "{key}");
            assert!(p.matrix.iter().all(|r| r.len() == p.cols.len()), "{key}");
            let rows: Vec<Vec<f64>> = p.matrix.iter().map(|r| r.to_vec()).collect();
            solver::solve_rows(&rows).unwrap()
        };
        for p in PRESETS {
            solve(p.key);
        }
        let near = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
        let biased = solve("biased-rps");
        assert!(near(
            biased.row.as_slice(),
            &[1.0 / 16.0, 10.0 / 16.0, 5.0 / 16.0]
        ));
        let pd = solve("prisoners-dilemma");
        assert!(near(pd.row.as_slice(), &[0.0, 1.0]) && near(pd.col.as_slice(), &[0.0, 1.0]));
        assert!((pd.value - 1.0).abs() < 1e-9);
        let dom = solve("dominated");
        assert!(
            near(dom.row.as_slice(), &[0.4, 0.6, 0.0])
                && near(dom.col.as_slice(), &[0.4, 0.6, 0.0])
        );
        assert!((dom.value - 0.2).abs() < 1e-9);
    }
}
