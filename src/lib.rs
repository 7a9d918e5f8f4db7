//! # smcts-dogfight
//!
//! Simultaneous-move Monte Carlo Tree Search (SMCTS) for the two-aircraft 2D dogfight of
//! Srivastava & Surana, "Monte Carlo Tree Search Based Tactical Maneuvering", with the
//! paper's one-step matrix-game (MG) player, natively and in WebAssembly.
//!
//! The crate root is the *pure core*: dynamics ([`aircraft`]), relative geometry
//! ([`geometry`]), win sets and rewards ([`rules`]), a generic simultaneous-move game
//! ([`game`]) with the engagement as one implementation ([`dogfight`]), an exact
//! matrix-game solver ([`solver`]), the SMCTS engine ([`search`]), tactics
//! ([`tactics`]) and the game runner ([`runner`]). It reads no clock and no OS entropy: seeds are passed in, and all
//! transcendental math goes through `libm`, so a seeded engagement gives the same bits
//! on x86_64 and wasm32.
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

pub mod aircraft;
pub mod api;
pub mod dogfight;
pub mod error;
pub mod game;
pub mod geometry;
pub mod rng;
pub mod rules;
pub mod runner;
pub mod search;
pub mod solver;
pub mod study;
pub mod tables;
pub mod tactics;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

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
