//! A generic two-player simultaneous-move game (Section 2's tuple
//! `{N, S = D u Z, A, R_1, R_2, s_0}`), searched by the SMCTS engine.
//!
//! Actions are indices `0..num_actions(state, player)` (at most [`MAX_ACTIONS`]), so
//! that a search can keep per-player marginal statistics in small fixed arrays; a game
//! maps indices to its own action type for display. Two games implement it: the
//! dogfight ([`crate::model::dogfight::Dogfight`]) and a one-shot zero-sum matrix game
//! ([`MatrixGame`]).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Most actions a player can have in one state: what a search's node tables and its
/// selection's stack arrays hold (Oshi-Zumo(50, 3, 1) bids up to 50 coins; a joint
/// action `a1 * n2 + a2` below 64 * 64 fits a node's `u16`). The exact matrix solver
/// takes fewer ([`crate::engine::solver::MAX_ACTIONS`], 9): what solves stage matrices with it
/// (the matrix playout, the Nash final move) refuses a game whose root has more.
pub const MAX_ACTIONS: usize = 64;

/// A player: aircraft 1 (blue) or aircraft 2 (red), as in the paper. (No TS type: JS
/// names players by the numbers 1 and 2.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Player {
    /// Player (aircraft) 1.
    #[serde(rename = "1")]
    One,
    /// Player (aircraft) 2.
    #[serde(rename = "2")]
    Two,
}

impl Player {
    /// Both players in order.
    pub const BOTH: [Player; 2] = [Player::One, Player::Two];

    /// 0 for player 1, 1 for player 2 (array index).
    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The other player.
    #[inline]
    pub fn other(self) -> Player {
        match self {
            Player::One => Player::Two,
            Player::Two => Player::One,
        }
    }

    /// The player numbered 1 or 2 (the paper's numbering); anything else is an error.
    pub fn from_number(n: i64) -> Result<Player> {
        match n {
            1 => Ok(Player::One),
            2 => Ok(Player::Two),
            _ => Err(Error::range("player", n as f64, "must be 1 or 2")),
        }
    }

    /// 1 or 2.
    pub fn number(self) -> u8 {
        self as u8 + 1
    }
}

/// A two-player simultaneous-move game with per-player rewards.
pub trait SimultaneousGame {
    /// A game state; cheap to clone.
    type State: Clone;

    /// Number of actions of `player` in `state` (1 to [`MAX_ACTIONS`]; ignored when
    /// terminal). A search refuses a root outside that range; below the root a count
    /// outside it is clamped into it.
    fn num_actions(&self, state: &Self::State, player: Player) -> usize;

    /// The successor state after the joint action `(a1, a2)` (the paper's `T`).
    fn transition(&self, state: &Self::State, a1: usize, a2: usize) -> Self::State;

    /// Is `state` in the terminal set `Z`?
    fn is_terminal(&self, state: &Self::State) -> bool;

    /// Game-theoretic (terminal) reward `R_i` of each player in `state`.
    fn rewards(&self, state: &Self::State) -> [f64; 2];

    /// Per-state reward that a fixed-horizon playout accumulates. For the dogfight the
    /// shaped reward `R^s_i`; by default the terminal reward.
    fn state_rewards(&self, state: &Self::State) -> [f64; 2] {
        self.rewards(state)
    }

    /// Lower and upper bounds of [`Self::state_rewards`] for each player, used to
    /// normalise playout values onto [0, 1].
    fn reward_bounds(&self) -> [(f64, f64); 2];

    /// A short name of an action, for reports (`"left"`, `"row 2"`).
    fn action_name(&self, player: Player, action: usize) -> String;

    /// True when the two players' [`Self::state_rewards`] always sum to the same
    /// constant (zero-sum or constant-sum): then one solve of the one-step matrix gives
    /// both players' maxmin strategies in a matrix playout.
    fn is_constant_sum(&self) -> bool {
        false
    }

    /// All successors `T(s, a_1, a_2)` in row-major order (`a_1 * n_2 + a_2`), appended
    /// to `out`. Games with shared work between successors override it.
    fn successors_into(&self, state: &Self::State, out: &mut Vec<Self::State>) {
        let n1 = self.num_actions(state, Player::One);
        let n2 = self.num_actions(state, Player::Two);
        for a1 in 0..n1 {
            for a2 in 0..n2 {
                out.push(self.transition(state, a1, a2));
            }
        }
    }

    /// The state after `mover` plays `action` while the other player is held still,
    /// for games where that means something (the dogfight's greedy look-ahead). `None`
    /// (the default) makes the greedy playout average over the other's actions instead.
    fn unilateral(
        &self,
        _state: &Self::State,
        _mover: Player,
        _action: usize,
    ) -> Option<Self::State> {
        None
    }
}

/// A one-shot zero-sum matrix game: both players choose once, then the row player
/// (player 1) receives `A[i][j]` and the column player `-A[i][j]`.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixGame {
    rows: usize,
    cols: usize,
    payoff: Vec<f64>,
    bounds: (f64, f64),
}

/// The state of a [`MatrixGame`]: before the move, or the joint action played.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MatrixState {
    /// `(row, col)` once played.
    pub played: Option<(u8, u8)>,
}

impl MatrixGame {
    /// A game from the row player's payoff rows (1 to 9 rows of equal length 1 to 9,
    /// finite entries).
    pub fn new(rows: &[Vec<f64>]) -> Result<MatrixGame> {
        // The solver's validation (empty, ragged, too large, non-finite) gives the same
        // messages everywhere.
        crate::engine::solver::solve_rows(rows)?;
        let r = rows.len();
        let c = rows[0].len();
        let mut payoff = Vec::with_capacity(r * c);
        for row in rows {
            payoff.extend_from_slice(row);
        }
        let lo = payoff.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = payoff.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Ok(MatrixGame {
            rows: r,
            cols: c,
            payoff,
            bounds: (lo, hi),
        })
    }

    /// Number of rows (player 1's actions).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns (player 2's actions).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Row-major payoffs of the row player.
    pub fn payoff(&self) -> &[f64] {
        &self.payoff
    }

    /// The row player's payoff for `(i, j)`.
    pub fn entry(&self, i: usize, j: usize) -> f64 {
        self.payoff[i * self.cols + j]
    }
}

impl SimultaneousGame for MatrixGame {
    type State = MatrixState;

    fn num_actions(&self, _state: &MatrixState, player: Player) -> usize {
        match player {
            Player::One => self.rows,
            Player::Two => self.cols,
        }
    }

    fn transition(&self, state: &MatrixState, a1: usize, a2: usize) -> MatrixState {
        if state.played.is_some() {
            return *state;
        }
        MatrixState {
            played: Some((a1.min(self.rows - 1) as u8, a2.min(self.cols - 1) as u8)),
        }
    }

    fn is_terminal(&self, state: &MatrixState) -> bool {
        state.played.is_some()
    }

    fn rewards(&self, state: &MatrixState) -> [f64; 2] {
        match state.played {
            None => [0.0, 0.0],
            Some((i, j)) => {
                let a = self.entry(i as usize, j as usize);
                [a, -a]
            }
        }
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let (lo, hi) = self.bounds;
        [(lo, hi), (-hi, -lo)]
    }

    fn action_name(&self, player: Player, action: usize) -> String {
        match player {
            Player::One => format!("row {action}"),
            Player::Two => format!("col {action}"),
        }
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}

/// A multi-stage zero-sum game: the same matrix game played `stages` times in a row,
/// each player seeing the previous joint actions; player 1 receives the sum of the
/// stage payoffs (player 2 its negation) when the last stage is played. The reward is
/// terminal only, so search it with a playout discount of 1 and a horizon longer than
/// the game (then every playout's value is exactly the final payoff).
#[derive(Clone, Debug, PartialEq)]
pub struct StagedMatrixGame {
    stage: MatrixGame,
    stages: u8,
}

/// The state of a [`StagedMatrixGame`]: stages played and the payoff so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StagedState {
    /// Stages played.
    pub played: u8,
    /// Player 1's payoff accumulated so far.
    pub total: f64,
}

/// Most stages of a [`StagedMatrixGame`].
pub const MAX_STAGES: u8 = 32;

impl StagedMatrixGame {
    /// `stages` repetitions (1 to [`MAX_STAGES`]) of the game with these payoff rows.
    pub fn new(rows: &[Vec<f64>], stages: u8) -> Result<StagedMatrixGame> {
        if stages == 0 || stages > MAX_STAGES {
            return Err(Error::range(
                "stages",
                f64::from(stages),
                format!("must be an integer in [1, {MAX_STAGES}]"),
            ));
        }
        let stage = MatrixGame::new(rows)?;
        let (lo, hi) = stage.bounds;
        let t = f64::from(stages);
        // The running total reaches `stages` times an entry, and its bounds' span too.
        if !(hi * t - lo * t).is_finite() {
            return Err(Error::Inconsistent {
                field: "stages".into(),
                rule: format!(
                    "{stages} stages of payoffs in [{lo:e}, {hi:e}] sum beyond the largest number"
                ),
            });
        }
        Ok(StagedMatrixGame { stage, stages })
    }

    /// The stage game.
    pub fn stage(&self) -> &MatrixGame {
        &self.stage
    }
}

impl SimultaneousGame for StagedMatrixGame {
    type State = StagedState;

    fn num_actions(&self, _state: &StagedState, player: Player) -> usize {
        self.stage.num_actions(&MatrixState::default(), player)
    }

    fn transition(&self, state: &StagedState, a1: usize, a2: usize) -> StagedState {
        if state.played >= self.stages {
            return *state;
        }
        let (i, j) = (a1.min(self.stage.rows - 1), a2.min(self.stage.cols - 1));
        StagedState {
            played: state.played + 1,
            total: state.total + self.stage.entry(i, j),
        }
    }

    fn is_terminal(&self, state: &StagedState) -> bool {
        state.played >= self.stages
    }

    fn rewards(&self, state: &StagedState) -> [f64; 2] {
        if self.is_terminal(state) {
            [state.total, -state.total]
        } else {
            [0.0, 0.0]
        }
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let (lo, hi) = self.stage.bounds;
        let t = f64::from(self.stages);
        // Non-terminal states pay 0, which may lie outside the stage bounds' multiple.
        let (lo, hi) = ((lo * t).min(0.0), (hi * t).max(0.0));
        [(lo, hi), (-hi, -lo)]
    }

    fn action_name(&self, player: Player, action: usize) -> String {
        self.stage.action_name(player, action)
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}
