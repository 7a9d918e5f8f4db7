//! Time per solve of the matrix-game solver, with microlp for comparison.
//!
//! Each benchmark cycles through a pool of 1024 games prepared up front, so
//! branch predictors and caches cannot learn one matrix.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use microlp::{ComparisonOp, OptimizationDirection, Problem};
use smcts_dogfight::solver::{solve, solve_3x3};

const POOL: usize = 1024;

// SplitMix64, so every run benchmarks the same games.
#[path = "../tests/it/common/splitmix.rs"]
mod splitmix;
use splitmix::SplitMix64;

/// Whether a row-major game has a pure saddle point (maxmin == minmax).
fn has_saddle(a: &[f64], m: usize, n: usize) -> bool {
    let maxmin = (0..m)
        .map(|i| (0..n).map(|j| a[i * n + j]).fold(f64::INFINITY, f64::min))
        .fold(f64::NEG_INFINITY, f64::max);
    let minmax = (0..n)
        .map(|j| {
            (0..m)
                .map(|i| a[i * n + j])
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .fold(f64::INFINITY, f64::min);
    maxmin == minmax
}

/// `POOL` games of `m x n` entries drawn by `entry`, kept if `keep` says so.
fn pool(
    seed: u64,
    m: usize,
    n: usize,
    mut entry: impl FnMut(&mut SplitMix64) -> f64,
    keep: impl Fn(&[f64]) -> bool,
) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64(seed);
    let mut games = Vec::with_capacity(POOL);
    while games.len() < POOL {
        let a: Vec<f64> = (0..m * n).map(|_| entry(&mut rng)).collect();
        if keep(&a) {
            games.push(a);
        }
    }
    games
}

fn as_3x3(a: &[f64]) -> [[f64; 3]; 3] {
    [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]]
}

/// The same LP the tests use as oracle: max v s.t. p^T A >= v, sum p = 1.
fn microlp_value(a: &[f64], m: usize, n: usize) -> f64 {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let v = lp.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY));
    let p: Vec<_> = (0..m).map(|_| lp.add_var(0.0, (0.0, 1.0))).collect();
    for j in 0..n {
        let mut terms: Vec<_> = (0..m).map(|i| (p[i], a[i * n + j])).collect();
        terms.push((v, -1.0));
        lp.add_constraint(terms, ComparisonOp::Ge, 0.0);
    }
    lp.add_constraint(p.iter().map(|&x| (x, 1.0)), ComparisonOp::Eq, 1.0);
    lp.solve().unwrap().into_solution().unwrap().objective()
}

fn benches(c: &mut Criterion) {
    let uniform = |r: &mut SplitMix64| r.unit() * 2.0 - 1.0;
    let mixed3: Vec<[[f64; 3]; 3]> = pool(1, 3, 3, uniform, |a| !has_saddle(a, 3, 3))
        .iter()
        .map(|a| as_3x3(a))
        .collect();
    let saddle3: Vec<[[f64; 3]; 3]> = pool(2, 3, 3, uniform, |a| has_saddle(a, 3, 3))
        .iter()
        .map(|a| as_3x3(a))
        .collect();
    let mixed2 = pool(3, 2, 2, uniform, |a| !has_saddle(a, 2, 2));
    let random9 = pool(4, 9, 9, uniform, |_| true);
    let ternary9 = pool(5, 9, 9, |r| (r.next_u64() % 3) as f64 - 1.0, |_| true);

    let mut g = c.benchmark_group("solver");
    let mut k = 0;
    g.bench_function("3x3 mixed (no saddle point)", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            solve_3x3(black_box(&mixed3[k])).unwrap()
        })
    });
    g.bench_function("3x3 saddle point", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            solve_3x3(black_box(&saddle3[k])).unwrap()
        })
    });
    g.bench_function("2x2 mixed", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            solve(black_box(&mixed2[k]), 2, 2).unwrap()
        })
    });
    g.bench_function("9x9 random", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            solve(black_box(&random9[k]), 9, 9).unwrap()
        })
    });
    g.bench_function("9x9 entries in {-1, 0, 1} (degenerate)", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            solve(black_box(&ternary9[k]), 9, 9).unwrap()
        })
    });
    let flat3: Vec<Vec<f64>> = mixed3.iter().map(|a| a.concat()).collect();
    g.bench_function("microlp 3x3 mixed (oracle, for comparison)", |b| {
        b.iter(|| {
            k = (k + 1) % POOL;
            microlp_value(black_box(&flat3[k]), 3, 3)
        })
    });
    g.finish();
}

criterion_group!(solver_benches, benches);
criterion_main!(solver_benches);
