//! wasm-bindgen tests of the core under Node (`wasm-pack test --node`): the same
//! seeded engagements as natively, bit for bit, and the bindings' basics.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(target_arch = "wasm32")]

mod common {
    pub mod fixture;
}

use wasm_bindgen_test::*;

const FIXTURE: &str = include_str!("fixtures/engagements.json");

#[wasm_bindgen_test]
fn wasm_engagements_match_the_native_fixture_bit_for_bit() {
    let saved: serde_json::Value = serde_json::from_str(FIXTURE).unwrap();
    let now = common::fixture::fingerprint();
    assert_eq!(
        saved["rng"], now["rng"],
        "PRNG draws differ between native and wasm"
    );
    let (a, b) = (
        saved["games"].as_array().unwrap(),
        now["games"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x, y, "engagement differs between native and wasm");
    }
}

#[wasm_bindgen_test]
fn solve_matrix_game_binding() {
    use wasm_bindgen::JsValue;
    let m = serde_wasm_bindgen::to_value(&vec![
        vec![0.0, -1.0, 1.0],
        vec![1.0, 0.0, -1.0],
        vec![-1.0, 1.0, 0.0],
    ])
    .unwrap();
    let out = smcts_dogfight::wasm::solve_matrix_game(m).unwrap();
    let value = js_sys_get(&out, "value");
    assert!(value.abs() < 1e-12);
    // Bad input is an error, not a panic, and the instance keeps working.
    assert!(smcts_dogfight::wasm::solve_matrix_game(JsValue::from_str("nope")).is_err());
    let nan = serde_wasm_bindgen::to_value(&vec![vec![f64::NAN]]).unwrap();
    assert!(smcts_dogfight::wasm::solve_matrix_game(nan).is_err());
    let ok = serde_wasm_bindgen::to_value(&vec![vec![2.0]]).unwrap();
    assert_eq!(
        js_sys_get(
            &smcts_dogfight::wasm::solve_matrix_game(ok).unwrap(),
            "value"
        ),
        2.0
    );
}

fn js_sys_get(obj: &wasm_bindgen::JsValue, key: &str) -> f64 {
    #[derive(serde::Deserialize)]
    struct V {
        value: f64,
    }
    assert_eq!(key, "value");
    serde_wasm_bindgen::from_value::<V>(obj.clone())
        .unwrap()
        .value
}
