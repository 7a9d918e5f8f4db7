//! # smcts-dogfight
//!
//! Simultaneous-move Monte Carlo Tree Search (SMCTS) for the two-aircraft 2D dogfight of
//! Srivastava & Surana, "Monte Carlo Tree Search Based Tactical Maneuvering", with the
//! paper's one-step matrix-game (MG) player, natively and in WebAssembly.
//!
//! The crate is the *pure core*, in layers, each naming only the ones above it in this
//! table (`model` and `games` side by side; `tests/it/layers.rs` checks it):
//!
//! | folder | what | modules |
//! |---|---|---|
//! | [`engine`] | the generic engine, blind to the dogfight (with [`error`] and [`input`] at its level) | [`game`] (the simultaneous-move trait), [`solver`], [`lp`], [`rng`], [`search`] (SMCTS), [`engine::stats`] |
//! | [`model`] | the paper's engagement model | [`aircraft`] (Algorithm 2), [`geometry`], [`rules`] (win sets, rewards), `tables` (the fast path, internal), [`dogfight`] (the game) |
//! | [`games`] | the benchmark games, solved exactly and searched | [`games::spec`], [`games::exact`], [`games::searched`] (with the convergence driver), [`games::matrix_search`], [`games::session`], [`games::tasks`] (what the CLI and the browser do with a spec) |
//! | [`play`] | playing games | [`tactics`], [`engagement`] (one game's state machine), [`runner`] (Algorithm 3), [`study`], [`play::game_search`] (search tactics on the games) |
//! | `plot` | the figures (native, `plot` feature) | one file per figure |
//! | [`boundary`] | JSON and JavaScript | [`api`] (decoding), `describe`, `wasm` (the bindings, wasm32 only) |
//!
//! Every module keeps its path at the crate root (`smcts_dogfight::aircraft`) for users;
//! inside the crate, paths name the folder (`crate::play::tactics::Tactic`). The core
//! reads no clock and no OS entropy: seeds are passed in, and all transcendental math
//! goes through `libm`, so a seeded engagement gives the same bits on x86_64 and
//! wasm32.
//!
//! ```
//! use smcts_dogfight::{Dogfight, AircraftState, Maneuver, Player, Tactic, runner, solver};
//!
//! // The paper's engagement: two identical aircraft (Table 1).
//! let game = Dogfight::paper();
//! let p = *game.params(Player::One);
//! let blue = AircraftState::new(0.0, 0.0, 0.0, 0.0, &p); // at the origin, heading north
//! let red = AircraftState::new(3.5, 0.0, 0.0, 0.0, &p); // 3.5 m ahead, same heading
//! let start = game.initial_state(blue, red).unwrap();
//! assert!(!start.status.is_terminal()); // 3.5 m is outside the 3 m win range
//!
//! // Red is on blue's nose, flying away: bearing and angle-off are both 0.
//! let rel = game.relative(&start, Player::One);
//! assert!(rel.bearing.abs() < 1e-12 && rel.angle_off.abs() < 1e-12);
//!
//! // One maneuver (1 s, 20 substeps): both hold, so nothing changes but the position.
//! let next = game.step(&start, [Maneuver::Hold, Maneuver::Hold]);
//! assert!((next.time - 1.0).abs() < 1e-12);
//! assert!((game.relative(&next, Player::One).range - 3.5).abs() < 1e-12);
//!
//! // Rock-paper-scissors has value 0 and the uniform strategy.
//! let rps = solver::solve_rows(&[vec![0.0, -1.0, 1.0], vec![1.0, 0.0, -1.0], vec![-1.0, 1.0, 0.0]]).unwrap();
//! assert!(rps.value.abs() < 1e-12);
//!
//! // A whole game (Algorithm 3): MG against MG, 70 maneuvers at most.
//! let mut mg1 = Tactic::Mg;
//! let mut mg2 = Tactic::Mg;
//! let record = runner::play(&game, start, [&mut mg1, &mut mg2], 42, Default::default()).unwrap();
//! assert!(record.maneuvers.len() <= 70);
//!
//! // SMCTS-M (the paper's preset: M_tree = 9, UCB1 c = 0.2, matrix playouts), then a
//! // bigger search with regret matching, read through its report.
//! use smcts_dogfight::search::{NoClock, Search, SearchConfig};
//! let paper: Tactic = "smcts-m".parse().unwrap();
//! let _m = paper.decide(&game, &start, Player::One, &mut smcts_dogfight::Rng::new(1));
//! let Tactic::Smcts(config) = "smcts-m:policy=rm,iterations=2000".parse().unwrap() else { unreachable!() };
//! let mut search = Search::new(game.clone(), start, config, 7).unwrap();
//! search.complete(&NoClock).unwrap();
//! let report = search.report();
//! assert_eq!(report.iterations, 2000);
//! assert_eq!(report.players[0].actions, ["left", "hold", "right"]);
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod boundary;
pub mod engine;
pub mod error;
pub mod games;
pub mod input;
pub mod model;
pub mod play;
#[cfg(all(feature = "plot", not(target_arch = "wasm32")))]
pub mod plot;

// The public paths of every module, as before the grouping into folders.
pub use boundary::decode as api;
#[cfg(target_arch = "wasm32")]
pub use boundary::wasm;
pub use engine::{game, lp, rng, search, solver};
pub use model::{aircraft, dogfight, geometry, rules};
pub use play::{engagement, evaluation, explain, runner, study, tactics};

pub use aircraft::{AircraftParams, AircraftState, Maneuver};
pub use dogfight::{Dogfight, DogfightState};
pub use error::{Error, Result};
pub use game::{MatrixGame, Player, SimultaneousGame};
pub use rng::Rng;
pub use rules::{Rules, Shaping, Status, TerminalCheck, WinSet};
pub use runner::{GameRecord, Outcome};
pub use tactics::{Pilot, Tactic};

/// The README's Rust example, compiled and run as a doc test so it cannot rot.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
