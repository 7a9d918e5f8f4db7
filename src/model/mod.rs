//! The paper's engagement model: the aircraft (Algorithm 2, Table 1), their relative
//! geometry, the win sets and rewards, the tabulated fast path of the dynamics, and the
//! dogfight as a simultaneous-move game.

pub mod aircraft;
pub mod dogfight;
pub mod geometry;
pub mod rules;
pub(crate) mod tables;
