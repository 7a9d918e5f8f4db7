//! Benchmarks of the SMCTS engine at the paper's settings (single thread).
//!
//! `cargo bench --bench search`. Figures are recorded in docs/performance.md;
//! `dogfight bench` measures the same things without criterion.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::search::{Budget, NoClock, PlayoutPolicy, Search, SearchConfig, TreeLimits};
use smcts_dogfight::{Dogfight, DogfightState, Player, Rng, Tactic};

fn starts(game: &Dogfight, n: usize) -> Vec<DogfightState> {
    let mut rng = Rng::new(2026);
    (0..n)
        .map(|_| InitialConditions::DEFAULT.draw(game, &mut rng).unwrap())
        .collect()
}

fn playouts(c: &mut Criterion) {
    let game = Dogfight::paper();
    let pool = starts(&game, 256);
    let mut g = c.benchmark_group("search_1000_iterations");
    g.throughput(Throughput::Elements(1000));
    for (name, playout) in [
        ("random_playout", PlayoutPolicy::Random),
        ("greedy_playout", PlayoutPolicy::Greedy),
        ("matrix_playout", PlayoutPolicy::Matrix),
    ] {
        // Paper settings with the M_tree = 9 cap and 1000 iterations: the tree stops at
        // nine nodes and the iterations go on without expanding.
        let config = SearchConfig {
            playout,
            budget: Budget {
                nodes: Some(9),
                iterations: Some(1000),
                time_ms: None,
            },
            ..SearchConfig::PAPER_M
        };
        g.bench_function(name, |b| {
            let mut i = 0;
            b.iter(|| {
                i += 1;
                let mut s = Search::new(game.clone(), pool[i % 256], config, i as u64).unwrap();
                s.complete(&NoClock).unwrap();
                black_box(s.best(Player::One))
            })
        });
    }
    g.finish();
}

fn decisions(c: &mut Criterion) {
    let game = Dogfight::paper();
    let pool = starts(&game, 256);
    let mut g = c.benchmark_group("decision");
    for (name, t) in [
        ("smcts_m_paper_preset", Tactic::smcts(PlayoutPolicy::Matrix)),
        ("smcts_paper_preset", Tactic::smcts(PlayoutPolicy::Random)),
        ("mg", Tactic::Mg),
    ] {
        g.bench_function(name, |b| {
            let mut rng = Rng::new(1);
            let mut i = 0;
            b.iter(|| {
                i += 1;
                t.decide(&game, black_box(&pool[i % 256]), Player::One, &mut rng)
            })
        });
    }
    g.finish();
}

/// What the tree view costs the search: a snapshot of a 100,000-node tree (bounded by
/// its `max_nodes`, whatever the tree's size) and one traced iteration.
fn tree_view(c: &mut Criterion) {
    let game = Dogfight::paper();
    let pool = starts(&game, 1);
    let config = SearchConfig {
        playout: PlayoutPolicy::Random,
        budget: Budget {
            nodes: None,
            iterations: Some(110_000),
            time_ms: None,
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game.clone(), pool[0], config, 3).unwrap();
    s.complete(&NoClock).unwrap();
    assert!(s.nodes_below_root() >= 100_000);
    let mut g = c.benchmark_group("tree_view_100000_nodes");
    for max_nodes in [2_000, 20_000] {
        let limits = TreeLimits {
            max_nodes,
            ..TreeLimits::default()
        };
        g.bench_function(format!("snapshot_{max_nodes}"), |b| {
            b.iter(|| black_box(s.tree_snapshot(&limits).unwrap().nodes.len()))
        });
    }
    g.bench_function("iterate_traced", |b| {
        b.iter(|| black_box(s.iterate_traced().unwrap().line.len()))
    });
    g.finish();
}

criterion_group!(benches, playouts, decisions, tree_view);
criterion_main!(benches);
