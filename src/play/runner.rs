//! Playing one engagement: the paper's Algorithm 3 and the draw of initial conditions.
//!
//! The record keeps the trajectory (every substep on request, for plots), each side's
//! maneuvers and, on request, each decision's search report, the outcome and the time
//! of the win.
//!
//! Algorithm 3 prints `while k <= K_game or s in T`, read as `while k < K_game and s not
//! in T` (docs/model.md, "The game runner"): at most `K_game` maneuvers (70 in the paper, 70 s);
//! no win by then is a draw. Each player draws from its own random stream of the game
//! seed, so one player's randomness never shifts the other's.

use serde::{Deserialize, Serialize};

use crate::engine::game::Player;
use crate::engine::rng::Rng;
use crate::engine::search::SearchReport;
use crate::error::{Error, Range, Result};
use crate::model::aircraft::{AircraftState, Maneuver};
use crate::model::dogfight::{Dogfight, DogfightState};
use crate::play::engagement::{Match, Standing};
use crate::play::tactics::Pilot;

pub use crate::play::outcome::{K_GAME_PAPER, MAX_K_GAME, Outcome, streams};

/// The distribution initial conditions are drawn from (docs/model.md, "The game runner"):
/// positions uniform in a square centred on the origin, headings uniform in
/// [0, 2 pi), a fixed bank, redrawn while either aircraft starts inside a win set.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct InitialConditions {
    /// Half the side of the square, m (the default square is 5 m x 5 m).
    pub half_width: f64,
    /// Initial bank of both aircraft, rad.
    pub bank: f64,
}

impl InitialConditions {
    /// x, y uniform in [-2.5, 2.5] m, headings uniform, bank 0.
    pub const DEFAULT: InitialConditions = InitialConditions {
        half_width: 2.5,
        bank: 0.0,
    };

    /// Allowed half-widths of the start square, m.
    pub const HALF_WIDTH: Range = Range::open_closed(0.0, crate::model::aircraft::MAX_POSITION);
    /// Allowed start banks, rad.
    pub const BANK: Range = Range::closed(-1.5, 1.5);

    /// Checks ranges; the error names the field.
    pub fn validate(&self) -> Result<()> {
        Self::HALF_WIDTH.check("half_width", self.half_width)?;
        Self::BANK.check_angle("bank", self.bank, false)?;
        Ok(())
    }

    /// Draws an initial state that is not terminal.
    pub fn draw(&self, game: &Dogfight, rng: &mut Rng) -> Result<DogfightState> {
        self.validate()?;
        const ATTEMPTS: u32 = 100_000;
        let h = self.half_width;
        for _ in 0..ATTEMPTS {
            let mut pick = |p: Player| {
                let x = rng.uniform(-h, h);
                let y = rng.uniform(-h, h);
                let heading = rng.uniform(0.0, core::f64::consts::TAU);
                AircraftState::new(x, y, heading, self.bank, game.params(p))
            };
            let a1 = pick(Player::One);
            let a2 = pick(Player::Two);
            let s = game.initial_state(a1, a2)?;
            if !s.status.is_terminal() {
                return Ok(s);
            }
        }
        Err(Error::Inconsistent {
            field: "initial_conditions".into(),
            rule: format!("no start outside both win sets found in {ATTEMPTS} draws"),
        })
    }
}

impl Default for InitialConditions {
    fn default() -> Self {
        InitialConditions::DEFAULT
    }
}

/// Everything that happened in one game.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct GameRecord {
    /// Win of one aircraft, or draw.
    pub outcome: Outcome,
    /// Time of the win, s (at the substep where it happened), if any.
    pub win_time: Option<f64>,
    /// The joint maneuver flown at each decision.
    pub maneuvers: Vec<[Maneuver; 2]>,
    /// The initial state, then the state after each joint maneuver.
    pub states: Vec<DogfightState>,
    /// Every substep's pair of aircraft states, if recorded (for plots).
    pub substeps: Option<Vec<[AircraftState; 2]>>,
    /// Each decision's search reports of both players (`None` for a non-search
    /// tactic), if recorded.
    pub reports: Option<Vec<[Option<SearchReport>; 2]>>,
}

/// Options of [`play`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlayOptions {
    /// `K_game`, maneuvers.
    pub k_game: u32,
    /// Keep every substep's states in the record.
    pub record_substeps: bool,
    /// Keep each decision's search reports in the record.
    pub record_reports: bool,
}

impl Default for PlayOptions {
    fn default() -> Self {
        PlayOptions {
            k_game: K_GAME_PAPER,
            record_substeps: false,
            record_reports: false,
        }
    }
}

/// One maneuver of a game as it is flown, handed to the observer of [`play_observed`].
#[derive(Clone, Copy, Debug)]
pub struct Flown<'a> {
    /// Maneuvers flown so far, this one included (1 for the first).
    pub k: u32,
    /// The joint maneuver.
    pub joint: [Maneuver; 2],
    /// The state after it.
    pub state: &'a DogfightState,
    /// Its substeps' pairs of aircraft states (empty unless substeps are recorded).
    pub substeps: &'a [[AircraftState; 2]],
    /// Both players' search reports of this decision, if asked for.
    pub reports: [Option<&'a SearchReport>; 2],
}

/// Plays one game (Algorithm 3) from `initial`, each pilot seeded from its own stream
/// of `seed`, and hands every maneuver to `observe` as it is flown (only the current
/// maneuver's substeps are held, so a long game can be streamed to a file in bounded
/// memory). `options.record_*` say what the [`Flown`] carries; nothing is kept here.
/// An error from `observe` ends the game with that error. Returns the outcome and the
/// time of the win.
pub fn play_observed(
    game: &Dogfight,
    initial: DogfightState,
    pilots: [&mut dyn Pilot; 2],
    seed: u64,
    options: PlayOptions,
    observe: &mut dyn FnMut(Flown<'_>) -> Result<()>,
) -> Result<(Outcome, Option<f64>)> {
    let mut m = Match::new(game.clone(), initial, seed, options.k_game)?;
    let [p1, p2] = pilots;
    let mut substeps: Vec<[AircraftState; 2]> = Vec::new();
    while !m.is_over() {
        // Both decide on the same state before either maneuver is known: simultaneous.
        let a1 = m.decide(Player::One, p1);
        let a2 = m.decide(Player::Two, p2);
        let joint = [a1, a2];
        p1.observe(joint);
        p2.observe(joint);
        substeps.clear();
        m.step(joint, options.record_substeps.then_some(&mut substeps));
        let reports = if options.record_reports {
            [p1.last_report(), p2.last_report()]
        } else {
            [None, None]
        };
        observe(Flown {
            k: m.maneuvers(),
            joint,
            state: m.state(),
            substeps: &substeps,
            reports,
        })?;
    }
    // The loop ends only when the match is over.
    let outcome = match m.standing() {
        Standing::Over(o) => o,
        Standing::Ongoing => Outcome::Draw,
    };
    Ok((outcome, m.win_time()))
}

/// Plays one game (Algorithm 3) from `initial`, each pilot seeded from its own stream
/// of `seed`, and keeps its record (every substep and report only on request).
pub fn play(
    game: &Dogfight,
    initial: DogfightState,
    pilots: [&mut dyn Pilot; 2],
    seed: u64,
    options: PlayOptions,
) -> Result<GameRecord> {
    let mut states = vec![initial];
    let mut maneuvers = Vec::new();
    let mut substeps = options.record_substeps.then(|| vec![initial.aircraft]);
    let mut reports = options.record_reports.then(Vec::new);
    let (outcome, win_time) = play_observed(game, initial, pilots, seed, options, &mut |f| {
        maneuvers.push(f.joint);
        states.push(*f.state);
        if let Some(out) = substeps.as_mut() {
            out.extend_from_slice(f.substeps);
        }
        if let Some(r) = reports.as_mut() {
            r.push(f.reports.map(|x| x.cloned()));
        }
        Ok(())
    })?;
    Ok(GameRecord {
        outcome,
        win_time,
        maneuvers,
        states,
        substeps,
        reports,
    })
}
