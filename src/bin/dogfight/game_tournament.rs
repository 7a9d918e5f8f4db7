//! `dogfight game tournament`: online play between two searches on a game.

use std::io::Write;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::{Deserialize, Serialize};

use smcts_dogfight::games::searched::{MAX_TOURNAMENT_GAMES, TournamentResult};
use smcts_dogfight::games::{GameSpec, tasks};
use smcts_dogfight::search::SearchConfig;
use smcts_dogfight::{Error, Tactic};

use crate::error::{CliError, CliResult};
use crate::game_args::{SearchArgs, SearchJson, finite};

/// Arguments of `dogfight game tournament`.
#[derive(Args, Debug)]
pub struct GameTournamentArgs {
    /// The game (see `dogfight game solve --help`).
    pub spec: String,
    /// The first search, as a tactic (see `dogfight game exploitability --help`); the
    /// results are its.
    #[arg(long)]
    pub p1: String,
    /// The second search.
    #[arg(long)]
    pub p2: String,
    /// Games (the first search plays player 1 in even games, player 2 in odd ones).
    #[arg(long, default_value_t = 100)]
    pub games: u32,
    /// Iterations of each search at every move; overrides the tactics' `iterations=`.
    #[arg(long)]
    pub iterations_per_move: Option<u64>,
    /// UCB1 / UCB1-Tuned tie window W of both searches (overrides their `ties=`).
    #[arg(long, allow_hyphen_values = true)]
    pub ties: Option<f64>,
    /// Seed.
    #[arg(long, default_value_t = 0, value_parser = crate::options::parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// The JSON of a tournament (`--json`), from the first search's side: what `game
/// report` reads back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TournamentJson {
    /// The game's canonical spec.
    pub game: String,
    /// The first search.
    pub p1: SearchJson,
    /// The second search.
    pub p2: SearchJson,
    /// Games played.
    pub games: u32,
    /// The seed.
    pub seed: u64,
    /// The first search's wins.
    pub wins: RateJson,
    /// Draws.
    pub draws: RateJson,
    /// The first search's losses.
    pub losses: RateJson,
    /// The first search's mean points per game.
    pub mean_points: f64,
    /// Wall time of all games, s.
    pub seconds: f64,
    /// The first search's seat in each game (1 or 2).
    pub p1_seats: Vec<u8>,
    /// The first search's points in each game.
    pub p1_points: Vec<f64>,
}

/// A count of games with its rate and Wilson 95% interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateJson {
    /// Games.
    pub count: u32,
    /// `count / games`.
    pub rate: f64,
    /// The rate's Wilson 95% interval.
    pub wilson95: [f64; 2],
}

impl TournamentJson {
    /// Checks a tournament read back, field by field as the types they are: a game
    /// spec that parses (kept canonical), two searches that parse, counts that add up
    /// to the games, rates and intervals in [0, 1], finite numbers.
    pub fn validate(mut self) -> Result<TournamentJson, Error> {
        self.game = crate::game_args::spec_field(&self.game)?;
        self.p1.validate().map_err(|e| e.within("p1"))?;
        self.p2.validate().map_err(|e| e.within("p2"))?;
        smcts_dogfight::error::Range::integers(1, u64::from(MAX_TOURNAMENT_GAMES))
            .check_int("games", u64::from(self.games))?;
        let rates = [
            ("wins", self.wins),
            ("draws", self.draws),
            ("losses", self.losses),
        ];
        let counted: u64 = rates.iter().map(|(_, r)| u64::from(r.count)).sum();
        if counted != u64::from(self.games) {
            return Err(Error::Inconsistent {
                field: "wins".into(),
                rule: format!("wins, draws and losses ({counted}) must add up to the games"),
            });
        }
        for (name, r) in rates {
            let unit = smcts_dogfight::error::Range::closed(0.0, 1.0);
            unit.check(&format!("{name}.rate"), r.rate)?;
            for (k, w) in r.wilson95.iter().enumerate() {
                unit.check(&format!("{name}.wilson95[{k}]"), *w)?;
            }
        }
        let games = self.games as usize;
        if self.p1_seats.len() != games || self.p1_points.len() != games {
            return Err(Error::Inconsistent {
                field: "p1_seats".into(),
                rule: "p1_seats and p1_points hold one entry per game".into(),
            });
        }
        if let Some(k) = self.p1_seats.iter().position(|s| !matches!(s, 1 | 2)) {
            return Err(Error::range(
                format!("p1_seats[{k}]"),
                f64::from(self.p1_seats[k]),
                "must be 1 or 2",
            ));
        }
        for (k, x) in self.p1_points.iter().enumerate() {
            finite(&format!("p1_points[{k}]"), *x)?;
        }
        finite("mean_points", self.mean_points)?;
        smcts_dogfight::error::Range::closed(0.0, f64::MAX).check("seconds", self.seconds)?;
        Ok(self)
    }
}

/// The tournament, with a progress bar.
fn play(
    spec: &GameSpec,
    configs: [SearchConfig; 2],
    games: u32,
    seed: u64,
) -> Result<TournamentResult, Error> {
    let bar = ProgressBar::new(u64::from(games));
    bar.set_style(
        ProgressStyle::with_template("{spinner} {bar:40} {pos}/{len} games  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let r = tasks::tournament(spec, configs, games, seed, &mut |done| {
        bar.set_position(u64::from(done))
    });
    bar.finish_and_clear();
    r
}

/// Plays the games and writes the first search's results.
pub fn run(a: GameTournamentArgs, out: &mut dyn Write) -> CliResult {
    let spec = crate::game_args::parse_spec(&a.spec)?;
    let knobs = SearchArgs {
        iterations: a.iterations_per_move,
        ties: a.ties,
        seed: a.seed,
    };
    let configs = [knobs.config("p1", &a.p1)?, knobs.config("p2", &a.p2)?];
    let t0 = std::time::Instant::now();
    let r = play(&spec, configs, a.games, a.seed)?;
    let seconds = t0.elapsed().as_secs_f64();
    let names = configs.map(|c| Tactic::Smcts(c).name());
    let rates = |count: u32, i: usize| RateJson {
        count,
        rate: f64::from(count) / f64::from(a.games),
        wilson95: r.intervals[i],
    };
    let text = if a.json {
        let json = TournamentJson {
            game: spec.to_string(),
            p1: SearchJson::of(&configs[0]),
            p2: SearchJson::of(&configs[1]),
            games: a.games,
            seed: a.seed,
            wins: rates(r.wins, 0),
            draws: rates(r.draws, 1),
            losses: rates(r.losses, 2),
            mean_points: r.mean_points,
            seconds,
            p1_seats: r.games.iter().map(|g| g.seat.number()).collect(),
            p1_points: r.games.iter().map(|g| g.points).collect(),
        };
        serde_json::to_string(&json).map_err(|e| CliError::stdout(e.into()))?
    } else {
        let line = |what: &str, k: u32, i: usize| {
            format!(
                "\n  {what:<7} {k:>6}  {:.3}  [{:.3}, {:.3}]",
                f64::from(k) / f64::from(a.games),
                r.intervals[i][0],
                r.intervals[i][1]
            )
        };
        format!(
            "{spec}: {} games, p1 {} against p2 {} (seats swapped every other game, seed {}):\n  p1's    count  rate   Wilson 95%{}{}{}\n  mean points of p1 {:.4}",
            a.games,
            names[0],
            names[1],
            a.seed,
            line("wins", r.wins, 0),
            line("draws", r.draws, 1),
            line("losses", r.losses, 2),
            r.mean_points
        )
    };
    writeln!(out, "{text}").map_err(CliError::stdout)
}
