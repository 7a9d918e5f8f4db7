//! One-shot matrix games as benchmark games: biased rock-paper-scissors (Lisý et al.
//! 2013's Figure 1 game, Nash (1/16, 10/16, 5/16)) and any matrix given by rows.

use crate::engine::game::{MatrixGame, MatrixState};

use super::ExactGame;

/// The row player's payoffs of biased rock-paper-scissors, scaled by 1/100 as in the
/// papers' plots (OpenSpiel's `matrix_brps` keeps the unscaled integers).
pub const BIASED_RPS: [[f64; 3]; 3] = [[0.0, -0.25, 0.5], [0.25, 0.0, -0.05], [-0.5, 0.05, 0.0]];

/// Biased rock-paper-scissors as a [`MatrixGame`].
pub fn biased_rps() -> MatrixGame {
    MatrixGame::new(&BIASED_RPS.map(|r| r.to_vec())).expect("biased RPS is a valid 3 x 3 game")
}

impl ExactGame for MatrixGame {
    fn initial_state(&self) -> MatrixState {
        MatrixState::default()
    }
}
