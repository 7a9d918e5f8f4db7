//! Tactics: players that choose a maneuver from a game state.
//!
//! * `hold` never rolls (keeps its bank: a fixed turn or straight line);
//! * `random` picks uniformly;
//! * `greedy` maximises its own shaped reward one maneuver ahead with the other
//!   aircraft held where it is (not moved);
//! * `mg` is the paper's one-step matrix game: the 3 x 3 payoff matrix of its own shaped
//!   reward at the next state, solved exactly, and a maneuver sampled from the maxmin
//!   mixed strategy (reading notes, item 16);
//! * `mg2`, `mg3` are MG-k, the k-step recursive matrix game of Austin et al.: the
//!   value of a state `k` maneuvers deep is the shaped reward there, and each level
//!   above takes the value of the matrix game of its children. MG-1 is MG.
//!
//! All randomness comes from the [`Rng`] passed in; ties are broken at random.

use core::fmt;
use core::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::aircraft::Maneuver;
use crate::dogfight::{Dogfight, DogfightState};
use crate::error::{Error, Result};
use crate::game::Player;
use crate::rng::Rng;
use crate::solver::{Strategy, solve_3x3};

/// Deepest MG-k recursion accepted (9^k leaf evaluations per decision).
pub const MAX_MG_DEPTH: u8 = 3;

/// A tactic without search state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Tactic {
    /// Never rolls.
    Hold,
    /// Uniformly random maneuvers.
    Random,
    /// One step ahead against a static opponent.
    Greedy,
    /// The paper's one-step matrix game.
    Mg,
    /// The k-step recursive matrix game (k in 1..=3; k = 1 is MG).
    MgK(u8),
}

impl Tactic {
    /// Every name [`Tactic::from_str`] accepts, for help texts and errors.
    pub const NAMES: &'static [&'static str] = &["hold", "random", "greedy", "mg", "mg2", "mg3"];

    /// Chooses a maneuver for `me` in `state` (a terminal state gets `Hold`).
    pub fn decide(&self, game: &Dogfight, state: &DogfightState, me: Player, rng: &mut Rng) -> Maneuver {
        if state.status.is_terminal() {
            return Maneuver::Hold;
        }
        match *self {
            Tactic::Hold => Maneuver::Hold,
            Tactic::Random => Maneuver::ALL[rng.below(3) as usize],
            Tactic::Greedy => greedy(game, state, me, rng),
            Tactic::Mg => {
                let m = one_step_matrix(game, state, me);
                sample(&m, rng)
            }
            Tactic::MgK(k) => {
                let k = k.clamp(1, MAX_MG_DEPTH);
                let m = payoff_matrix(game, state, me, |c| mg_value(game, c, me, k - 1));
                sample(&m, rng)
            }
        }
    }

    /// The canonical name (`"mg2"` etc.).
    pub fn name(&self) -> String {
        match self {
            Tactic::Hold => "hold".into(),
            Tactic::Random => "random".into(),
            Tactic::Greedy => "greedy".into(),
            Tactic::Mg => "mg".into(),
            Tactic::MgK(k) => format!("mg{k}"),
        }
    }
}

impl fmt::Display for Tactic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for Tactic {
    type Err = Error;
    fn from_str(s: &str) -> Result<Tactic> {
        let t = s.trim().to_ascii_lowercase();
        let unknown = || {
            Error::parse(
                "tactic",
                s,
                format!("one of {}", Tactic::NAMES.join(", ")),
            )
        };
        match t.as_str() {
            "hold" => Ok(Tactic::Hold),
            "random" => Ok(Tactic::Random),
            "greedy" => Ok(Tactic::Greedy),
            "mg" => Ok(Tactic::Mg),
            _ => {
                let k = t
                    .strip_prefix("mg-")
                    .or_else(|| t.strip_prefix("mg"))
                    .ok_or_else(unknown)?;
                let k: u8 = k.parse().map_err(|_| unknown())?;
                if k == 0 || k > MAX_MG_DEPTH {
                    return Err(Error::range(
                        "tactic mg-k depth",
                        f64::from(k),
                        format!("k must be in [1, {MAX_MG_DEPTH}]"),
                    ));
                }
                Ok(Tactic::MgK(k))
            }
        }
    }
}

/// The 3 x 3 matrix `P[j][k] = value(T(s, own j, other k))` from `me`'s side: rows are
/// my maneuvers, columns the other aircraft's.
pub fn payoff_matrix(
    game: &Dogfight,
    state: &DogfightState,
    me: Player,
    mut value: impl FnMut(&DogfightState) -> f64,
) -> [[f64; 3]; 3] {
    let mut p = [[0.0; 3]; 3];
    for (j, &mine) in Maneuver::ALL.iter().enumerate() {
        for (k, &theirs) in Maneuver::ALL.iter().enumerate() {
            let joint = match me {
                Player::One => [mine, theirs],
                Player::Two => [theirs, mine],
            };
            p[j][k] = value(&game.step(state, joint));
        }
    }
    p
}

/// MG's one-step payoff matrix of `me`'s shaped reward `R^s` at the next state.
pub fn one_step_matrix(game: &Dogfight, state: &DogfightState, me: Player) -> [[f64; 3]; 3] {
    payoff_matrix(game, state, me, |next| game.shaped_reward(next, me))
}

/// MG-k's value of `state` for `me` with `depth` maneuvers of look-ahead left.
pub fn mg_value(game: &Dogfight, state: &DogfightState, me: Player, depth: u8) -> f64 {
    if depth == 0 || state.status.is_terminal() {
        return game.shaped_reward(state, me);
    }
    let m = payoff_matrix(game, state, me, |c| mg_value(game, c, me, depth - 1));
    match solve_3x3(&m) {
        Ok(sol) => sol.value,
        // Entries are finite shaped rewards, so the solver cannot refuse them; a safe
        // fallback keeps the search total anyway.
        Err(_) => m.iter().flatten().copied().fold(f64::INFINITY, f64::min),
    }
}

/// The maxmin mixed strategy of a 3 x 3 payoff matrix (uniform if it could not be solved).
pub fn maxmin_strategy(m: &[[f64; 3]; 3]) -> Strategy {
    solve_3x3(m).map(|s| s.row).unwrap_or_else(|_| Strategy::uniform(3))
}

fn sample(m: &[[f64; 3]; 3], rng: &mut Rng) -> Maneuver {
    let i = maxmin_strategy(m).sample_with(rng.unit());
    Maneuver::from_index(i).unwrap_or(Maneuver::Hold)
}

fn greedy(game: &Dogfight, state: &DogfightState, me: Player, rng: &mut Rng) -> Maneuver {
    let scores = Maneuver::ALL.map(|m| game.shaped_reward(&game.step_one_moving(state, me, m), me));
    Maneuver::ALL[rng.argmax_tie_random(&scores)]
}

/// A player in a game: a tactic, possibly with state kept between decisions
/// (a search tree that is reused, say).
pub trait Pilot {
    /// Chooses `me`'s maneuver in `state`.
    fn decide(&mut self, game: &Dogfight, state: &DogfightState, me: Player, rng: &mut Rng) -> Maneuver;
    /// Told the joint maneuver actually flown, after both have decided.
    fn observe(&mut self, _joint: [Maneuver; 2]) {}
    /// A name for reports.
    fn name(&self) -> String;
}

impl Pilot for Tactic {
    fn decide(&mut self, game: &Dogfight, state: &DogfightState, me: Player, rng: &mut Rng) -> Maneuver {
        Tactic::decide(self, game, state, me, rng)
    }
    fn name(&self) -> String {
        Tactic::name(self)
    }
}
