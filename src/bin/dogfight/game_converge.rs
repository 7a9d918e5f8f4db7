//! `dogfight game converge`: NashConv of a search's strategy against iterations and
//! seconds, at doubling checkpoints of one search.

use std::io::Write;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use smcts_dogfight::Error;
use smcts_dogfight::games::searched::{Convergence, converge};
use smcts_dogfight::games::{ExactGame, GameVisitor};
use smcts_dogfight::search::{MAX_ITERATIONS, SearchConfig};

use crate::error::{CliError, CliResult};
use crate::game::{SearchArgs, config_json};
use crate::options::WallClock;

/// Arguments of `dogfight game converge`.
#[derive(Args, Debug)]
pub struct GameConvergeArgs {
    /// The game (see `dogfight game solve --help`).
    pub spec: String,
    /// The search, as a tactic (see `dogfight game exploitability --help`).
    #[arg(long, default_value = "smcts:policy=rm")]
    pub policy: String,
    #[command(flatten)]
    pub search: SearchArgs,
    /// End the whole run within this many seconds: the search and the exact best
    /// responses that measure it at the checkpoints together (a measurement can take
    /// longer than the search). The search stops when what is left is what the last
    /// measurement took, and is measured there a last time; a checkpoint whose
    /// measurement would not leave room for that one is skipped (listed in the output).
    /// A checkpoint's seconds are the search's alone. Without `--iterations` the
    /// iterations are then unbounded (up to the engine's maximum).
    #[arg(long)]
    pub seconds: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

struct Converge(SearchConfig, u64, Option<f64>);

impl GameVisitor for Converge {
    type Output = Result<Convergence, Error>;
    fn visit<G: ExactGame>(self, game: &G) -> Self::Output {
        let total = self.0.budget.iterations.unwrap_or(0);
        let bar = ProgressBar::new(total);
        bar.set_style(
            ProgressStyle::with_template("{spinner} {bar:40} {pos}/{len} iterations  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        let points = converge(game, &self.0, self.1, &WallClock::new(), self.2, |p| {
            bar.set_position(p.iterations);
        });
        bar.finish_and_clear();
        points
    }
}

/// Runs the search and writes the curve.
pub fn run(a: GameConvergeArgs, out: &mut dyn Write) -> CliResult {
    let spec = crate::game::parse_spec(&a.spec)?;
    let mut search_args = a.search.clone();
    if a.seconds.is_some() && search_args.iterations.is_none() {
        search_args.iterations = Some(MAX_ITERATIONS);
    }
    let config = search_args.config("policy", &a.policy)?;
    let started = std::time::Instant::now();
    let run = spec.visit(Converge(config, a.search.seed, a.seconds))?;
    let wall = started.elapsed().as_secs_f64();
    let points = &run.points;
    let text = if a.json {
        let mut search = config_json(&config);
        search["seed"] = json!(a.search.seed);
        search["seconds"] = json!(a.seconds);
        json!({
            "game": spec.to_string(),
            "policy": search["tactic"].clone(),
            "search": search,
            "checkpoints": points.iter().map(|p| json!({
                "iterations": p.iterations,
                "seconds": p.seconds,
                "nash_conv": p.nash_conv,
                "exploitability": p.nash_conv / 2.0,
                "nodes": p.nodes,
            })).collect::<Vec<_>>(),
            "skipped": run.skipped,
            "wall_seconds": wall,
        })
        .to_string()
    } else {
        let mut t = format!(
            "{spec}, {} (seed {}):\n  {:>12} {:>10} {:>12} {:>10}",
            smcts_dogfight::Tactic::Smcts(config).name(),
            a.search.seed,
            "iterations",
            "seconds",
            "NashConv",
            "nodes"
        );
        for p in points {
            t.push_str(&format!(
                "\n  {:>12} {:>10.3} {:>12.6} {:>10}",
                p.iterations, p.seconds, p.nash_conv, p.nodes
            ));
        }
        if !run.skipped.is_empty() {
            let list: Vec<String> = run.skipped.iter().map(u64::to_string).collect();
            t.push_str(&format!(
                "\n  not measured, to end within {} s: the checkpoints at {} iterations",
                a.seconds.unwrap_or(0.0),
                list.join(", ")
            ));
        }
        t.push_str(&format!("\n  {wall:.2} s in all, measurements included"));
        t
    };
    writeln!(out, "{text}").map_err(CliError::stdout)
}
