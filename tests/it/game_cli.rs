//! `dogfight game exploitability --policy SEARCH`, `game converge` and `game
//! tournament`: the search's strategies measured from the command line.
#![cfg(not(target_arch = "wasm32"))]

use crate::common::{json, run};
use serde_json::Value;

fn nash_conv(v: &Value) -> f64 {
    v["nash_conv"].as_f64().unwrap()
}

/// `dogfight game report --dir DIR --out OUT` with `extra` arguments.
fn report(dir: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "game",
        "report",
        "--dir",
        dir.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn ucb1_with_stochastic_ties_beats_ucb1_without_on_biased_rps() {
    let measure = |policy: &str| {
        json(&[
            "game",
            "exploitability",
            "brps",
            "--policy",
            policy,
            "--iterations",
            "100000",
            "--seed",
            "3",
            "--json",
        ])
    };
    let plain = measure("smcts:policy=ucb1,c=0.2");
    let tied = measure("smcts:policy=ucb1,c=0.2,ties=0.01");
    assert_eq!(plain["search"]["iterations"], 100_000);
    assert_eq!(tied["search"]["policy"]["ties"], 0.01);
    // Deterministic UCB1 settles near (1/3, 1/3, 1/3) (NashConv about 0.166); the
    // published UCT with 0.01 ties reaches 0.05 by 1e5 iterations.
    assert!(nash_conv(&plain) > 0.1, "{plain}");
    assert!(
        nash_conv(&tied) < 0.5 * nash_conv(&plain),
        "{tied} vs {plain}"
    );
    // --ties is the tactic's ties=.
    let flag = json(&[
        "game",
        "exploitability",
        "brps",
        "--policy",
        "smcts:policy=ucb1,c=0.2",
        "--ties",
        "0.01",
        "--iterations",
        "100000",
        "--seed",
        "3",
        "--json",
    ]);
    assert_eq!(nash_conv(&flag), nash_conv(&tied));
}

#[test]
fn converge_doubles_its_checkpoints_and_ends_at_the_exploitability_of_that_search() {
    let game = "oshi-zumo:coins=5,size=2,min-bid=1";
    let args = ["--iterations", "3000", "--seed", "9", "--json"];
    let curve = json(
        &[
            &["game", "converge", game, "--policy", "smcts:policy=exp3"],
            &args[..],
        ]
        .concat(),
    );
    let points = curve["checkpoints"].as_array().unwrap();
    let its: Vec<u64> = points
        .iter()
        .map(|p| p["iterations"].as_u64().unwrap())
        .collect();
    assert_eq!(
        its,
        [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 3000]
    );
    let secs: Vec<f64> = points
        .iter()
        .map(|p| p["seconds"].as_f64().unwrap())
        .collect();
    assert!(secs.windows(2).all(|w| w[0] <= w[1]), "{secs:?}");
    let once = json(
        &[
            &[
                "game",
                "exploitability",
                game,
                "--policy",
                "smcts:policy=exp3",
            ],
            &args[..],
        ]
        .concat(),
    );
    assert_eq!(points.last().unwrap()["nash_conv"], once["nash_conv"]);
    assert!(nash_conv(&once) > 0.0);
}

#[test]
fn a_tournament_counts_every_game_and_swaps_seats() {
    let v = json(&[
        "game",
        "tournament",
        "goofspiel:cards=3",
        "--p1",
        "smcts:policy=rm",
        "--p2",
        "smcts:policy=ucb1",
        "--games",
        "7",
        "--iterations-per-move",
        "200",
        "--seed",
        "4",
        "--json",
    ]);
    let count = |k: &str| v[k]["count"].as_u64().unwrap();
    assert_eq!(count("wins") + count("draws") + count("losses"), 7, "{v}");
    let seats: Vec<u64> = v["p1_seats"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_u64().unwrap())
        .collect();
    assert_eq!(seats, [1, 2, 1, 2, 1, 2, 1]);
    let points: Vec<f64> = v["p1_points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_f64().unwrap())
        .collect();
    let mean = points.iter().sum::<f64>() / 7.0;
    assert!((v["mean_points"].as_f64().unwrap() - mean).abs() < 1e-12);
    assert_eq!(
        points.iter().filter(|&&p| p > 0.0).count() as u64,
        count("wins")
    );
    for k in ["wins", "draws", "losses"] {
        let w = &v[k]["wilson95"];
        let rate = v[k]["rate"].as_f64().unwrap();
        assert!(
            w[0].as_f64().unwrap() <= rate && rate <= w[1].as_f64().unwrap(),
            "{v}"
        );
    }
}

#[test]
fn bad_specs_and_policies_are_one_line_errors_with_exit_2() {
    let cases: [(&[&str], &str); 7] = [
        (
            &["game", "exploitability", "nope", "--policy", "smcts"],
            "game",
        ),
        (
            &["game", "exploitability", "brps", "--policy", "mg"],
            "policy",
        ),
        (
            &[
                "game",
                "exploitability",
                "brps",
                "--policy",
                "smcts:policy=zz",
            ],
            "policy",
        ),
        (
            &[
                "game",
                "exploitability",
                "brps",
                "--policy",
                "smcts:policy=rm",
                "--ties",
                "0.1",
            ],
            "ties",
        ),
        (
            &[
                "game",
                "exploitability",
                "brps",
                "--policy",
                "uniform",
                "--iterations",
                "5",
            ],
            "iterations",
        ),
        (
            &[
                "game",
                "converge",
                "oshi-zumo:coins=99",
                "--policy",
                "smcts",
            ],
            "coins",
        ),
        (
            &[
                "game",
                "tournament",
                "brps",
                "--p1",
                "smcts",
                "--p2",
                "greedy",
            ],
            "p2",
        ),
    ];
    for (args, field) in cases {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {out}{err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(field), "{args:?}: {err}");
    }
}

#[test]
fn converge_with_seconds_ends_the_whole_run_within_them() {
    let curve = json(&[
        "game",
        "converge",
        "goofspiel:cards=4",
        "--policy",
        "smcts:policy=rm",
        "--seconds",
        "0.3",
        "--json",
    ]);
    let points = curve["checkpoints"].as_array().unwrap();
    let last = points.last().unwrap();
    let (its, secs) = (
        last["iterations"].as_u64().unwrap(),
        last["seconds"].as_f64().unwrap(),
    );
    // Unbounded iterations: only the clock stopped it. The search and the measurements
    // together end by 0.3 s, plus at most one chunk of 4,096 iterations or 65,536
    // successors of a best response (milliseconds; the bound leaves room for a loaded
    // machine); the curve's seconds are the search's alone.
    let wall = curve["wall_seconds"].as_f64().unwrap();
    assert!(wall < 0.6, "{wall}");
    assert!(secs <= wall && secs > 0.0, "{secs} of {wall}");
    assert!(its > 1000, "{its}");
    assert!(curve["skipped"].is_array(), "{curve}");
    assert_eq!(curve["search"]["seconds"], 0.3);
    let (code, _, err) = run(&["game", "converge", "brps", "--seconds", "0", "--json"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("seconds"), "{err}");
}

#[test]
fn converge_with_seconds_counts_its_exact_best_responses() {
    // In Goofspiel(7) a measurement (an exact best response over the game) takes longer
    // than the search between checkpoints: the run still ends within its seconds
    // (checked from outside, with seconds to spare for a loaded machine), and says
    // which checkpoints it did not measure. It used to take three times as long.
    let started = std::time::Instant::now();
    let curve = json(&[
        "game",
        "converge",
        "goofspiel:cards=7",
        "--seconds",
        "8",
        "--json",
    ]);
    let took = started.elapsed().as_secs_f64();
    assert!(took < 8.0 + 4.0, "{took} s");
    let points = curve["checkpoints"].as_array().unwrap();
    let skipped = curve["skipped"].as_array().unwrap();
    // Whether a checkpoint is skipped depends on how fast this machine is right now:
    // the list is checked for what it says, not for being non-empty.
    assert!(!points.is_empty(), "{curve}");
    let measured: Vec<u64> = points
        .iter()
        .map(|p| p["iterations"].as_u64().unwrap())
        .collect();
    // Under --seconds the checkpoints fall on the clock's chunks, so a skipped one is
    // any iteration count: it must be one that was not measured, in rising order.
    let skipped: Vec<u64> = skipped.iter().map(|s| s.as_u64().unwrap()).collect();
    assert!(skipped.windows(2).all(|w| w[0] < w[1]), "{curve}");
    for s in &skipped {
        assert!(!measured.contains(s), "{curve}");
    }
    // Where not even one best response fits, the run says so at its limit.
    let started = std::time::Instant::now();
    let (code, _, err) = run(&[
        "game",
        "converge",
        "oshi-zumo:coins=30,size=5,min-bid=0,horizon=30",
        "--seconds",
        "1",
    ]);
    let took = started.elapsed().as_secs_f64();
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("first checkpoint"), "{err}");
    assert!(took < 1.0 + 4.0, "{took} s");
}

#[test]
fn report_names_the_longer_time_budget_of_a_policy_run_twice() {
    // The 500 s runs sit beside the 50 s ones: one policy, two rows, told apart by
    // the budget of the longer.
    let dir = std::env::temp_dir().join(format!("dogfight-game-budgets-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, seconds) in [("short", "0.05"), ("long", "0.1")] {
        let args = [
            "game",
            "converge",
            "brps",
            "--policy",
            "smcts:policy=rm",
            "--seconds",
            seconds,
            "--json",
        ];
        let (code, out, err) = run(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        std::fs::write(dir.join(format!("converge-brps-{name}-rm.json")), out).unwrap();
    }
    let out = dir.join("benchmarks.md");
    let (code, _, err) = report(&dir, &out, &[]);
    assert_eq!(code, 0, "{err}");
    let md = std::fs::read_to_string(&out).unwrap();
    assert!(md.contains("| RM+ (explore 0.02) | "), "{md}");
    assert!(md.contains("| RM+ (explore 0.02), 0.1 s | "), "{md}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_sets_no_verdict_between_a_published_algorithm_and_a_variant_of_it() {
    // The engine's `rm` is RM+ and its `exp3` is EXP3-VR: beside GTLibrary's RM figure
    // they are named as what they are, and not judged against it.
    let dir = std::env::temp_dir().join(format!("dogfight-game-variants-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for policy in ["rm", "exp3"] {
        let spec = "oshi-zumo:coins=10,size=3,min-bid=1,utility=wtl";
        let tactic = format!("smcts:policy={policy}");
        let args = [
            "game",
            "converge",
            spec,
            "--policy",
            &tactic,
            "--iterations",
            "64",
            "--json",
        ];
        let (code, out, err) = run(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        std::fs::write(dir.join(format!("converge-oz-{policy}.json")), out).unwrap();
    }
    let out = dir.join("benchmarks.md");
    let (code, _, err) = report(&dir, &out, &[]);
    assert_eq!(code, 0, "{err}");
    let md = std::fs::read_to_string(&out).unwrap();
    assert!(md.contains("| EXP3-VR (gamma 0.007) | "), "{md}");
    let row = md
        .lines()
        .find(|l| l.starts_with("| Bošanský et al. 2016 (GTLibrary), RM |"))
        .unwrap_or_else(|| panic!("no GTLibrary RM row in\n{md}"));
    assert!(row.contains("RM+ (explore 0.02): "), "{row}");
    assert!(
        row.contains("(RM+, not the published RM: no verdict)"),
        "{row}"
    );
    assert!(
        !row.contains("at or below") && !row.contains("(above)"),
        "{row}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_writes_the_tables_and_figures_of_the_runs() {
    let dir = std::env::temp_dir().join(format!("dogfight-game-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let save = |name: &str, args: &[&str]| {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        std::fs::write(dir.join(name), out).unwrap();
    };
    for (p, tactic) in [
        ("rm", "smcts:policy=rm"),
        ("ucb1", "smcts:policy=ucb1,ties=0.01"),
    ] {
        save(
            &format!("converge-brps-{p}.json"),
            &[
                "game",
                "converge",
                "brps",
                "--policy",
                tactic,
                "--iterations",
                "2000",
                "--json",
            ],
        );
    }
    save(
        "tournament-goofspiel-rm-ucb1.json",
        &[
            "game",
            "tournament",
            "goofspiel:cards=4",
            "--p1",
            "smcts:policy=rm",
            "--p2",
            "smcts",
            "--games",
            "4",
            "--iterations-per-move",
            "50",
            "--json",
        ],
    );
    let out = dir.join("doc/benchmarks.md");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    let (code, _, err) = report(&dir, &out, &["--note", "a note"]);
    assert_eq!(code, 0, "{err}");
    let md = std::fs::read_to_string(&out).unwrap();
    for needle in [
        "a note",
        "### biased RPS",
        "| UCB1 c = 0.2, ties 0.01 | ",
        "| RM+ (explore 0.02) | ",
        "| 2,000 |",
        "figures/benchmarks_brps_iterations.svg",
        "Lisý et al. 2013, UCT, ties 0.01 | 0.05 at 1e5 iterations | UCB1 c = 0.2, ties 0.01: ",
        "short of the published 100,000 iterations",
        "### `goofspiel:cards=4,order=descending,returns=wl`",
        "| RM+ (explore 0.02) | UCB1 c = 0.2 | 4 | 50 |",
    ] {
        assert!(md.contains(needle), "no {needle:?} in\n{md}");
    }
    // Biased RPS's published figures are at iteration counts: marked on that plot only.
    for (axis, marked) in [("iterations", true), ("seconds", false)] {
        let svg =
            std::fs::read_to_string(dir.join(format!("doc/figures/benchmarks_brps_{axis}.svg")))
                .unwrap();
        assert!(
            svg.contains("NashConv, log scale") && svg.contains("Lisý et al. UCT") == marked,
            "{axis}"
        );
    }
    // No runs, no report.
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let (code, _, err) = report(&empty, &out, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds no"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_reads_its_runs_as_the_types_they_are_and_thins_long_curves() {
    let dir = std::env::temp_dir().join(format!("dogfight-game-hostile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (code, text, err) = run(&[
        "game",
        "converge",
        "brps",
        "--policy",
        "smcts:policy=rm",
        "--iterations",
        "64",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let good: Value = serde_json::from_str(&text).unwrap();
    let out = dir.join("benchmarks.md");
    let file = dir.join("converge-x.json");
    let refused = |edit: &dyn Fn(&mut Value), words: &[&str]| {
        let mut v = good.clone();
        edit(&mut v);
        std::fs::write(&file, v.to_string()).unwrap();
        let (code, _, err) = report(&dir, &out, &[]);
        assert_eq!(code, 2, "{v}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains("converge-x.json"), "{err}");
        for w in words {
            assert!(err.contains(w), "{err} lacks {w:?}");
        }
        assert!(!out.exists(), "a refused report writes nothing");
    };
    // Markup where a game spec belongs, a number where a label's number belongs, text
    // where numbers belong, a policy that is none: each is refused, naming the field.
    refused(
        &|v| v["game"] = "x`<img src=x onerror=alert(1)>`y".into(),
        &["game"],
    );
    refused(
        &|v| v["search"]["policy"]["gamma"] = "<b>0.02</b>".into(),
        &["search.policy", "expected f64"],
    );
    refused(
        &|v| v["search"]["policy"]["kind"] = "<script>".into(),
        &["search.policy", "unknown variant"],
    );
    refused(
        &|v| v["checkpoints"][0]["nash_conv"] = "NaN".into(),
        &["nash_conv"],
    );
    refused(
        &|v| v["checkpoints"][1]["iterations"] = 0.into(),
        &["iterations"],
    );
    refused(&|v| v["checkpoints"] = Value::Null, &["checkpoints"]);
    // A tournament's file as well.
    let (code, text, err) = run(&[
        "game",
        "tournament",
        "brps",
        "--p1",
        "smcts",
        "--p2",
        "smcts:policy=rm",
        "--games",
        "2",
        "--iterations-per-move",
        "10",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let _ = std::fs::remove_file(&file);
    let match_file = dir.join("tournament-x.json");
    let matches: Value = serde_json::from_str(&text).unwrap();
    for (edit, word) in [
        (
            &(|v: &mut Value| v["game"] = "<h1>x</h1>".into()) as &dyn Fn(&mut Value),
            "game",
        ),
        (&|v: &mut Value| v["wins"]["count"] = 7.into(), "add up"),
        (&|v: &mut Value| v["draws"]["rate"] = 2.into(), "draws.rate"),
    ] {
        let mut v = matches.clone();
        edit(&mut v);
        std::fs::write(&match_file, v.to_string()).unwrap();
        let (code, _, err) = report(&dir, &out, &[]);
        assert_eq!(code, 2, "{v}: {err}");
        assert!(
            err.contains("tournament-x.json") && err.contains(word),
            "{err}"
        );
    }
    let _ = std::fs::remove_file(&match_file);
    // 300,000 checkpoints: the figures plot a bounded number of points per curve and
    // the tables show the doubling checkpoints, whatever the input.
    let mut long = good.clone();
    long["checkpoints"] = (1..=300_000u64)
        .map(|i| {
            serde_json::json!({
                "iterations": i,
                "seconds": i as f64 * 1e-6,
                "nash_conv": 1.0 / (i as f64).sqrt(),
                "exploitability": 0.5 / (i as f64).sqrt(),
                "nodes": 3,
            })
        })
        .collect();
    std::fs::write(&file, long.to_string()).unwrap();
    let started = std::time::Instant::now();
    let (code, _, err) = report(&dir, &out, &[]);
    assert_eq!(code, 0, "{err}");
    let took = started.elapsed().as_secs_f64();
    assert!(took < 30.0, "{took} s");
    for axis in ["iterations", "seconds"] {
        let svg = dir.join(format!("figures/benchmarks_brps_{axis}.svg"));
        let bytes = std::fs::metadata(&svg).unwrap().len();
        assert!(bytes < 200_000, "{axis}: {bytes} bytes");
    }
    let md = std::fs::read_to_string(&out).unwrap();
    assert!(md.lines().count() < 200, "{} lines", md.lines().count());
    assert!(md.contains("| 300,000 |"), "the last checkpoint is kept");
    let _ = std::fs::remove_dir_all(&dir);
}
