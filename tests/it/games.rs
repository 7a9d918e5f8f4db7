#![cfg(not(target_arch = "wasm32"))]
//! The benchmark games and their exact solution: the m x n LP solver against the 9 x 9
//! solver and by its own proofs, values and history counts of tiny games by hand,
//! NashConv of known profiles, and the spec parser's errors. (Agreement with
//! OpenSpiel on Oshi-Zumo and Goofspiel is scripts/openspiel-check.sh.)

use smcts_dogfight::games::exact::{self, Baseline};
use smcts_dogfight::games::{ExactGame, GameSpec, GameVisitor, Goofspiel, GoofspielReturns};
use smcts_dogfight::lp::{self, col_guarantee, row_guarantee};
use smcts_dogfight::{Error, Player, Rng, SimultaneousGame, solver};

/// The same 2 x 2 game played `stages` times, each player seeing the earlier moves;
/// player 1 receives the sum of the stage payoffs. The state keeps the running total,
/// so different histories with the same total are one transposition.
#[derive(Clone)]
struct Chain {
    stage: [[i32; 2]; 2],
    stages: u8,
}

#[derive(Clone, PartialEq, Eq, Hash)]
struct ChainState {
    played: u8,
    total: i32,
}

impl SimultaneousGame for Chain {
    type State = ChainState;
    fn num_actions(&self, _: &ChainState, _: Player) -> usize {
        2
    }
    fn transition(&self, s: &ChainState, a1: usize, a2: usize) -> ChainState {
        ChainState {
            played: s.played + 1,
            total: s.total + self.stage[a1][a2],
        }
    }
    fn is_terminal(&self, s: &ChainState) -> bool {
        s.played >= self.stages
    }
    fn rewards(&self, s: &ChainState) -> [f64; 2] {
        [f64::from(s.total), -f64::from(s.total)]
    }
    fn reward_bounds(&self) -> [(f64, f64); 2] {
        [(-10.0, 10.0), (-10.0, 10.0)]
    }
    fn action_name(&self, _: Player, a: usize) -> String {
        a.to_string()
    }
}

impl ExactGame for Chain {
    fn initial_state(&self) -> ChainState {
        ChainState {
            played: 0,
            total: 0,
        }
    }
}

const PENNIES: [[i32; 2]; 2] = [[1, -1], [-1, 1]];
/// Value (ad - bc) / (a + d - b - c) = 1/5, p = q = (2/5, 3/5).
const SKEWED: [[i32; 2]; 2] = [[2, -1], [-1, 1]];

fn spec(s: &str) -> GameSpec {
    s.parse().unwrap_or_else(|e| panic!("{s}: {e}"))
}

struct Solve;
impl GameVisitor for Solve {
    type Output = (f64, Vec<u128>, Vec<u128>, f64, f64, f64);
    /// value, nodes, no-saddle counts, NashConv of solved, uniform, first.
    fn visit<G: ExactGame>(self, g: &G) -> Self::Output {
        let s = exact::solve(g).unwrap();
        let solved = exact::nash_conv(g, exact::solved(g, &s)).unwrap().nash_conv;
        let uniform = Baseline::Uniform.nash_conv(g).unwrap().nash_conv;
        let first = Baseline::First.nash_conv(g).unwrap().nash_conv;
        (
            s.value,
            s.nodes_per_depth,
            s.no_saddle_per_depth,
            solved,
            uniform,
            first,
        )
    }
}

#[test]
fn matching_pennies_chain_by_hand() {
    let g = Chain {
        stage: PENNIES,
        stages: 3,
    };
    let s = exact::solve(&g).unwrap();
    assert!(s.value.abs() < 1e-12);
    // Histories 1, 4, 16; the table merges them by running total: {0}, {-1, 1},
    // {-2, 0, 2}.
    assert_eq!(s.nodes_per_depth, [1, 4, 16]);
    assert_eq!(s.no_saddle_per_depth, [1, 4, 16]);
    assert_eq!(s.states(), 1 + 2 + 3);
    // Uniform is the equilibrium of every stage.
    let nc = exact::nash_conv(&g, exact::uniform(&g)).unwrap();
    assert!(nc.nash_conv.abs() < 1e-12, "{nc:?}");
    // Always heads: each player gains 1 per stage by switching, 3 stages, both players.
    let nc = exact::nash_conv(&g, exact::first_action(&g)).unwrap();
    assert!((nc.nash_conv - 6.0).abs() < 1e-12, "{nc:?}");
}

#[test]
fn skewed_chain_by_hand() {
    let g = Chain {
        stage: SKEWED,
        stages: 3,
    };
    let s = exact::solve(&g).unwrap();
    assert!((s.value - 0.6).abs() < 1e-12, "{}", s.value);
    let root = s.table.get(&g.initial_state()).unwrap();
    assert!(
        (root.solution.row[0] - 0.4).abs() < 1e-12 && (root.solution.col[0] - 0.4).abs() < 1e-12
    );
    // Against uniform each player's best stage reply gains 1/4: NashConv 3 (1/4 + 1/4).
    let nc = exact::nash_conv(&g, exact::uniform(&g)).unwrap();
    assert!((nc.nash_conv - 1.5).abs() < 1e-12, "{nc:?}");
    assert!((nc.exploitability() - 0.75).abs() < 1e-12);
    let solved = exact::nash_conv(&g, exact::solved(&g, &s)).unwrap();
    assert!(solved.nash_conv.abs() < 1e-12, "{solved:?}");
}

#[test]
fn a_dominated_action_is_never_played() {
    // Row 2 is dominated by both others; without it the game is matching pennies.
    let g = spec("matrix:[[1,-1],[-1,1],[-2,-2]]");
    let GameSpec::Matrix(m) = &g else {
        panic!("{g:?}")
    };
    let s = exact::solve(m).unwrap();
    assert!(s.value.abs() < 1e-12);
    let root = &s.table[&m.initial_state()];
    assert!(
        root.solution.row[2].abs() < 1e-12 && (root.solution.row[0] - 0.5).abs() < 1e-12,
        "{root:?}"
    );
    // A saddle point: the dominated column is the column player's pure choice.
    let s =
        exact::solve(&smcts_dogfight::MatrixGame::new(&[vec![3.0, 1.0], vec![2.0, 0.0]]).unwrap())
            .unwrap();
    assert_eq!(s.value, 1.0);
    assert_eq!(s.no_saddle_per_depth, [0]);
}

#[test]
fn biased_rps_has_the_published_equilibrium() {
    let g = spec("brps");
    let (value, nodes, no_saddle, solved, uniform, _) = g.visit(Solve);
    assert!(value.abs() < 1e-12);
    assert_eq!((nodes, no_saddle), (vec![1], vec![1]));
    assert!(solved.abs() < 1e-12);
    // Against uniform: row 0 earns (0 - 0.25 + 0.5) / 3 = 1/12, the best reply; the
    // column player likewise 1/12 (by symmetry of the skew-symmetric matrix).
    assert!((uniform - 2.0 / 12.0).abs() < 1e-12, "{uniform}");
    let GameSpec::BiasedRps(m) = g else { panic!() };
    let s = exact::solve(&m).unwrap();
    let root = &s.table[&m.initial_state()];
    for (p, want) in root
        .solution
        .row
        .iter()
        .zip([1.0 / 16.0, 10.0 / 16.0, 5.0 / 16.0])
    {
        assert!((p - want).abs() < 1e-12, "{:?}", root.solution.row);
    }
}

#[test]
fn goofspiel_three_cards_counts_by_hand() {
    // 3 x 3 bids at the root, then 2 x 2, then the forced last cards: one level of
    // 9 histories after the root.
    let (value, nodes, _, solved, uniform, first) =
        spec("goofspiel:cards=3,returns=pd").visit(Solve);
    assert_eq!(nodes, [1, 9]);
    assert!(value.abs() < 1e-12);
    assert!(solved.abs() < 1e-9);
    assert!(uniform > 0.1, "{uniform}");
    // Both play their lowest card: each turn ties, every card is discarded. Bidding
    // 2, 3 then the forced 1 against 1, 2, 3 wins 3 and 2 and loses 1: +4 for
    // whoever deviates.
    assert!((first - 8.0).abs() < 1e-12, "{first}");
}

#[test]
fn solved_strategies_are_not_exploitable_and_uniform_is() {
    for s in [
        "oshi-zumo:coins=6,size=2,min-bid=1,utility=wtl",
        "oshi-zumo:coins=5,size=2,min-bid=1,utility=point",
        "oshi-zumo:coins=3,size=1,min-bid=0,horizon=6",
        "goofspiel:cards=4,order=ascending,returns=wl",
        "goofspiel:cards=4,order=2-4-1-3,returns=pd",
        "random:branching=3,depth=3,seed=792",
    ] {
        let (_, nodes, _, solved, uniform, _) = spec(s).visit(Solve);
        assert!(solved.abs() < 1e-9, "{s}: solved {solved}");
        assert!(uniform > 1e-3, "{s}: uniform {uniform}");
        assert!(nodes[0] == 1 && nodes.len() > 1, "{s}: {nodes:?}");
    }
}

#[test]
fn random_games_are_reproducible_and_depend_on_the_seed() {
    let a = spec("random:branching=3,depth=4,seed=792").visit(Solve);
    let b = spec("random:branching=3,depth=4,seed=792").visit(Solve);
    let c = spec("random:branching=3,depth=4,seed=793").visit(Solve);
    assert_eq!(a.0.to_bits(), b.0.to_bits());
    assert_ne!(a.0, c.0);
    assert_eq!(a.1, [1, 9, 81, 729]);
    assert!((0.0..1.0).contains(&a.0));
}

#[test]
fn oshi_zumo_first_bids_and_the_forced_bid() {
    let g = smcts_dogfight::games::OshiZumo::new(
        5,
        1,
        2,
        1000,
        smcts_dogfight::games::OshiZumoUtility::WinTieLose,
    )
    .unwrap();
    let s = g.initial_state();
    assert_eq!(g.num_actions(&s, Player::One), 4); // bids 2..5
    let t = g.transition(&s, 2, 0); // 4 against 2
    assert_eq!((t.coins, t.position), ([1, 3], 3));
    // One coin under the minimum bid of 2: the only bid is that coin.
    assert_eq!(g.num_actions(&t, Player::One), 1);
    assert_eq!(g.state_action_name(&t, Player::One, 0), "bid 1");
    let u = g.transition(&t, 0, 0); // 1 against 2: back to the centre
    assert_eq!((u.coins, u.position), ([0, 1], 2));
    assert!(!g.is_terminal(&u));
}

fn random_matrix(rng: &mut Rng, m: usize, n: usize, integers: bool) -> Vec<f64> {
    (0..m * n)
        .map(|_| {
            if integers {
                f64::from(rng.below(7)) - 3.0
            } else {
                rng.uniform(-1.0, 1.0)
            }
        })
        .collect()
}

#[test]
fn the_lp_agrees_with_the_9x9_solver() {
    let mut rng = Rng::new(15);
    for k in 0..3000 {
        let m = 1 + rng.below(9) as usize;
        let n = 1 + rng.below(9) as usize;
        let a = random_matrix(&mut rng, m, n, k % 2 == 0);
        let ours = lp::solve_lp(&a, m, n).unwrap();
        let theirs = solver::solve(&a, m, n).unwrap();
        assert!(
            (ours.solution.value - theirs.value).abs() < 1e-9,
            "{m}x{n} {a:?}: {ours:?} vs {theirs:?}"
        );
        assert_eq!(ours.saddle, lp::saddle_gap(&a, m, n) == 0.0);
    }
}

#[test]
fn the_lp_proves_its_value_on_large_games() {
    let mut rng = Rng::new(16);
    for k in 0..300 {
        let m = 1 + rng.below(40) as usize;
        let n = 1 + rng.below(40) as usize;
        let a = random_matrix(&mut rng, m, n, k % 3 == 0);
        let s = lp::solve_lp(&a, m, n).unwrap();
        for p in [&s.solution.row, &s.solution.col] {
            assert!(p.iter().all(|x| *x >= 0.0), "{p:?}");
            assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        // Any strategies bracket the true value: so these prove it within 1e-9.
        let (rg, cg) = (
            row_guarantee(&a, m, n, &s.solution.row),
            col_guarantee(&a, m, n, &s.solution.col),
        );
        assert!(cg - rg < 1e-9, "{m}x{n}: [{rg}, {cg}]");
        assert!(
            rg - 1e-12 <= s.solution.value && s.solution.value <= cg + 1e-12,
            "{rg} {} {cg}",
            s.solution.value
        );
    }
    // Rock-paper-scissors of 3 and of 25 actions (i beats i - 1, ..., i - 12): value 0,
    // uniform.
    for n in [3usize, 25] {
        let a: Vec<f64> = (0..n * n)
            .map(|k| {
                let d = (k / n + n - k % n) % n;
                if d == 0 {
                    0.0
                } else if d <= n / 2 {
                    1.0
                } else {
                    -1.0
                }
            })
            .collect();
        let s = lp::solve_lp(&a, n, n).unwrap();
        assert!(s.solution.value.abs() < 1e-12);
        assert!(
            s.solution
                .row
                .iter()
                .all(|p| (p - 1.0 / n as f64).abs() < 1e-9),
            "{:?}",
            s.solution.row
        );
    }
}

#[test]
fn the_lp_refuses_bad_matrices() {
    assert!(matches!(
        lp::solve_lp(&[], 0, 1),
        Err(Error::OutOfRange { .. })
    ));
    assert!(matches!(
        lp::solve_lp(&[1.0, 2.0], 1, 3),
        Err(Error::Inconsistent { .. })
    ));
    let e = lp::solve_lp(&[1.0, f64::NAN], 1, 2)
        .unwrap_err()
        .to_string();
    assert!(e.contains("matrix[0][1]"), "{e}");
}

#[test]
fn specs_read_back_and_errors_name_the_field() {
    for s in [
        "brps",
        "oshi-zumo:coins=10,size=3,min-bid=1,horizon=1000,utility=wtl",
        "goofspiel:cards=5,order=descending,returns=wl",
        "goofspiel:cards=3,order=2-3-1,returns=pd",
        "random:branching=3,depth=4,seed=792",
    ] {
        assert_eq!(spec(s).to_string(), s);
    }
    assert_eq!(
        spec("oshi-zumo").to_string(),
        "oshi-zumo:coins=50,size=3,min-bid=0,horizon=1000,utility=wtl"
    );
    assert_eq!(
        spec("goofspiel:order=3-1-2").to_string(),
        "goofspiel:cards=3,order=3-1-2,returns=wl"
    );
    let err = |s: &str| s.parse::<GameSpec>().unwrap_err().to_string();
    for (s, want) in [
        ("chess", "game: cannot read \"chess\": one of brps, matrix"),
        (
            "oshi-zumo:coins=64",
            "game.coins = 64 is not allowed: must be an integer in [1, 63]",
        ),
        (
            "oshi-zumo:coins=5,min-bid=6",
            "game.min-bid = 6 is not allowed: must be an integer in [0, 5]",
        ),
        ("oshi-zumo:size=0", "game.size = 0 is not allowed"),
        (
            "oshi-zumo:horizon=1001",
            "game.horizon = 1001 is not allowed",
        ),
        (
            "oshi-zumo:coins=ten",
            "game.coins: cannot read \"ten\": a whole number",
        ),
        (
            "oshi-zumo:utility=draw",
            "game.utility: cannot read \"draw\": one of wtl",
        ),
        (
            "oshi-zumo:coin=3",
            "game: cannot read \"coin\": one of the options coins",
        ),
        (
            "oshi-zumo:coins=3,coins=4",
            "game.coins is not allowed: given more than once (each option at most once)",
        ),
        // A bare key is a flag set to true (the one spec grammar), which coins refuses.
        (
            "oshi-zumo:coins",
            "game.coins: cannot read \"true\": a whole number",
        ),
        (
            "goofspiel:cards=17",
            "game.cards = 17 is not allowed: must be an integer in [1, 16]",
        ),
        (
            "goofspiel:order=1-1-2",
            "game.order is not allowed: must hold each point card 1 to 3 exactly once",
        ),
        ("goofspiel:order=1-x", "game.order: cannot read \"1-x\""),
        (
            "goofspiel:cards=4,order=1-2",
            "game.order is not allowed: must list 4 point cards",
        ),
        (
            "goofspiel:returns=total",
            "game.returns: cannot read \"total\": one of wl",
        ),
        ("random:depth=31", "game.depth = 31 is not allowed"),
        (
            "random:branching=64,depth=6",
            "game.depth is not allowed: branching^(2 depth) must be at most 2^60",
        ),
        (
            "random:seed=9007199254740992",
            "game.seed = 9007199254740992 is not allowed",
        ),
        ("brps:x=1", "game: cannot read \"x\""),
        ("matrix:[[1,2],[3]]", "matrix row 1 has 1 entries"),
        ("matrix:[[1,2]", "game.matrix"),
    ] {
        let e = err(s);
        assert!(e.contains(want), "{s}: {e}");
    }
}

#[test]
fn goofspiel_cards_are_named_by_the_hand() {
    let g = Goofspiel::new(Goofspiel::descending(4), GoofspielReturns::WinLoss).unwrap();
    let s = g.transition(&g.initial_state(), 0, 3); // 1 against 4
    assert_eq!(g.num_actions(&s, Player::One), 3);
    assert_eq!(g.state_action_name(&s, Player::One, 0), "card 2");
    assert_eq!(g.state_action_name(&s, Player::Two, 2), "card 3");
    assert_eq!(s.diff, -4);
}

#[test]
fn a_highly_degenerate_stage_game_is_solved_exactly() {
    // A 26 x 40 stage game of Oshi-Zumo(50, 3, 1) (successor values, many equal to 1)
    // on which pivots of round-off size (1e-12) once left a bracket of 0.69.
    let text = include_str!("../fixtures/lp-degenerate-26x40.txt");
    let (dims, rest) = text.split_once(" [").unwrap();
    let d: Vec<usize> = dims.split(' ').map(|x| x.parse().unwrap()).collect();
    let a: Vec<f64> = rest
        .trim()
        .trim_end_matches(']')
        .split(", ")
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(a.len(), d[0] * d[1]);
    let s = lp::solve_lp(&a, d[0], d[1]).unwrap();
    assert!(s.gap < 1e-9, "gap {}", s.gap);
}

mod parser {
    use proptest::prelude::*;
    use smcts_dogfight::games::GameSpec;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]
        /// No text panics the parser, and what it accepts prints as a spec it reads
        /// back to the same game.
        #[test]
        fn any_spec_parses_or_errs(
            name in prop::sample::select(vec!["brps", "matrix", "oshi-zumo", "goofspiel", "random", "x"]),
            opts in prop::collection::vec(
                (prop::sample::select(vec!["coins", "size", "min-bid", "horizon", "utility", "cards",
                    "order", "returns", "branching", "depth", "seed", "Coins", ""]),
                 prop::sample::select(vec!["0", "1", "3", "63", "64", "1000", "-1", "wtl", "point",
                    "pd", "wl", "descending", "3-1-2", "1-2", "2-2", "1e3", "", "[[1,2]]",
                    "18446744073709551616"])),
                0..4),
            junk in "\\PC{0,12}",
        ) {
            let text: Vec<String> = opts.iter().map(|(k, v)| format!("{k}={v}")).collect();
            for s in [format!("{name}:{}", text.join(",")), format!("{name}:{junk}"), junk.clone()] {
                if let Ok(spec) = s.parse::<GameSpec>() {
                    let again: GameSpec = spec.to_string().parse().unwrap();
                    prop_assert_eq!(again, spec);
                }
            }
        }
    }
}

/// A strategy tree over the 2-stage pennies chain: uniform at the root; after
/// (heads, tails) player 1 plays heads with probability `x[0]`, after (tails, heads)
/// with `x[1]`, player 2 uniform; no node after the other joint actions (uniform).
/// Both histories reach the same state (one stage played, total -1).
struct TwoNodes {
    x: [f64; 2],
}

impl exact::HistoryTree<ChainState> for TwoNodes {
    type Node = usize;
    fn root(&self) -> usize {
        0
    }
    fn child(&self, node: usize, a1: usize, a2: usize) -> Option<usize> {
        match (node, a1, a2) {
            (0, 0, 1) => Some(1),
            (0, 1, 0) => Some(2),
            _ => None,
        }
    }
    fn strategies(&self, node: usize, _: &ChainState) -> [Vec<f64>; 2] {
        let x = if node == 0 { 0.5 } else { self.x[node - 1] };
        [vec![x, 1.0 - x], vec![0.5, 0.5]]
    }
}

#[test]
fn a_tree_strategy_is_measured_by_history_not_by_state() {
    let g = Chain {
        stage: PENNIES,
        stages: 2,
    };
    // By hand: player 2's best reply in stage 2 against heads with probability x gains
    // |2x - 1|; player 1 gains nothing against player 2's uniform play, and the profile
    // is worth 0 to both. At the root, player 2 playing tails reaches (heads, tails)
    // with +1 and (tails, tails) with -1 then 0; heads reaches (heads, heads) with -1
    // then 0 and (tails, heads) with +1. With x = (1, 0.75): tails
    // (1 + 1 - 1) / 2 = 0.5, heads (-1 + 1 + 0.5) / 2 = 0.25, so NashConv 0.5; with
    // x = (0.75, 1), by symmetry, also 0.5. A best response that merged the two
    // histories' common state would give one of them 0.25.
    for x in [[1.0, 0.75], [0.75, 1.0]] {
        let nc = exact::nash_conv_of_tree(&g, &TwoNodes { x }).unwrap();
        assert!((nc.nash_conv - 0.5).abs() < 1e-12, "{x:?}: {nc:?}");
        assert!(nc.values[0].abs() < 1e-12 && nc.best_responses[0].abs() < 1e-12);
    }
    // Off the tree the profile is uniform: a tree of no nodes below the root at the
    // uniform strategy is uniform's NashConv, 0 here.
    let nc = exact::nash_conv_of_tree(&g, &TwoNodes { x: [0.5, 0.5] }).unwrap();
    assert!(nc.nash_conv.abs() < 1e-12, "{nc:?}");
}

#[test]
fn a_search_of_a_matrix_game_is_measured_by_its_root_strategy() {
    use smcts_dogfight::games::matrix_search as matrix;
    use smcts_dogfight::games::searched::{game_search, search_nash_conv};
    use smcts_dogfight::play::game_search::search_config;
    use smcts_dogfight::search::NoClock;
    let g = smcts_dogfight::games::matrix::biased_rps();
    for policy in ["smcts:policy=rm", "smcts:policy=exp3", "smcts:ties=0.01"] {
        let config = search_config("policy", &format!("{policy},iterations=3000")).unwrap();
        let mut s = game_search(&g, &config, 5).unwrap();
        s.complete(&NoClock).unwrap();
        let nc = search_nash_conv(&s).unwrap();
        let root = s.root_stats();
        let [x, y] = Player::BOTH.map(|p| root.final_distribution(p, &config).0);
        let e = matrix::exploitability(&g, &x, &y).unwrap();
        assert!(nc.nash_conv > 1e-3, "{policy}: {nc:?}");
        assert!(
            (nc.nash_conv - 2.0 * e).abs() < 1e-12,
            "{policy}: {nc:?} vs {e}"
        );
    }
}

/// NashConv of a search of Oshi-Zumo(5, 2, 1) after `iterations`.
fn oshi_zumo_search(policy: &str, iterations: u64, seed: u64) -> f64 {
    use smcts_dogfight::games::searched::{game_search, search_nash_conv};
    use smcts_dogfight::play::game_search::search_config;
    let GameSpec::OshiZumo(g) = spec("oshi-zumo:coins=5,size=2,min-bid=1") else {
        unreachable!()
    };
    let config = search_config("policy", &format!("{policy},iterations={iterations}")).unwrap();
    let mut s = game_search(&g, &config, seed).unwrap();
    s.complete(&smcts_dogfight::search::NoClock).unwrap();
    search_nash_conv(&s).unwrap().nash_conv
}

#[test]
fn rm_and_exp3_search_strategies_improve_with_iterations_on_oshi_zumo() {
    for policy in ["smcts:policy=rm", "smcts:policy=exp3"] {
        let early = oshi_zumo_search(policy, 1_000, 3);
        let late = oshi_zumo_search(policy, 100_000, 3);
        assert!(
            late < 0.8 * early,
            "{policy}: NashConv {early} after 1e3, {late} after 1e5"
        );
    }
}
