//! What a teacher sees of a search: the tree snapshot's counts add up, it is bounded,
//! node details agree with the root's report, and a traced iteration is a normal one.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::HashMap;

use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::search::{
    Budget, NoClock, PlayoutPolicy, Search, SearchConfig, SelectionPolicy, TreeLimits,
    TreeSnapshot, merge_node_details, merge_snapshots,
};
use smcts_dogfight::{Dogfight, DogfightState, Rng};

fn start(seed: u64) -> DogfightState {
    let game = Dogfight::paper();
    InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(seed))
        .unwrap()
}

const POLICIES: [SelectionPolicy; 5] = [
    SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 },
    SelectionPolicy::Ucb1Tuned { c: 1.0, ties: 0.0 },
    SelectionPolicy::Thompson { c1: 1.0, c2: 1.0 },
    SelectionPolicy::Exp3 { gamma: 0.2 },
    SelectionPolicy::RegretMatching { gamma: 0.1 },
];

fn config(policy: SelectionPolicy, playout: PlayoutPolicy, iterations: u64) -> SearchConfig {
    SearchConfig {
        policy,
        playout,
        budget: Budget {
            nodes: None,
            iterations: Some(iterations),
            time_ms: None,
        },
        ..SearchConfig::PAPER_M
    }
}

fn search(policy: SelectionPolicy, iterations: u64, seed: u64) -> Search<Dogfight> {
    let cfg = config(policy, PlayoutPolicy::Random, iterations);
    let mut s = Search::new(Dogfight::paper(), start(seed), cfg, seed).unwrap();
    s.complete(&NoClock).unwrap();
    s
}

fn everything() -> TreeLimits {
    TreeLimits {
        max_nodes: smcts_dogfight::search::MAX_SNAPSHOT_NODES,
        min_visits: 0,
        max_depth: u32::MAX,
    }
}

/// The invariant of every shown node, checked against the snapshot's own shape: its
/// shown children (found by their `parent`) and its `hidden_*` counts.
fn check_counts(snap: &TreeSnapshot) {
    let n = snap.nodes.len();
    let mut shown_visits = vec![0u64; n];
    let mut shown_children = vec![0u32; n];
    for (i, t) in snap.nodes.iter().enumerate() {
        match t.parent {
            None => assert_eq!(i, 0, "only the root has no parent"),
            Some(p) => {
                let p = p as usize;
                assert!(p < i, "breadth-first: a parent comes first");
                assert_eq!(t.depth, snap.nodes[p].depth + 1);
                shown_visits[p] += t.visits;
                shown_children[p] += 1;
            }
        }
    }
    for (i, t) in snap.nodes.iter().enumerate() {
        assert_eq!(
            shown_visits[i] + t.hidden_visits,
            t.visits - t.ended,
            "node {i}: shown children's visits + hidden visits = visits - ended ({t:?})"
        );
        assert_eq!(
            shown_children[i] + t.hidden_children,
            t.children,
            "node {i}"
        );
        assert!((0.0..=1.0).contains(&t.value));
    }
    assert_eq!(snap.nodes[0].visits, snap.root_visits);
}

/// The joint actions from the root to node `i` of a snapshot.
fn path_of(snap: &TreeSnapshot, mut i: usize) -> Vec<(u8, u8)> {
    let mut p = Vec::new();
    while let Some(q) = snap.nodes[i].parent {
        p.push((snap.nodes[i].a1, snap.nodes[i].a2));
        i = q as usize;
    }
    p.reverse();
    p
}

/// What ended at each node, from the engine's rules rather than from its counts: a
/// terminal state's every visit; a non-terminal node's first one (the playout from it
/// when it was expanded), except at the root of a fresh tree, which was never
/// expanded.
fn check_ended(snap: &TreeSnapshot, fresh_root: bool) {
    for (i, t) in snap.nodes.iter().enumerate() {
        let want = if t.terminal {
            t.visits
        } else if i == 0 && fresh_root {
            0
        } else {
            1
        };
        assert_eq!(t.ended, want, "node {i}: {t:?}");
    }
}

#[test]
fn snapshot_counts_add_up_on_random_searches() {
    for (k, policy) in POLICIES.into_iter().enumerate() {
        for seed in 0..3u64 {
            let s = search(policy, 300 + 400 * seed, seed * 11 + k as u64);
            let all = s.tree_snapshot(&everything()).unwrap();
            check_counts(&all);
            check_ended(&all, true);
            assert_eq!(all.nodes.len() as u64, s.nodes_below_root() + 1);
            assert_eq!(all.tree_nodes, s.nodes_below_root());
            assert_eq!(all.max_depth, s.max_depth());
            // Away from the ceiling every pass through a node went to an expanded child.
            assert!(all.nodes.iter().all(|t| t.hidden_visits == 0));
            // A bounded view aggregates exactly what the full one shows below it.
            for limits in [
                TreeLimits {
                    max_nodes: 20,
                    ..TreeLimits::default()
                },
                TreeLimits {
                    max_depth: 1,
                    ..TreeLimits::default()
                },
                TreeLimits {
                    min_visits: 5,
                    ..TreeLimits::default()
                },
            ] {
                let part = s.tree_snapshot(&limits).unwrap();
                check_counts(&part);
                check_ended(&part, true);
                assert!(part.nodes.len() <= limits.max_nodes as usize);
                assert!(part.nodes.iter().all(|t| t.depth <= limits.max_depth));
                assert!(part.nodes.iter().all(|t| t.visits >= limits.min_visits));
                // Breadth-first with the same child order: the shown nodes are the
                // full snapshot's nodes (same parents' paths), so the hidden visits are
                // the full tree's visits of the children left out.
                let path = path_of;
                let full: std::collections::HashMap<_, _> =
                    (0..all.nodes.len()).map(|i| (path(&all, i), i)).collect();
                for i in 0..part.nodes.len() {
                    let j = full[&path(&part, i)];
                    let (a, b) = (&part.nodes[i], &all.nodes[j]);
                    assert_eq!(
                        (a.visits, a.ended, a.children),
                        (b.visits, b.ended, b.children)
                    );
                    let shown: std::collections::HashSet<_> = part
                        .nodes
                        .iter()
                        .filter(|t| t.parent == Some(i as u32))
                        .map(|t| (t.a1, t.a2))
                        .collect();
                    let left_out: u64 = all
                        .nodes
                        .iter()
                        .filter(|t| t.parent == Some(j as u32) && !shown.contains(&(t.a1, t.a2)))
                        .map(|t| t.visits)
                        .sum();
                    assert_eq!(a.hidden_visits, left_out, "node {i}");
                }
            }
        }
    }
}

#[test]
fn snapshot_counts_add_up_after_tree_reuse() {
    for policy in POLICIES {
        let mut s = search(policy, 2000, 5);
        let line = s.principal_line();
        assert!(
            s.advance(line[0][0], line[0][1]),
            "the played child was expanded"
        );
        let snap = s.tree_snapshot(&everything()).unwrap();
        check_counts(&snap);
        check_ended(&snap, false);
        assert_eq!(snap.nodes.len() as u64, s.nodes_below_root() + 1);
        s.set_budget(Budget {
            nodes: None,
            iterations: Some(500),
            time_ms: None,
        })
        .unwrap();
        s.complete(&NoClock).unwrap();
        let snap = s.tree_snapshot(&everything()).unwrap();
        check_counts(&snap);
        check_ended(&snap, false);
    }
}

#[test]
fn snapshot_counts_add_up_at_the_memory_ceiling() {
    for policy in POLICIES {
        let cfg = SearchConfig {
            memory_mb: 1,
            ..config(policy, PlayoutPolicy::Random, 20_000)
        };
        let mut s = Search::new(Dogfight::paper(), start(9), cfg, 9).unwrap();
        s.complete(&NoClock).unwrap();
        assert!(s.ceiling_reached());
        let snap = s.tree_snapshot(&everything()).unwrap();
        check_counts(&snap);
        check_ended(&snap, true);
        // At the ceiling iterations go on without expanding: their playouts from
        // unexpanded joint actions are what the shown nodes still hide.
        assert!(snap.nodes.iter().any(|t| t.hidden_visits > 0));
        assert_eq!(snap.nodes.len() as u64, s.nodes_below_root() + 1);
    }
}

#[test]
fn snapshot_is_bounded_on_a_large_tree() {
    let s = search(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 120_000, 3);
    assert!(s.nodes_below_root() >= 100_000, "{}", s.nodes_below_root());
    for max_nodes in [1, 2_000, 20_000] {
        let snap = s
            .tree_snapshot(&TreeLimits {
                max_nodes,
                ..TreeLimits::default()
            })
            .unwrap();
        assert_eq!(snap.nodes.len(), max_nodes as usize);
        check_counts(&snap);
        assert_eq!(snap.tree_nodes, s.nodes_below_root());
        assert_eq!(snap.root_visits, 120_000);
    }
}

#[test]
fn snapshot_limits_are_validated() {
    let s = search(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 50, 1);
    for bad in [0, 20_001] {
        let e = s
            .tree_snapshot(&TreeLimits {
                max_nodes: bad,
                ..TreeLimits::default()
            })
            .unwrap_err();
        assert!(e.to_string().contains("max_nodes"), "{e}");
    }
}

#[test]
fn node_detail_of_the_root_is_the_report() {
    for policy in POLICIES {
        let s = search(policy, 1500, 21);
        let d = s.node_detail(&[]).unwrap();
        let r = s.report();
        assert_eq!(d.stats, s.root_stats());
        assert_eq!(d.visits, r.stats.visits);
        for p in 0..2 {
            let visits: Vec<u64> = d.players[p].iter().map(|t| t.visits).collect();
            let mean: Vec<f64> = d.players[p].iter().map(|t| t.mean).collect();
            assert_eq!(visits, r.players[p].visits);
            assert_eq!(mean, r.players[p].mean);
        }
        assert_eq!(d.matrix, r.root_matrix);
        assert_eq!(d.joint_visits, r.root_visits);
        assert_eq!(d.nash, r.nash);
        assert_eq!(d.policy, r.policy);
        // Each policy's own terms are there, and only its own.
        for t in d.players.iter().flatten() {
            match policy {
                SelectionPolicy::Ucb1 { .. } => {
                    let (q, b) = (t.mean, t.exploration.unwrap());
                    assert!((t.score.unwrap() - (q + b)).abs() < 1e-12);
                    assert!(t.variance.is_none() && t.alpha.is_none());
                }
                SelectionPolicy::Ucb1Tuned { .. } => {
                    assert!(t.variance.unwrap() >= 0.0 && t.exploration.is_some());
                }
                SelectionPolicy::Thompson { .. } => {
                    let (a, b) = (t.alpha.unwrap(), t.beta.unwrap());
                    assert!((a + b - 2.0 - t.visits as f64).abs() < 1e-9, "prior 1 + 1");
                }
                SelectionPolicy::Exp3 { .. } => {
                    assert!(t.weight.is_some() && t.probability.unwrap() > 0.0);
                }
                SelectionPolicy::RegretMatching { .. } => {
                    assert!(t.regret.unwrap() >= 0.0, "regret matching+ clips at 0");
                    assert!(t.average.is_some() && t.probability.is_some());
                }
            }
        }
        let sampled = matches!(
            policy,
            SelectionPolicy::Exp3 { .. } | SelectionPolicy::RegretMatching { .. }
        );
        if sampled {
            for p in 0..2 {
                let total: f64 = d.players[p].iter().map(|t| t.probability.unwrap()).sum();
                assert!((total - 1.0).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn node_detail_follows_a_path_and_names_a_bad_step() {
    let s = search(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 3000, 4);
    let line = s.principal_line();
    assert!(line.len() >= 2);
    let child = s.child_stats(line[0][0], line[0][1]).unwrap();
    assert_eq!(s.node_detail(&line[..1]).unwrap().stats, child);
    let d = s.node_detail(&line[..2]).unwrap();
    assert_eq!(d.depth, 2);
    let snap = s.tree_snapshot(&everything()).unwrap();
    let by_path = snap
        .nodes
        .iter()
        .find(|t| {
            t.depth == 2
                && (t.a1 as usize, t.a2 as usize) == (line[1][0], line[1][1])
                && snap.nodes[t.parent.unwrap() as usize].a1 as usize == line[0][0]
                && snap.nodes[t.parent.unwrap() as usize].a2 as usize == line[0][1]
        })
        .unwrap();
    assert_eq!((d.visits, d.ended), (by_path.visits, by_path.ended));
    for (bad, field) in [
        (vec![[3, 0]], "path[0]"),
        (vec![line[0], [0, 9]], "path[1]"),
    ] {
        let e = s.node_detail(&bad).unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    }
}

/// Root-parallel searches of one position (one per worker), each from its own seed.
fn workers(policy: SelectionPolicy, iterations: u64, seeds: &[u64]) -> Vec<Search<Dogfight>> {
    seeds
        .iter()
        .map(|&seed| {
            let cfg = config(policy, PlayoutPolicy::Random, iterations);
            let mut s = Search::new(Dogfight::paper(), start(7), cfg, seed).unwrap();
            s.complete(&NoClock).unwrap();
            s
        })
        .collect()
}

/// Each node's counts by path.
fn counts_by_path(snap: &TreeSnapshot) -> HashMap<Vec<(u8, u8)>, (u64, u64, bool)> {
    (0..snap.nodes.len())
        .map(|i| {
            let t = &snap.nodes[i];
            (path_of(snap, i), (t.visits, t.ended, t.terminal))
        })
        .collect()
}

#[test]
fn merged_snapshot_counts_add_up() {
    for policy in POLICIES {
        let ws = workers(policy, 700, &[1, 2, 3]);
        let snaps: Vec<TreeSnapshot> = ws
            .iter()
            .map(|s| s.tree_snapshot(&everything()).unwrap())
            .collect();
        let merged = merge_snapshots(&snaps, &everything()).unwrap();
        check_counts(&merged);
        assert_eq!(merged.root_visits, 2100);
        assert_eq!(merged.iterations, 2100);
        let total: u64 = ws.iter().map(|s| s.nodes_below_root()).sum();
        assert_eq!(merged.tree_nodes, total);
        assert_eq!(
            merged.max_depth,
            ws.iter().map(|s| s.max_depth()).max().unwrap()
        );
        // Every path's counts are the sums of that path's counts in each tree.
        let mut want: HashMap<Vec<(u8, u8)>, (u64, u64, bool)> = HashMap::new();
        for s in &snaps {
            for (path, (v, e, t)) in counts_by_path(s) {
                let w = want.entry(path).or_insert((0, 0, false));
                *w = (w.0 + v, w.1 + e, w.2 | t);
            }
        }
        assert_eq!(counts_by_path(&merged), want);
        // The merged root's mean is the visit-weighted mean of the roots'.
        let sum: f64 = snaps
            .iter()
            .map(|s| s.nodes[0].value * s.nodes[0].visits as f64)
            .sum();
        assert!((merged.nodes[0].value - sum / 2100.0).abs() < 1e-12);
        // Cut to 30 nodes: the most visited are kept, what is cut is in the hidden counts.
        let limits = TreeLimits {
            max_nodes: 30,
            ..TreeLimits::default()
        };
        let part = merge_snapshots(&snaps, &limits).unwrap();
        check_counts(&part);
        assert_eq!(part.nodes.len(), 30);
        assert_eq!(part.limits, limits);
        let kept = counts_by_path(&part);
        let least_kept = kept.values().map(|c| c.0).min().unwrap();
        for (path, c) in counts_by_path(&merged) {
            if !kept.contains_key(&path) {
                assert!(c.0 <= least_kept, "{path:?} has {} visits", c.0);
            } else {
                assert_eq!(kept[&path], c);
            }
        }
    }
}

#[test]
fn merge_of_one_snapshot_is_itself() {
    let ws = workers(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 3000, &[4]);
    for limits in [
        everything(),
        TreeLimits::default(),
        TreeLimits {
            max_nodes: 50,
            ..TreeLimits::default()
        },
        TreeLimits {
            max_depth: 2,
            min_visits: 3,
            ..TreeLimits::default()
        },
    ] {
        let snap = ws[0].tree_snapshot(&limits).unwrap();
        assert_eq!(
            merge_snapshots(std::slice::from_ref(&snap), &limits).unwrap(),
            snap
        );
    }
}

#[test]
fn merged_counts_do_not_depend_on_the_order() {
    let ws = workers(SelectionPolicy::Exp3 { gamma: 0.2 }, 900, &[5, 6, 7]);
    let limits = TreeLimits {
        max_nodes: 200,
        ..TreeLimits::default()
    };
    let snaps: Vec<TreeSnapshot> = ws
        .iter()
        .map(|s| s.tree_snapshot(&limits).unwrap())
        .collect();
    let ab = merge_snapshots(&snaps, &limits).unwrap();
    let ba = merge_snapshots(
        &[snaps[2].clone(), snaps[0].clone(), snaps[1].clone()],
        &limits,
    )
    .unwrap();
    let shape = |s: &TreeSnapshot| {
        s.nodes
            .iter()
            .map(|t| {
                (
                    t.parent,
                    t.a1,
                    t.a2,
                    t.visits,
                    t.ended,
                    t.children,
                    t.hidden_children,
                    t.hidden_visits,
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(shape(&ab), shape(&ba));
    for (x, y) in ab.nodes.iter().zip(&ba.nodes) {
        assert!((x.value - y.value).abs() < 1e-12);
    }
    assert_eq!(
        (ab.tree_nodes, ab.root_visits),
        (ba.tree_nodes, ba.root_visits)
    );
}

#[test]
fn merged_snapshots_from_outside_are_checked() {
    let ws = workers(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 200, &[8]);
    let good = ws[0].tree_snapshot(&TreeLimits::default()).unwrap();
    let broken = |f: &dyn Fn(&mut TreeSnapshot)| {
        let mut s = good.clone();
        f(&mut s);
        merge_snapshots(&[good.clone(), s], &TreeLimits::default())
            .unwrap_err()
            .to_string()
    };
    let e = broken(&|s| s.nodes[0].visits += 1);
    assert!(e.contains("snapshots[1].nodes[0].hiddenVisits"), "{e}");
    let e = broken(&|s| s.nodes[3].parent = Some(7));
    assert!(e.contains("snapshots[1].nodes[3].parent"), "{e}");
    let e = broken(&|s| {
        // nodes[1] and nodes[2] are both children of the root: one joint action twice.
        s.nodes[2].a1 = s.nodes[1].a1;
        s.nodes[2].a2 = s.nodes[1].a2;
    });
    assert!(e.contains("snapshots[1].nodes[2].a1"), "{e}");
    let e = broken(&|s| s.nodes[1].value = f64::NAN);
    assert!(e.contains("snapshots[1].nodes[1].value"), "{e}");
    let e = broken(&|s| s.nodes.clear());
    assert!(e.contains("snapshots[1].nodes"), "{e}");
    let e = merge_snapshots(&[], &TreeLimits::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("snapshots"), "{e}");
}

#[test]
fn merged_node_detail_adds_the_statistics() {
    for policy in POLICIES {
        let ws = workers(policy, 1500, &[9, 10]);
        let root: Vec<_> = ws.iter().map(|s| s.node_detail(&[]).unwrap()).collect();
        let merged = merge_node_details(&root, &policy).unwrap();
        let mut stats = ws[0].root_stats();
        stats.merge(&ws[1].root_stats()).unwrap();
        assert_eq!(merged.stats, stats);
        assert_eq!(merged.visits, 3000);
        assert_eq!(merged.ended, root[0].ended + root[1].ended);
        let both: Vec<u64> = (0..3)
            .map(|a| root[0].players[0][a].visits + root[1].players[0][a].visits)
            .collect();
        let got: Vec<u64> = merged.players[0].iter().map(|t| t.visits).collect();
        assert_eq!(got, both);
        assert_eq!(merged.nash, stats.nash_report());
        // One detail merged is itself.
        assert_eq!(merge_node_details(&root[..1], &policy).unwrap(), root[0]);
        // A node deeper down, in both trees.
        let line = ws[0].principal_line();
        if let Ok(other) = ws[1].node_detail(&line[..1]) {
            let mine = ws[0].node_detail(&line[..1]).unwrap();
            let m = merge_node_details(&[mine.clone(), other.clone()], &policy).unwrap();
            assert_eq!(m.visits, mine.visits + other.visits);
            assert_eq!(m.depth, 1);
        }
        let mut elsewhere = root[1].clone();
        elsewhere.path = vec![[0, 0]];
        let e = merge_node_details(&[root[0].clone(), elsewhere], &policy).unwrap_err();
        assert!(e.to_string().contains("details[1].path"), "{e}");
    }
}

const PLAYOUTS: [PlayoutPolicy; 4] = [
    PlayoutPolicy::Random,
    PlayoutPolicy::Greedy,
    PlayoutPolicy::EpsilonGreedy { epsilon: 0.3 },
    PlayoutPolicy::Matrix,
];

#[test]
fn a_traced_iteration_is_a_normal_iteration() {
    for policy in POLICIES {
        for playout in PLAYOUTS {
            // A node cap of 40 makes the later iterations play out from unexpanded
            // joint actions: that branch is traced too.
            for nodes in [None, Some(40)] {
                let cfg = SearchConfig {
                    budget: Budget {
                        nodes,
                        iterations: Some(10_000),
                        time_ms: None,
                    },
                    ..config(policy, playout, 10_000)
                };
                let game = Dogfight::paper();
                let mut plain = Search::new(game.clone(), start(4), cfg, 77).unwrap();
                let mut traced = Search::new(game, start(4), cfg, 77).unwrap();
                let mut saw_unexpanded = false;
                for k in 1..=150u64 {
                    plain.run(1, &NoClock);
                    let before = traced.root_stats();
                    let t = traced.iterate_traced().unwrap();
                    assert_eq!(t.iteration, k);
                    let after = traced.root_stats();
                    assert_eq!(after.visits, before.visits + 1);
                    check_trace(&t, &before, &after, cfg.discount.horizon);
                    saw_unexpanded |= t.unexpanded.is_some();
                }
                assert_eq!(
                    traced.report(),
                    plain.report(),
                    "{policy:?} {playout:?} {nodes:?}"
                );
                assert_eq!(
                    traced.tree_snapshot(&everything()).unwrap(),
                    plain.tree_snapshot(&everything()).unwrap()
                );
                // The same random stream afterwards.
                assert_eq!(traced.iterate_traced().unwrap().line, {
                    let t = plain.iterate_traced().unwrap();
                    t.line
                });
                assert_eq!(saw_unexpanded, nodes.is_some(), "{policy:?} {playout:?}");
            }
        }
    }
}

/// A trace's phases agree with each other and with the root's statistics.
fn check_trace(
    t: &smcts_dogfight::search::IterationTrace,
    before: &smcts_dogfight::search::RootStats,
    after: &smcts_dogfight::search::RootStats,
    horizon: u32,
) {
    assert!(!t.selection.is_empty(), "the root is never terminal here");
    for (d, s) in t.selection.iter().enumerate() {
        assert_eq!(s.depth, d as u32);
        if !s.untried {
            assert_eq!(s.scores[0].len(), 3);
            assert_eq!(s.scores[1].len(), 3);
        }
    }
    assert_eq!(t.selection[0].visits, before.visits);
    assert_eq!(t.backup.len(), t.selection.len());
    // The backup runs from the deepest node up; at the root it is the root's change.
    let root = t.backup.last().unwrap();
    assert_eq!(root.depth, 0);
    assert_eq!(root.visits, after.visits);
    for p in 0..2 {
        let c = &root.players[p];
        assert_eq!(c.action, t.selection[0].actions[p]);
        assert_eq!(c.visits_before, before.marginals[p][c.action].visits);
        assert_eq!(c.visits_after, c.visits_before + 1);
        assert_eq!(c.mean_after, after.marginals[p][c.action].mean());
        let added = after.value[p] - before.value[p];
        assert!((added - t.playout.value[p]).abs() < 1e-9);
    }
    if let Some(e) = t.expansion {
        assert_eq!(e.depth, t.selection.len() as u32);
        assert_eq!(e.actions, t.selection.last().unwrap().actions);
        assert!(t.unexpanded.is_none());
    }
    let p = &t.playout;
    assert_eq!(p.horizon, horizon);
    assert!(p.actions.len() < horizon as usize);
    assert_eq!(p.rewards.len(), p.actions.len() + 1);
    assert!(p.value.iter().all(|v| (0.0..=1.0).contains(v)));
    let line: Vec<[usize; 2]> = t
        .selection
        .iter()
        .map(|s| s.actions)
        .chain(p.actions.iter().copied())
        .collect();
    assert_eq!(t.line, line);
}

#[test]
fn a_packed_snapshot_reads_back_as_itself_and_bad_ones_are_named() {
    use smcts_dogfight::search::{PACKED_HEADER, PACKED_NODE};
    let ws = workers(SelectionPolicy::Ucb1 { c: 0.7, ties: 0.0 }, 1500, &[11]);
    for limits in [TreeLimits::default(), everything()] {
        let snap = ws[0].tree_snapshot(&limits).unwrap();
        let packed = snap.pack();
        assert_eq!(packed.len(), PACKED_HEADER + PACKED_NODE * snap.nodes.len());
        assert_eq!(TreeSnapshot::unpack(&packed).unwrap(), snap);
    }
    let packed = ws[0].tree_snapshot(&TreeLimits::default()).unwrap().pack();
    let bad = |k: usize, x: f64| {
        let mut p = packed.clone();
        p[k] = x;
        TreeSnapshot::unpack(&p).unwrap_err().to_string()
    };
    let node = |i: usize, f: usize| PACKED_HEADER + PACKED_NODE * i + f;
    assert!(bad(node(3, 4), 0.5).contains(&format!("[{}]", node(3, 4))));
    assert!(bad(node(2, 6), 1.5).contains(&format!("[{}]", node(2, 6))));
    assert!(bad(node(1, 0), 5.0).contains("nodes[1].parent"));
    assert!(bad(7, 3.0).contains("length"));
    assert!(bad(node(4, 10), 1e6).contains("nodes[4].hiddenVisits"));
    assert!(TreeSnapshot::unpack(&packed[..5]).is_err());
}
