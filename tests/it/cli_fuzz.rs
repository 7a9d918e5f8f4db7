//! No input reachable from the CLI panics: random argument lists built from valid and
//! hostile pieces (NaN, infinities, huge and tiny numbers, ragged and empty matrices,
//! unknown names) always end with exit code 0 or 2, never a panic.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

const VALUES: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2.5",
    "1e308",
    "-1e308",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e-320",
    "abc",
    "",
    ",",
    "0,0,0,0",
    "1,2,3,4",
    "-3,2.5,-90,0",
    "nan,0,0,0",
    "1e9,0,0,0",
    "0,0,0,89",
    "0,0,1e300,0",
    "[[1]]",
    "[[1,2],[3]]",
    "[[nan]]",
    "[]",
    "[[]]",
    "[[1e308,-1e308],[-1e308,1e308]]",
    "[[0,-1,1],[1,0,-1],[-1,1,0]]",
    "LLHRR",
    "X",
    "lhs",
    "hold",
    "mg",
    "random",
    "greedy",
    "mg2",
    "smcts:iterations=5",
    "smcts-m:nodes=3",
    "smcts-g:iterations=3,policy=exp3",
    "mg9",
    "smcts:c=-1",
    "smcts:time-ms=nan",
    "decision",
    "substep",
    "99999999999999999999",
    "-5",
    "3",
    "7",
];

const FLAGS: &[(&str, &[&str])] = &[
    (
        "fly",
        &[
            "--init",
            "--maneuvers",
            "--speed",
            "--roll-rate",
            "--bank-max",
            "--dt",
            "--substeps",
        ],
    ),
    ("solve", &[]),
    (
        "play",
        &[
            "--p1",
            "--p2",
            "--init1",
            "--init2",
            "--seed",
            "--check",
            "--p1-roll-rate",
            "--p2-speed",
            "--p1-bank-max",
            "--policy",
            "--final",
            "--nodes",
            "--c",
            "--explore",
            "--horizon",
        ],
    ),
    (
        "matrix-search",
        &["--policy", "--final", "--explore", "--seed"],
    ),
];

use crate::common::splitmix::SplitMix64;

#[test]
fn random_arguments_never_panic() {
    let mut rng = SplitMix64(20261213);
    let mut codes = [0u32; 2];
    for _ in 0..300 {
        let (cmd, flags) = FLAGS[(rng.next_u64() % FLAGS.len() as u64) as usize];
        let mut args: Vec<String> = vec![cmd.to_string()];
        if cmd == "solve" || cmd == "matrix-search" {
            args.push(rng.pick(VALUES).to_string());
        }
        if cmd == "matrix-search" {
            // Keep the searches short.
            args.extend(["--iterations".into(), "500".into()]);
        }
        if cmd == "play" {
            args.extend(["--k-game".into(), "6".into()]);
        }
        for _ in 0..(rng.next_u64() % 5) {
            if !flags.is_empty() {
                args.push(rng.pick(flags).to_string());
                args.push(rng.pick(VALUES).to_string());
            }
        }
        if rng.next_u64().is_multiple_of(2) {
            args.push("--json".into());
        }
        let out = Command::new(env!("CARGO_BIN_EXE_dogfight"))
            .args(&args)
            .output()
            .unwrap();
        let code = out.status.code().unwrap_or(-1);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
        assert!(code == 0 || code == 2, "{args:?} exited {code}: {err}");
        codes[usize::from(code == 2)] += 1;
        if code == 0 && args.iter().any(|a| a == "--json") {
            let text = String::from_utf8_lossy(&out.stdout);
            serde_json::from_str::<serde_json::Value>(&text)
                .unwrap_or_else(|e| panic!("{args:?} printed invalid JSON {text:?}: {e}"));
        }
    }
    // Both kinds of outcome were exercised.
    assert!(codes[0] >= 10 && codes[1] >= 100, "{codes:?}");
}
