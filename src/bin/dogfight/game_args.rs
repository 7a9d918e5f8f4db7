//! What the `dogfight game` subcommands share: reading a game spec, the search flags
//! and the JSON form of a search, and reading their runs' JSON back. Apart from
//! `game.rs` (which only dispatches), so the subcommands and the dispatch do not import
//! each other.

use clap::Args;

use smcts_dogfight::games::GameSpec;
use smcts_dogfight::play::game_search;
use smcts_dogfight::search::{SearchConfig, SelectionPolicy};
use smcts_dogfight::{Error, Tactic};

use crate::error::CliResult;
use crate::options::parse_seed;

/// Reads a game spec.
pub fn parse_spec(text: &str) -> Result<GameSpec, smcts_dogfight::Error> {
    text.parse()
}

/// The search knobs of the game commands.
#[derive(Args, Debug, Clone)]
pub struct SearchArgs {
    /// Iterations of the search (per move in a tournament); overrides the tactic's
    /// `iterations=` (default 10000).
    #[arg(long)]
    pub iterations: Option<u64>,
    /// UCB1 / UCB1-Tuned tie window W in [0, 1]: indices within W of the best count as
    /// tied and one is drawn at random; overrides the tactic's `ties=`.
    #[arg(long, allow_hyphen_values = true)]
    pub ties: Option<f64>,
    /// Seed.
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
}

impl SearchArgs {
    /// The configuration of the search tactic `text` (given as `--field`) on a game,
    /// with `--iterations` and `--ties` applied over its own options; its memory
    /// ceiling must fit this machine (the game commands hold one tree at a time).
    pub fn config(&self, field: &str, text: &str) -> CliResult<SearchConfig> {
        let mut t = Tactic::Smcts(game_search::search_config(field, text)?);
        if let Some(n) = self.iterations {
            t = t.with_option("iterations", &n.to_string())?;
        }
        if let Some(w) = self.ties {
            t = t.with_option("ties", &w.to_string())?;
        }
        let Tactic::Smcts(c) = t else {
            unreachable!("options keep a search tactic a search tactic")
        };
        crate::options::check_memory(&[(field, c.memory_mb)], 1)?;
        Ok(c)
    }
}

/// A search configuration as the JSON of the game commands shows it (and `game
/// report` reads it back).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SearchJson {
    /// The tactic's canonical name.
    pub tactic: String,
    /// The selection policy.
    pub policy: SelectionPolicy,
    /// The iteration budget.
    pub iterations: Option<u64>,
}

impl SearchJson {
    /// The JSON form of a configuration.
    pub fn of(c: &SearchConfig) -> SearchJson {
        SearchJson {
            tactic: Tactic::Smcts(*c).name(),
            policy: c.policy,
            iterations: c.budget.iterations,
        }
    }

    /// Checks a form read back: a search tactic that parses, a valid policy.
    pub fn validate(&self) -> Result<(), Error> {
        game_search::search_config_timed("tactic", &self.tactic)?;
        self.policy.validate().map_err(|e| e.within("policy"))
    }
}

/// A search configuration as the JSON of the game commands shows it.
pub fn config_json(c: &SearchConfig) -> serde_json::Value {
    serde_json::to_value(SearchJson::of(c)).unwrap_or_default()
}

/// A game spec read back from a run's JSON: it must parse, and is kept in its
/// canonical form (no text of the file's own reaches a report).
pub fn spec_field(text: &str) -> Result<String, Error> {
    parse_spec(text)
        .map(|s| s.to_string())
        .map_err(|e| e.within("game"))
}

/// A number read back from a run's JSON: finite.
pub fn finite(field: &str, x: f64) -> Result<f64, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::range(field, x, "must be a finite number"))
    }
}
