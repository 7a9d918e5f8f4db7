//! Random games (Lisý et al. 2013, Bošanský et al. 2016): a uniform tree where both
//! players choose among `b` actions at each of `d` simultaneous moves; each of the
//! `b^(2d)` leaves pays player 1 a utility drawn uniformly from `[0, 1)` (player 2
//! its negation). A leaf's utility is drawn from its own stream of the project's
//! generator, keyed by the seed and the leaf's index, so the game is the same
//! wherever it is built and costs no memory.

use crate::engine::game::{Player, SimultaneousGame};
use crate::engine::rng::Rng;
use crate::error::{Error, Range, Result};

use super::ExactGame;

/// A random game.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomGame {
    branching: u8,
    depth: u8,
    seed: u64,
}

/// A node: moves played and the index of the path among the nodes of that depth.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RandomState {
    /// Joint moves played.
    pub depth: u8,
    /// `sum_k (a1_k b + a2_k) (b^2)^(depth - 1 - k)`.
    pub index: u64,
}

impl RandomGame {
    /// Actions per player and node.
    pub const BRANCHING: Range = Range::integers(1, 64);
    /// Joint moves to a leaf.
    pub const DEPTH: Range = Range::integers(1, 30);
    /// Most leaves, so that a leaf's index fits the generator's stream number.
    pub const MAX_LEAVES: u64 = 1 << 60;

    /// The game of `branching` actions, `depth` moves and `seed`.
    pub fn new(branching: u64, depth: u64, seed: u64) -> Result<RandomGame> {
        let b = Self::BRANCHING.check_int("branching", branching)?;
        let d = Self::DEPTH.check_int("depth", depth)?;
        let leaves = (b * b).checked_pow(d as u32);
        if leaves.is_none_or(|l| l > Self::MAX_LEAVES) {
            return Err(Error::Inconsistent {
                field: "depth".into(),
                rule: format!(
                    "branching^(2 depth) must be at most 2^60 ({b}^{} is more)",
                    2 * d
                ),
            });
        }
        Ok(RandomGame {
            branching: b as u8,
            depth: d as u8,
            seed,
        })
    }

    /// Actions per player.
    pub fn branching(&self) -> u8 {
        self.branching
    }
    /// Moves to a leaf.
    pub fn depth(&self) -> u8 {
        self.depth
    }
    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
}

impl SimultaneousGame for RandomGame {
    type State = RandomState;

    fn num_actions(&self, _state: &RandomState, _player: Player) -> usize {
        usize::from(self.branching)
    }

    fn transition(&self, state: &RandomState, a1: usize, a2: usize) -> RandomState {
        if self.is_terminal(state) {
            return *state;
        }
        let b = u64::from(self.branching);
        let (a1, a2) = ((a1 as u64).min(b - 1), (a2 as u64).min(b - 1));
        RandomState {
            depth: state.depth + 1,
            index: state.index * b * b + a1 * b + a2,
        }
    }

    fn is_terminal(&self, state: &RandomState) -> bool {
        state.depth >= self.depth
    }

    fn rewards(&self, state: &RandomState) -> [f64; 2] {
        if !self.is_terminal(state) {
            return [0.0, 0.0];
        }
        let u = Rng::stream(self.seed, state.index).unit();
        [u, -u]
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        [(0.0, 1.0), (-1.0, 0.0)]
    }

    fn action_name(&self, _player: Player, action: usize) -> String {
        format!("action {action}")
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}

impl ExactGame for RandomGame {
    fn initial_state(&self) -> RandomState {
        RandomState { depth: 0, index: 0 }
    }
}
