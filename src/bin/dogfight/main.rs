//! `dogfight`: the native command-line interface (fly, solve, play, demo).
//!
//! Native only: on wasm32 this binary is an empty stub so that `cargo test --target
//! wasm32-unknown-unknown` can build every target without pulling the CLI into wasm.

#[cfg(not(target_arch = "wasm32"))]
mod bench;
#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod plot;
#[cfg(not(target_arch = "wasm32"))]
mod results;
#[cfg(not(target_arch = "wasm32"))]
mod study;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {}
