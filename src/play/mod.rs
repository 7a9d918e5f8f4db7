//! Playing: the tactics (pilots), the game runner (Algorithm 3) and Monte Carlo
//! studies.

pub mod engagement;
pub mod explain;
pub mod runner;
pub mod study;
pub mod tactics;
