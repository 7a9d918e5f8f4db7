//! `dogfight matrix-search`: the SMCTS engine on a one-shot matrix game.

use crate::number::payoff;
use std::io::Write;

use clap::Args;
use serde_json::json;

use smcts_dogfight::games::matrix_search as matrix;

use crate::error::{CliError, CliResult};
use crate::options::parse_seed;
use crate::solve::parse_matrix;

/// Arguments of `dogfight matrix-search`.
#[derive(Args, Debug)]
pub struct MatrixSearchArgs {
    /// The row player's payoff matrix as JSON.
    #[arg(allow_hyphen_values = true)]
    pub matrix: String,
    /// Selection policy: ucb1, thompson, ucb1-tuned, exp3, rm.
    #[arg(long, default_value = "rm")]
    pub policy: String,
    /// Iterations.
    #[arg(long, default_value_t = 100_000)]
    pub iterations: u64,
    /// Final move whose distribution is reported: mixed (default), nash, robust, max.
    #[arg(long = "final", default_value = "mixed")]
    pub final_move: String,
    /// Exploration gamma for exp3 / rm, or c for ucb1.
    #[arg(long, allow_hyphen_values = true)]
    pub explore: Option<f64>,
    /// Tie window W of ucb1 / ucb1-tuned: indices within W of the best count as tied
    /// and one is drawn at random (default 0: only exact ties).
    #[arg(long, allow_hyphen_values = true)]
    pub ties: Option<f64>,
    /// Seed.
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the search and writes each player's strategy next to the Nash strategy.
pub fn run(a: MatrixSearchArgs, out: &mut dyn Write) -> CliResult {
    let rows = parse_matrix(&a.matrix)?;
    let config = matrix::config(&a.policy, a.explore, a.ties, &a.final_move, a.iterations)?;
    let policy = config.policy;
    let r = matrix::matrix_search(&rows, &config, a.seed)?;
    let text = if a.json {
        json!({
            "policy": policy.name(),
            "iterations": r.iterations,
            "row": r.row,
            "col": r.col,
            "exploitability": r.exploitability,
            "value": r.value,
            "nashRow": r.nash_row,
            "nashCol": r.nash_col,
        })
        .to_string()
    } else {
        let fmt = |p: &[f64]| {
            p.iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        format!(
            "{} after {} iterations ({} final move):\n  row player:    {}   (Nash {})\n  column player: {}   (Nash {})\n  exploitability {} (game value {})",
            policy.name(),
            r.iterations,
            config.final_move.name(),
            fmt(&r.row),
            fmt(&r.nash_row),
            fmt(&r.col),
            fmt(&r.nash_col),
            payoff(r.exploitability, 5),
            payoff(r.value, 6)
        )
    };
    writeln!(out, "{text}").map_err(CliError::stdout)
}
