//! The `dogfight` command: output formats, negative numbers, errors and exit codes.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use crate::common::{json, run};
use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver, fly_sequence};

#[test]
fn fly_json_with_negative_numbers_matches_the_library() {
    let v = json(&[
        "fly",
        "--init",
        "-3,2.5,-90,0",
        "--maneuvers",
        "LLHRR",
        "--json",
    ]);
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), 6, "initial state plus one per maneuver");
    let p = AircraftParams::PAPER;
    let init = AircraftState::new(-3.0, 2.5, (-90f64).to_radians(), 0.0, &p);
    let ms = Maneuver::parse_sequence("LLHRR").unwrap();
    let expect = fly_sequence(&init, &ms, &p);
    for (k, (s, e)) in states.iter().zip(&expect).enumerate() {
        assert_eq!(s["t"].as_f64().unwrap(), k as f64);
        for (key, val) in [
            ("x", e.x),
            ("y", e.y),
            ("heading", e.heading),
            ("bank", e.bank),
        ] {
            assert_eq!(s[key].as_f64().unwrap(), val, "state {k} {key}");
        }
    }
    assert_eq!(states[0]["x"].as_f64().unwrap(), -3.0);
    // S is accepted for the paper's "straight".
    let s = json(&["fly", "--init", "0,0,0,0", "--maneuvers", "SS", "--json"]);
    assert!((s["states"][2]["x"].as_f64().unwrap() - 5.0).abs() < 1e-12);
    // Aircraft options change the result.
    let slow = json(&[
        "fly",
        "--init",
        "0,0,0,0",
        "--maneuvers",
        "R",
        "--roll-rate",
        "10",
        "--json",
    ]);
    assert!((slow["states"][1]["bank"].as_f64().unwrap() - 10f64.to_radians()).abs() < 1e-12);
}

#[test]
fn fly_human_output_is_a_table() {
    let (code, out, _) = run(&["fly", "--init", "0,0,0,0", "--maneuvers", "RH"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("heading (deg)") && out.lines().count() == 4,
        "{out}"
    );
}

#[test]
fn solve_json() {
    let v = json(&["solve", "[[0,-1,1],[1,0,-1],[-1,1,0]]", "--json"]);
    assert!(v["value"].as_f64().unwrap().abs() < 1e-12);
    for side in ["row", "col"] {
        let p: Vec<f64> = v[side]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(p.len(), 3);
        assert!(p.iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-12), "{p:?}");
    }
    // Matching pennies shifted by -2 has value -2; a leading minus sign is not a flag.
    let v = json(&["solve", "[[-1,-3],[-3,-1]]", "--json"]);
    assert!((v["value"].as_f64().unwrap() + 2.0).abs() < 1e-12);
    let (code, out, _) = run(&["solve", "[[3,-1],[-2,1]]"]);
    assert_eq!(code, 0);
    assert!(out.contains("value of the game"), "{out}");
}

#[test]
fn play_json_and_text() {
    let v = json(&["play", "--p1", "mg2", "--p2", "mg", "--seed", "3", "--json"]);
    assert_eq!(v["p1"], "mg2");
    let outcome = v["outcome"].as_str().unwrap();
    assert!(["win1", "win2", "draw"].contains(&outcome));
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), v["decisions"].as_u64().unwrap() as usize + 1);
    assert!(states.len() <= 71);
    assert_eq!(v["maneuvers"][0].as_str().unwrap().len(), states.len() - 1);
    if outcome != "draw" {
        let t = v["winTime"].as_f64().unwrap();
        assert!(t > 0.0 && t <= 70.0);
    }
    // The same seed gives the same game; the initial states can be given.
    assert_eq!(
        v,
        json(&["play", "--p1", "mg2", "--p2", "mg", "--seed", "3", "--json"])
    );
    let g = json(&[
        "play",
        "--p1",
        "hold",
        "--p2",
        "hold",
        "--init1",
        "0,0,0,0",
        "--init2",
        "3.3,0,0,0",
        "--json",
    ]);
    assert_eq!(
        g["outcome"], "draw",
        "same speed and heading, never closing"
    );
    assert_eq!(g["states"].as_array().unwrap().len(), 71);
    let g = json(&[
        "play",
        "--p1",
        "hold",
        "--p2",
        "hold",
        "--init1",
        "-4,0,0,0",
        "--init2",
        "0,0,180,0",
        "--substeps",
        "--json",
    ]);
    assert!(g["substeps"].as_array().unwrap().len() > 20);
    let (code, out, _) = run(&["play", "--p1", "mg", "--p2", "random", "--seed", "1"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("aircraft 1 (blue, mg)") && out.contains("maneuvers flown"),
        "{out}"
    );
    // Decision-only checks and slower roll rates are accepted.
    json(&[
        "play",
        "--check",
        "decision",
        "--p2-roll-rate",
        "22.5",
        "--seed",
        "2",
        "--json",
    ]);
}

#[test]
fn errors_are_one_line_with_exit_code_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["fly", "--init", "0,0,0", "--maneuvers", "L"],
            "X,Y,HEADING_DEG,BANK_DEG",
        ),
        (&["fly", "--init", "0,0,0,0", "--maneuvers", "LQ"], "\"Q\""),
        (
            &[
                "fly",
                "--init",
                "0,0,0,0",
                "--maneuvers",
                "L",
                "--speed",
                "0",
            ],
            "speed",
        ),
        (
            &["fly", "--init", "0,0,0,40", "--maneuvers", "L"],
            "init.bank",
        ),
        (&["solve", "[[1,2],[3]]"], "row 1"),
        (&["solve", "[[1,\"a\"]]"], "matrix"),
        (&["solve", "not json"], "matrix"),
        (&["play", "--p1", "alphago"], "p1.tactic"),
        (
            &["play", "--init1", "0,0,0,0"],
            "both initial states or neither",
        ),
        (&["play", "--check", "sometimes"], "substep or decision"),
        (&["play", "--k-game", "0"], "k_game"),
        (&["play", "--p2-roll-rate", "-5"], "aircraft2.roll_rate"),
        (
            &["play", "--init1", "0,0,0,0", "--init2", "nan,0,0,0"],
            "init2",
        ),
    ];
    for (args, word) in cases {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {out} {err}");
        assert!(out.is_empty(), "{args:?} printed {out:?}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(word),
            "{args:?}: {err}"
        );
    }
    // clap's own errors also exit with 2.
    let (code, _, _) = run(&["fly"]);
    assert_eq!(code, 2);
    let (code, _, _) = run(&["nonsense"]);
    assert_eq!(code, 2);
}

#[test]
fn a_command_without_its_subcommand_lists_them() {
    // `dogfight game` alone is a question, not a typo: the answer is the list of what
    // can follow, on stderr (nothing was done: exit code 2), not one line of its about.
    for (args, names) in [
        (
            &["game"][..],
            &["solve", "exploitability", "converge", "tournament"][..],
        ),
        (&[][..], &["fly", "play", "study", "game"][..]),
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {out} {err}");
        assert!(out.is_empty(), "{args:?} printed {out:?}");
        assert!(err.contains("Commands:"), "{args:?}: {err}");
        for n in names {
            assert!(
                err.contains(&format!("  {n} ")),
                "{args:?} lists {n}: {err}"
            );
        }
    }
}

#[test]
fn demo_runs() {
    let (code, out, _) = run(&["demo"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("rock-paper-scissors") && out.contains("Play:"),
        "{out}"
    );
}

#[test]
fn play_with_smcts_and_its_flags() {
    let v = json(&[
        "play", "--p1", "smcts-m", "--p2", "mg", "--seed", "4", "--json",
    ]);
    assert_eq!(v["p1"], "smcts-m");
    assert!(v["decisions"].as_u64().unwrap() >= 1);
    // Shared flags apply to SMCTS players; the tactic's own options win over them.
    let v = json(&[
        "play",
        "--p1",
        "smcts-m:final=robust",
        "--p2",
        "smcts",
        "--policy",
        "rm",
        "--iterations",
        "200",
        "--final",
        "mixed",
        "--k-game",
        "5",
        "--seed",
        "1",
        "--json",
    ]);
    let p1 = v["p1"].as_str().unwrap();
    let p2 = v["p2"].as_str().unwrap();
    assert!(
        p1.contains("policy=rm") && p1.contains("final=robust") && p1.contains("iterations=200"),
        "{p1}"
    );
    assert!(
        p2.contains("policy=rm") && p2.contains("final=mixed"),
        "{p2}"
    );
    // A wall-clock budget works from the CLI.
    let v = json(&[
        "play",
        "--p1",
        "smcts-g",
        "--p2",
        "greedy",
        "--time-ms",
        "3",
        "--k-game",
        "4",
        "--json",
    ]);
    assert!(v["p1"].as_str().unwrap().contains("time-ms=3"));
    // Every knob is accepted.
    json(&[
        "play",
        "--p1",
        "smcts",
        "--p2",
        "mg",
        "--policy",
        "thompson",
        "--c1",
        "2",
        "--c2",
        "1.5",
        "--epsilon",
        "0.2",
        "--secure-a",
        "0.5",
        "--discount",
        "0.9",
        "--horizon",
        "6",
        "--nodes",
        "40",
        "--reuse",
        "--k-game",
        "3",
        "--json",
    ]);
    json(&[
        "play",
        "--p1",
        "smcts",
        "--p2",
        "mg",
        "--policy",
        "exp3",
        "--explore",
        "0.1",
        "--k-game",
        "2",
        "--json",
    ]);
    json(&[
        "play",
        "--p1",
        "smcts",
        "--p2",
        "mg",
        "--policy",
        "ucb1-tuned",
        "--c",
        "0.7",
        "--final",
        "robust-max",
        "--k-game",
        "2",
        "--json",
    ]);
    let (code, _, err) = run(&["play", "--p1", "mg", "--p2", "mg", "--policy", "rm"]);
    assert_eq!(code, 2);
    assert!(err.contains("SMCTS tactics only"), "{err}");
    let (code, _, err) = run(&["play", "--p1", "smcts", "--c1", "2"]);
    assert_eq!(code, 2);
    assert!(err.contains("does not apply to policy ucb1"), "{err}");
    let (code, _, err) = run(&["play", "--p1", "smcts-m:iterations=0"]);
    assert_eq!(code, 2);
    assert!(err.contains("p1.iterations = 0"), "{err}");
}

#[test]
fn matrix_search_reports_strategies_and_exploitability() {
    let v = json(&[
        "matrix-search",
        "[[0,-1,1],[1,0,-1],[-1,1,0]]",
        "--policy",
        "rm",
        "--iterations",
        "100000",
        "--seed",
        "2",
        "--json",
    ]);
    assert!(v["exploitability"].as_f64().unwrap() <= 0.02, "{v}");
    assert_eq!(v["iterations"], 100000);
    let row: Vec<f64> = v["row"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    assert!(v["value"].as_f64().unwrap().abs() < 1e-12);
    let (code, out, _) = run(&[
        "matrix-search",
        "[[0,-1,2],[1,0,-1],[-2,1,0]]",
        "--policy",
        "ucb1",
        "--iterations",
        "5000",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("exploitability") && out.contains("Nash"),
        "{out}"
    );
    let (code, _, err) = run(&["matrix-search", "[[1]]", "--policy", "nope"]);
    assert_eq!(code, 2);
    assert!(err.contains("policy"), "{err}");
}

#[test]
fn bench_json_has_the_documented_keys() {
    let v = json(&["bench", "--seconds", "0.05", "--json"]);
    for key in [
        "randomPlayoutIterationsPerSecond",
        "greedyPlayoutIterationsPerSecond",
        "matrixPlayoutIterationsPerSecond",
        "paperDecisionMs",
    ] {
        let x = v[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing in {v}"));
        assert!(x.is_finite() && x > 0.0, "{key} = {x}");
    }
    let (code, _, err) = run(&["bench", "--seconds", "-1"]);
    assert_eq!(code, 2);
    assert!(err.contains("seconds"), "{err}");
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dogfight-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn study_json_csv_plot_and_shards_merge_exactly() {
    let dir = temp_dir("study");
    let csv = dir.join("games.csv");
    let svg = dir.join("bars.svg");
    let full = json(&[
        "study",
        "--case",
        "II",
        "--games",
        "24",
        "--seed",
        "5",
        "--threads",
        "2",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(full["games"], 24);
    let (w1, w2, d) = (
        full["wins1"].as_u64().unwrap(),
        full["wins2"].as_u64().unwrap(),
        full["draws"].as_u64().unwrap(),
    );
    assert_eq!(w1 + w2 + d, 24);
    assert!((full["pW1"].as_f64().unwrap() - w1 as f64 / 24.0).abs() < 1e-12);
    let ci = full["ci"]["pW1"].as_array().unwrap();
    assert!(ci[0].as_f64().unwrap() <= full["pW1"].as_f64().unwrap());
    assert!(full["decisionsPerSecond"].as_f64().unwrap() > 0.0);
    let rows = smcts_dogfight::study::from_csv(&std::fs::read_to_string(&csv).unwrap()).unwrap();
    assert_eq!(rows.len(), 24);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("<svg") && text.contains("Case II"),
        "bar plot"
    );
    // One thread gives the same study.
    let single = json(&[
        "study",
        "--case",
        "II",
        "--games",
        "24",
        "--seed",
        "5",
        "--threads",
        "1",
        "--json",
    ]);
    for key in ["wins1", "wins2", "draws", "pW1", "ci", "meanWinTime"] {
        assert_eq!(single[key], full[key], "{key}");
    }
    // Three shards, merged, give the same study.
    let mut files = vec![];
    for k in 1..=3 {
        let f = dir.join(format!("part{k}.json"));
        let (code, out, err) = run(&[
            "study",
            "--case",
            "II",
            "--games",
            "24",
            "--seed",
            "5",
            "--shard",
            &format!("{k}/3"),
            "--out",
            f.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("written to"), "{out}");
        files.push(f.to_str().unwrap().to_string());
    }
    let mut args = vec!["merge".to_string()];
    args.extend(files.iter().cloned().rev());
    args.push("--json".into());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let merged = json(&args);
    for key in [
        "games",
        "wins1",
        "wins2",
        "draws",
        "pW1",
        "pW2",
        "pD",
        "ci",
        "meanWinTime",
    ] {
        assert_eq!(merged[key], full[key], "{key}");
    }
    // A missing shard is an error naming the gap.
    let (code, _, err) = run(&["merge", &files[0], &files[2]]);
    assert_eq!(code, 2);
    assert!(err.contains("missing"), "{err}");
    // A custom study with search flags, and bad input.
    let v = json(&[
        "study",
        "--p1",
        "smcts",
        "--p2",
        "greedy",
        "--iterations",
        "50",
        "--games",
        "4",
        "--p2-roll-rate",
        "30",
        "--json",
    ]);
    assert!(
        v["config"]["tactics"][0]["smcts"].is_object(),
        "{}",
        v["config"]
    );
    for (args, word) in [
        (vec!["study", "--case", "V"], "I, II, III or IV"),
        (vec!["study", "--games", "0"], "games"),
        (vec!["study", "--shard", "4/3"], "shard"),
        (vec!["study", "--shard", "x"], "K/N"),
        (
            vec!["study", "--case", "II", "--p1", "greedy"],
            "a case fixes both tactics",
        ),
        (vec!["study", "--threads", "0"], "threads"),
        (
            vec!["study", "--games", "2", "--plot", "/tmp/x.bmp"],
            "plot",
        ),
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(word), "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_game_draws_a_trajectory() {
    let dir = temp_dir("plot-game");
    for ext in ["svg", "png"] {
        let f = dir.join(format!("game.{ext}"));
        let (code, out, err) = run(&[
            "plot-game",
            "--case",
            "II",
            "--games",
            "10",
            "--game",
            "3",
            "--out",
            f.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("plot written"), "{out}");
        let bytes = std::fs::read(&f).unwrap();
        assert!(bytes.len() > 1000, "{ext}: {} bytes", bytes.len());
    }
    let (code, _, err) = run(&[
        "plot-game",
        "--case",
        "II",
        "--games",
        "10",
        "--game",
        "10",
        "--out",
        "/tmp/x.svg",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("game"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn game_solve_and_exploitability() {
    let v = json(&["game", "solve", "goofspiel:cards=4,returns=pd", "--json"]);
    assert_eq!(v["game"], "goofspiel:cards=4,order=descending,returns=pd");
    assert!(v["value"].as_f64().unwrap().abs() < 1e-12);
    assert_eq!(v["nodes_per_depth"], serde_json::json!([1, 16, 144]));
    assert_eq!(v["no_saddle_per_depth"].as_array().unwrap().len(), 3);
    assert!(v["states"].as_u64().unwrap() > 1);
    assert!(v["seconds"].as_f64().unwrap() >= 0.0);
    let nc = |p: &str| {
        let v = json(&["game", "exploitability", "brps", "--policy", p, "--json"]);
        let (n, e) = (
            v["nash_conv"].as_f64().unwrap(),
            v["exploitability"].as_f64().unwrap(),
        );
        assert!((n - 2.0 * e).abs() < 1e-15);
        n
    };
    assert!((nc("uniform") - 1.0 / 6.0).abs() < 1e-12);
    assert!(nc("solved").abs() < 1e-12);
    // Rock (0) against rock: paper gains 0.25 for either player.
    assert!((nc("first") - 0.5).abs() < 1e-12);
    let (code, out, _) = run(&["game", "solve", "oshi-zumo:coins=4,size=2,min-bid=1"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("game-tree nodes per depth: 1 15 33 15"),
        "{out}"
    );
    let (code, out, _) = run(&["game", "exploitability", "goofspiel:cards=3"]);
    assert_eq!(code, 0);
    assert!(out.contains("NashConv"), "{out}");
    for (args, want) in [
        (
            &["game", "solve", "oshi-zumo:coins=0"][..],
            "game.coins = 0 is not allowed",
        ),
        (
            &["game", "exploitability", "brps", "--policy", "smart"],
            "policy: cannot read \"smart\"",
        ),
    ] {
        let (code, out, err) = run(args);
        assert_eq!((code, out.as_str()), (2, ""), "{args:?}");
        assert!(
            err.starts_with("error: ") && err.contains(want) && err.lines().count() == 1,
            "{err}"
        );
    }
}

#[test]
fn the_tie_window_flag_is_read_by_play_study_and_matrix_search_and_checked() {
    // matrix-search: UCB1 with 0.01 ties on the biased RPS benchmark beats plain UCB1.
    let brps = "[[0,-0.25,0.5],[0.25,0,-0.05],[-0.5,0.05,0]]";
    let ucb = |ties: &str| {
        json(&[
            "matrix-search",
            brps,
            "--policy",
            "ucb1",
            "--explore",
            "0.2",
            "--ties",
            ties,
            "--iterations",
            "30000",
            "--seed",
            "1",
            "--json",
        ])["exploitability"]
            .as_f64()
            .unwrap()
    };
    let (plain, tied) = (ucb("0"), ucb("0.01"));
    assert!(tied < plain / 2.0, "ties {tied} vs none {plain}");
    // play and study take it as a shared search knob, into the tactic (its name, its
    // configuration).
    let v = json(&[
        "play", "--p1", "smcts-m", "--p2", "mg", "--ties", "0.01", "--k-game", "2", "--json",
    ]);
    assert_eq!(v["p1"], "smcts-m:ties=0.01");
    let v = json(&[
        "study", "--p1", "smcts-m", "--p2", "mg", "--ties", "0.02", "--games", "2", "--k-game",
        "2", "--json",
    ]);
    assert_eq!(
        v["config"]["tactics"][0]["smcts"]["policy"]["ties"], 0.02,
        "{v}"
    );
    for (args, words) in [
        (
            &["matrix-search", brps, "--policy", "rm", "--ties", "0.01"][..],
            "ties is not allowed: does not apply to policy rm",
        ),
        (
            &["matrix-search", brps, "--policy", "ucb1", "--ties", "1.5"][..],
            // Named as the flag gives it, as play's `p1.ties` below.
            "error: ties = 1.5 is not allowed: must be a finite number in [0, 1]",
        ),
        (
            &["play", "--p1", "smcts-m", "--ties", "-0.1"][..],
            "p1.ties = -0.1 is not allowed",
        ),
        (
            &[
                "play", "--p1", "smcts-m", "--policy", "exp3", "--ties", "0.1",
            ][..],
            "does not apply to policy exp3",
        ),
        (&["study", "--case", "I", "--ties", "x"][..], "--ties"),
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(words), "{args:?}: {err}");
    }
}

#[test]
fn every_seed_flag_takes_the_seeds_the_browser_takes() {
    // One range for every seed (the page's checkSeed reads the same), so that any run
    // of the CLI can be replayed in the browser.
    let max = smcts_dogfight::api::SEED.max as u64;
    assert_eq!(max, (1 << 53) - 1);
    let too_big = [(max + 1).to_string(), u64::MAX.to_string()];
    let commands: [&[&str]; 7] = [
        &["play", "--p1", "hold", "--p2", "hold", "--k-game", "1"],
        &["study", "--games", "2", "--k-game", "1"],
        &["matrix-search", "[[1,0],[0,1]]", "--iterations", "10"],
        &["game", "exploitability", "brps", "--iterations", "10"],
        &["game", "converge", "brps", "--iterations", "10"],
        &[
            "game",
            "tournament",
            "brps",
            "--games",
            "2",
            "--iterations-per-move",
            "10",
        ],
        &[
            "results",
            "--out",
            "/nonexistent-dir/r.md",
            "--scale",
            "0.01",
        ],
    ];
    for args in commands {
        for seed in &too_big {
            let all = [args, &["--seed", seed]].concat();
            let (code, out, err) = run(&all);
            assert_eq!(code, 2, "{all:?}: {out} {err}");
            assert_eq!(err.trim().lines().count(), 1, "{all:?}: {err}");
            assert!(
                err.contains("seed") && err.contains(&max.to_string()),
                "{all:?}: {err}"
            );
        }
    }
    // The largest seed is taken, and plays.
    let v = json(&[
        "play",
        "--p1",
        "mg",
        "--p2",
        "mg",
        "--k-game",
        "2",
        "--seed",
        &max.to_string(),
        "--json",
    ]);
    assert_eq!(v["seed"], max, "{v}");
}

/// Payoffs near the ends of f64 print as numbers a reader can read: 1e300 in fixed
/// notation is 301 digits, and -1e-300 printed to nine places reads as 0.
#[test]
fn text_output_prints_huge_and_tiny_payoffs_in_scientific_notation() {
    let longest = |out: &str| {
        out.split(|c: char| c.is_whitespace() || c == '(' || c == ')' || c == ',')
            .map(str::len)
            .max()
            .unwrap_or(0)
    };
    for args in [
        &[
            "matrix-search",
            "[[1e300,-1e300],[-1e300,1e300]]",
            "--policy",
            "exp3",
            "--iterations",
            "100",
        ][..],
        &["solve", "[[1e300,-1e300],[-1e300,1e300]]"][..],
        &["game", "solve", "matrix:[[1e300,-1e300],[-1e300,1e300]]"][..],
        &[
            "game",
            "exploitability",
            "matrix:[[1e300,-1e300],[-1e300,1e300]]",
            "--policy",
            "smcts:policy=exp3,iterations=100",
        ][..],
        &[
            "game",
            "converge",
            "matrix:[[1e300,-1e300],[-1e300,1e300]]",
            "--policy",
            "smcts:policy=exp3",
            "--iterations",
            "100",
        ][..],
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(
            longest(&out) <= 24,
            "{args:?} prints a {}-character word:\n{out}",
            longest(&out)
        );
    }
    let (code, out, err) = run(&["game", "solve", "matrix:[[-1e-300]]"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("-1.000000000e-300"),
        "the value of a tiny game is not 0:\n{out}"
    );
}

#[test]
fn every_search_option_is_a_flag_of_play_and_study() {
    // One row of the core's option table is one flag: its help, choices and value.
    use smcts_dogfight::search::options::{OPTIONS, OptionKind, default_of, dependence};
    for cmd in ["play", "study"] {
        let (code, out, err) = run(&[cmd, "--help"]);
        assert_eq!(code, 0, "{err}");
        for o in &OPTIONS {
            assert!(
                out.contains(&format!("--{}", o.flag)),
                "{cmd} --help lacks --{}",
                o.flag
            );
            assert!(out.contains(o.label), "{cmd} --help lacks {}", o.label);
        }
    }
    // Each flag sets its option: the tactic's name says so.
    for o in &OPTIONS {
        let mut args: Vec<String> = ["play", "--p1", "smcts", "--p2", "mg", "--k-game", "1"]
            .map(String::from)
            .to_vec();
        if let Some((on, under)) = dependence(o) {
            let flag = OPTIONS.iter().find(|x| x.key == on).unwrap().flag;
            args.extend([format!("--{flag}"), under[0].0.to_string()]);
        }
        args.push(format!("--{}", o.flag));
        let value = match (o.kind, default_of(o)) {
            (OptionKind::Boolean, _) => None,
            (OptionKind::Choice, _) => Some((o.choices)().last().unwrap().value.to_string()),
            (_, _) => Some(format!("{}", o.range.unwrap().min.max(0.0) + 1.0)),
        };
        args.extend(value.clone());
        args.push("--json".into());
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let v = json(&args);
        let p1: smcts_dogfight::Tactic = v["p1"].as_str().unwrap().parse().unwrap();
        let smcts_dogfight::Tactic::Smcts(c) = p1 else {
            panic!("{args:?}")
        };
        let want = value.unwrap_or_else(|| "true".into());
        assert_eq!(
            (o.get)(&c).map(|x| x.text()),
            Some(want.clone()),
            "{args:?} gave {}",
            v["p1"]
        );
    }
}
