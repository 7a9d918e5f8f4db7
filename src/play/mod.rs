//! Playing: the tactics (pilots), the game runner (Algorithm 3), Monte Carlo studies
//! and search tactic strings on the benchmark games.

pub mod engagement;
pub mod evaluation;
pub mod explain;
pub mod game_search;
pub mod outcome;
pub mod runner;
pub mod study;
pub mod tactics;
