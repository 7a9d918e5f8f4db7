//! The SMCTS engine: convergence on matrix games, budgets, determinism, reuse, merge,
//! and a dogfight position where looking further than one step matters.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use std::cell::Cell;

use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver};
use smcts_dogfight::game::{MatrixGame, MatrixState};
use smcts_dogfight::games::matrix_search::{PRESETS, exploitability, matrix_note, matrix_search};
use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::search::{
    Budget, Clock, FinalMove, NoClock, PlayoutPolicy, Search, SearchConfig, SelectionPolicy,
};
use smcts_dogfight::tactics::one_step_matrix;
use smcts_dogfight::{Dogfight, Error, Player, Rng, SimultaneousGame, Tactic};

fn rps() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, -1.0, 1.0],
        vec![1.0, 0.0, -1.0],
        vec![-1.0, 1.0, 0.0],
    ]
}

/// Biased RPS: its Nash equilibrium (1/4, 1/2, 1/4) for both is derived in
/// tests/it/solver.rs and checked here by the exact solver.
fn biased_rps() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, -1.0, 2.0],
        vec![1.0, 0.0, -1.0],
        vec![-2.0, 1.0, 0.0],
    ]
}

fn random_games(n: usize, seed: u64) -> Vec<Vec<Vec<f64>>> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|_| {
            (0..3)
                .map(|_| (0..3).map(|_| rng.uniform(-1.0, 1.0)).collect())
                .collect()
        })
        .collect()
}

fn iterations(policy: SelectionPolicy, n: u64, final_move: FinalMove) -> SearchConfig {
    SearchConfig {
        policy,
        final_move,
        budget: Budget {
            iterations: Some(n),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    }
}

#[test]
fn regret_matching_and_exp3_converge_to_nash_on_matrix_games() {
    let mut games = vec![rps(), biased_rps()];
    games.extend(random_games(3, 11));
    for policy in [
        SelectionPolicy::from_name("rm").unwrap(),
        SelectionPolicy::from_name("exp3").unwrap(),
    ] {
        let cfg = iterations(policy, 100_000, FinalMove::Mixed);
        for (i, g) in games.iter().enumerate() {
            let r = matrix_search(g, &cfg, 1 + i as u64).unwrap();
            assert_eq!(r.iterations, 100_000);
            assert!(
                r.exploitability <= 0.02,
                "{} on game {i}: exploitability {} (row {:?}, col {:?}, nash {:?} {:?})",
                policy.name(),
                r.exploitability,
                r.row,
                r.col,
                r.nash_row,
                r.nash_col
            );
            // And the strategies are close to the equilibrium where it is unique (RPS).
            if i < 2 {
                for (a, b) in r.row.iter().zip(&r.nash_row) {
                    assert!((a - b).abs() < 0.05, "{:?} vs {:?}", r.row, r.nash_row);
                }
            }
        }
    }
}

#[test]
fn ucb1_duct_need_not_converge_but_is_not_absurd() {
    // DUCT's visit distribution on biased RPS stays far from (1/4, 1/2, 1/4): the
    // teaching point of matrix-search. We only check it is a distribution.
    let r = matrix_search(
        &biased_rps(),
        &iterations(SelectionPolicy::PAPER, 20_000, FinalMove::Mixed),
        3,
    )
    .unwrap();
    assert!((r.row.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    assert!(r.exploitability >= 0.0);
}

#[test]
fn every_policy_takes_a_dominant_action() {
    // Row 1 strictly dominates for player 1; column 2 strictly dominates for player 2
    // (player 2 minimises player 1's payoff).
    let game = vec![
        vec![0.3, 0.5, 0.1],
        vec![0.6, 0.9, 0.4],
        vec![0.2, 0.4, 0.0],
    ];
    for name in ["ucb1", "thompson", "ucb1-tuned", "exp3", "rm"] {
        let policy = SelectionPolicy::from_name(name).unwrap();
        for final_move in [
            FinalMove::Robust,
            FinalMove::Max,
            FinalMove::Mixed,
            FinalMove::Nash,
        ] {
            let cfg = iterations(policy, 20_000, final_move);
            let r = matrix_search(&game, &cfg, 7).unwrap();
            let best_row = r
                .row
                .iter()
                .cloned()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap()
                .0;
            let best_col = r
                .col
                .iter()
                .cloned()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap()
                .0;
            assert_eq!(
                (best_row, best_col),
                (1, 2),
                "{name} {final_move:?}: {:?} {:?}",
                r.row,
                r.col
            );
            if matches!(
                final_move,
                FinalMove::Robust | FinalMove::Max | FinalMove::Nash
            ) {
                assert!(
                    r.row[1] > 0.99 && r.col[2] > 0.99,
                    "{name} {final_move:?}: {:?} {:?}",
                    r.row,
                    r.col
                );
            }
        }
    }
}

#[test]
fn exploitability_of_known_pairs() {
    let g = MatrixGame::new(&rps()).unwrap();
    let u = [1.0 / 3.0; 3];
    assert!(exploitability(&g, &u, &u).unwrap().abs() < 1e-12);
    // Pure rock against uniform: paper beats rock (+1), and rock's opponent loses nothing.
    let rock = [1.0, 0.0, 0.0];
    assert!((exploitability(&g, &rock, &u).unwrap() - 0.5).abs() < 1e-12);
    // Not a strategy of the game: refused, not measured.
    assert!(exploitability(&g, &[0.5, 0.5], &u).is_err());
    assert!(exploitability(&g, &[0.5, 0.6, 0.0], &u).is_err());
}

#[test]
fn node_and_iteration_budgets_are_exact() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(1))
        .unwrap();
    // The paper's M_tree = 9: nine nodes below the root, one playout each.
    let mut s = Search::new(game.clone(), start, SearchConfig::PAPER_M, 1).unwrap();
    let p = s.complete(&NoClock).unwrap();
    assert!(p.done);
    assert_eq!((s.nodes_below_root(), s.iterations()), (9, 9));
    let stats = s.root_stats();
    assert!(
        stats.joint_visits.iter().all(|&v| v == 1),
        "{:?}",
        stats.joint_visits
    );
    for n in [1u32, 10, 57, 300] {
        let cfg = SearchConfig {
            budget: Budget {
                nodes: Some(n),
                ..Budget::default()
            },
            ..SearchConfig::PAPER_M
        };
        let mut s = Search::new(game.clone(), start, cfg, 2).unwrap();
        s.complete(&NoClock).unwrap();
        assert_eq!(s.nodes_below_root(), u64::from(n));
    }
    for n in [1u64, 9, 100, 1234] {
        let cfg = SearchConfig {
            budget: Budget {
                iterations: Some(n),
                ..Budget::default()
            },
            ..SearchConfig::PAPER_M
        };
        let mut s = Search::new(game.clone(), start, cfg, 3).unwrap();
        s.complete(&NoClock).unwrap();
        assert_eq!(s.iterations(), n);
        assert_eq!(s.root_stats().visits, n);
        // Without a node cap every iteration adds one node.
        assert_eq!(s.nodes_below_root(), n);
    }
    // Combined: the cap stops growth, the iterations go on.
    let cfg = SearchConfig {
        budget: Budget {
            nodes: Some(20),
            iterations: Some(500),
            time_ms: None,
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game.clone(), start, cfg, 4).unwrap();
    s.complete(&NoClock).unwrap();
    assert_eq!((s.nodes_below_root(), s.iterations()), (20, 500));
    assert_eq!(s.root_stats().visits, 500);
}

#[test]
fn anytime_runs_in_chunks_equal_one_run() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(2))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            iterations: Some(1000),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    let mut whole = Search::new(game.clone(), start, cfg, 9).unwrap();
    whole.complete(&NoClock).unwrap();
    let mut chunked = Search::new(game.clone(), start, cfg, 9).unwrap();
    let mut last = 0;
    loop {
        let p = chunked.run(37, &NoClock);
        assert!(p.iterations >= last && p.iterations <= 1000);
        last = p.iterations;
        // The best move can be read at any point.
        let _ = chunked.report();
        if p.done {
            break;
        }
    }
    assert_eq!(whole.root_stats(), chunked.root_stats());
}

/// A fake clock that advances 1 ms each time it is read.
struct Ticking(Cell<f64>);
impl Clock for Ticking {
    fn now_ms(&self) -> f64 {
        let t = self.0.get();
        self.0.set(t + 1.0);
        t
    }
}

#[test]
fn time_budget_reads_the_injected_clock() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(3))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            time_ms: Some(50.0),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game.clone(), start, cfg, 1).unwrap();
    let p = s.complete(&Ticking(Cell::new(0.0))).unwrap();
    assert!(p.done);
    // The clock is read once at the start and once before each iteration: 50 ms of
    // fake time allows exactly 49 iterations.
    assert_eq!(s.iterations(), 49);
    assert!(p.elapsed_ms >= 50.0);
    // A time budget alone without a clock is refused, not an endless loop.
    let mut s = Search::new(game.clone(), start, cfg, 1).unwrap();
    let e = s.complete(&NoClock).unwrap_err();
    assert!(e.to_string().contains("needs a clock"), "{e}");
    // Time and iterations combined: whichever comes first.
    let cfg = SearchConfig {
        budget: Budget {
            time_ms: Some(1e6),
            iterations: Some(77),
            nodes: None,
        },
        ..cfg
    };
    let mut s = Search::new(game, start, cfg, 1).unwrap();
    s.complete(&Ticking(Cell::new(0.0))).unwrap();
    assert_eq!(s.iterations(), 77);
}

#[test]
fn same_seed_same_search_bit_for_bit() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(4))
        .unwrap();
    for policy in ["ucb1", "thompson", "ucb1-tuned", "exp3", "rm"] {
        for playout in [
            PlayoutPolicy::Random,
            PlayoutPolicy::Greedy,
            PlayoutPolicy::Matrix,
            PlayoutPolicy::EpsilonGreedy { epsilon: 0.3 },
        ] {
            let cfg = SearchConfig {
                policy: SelectionPolicy::from_name(policy).unwrap(),
                playout,
                budget: Budget {
                    iterations: Some(300),
                    ..Budget::default()
                },
                ..SearchConfig::PAPER_M
            };
            let run = |seed| {
                let mut s = Search::new(game.clone(), start, cfg, seed).unwrap();
                s.complete(&NoClock).unwrap();
                s.report()
            };
            let (a, b, c) = (run(5), run(5), run(6));
            assert_eq!(a, b, "{policy} {playout:?}");
            assert_ne!(
                a.stats, c.stats,
                "{policy} {playout:?}: different seeds must differ"
            );
        }
    }
}

#[test]
fn tree_reuse_keeps_the_subtree_statistics() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(5))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            iterations: Some(3000),
            ..Budget::default()
        },
        reuse: true,
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game.clone(), start, cfg, 1).unwrap();
    s.complete(&NoClock).unwrap();
    let line = s.principal_line();
    let [a1, a2] = line[0];
    // The child's statistics, read through a search that re-rooted a clone by hand:
    // a search continued from that node has exactly those statistics.
    let before_nodes = s.nodes_below_root();
    let child_state = game.step(&start, [Maneuver::ALL[a1], Maneuver::ALL[a2]]);
    let mut reused = s.clone();
    let child = s.child_stats(a1, a2).unwrap();
    assert!(reused.advance(a1, a2));
    assert_eq!(*reused.root_state(), child_state);
    let stats = reused.root_stats();
    // Exactly the child's statistics: marginals, joint matrix, visits, values.
    assert_eq!(stats, child);
    let joint = s.root_stats().joint_visits[a1 * 3 + a2];
    assert_eq!(stats.visits, joint, "the new root keeps the child's visits");
    assert!(reused.nodes_below_root() < before_nodes);
    assert_eq!(reused.principal_line(), line[1..].to_vec());
    // Marginals at the new root sum to its visits minus the one expansion visit.
    let m: u64 = stats.marginals[0].iter().map(|x| x.visits).sum();
    assert_eq!(m + 1, stats.visits);
    // Continuing the reused tree and continuing the old tree from that node agree:
    // both keep searching the same subtree with the same statistics; reseeding both
    // identically gives identical results.
    let mut again = reused.clone();
    reused.reseed(77);
    again.reseed(77);
    reused.restart_budget();
    again.restart_budget();
    reused.complete(&NoClock).unwrap();
    again.complete(&NoClock).unwrap();
    assert_eq!(reused.root_stats(), again.root_stats());
    // A joint action never expanded restarts the tree from the successor.
    let mut fresh = Search::new(
        game.clone(),
        start,
        SearchConfig {
            budget: Budget {
                nodes: Some(1),
                ..Budget::default()
            },
            ..cfg
        },
        1,
    )
    .unwrap();
    fresh.complete(&NoClock).unwrap();
    let expanded = fresh.principal_line()[0];
    let other = if expanded == [0, 0] { [2, 2] } else { [0, 0] };
    assert!(!fresh.advance(other[0], other[1]));
    assert_eq!(fresh.nodes_below_root(), 0);
    assert_eq!(
        *fresh.root_state(),
        game.step(&start, [Maneuver::ALL[other[0]], Maneuver::ALL[other[1]]])
    );
}

#[test]
fn root_parallel_merge_adds_statistics_exactly() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(6))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            iterations: Some(400),
            ..Budget::default()
        },
        final_move: FinalMove::Robust,
        ..SearchConfig::PAPER_M
    };
    let reports: Vec<_> = (0..4u64)
        .map(|seed| {
            let mut s = Search::new(game.clone(), start, cfg, seed).unwrap();
            s.complete(&NoClock).unwrap();
            s.report()
        })
        .collect();
    let mut merged = reports[0].clone();
    for r in &reports[1..] {
        merged.merge(r, &cfg).unwrap();
    }
    assert_eq!(merged.iterations, 1600);
    assert_eq!(merged.stats.visits, 1600);
    for p in 0..2 {
        for a in 0..3 {
            let sum: u64 = reports.iter().map(|r| r.players[p].visits[a]).sum();
            assert_eq!(merged.players[p].visits[a], sum);
        }
        // The robust choice of the merge is the most visited action of the sums.
        let best = (0..3).max_by_key(|&a| merged.players[p].visits[a]).unwrap();
        assert_eq!(merged.players[p].probabilities[best], 1.0);
    }
    // Merging searches of different games is refused.
    let mg = MatrixGame::new(&[vec![1.0, 2.0]]).unwrap();
    let mut other = Search::new(mg, MatrixState::default(), cfg, 1).unwrap();
    other.complete(&NoClock).unwrap();
    assert!(merged.merge(&other.report(), &cfg).is_err());
}

#[test]
fn report_has_marginals_matrix_nash_and_line() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(7))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            iterations: Some(2000),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game, start, cfg, 1).unwrap();
    s.complete(&NoClock).unwrap();
    let r = s.report();
    assert_eq!(r.iterations, 2000);
    assert_eq!(r.players[0].actions, vec!["left", "hold", "right"]);
    assert_eq!(r.root_matrix.len(), 3);
    let visits: u64 = r.root_visits.iter().flatten().sum();
    assert_eq!(visits, 2000);
    let nash = r.nash.as_ref().unwrap();
    assert!((nash.row.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    assert!(!r.principal_line.is_empty() && r.max_depth as usize >= r.principal_line.len());
    for p in &r.players {
        assert!((p.probabilities.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        assert!(p.mean.iter().all(|m| (0.0..=1.0).contains(m)));
    }
    // Constant sum: the two players' means of each joint action sum to 1.
    let m2 = r.stats.value_matrix(Player::Two);
    for a in 0..3 {
        for b in 0..3 {
            assert!((r.root_matrix[a][b] + m2[b][a] - 1.0).abs() < 1e-9);
        }
    }
    serde_json::to_string(&r).unwrap();
}

#[test]
fn final_move_rules() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(8))
        .unwrap();
    for name in ["max", "robust", "robust-max", "secure", "mixed", "nash"] {
        let cfg = SearchConfig {
            final_move: FinalMove::from_name(name).unwrap(),
            budget: Budget {
                iterations: Some(500),
                ..Budget::default()
            },
            ..SearchConfig::PAPER_M
        };
        let mut s = Search::new(game.clone(), start, cfg, 1).unwrap();
        s.complete(&NoClock).unwrap();
        let r = s.report();
        for p in 0..2 {
            let probs = &r.players[p].probabilities;
            let m = &r.players[p];
            match name {
                "max" => {
                    let best = m.mean.iter().cloned().fold(f64::MIN, f64::max);
                    for a in 0..3 {
                        assert_eq!(probs[a] > 0.0, m.mean[a] == best);
                    }
                }
                "robust" => {
                    let best = *m.visits.iter().max().unwrap();
                    for a in 0..3 {
                        assert_eq!(probs[a] > 0.0, m.visits[a] == best);
                    }
                }
                "mixed" => {
                    let n: u64 = m.visits.iter().sum();
                    for a in 0..3 {
                        assert!((probs[a] - m.visits[a] as f64 / n as f64).abs() < 1e-12);
                    }
                }
                "nash" => assert_eq!(
                    probs.as_slice(),
                    r.nash
                        .as_ref()
                        .map(|n| if p == 0 { n.row.clone() } else { probs.clone() })
                        .unwrap()
                        .as_slice()
                ),
                _ => assert!((probs.iter().sum::<f64>() - 1.0).abs() < 1e-9),
            }
        }
    }
}

#[test]
fn the_paper_preset_breaks_ties_at_random() {
    // With M_tree = 9 every joint child has one visit; a symmetric position gives left
    // and right the same marginal means, and the max child must not always be "left".
    let game = Dogfight::paper();
    let p = AircraftParams::PAPER;
    // Red 4 m dead astern of blue, both heading north: mirror-symmetric.
    let s = game
        .initial_state(
            AircraftState::new(0.0, 0.0, 0.0, 0.0, &p),
            AircraftState::new(-4.0, 0.0, 0.0, 0.0, &p),
        )
        .unwrap();
    let mut seen = [0u32; 3];
    let mut rng = Rng::new(1);
    let t = Tactic::smcts(PlayoutPolicy::Random);
    for _ in 0..300 {
        seen[t.decide(&game, &s, Player::One, &mut rng).index()] += 1;
    }
    assert!(seen[0] > 30 && seen[2] > 30, "{seen:?}");
}

#[test]
fn smcts_m_avoids_a_trap_that_mg_walks_into() {
    // MG looks one maneuver ahead: it takes the maneuver with the best shaped reward
    // at the next state. A trap is a maneuver that looks best one step ahead but after
    // which red has a reply that wins, either at once or by force on the next maneuver
    // (a red maneuver that wins against every blue maneuver). We search the seeded
    // initial draws for positions where MG's (pure) choice is such a trap while another
    // maneuver is safe from both, and check that SMCTS-M, which looks further, avoids
    // the trap.
    let game = Dogfight::paper();
    let red_wins =
        |s: &smcts_dogfight::DogfightState| s.status == smcts_dogfight::Status::Won(Player::Two);
    let lost = |s: &smcts_dogfight::DogfightState, a1: usize| {
        (0..3).any(|r1| {
            let s1 = game.step(s, [Maneuver::ALL[a1], Maneuver::ALL[r1]]);
            red_wins(&s1)
                || (!s1.status.is_terminal()
                    && (0..3).any(|r2| {
                        (0..3).all(|b2| {
                            red_wins(&game.step(&s1, [Maneuver::ALL[b2], Maneuver::ALL[r2]]))
                        })
                    }))
        })
    };
    let mut rng = Rng::new(2024);
    let mut tested = 0;
    for _ in 0..20_000 {
        let s = InitialConditions::DEFAULT.draw(&game, &mut rng).unwrap();
        let m = one_step_matrix(&game, &s, Player::One);
        let sol = smcts_dogfight::solver::solve_3x3(&m).unwrap();
        let Some(mg_choice) = (0..3).find(|&i| sol.row.as_slice()[i] > 0.999) else {
            continue;
        };
        if !lost(&s, mg_choice) || (0..3).all(|a| lost(&s, a)) {
            continue;
        }
        // MG takes the trap (it is its pure maxmin choice), every time.
        let mut mg_rng = Rng::new(1);
        assert_eq!(
            Tactic::Mg
                .decide(&game, &s, Player::One, &mut mg_rng)
                .index(),
            mg_choice
        );
        tested += 1;
        let cfg = SearchConfig {
            budget: Budget {
                iterations: Some(3000),
                ..Budget::default()
            },
            final_move: FinalMove::Robust,
            ..SearchConfig::PAPER_M
        };
        let mut search = Search::new(game.clone(), s, cfg, 1).unwrap();
        search.complete(&NoClock).unwrap();
        let choice = search.best(Player::One);
        assert!(
            !lost(&s, choice),
            "SMCTS-M chose {choice} (MG: {mg_choice}), a lost maneuver, in {s:?}\n{:?}",
            search.report().players[0]
        );
        if tested >= 5 {
            break;
        }
    }
    assert!(
        tested >= 5,
        "only {tested} trap positions found among the draws"
    );
}

#[test]
fn bad_parameters_give_clear_errors() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(9))
        .unwrap();
    let base = SearchConfig::PAPER_M;
    let cases: Vec<(SearchConfig, &str)> = vec![
        (
            SearchConfig {
                policy: SelectionPolicy::Ucb1 { c: -1.0, ties: 0.0 },
                ..base
            },
            "policy.c",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Ucb1 {
                    c: f64::NAN,
                    ties: 0.0,
                },
                ..base
            },
            "policy.c",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Ucb1 {
                    c: 0.2,
                    ties: -0.01,
                },
                ..base
            },
            "policy.ties = -0.01 is not allowed: must be a finite number in [0, 1]",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Ucb1Tuned {
                    c: 1.0,
                    ties: f64::INFINITY,
                },
                ..base
            },
            "policy.ties",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Thompson { c1: 0.0, c2: 1.0 },
                ..base
            },
            "policy.c1",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Thompson { c1: 1.0, c2: -2.0 },
                ..base
            },
            "policy.c2",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::Exp3 { gamma: 0.0 },
                ..base
            },
            "policy.gamma",
        ),
        (
            SearchConfig {
                policy: SelectionPolicy::RegretMatching { gamma: 1.5 },
                ..base
            },
            "policy.gamma",
        ),
        (
            SearchConfig {
                playout: PlayoutPolicy::EpsilonGreedy { epsilon: 2.0 },
                ..base
            },
            "playout.epsilon",
        ),
        (
            SearchConfig {
                final_move: FinalMove::Secure { a: -1.0 },
                ..base
            },
            "final.a",
        ),
        (
            SearchConfig {
                budget: Budget::default(),
                ..base
            },
            "budget",
        ),
        (
            SearchConfig {
                budget: Budget {
                    nodes: Some(0),
                    ..Budget::default()
                },
                ..base
            },
            "budget.nodes",
        ),
        (
            SearchConfig {
                budget: Budget {
                    iterations: Some(0),
                    ..Budget::default()
                },
                ..base
            },
            "budget.iterations",
        ),
        (
            SearchConfig {
                budget: Budget {
                    time_ms: Some(-5.0),
                    ..Budget::default()
                },
                ..base
            },
            "budget.time_ms",
        ),
        (
            SearchConfig {
                discount: smcts_dogfight::rules::Discount {
                    gamma: 0.0,
                    horizon: 10,
                },
                ..base
            },
            "discount.gamma",
        ),
        (
            SearchConfig {
                discount: smcts_dogfight::rules::Discount {
                    gamma: 0.8,
                    horizon: 0,
                },
                ..base
            },
            "discount.horizon",
        ),
    ];
    for (cfg, field) in cases {
        let e: Error = Search::new(game.clone(), start, cfg, 1).unwrap_err();
        assert!(e.to_string().contains(field), "{field}: {e}");
    }
    // The tactic string form.
    for (text, word) in [
        ("smcts-m:policy=alphazero", "ucb1, thompson"),
        ("smcts-m:c=abc", "a number"),
        ("smcts-m:iterations=-3", "non-negative integer"),
        ("smcts-m:c1=2", "does not apply to policy ucb1"),
        (
            "smcts-m:bogus=1",
            "bogus is not allowed: is not an SMCTS option",
        ),
        ("smcts-m:nodes=0", "nodes = 0 is not allowed"),
        ("mg:iterations=5", "has no options"),
        ("smcts:reuse=maybe", "true or false"),
        ("smcts-m:ties=1.5", "ties = 1.5 is not allowed"),
        ("smcts-m:ties=x", "ties: cannot read \"x\": a number"),
        (
            "smcts-m:policy=rm,ties=0.01",
            "ties is not allowed: does not apply to policy rm",
        ),
        (
            "smcts-m:policy=thompson,ties=0",
            "does not apply to policy thompson",
        ),
    ] {
        let e = text.parse::<Tactic>().unwrap_err().to_string();
        assert!(e.contains(word), "{text}: {e}");
    }
}

#[test]
fn tactic_strings_round_trip() {
    for text in [
        "smcts",
        "smcts-g",
        "smcts-m",
        "smcts-m:policy=rm,explore=0.05,final=mixed,iterations=1000",
        "smcts:policy=thompson,c1=2,c2=3,playout=greedy,nodes=50,time-ms=20,reuse=true",
        "smcts-m:epsilon=0.2,a=0.5,discount=0.9,horizon=5",
        // M_tree = 9 with another budget: written after it, so that it reads back.
        "smcts-m:iterations=100,nodes=9",
        "smcts:memory-mb=64,reuse=true",
        "smcts-m:ties=0.01",
        "smcts:policy=ucb1-tuned,c=0.5,ties=1,iterations=300",
    ] {
        let t: Tactic = text.parse().unwrap();
        let back: Tactic = t.name().parse().unwrap();
        assert_eq!(t, back, "{text} -> {}", t.name());
    }
    let t: Tactic = "smcts-m:iterations=1000".parse().unwrap();
    let Tactic::Smcts(c) = t else { panic!() };
    assert_eq!(
        c.budget,
        Budget {
            iterations: Some(1000),
            nodes: None,
            time_ms: None
        }
    );
    assert_eq!(
        "smcts-m".parse::<Tactic>().unwrap(),
        Tactic::Smcts(SearchConfig::PAPER_M)
    );
}

#[test]
fn the_engine_searches_multi_stage_matrix_games() {
    use smcts_dogfight::game::{StagedMatrixGame, StagedState};
    use smcts_dogfight::rules::Discount;
    // Two stages of rock-paper-scissors: the root's stage strategy is still uniform.
    let game = StagedMatrixGame::new(&rps(), 2).unwrap();
    let cfg = SearchConfig {
        policy: SelectionPolicy::from_name("rm").unwrap(),
        final_move: FinalMove::Mixed,
        budget: Budget {
            iterations: Some(60_000),
            ..Budget::default()
        },
        discount: Discount {
            gamma: 1.0,
            horizon: 3,
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game.clone(), StagedState::default(), cfg, 3).unwrap();
    s.complete(&NoClock).unwrap();
    let stats = s.root_stats();
    let (x, _) = stats.final_distribution(Player::One, &cfg);
    let (y, _) = stats.final_distribution(Player::Two, &cfg);
    let stage = MatrixGame::new(&rps()).unwrap();
    assert!(
        exploitability(&stage, &x, &y).unwrap() < 0.03,
        "{x:?} {y:?}"
    );
    assert!(s.max_depth() >= 2, "the tree reaches the second stage");
    // A dominant action in every stage is found at the root (and the game ends).
    let dom = StagedMatrixGame::new(
        &[
            vec![0.3, 0.5, 0.1],
            vec![0.6, 0.9, 0.4],
            vec![0.2, 0.4, 0.0],
        ],
        3,
    )
    .unwrap();
    let cfg = SearchConfig {
        final_move: FinalMove::Robust,
        policy: SelectionPolicy::PAPER,
        ..cfg
    };
    let mut s = Search::new(dom.clone(), StagedState::default(), cfg, 1).unwrap();
    s.complete(&NoClock).unwrap();
    assert_eq!((s.best(Player::One), s.best(Player::Two)), (1, 2));
    let end = dom.transition(
        &dom.transition(&dom.transition(&StagedState::default(), 1, 2), 1, 2),
        1,
        2,
    );
    assert!(dom.is_terminal(&end) && (end.total - 1.2).abs() < 1e-12);
    assert!(StagedMatrixGame::new(&rps(), 0).is_err());
}

#[test]
fn the_runner_records_each_decisions_search_report() {
    use smcts_dogfight::runner::{PlayOptions, play};
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(10))
        .unwrap();
    let mut a = "smcts-m"
        .parse::<Tactic>()
        .unwrap()
        .pilot(Box::new(NoClock))
        .unwrap();
    let mut b = Tactic::Mg.pilot(Box::new(NoClock)).unwrap();
    let opts = PlayOptions {
        k_game: 12,
        record_substeps: true,
        record_reports: true,
    };
    let rec = play(&game, start, [&mut *a, &mut *b], 3, opts).unwrap();
    let reports = rec.reports.as_ref().unwrap();
    assert_eq!(reports.len(), rec.maneuvers.len());
    for (k, [r1, r2]) in reports.iter().enumerate() {
        let r1 = r1.as_ref().expect("SMCTS reports");
        assert!(r2.is_none(), "MG has no search report");
        assert_eq!((r1.iterations, r1.nodes), (9, 9));
        // The reported distribution puts the maneuver flown in its support.
        let flown = rec.maneuvers[k][0].index();
        assert!(r1.players[0].probabilities[flown] > 0.0, "decision {k}");
    }
    let sub = rec.substeps.as_ref().unwrap();
    assert_eq!(sub.len() as u32, rec.states.last().unwrap().tick + 1);
}

#[test]
fn a_node_cap_alone_stops_when_the_tree_stops_growing() {
    // From this draw, selection keeps returning to terminal joint actions (aircraft 1
    // wins whatever aircraft 2 does), so the tree stays at the root's nine children and
    // a node cap of 30 is never reached; the search must still end.
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(23))
        .unwrap();
    let cfg = SearchConfig {
        budget: Budget {
            nodes: Some(30),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game, start, cfg, 1).unwrap();
    let p = s.complete(&NoClock).unwrap();
    assert!(p.done);
    assert!(s.nodes_below_root() < 30, "this position stalls the tree");
    // It stopped after 100 iterations in a row without growth, not at once.
    assert!(
        s.iterations() >= 100 + s.nodes_below_root(),
        "{}",
        s.iterations()
    );
    assert!(s.iterations() < 100_000);
}

/// The paper's game and a position where neither aircraft is near a win.
fn open_position() -> (Dogfight, smcts_dogfight::DogfightState) {
    let game = Dogfight::paper();
    let start = game
        .initial_state(
            AircraftState::new(0.0, 0.0, 0.0, 0.0, &AircraftParams::PAPER),
            AircraftState::new(-6.0, 1.0, 0.5, 0.0, &AircraftParams::PAPER),
        )
        .unwrap();
    (game, start)
}

#[test]
fn the_memory_ceiling_is_a_node_cap_from_the_bytes_a_node_costs() {
    use smcts_dogfight::search::{DEFAULT_MEMORY_MB, MAX_MEMORY_MB};
    let (game, start) = open_position();
    assert!(!start.status.is_terminal());
    let s = Search::new(game.clone(), start, SearchConfig::PAPER_M, 1).unwrap();
    let per_node = s.bytes_per_node();
    assert!((380..=520).contains(&per_node), "{per_node} bytes per node");
    assert_eq!(
        s.node_cap(),
        (u64::from(DEFAULT_MEMORY_MB) << 20) / per_node as u64 - 1
    );
    eprintln!(
        "FIGURE: {per_node} bytes per node; default ceiling {DEFAULT_MEMORY_MB} MiB = {} nodes; largest {MAX_MEMORY_MB} MiB",
        s.node_cap()
    );
    // With an iteration budget the search goes on at the cap without growing; with a
    // node budget alone above the cap it stops there. Both say the ceiling was reached.
    let small = |budget: Budget| SearchConfig {
        playout: PlayoutPolicy::Random,
        budget,
        memory_mb: 1,
        discount: smcts_dogfight::rules::Discount {
            gamma: 0.8,
            horizon: 1,
        },
        ..SearchConfig::PAPER_M
    };
    let cap = (1u64 << 20) / per_node as u64 - 1;
    for budget in [
        Budget {
            iterations: Some(3 * cap),
            ..Budget::default()
        },
        Budget {
            nodes: Some(50_000_000),
            ..Budget::default()
        },
    ] {
        let mut s = Search::new(game.clone(), start, small(budget), 2).unwrap();
        let p = s.complete(&NoClock).unwrap();
        assert_eq!(p.nodes, cap, "{budget:?}");
        assert!(p.ceiling_reached && s.report().ceiling_reached);
        if budget.iterations.is_some() {
            assert_eq!(p.iterations, 3 * cap, "iterations go on at the ceiling");
        }
    }
    // A node budget below the ceiling is not the ceiling.
    let mut s = Search::new(
        game.clone(),
        start,
        small(Budget {
            nodes: Some(100),
            ..Budget::default()
        }),
        3,
    )
    .unwrap();
    s.complete(&NoClock).unwrap();
    assert!(!s.ceiling_reached());
    // Tree reuse keeps the subtree within the same ceiling and says whether it is
    // still full.
    let mut s = Search::new(
        game.clone(),
        start,
        small(Budget {
            iterations: Some(2 * cap),
            ..Budget::default()
        }),
        4,
    )
    .unwrap();
    s.complete(&NoClock).unwrap();
    let line = s.principal_line();
    assert!(s.advance(line[0][0], line[0][1]));
    assert!(s.nodes_below_root() < cap);
    assert!(!s.ceiling_reached());
}

/// The biased rock-paper-scissors benchmark: row payoffs in [-0.5, 0.5] (a range of 1, so
/// the normalised [0, 1] scale of the index and of the tie window is the payoff scale),
/// Nash (1/16, 10/16, 5/16).
fn biased_rps_100() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, -0.25, 0.5],
        vec![0.25, 0.0, -0.05],
        vec![-0.5, 0.05, 0.0],
    ]
}

#[test]
fn ucb1_with_stochastic_ties_beats_deterministic_ucb1_on_biased_rps() {
    let nash_conv = |ties: f64, seed: u64| {
        let cfg = iterations(
            SelectionPolicy::Ucb1 { c: 0.2, ties },
            100_000,
            FinalMove::Mixed,
        );
        2.0 * matrix_search(&biased_rps_100(), &cfg, seed)
            .unwrap()
            .exploitability
    };
    let exact = nash_conv(0.0, 1);
    let tied = nash_conv(0.01, 1);
    eprintln!(
        "FIGURE: biased RPS, UCB1 c = 0.2, 1e5 iterations: NashConv {exact:.4} without ties, {tied:.4} with 0.01 ties"
    );
    // Deterministic UCB1 stays near the centre of the simplex, a third of each (the
    // 0.166 of uniform play); with ties it comes within the published curve (0.05 at 1e5).
    assert!(exact > 0.15, "{exact}");
    assert!(tied <= 0.05, "{tied}");
    assert!(tied < exact / 3.0, "{tied} vs {exact}");
    // Seeded: the same seed gives the same search, another seed another one.
    assert_eq!(tied, nash_conv(0.01, 1));
    assert_ne!(tied, nash_conv(0.01, 2));
}

#[test]
fn a_config_without_a_tie_window_is_the_papers_ucb1() {
    // A configuration written before the window existed (no `ties` in its JSON) reads
    // as ties = 0, the paper's UCB1, whose draws the fixture holds to the recorded ones;
    // a window changes the dogfight's search.
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(4))
        .unwrap();
    let old: SearchConfig = serde_json::from_str(
        r#"{"policy": {"kind": "ucb1", "c": 0.2}, "budget": {"iterations": 400}}"#,
    )
    .unwrap();
    assert_eq!(old.policy, SelectionPolicy::PAPER);
    let run = |policy: SelectionPolicy| {
        let cfg = SearchConfig { policy, ..old };
        let mut s = Search::new(game.clone(), start, cfg, 5).unwrap();
        s.complete(&NoClock).unwrap();
        s.report()
    };
    let a = run(old.policy);
    assert_eq!(a, run(SelectionPolicy::Ucb1 { c: 0.2, ties: 0.0 }));
    assert_ne!(
        a.stats,
        run(SelectionPolicy::Ucb1 { c: 0.2, ties: 0.05 }).stats
    );
}

#[test]
fn a_ceiling_above_what_the_allocator_gives_is_no_abort() {
    // The largest ceiling with the largest iteration budget asks for far more arena
    // than this machine can promise (64 GiB of tables): the search must start, run and
    // stay within its ceiling, its arenas growing with the tree instead.
    use smcts_dogfight::search::{MAX_ITERATIONS, MAX_MEMORY_MB};
    let (game, start) = open_position();
    let config = SearchConfig {
        budget: Budget {
            iterations: Some(MAX_ITERATIONS),
            ..Budget::default()
        },
        memory_mb: MAX_MEMORY_MB,
        ..SearchConfig::PAPER_M
    };
    let mut s = Search::new(game, start, config, 1).unwrap();
    let p = s.run(2_000, &NoClock);
    assert_eq!(p.iterations, 2_000);
    assert!(p.nodes > 1_000, "{p:?}");
    assert!(s.arena_bytes() <= (MAX_MEMORY_MB as usize) << 20);
}

#[test]
fn the_matrix_note_is_worked_out_from_the_matrix() {
    let n = matrix_note(&rps()).unwrap();
    assert!(n.symmetric && !n.pure);
    assert_eq!(n.value, 0.0);
    assert_eq!(
        n.text,
        "Symmetric, value 0: the row player mixes 3 of 3 actions, the column player 3 of 3."
    );
    // One payoff changed: no longer symmetric, and the value is the solver's.
    let mut edited = rps();
    edited[0][2] = 3.0;
    let n = matrix_note(&edited).unwrap();
    let exact = smcts_dogfight::solver::solve_rows(&edited).unwrap();
    assert!(!n.symmetric);
    assert_eq!(n.value, exact.value);
    assert!(n.text.starts_with("Not symmetric, value "), "{}", n.text);
    assert!(
        n.text.contains(
            &format!("{:.3}", exact.value)
                .trim_end_matches('0')
                .to_string()
        ),
        "{}",
        n.text
    );
    // A saddle point and a negative value.
    let n = matrix_note(&[vec![-1.5, -2.0], vec![-3.0, -4.0]]).unwrap();
    assert!(n.pure);
    assert_eq!(
        n.text,
        "Not symmetric, value \u{2212}2: a pure equilibrium (a saddle point): each player plays one action."
    );
    // Every preset is noted; a bad matrix is refused in the solver's words.
    for p in PRESETS {
        let rows: Vec<Vec<f64>> = p.matrix.iter().map(|r| r.to_vec()).collect();
        assert!(matrix_note(&rows).is_ok(), "{}", p.key);
    }
    assert!(matrix_note(&[vec![0.0, f64::NAN]]).is_err());
}
