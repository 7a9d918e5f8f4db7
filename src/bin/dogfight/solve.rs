//! `dogfight solve`: a zero-sum matrix game solved exactly.

use crate::number::payoff;
use std::io::Write;

use clap::Args;
use serde_json::json;

use smcts_dogfight::{Error, solver};

use crate::error::{CliError, CliResult};

/// Arguments of `dogfight solve`.
#[derive(Args, Debug)]
pub struct SolveArgs {
    /// The row player's payoff matrix as JSON, e.g. '[[0,-1,1],[1,0,-1],[-1,1,0]]'.
    #[arg(allow_hyphen_values = true)]
    pub matrix: String,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Reads a payoff matrix given as JSON rows.
pub fn parse_matrix(text: &str) -> Result<Vec<Vec<f64>>, Error> {
    // serde's message may quote the input too: both are cut to an excerpt.
    serde_json::from_str(text).map_err(|e| {
        Error::parse(
            "matrix",
            text,
            format!(
                "a JSON array of rows of numbers, e.g. [[0,-1],[-1,0]] ({})",
                smcts_dogfight::error::excerpt(&e.to_string())
            ),
        )
    })
}

/// Solves and writes the value and both maxmin strategies.
pub fn run(a: SolveArgs, out: &mut dyn Write) -> CliResult {
    let rows = parse_matrix(&a.matrix)?;
    let sol = solver::solve_rows(&rows).map_err(Error::from)?;
    let text = if a.json {
        json!({"value": sol.value, "row": sol.row.as_slice(), "col": sol.col.as_slice()})
            .to_string()
    } else {
        let fmt = |p: &[f64]| {
            p.iter()
                .map(|x| format!("{x:.6}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        format!(
            "value of the game (row player's payoff): {}\nrow player's maxmin strategy:    {}\ncolumn player's minmax strategy: {}",
            payoff(sol.value, 9),
            fmt(sol.row.as_slice()),
            fmt(sol.col.as_slice())
        )
    };
    writeln!(out, "{text}").map_err(CliError::stdout)
}
