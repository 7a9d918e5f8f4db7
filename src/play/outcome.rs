//! How a game ends and what its randomness is drawn from: the outcome, the game-length
//! limits and the random streams of a game seed. Apart from the runner and the
//! engagement state machine, which both use them, so neither imports the other's.

use serde::{Deserialize, Serialize};

use crate::engine::game::Player;

/// The paper's game length `K_game`, maneuvers.
pub const K_GAME_PAPER: u32 = 70;

/// Largest `K_game` accepted.
pub const MAX_K_GAME: u32 = 100_000;

/// Random stream of a game seed used by each source of randomness: every stream id
/// in one place.
pub mod streams {
    use crate::engine::game::Player;

    /// The initial conditions.
    pub const INITIAL: u64 = 0;
    /// Player 1's tactic.
    pub const PLAYER1: u64 = 1;
    /// Player 2's tactic.
    pub const PLAYER2: u64 = 2;
    /// The final-move draw of a search whose statistics were merged or reported (a
    /// page's root-parallel decision), apart from the search's own stream.
    pub const FINAL_MOVE: u64 = 99;

    /// The stream of `player`'s tactic.
    pub fn player(p: Player) -> u64 {
        match p {
            Player::One => PLAYER1,
            Player::Two => PLAYER2,
        }
    }
}

/// How a game ended. Encoded everywhere (JSON, JS, CSV) as its [`Outcome::code`]:
/// `"win1"`, `"win2"` or `"draw"`, the words `Engagement.step` and `outcome()` use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Outcome {
    /// That aircraft reached its win set first.
    Win(Player),
    /// Nobody won within `K_game` maneuvers.
    Draw,
}

impl Serialize for Outcome {
    fn serialize<S: serde::Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.code())
    }
}

impl<'de> Deserialize<'de> for Outcome {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> core::result::Result<Outcome, D::Error> {
        /// The code, or the `{"win": "1"}` of shard files written before version 2.
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Form {
            Code(String),
            Legacy { win: Player },
        }
        match Form::deserialize(d)? {
            Form::Legacy { win } => Ok(Outcome::Win(win)),
            Form::Code(c) => match c.as_str() {
                "win1" => Ok(Outcome::Win(Player::One)),
                "win2" => Ok(Outcome::Win(Player::Two)),
                "draw" => Ok(Outcome::Draw),
                _ => Err(serde::de::Error::custom(format!(
                    "unknown outcome {c:?}, expected win1, win2 or draw"
                ))),
            },
        }
    }
}

impl Outcome {
    /// `"win1"`, `"win2"` or `"draw"`.
    pub fn code(&self) -> &'static str {
        match self {
            Outcome::Win(Player::One) => "win1",
            Outcome::Win(Player::Two) => "win2",
            Outcome::Draw => "draw",
        }
    }
}
