//! The search on games with more actions per player than the 9 x 9 matrix solver takes
//! (Goofspiel(13) has 13 cards, Oshi-Zumo(50, 3, 1) up to 50 bids): it runs, stays
//! within its memory ceiling, reports every action, and refuses what it cannot do
//! (action counts outside [1, 64], the solver's playout and final move above 9) with
//! an error instead of a panic.
#![cfg(not(target_arch = "wasm32"))]

use smcts_dogfight::game::{MAX_ACTIONS, Player};
use smcts_dogfight::rules::Discount;
use smcts_dogfight::search::{
    Budget, FinalMove, NoClock, PlayoutPolicy, RootStats, Search, SearchConfig, SearchReport,
    SelectionPolicy,
};
use smcts_dogfight::{Error, SimultaneousGame, solver};

/// A zero-sum game of `stages` simultaneous picks: `first` actions each at the first
/// stage and `later` at every other. Player 1 scores 1 when both pick the same
/// action and loses 1 when it picks one above the other's; the sum is paid at the end.
#[derive(Clone, Debug, PartialEq)]
struct Wide {
    first: usize,
    later: usize,
    stages: u8,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct WideState {
    played: u8,
    total: f64,
}

impl Wide {
    fn new(first: usize, later: usize, stages: u8) -> Wide {
        Wide {
            first,
            later,
            stages,
        }
    }

    const START: WideState = WideState {
        played: 0,
        total: 0.0,
    };
}

impl SimultaneousGame for Wide {
    type State = WideState;

    fn num_actions(&self, s: &WideState, _player: Player) -> usize {
        if s.played == 0 {
            self.first
        } else {
            self.later
        }
    }

    fn transition(&self, s: &WideState, a1: usize, a2: usize) -> WideState {
        let stage = if a1 == a2 {
            1.0
        } else if a1 == a2 + 1 {
            -1.0
        } else {
            0.0
        };
        WideState {
            played: s.played + 1,
            total: s.total + stage,
        }
    }

    fn is_terminal(&self, s: &WideState) -> bool {
        s.played >= self.stages
    }

    fn rewards(&self, s: &WideState) -> [f64; 2] {
        if self.is_terminal(s) {
            [s.total, -s.total]
        } else {
            [0.0, 0.0]
        }
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let t = f64::from(self.stages);
        [(-t, t), (-t, t)]
    }

    fn action_name(&self, _player: Player, action: usize) -> String {
        format!("bid {action}")
    }

    fn is_constant_sum(&self) -> bool {
        true
    }
}

fn config(budget: Budget, memory_mb: u32) -> SearchConfig {
    SearchConfig {
        playout: PlayoutPolicy::Random,
        final_move: FinalMove::Robust,
        budget,
        discount: Discount {
            gamma: 1.0,
            horizon: 8,
        },
        memory_mb,
        ..SearchConfig::PAPER_M
    }
}

fn iterations(n: u64) -> Budget {
    Budget {
        iterations: Some(n),
        ..Budget::default()
    }
}

/// What the arenas hold, at most, in bytes: the search's own account must never be
/// above its ceiling, whatever the game's action counts.
fn within_ceiling<G: SimultaneousGame + Clone>(s: &Search<G>) {
    let ceiling = (s.config().memory_mb as usize) << 20;
    assert!(
        s.arena_bytes() <= ceiling,
        "arenas {} bytes > ceiling {ceiling}",
        s.arena_bytes()
    );
}

#[test]
fn the_search_takes_13_and_50_actions_per_player_and_reports_every_one() {
    assert_eq!(MAX_ACTIONS, 64);
    assert_eq!(solver::MAX_ACTIONS, 9, "the matrix solver keeps its 9");
    for n in [13usize, 50, 64] {
        let game = Wide::new(n, n, 3);
        let mut s = Search::new(game.clone(), Wide::START, config(iterations(20_000), 16), 1)
            .unwrap_or_else(|e| panic!("{n} actions: {e}"));
        let p = s.complete(&NoClock).unwrap();
        assert_eq!(p.iterations, 20_000);
        within_ceiling(&s);
        let r = s.report();
        r.validate().unwrap();
        assert_eq!(r.stats.actions, [n, n]);
        for p in 0..2 {
            assert_eq!(r.players[p].actions.len(), n);
            assert_eq!(r.players[p].visits.len(), n);
            assert_eq!(r.players[p].probabilities.len(), n);
            assert_eq!(r.players[p].actions[n - 1], format!("bid {}", n - 1));
            // Every action was tried (UCB1 tries each once before any repeat).
            assert!(r.players[p].visits.iter().all(|&v| v > 0), "{n}: {p}");
        }
        assert_eq!(r.root_matrix.len(), n);
        assert!(r.root_matrix.iter().all(|row| row.len() == n));
        // Every iteration passed through the root; the joint actions the ceiling left
        // unexpanded are in the marginals, not in the matrix.
        for p in 0..2 {
            assert_eq!(r.players[p].visits.iter().sum::<u64>(), 20_000);
        }
        assert!(r.root_visits.iter().flatten().sum::<u64>() <= 20_000);
        // The root matrix is beyond the 9 x 9 solver: no Nash report, no panic.
        assert!(r.nash.is_none());
        // The report survives a JSON round trip and a merge, as mergeReports takes it.
        let back: SearchReport = serde_json::from_str(&serde_json::to_string(&r).unwrap()).unwrap();
        back.validate().unwrap();
        let mut merged = r.clone();
        merged.merge(&back, s.config()).unwrap();
        assert_eq!(merged.iterations, 40_000);
        let a = s.best(Player::One);
        assert!(a < n);
        // The subtree below the principal joint action is kept with its statistics.
        let line = s.principal_line();
        assert!(!line.is_empty());
        let [a1, a2] = line[0];
        assert!(a1 < n && a2 < n);
        assert!(s.advance(a1, a2));
        within_ceiling(&s);
        assert_eq!(s.root_stats().actions, [n, n]);
    }
}

#[test]
fn every_policy_and_final_move_without_the_solver_runs_on_50_actions() {
    let game = Wide::new(50, 50, 2);
    for (policy, _) in SelectionPolicy::ALL {
        for final_move in [FinalMove::Max, FinalMove::Robust, FinalMove::Mixed] {
            let cfg = SearchConfig {
                policy,
                final_move,
                ..config(iterations(5_000), 8)
            };
            let mut s = Search::new(game.clone(), Wide::START, cfg, 7).unwrap();
            s.complete(&NoClock).unwrap();
            within_ceiling(&s);
            let r = s.report();
            for p in 0..2 {
                let total: f64 = r.players[p].probabilities.iter().sum();
                assert!((total - 1.0).abs() < 1e-9, "{policy:?} {final_move:?}");
            }
            assert!(s.best(Player::Two) < 50);
        }
    }
}

#[test]
fn the_memory_ceiling_counts_a_wide_nodes_real_bytes() {
    // A 50 x 50 node holds 2500 child ids and 100 marginals: about 14 KB, so 1 MiB
    // holds some 70 nodes, and the ceiling is what stops the tree.
    let game = Wide::new(50, 50, 4);
    let mut s = Search::new(game.clone(), Wide::START, config(iterations(5_000), 1), 3).unwrap();
    let per_node = s.bytes_per_node();
    assert!(per_node > 2500 * 4 + 100 * 40, "{per_node}");
    for n in [13, 64] {
        let t = Search::new(
            Wide::new(n, n, 2),
            Wide::START,
            config(iterations(1), 128),
            1,
        )
        .unwrap();
        eprintln!(
            "FIGURE: {n} x {n} actions: {} bytes per node, {} nodes in 128 MiB",
            t.bytes_per_node(),
            t.node_cap()
        );
    }
    eprintln!(
        "FIGURE: 50 x 50 actions: {per_node} bytes per node, {} nodes in 1 MiB",
        s.node_cap()
    );
    assert_eq!(s.node_cap(), (1u64 << 20) / per_node as u64 - 1);
    let p = s.complete(&NoClock).unwrap();
    assert!(p.ceiling_reached);
    assert_eq!(p.iterations, 5_000, "iterations go on at the ceiling");
    assert!(p.nodes <= s.node_cap());
    within_ceiling(&s);
    // A root with few actions above states with many: the nodes below are bigger than
    // the root's, and the ceiling still holds (it counts each node's own bytes).
    let game = Wide::new(2, 50, 4);
    for budget in [
        iterations(5_000),
        Budget {
            nodes: Some(1_000_000),
            ..Budget::default()
        },
    ] {
        let mut s = Search::new(game.clone(), Wide::START, config(budget, 1), 4).unwrap();
        let p = s.complete(&NoClock).unwrap();
        assert!(p.ceiling_reached, "{budget:?}");
        within_ceiling(&s);
        assert!(s.report().ceiling_reached);
    }
}

#[test]
fn action_counts_outside_1_to_64_are_refused_without_a_panic() {
    for n in [0usize, 65, 1000] {
        let game = Wide::new(n, 3, 2);
        let e = Search::new(game, Wide::START, config(iterations(10), 1), 1).unwrap_err();
        match &e {
            Error::OutOfRange { field, rule, .. } => {
                assert_eq!(field, "actions[0]", "{e}");
                assert!(rule.contains("[1, 64]"), "{e}");
            }
            _ => panic!("{n}: {e}"),
        }
    }
    // Report statistics from outside: 64 actions are fine, 65 are not.
    let stats = |n: usize| RootStats {
        actions: [n, 1],
        visits: 0,
        value: [0.0; 2],
        marginals: [vec![Default::default(); n], vec![Default::default(); 1]],
        joint_visits: vec![0; n],
        joint_value: vec![[0.0; 2]; n],
    };
    stats(64).validate().unwrap();
    let e = stats(65).validate().unwrap_err();
    assert!(
        e.to_string().contains("actions[0]") && e.to_string().contains("[0, 64]"),
        "{e}"
    );
}

#[test]
fn the_matrix_playout_and_the_nash_final_move_refuse_more_than_9_actions() {
    let game = Wide::new(13, 13, 2);
    let matrix = SearchConfig {
        playout: PlayoutPolicy::Matrix,
        ..config(iterations(10), 1)
    };
    let e = Search::new(game.clone(), Wide::START, matrix, 1).unwrap_err();
    assert!(
        e.to_string().starts_with("playout")
            && e.to_string().contains("at most 9 actions")
            && e.to_string().contains("13 x 13"),
        "{e}"
    );
    let nash = SearchConfig {
        final_move: FinalMove::Nash,
        ..config(iterations(10), 1)
    };
    let e = Search::new(game.clone(), Wide::START, nash, 1).unwrap_err();
    assert!(e.to_string().starts_with("final"), "{e}");
    // At 9 both are fine, and so is a wide game below a 9-action root (the matrix
    // playout plays a state with more than 9 actions at random).
    for game in [Wide::new(9, 9, 2), Wide::new(9, 40, 3)] {
        let cfg = SearchConfig {
            playout: PlayoutPolicy::Matrix,
            final_move: FinalMove::Nash,
            ..config(iterations(3_000), 4)
        };
        let mut s = Search::new(game.clone(), Wide::START, cfg, 2).unwrap();
        s.complete(&NoClock).unwrap();
        assert!(s.report().nash.is_some());
        assert!(s.best(Player::One) < 9);
    }
}
