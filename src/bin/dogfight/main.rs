//! `dogfight`: the native command-line interface. This file is the dispatcher only:
//! one module per command, `options` for what commands share, `error` for how they
//! fail.
//!
//! Native only: on wasm32 this binary is an empty stub so that `cargo test --target
//! wasm32-unknown-unknown` can build every target without pulling the CLI into wasm.

#[cfg(not(target_arch = "wasm32"))]
mod bench;
#[cfg(not(target_arch = "wasm32"))]
mod demo;
#[cfg(not(target_arch = "wasm32"))]
mod error;
#[cfg(not(target_arch = "wasm32"))]
mod fly;
#[cfg(not(target_arch = "wasm32"))]
mod game;
#[cfg(not(target_arch = "wasm32"))]
mod game_args;
#[cfg(not(target_arch = "wasm32"))]
mod game_converge;
#[cfg(not(target_arch = "wasm32"))]
mod game_exploitability;
#[cfg(not(target_arch = "wasm32"))]
mod game_report;
#[cfg(not(target_arch = "wasm32"))]
mod game_solve;
#[cfg(not(target_arch = "wasm32"))]
mod game_tournament;
#[cfg(not(target_arch = "wasm32"))]
mod matrix_search;
#[cfg(not(target_arch = "wasm32"))]
mod merge;
/// Payoffs of any magnitude in text output.
#[cfg(not(target_arch = "wasm32"))]
mod number;
#[cfg(not(target_arch = "wasm32"))]
mod options;
#[cfg(not(target_arch = "wasm32"))]
mod play;
#[cfg(not(target_arch = "wasm32"))]
#[cfg(not(target_arch = "wasm32"))]
mod plot_game;
#[cfg(not(target_arch = "wasm32"))]
mod results;
#[cfg(not(target_arch = "wasm32"))]
mod solve;
#[cfg(not(target_arch = "wasm32"))]
mod study;

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use std::io::{BufWriter, Write};

    use clap::{Parser, Subcommand};

    use crate::error::CliError;

    /// Simultaneous-move MCTS for a two-aircraft dogfight: fly, solve matrix games,
    /// play, run studies.
    #[derive(Parser, Debug)]
    #[command(name = "dogfight", version, about, long_about = None)]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand, Debug)]
    enum Command {
        /// Fly one aircraft through a maneuver sequence and print its states.
        Fly(crate::fly::FlyArgs),
        /// Solve a zero-sum matrix game (row player's payoffs) exactly.
        Solve(crate::solve::SolveArgs),
        /// Play one engagement (the paper's Algorithm 3) between two tactics.
        Play(Box<crate::play::PlayArgs>),
        /// Run the SMCTS engine on a one-shot matrix game and show where each policy's
        /// mixed strategy ends up (regret matching converges to Nash; DUCT may not).
        MatrixSearch(crate::matrix_search::MatrixSearchArgs),
        /// The benchmark games (Oshi-Zumo, Goofspiel, random and matrix games): exact
        /// solution and exploitability of strategies.
        Game(crate::game::GameArgs),
        /// Measure the engine's speed (iterations per second, decision times).
        Bench(crate::bench::BenchArgs),
        /// A Monte Carlo study: a paper case (--case I..IV) or a custom setup, in parallel.
        Study(Box<crate::study::StudyArgs>),
        /// Combine the partial results of a sharded study exactly.
        Merge(crate::merge::MergeArgs),
        /// Draw one game of a study like the paper's Figure 4 (.svg or .png).
        PlotGame(Box<crate::plot_game::PlotGameArgs>),
        /// Regenerate docs/results.md and its figures (the paper's cases and beyond).
        Results(crate::results::ResultsArgs),
        /// A short tour: fly, solve and play, with explanations.
        Demo,
    }

    /// clap's message without its usage and hint, folded onto one line (it lists
    /// missing arguments on lines of their own): every error is one line.
    fn one_line(e: &clap::Error) -> String {
        let text = e.render().to_string();
        let parts: Vec<&str> = text
            .lines()
            .map(str::trim)
            .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
            .filter(|l| !l.is_empty())
            .collect();
        let joined = parts.join(" ");
        let joined = joined.strip_prefix("error: ").unwrap_or(&joined);
        format!("{joined} (see dogfight --help)")
    }

    /// Runs the CLI; returns the process exit code: 0, or 2 on any error. A reader
    /// that stops reading (`| head`) ends the output quietly.
    pub fn main() -> i32 {
        let cli = match Cli::try_parse() {
            Ok(c) => c,
            Err(e) if !e.use_stderr() => {
                // --help and --version: their text is the answer.
                let _ = e.print();
                return 0;
            }
            Err(e)
                if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand =>
            {
                // A command named without its subcommand (`dogfight game`): what can
                // follow it is the answer, on stderr since nothing was done.
                let _ = e.print();
                return 2;
            }
            Err(e) => {
                let _ = writeln!(std::io::stderr(), "error: {}", one_line(&e));
                return 2;
            }
        };
        let stdout = std::io::stdout();
        let mut out = BufWriter::new(stdout.lock());
        let result = match cli.command {
            Command::Fly(a) => crate::fly::run(a, &mut out),
            Command::Solve(a) => crate::solve::run(a, &mut out),
            Command::Play(a) => crate::play::run(*a, &mut out),
            Command::MatrixSearch(a) => crate::matrix_search::run(a, &mut out),
            Command::Game(a) => crate::game::run(a, &mut out),
            Command::Bench(a) => crate::bench::run(a, &mut out),
            Command::Study(a) => crate::study::run(*a, &mut out),
            Command::Merge(a) => crate::merge::run(a, &mut out),
            Command::PlotGame(a) => crate::plot_game::run(*a, &mut out),
            Command::Results(a) => crate::results::run(a, &mut out),
            Command::Demo => crate::demo::run(&mut out),
        }
        .and_then(|()| out.flush().map_err(CliError::stdout));
        match result {
            Ok(()) => 0,
            Err(e) if e.is_broken_pipe() => 0,
            Err(e) => {
                let _ = writeln!(std::io::stderr(), "error: {e}");
                2
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {}
