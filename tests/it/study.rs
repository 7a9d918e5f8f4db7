//! Monte Carlo studies: symmetry, determinism across threads and shards, CSV/JSON
//! round trips, Wilson intervals, and the direction of the paper's findings.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::HashMap;

use rayon::prelude::*;
use smcts_dogfight::rules::TerminalCheck;
use smcts_dogfight::runner::Outcome;
use smcts_dogfight::study::{
    Case, Partial, StudyConfig, from_csv, merge, play_game, run_range, summarize, swap_outcome,
    to_csv, wilson,
};
use smcts_dogfight::{AircraftParams, Rules, Tactic};

fn custom(p1: Tactic, p2: Tactic, games: u32, seed: u64) -> StudyConfig {
    StudyConfig {
        aircraft: [AircraftParams::PAPER; 2],
        rules: Rules::PAPER,
        tactics: [p1, p2],
        initial: Default::default(),
        k_game: 70,
        games,
        seed,
    }
}

#[test]
fn wilson_intervals_match_known_values() {
    // Reference values (Wilson 1927; e.g. Newcombe 1998, Table I / standard calculators).
    let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 5e-5 && (a[1] - b[1]).abs() < 5e-5;
    assert!(close(wilson(0, 10), [0.0, 0.2775]), "{:?}", wilson(0, 10));
    assert!(
        close(wilson(5, 10), [0.2366, 0.7634]),
        "{:?}",
        wilson(5, 10)
    );
    assert!(close(wilson(10, 10), [0.7225, 1.0]), "{:?}", wilson(10, 10));
    assert!(
        close(wilson(81, 263), [0.2553, 0.3662]),
        "{:?}",
        wilson(81, 263)
    );
    assert!(
        close(wilson(15, 148), [0.0624, 0.1605]),
        "{:?}",
        wilson(15, 148)
    );
    assert_eq!(wilson(0, 0), [0.0, 1.0]);
    // Symmetric: k of n and n - k of n mirror each other.
    let (a, b) = (wilson(7, 30), wilson(23, 30));
    assert!((a[0] - (1.0 - b[1])).abs() < 1e-12 && (a[1] - (1.0 - b[0])).abs() < 1e-12);
}

#[test]
fn swapped_games_mirror_each_other_with_deterministic_tactics() {
    // Identical deterministic tactics and aircraft: the swapped replay of a draw is the
    // same engagement with the roles exchanged, so its outcome is the negation.
    for tactic in [Tactic::Hold, Tactic::Greedy] {
        let cfg = custom(tactic, tactic, 200, 5);
        let results = run_range(&cfg, 0, cfg.games).unwrap();
        let mut wins = 0;
        for pair in results.chunks(2) {
            let (a, b) = (&pair[0], &pair[1]);
            assert_eq!(
                (a.draw, a.swapped, b.draw, b.swapped),
                (b.draw, false, a.draw, true)
            );
            assert_eq!(b.initial, [a.initial[1], a.initial[0]]);
            assert_eq!(
                b.outcome,
                swap_outcome(a.outcome),
                "{tactic:?} draw {}",
                a.draw
            );
            assert_eq!(a.win_time, b.win_time);
            assert_eq!(a.maneuvers, b.maneuvers);
            wins += usize::from(a.outcome != Outcome::Draw);
        }
        assert!(wins > 5, "{tactic:?}: the test must see wins, saw {wins}");
        let s = summarize(&results);
        assert_eq!(s.wins1, s.wins2, "perfect symmetry");
    }
}

#[test]
fn results_do_not_depend_on_threads_order_or_shards() {
    let cfg = Case::II.config(24, 9, TerminalCheck::Substep);
    let serial = run_range(&cfg, 0, cfg.games).unwrap();
    // Two threads, games in any order.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let game = cfg.validate().unwrap();
    let parallel: Vec<_> = pool.install(|| {
        (0..cfg.games)
            .into_par_iter()
            .rev()
            .map(|g| play_game(&cfg, &game, g).unwrap())
            .collect()
    });
    let mut parallel = parallel;
    parallel.sort_by_key(|r| r.index);
    assert_eq!(serial, parallel);
    // Shards of 3, merged in any order.
    let mut parts: Vec<Partial> = (1..=3)
        .map(|k| {
            let (from, to) = cfg.shard(k, 3).unwrap();
            Partial::new(&cfg, [from, to], &run_range(&cfg, from, to).unwrap()).unwrap()
        })
        .collect();
    parts.reverse();
    let (merged_cfg, merged) = merge(&parts).unwrap();
    assert_eq!(merged_cfg, cfg);
    assert_eq!(merged, serial);
    assert_eq!(summarize(&merged), summarize(&serial));
    // A missing or duplicated shard is refused with a clear message.
    let e = merge(&parts[..2]).unwrap_err().to_string();
    assert!(e.contains("missing"), "{e}");
    let mut dup = parts.clone();
    dup.push(parts[0].clone());
    assert!(merge(&dup).unwrap_err().to_string().contains("overlap"));
    // Every row is checked: its start is recomputed, its checksum must match, and a
    // format without checksums is refused.
    let refused = |edit: &dyn Fn(&mut Vec<Partial>), word: &str| {
        let mut p = parts.clone();
        edit(&mut p);
        let e = merge(&p).unwrap_err().to_string();
        assert!(e.contains(word), "{e} lacks {word:?}");
    };
    refused(
        &|p| p[1].results[0].result.initial[0].x += 0.1,
        "initial states",
    );
    refused(&|p| p[1].results[0].check = "0".repeat(16), "checksum");
    refused(&|p| p[2].version = 2, "no row checksums");
    let mut other = parts.clone();
    other[0].config.seed += 1;
    assert!(
        merge(&other)
            .unwrap_err()
            .to_string()
            .contains("different study")
    );
    // Shards cover everything, disjointly, for awkward sizes.
    for (games, n) in [(7u32, 3u32), (100, 7), (1, 4)] {
        let c = custom(Tactic::Hold, Tactic::Hold, games, 0);
        let mut next = 0;
        for k in 1..=n {
            let (a, b) = c.shard(k, n).unwrap();
            assert_eq!(a, next);
            next = b;
        }
        assert_eq!(next, games);
    }
    assert!(cfg.shard(0, 3).is_err() && cfg.shard(4, 3).is_err());
}

#[test]
fn csv_and_json_round_trip() {
    let cfg = custom(Tactic::Mg, Tactic::Random, 16, 3);
    let results = run_range(&cfg, 0, cfg.games).unwrap();
    let back = from_csv(&to_csv(&results)).unwrap();
    assert_eq!(back, results);
    let part = Partial::new(&cfg, [0, 16], &results).unwrap();
    let text = serde_json::to_string(&part).unwrap();
    let again: Partial = serde_json::from_str(&text).unwrap();
    assert_eq!(again, part);
    // Search tactics survive the JSON round trip too.
    let cfg2 = Case::III.config(10, 1, TerminalCheck::Decision);
    let text = serde_json::to_string(&cfg2).unwrap();
    assert_eq!(serde_json::from_str::<StudyConfig>(&text).unwrap(), cfg2);
    assert!(from_csv("nonsense\n1,2").is_err());
    let mut bad = to_csv(&results);
    bad.push_str("1,2,3\n");
    assert!(
        from_csv(&bad)
            .unwrap_err()
            .to_string()
            .contains("16 comma-separated fields")
    );
}

#[test]
fn case_presets_are_the_paper_table() {
    let ii = Case::II.config(100, 0, TerminalCheck::Substep);
    assert_eq!(ii.tactics[1], Tactic::Mg);
    assert_eq!(ii.tactics[0], "smcts-m".parse::<Tactic>().unwrap());
    let iii = Case::III.config(100, 0, TerminalCheck::Substep);
    assert!((iii.aircraft[1].roll_rate.to_degrees() - 22.5).abs() < 1e-12);
    assert_eq!(iii.aircraft[0], AircraftParams::PAPER);
    let iv = Case::IV.config(100, 0, TerminalCheck::Substep);
    assert!((iv.aircraft[0].roll_rate.to_degrees() - 22.5).abs() < 1e-12);
    assert_eq!("iii".parse::<Case>().unwrap(), Case::III);
    assert!("V".parse::<Case>().is_err());
    let e = StudyConfig {
        games: 0,
        ..ii.clone()
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(e.contains("games"), "{e}");
}

#[test]
fn direction_of_the_papers_findings_case_i_and_iii() {
    // Case I (MG vs MG, identical aircraft): by symmetry neither aircraft is better; the
    // interval of the difference of the win counts must include 0.
    let n = 400;
    let i = summarize(&run_range(&Case::I.config(n, 1, TerminalCheck::Substep), 0, n).unwrap());
    let diff = i.p_w1 - i.p_w2;
    // Standard error of P_w1 - P_w2 for a multinomial: sqrt((p1 + p2 - (p1 - p2)^2) / n).
    let se = ((i.p_w1 + i.p_w2 - diff * diff) / n as f64).sqrt();
    assert!(diff.abs() < 2.5 * se, "Case I asymmetric: {i:?}");
    // Case III (SMCTS-M vs MG, aircraft 2 rolls at half the rate): aircraft 1 wins far
    // more often than it loses, with intervals that do not overlap.
    let n = 200;
    let iii = summarize(&run_range(&Case::III.config(n, 1, TerminalCheck::Substep), 0, n).unwrap());
    assert!(iii.ci.p_w1[0] > iii.ci.p_w2[1], "Case III: {iii:?}");
    let mut counts = HashMap::new();
    counts.insert("I", i);
    counts.insert("III", iii);
    eprintln!("{counts:#?}");
}
