//! The CLI behaves as a Unix tool: a closed pipe or a full disk end quietly or with one
//! error line (never a panic), every error is one line naming what the user typed,
//! and `study` / `merge` / `results` check their inputs and outputs before long work.
#![cfg(all(not(target_arch = "wasm32"), target_os = "linux"))]

use std::io::Read;
use std::process::{Command, Stdio};

use crate::common::run;

const BIN: &str = env!("CARGO_BIN_EXE_dogfight");

/// Exit 2 with exactly one line on stderr that contains every one of `words`.
fn refused(args: &[&str], words: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {out} {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: {err:?} lacks {w:?}");
    }
    // No Rust debug text (`Os { code: .. }`, `kind: ..`, `Error(..)`).
    for debug in ["Os {", "kind:", "ImageError", "IoError("] {
        assert!(!err.contains(debug), "{args:?}: {err}");
    }
    err
}

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dogfight-unix-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    // Far more output than a pipe holds, read 50 bytes of it, then close the pipe.
    for args in [
        &[
            "play",
            "--p1",
            "hold",
            "--p2",
            "hold",
            "--k-game",
            "2000",
            "--json",
            "--substeps",
        ][..],
        &[
            "fly",
            "--init",
            "0,0,0,0",
            "--maneuvers",
            &"L".repeat(20_000),
        ][..],
        &["demo"][..],
    ] {
        let mut child = Command::new(BIN)
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut head = [0u8; 50];
        child
            .stdout
            .as_mut()
            .unwrap()
            .read_exact(&mut head)
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{err}");
        assert!(err.trim().is_empty(), "quiet: {err}");
        assert_eq!(out.status.code(), Some(0), "{err}");
    }
}

#[test]
fn a_full_disk_is_one_error_line() {
    for args in [
        &["demo"][..],
        &["play", "--json"][..],
        &["solve", "[[1]]"][..],
    ] {
        let out = Command::new(BIN)
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains("No space left on device"), "{err}");
    }
}

#[test]
fn argument_errors_are_one_line() {
    refused(&["play", "--bogus"], &["--bogus", "--help"]);
    refused(&["fly"], &["--init"]);
    refused(&["nonsense"], &["nonsense"]);
    refused(
        &["play", "--seed", "-1"],
        &["a seed must be an integer in [0, 9007199254740991]"],
    );
    refused(
        &["study", "--seed", "-1"],
        &["a seed must be an integer in [0, 9007199254740991]"],
    );
    refused(
        &["bench", "--seconds", "1e308"],
        &["seconds = 1e308", "(0, 600]"],
    );
    // --help and --version are answers, not errors.
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("Usage"));
}

#[test]
fn numbers_below_physical_minimums_are_refused() {
    refused(
        &[
            "fly",
            "--init",
            "0,0,0,0",
            "--maneuvers",
            "LR",
            "--speed",
            "5e-324",
        ],
        &["speed = 5e-324", "[0.001, 10000]"],
    );
    refused(
        &["play", "--p1-speed", "5e-324"],
        &["aircraft1.speed = 5e-324"],
    );
    refused(
        &[
            "fly",
            "--init",
            "0,0,0,0",
            "--maneuvers",
            "L",
            "--dt",
            "1e-300",
        ],
        &["dt = 1e-300"],
    );
}

#[test]
fn messages_keep_the_spelling_of_what_was_typed() {
    refused(&["play", "--p1", "smcts:time-ms=-5"], &["p1.time-ms = -5"]);
    refused(
        &["play", "--p1", "smcts", "--time-ms", "-5"],
        &["p1.time-ms = -5"],
    );
    refused(
        &["play", "--p1", "smcts:memory-mb=0"],
        &["p1.memory-mb = 0"],
    );
    refused(&["play", "--p1", "smcts-m:horizon=0"], &["p1.horizon = 0"]);
    let dir = temp("plot");
    let _ = &dir;
    refused(
        &[
            "plot-game",
            "--case",
            "II",
            "--out",
            "/proc/forbidden/a.png",
        ],
        &["/proc/forbidden"],
    );
    refused(
        &["plot-game", "--case", "II", "--out", "/sys/a.png"],
        &["/sys/a.png"],
    );
}

#[test]
fn search_options_need_a_search_tactic_in_study_as_in_play() {
    refused(
        &[
            "study",
            "--p1",
            "mg",
            "--p2",
            "mg",
            "--iterations",
            "5",
            "--games",
            "2",
        ],
        &["SMCTS tactics only"],
    );
    refused(
        &["study", "--case", "I", "--policy", "rm", "--games", "2"],
        &["SMCTS tactics only"],
    );
    refused(
        &["play", "--p1", "mg", "--p2", "greedy", "--memory-mb", "8"],
        &["SMCTS tactics only"],
    );
}

#[test]
fn study_outputs_work_with_and_without_shards() {
    let dir = temp("outputs");
    let f = |n: &str| dir.join(n).to_str().unwrap().to_string();
    // --out without --shard writes the whole study (and merges back).
    let (code, out, err) = run(&[
        "study",
        "--case",
        "II",
        "--games",
        "6",
        "--out",
        &f("all.json"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("written to"), "{out}");
    let (code, merged, err) = run(&["merge", &f("all.json"), "--json"]);
    assert_eq!(code, 0, "{err}");
    let (_, whole, _) = run(&["study", "--case", "II", "--games", "6", "--json"]);
    let m: serde_json::Value = serde_json::from_str(&merged).unwrap();
    let w: serde_json::Value = serde_json::from_str(&whole).unwrap();
    for k in ["wins1", "wins2", "draws", "decisions", "meanWinTime"] {
        assert_eq!(m[k], w[k], "{k}");
    }
    // A shard with --out prints its summary (JSON with --json) and writes CSV and plot.
    let (code, out, err) = run(&[
        "study",
        "--case",
        "II",
        "--games",
        "6",
        "--shard",
        "2/3",
        "--out",
        &f("p2.json"),
        "--csv",
        &f("p2.csv"),
        "--plot",
        &f("p2.svg"),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["games"], 2, "{v}");
    assert_eq!(v["out"]["range"], serde_json::json!([2, 4]));
    assert_eq!(
        std::fs::read_to_string(f("p2.csv"))
            .unwrap()
            .lines()
            .count(),
        3
    );
    assert!(
        std::fs::read_to_string(f("p2.svg"))
            .unwrap()
            .contains("<svg")
    );
    // A shard without --out prints the partial result: --json cannot share stdout.
    refused(
        &[
            "study", "--case", "II", "--games", "6", "--shard", "1/3", "--json",
        ],
        &["--out"],
    );
    // Outputs are checked before the run: a missing folder fails at once.
    refused(
        &[
            "study",
            "--case",
            "II",
            "--games",
            "6",
            "--csv",
            "/nonexistent-dir/x.csv",
        ],
        &["/nonexistent-dir/x.csv", "No such file or directory"],
    );
    refused(
        &[
            "study",
            "--case",
            "II",
            "--games",
            "6",
            "--plot",
            "/nonexistent-dir/x.svg",
        ],
        &["does not exist"],
    );
}

#[test]
fn merge_checks_each_file_as_study_checks_its_config() {
    let dir = temp("merge");
    let f = |n: &str| dir.join(n).to_str().unwrap().to_string();
    let (code, _, err) = run(&[
        "study",
        "--case",
        "II",
        "--games",
        "4",
        "--out",
        &f("ok.json"),
    ]);
    assert_eq!(code, 0, "{err}");
    let good: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(f("ok.json")).unwrap()).unwrap();
    let tamper = |name: &str, edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v = good.clone();
        edit(&mut v);
        std::fs::write(f(name), v.to_string()).unwrap();
        f(name)
    };
    let bad_speed = tamper("speed.json", &|v| {
        v["config"]["aircraft"][0]["speed"] = (-5.0).into()
    });
    refused(&["merge", &bad_speed], &["speed = -5"]);
    let bad_k = tamper("k.json", &|v| v["config"]["kGame"] = 0.into());
    refused(&["merge", &bad_k], &["k_game = 0"]);
    let bad_row = tamper("row.json", &|v| {
        v["results"][1]["maneuvers"] = 1_000_000.into()
    });
    refused(&["merge", &bad_row], &["maneuvers"]);
    let bad_time = tamper("time.json", &|v| {
        v["results"][0]["outcome"] = serde_json::json!({"win": "1"});
        v["results"][0]["winTime"] = serde_json::Value::Null;
    });
    refused(&["merge", &bad_time], &["win time"]);
    refused(
        &["merge", "/dev/zero"],
        &["/dev/zero", "not a partial result"],
    );
    // What a row claims is checked: its start against (seed, index), its timing
    // against its maneuvers, and the rest (who won, when) by its checksum. None of
    // these may reach the counts or the CSV.
    let rows = good["results"].as_array().unwrap();
    let win = rows
        .iter()
        .position(|r| r["outcome"] == "win1")
        .expect("a win of aircraft 1 in Case II's first games");
    let draw = rows
        .iter()
        .position(|r| r["outcome"] == "draw")
        .expect("a draw in Case II's first games");
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let tampered: [(&str, Edit, &str); 8] = [
        (
            "winner.json",
            Box::new(move |v| v["results"][win]["outcome"] = "win2".into()),
            "checksum",
        ),
        (
            "later.json",
            Box::new(move |v| {
                let t = v["results"][win]["winTime"].as_f64().unwrap();
                v["results"][win]["winTime"] = (t - 0.05).into();
            }),
            "checksum",
        ),
        (
            "between.json",
            Box::new(move |v| {
                let t = v["results"][win]["winTime"].as_f64().unwrap();
                v["results"][win]["winTime"] = (t - 0.01).into();
            }),
            "does not end maneuver",
        ),
        (
            "start.json",
            Box::new(move |v| {
                let x = v["results"][draw]["initial"][0]["x"].as_f64().unwrap();
                v["results"][draw]["initial"][0]["x"] = (x + 0.1).into();
            }),
            "initial states",
        ),
        (
            "speed.json",
            Box::new(move |v| v["results"][draw]["initial"][1]["v"] = 3.0.into()),
            "initial states",
        ),
        (
            "long.json",
            Box::new(move |v| {
                let r = &mut v["results"][win];
                r["maneuvers"] = 70.into();
                r["winTime"] = 16.9.into();
            }),
            "does not end maneuver 70",
        ),
        (
            "short.json",
            Box::new(move |v| v["results"][draw]["maneuvers"] = 69.into()),
            "a draw lasts all",
        ),
        (
            "old.json",
            Box::new(|v| v["version"] = 1.into()),
            "no row checksums",
        ),
    ];
    for (name, edit, word) in &tampered {
        let file = tamper(name, &**edit);
        let csv = f(&format!("{name}.csv"));
        refused(&["merge", &file, "--csv", &csv], &[word, name]);
        assert!(
            !std::path::Path::new(&csv).exists(),
            "{name}: a refused merge leaves no CSV"
        );
    }
    // The checksum binds a row to its study: the same rows under another shaping weight
    // (same starts, same timing) are refused.
    let other = tamper("other.json", &|v| {
        v["config"]["rules"]["shaping"]["weight"] = 0.6.into()
    });
    refused(&["merge", &other], &["checksum"]);
    // The untouched file still merges, with its CSV.
    let csv = f("ok.csv");
    let (code, _, err) = run(&["merge", &f("ok.json"), "--csv", &csv]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        rows.len() + 1
    );
}

#[test]
fn results_checks_its_folder_before_the_long_run() {
    let dir = temp("results");
    let missing = dir.join("missing").join("results.md");
    refused(
        &[
            "results",
            "--out",
            missing.to_str().unwrap(),
            "--scale",
            "0.01",
        ],
        &["does not exist"],
    );
    assert!(!dir.join("missing").exists(), "nothing was created");
}
