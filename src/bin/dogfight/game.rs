//! `dogfight game`: the benchmark games of the SM-MCTS literature (Oshi-Zumo,
//! Goofspiel, random and matrix games), solved exactly and measured by best response.
//! One file per subcommand: `game_solve`, `game_exploitability`, `game_converge`,
//! `game_tournament`, `game_report` (a new subcommand is a variant here and a file);
//! what they share is `game_args`.

use std::io::Write;

use clap::{Args, Subcommand};

use crate::error::CliResult;

/// Arguments of `dogfight game`.
#[derive(Args, Debug)]
pub struct GameArgs {
    #[command(subcommand)]
    pub command: GameCommand,
}

/// The subcommands of `dogfight game`.
#[derive(Subcommand, Debug)]
pub enum GameCommand {
    /// Solve a game exactly by backward induction: its value, the game-tree nodes per
    /// depth and the stage games without a pure saddle point.
    Solve(crate::game_solve::GameSolveArgs),
    /// NashConv and exploitability (NashConv / 2) of a strategy, by exact best
    /// response.
    Exploitability(crate::game_exploitability::GameExploitabilityArgs),
    /// NashConv of a search's strategy at doubling iteration counts: one search,
    /// measured at each checkpoint (the time is the search's alone).
    Converge(crate::game_converge::GameConvergeArgs),
    /// Online play between two searches: at every move each searches the current
    /// state and plays its final move; seats swapped every other game.
    Tournament(crate::game_tournament::GameTournamentArgs),
    /// Write docs/benchmarks.md and its figures from the JSON of `converge` and
    /// `tournament` runs (see scripts/benchmarks.sh), beside the published figures.
    Report(crate::game_report::GameReportArgs),
}

/// Runs a subcommand.
pub fn run(a: GameArgs, out: &mut dyn Write) -> CliResult {
    match a.command {
        GameCommand::Solve(a) => crate::game_solve::run(a, out),
        GameCommand::Exploitability(a) => crate::game_exploitability::run(a, out),
        GameCommand::Converge(a) => crate::game_converge::run(a, out),
        GameCommand::Tournament(a) => crate::game_tournament::run(a, out),
        GameCommand::Report(a) => crate::game_report::run(a, out),
    }
}
