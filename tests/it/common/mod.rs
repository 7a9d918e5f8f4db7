//! What several test modules share: the seeded engagements compared between native and
//! wasm (`fixture`), the seeded generator of test and bench inputs (`splitmix`), and running the `dogfight` binary (native only: there is no binary
//! to run under wasm).

pub mod fixture;
pub mod splitmix;

#[cfg(not(target_arch = "wasm32"))]
use std::process::Command;

#[cfg(not(target_arch = "wasm32"))]
use serde_json::Value;

/// `dogfight ARGS`: the exit code, stdout and stderr (invalid UTF-8 replaced, so that a
/// test can show what was printed whatever it was).
#[cfg(not(target_arch = "wasm32"))]
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_dogfight"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `dogfight ARGS` that must succeed and print JSON: the JSON.
#[cfg(not(target_arch = "wasm32"))]
pub fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?} printed non-JSON {out:?}: {e}"))
}
