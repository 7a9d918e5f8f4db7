//! `dogfight game solve`: a game solved by backward induction.

use crate::number::payoff;
use std::io::Write;
use std::time::Instant;

use clap::Args;
use serde_json::{Value, json};

use smcts_dogfight::games::tasks::{self, Solved};

use crate::error::{CliError, CliResult};

/// Arguments of `dogfight game solve`.
#[derive(Args, Debug)]
pub struct GameSolveArgs {
    /// The game, e.g. 'oshi-zumo:coins=10,size=3,min-bid=1,utility=wtl',
    /// 'goofspiel:cards=5,order=descending,returns=wl', 'random:branching=3,depth=4,seed=792',
    /// 'brps', 'matrix:[[0,-1],[-1,0]]'.
    pub spec: String,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// A count as JSON: an integer while it fits, else a float.
pub fn count(x: u128) -> Value {
    u64::try_from(x).map_or_else(|_| json!(x as f64), |v| json!(v))
}

/// The solution as JSON and as text.
fn shown(sol: &Solved, seconds: f64) -> (Value, String) {
    let [row, col] = &sol.root;
    let json = json!({
        "value": sol.value,
        "nodes_per_depth": sol.nodes_per_depth.iter().map(|&n| count(n)).collect::<Vec<_>>(),
        "no_saddle_per_depth": sol.no_saddle_per_depth.iter().map(|&n| count(n)).collect::<Vec<_>>(),
        "states": sol.states,
        "seconds": seconds,
        "max_gap": sol.max_gap,
        "root": {"player1": row, "player2": col, "stage": sol.root_stage},
    });
    let fmt = |v: &[(String, f64)]| {
        v.iter()
            .map(|(n, x)| format!("{n} {x:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let per_depth = |v: &[u128]| v.iter().map(u128::to_string).collect::<Vec<_>>().join(" ");
    let text = format!(
        "value (player 1): {}\ndistinct non-terminal states: {}\ngame-tree nodes per depth: {}\nwithout a pure saddle point: {}\nat the root, player 1 plays: {}\n             player 2 plays: {}\nsolved in {:.3} s",
        payoff(sol.value, 9),
        sol.states,
        per_depth(&sol.nodes_per_depth),
        per_depth(&sol.no_saddle_per_depth),
        fmt(row),
        fmt(col),
        seconds
    );
    (json, text)
}

/// Solves and writes the value, the counts and the root's strategies.
pub fn run(a: GameSolveArgs, out: &mut dyn Write) -> CliResult {
    let spec = crate::game_args::parse_spec(&a.spec)?;
    let start = Instant::now();
    let sol = tasks::solve(&spec)?;
    let (mut json, text) = shown(&sol, start.elapsed().as_secs_f64());
    let text = if a.json {
        json["game"] = json!(spec.to_string());
        json.to_string()
    } else {
        format!("{spec}\n{text}")
    };
    writeln!(out, "{text}").map_err(CliError::stdout)
}
