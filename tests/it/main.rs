//! The crate's integration tests, one module a file, in one test binary: one link
//! instead of one per file (the link of each binary against the crate and its
//! dependencies was most of a warm test build), and one test harness spreading every
//! test over the cores. `cargo test --test it MODULE::` runs one file's tests.
//!
//! Native modules are compiled for every target but wasm32; `wasm_node` only for wasm32
//! (`wasm-pack test --node` builds this same binary for wasm32).

mod common;

mod actions;
mod api;
mod bounds;
mod cli;
mod cli_fuzz;
mod cli_unix;
mod describe;
mod determinism;
mod dynamics;
mod evaluation;
mod fast_path;
mod finite;
mod game_cli;
mod games;
mod geometry_rules;
mod layers;
mod page;
mod payoffs;
mod plot;
mod search;
mod solver;
mod study;
mod tactics;
mod tree;
mod validation;
mod wasm_node;
