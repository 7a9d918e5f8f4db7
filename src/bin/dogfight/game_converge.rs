//! `dogfight game converge`: NashConv of a search's strategy against iterations and
//! seconds, at doubling checkpoints of one search.

use crate::number::payoff;
use std::io::Write;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::{Deserialize, Serialize};

use smcts_dogfight::Error;
use smcts_dogfight::games::searched::{self, Convergence};
use smcts_dogfight::games::{GameSpec, tasks};
use smcts_dogfight::search::SelectionPolicy;
use smcts_dogfight::search::{MAX_ITERATIONS, SearchConfig};

use crate::error::{CliError, CliResult};
use crate::game_args::{SearchArgs, SearchJson};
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

/// The JSON of a run (`--json`), what `game report` reads back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConvergeJson {
    /// The game's canonical spec.
    pub game: String,
    /// The search tactic's canonical name.
    pub policy: String,
    /// The search.
    pub search: ConvergeSearch,
    /// The checkpoints measured.
    pub checkpoints: Vec<CheckpointJson>,
    /// The iteration counts of the checkpoints not measured (runs made before this
    /// field have none).
    #[serde(default)]
    pub skipped: Vec<u64>,
    /// The whole run's wall time, s (none in runs made before this field).
    #[serde(default)]
    pub wall_seconds: Option<f64>,
}

/// The search of a run: its configuration as [`SearchJson`] (the fields spelled out,
/// so that an error reading them names the field), its seed and the time limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConvergeSearch {
    /// The tactic's canonical name.
    pub tactic: String,
    /// The selection policy.
    pub policy: SelectionPolicy,
    /// The iteration budget.
    pub iterations: Option<u64>,
    /// Its seed.
    pub seed: u64,
    /// The run's time limit, s.
    pub seconds: Option<f64>,
}

impl ConvergeSearch {
    /// Its configuration.
    pub fn config(&self) -> SearchJson {
        SearchJson {
            tactic: self.tactic.clone(),
            policy: self.policy,
            iterations: self.iterations,
        }
    }
}

/// One checkpoint of a run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CheckpointJson {
    /// Iterations run so far.
    pub iterations: u64,
    /// Seconds of search so far.
    pub seconds: f64,
    /// NashConv of the strategy the search leaves.
    pub nash_conv: f64,
    /// NashConv / 2.
    pub exploitability: f64,
    /// Nodes below the root.
    pub nodes: u64,
}

impl ConvergeJson {
    /// Checks a run read back, field by field as the types they are: a game spec
    /// that parses (kept in its canonical form), a search that parses, a time limit
    /// `converge` accepts, checkpoints at increasing iteration counts with finite
    /// numbers and non-negative, non-decreasing seconds.
    pub fn validate(mut self) -> Result<ConvergeJson, Error> {
        self.game = crate::game_args::spec_field(&self.game)?;
        smcts_dogfight::play::game_search::search_config_timed("policy", &self.policy)?;
        self.search
            .config()
            .validate()
            .map_err(|e| e.within("search"))?;
        if let Some(s) = self.search.seconds {
            searched::CONVERGE_SECONDS.check("search.seconds", s)?;
        }
        if self.checkpoints.is_empty() {
            return Err(Error::Inconsistent {
                field: "checkpoints".into(),
                rule: "a run has at least one".into(),
            });
        }
        let mut before: Option<CheckpointJson> = None;
        for (k, c) in self.checkpoints.iter().enumerate() {
            let field = |f: &str| format!("checkpoints[{k}].{f}");
            for (f, x) in [
                ("seconds", c.seconds),
                ("nash_conv", c.nash_conv),
                ("exploitability", c.exploitability),
            ] {
                crate::game_args::finite(&field(f), x)?;
            }
            let rising = before.is_none_or(|b| c.iterations > b.iterations);
            if c.iterations == 0 || !rising {
                return Err(Error::range(
                    field("iterations"),
                    c.iterations as f64,
                    "must be a positive integer above the checkpoint before",
                ));
            }
            if c.seconds < before.map_or(0.0, |b| b.seconds) {
                return Err(Error::range(
                    field("seconds"),
                    c.seconds,
                    "must be at least 0 and the checkpoint before's",
                ));
            }
            before = Some(*c);
        }
        if let Some(w) = self.wall_seconds {
            crate::game_args::finite("wall_seconds", w)?;
        }
        Ok(self)
    }
}

/// One search of `config`, measured at its checkpoints, with a progress bar.
fn converge(
    spec: &GameSpec,
    config: &SearchConfig,
    seed: u64,
    max_seconds: Option<f64>,
) -> Result<Convergence, Error> {
    let total = config.budget.iterations.unwrap_or(0);
    let bar = ProgressBar::new(total);
    bar.set_style(
        ProgressStyle::with_template("{spinner} {bar:40} {pos}/{len} iterations  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let points = tasks::converge(
        spec,
        config,
        seed,
        &WallClock::new(),
        max_seconds,
        &mut |p| {
            bar.set_position(p.iterations);
        },
    );
    bar.finish_and_clear();
    points
}

/// Runs the search and writes the curve.
pub fn run(a: GameConvergeArgs, out: &mut dyn Write) -> CliResult {
    let spec = crate::game_args::parse_spec(&a.spec)?;
    let mut search_args = a.search.clone();
    if a.seconds.is_some() && search_args.iterations.is_none() {
        search_args.iterations = Some(MAX_ITERATIONS);
    }
    let config = search_args.config("policy", &a.policy)?;
    let started = std::time::Instant::now();
    let run = converge(&spec, &config, a.search.seed, a.seconds)?;
    let wall = started.elapsed().as_secs_f64();
    let points = &run.points;
    let text = if a.json {
        let search = SearchJson::of(&config);
        let json = ConvergeJson {
            game: spec.to_string(),
            policy: search.tactic.clone(),
            search: ConvergeSearch {
                tactic: search.tactic,
                policy: search.policy,
                iterations: search.iterations,
                seed: a.search.seed,
                seconds: a.seconds,
            },
            checkpoints: points
                .iter()
                .map(|p| CheckpointJson {
                    iterations: p.iterations,
                    seconds: p.seconds,
                    nash_conv: p.nash_conv,
                    exploitability: p.nash_conv / 2.0,
                    nodes: p.nodes,
                })
                .collect(),
            skipped: run.skipped.clone(),
            wall_seconds: Some(wall),
        };
        serde_json::to_string(&json).map_err(|e| CliError::stdout(e.into()))?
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
                "\n  {:>12} {:>10.3} {:>12} {:>10}",
                p.iterations,
                p.seconds,
                payoff(p.nash_conv, 6),
                p.nodes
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
