#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]
//! Tests of the matrix-game solver: hand-solved games, error cases, a bulk
//! comparison with microlp as an independent LP oracle, and properties.
//!
//! Optimality is checked without trusting the solver: for any strategies
//! `p`, `q`, `min_j (p^T A)_j <= value* <= max_i (A q)_i`, so a returned
//! value that both returned strategies guarantee to within 1e-9 is the game's
//! value to within 1e-9. The guarantees are computed here independently of
//! the crate's own `row_guarantee` / `col_guarantee` (which are tested too).

use microlp::{ComparisonOp, OptimizationDirection, Problem, SolveOptions};
use proptest::prelude::*;
use smcts_dogfight::solver::{
    MAX_ACTIONS, NonFinite, Solution, SolverError, Strategy as Mixed, check_rows, col_guarantee,
    row_guarantee, solve, solve_3x3, solve_rows,
};

/// Accuracy asked of the solver, relative to `max(1, max |entry|)`.
const TOL: f64 = 1e-9;

use crate::common::splitmix::SplitMix64;

/// A game's number of rows or columns: 1 to [`MAX_ACTIONS`].
fn size(rng: &mut SplitMix64) -> usize {
    rng.int(1, MAX_ACTIONS as i64) as usize
}

fn scale_of(a: &[f64]) -> f64 {
    a.iter().fold(1.0_f64, |s, x| s.max(x.abs()))
}

/// Independent `min_j sum_i p_i a_ij`.
fn guaranteed_by_row(a: &[f64], m: usize, n: usize, p: &[f64]) -> f64 {
    (0..n)
        .map(|j| (0..m).map(|i| p[i] * a[i * n + j]).sum::<f64>())
        .fold(f64::INFINITY, f64::min)
}

/// Independent `max_i sum_j a_ij q_j`.
fn guaranteed_by_col(a: &[f64], m: usize, n: usize, q: &[f64]) -> f64 {
    (0..m)
        .map(|i| (0..n).map(|j| a[i * n + j] * q[j]).sum::<f64>())
        .fold(f64::NEG_INFINITY, f64::max)
}

fn assert_distribution(s: &Mixed, len: usize, what: &str) {
    assert_eq!(s.len(), len, "{what}: wrong length");
    assert_eq!(s.as_slice().len(), len);
    for (i, &x) in s.as_slice().iter().enumerate() {
        assert!((0.0..=1.0).contains(&x), "{what}: probability [{i}] = {x}");
    }
    let sum: f64 = s.as_slice().iter().sum();
    assert!((sum - 1.0).abs() <= 1e-12, "{what}: sum {sum}");
}

/// Feasibility and optimality of a solution, proved by its own strategies.
fn assert_optimal(a: &[f64], m: usize, n: usize, sol: &Solution) {
    assert!(sol.value.is_finite(), "value {}", sol.value);
    assert_distribution(&sol.row, m, "row strategy");
    assert_distribution(&sol.col, n, "col strategy");
    // Payoffs near f64::MAX would overflow the sums: check on a copy scaled
    // by a power of two (exact) to magnitude <= 1 when the entries are huge.
    let shrink = if scale_of(a) > 1e300 {
        2f64.powi(-1024 + 53)
    } else {
        1.0
    };
    let a: Vec<f64> = a.iter().map(|x| x * shrink).collect();
    let value = sol.value * shrink;
    let scale = scale_of(&a);
    let rg = guaranteed_by_row(&a, m, n, sol.row.as_slice());
    let cg = guaranteed_by_col(&a, m, n, sol.col.as_slice());
    assert!(
        rg >= value - TOL * scale,
        "row strategy guarantees {rg} < value {} for {a:?} ({m}x{n}), sol {sol:?}",
        sol.value
    );
    assert!(
        cg <= value + TOL * scale,
        "col strategy concedes {cg} > value {} for {a:?} ({m}x{n}), sol {sol:?}",
        sol.value
    );
}

/// The game's value by microlp: max v s.t. p^T A >= v 1, sum p = 1, p >= 0,
/// and the feasibility tolerance microlp needed.
///
/// microlp wants the coefficients of a constraint within about 1e6 of each
/// other (an entry of 1e-11 next to 2 makes it fail), so it is given the
/// game mapped affinely onto [1, 2], which has the same optimal strategies,
/// and the value is mapped back. Its feasibility tolerance goes down from
/// the default 1e-7, with which nearly degenerate games come back up to 4e-8
/// off, to the smallest it takes, 1e-10; on some nearly degenerate games it
/// then fails ("did not reach a verified optimum"), so it is retried with
/// 3e-10 and 1e-9. Its answer can be off by a few times its tolerance (seen:
/// 3.5e-10 at 3e-10, outside the bracket that the games' pure strategies
/// already prove).
fn oracle_value(a: &[f64], m: usize, n: usize) -> (f64, f64) {
    let lo = a.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if hi == lo {
        return (lo, 0.0);
    }
    let range = hi - lo;
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let v = lp.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY));
    let p: Vec<_> = (0..m).map(|_| lp.add_var(0.0, (0.0, 1.0))).collect();
    for j in 0..n {
        let mut terms: Vec<_> = (0..m)
            .map(|i| (p[i], 1.0 + (a[i * n + j] - lo) / range))
            .collect();
        terms.push((v, -1.0));
        lp.add_constraint(terms, ComparisonOp::Ge, 0.0);
    }
    lp.add_constraint(p.iter().map(|&x| (x, 1.0)), ComparisonOp::Eq, 1.0);
    let mut last_error = None;
    for feasibility in [1e-10, 3e-10, 1e-9] {
        let mut options = SolveOptions::default();
        options.tolerances.feasibility = feasibility;
        match lp.solve_with(options) {
            Ok(outcome) => {
                let v01 = outcome
                    .into_solution()
                    .expect("no time limit was set")
                    .objective();
                return (lo + (v01 - 1.0) * range, feasibility);
            }
            Err(e) => last_error = Some(e),
        }
    }
    panic!("microlp fails on {a:?}: {}", last_error.unwrap());
}

/// Solves and checks against microlp; returns the solution and whether
/// microlp needed a looser tolerance than 1e-10.
fn assert_matches_oracle(a: &[f64], m: usize, n: usize) -> (Solution, bool) {
    let sol = solve(a, m, n).unwrap_or_else(|e| panic!("{e} for {a:?}"));
    assert_optimal(a, m, n, &sol);
    let (want, feasibility) = oracle_value(a, m, n);
    let strict = feasibility <= 1e-10;
    // With its tightest tolerance microlp must agree to 1e-9; when it needed
    // a looser one, its own error (a few times that) is allowed on top.
    let tol = if strict { TOL } else { TOL + 4.0 * feasibility };
    assert!(
        (sol.value - want).abs() <= tol * scale_of(a),
        "value {} but microlp says {want} for {a:?} ({m}x{n})",
        sol.value
    );
    (sol, !strict)
}

fn assert_close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol, "got {got:?}, want {want:?}");
    }
}

// ---------------------------------------------------------------- known games

#[test]
fn rock_paper_scissors() {
    let a = [0.0, -1.0, 1.0, 1.0, 0.0, -1.0, -1.0, 1.0, 0.0];
    let sol = solve(&a, 3, 3).unwrap();
    assert!(sol.value.abs() <= 1e-12, "value {}", sol.value);
    let third = 1.0 / 3.0;
    assert_close(sol.row.as_slice(), &[third; 3], 1e-12);
    assert_close(sol.col.as_slice(), &[third; 3], 1e-12);
    assert_optimal(&a, 3, 3, &sol);
}

/// Biased RPS, a winning scissors pays 2:
/// ```text
///        R   P   S
///   R [  0  -1   2 ]
///   P [  1   0  -1 ]
///   S [ -2   1   0 ]
/// ```
/// The matrix is skew-symmetric, so the value is 0 and p = q. Rows are
/// indifferent against q when -q_P + 2 q_S = q_R - q_S = -2 q_R + q_P = 0,
/// i.e. q_R = q_S and q_P = 2 q_R: q = (1/4, 1/2, 1/4). A skew 3 x 3 matrix
/// of rank 2 has a one-dimensional kernel, so this solution is unique.
#[test]
fn biased_rock_paper_scissors() {
    let a = [0.0, -1.0, 2.0, 1.0, 0.0, -1.0, -2.0, 1.0, 0.0];
    let sol = solve(&a, 3, 3).unwrap();
    assert!(sol.value.abs() <= 1e-12, "value {}", sol.value);
    assert_close(sol.row.as_slice(), &[0.25, 0.5, 0.25], 1e-12);
    assert_close(sol.col.as_slice(), &[0.25, 0.5, 0.25], 1e-12);
    assert_optimal(&a, 3, 3, &sol);
}

/// A biased RPS with nonzero value:
/// ```text
///   [  1  -1   3 ]
///   [  2   0  -1 ]
///   [ -2   2   0 ]
/// ```
/// Column mix making all rows pay v: q1 - q2 + 3 q3 = 2 q1 - q3 = -2 q1 + 2 q2
/// = v. The last two give q3 = 4 q1 - 2 q2, the first two 4 q3 = q1 + q2;
/// hence q2 = 5/3 q1, q3 = 2/3 q1, and sum 1 gives q = (3/10, 1/2, 1/5),
/// v = 2 q1 - q3 = 2/5. Row mix making all columns pay v: p1 + 2 p2 - 2 p3 =
/// -p1 + 2 p3 = 3 p1 - p2 gives p2 = 3/2 p1, p3 = 5/4 p1, so p = (4/15, 2/5,
/// 1/3), and -p1 + 2 p3 = 6/15 = 2/5 agrees. det A = 12 != 0 and both mixes
/// are completely mixed, so the solution is unique (Kaplansky).
#[test]
fn biased_rps_with_nonzero_value() {
    let a = [1.0, -1.0, 3.0, 2.0, 0.0, -1.0, -2.0, 2.0, 0.0];
    let sol = solve(&a, 3, 3).unwrap();
    assert!((sol.value - 0.4).abs() <= 1e-12, "value {}", sol.value);
    assert_close(sol.row.as_slice(), &[4.0 / 15.0, 0.4, 1.0 / 3.0], 1e-12);
    assert_close(sol.col.as_slice(), &[0.3, 0.5, 0.2], 1e-12);
    assert_optimal(&a, 3, 3, &sol);
}

#[test]
fn matching_pennies() {
    let a = [1.0, -1.0, -1.0, 1.0];
    let sol = solve(&a, 2, 2).unwrap();
    assert!(sol.value.abs() <= 1e-12);
    assert_close(sol.row.as_slice(), &[0.5, 0.5], 1e-12);
    assert_close(sol.col.as_slice(), &[0.5, 0.5], 1e-12);
}

/// [[3, -1], [-2, 1]] has no saddle point (maxmin -1 < minmax 1). With
/// D = (a - b) + (d - c) = 7: p0 = (d - c) / D = 3/7, q0 = (d - b) / D = 2/7,
/// v = (ad - bc) / D = 1/7.
#[test]
fn asymmetric_two_by_two() {
    let a = [3.0, -1.0, -2.0, 1.0];
    let sol = solve(&a, 2, 2).unwrap();
    assert!(
        (sol.value - 1.0 / 7.0).abs() <= 1e-12,
        "value {}",
        sol.value
    );
    assert_close(sol.row.as_slice(), &[3.0 / 7.0, 4.0 / 7.0], 1e-12);
    assert_close(sol.col.as_slice(), &[2.0 / 7.0, 5.0 / 7.0], 1e-12);
}

/// Column 2 is strictly dominated by column 0 (4 > 3, 4 > 1, 5 > 0); without
/// it row 2 is strictly dominated by row 0; what is left is [[3, 1], [1, 3]],
/// a symmetric game of value 2 played half and half. No saddle point: maxmin
/// 1 < minmax 3.
#[test]
fn dominance_solvable() {
    let a = [3.0, 1.0, 4.0, 1.0, 3.0, 4.0, 0.0, 0.0, 5.0];
    let sol = solve(&a, 3, 3).unwrap();
    assert!((sol.value - 2.0).abs() <= 1e-12, "value {}", sol.value);
    assert_close(sol.row.as_slice(), &[0.5, 0.5, 0.0], 1e-12);
    assert_close(sol.col.as_slice(), &[0.5, 0.5, 0.0], 1e-12);
    assert_optimal(&a, 3, 3, &sol);
}

/// Row minima 2, 1, 0 and column maxima 5, 2, 7: entry [0][1] = 2 is a saddle
/// point, so the value is exactly 2 with pure strategies.
#[test]
fn saddle_point() {
    let a = [4.0, 2.0, 5.0, 3.0, 1.0, 6.0, 5.0, 0.0, 7.0];
    let sol = solve(&a, 3, 3).unwrap();
    assert_eq!(sol.value, 2.0);
    assert_eq!(sol.row.as_slice(), &[1.0, 0.0, 0.0]);
    assert_eq!(sol.col.as_slice(), &[0.0, 1.0, 0.0]);
}

#[test]
fn constant_matrix() {
    for &(m, n, c) in &[(1, 1, 7.5), (3, 3, -2.25), (9, 9, 0.0), (2, 5, 1e300)] {
        let a = vec![c; m * n];
        let sol = solve(&a, m, n).unwrap();
        assert_eq!(sol.value, c);
        assert_optimal(&a, m, n, &sol);
    }
}

#[test]
fn one_by_n_and_m_by_one() {
    let row = [3.0, -1.0, 2.0, -1.0];
    let sol = solve(&row, 1, 4).unwrap();
    assert_eq!(sol.value, -1.0);
    assert_eq!(sol.row.as_slice(), &[1.0]);
    assert_optimal(&row, 1, 4, &sol);
    assert_eq!(sol.col.as_slice()[0] + sol.col.as_slice()[2], 0.0);

    let col = [3.0, -1.0, 2.0, 3.0];
    let sol = solve(&col, 4, 1).unwrap();
    assert_eq!(sol.value, 3.0);
    assert_eq!(sol.col.as_slice(), &[1.0]);
    assert_optimal(&col, 4, 1, &sol);
    assert_eq!(sol.row.as_slice()[1] + sol.row.as_slice()[2], 0.0);

    let single = [42.0];
    let sol = solve(&single, 1, 1).unwrap();
    assert_eq!(sol.value, 42.0);
}

#[test]
fn degenerate_games() {
    let games: &[(&[f64], usize, usize)] = &[
        // all zero
        (&[0.0; 9], 3, 3),
        // duplicated rows of a matching-pennies game
        (&[1.0, -1.0, 1.0, -1.0, -1.0, 1.0], 3, 2),
        // duplicated columns of RPS
        (
            &[
                0.0, 0.0, -1.0, 1.0, 1.0, 1.0, 0.0, -1.0, -1.0, -1.0, 1.0, 0.0,
            ],
            3,
            4,
        ),
        // ties everywhere, many optimal strategies
        (&[1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0], 3, 3),
        // weakly dominated rows and columns
        (&[1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0], 3, 3),
        // identity: value 1/3, all uniform
        (&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], 3, 3),
        // a 2 x 2 whose only saddle point sits on a tie
        (&[1.0, 1.0, 0.0, 2.0], 2, 2),
    ];
    for &(a, m, n) in games {
        let (_, loose) = assert_matches_oracle(a, m, n);
        assert!(!loose);
    }
    let identity = solve(games[5].0, 3, 3).unwrap();
    assert!((identity.value - 1.0 / 3.0).abs() <= 1e-12);
}

#[test]
fn extreme_magnitudes_stay_exact() {
    let big = f64::MAX;
    let games: &[(&[f64], usize, usize)] = &[
        // hi - lo overflows
        (&[big, -big, -big, big], 2, 2),
        (&[0.0, -big, big, big, 0.0, -big, -big, big, 0.0], 3, 3),
        (&[1e300, -1e300, 3e299, -2e300, 1e300, 0.0], 2, 3),
        (&[1e-300, -1e-300, -1e-300, 1e-300], 2, 2),
        (&[5e-324, 0.0, 0.0, 5e-324], 2, 2),
        (&[1e6 + 1.0, 1e6, 1e6, 1e6 + 1.0], 2, 2),
        (&[1e15, 1e15 + 2.0, 1e15 + 4.0, 1e15], 2, 2),
    ];
    for &(a, m, n) in games {
        let sol = solve(a, m, n).unwrap();
        assert_optimal(a, m, n, &sol);
    }
    let sol = solve(&[big, -big, -big, big], 2, 2).unwrap();
    assert_eq!(sol.value, 0.0);
    let sol = solve(&[1e6 + 1.0, 1e6, 1e6, 1e6 + 1.0], 2, 2).unwrap();
    assert!((sol.value - (1e6 + 0.5)).abs() <= 1e-9);
}

#[test]
fn solve_3x3_and_solve_rows_agree_with_solve() {
    let mut rng = SplitMix64(7);
    for k in 0..2000 {
        let mut g = [[0.0; 3]; 3];
        for row in &mut g {
            for x in row.iter_mut() {
                *x = if k % 2 == 0 {
                    rng.unit() * 2.0 - 1.0
                } else {
                    rng.int(-2, 2) as f64
                };
            }
        }
        let flat: Vec<f64> = g.iter().flatten().copied().collect();
        let base = solve(&flat, 3, 3).unwrap();
        let s3 = solve_3x3(&g).unwrap();
        let rows: Vec<Vec<f64>> = g.iter().map(|r| r.to_vec()).collect();
        let sr = solve_rows(&rows).unwrap();
        // Same bits, not just close.
        assert_eq!(base.value.to_bits(), s3.value.to_bits());
        assert_eq!(base, s3);
        assert_eq!(base, sr);
    }
    let rows = vec![vec![1.0, 2.0, 0.0, 5.0], vec![3.0, -1.0, 4.0, 0.5]];
    let flat: Vec<f64> = rows.concat();
    assert_eq!(solve_rows(&rows).unwrap(), solve(&flat, 2, 4).unwrap());
}

#[test]
fn deterministic_bits() {
    let a = [
        0.3, -0.7, 0.11, 0.9, -0.2, 0.05, -0.4, 0.6, 0.0, 0.2, 0.1, -0.3,
    ];
    let first = solve(&a, 3, 4).unwrap();
    for _ in 0..10 {
        let again = solve(&a, 3, 4).unwrap();
        assert_eq!(first.value.to_bits(), again.value.to_bits());
        for (x, y) in first.row.as_slice().iter().zip(again.row.as_slice()) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
        for (x, y) in first.col.as_slice().iter().zip(again.col.as_slice()) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
    }
}

// ------------------------------------------------------------ bulk vs microlp

/// Entry generators that stress different parts of the solver.
fn random_game(rng: &mut SplitMix64, kind: u64) -> (Vec<f64>, usize, usize) {
    let (m, n) = match kind % 4 {
        0 | 1 => (3, 3),
        _ => (size(rng), size(rng)),
    };
    let mut a = vec![0.0; m * n];
    match kind % 6 {
        // continuous
        0 | 1 => a.iter_mut().for_each(|x| *x = rng.unit() * 2.0 - 1.0),
        // small integers: ties and degenerate vertices
        2 => a.iter_mut().for_each(|x| *x = rng.int(-2, 2) as f64),
        3 => a.iter_mut().for_each(|x| *x = rng.int(0, 1) as f64),
        // nearly degenerate: integers plus noise of 1e-13 to 1e-6, where
        // the f64 simplex can meet tiny pivots and needs the fallback
        4 => {
            let noise = 10f64.powi(-rng.int(6, 13) as i32);
            a.iter_mut()
                .for_each(|x| *x = rng.int(-2, 2) as f64 + (rng.unit() - 0.5) * noise)
        }
        // shifted and scaled
        _ => {
            let scale = 10f64.powi(rng.int(-3, 6) as i32);
            let shift = (rng.unit() - 0.5) * scale * 10.0;
            a.iter_mut()
                .for_each(|x| *x = shift + scale * rng.int(-5, 5) as f64 * 0.5)
        }
    }
    // Duplicated rows or columns in a fifth of the games.
    if kind % 7 < 2 && m > 1 && n > 1 {
        if rng.int(0, 1) == 0 {
            let (src, dst) = (
                rng.int(0, m as i64 - 1) as usize,
                rng.int(0, m as i64 - 1) as usize,
            );
            for j in 0..n {
                a[dst * n + j] = a[src * n + j];
            }
        } else {
            let (src, dst) = (
                rng.int(0, n as i64 - 1) as usize,
                rng.int(0, n as i64 - 1) as usize,
            );
            for i in 0..m {
                a[i * n + dst] = a[i * n + src];
            }
        }
    }
    (a, m, n)
}

#[test]
fn ten_thousand_random_games_match_microlp() {
    let mut rng = SplitMix64(0x5eed_0fd0_9f16);
    let games = 10_500u64;
    let (mut mixed, mut loose) = (0, 0);
    for k in 0..games {
        let (a, m, n) = random_game(&mut rng, k);
        let (sol, needed_loose_oracle) = assert_matches_oracle(&a, m, n);
        if sol.row.as_slice().iter().filter(|&&p| p > 0.0).count() > 1 {
            mixed += 1;
        }
        loose += needed_loose_oracle as u64;
    }
    // The generators must exercise the simplex, not only saddle points.
    assert!(mixed > 3000, "only {mixed} games needed a mixed strategy");
    // The strict 1e-9 comparison must cover nearly all games.
    assert!(loose * 100 < games, "{loose} games needed a loose oracle");
}

// ------------------------------------------------------------------ helpers

#[test]
fn guarantees_of_known_strategies() {
    // [[3, -1], [-2, 1]] against the optimal mixes (3/7, 4/7) and (2/7, 5/7).
    let a = [3.0, -1.0, -2.0, 1.0];
    let p = [3.0 / 7.0, 4.0 / 7.0];
    let q = [2.0 / 7.0, 5.0 / 7.0];
    assert!((row_guarantee(&a, 2, 2, &p) - 1.0 / 7.0).abs() < 1e-15);
    assert!((col_guarantee(&a, 2, 2, &q) - 1.0 / 7.0).abs() < 1e-15);
    // Pure strategies: row 0 guarantees its minimum, column 1 its maximum.
    assert_eq!(row_guarantee(&a, 2, 2, &[1.0, 0.0]), -1.0);
    assert_eq!(col_guarantee(&a, 2, 2, &[0.0, 1.0]), 1.0);
    // Non-square: 1 x 3 and 3 x 1.
    assert_eq!(row_guarantee(&[1.0, 5.0, -2.0], 1, 3, &[1.0]), -2.0);
    assert_eq!(col_guarantee(&[1.0, 5.0, -2.0], 3, 1, &[1.0]), 5.0);
}

#[test]
fn guarantees_match_independent_computation() {
    let mut rng = SplitMix64(99);
    for _ in 0..500 {
        let (m, n) = (size(&mut rng), size(&mut rng));
        let a: Vec<f64> = (0..m * n).map(|_| rng.unit() * 4.0 - 2.0).collect();
        let p: Vec<f64> = (0..m).map(|_| rng.unit()).collect();
        let q: Vec<f64> = (0..n).map(|_| rng.unit()).collect();
        let (rg, rg_ref) = (row_guarantee(&a, m, n, &p), guaranteed_by_row(&a, m, n, &p));
        let (cg, cg_ref) = (col_guarantee(&a, m, n, &q), guaranteed_by_col(&a, m, n, &q));
        assert!((rg - rg_ref).abs() <= 1e-12, "{rg} vs {rg_ref}");
        assert!((cg - cg_ref).abs() <= 1e-12, "{cg} vs {cg_ref}");
    }
}

#[test]
fn guarantees_of_misfitting_sizes_are_nan() {
    let a = [1.0, 2.0, 3.0, 4.0];
    assert!(row_guarantee(&a, 2, 2, &[1.0]).is_nan());
    assert!(row_guarantee(&a, 3, 2, &[1.0, 0.0, 0.0]).is_nan());
    assert!(row_guarantee(&a, 0, 4, &[]).is_nan());
    assert!(col_guarantee(&a, 2, 2, &[1.0, 0.0, 0.0]).is_nan());
    assert!(col_guarantee(&a, 4, 0, &[]).is_nan());
    assert!(col_guarantee(&a, usize::MAX, 2, &[1.0, 0.0]).is_nan());
}

#[test]
fn strategy_constructors() {
    let u = Mixed::uniform(4);
    assert_eq!(u.len(), 4);
    assert!(!u.is_empty());
    assert_eq!(u.as_slice(), &[0.25; 4]);
    let p = Mixed::pure(3, 2);
    assert_eq!(p.as_slice(), &[0.0, 0.0, 1.0]);
    let e = Mixed::uniform(0);
    assert!(e.is_empty());
    assert_eq!(e.len(), 0);
    assert_eq!(e.sample_with(0.5), 0);
    assert_eq!(Mixed::uniform(9).as_slice().len(), MAX_ACTIONS);
}

#[test]
#[should_panic(expected = "need i < n")]
fn pure_out_of_range_panics() {
    let _ = Mixed::pure(3, 3);
}

#[test]
fn sampling_never_picks_zero_probability() {
    // Built by the solver so the strategy holds exact zeros: column 2 of this
    // game is strictly dominated, so q = (1/2, 1/2, 0).
    let a = [3.0, 1.0, 4.0, 1.0, 3.0, 4.0, 0.0, 0.0, 5.0];
    let sol = solve(&a, 3, 3).unwrap();
    let q = sol.col;
    assert_eq!(q.as_slice()[2], 0.0);
    assert_eq!(q.sample_with(0.0), 0);
    assert_eq!(q.sample_with(0.49), 0);
    assert_eq!(q.sample_with(0.51), 1);
    assert_eq!(q.sample_with(0.999_999_999_999), 1);
    // At or past the total, and for NaN: the last positive index, never 2.
    assert_eq!(q.sample_with(1.0), 1);
    assert_eq!(q.sample_with(7.0), 1);
    assert_eq!(q.sample_with(f64::NAN), 1);
    // Below 0: the first positive index.
    assert_eq!(q.sample_with(-1.0), 0);

    let p = Mixed::pure(4, 2);
    for u in [0.0, 0.3, 0.999, 1.0, 2.0, -0.5] {
        assert_eq!(p.sample_with(u), 2);
    }
    // The row strategy of the same game is (1/2, 1/2, 0): row 2 never comes.
    let p = sol.row;
    assert!((0..1000).all(|k| p.sample_with(k as f64 / 1000.0) != 2));
}

#[test]
fn sampling_follows_the_probabilities() {
    // Biased RPS: (1/4, 1/2, 1/4).
    let a = [0.0, -1.0, 2.0, 1.0, 0.0, -1.0, -2.0, 1.0, 0.0];
    let s = solve(&a, 3, 3).unwrap().row;
    let mut counts = [0usize; 3];
    let draws = 10_000;
    for k in 0..draws {
        counts[s.sample_with((k as f64 + 0.5) / draws as f64)] += 1;
    }
    for (c, want) in counts.iter().zip([0.25, 0.5, 0.25]) {
        assert!((*c as f64 / draws as f64 - want).abs() < 1e-3, "{counts:?}");
    }
}

#[test]
fn serialises_as_value_row_col() {
    let sol = solve(&[1.0, -1.0, -1.0, 1.0], 2, 2).unwrap();
    let json = serde_json::to_value(sol).unwrap();
    assert_eq!(
        json,
        serde_json::json!({"value": 0.0, "row": [0.5, 0.5], "col": [0.5, 0.5]})
    );
    let pure = serde_json::to_string(&Mixed::pure(3, 1)).unwrap();
    assert_eq!(pure, "[0.0,1.0,0.0]");
}

// --------------------------------------------------------------------- errors

#[test]
fn error_empty() {
    for (rows, cols) in [(0, 0), (0, 3), (3, 0)] {
        let e = solve(&[], rows, cols).unwrap_err();
        assert!(matches!(e, SolverError::Empty { .. }), "{e:?}");
        assert!(e.to_string().starts_with("matrix is empty"), "{e}");
    }
    let e = solve_rows(&[]).unwrap_err();
    assert!(e.to_string().contains("empty"), "{e}");
    let e = solve_rows(&[vec![], vec![]]).unwrap_err();
    assert!(
        matches!(e, SolverError::Empty { rows: 2, cols: 0 }),
        "{e:?}"
    );
}

#[test]
fn error_too_many_rows_or_columns() {
    let a = vec![0.0; 90];
    let e = solve(&a, 10, 9).unwrap_err();
    assert_eq!(e, SolverError::TooManyRows(10));
    assert_eq!(e.to_string(), "matrix has 10 rows: 1 to 9 are allowed");
    let e = solve(&a, 9, 10).unwrap_err();
    assert_eq!(e, SolverError::TooManyCols(10));
    assert_eq!(e.to_string(), "matrix has 10 columns: 1 to 9 are allowed");
    let e = solve_rows(&vec![vec![1.0; 3]; 12]).unwrap_err();
    assert_eq!(e, SolverError::TooManyRows(12));
    let e = solve_rows(&vec![vec![1.0; 11]; 2]).unwrap_err();
    assert_eq!(e, SolverError::TooManyCols(11));
    // Huge sizes must not overflow rows * cols.
    let e = solve(&a, usize::MAX, usize::MAX).unwrap_err();
    assert_eq!(e, SolverError::TooManyRows(usize::MAX));
}

#[test]
fn error_ragged_rows() {
    let rows = vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0], vec![7.0, 8.0]];
    let e = solve_rows(&rows).unwrap_err();
    assert_eq!(
        e,
        SolverError::RaggedRow {
            row: 2,
            len: 2,
            expected: 3
        }
    );
    assert_eq!(
        e.to_string(),
        "matrix row 2 has 2 entries, row 0 has 3: rows must have the same length"
    );
    // A ragged matrix with over-long rows is reported as ragged first.
    let rows = vec![vec![1.0; 3], vec![1.0; 12]];
    assert!(matches!(
        solve_rows(&rows),
        Err(SolverError::RaggedRow { row: 1, .. })
    ));
}

#[test]
fn error_length_mismatch() {
    let e = solve(&[1.0, 2.0, 3.0], 2, 2).unwrap_err();
    assert_eq!(
        e,
        SolverError::LengthMismatch {
            len: 3,
            rows: 2,
            cols: 2,
            expected: 4
        }
    );
    let msg = e.to_string();
    assert!(
        msg.contains("3 entries") && msg.contains("needs 4"),
        "{msg}"
    );
    assert!(solve(&[0.0; 10], 3, 3).is_err());
}

#[test]
fn error_not_finite() {
    let mut a = [0.0; 6];
    a[5] = f64::NAN;
    let e = solve(&a, 2, 3).unwrap_err();
    assert_eq!(
        e,
        SolverError::NotFinite {
            row: 1,
            col: 2,
            kind: NonFinite::NaN
        }
    );
    assert_eq!(
        e.to_string(),
        "matrix entry [1][2] is NaN: every entry must be a finite number"
    );
    let e = solve_3x3(&[[0.0, f64::INFINITY, 0.0], [0.0; 3], [0.0; 3]]).unwrap_err();
    assert!(e.to_string().contains("[0][1] is +infinity"), "{e}");
    let e = solve_rows(&[vec![1.0], vec![f64::NEG_INFINITY]]).unwrap_err();
    assert!(e.to_string().contains("[1][0] is -infinity"), "{e}");
    assert!(e.to_string().contains("finite"), "{e}");
}

// ----------------------------------------------------------------- properties

/// Matrices of any size 1..=9 x 1..=9; entries either continuous or small
/// integers (to hit ties), as row-major data with their dimensions.
fn matrix() -> impl Strategy<Value = (Vec<f64>, usize, usize)> {
    (1..=MAX_ACTIONS, 1..=MAX_ACTIONS, any::<bool>()).prop_flat_map(|(m, n, ints)| {
        let entry = if ints {
            (-3i32..=3).prop_map(f64::from).boxed()
        } else {
            (-100.0..100.0f64).boxed()
        };
        (proptest::collection::vec(entry, m * n), Just(m), Just(n))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn prop_feasible_and_optimal((a, m, n) in matrix()) {
        let sol = solve(&a, m, n).unwrap();
        assert_optimal(&a, m, n, &sol);
        prop_assert!((row_guarantee(&a, m, n, sol.row.as_slice()) - sol.value).abs() <= 1e-9 * scale_of(&a) + 1e-9);
    }

    #[test]
    fn prop_shift_moves_value((a, m, n) in matrix(), c in -1000.0..1000.0f64) {
        let base = solve(&a, m, n).unwrap();
        let shifted: Vec<f64> = a.iter().map(|x| x + c).collect();
        let sol = solve(&shifted, m, n).unwrap();
        let tol = 2.0 * TOL * scale_of(&shifted);
        prop_assert!((sol.value - (base.value + c)).abs() <= tol, "{} vs {} + {}", sol.value, base.value, c);
        assert_optimal(&shifted, m, n, &sol);
    }

    #[test]
    fn prop_scaling_scales_value((a, m, n) in matrix(), k in 1e-3..1e3f64) {
        let base = solve(&a, m, n).unwrap();
        let scaled: Vec<f64> = a.iter().map(|x| x * k).collect();
        let sol = solve(&scaled, m, n).unwrap();
        let tol = 2.0 * TOL * scale_of(&scaled);
        prop_assert!((sol.value - base.value * k).abs() <= tol, "{} vs {} * {}", sol.value, base.value, k);
    }

    /// The column player of A is the row player of -A^T.
    #[test]
    fn prop_transpose_negate_swaps_players((a, m, n) in matrix()) {
        let base = solve(&a, m, n).unwrap();
        let mut t = vec![0.0; m * n];
        for i in 0..m {
            for j in 0..n {
                t[j * m + i] = -a[i * n + j];
            }
        }
        let sol = solve(&t, n, m).unwrap();
        prop_assert!((sol.value + base.value).abs() <= 2.0 * TOL * scale_of(&a));
        // The swapped solution's strategies are optimal in the original game.
        let rg = guaranteed_by_row(&a, m, n, sol.col.as_slice());
        let cg = guaranteed_by_col(&a, m, n, sol.row.as_slice());
        prop_assert!(rg >= base.value - TOL * scale_of(&a));
        prop_assert!(cg <= base.value + TOL * scale_of(&a));
    }

    /// Any bit pattern at all: errors for non-finite entries, never a panic,
    /// and a certified solution otherwise.
    #[test]
    fn prop_arbitrary_f64_never_panics(
        bits in proptest::collection::vec(any::<u64>(), 0..100),
        rows in 0usize..12,
        cols in 0usize..12,
    ) {
        let a: Vec<f64> = bits.iter().map(|&b| f64::from_bits(b)).collect();
        let size_ok = (1..=MAX_ACTIONS).contains(&rows)
            && (1..=MAX_ACTIONS).contains(&cols)
            && a.len() == rows * cols;
        match solve(&a, rows, cols) {
            Ok(sol) => {
                prop_assert!(size_ok && a.iter().all(|x| x.is_finite()));
                assert_distribution(&sol.row, rows, "row");
                assert_distribution(&sol.col, cols, "col");
                prop_assert!(sol.value.is_finite());
            }
            Err(SolverError::NotFinite { row, col, .. }) => {
                prop_assert!(size_ok);
                prop_assert!(!a[row * cols + col].is_finite());
            }
            Err(_) => prop_assert!(!size_ok),
        }
    }

    /// Finite entries of any magnitude, including huge and subnormal ones.
    #[test]
    fn prop_any_finite_magnitude_is_solved(
        entries in proptest::collection::vec(
            prop_oneof![
                any::<f64>().prop_filter("finite", |x| x.is_finite()),
                -1e3..1e3f64,
                Just(f64::MAX),
                Just(-f64::MAX),
                Just(0.0),
            ],
            9,
        ),
    ) {
        let sol = solve(&entries, 3, 3).unwrap();
        assert_optimal(&entries, 3, 3, &sol);
    }

    #[test]
    fn prop_nested_rows_never_panic(
        rows in proptest::collection::vec(
            proptest::collection::vec(prop_oneof![-5.0..5.0f64, Just(f64::NAN)], 0..11),
            0..11,
        ),
    ) {
        let _ = solve_rows(&rows);
    }
}

/// Tied saddle points: every maximin row is optimal, and the solver mixes them
/// uniformly rather than picking the first (which would always favour action 0).
#[test]
fn tied_saddle_points_are_mixed_uniformly() {
    // Row minima 2, 2, 0 and column maxima 2, 9: value 2, rows 0 and 1 tie.
    let sol = solve_rows(&[vec![2.0, 3.0], vec![2.0, 5.0], vec![0.0, 9.0]]).unwrap();
    assert_eq!(sol.value, 2.0);
    assert_eq!(sol.row.as_slice(), &[0.5, 0.5, 0.0]);
    assert_eq!(sol.col.as_slice(), &[1.0, 0.0]);
    // A mirror-symmetric 3 x 3 (left and right rows and columns swap into each other):
    // the strategies are mirror-symmetric too.
    let m = [[0.9, 0.2, 0.7], [0.1, 0.1, 0.1], [0.7, 0.2, 0.9]];
    let sol = solve_3x3(&m).unwrap();
    let r = sol.row.as_slice();
    let c = sol.col.as_slice();
    assert_eq!(r[0], r[2], "{r:?}");
    assert_eq!(c[0], c[2], "{c:?}");
    assert_eq!((sol.value, r[0], c[1]), (0.2, 0.5, 1.0));
}

/// `check_rows` is `solve_rows`'s own check: it refuses exactly what `solve_rows` refuses,
/// with the same error, and takes every game `solve_rows` solves.
#[test]
fn check_rows_refuses_what_solve_rows_refuses() {
    let games: Vec<Vec<Vec<f64>>> = vec![
        vec![],
        vec![vec![], vec![]],
        vec![vec![1.0; 3]; 12],
        vec![vec![1.0; 11]; 2],
        vec![vec![1.0, 2.0], vec![3.0]],
        vec![vec![1.0, f64::NAN]],
        vec![vec![0.0], vec![f64::NEG_INFINITY]],
        vec![
            vec![0.0, -1.0, 1.0],
            vec![1.0, 0.0, -1.0],
            vec![-1.0, 1.0, 0.0],
        ],
        vec![vec![5.0]],
        vec![vec![1.0; MAX_ACTIONS]; MAX_ACTIONS],
    ];
    for g in &games {
        assert_eq!(check_rows(g), solve_rows(g).map(|_| ()), "{g:?}");
    }
    assert!(
        check_rows(&games[5])
            .is_err_and(|e| matches!(e, SolverError::NotFinite { row: 0, col: 1, .. }))
    );
}
