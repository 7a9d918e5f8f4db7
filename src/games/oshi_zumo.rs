//! Oshi-Zumo (Buro's "pushing sumo"; Bošanský et al. 2016, Section 6; OpenSpiel's
//! `oshi_zumo`): two players with `N` coins each push a wrestler on a line of
//! `2K + 1` cells. Each round both bid at once at least the minimum bid `M` (a player
//! with fewer coins than `M` bids all it has); the higher bid pushes the wrestler one
//! cell towards the other player, both bids are spent, equal bids leave it in place.
//! The game ends when the wrestler is pushed off the line, when both players have no
//! coins, or after the horizon's rounds. As in OpenSpiel with `alesia = false`, the
//! wrestler on the opponent's half wins otherwise.

use crate::engine::game::{Player, SimultaneousGame};
use crate::error::{Range, Result};

use super::ExactGame;

/// How a finished game pays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OshiZumoUtility {
    /// +1 / 0 / -1: the wrestler off or on the other's half wins, the centre ties.
    WinTieLose,
    /// The signed number of cells from the centre to the wrestler (`K + 1` off the
    /// line), positive on player 2's side.
    Point,
}

/// Oshi-Zumo with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct OshiZumo {
    coins: u8,
    size: u8,
    min_bid: u8,
    horizon: u16,
    utility: OshiZumoUtility,
}

/// A position: coins left, the wrestler's cell and the rounds that can still be
/// played.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct OshiZumoState {
    /// Coins left of player 1 and player 2.
    pub coins: [u8; 2],
    /// The wrestler's cell: 0 and `2K + 2` are off the line, `K + 1` the centre.
    pub position: u8,
    /// Rounds left before the horizon, capped at the most rounds the coins allow
    /// (with a minimum bid of at least 1 every round spends a coin), so that states
    /// that differ only in an unreachable horizon are one transposition.
    pub rounds_left: u16,
}

impl OshiZumo {
    /// Coins per player: up to 63, so that a player has at most 64 bids.
    pub const COINS: Range = Range::integers(1, 63);
    /// `K`: the line has `2K + 1` cells.
    pub const SIZE: Range = Range::integers(1, 20);
    /// Most rounds (OpenSpiel's default horizon is 1000).
    pub const HORIZON: Range = Range::integers(1, 1000);
    /// OpenSpiel's default coins.
    pub const DEFAULT_COINS: u8 = 50;
    /// OpenSpiel's default size.
    pub const DEFAULT_SIZE: u8 = 3;
    /// OpenSpiel's default minimum bid.
    pub const DEFAULT_MIN_BID: u8 = 0;
    /// OpenSpiel's default horizon.
    pub const DEFAULT_HORIZON: u16 = 1000;

    /// The game with `coins` each, `2 size + 1` cells, minimum bid `min_bid` (at most
    /// `coins`), `horizon` rounds at most, paying `utility`.
    pub fn new(
        coins: u64,
        size: u64,
        min_bid: u64,
        horizon: u64,
        utility: OshiZumoUtility,
    ) -> Result<OshiZumo> {
        let coins = Self::COINS.check_int("coins", coins)?;
        let size = Self::SIZE.check_int("size", size)?;
        let min_bid = Range::integers(0, coins).check_int("min-bid", min_bid)?;
        let horizon = Self::HORIZON.check_int("horizon", horizon)?;
        Ok(OshiZumo {
            coins: coins as u8,
            size: size as u8,
            min_bid: min_bid as u8,
            horizon: horizon as u16,
            utility,
        })
    }

    /// Coins per player.
    pub fn coins(&self) -> u8 {
        self.coins
    }
    /// `K`.
    pub fn size(&self) -> u8 {
        self.size
    }
    /// The minimum bid.
    pub fn min_bid(&self) -> u8 {
        self.min_bid
    }
    /// The horizon.
    pub fn horizon(&self) -> u16 {
        self.horizon
    }
    /// The utility.
    pub fn utility(&self) -> OshiZumoUtility {
        self.utility
    }

    fn centre(&self) -> u8 {
        self.size + 1
    }

    fn capped(&self, rounds: u16, coins: [u8; 2]) -> u16 {
        if self.min_bid >= 1 {
            rounds.min(u16::from(coins[0]) + u16::from(coins[1]))
        } else {
            rounds
        }
    }

    /// The bid that action `action` of a player with `coins` coins stands for.
    pub fn bid(&self, coins: u8, action: usize) -> u8 {
        if coins < self.min_bid {
            coins
        } else {
            (usize::from(self.min_bid) + action).min(usize::from(coins)) as u8
        }
    }
}

impl SimultaneousGame for OshiZumo {
    type State = OshiZumoState;

    fn num_actions(&self, state: &OshiZumoState, player: Player) -> usize {
        let c = state.coins[player.index()];
        if c < self.min_bid {
            1
        } else {
            usize::from(c - self.min_bid) + 1
        }
    }

    fn transition(&self, state: &OshiZumoState, a1: usize, a2: usize) -> OshiZumoState {
        if self.is_terminal(state) {
            return *state;
        }
        let b = [self.bid(state.coins[0], a1), self.bid(state.coins[1], a2)];
        let position = match b[0].cmp(&b[1]) {
            core::cmp::Ordering::Greater => state.position + 1,
            core::cmp::Ordering::Less => state.position - 1,
            core::cmp::Ordering::Equal => state.position,
        };
        let coins = [state.coins[0] - b[0], state.coins[1] - b[1]];
        OshiZumoState {
            coins,
            position,
            rounds_left: self.capped(state.rounds_left - 1, coins),
        }
    }

    fn is_terminal(&self, state: &OshiZumoState) -> bool {
        state.position == 0
            || state.position == 2 * self.size + 2
            || state.rounds_left == 0
            || state.coins == [0, 0]
    }

    fn rewards(&self, state: &OshiZumoState) -> [f64; 2] {
        if !self.is_terminal(state) {
            return [0.0, 0.0];
        }
        let d = f64::from(state.position) - f64::from(self.centre());
        let u = match self.utility {
            OshiZumoUtility::WinTieLose => d.signum() * f64::from(u8::from(d != 0.0)),
            OshiZumoUtility::Point => d,
        };
        [u, -u]
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let m = match self.utility {
            OshiZumoUtility::WinTieLose => 1.0,
            OshiZumoUtility::Point => f64::from(self.centre()),
        };
        [(-m, m), (-m, m)]
    }

    fn action_name(&self, _player: Player, action: usize) -> String {
        format!("bid {}", usize::from(self.min_bid) + action)
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}

impl ExactGame for OshiZumo {
    fn initial_state(&self) -> OshiZumoState {
        let coins = [self.coins; 2];
        OshiZumoState {
            coins,
            position: self.centre(),
            rounds_left: self.capped(self.horizon, coins),
        }
    }

    fn state_action_name(&self, state: &OshiZumoState, player: Player, action: usize) -> String {
        format!("bid {}", self.bid(state.coins[player.index()], action))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_higher_bid_pushes_and_is_spent() {
        let g = OshiZumo::new(4, 2, 1, 1000, OshiZumoUtility::WinTieLose).unwrap();
        let s = g.initial_state();
        assert_eq!(g.num_actions(&s, Player::One), 4);
        let t = g.transition(&s, 2, 0); // bids 3 and 1
        assert_eq!((t.coins, t.position), ([1, 3], 4));
        assert!(!g.is_terminal(&t));
    }
}
