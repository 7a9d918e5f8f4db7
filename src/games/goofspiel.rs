//! Goofspiel (Ross 1971; Lisý et al. 2013; Bošanský et al. 2016; OpenSpiel's
//! `goofspiel`), the perfect-information simultaneous-move version (OpenSpiel's
//! `imp_info = false`): both players hold the cards 1..N, and N point cards are
//! revealed one at a time in a fixed order. Each turn both bid one of their cards at
//! once; the higher bid wins the point card's value, equal bids discard it; the bid
//! cards are spent and both bids are seen by both players. As in OpenSpiel, the last
//! turn, where each player has one card left, is played at once: the game tree has
//! N - 1 levels of decisions.

use crate::engine::game::{Player, SimultaneousGame};
use crate::error::{Error, Range, Result};

use super::{ExactGame, Position, Presentation, Trick};

/// How a finished game pays player 1 (player 2 the negation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GoofspielReturns {
    /// +1 / 0 / -1 by who has more points (OpenSpiel's `win_loss`).
    WinLoss,
    /// Player 1's points minus player 2's. (OpenSpiel's `point_difference` pays each
    /// player its points minus the mean, which for two players is half of this.)
    PointDifference,
}

/// Goofspiel with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Goofspiel {
    /// The point card (value 1..N) revealed at each turn.
    order: Vec<u8>,
    returns: GoofspielReturns,
}

/// A position: both hands, the turn and the score difference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GoofspielState {
    /// Bit `c` set while card `c + 1` is in the hand, per player.
    pub hands: [u16; 2],
    /// Turns played.
    pub turn: u8,
    /// Player 1's points minus player 2's.
    pub diff: i16,
}

impl Goofspiel {
    /// Cards per player (OpenSpiel's default is 13).
    pub const CARDS: Range = Range::integers(1, 16);

    /// The game of `cards` cards revealed in `order` (the point cards' values, a
    /// permutation of 1..=cards).
    pub fn new(order: Vec<u8>, returns: GoofspielReturns) -> Result<Goofspiel> {
        let n = Self::CARDS.check_int("cards", order.len() as u64)? as u8;
        let mut seen = 0u32;
        for &c in &order {
            if c == 0 || c > n || seen & (1 << (c - 1)) != 0 {
                return Err(Error::Inconsistent {
                    field: "order".into(),
                    rule: format!("must hold each point card 1 to {n} exactly once"),
                });
            }
            seen |= 1 << (c - 1);
        }
        Ok(Goofspiel { order, returns })
    }

    /// Point cards revealed from `cards` down to 1.
    pub fn descending(cards: u8) -> Vec<u8> {
        (1..=cards).rev().collect()
    }

    /// Point cards revealed from 1 up to `cards`.
    pub fn ascending(cards: u8) -> Vec<u8> {
        (1..=cards).collect()
    }

    /// Cards per player.
    pub fn cards(&self) -> u8 {
        self.order.len() as u8
    }

    /// The point cards in the order revealed.
    pub fn order(&self) -> &[u8] {
        &self.order
    }

    /// The returns.
    pub fn returns(&self) -> GoofspielReturns {
        self.returns
    }

    /// The card (1..N) that action `action` plays from `hand`: the hand's cards in
    /// increasing order.
    pub fn card(hand: u16, action: usize) -> u8 {
        let mut h = hand;
        for _ in 0..action.min(h.count_ones().saturating_sub(1) as usize) {
            h &= h - 1;
        }
        h.trailing_zeros() as u8 + 1
    }

    fn play(&self, state: &GoofspielState, c1: u8, c2: u8) -> GoofspielState {
        let point = i16::from(self.order[usize::from(state.turn)]);
        GoofspielState {
            hands: [
                state.hands[0] & !(1 << (c1 - 1)),
                state.hands[1] & !(1 << (c2 - 1)),
            ],
            turn: state.turn + 1,
            diff: state.diff + point * (i16::from(c1 > c2) - i16::from(c1 < c2)),
        }
    }
}

impl SimultaneousGame for Goofspiel {
    type State = GoofspielState;

    fn num_actions(&self, state: &GoofspielState, player: Player) -> usize {
        (state.hands[player.index()].count_ones() as usize).max(1)
    }

    fn transition(&self, state: &GoofspielState, a1: usize, a2: usize) -> GoofspielState {
        if self.is_terminal(state) {
            return *state;
        }
        let c = [
            Self::card(state.hands[0], a1),
            Self::card(state.hands[1], a2),
        ];
        let next = self.play(state, c[0], c[1]);
        if usize::from(next.turn) + 1 == self.order.len() {
            // The last cards are forced: played at once, as OpenSpiel does.
            let last = next.hands.map(|h| Self::card(h, 0));
            return self.play(&next, last[0], last[1]);
        }
        next
    }

    fn is_terminal(&self, state: &GoofspielState) -> bool {
        usize::from(state.turn) >= self.order.len()
    }

    fn rewards(&self, state: &GoofspielState) -> [f64; 2] {
        if !self.is_terminal(state) {
            return [0.0, 0.0];
        }
        let d = f64::from(state.diff);
        let u = match self.returns {
            GoofspielReturns::WinLoss => d.signum() * f64::from(u8::from(state.diff != 0)),
            GoofspielReturns::PointDifference => d,
        };
        [u, -u]
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let n = f64::from(self.cards());
        let m = match self.returns {
            GoofspielReturns::WinLoss => 1.0,
            GoofspielReturns::PointDifference => n * (n + 1.0) / 2.0,
        };
        [(-m, m), (-m, m)]
    }

    fn action_name(&self, _player: Player, action: usize) -> String {
        format!("card #{} of the hand", action + 1)
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}

impl ExactGame for Goofspiel {
    fn initial_state(&self) -> GoofspielState {
        let all = ((1u32 << self.order.len()) - 1) as u16;
        GoofspielState {
            hands: [all, all],
            turn: 0,
            diff: 0,
        }
    }

    fn state_action_name(&self, state: &GoofspielState, player: Player, action: usize) -> String {
        format!("card {}", Self::card(state.hands[player.index()], action))
    }

    fn presentation(&self) -> Option<&dyn Presentation<GoofspielState>> {
        Some(self)
    }
}

impl Presentation<GoofspielState> for Goofspiel {
    fn position(&self, state: &GoofspielState) -> Position {
        let turn = usize::from(state.turn).min(self.order.len());
        let hand = |h: u16| {
            (1..=self.cards())
                .filter(|c| h & (1 << (c - 1)) != 0)
                .collect()
        };
        Position::Goofspiel {
            point_card: self.order.get(turn).copied(),
            point_cards_later: self.order[(turn + 1).min(self.order.len())..].to_vec(),
            hands: state.hands.map(hand),
        }
    }

    fn tricks(&self, state: &GoofspielState, a1: usize, a2: usize) -> Vec<Trick> {
        if self.is_terminal(state) {
            return Vec::new();
        }
        let trick = |s: &GoofspielState, c1: u8, c2: u8| Trick {
            point_card: self.order[usize::from(s.turn)],
            cards: [c1, c2],
            winner: match c1.cmp(&c2) {
                std::cmp::Ordering::Greater => 1,
                std::cmp::Ordering::Less => 2,
                std::cmp::Ordering::Equal => 0,
            },
        };
        let (c1, c2) = (
            Self::card(state.hands[0], a1),
            Self::card(state.hands[1], a2),
        );
        let mut out = vec![trick(state, c1, c2)];
        let next = self.play(state, c1, c2);
        if usize::from(next.turn) + 1 == self.order.len() {
            let last = next.hands.map(|h| Self::card(h, 0));
            out.push(trick(&next, last[0], last[1]));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_higher_card_wins_the_point_card_and_ties_discard_it() {
        let g =
            Goofspiel::new(Goofspiel::descending(3), GoofspielReturns::PointDifference).unwrap();
        let s = g.initial_state();
        let t = g.transition(&s, 2, 0); // 3 against 1 for the 3
        assert_eq!((t.diff, t.turn), (3, 1));
        // 1 against 2 for the 2, then the forced 2 against 3 for the 1.
        let u = g.transition(&t, 0, 0);
        assert!(g.is_terminal(&u));
        assert_eq!(g.rewards(&u), [0.0, 0.0]);
        let tie = g.transition(&s, 1, 1);
        assert_eq!(tie.diff, 0);
        assert_eq!(Goofspiel::card(0b10110, 1), 3);
    }
}
