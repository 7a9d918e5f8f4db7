//! WebAssembly bindings: thin wrappers over the core, nothing else.
//!
//! This is the only module that uses `wasm-bindgen`. Errors become JS `Error`s whose
//! message names the field and the rule; no input can panic.

use serde::Serialize;
use wasm_bindgen::prelude::*;

#[derive(Serialize)]
struct SolutionDto {
    value: f64,
    row: Vec<f64>,
    col: Vec<f64>,
}

/// Installs the panic hook (when the `console_error_panic_hook` feature is on) once,
/// when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Solves a zero-sum matrix game given as the row player's payoff rows
/// (`number[][]`, 1 to 9 rows of equal length 1 to 9, finite entries).
/// Returns `{ value, row, col }`: the game's value and both maxmin mixed strategies.
#[wasm_bindgen(js_name = solveMatrixGame)]
pub fn solve_matrix_game(matrix: JsValue) -> Result<JsValue, JsError> {
    let rows: Vec<Vec<f64>> = serde_wasm_bindgen::from_value(matrix)
        .map_err(|e| JsError::new(&format!("matrix: expected number[][]: {e}")))?;
    let sol = crate::solver::solve_rows(&rows).map_err(|e| JsError::new(&e.to_string()))?;
    let out = SolutionDto {
        value: sol.value,
        row: sol.row.as_slice().to_vec(),
        col: sol.col.as_slice().to_vec(),
    };
    out.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}
