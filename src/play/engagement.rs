//! One engagement being played: the state machine behind [`crate::play::runner::play`], each
//! game of a study, and the WebAssembly `Engagement` that a page steps maneuver by
//! maneuver. It holds the state, the maneuver count, each player's random stream and
//! the outcome, so that the rules of a game (when it ends, which stream a player draws
//! from, that nothing is decided or searched once it has ended) are written once.

use crate::engine::game::Player;
use crate::engine::rng::Rng;
use crate::error::{Error, Range, Result};
use crate::model::aircraft::{AircraftState, Maneuver};
use crate::model::dogfight::{Dogfight, DogfightState};
use crate::model::rules::Status;
use crate::play::outcome::{MAX_K_GAME, Outcome, streams};
use crate::play::tactics::{MgReasoning, Pilot, Tactic};

/// Allowed game lengths `K_game`, maneuvers.
pub const K_GAME: Range = Range::integers(1, MAX_K_GAME as u64);

/// Checks a game length `K_game` (maneuvers): the one place of the rule.
pub fn check_k_game(field: &str, k_game: u32) -> Result<u32> {
    K_GAME.check_int(field, u64::from(k_game)).map(|_| k_game)
}

/// Where a match stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Standing {
    /// Neither has won and maneuvers are left.
    Ongoing,
    /// Over: a win, or a draw after `K_game` maneuvers.
    Over(Outcome),
}

impl Standing {
    /// `"ongoing"`, `"win1"`, `"win2"` or `"draw"`: the one encoding of an outcome.
    pub fn code(self) -> &'static str {
        match self {
            Standing::Ongoing => "ongoing",
            Standing::Over(o) => o.code(),
        }
    }
}

/// An engagement in play (the paper's Algorithm 3, one maneuver at a time).
#[derive(Clone, Debug)]
pub struct Match {
    game: Dogfight,
    initial: DogfightState,
    state: DogfightState,
    k_game: u32,
    maneuvers: u32,
    seed: u64,
    rngs: [Rng; 2],
}

impl Match {
    /// A match from `initial`, at most `k_game` maneuvers, each player drawing from its
    /// own stream of `seed`.
    pub fn new(game: Dogfight, initial: DogfightState, seed: u64, k_game: u32) -> Result<Match> {
        check_k_game("k_game", k_game)?;
        Ok(Match {
            game,
            initial,
            state: initial,
            k_game,
            maneuvers: 0,
            seed,
            rngs: Self::streams(seed),
        })
    }

    fn streams(seed: u64) -> [Rng; 2] {
        Player::BOTH.map(|p| Rng::stream(seed, streams::player(p)))
    }

    /// The game.
    pub fn game(&self) -> &Dogfight {
        &self.game
    }

    /// The current state.
    pub fn state(&self) -> &DogfightState {
        &self.state
    }

    /// The initial state.
    pub fn initial(&self) -> &DogfightState {
        &self.initial
    }

    /// Maneuvers flown so far.
    pub fn maneuvers(&self) -> u32 {
        self.maneuvers
    }

    /// The game length `K_game`.
    pub fn k_game(&self) -> u32 {
        self.k_game
    }

    /// The seed of the players' streams.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Where it stands: a win as soon as a win set holds, a draw once `K_game`
    /// maneuvers are flown without one.
    pub fn standing(&self) -> Standing {
        match self.state.status {
            Status::Won(p) => Standing::Over(Outcome::Win(p)),
            Status::Ongoing if self.maneuvers >= self.k_game => Standing::Over(Outcome::Draw),
            Status::Ongoing => Standing::Ongoing,
        }
    }

    /// True once the match is over.
    pub fn is_over(&self) -> bool {
        self.standing() != Standing::Ongoing
    }

    /// The time of the win, s, if someone has won.
    pub fn win_time(&self) -> Option<f64> {
        self.state.status.is_terminal().then_some(self.state.time)
    }

    /// `player`'s random stream (what its tactic draws from).
    pub fn rng(&mut self, player: Player) -> &mut Rng {
        &mut self.rngs[player.index()]
    }

    /// `player`'s decision by `pilot` in the current state, from its own stream. Once
    /// the match is over (a win, or the draw after `K_game` maneuvers) nothing is
    /// left to decide: the answer is [`Maneuver::Hold`] and the pilot is not asked (so
    /// it makes no report and draws nothing).
    pub fn decide(&mut self, player: Player, pilot: &mut dyn Pilot) -> Maneuver {
        let over = self.is_over();
        let rng = &mut self.rngs[player.index()];
        Self::decide_at(&self.game, &self.state, over, player, pilot, rng)
    }

    /// [`Match::decide`] from another stream than the player's own (a worker that sees
    /// only this position draws from a stream of its own seed).
    pub fn decide_from(&self, player: Player, pilot: &mut dyn Pilot, rng: &mut Rng) -> Maneuver {
        Self::decide_at(&self.game, &self.state, self.is_over(), player, pilot, rng)
    }

    fn decide_at(
        game: &Dogfight,
        state: &DogfightState,
        over: bool,
        player: Player,
        pilot: &mut dyn Pilot,
        rng: &mut Rng,
    ) -> Maneuver {
        if over {
            return Maneuver::Hold;
        }
        pilot.decide(game, state, player, rng)
    }

    /// What MG or MG-k reasons from for `player` now ([`Tactic::mg_reasoning`]):
    /// `None` for other tactics and once the match is over, whatever ended it.
    pub fn mg_reasoning(&self, tactic: &Tactic, player: Player) -> Option<MgReasoning> {
        if self.is_over() {
            return None;
        }
        tactic.mg_reasoning(&self.game, &self.state, player)
    }

    /// The state a search of the current position starts from; refused once the match
    /// is over, whatever ended it (a win, or the draw after `K_game` maneuvers: the
    /// state itself does not know the game length).
    pub fn search_root(&self) -> Result<&DogfightState> {
        match self.standing() {
            Standing::Ongoing => Ok(&self.state),
            Standing::Over(o) => Err(Error::Inconsistent {
                field: "engagement".into(),
                rule: format!("must be ongoing to be searched (it is over: {})", o.code()),
            }),
        }
    }

    /// Flies one joint maneuver (both chosen simultaneously), appending every substep
    /// to `record` if given. A match that is over does not move: returns false.
    pub fn step(
        &mut self,
        joint: [Maneuver; 2],
        record: Option<&mut Vec<[AircraftState; 2]>>,
    ) -> bool {
        if self.is_over() {
            return false;
        }
        self.state = match record {
            Some(out) => self.game.step_recording(&self.state, joint, out),
            None => self.game.step(&self.state, joint),
        };
        self.maneuvers += 1;
        true
    }

    /// Back to the initial state, the streams to their start.
    pub fn reset(&mut self) {
        self.state = self.initial;
        self.maneuvers = 0;
        self.rngs = Self::streams(self.seed);
    }
}
