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

/// A summary of `games` games with `w1` and `w2` wins (no win times): what a study of
/// those counts reports.
fn counts(w1: u64, w2: u64, games: u64) -> smcts_dogfight::study::Summary {
    use smcts_dogfight::study::{Intervals, Summary};
    let frac = |k: u64| k as f64 / games as f64;
    let d = games - w1 - w2;
    Summary {
        games,
        wins1: w1,
        wins2: w2,
        draws: d,
        p_w1: frac(w1),
        p_w2: frac(w2),
        p_d: frac(d),
        ci: Intervals {
            p_w1: wilson(w1, games),
            p_w2: wilson(w2, games),
            p_d: wilson(d, games),
        },
        mean_win_time1: None,
        mean_win_time2: None,
        mean_win_time: None,
        decisions: 0,
    }
}

#[test]
fn the_papers_verdicts_follow_the_rule_on_the_measured_intervals() {
    use smcts_dogfight::study::Verdict::{Agrees, Differs};
    let sub = TerminalCheck::Substep;
    let dec = TerminalCheck::Decision;
    let i = counts(11, 13, 100);
    // (case, check, aircraft 1's wins, aircraft 2's, games, Case I of the run, verdict)
    let edge = (1..100).find(|&k| wilson(k, 100)[1] >= 0.70).unwrap();
    let table = [
        // Case III: the paper's 70% inside aircraft 1's interval, or not (the page's 90
        // of 100; the interval's very edge still agrees, just outside does not).
        (Case::III, sub, 90, 4, 100, None, Differs),
        (Case::III, sub, 70, 4, 100, None, Agrees),
        (Case::III, sub, edge, 0, 100, None, Agrees),
        (Case::III, sub, edge - 1, 0, 100, None, Differs),
        (Case::III, dec, 530, 4, 1000, None, Differs),
        // Case II against Case I of the run (the page's 57% against 11%); red winning
        // significantly more than in Case I differs too.
        (Case::II, sub, 57, 4, 100, Some(&i), Differs),
        (Case::II, sub, 14, 5, 100, Some(&i), Agrees),
        (Case::II, sub, 10, 40, 100, Some(&i), Differs),
        // Without Case I: one half, the most either aircraft wins in Case I.
        (Case::II, sub, 540, 46, 1000, None, Differs),
        (Case::II, sub, 40, 4, 100, None, Agrees),
        // Case I: the two aircraft's intervals overlap, or not.
        (Case::I, sub, 11, 13, 100, None, Agrees),
        (Case::I, sub, 30, 5, 100, None, Differs),
        // Case IV: aircraft 1's losses against Case I's, or one half.
        (Case::IV, sub, 44, 8, 100, Some(&i), Agrees),
        (Case::IV, sub, 10, 45, 100, Some(&i), Differs),
        (Case::IV, sub, 10, 70, 100, None, Differs),
    ];
    for (case, check, w1, w2, n, base, want) in table {
        let v = case.compare(check, &counts(w1, w2, n), base);
        assert_eq!(
            v.verdict, want,
            "{case:?} {check:?} {w1}/{w2} of {n}: {v:?}"
        );
    }

    // The texts: what was measured and why it differs.
    let iii = Case::III.compare(sub, &counts(90, 4, 100), None);
    assert!(
        iii.measured.contains("90.0% (82.6\u{2013}94.5%)"),
        "{}",
        iii.measured
    );
    assert!(iii.claim.contains("70%"), "{}", iii.claim);
    assert!(
        iii.reason.contains("between maneuvers") && iii.reason.contains("substep"),
        "{}",
        iii.reason
    );
    let low = Case::III.compare(dec, &counts(530, 4, 1000), None);
    assert!(
        low.reason.contains("between maneuvers only"),
        "{}",
        low.reason
    );
    let odd = Case::III.compare(dec, &counts(900, 4, 1000), None);
    assert!(odd.reason.contains("does not explain"), "{}", odd.reason);
    let ii = Case::II.compare(sub, &counts(57, 4, 100), Some(&i));
    assert!(
        ii.reason.contains("M_tree = 9") && ii.reason.contains("exploits MG"),
        "{}",
        ii.reason
    );
    assert!(
        ii.measured.contains("Case I: blue 11.0%"),
        "{}",
        ii.measured
    );
    assert_eq!(ii.doc, "docs/results.md#case-ii-smcts-m-exploits-mg");
    let alone = Case::II.compare(sub, &counts(40, 4, 100), None);
    assert!(
        alone.reason.contains("Cases I\u{2013}IV"),
        "{}",
        alone.reason
    );
    assert!(!alone.measured.contains("Case I"), "{}", alone.measured);
    let skew = Case::I.compare(sub, &counts(30, 5, 100), None);
    assert!(skew.reason.contains("do not overlap"), "{}", skew.reason);

    // Every comparison names its case and the paper's own words.
    for c in Case::ALL {
        let v = c.compare(sub, &counts(10, 10, 100), Some(&i));
        assert_eq!((v.case, v.finding), (c.name(), c.paper_finding()));
        assert!(!v.reason.is_empty() && !v.claim.is_empty());
    }
}

#[test]
fn a_study_is_known_as_its_case_only_when_it_is_one() {
    for c in Case::ALL {
        for check in [TerminalCheck::Substep, TerminalCheck::Decision] {
            assert_eq!(Case::of(&c.config(12, 5, check)), Some(c));
        }
    }
    let mut ii = Case::II.config(12, 5, TerminalCheck::Substep);
    assert_eq!(
        Case::of(&custom(Tactic::Mg, Tactic::Mg, 12, 5)),
        Some(Case::I)
    );
    ii.k_game = 30;
    assert_eq!(
        Case::of(&ii),
        None,
        "a case with another K_game is a custom study"
    );
    assert_eq!(Case::of(&custom(Tactic::MgK(2), Tactic::Mg, 12, 5)), None);
}

/// GitHub's anchor of a Markdown heading: lower case, spaces to hyphens, other
/// punctuation dropped.
fn github_anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

#[test]
fn every_verdicts_reason_is_short_and_its_link_a_heading_of_its_document() {
    let root = env!("CARGO_MANIFEST_DIR");
    let i = counts(11, 13, 100);
    let mut docs = std::collections::BTreeSet::new();
    for c in Case::ALL {
        for s in [counts(90, 4, 100), counts(10, 10, 100), counts(30, 60, 100)] {
            for base in [None, Some(&i)] {
                for check in [TerminalCheck::Substep, TerminalCheck::Decision] {
                    let v = c.compare(check, &s, base);
                    // The reason is one or two sentences.
                    let sentences = v.reason.matches(". ").count() + 1;
                    assert!(
                        sentences <= 2 && v.reason.ends_with('.'),
                        "{c:?}: {}",
                        v.reason
                    );
                    docs.insert(v.doc);
                }
            }
        }
    }
    assert!(docs.len() >= 3, "{docs:?}");
    for doc in docs {
        let (path, anchor) = doc.split_once('#').expect("a link with an anchor");
        let text = std::fs::read_to_string(format!("{root}/{path}")).unwrap();
        let anchors: Vec<String> = text
            .lines()
            .filter_map(|l| {
                l.trim_start_matches('#')
                    .strip_prefix(' ')
                    .filter(|_| l.starts_with('#'))
            })
            .map(github_anchor)
            .collect();
        assert!(
            anchors.iter().any(|a| a == anchor),
            "{doc}: no heading with that anchor in {path}"
        );
        // The discussion file the generator reads has the heading too.
        let discussion =
            std::fs::read_to_string(format!("{root}/docs/results-discussion.md")).unwrap();
        assert!(
            discussion.lines().any(
                |l| l.starts_with("####") && github_anchor(l.trim_start_matches('#')) == anchor
            ),
            "{anchor}: not a heading of docs/results-discussion.md (a rerun of the results would drop it)"
        );
    }
}

#[test]
fn the_pages_default_four_cases_set_case_ii_and_iii_apart_from_the_paper() {
    // 100 games a case from the page's default seed, substep checks: the numbers the
    // page showed with no word beside them (Case I 11%, Case II 57%, Case III 90%).
    use smcts_dogfight::study::Verdict::Differs;
    let sub = TerminalCheck::Substep;
    let play = |c: Case| {
        let cfg = c.config(100, 1, sub);
        let g = cfg.validate().unwrap();
        let rows: Vec<_> = (0..100u32)
            .into_par_iter()
            .map(|k| play_game(&cfg, &g, k).unwrap())
            .collect();
        summarize(&rows)
    };
    let i = play(Case::I);
    let ii = Case::II.compare(sub, &play(Case::II), Some(&i));
    let iii = Case::III.compare(sub, &play(Case::III), None);
    assert_eq!(ii.verdict, Differs, "{ii:?}");
    assert!(ii.reason.contains("exploits MG"), "{}", ii.reason);
    assert_eq!(iii.verdict, Differs, "{iii:?}");
    assert!(
        iii.reason.contains("between the two check modes"),
        "{}",
        iii.reason
    );
}
