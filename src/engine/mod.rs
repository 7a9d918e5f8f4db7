//! The generic engine: the simultaneous-move game trait, the exact matrix-game solver,
//! the one pseudo-random generator, the SMCTS search and the statistics of counted
//! outcomes. Nothing here knows the dogfight.

pub mod game;
pub mod grammar;
pub mod lp;
pub mod rng;
pub mod search;
pub mod solver;
pub mod stats;
