//! The boundary to JavaScript and JSON: decoding configurations into the core's types
//! (pure, fuzzed natively) and the WebAssembly bindings (the one place of
//! wasm-bindgen).

pub mod decode;
pub mod describe;
pub mod page;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
