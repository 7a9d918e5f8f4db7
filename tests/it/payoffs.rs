//! Payoffs of any magnitude the engine accepts: a search terminates with finite
//! results (or the input is refused), the exact solver's gap measures the strategies
//! it returns, and game specs refuse what follows their value.
#![cfg(not(target_arch = "wasm32"))]

use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;

use smcts_dogfight::games::exact::{self, Baseline};
use smcts_dogfight::games::matrix_search::{MatrixSearchResult, config, matrix_search};
use smcts_dogfight::games::searched::{game_search, search_nash_conv};
use smcts_dogfight::games::{ExactGame, GameSpec, GameVisitor};
use smcts_dogfight::lp::{col_guarantee, row_guarantee};
use smcts_dogfight::play::game_search::search_config;
use smcts_dogfight::search::{NoClock, SelectionPolicy};
use smcts_dogfight::{Error, MatrixGame, Tactic};

/// Every selection policy by name.
fn policies() -> Vec<&'static str> {
    SelectionPolicy::ALL.iter().map(|(p, _)| p.name()).collect()
}

/// Runs `f` on its own thread and fails if it has not finished within a minute: the
/// inputs here once spun forever.
fn within_a_minute<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(60))
        .unwrap_or_else(|_| panic!("{what}: no answer within a minute (a hang)"))
}

fn search(rows: &[Vec<f64>], policy: &str, iterations: u64, seed: u64) -> MatrixSearchResult {
    let cfg = config(policy, None, None, "mixed", iterations).unwrap();
    let rows = rows.to_vec();
    within_a_minute(&format!("{policy} on {rows:?}"), move || {
        matrix_search(&rows, &cfg, seed).unwrap()
    })
}

fn assert_finite_result(r: &MatrixSearchResult, what: &str) {
    let probs = r
        .row
        .iter()
        .chain(&r.col)
        .chain(&r.nash_row)
        .chain(&r.nash_col);
    for p in probs {
        assert!(p.is_finite() && (0.0..=1.0).contains(p), "{what}: {r:?}");
    }
    assert!(
        r.exploitability.is_finite() && r.exploitability >= 0.0,
        "{what}: {r:?}"
    );
    assert!(r.value.is_finite(), "{what}: {r:?}");
    for c in &r.path {
        assert!(c.exploitability.is_finite(), "{what}: {c:?}");
    }
}

#[test]
fn thompson_ends_on_payoffs_whose_span_overflows() {
    // Its Gamma sampler once looped forever on the NaN rewards of this game.
    let r = search(&[vec![1e308, -1e308]], "thompson", 10, 0);
    assert_eq!(r.iterations, 10);
    for rows in [
        vec![vec![1e308, -1e308]],
        vec![vec![1e308, -1e308], vec![-1e308, 1e308]],
        vec![vec![9e307, -9e307], vec![-9e307, 9e307]],
        vec![vec![f64::MAX, -f64::MAX], vec![-f64::MAX, f64::MAX]],
    ] {
        for policy in policies() {
            let r = search(&rows, policy, 200, 1);
            assert_finite_result(&r, policy);
        }
    }
}

/// Payoffs scaled by a power of two are the same game to the search: the same draws
/// and strategies bit for bit, the exploitability scaled, whether the scaled span
/// overflows (2^1023), is tiny (2^-1000) or subnormal (2^-1070).
#[test]
fn a_power_of_two_scale_changes_no_strategy() {
    let pennies = [[1.0, -1.0], [-1.0, 1.0]];
    let biased = [[0.0, -0.25, 0.5], [0.25, 0.0, -0.05], [-0.5, 0.05, 0.0]];
    let rows = |m: &[&[f64]], s: f64| -> Vec<Vec<f64>> {
        m.iter()
            .map(|r| r.iter().map(|x| x * s).collect())
            .collect()
    };
    let pennies: Vec<&[f64]> = pennies.iter().map(|r| &r[..]).collect();
    let biased: Vec<&[f64]> = biased.iter().map(|r| &r[..]).collect();
    // Subnormal scaled payoffs are exact for pennies only.
    let cases = [
        (
            &pennies,
            vec![
                2f64.powi(1023),
                2f64.powi(-1000),
                2f64.powi(-1000) * 2f64.powi(-70),
            ],
        ),
        (&biased, vec![2f64.powi(1023), 2f64.powi(-1000)]),
    ];
    for (m, scales) in cases {
        for policy in policies() {
            let plain = search(&rows(m, 1.0), policy, 2000, 3);
            for &s in &scales {
                let scaled = search(&rows(m, s), policy, 2000, 3);
                assert_eq!(
                    (&scaled.row, &scaled.col),
                    (&plain.row, &plain.col),
                    "{policy} x {s:e}"
                );
                assert_eq!(
                    scaled.exploitability,
                    plain.exploitability * s,
                    "{policy} x {s:e}"
                );
            }
        }
    }
}

fn gains<G: ExactGame>(g: &G, strategy: [Vec<f64>; 2]) -> f64 {
    exact::nash_conv(g, |_| strategy.clone()).unwrap().nash_conv
}

/// The widest gap `max_i (A q)_i - min_j (p^T A)_j` of the root's returned strategies.
fn root_gap(
    m: &MatrixGame,
    s: &exact::ExactSolution<<MatrixGame as smcts_dogfight::SimultaneousGame>::State>,
) -> f64 {
    let root = &s.table[&m.initial_state()];
    let (r, c) = (m.rows(), m.cols());
    col_guarantee(m.payoff(), r, c, &root.solution.col)
        - row_guarantee(m.payoff(), r, c, &root.solution.row)
}

#[test]
fn a_nearly_tied_saddle_is_solved_exactly() {
    let m = MatrixGame::new(&[vec![1e12, 1.0], vec![1.0, 0.0]]).unwrap();
    let s = exact::solve(&m).unwrap();
    let root = &s.table[&m.initial_state()];
    assert_eq!(
        (&root.solution.row[..], &root.solution.col[..]),
        (&[1.0, 0.0][..], &[0.0, 1.0][..]),
        "{root:?}"
    );
    assert_eq!(s.value, 1.0);
    assert_eq!(s.max_gap, 0.0);
    let solved = exact::nash_conv(&m, exact::solved(&m, &s))
        .unwrap()
        .nash_conv;
    assert_eq!(solved, 0.0);
}

#[test]
fn tiny_payoffs_are_no_saddle() {
    let t = 1e-300;
    let m = MatrixGame::new(&[vec![t, -t], vec![-t, t]]).unwrap();
    let s = exact::solve(&m).unwrap();
    assert_eq!(s.no_saddle_per_depth, [1]);
    let root = &s.table[&m.initial_state()];
    let half = |p: &[f64]| p.iter().all(|x| (x - 0.5).abs() < 1e-12);
    assert!(
        half(&root.solution.row) && half(&root.solution.col),
        "{root:?}"
    );
    assert!(s.value.abs() < 1e-310, "{}", s.value);
    assert!(
        s.max_gap >= root_gap(&m, &s),
        "{} {}",
        s.max_gap,
        root_gap(&m, &s)
    );
    // Subnormal entries too: (2/5, 3/5) each, value t / 5 (rounded to 0 or t).
    let t = 5e-324;
    let m = MatrixGame::new(&[vec![2.0 * t, -t], vec![-t, t]]).unwrap();
    let s = exact::solve(&m).unwrap();
    let root = &s.table[&m.initial_state()];
    assert!(
        (root.solution.row[0] - 0.4).abs() < 1e-12 && (root.solution.col[0] - 0.4).abs() < 1e-12,
        "{root:?}"
    );
    assert!(s.value.abs() <= t, "{}", s.value);
    assert!(s.max_gap >= root_gap(&m, &s));
}

struct Measure(&'static str);
impl GameVisitor for Measure {
    type Output = Result<[f64; 4], Error>;
    fn visit<G: ExactGame>(self, g: &G) -> Self::Output {
        let cfg = search_config("policy", self.0)?;
        let mut s = game_search(g, &cfg, 5)?;
        s.complete(&NoClock)?;
        let nc = search_nash_conv(&s)?;
        let sol = exact::solve(g)?;
        Ok([
            nc.nash_conv,
            sol.value,
            sol.max_gap,
            Baseline::First.nash_conv(g)?.nash_conv,
        ])
    }
}

#[test]
fn game_specs_measure_large_payoffs_or_refuse_them() {
    for spec in [
        "matrix:[[9e307,0],[0,9e307]]",
        "matrix:[[1e308,1.7e308],[1.5e308,1e308]]",
        "matrix:[[-1e308,-1.7e308],[-1.5e308,-1e308]]",
    ] {
        let g: GameSpec = spec.parse().unwrap();
        for policy in policies() {
            let text: &'static str = format!("smcts:policy={policy},iterations=200").leak();
            let g = g.clone();
            let r = within_a_minute(spec, move || g.visit(Measure(text))).unwrap();
            assert!(r.iter().all(|x| x.is_finite()), "{spec} {policy}: {r:?}");
        }
    }
    // A span beyond the largest number would make NashConv itself overflow.
    for spec in [
        "matrix:[[1e308,-1e308],[-1e308,1e308]]",
        "matrix:[[9e307,-9e307],[-9e307,9e307]]",
    ] {
        let e = spec.parse::<GameSpec>().unwrap_err().to_string();
        assert!(
            e.contains("game.matrix") && e.contains("span"),
            "{spec}: {e}"
        );
    }
}

#[test]
fn a_game_spec_refuses_what_follows_its_value() {
    for spec in [
        "matrix:[[1,-1],[-1,1]]garbage",
        "matrix:[[1]],x=1",
        "matrix:[[1]] [[2]]",
    ] {
        assert!(spec.parse::<GameSpec>().is_err(), "{spec} accepted");
    }
    assert!("matrix:[[1]]  ".parse::<GameSpec>().is_ok());
}

#[test]
fn a_repeated_key_is_refused_everywhere_with_its_name() {
    for tactic in [
        "smcts:iterations=5,iterations=6",
        "smcts:policy=exp3,explore=0.1,exploration=0.2",
        "smcts:ITERATIONS=5,iterations=5",
    ] {
        let e = tactic.parse::<Tactic>().unwrap_err().to_string();
        assert!(e.contains("more than once"), "{tactic}: {e}");
        assert!(
            e.contains("iterations") || e.contains("explor"),
            "{tactic}: {e}"
        );
    }
    let e = search_config("policy", "smcts:iterations=5,iterations=6")
        .unwrap_err()
        .to_string();
    assert!(e.contains("more than once"), "{e}");
    // A JS tactic object: two spellings of one key.
    let e = smcts_dogfight::api::tactic(r#"{"kind":"smcts","timeMs":5,"time-ms":6}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("more than once") && e.contains("time"), "{e}");
    assert!(smcts_dogfight::api::tactic(r#"{"kind":"smcts","timeMs":5}"#).is_ok());
    let e = "oshi-zumo:coins=5,coins=6"
        .parse::<GameSpec>()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("game.coins") && e.contains("more than once"),
        "{e}"
    );
}

#[test]
fn errors_quote_a_bounded_excerpt_of_huge_input() {
    let huge = "x".repeat(10_000_000);
    let texts = [
        format!("{huge}:coins=1"),
        format!("oshi-zumo:{huge}=1"),
        format!("oshi-zumo:coins={huge}"),
        format!("oshi-zumo:{huge}"),
        format!("matrix:[[1]]{huge}"),
        format!("matrix:[[\"{huge}\"]]"),
        format!("goofspiel:order={huge}"),
    ];
    // Short, and saying so where it quotes the input.
    let bounded = |e: &str| e.len() < 1000 && (e.contains("cut") || !e.contains(&huge[..40]));
    for t in &texts {
        let e = t.parse::<GameSpec>().unwrap_err().to_string();
        assert!(bounded(&e), "{}: {}", &t[..20], &e[..e.len().min(300)]);
    }
    for t in [
        format!("smcts:{huge}=1"),
        format!("smcts:iterations={huge}"),
        huge.clone(),
    ] {
        let e = t.parse::<Tactic>().unwrap_err().to_string();
        assert!(bounded(&e), "{}", &e[..e.len().min(300)]);
    }
}

#[test]
fn a_game_without_options_says_so() {
    let e = "brps:x=1".parse::<GameSpec>().unwrap_err().to_string();
    assert!(!e.contains("one of the options "), "{e}");
    assert!(e.contains("no options"), "{e}");
}

/// A payoff of any magnitude: zero, subnormal, tiny, ordinary, huge, the largest,
/// either sign, drawn log-uniformly over the whole range of f64.
fn payoff() -> impl Strategy<Value = f64> {
    let magnitude = prop_oneof![
        1 => Just(0.0),
        1 => Just(5e-324),
        1 => Just(1e-300),
        1 => Just(1.0),
        1 => Just(1e300),
        1 => Just(9e307),
        1 => Just(f64::MAX),
        6 => (-1074.0f64..=1023.99).prop_map(f64::exp2),
    ];
    (magnitude, any::<bool>()).prop_map(|(x, neg)| if neg { -x } else { x })
}

/// A matrix of 1 to 4 by 1 to 4 payoffs, sometimes near-tied: entries a base plus a
/// few ulps.
fn matrix() -> impl Strategy<Value = Vec<Vec<f64>>> {
    (1usize..=4, 1usize..=4).prop_flat_map(|(m, n)| {
        prop_oneof![
            3 => proptest::collection::vec(proptest::collection::vec(payoff(), n), m),
            1 => (payoff(), proptest::collection::vec(proptest::collection::vec(-2i32..=2, n), m))
                .prop_map(|(base, ulps)| {
                    ulps.iter()
                        .map(|r| r.iter().map(|&u| near(base, u)).collect())
                        .collect()
                }),
        ]
    })
}

/// `x` moved by `ulps` units in the last place (staying finite).
fn near(x: f64, ulps: i32) -> f64 {
    let bits = x.abs().to_bits() as i64 + i64::from(ulps);
    let y = f64::from_bits(bits.max(0) as u64).copysign(x);
    if y.is_finite() { y } else { x }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn every_policy_ends_with_finite_output(rows in matrix(), seed in 0u64..1000) {
        for policy in policies() {
            let r = search(&rows, policy, 60, seed);
            assert_finite_result(&r, policy);
        }
    }

    #[test]
    fn the_exact_solution_is_finite_and_its_gap_measures_its_strategies(rows in matrix()) {
        let m = MatrixGame::new(&rows).unwrap();
        let span_fits = (m.payoff().iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - m.payoff().iter().copied().fold(f64::INFINITY, f64::min))
        .is_finite();
        let s = exact::solve(&m).unwrap();
        let root = &s.table[&m.initial_state()];
        prop_assert!(s.value.is_finite() && s.max_gap.is_finite() && s.max_gap >= 0.0);
        for p in root.solution.row.iter().chain(&root.solution.col) {
            prop_assert!(p.is_finite() && (0.0..=1.0).contains(p));
        }
        let gap = root_gap(&m, &s);
        prop_assert!(gap <= s.max_gap, "{} > {}: {:?}", gap, s.max_gap, root);
        let (lo, hi) = (row_guarantee(m.payoff(), m.rows(), m.cols(), &root.solution.row),
            col_guarantee(m.payoff(), m.rows(), m.cols(), &root.solution.col));
        // The value lies in what the strategies guarantee, up to the guarantees' own
        // round-off (subnormal products round to whole multiples of 5e-324).
        let slack = 1e-12 * m.payoff().iter().fold(0.0f64, |s, x| s.max(x.abs())) + 2e-323;
        prop_assert!(lo - slack <= s.value && s.value <= hi + slack, "{} not in [{}, {}]", s.value, lo, hi);
        if span_fits {
            let nc = gains(&m, [root.solution.row.clone(), root.solution.col.clone()]);
            prop_assert!(nc.is_finite() && nc <= s.max_gap * (1.0 + 1e-9), "{} {}", nc, s.max_gap);
            let solver = smcts_dogfight::solver::solve_rows(&rows).unwrap();
            prop_assert!(solver.value.is_finite());
        }
    }
}
