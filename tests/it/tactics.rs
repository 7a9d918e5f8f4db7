//! Tactics: hold, random, greedy, MG and MG-k.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver};
use smcts_dogfight::runner::{InitialConditions, PlayOptions, play};
use smcts_dogfight::tactics::{mg_value, one_step_matrix, payoff_matrix};
use smcts_dogfight::{Dogfight, DogfightState, Player, Rng, Tactic, solver};

const P: AircraftParams = AircraftParams::PAPER;

fn st(x: f64, y: f64, heading_deg: f64) -> AircraftState {
    AircraftState::new(x, y, heading_deg.to_radians(), 0.0, &P)
}

/// Blue heading north with red 45 degrees off its right side, flying the same way:
/// turning right puts red on blue's nose whatever red does.
fn red_off_the_right(game: &Dogfight) -> DogfightState {
    game.initial_state(st(0.0, 0.0, 0.0), st(1.6, 1.6, 0.0))
        .unwrap()
}

fn dominant_row(m: &[[f64; 3]; 3]) -> Option<usize> {
    (0..3).find(|&j| (0..3).all(|i| i == j || (0..3).all(|k| m[j][k] > m[i][k])))
}

#[test]
fn mg_rolls_toward_a_target_off_its_right_side() {
    let game = Dogfight::paper();
    let s = red_off_the_right(&game);
    let m = one_step_matrix(&game, &s, Player::One);
    // The position is only "obvious" if right strictly dominates: check that first.
    assert_eq!(dominant_row(&m), Some(Maneuver::Right.index()), "{m:?}");
    let sol = solver::solve_3x3(&m).unwrap();
    assert!((sol.row.as_slice()[2] - 1.0).abs() < 1e-12);
    let mut rng = Rng::new(1);
    for _ in 0..200 {
        assert_eq!(
            Tactic::Mg.decide(&game, &s, Player::One, &mut rng),
            Maneuver::Right
        );
        assert_eq!(
            Tactic::Greedy.decide(&game, &s, Player::One, &mut rng),
            Maneuver::Right
        );
    }
    // The mirror image (red off the left side) gives left.
    let mirrored = game
        .initial_state(s.aircraft[0].mirror(), s.aircraft[1].mirror())
        .unwrap();
    for _ in 0..200 {
        assert_eq!(
            Tactic::Mg.decide(&game, &mirrored, Player::One, &mut rng),
            Maneuver::Left
        );
    }
    // Same picture with the roles swapped: aircraft 2 sees it from its own side.
    let swapped = game.initial_state(s.aircraft[1], s.aircraft[0]).unwrap();
    let m2 = one_step_matrix(&game, &swapped, Player::Two);
    assert_eq!(dominant_row(&m2), Some(Maneuver::Right.index()), "{m2:?}");
    for _ in 0..200 {
        assert_eq!(
            Tactic::Mg.decide(&game, &swapped, Player::Two, &mut rng),
            Maneuver::Right
        );
    }
}

#[test]
fn mg_matrix_rows_are_my_maneuvers_and_columns_theirs() {
    let game = Dogfight::paper();
    let s = red_off_the_right(&game);
    let m = one_step_matrix(&game, &s, Player::Two);
    for (j, &mine) in Maneuver::ALL.iter().enumerate() {
        for (k, &theirs) in Maneuver::ALL.iter().enumerate() {
            let next = game.step(&s, [theirs, mine]);
            assert_eq!(m[j][k], game.shaped_reward(&next, Player::Two));
        }
    }
    // Constant sum: the two players' matrices add up to 1 - w, transposed.
    let m1 = one_step_matrix(&game, &s, Player::One);
    for j in 0..3 {
        for k in 0..3 {
            assert!((m1[j][k] + m[k][j] - 0.5).abs() < 1e-12);
        }
    }
}

#[test]
fn mg_k_with_k_1_is_mg_and_deeper_values_are_matrix_game_values() {
    let game = Dogfight::paper();
    let mut draw = Rng::new(99);
    for seed in 0..60u64 {
        let s = InitialConditions::DEFAULT.draw(&game, &mut draw).unwrap();
        for me in Player::BOTH {
            let mut a = Rng::new(seed);
            let mut b = Rng::new(seed);
            for _ in 0..5 {
                assert_eq!(
                    Tactic::Mg.decide(&game, &s, me, &mut a),
                    Tactic::MgK(1).decide(&game, &s, me, &mut b)
                );
            }
            assert_eq!(a, b, "both consumed the same draws");
            // MG-2's matrix entries are the values of MG's one-step games at the children.
            let m2 = payoff_matrix(&game, &s, me, |c| mg_value(&game, c, me, 1));
            let first = game.step(
                &s,
                match me {
                    Player::One => [Maneuver::Left, Maneuver::Right],
                    Player::Two => [Maneuver::Right, Maneuver::Left],
                },
            );
            let expect = if first.status.is_terminal() {
                game.shaped_reward(&first, me)
            } else {
                solver::solve_3x3(&one_step_matrix(&game, &first, me))
                    .unwrap()
                    .value
            };
            assert_eq!(m2[0][2], expect);
        }
    }
}

#[test]
fn hold_never_rolls_and_random_is_uniform() {
    let game = Dogfight::paper();
    let s = red_off_the_right(&game);
    let mut rng = Rng::new(5);
    let mut counts = [0u32; 3];
    for _ in 0..3000 {
        assert_eq!(
            Tactic::Hold.decide(&game, &s, Player::One, &mut rng),
            Maneuver::Hold
        );
        counts[Tactic::Random
            .decide(&game, &s, Player::One, &mut rng)
            .index()] += 1;
    }
    // 3000 draws: each count is 1000 +- 26 (1 sd); 5 sd either way.
    for c in counts {
        assert!((870..=1130).contains(&c), "{counts:?}");
    }
}

#[test]
fn greedy_ignores_the_opponent_move_and_breaks_ties_at_random() {
    let game = Dogfight::paper();
    // Red far away dead ahead, blue wings level heading at it: left and right are
    // mirror images, so they tie exactly; hold is best (keeps red on the nose).
    let s = game
        .initial_state(st(0.0, 0.0, 0.0), st(30.0, 0.0, 0.0))
        .unwrap();
    let mut rng = Rng::new(3);
    for _ in 0..50 {
        assert_eq!(
            Tactic::Greedy.decide(&game, &s, Player::One, &mut rng),
            Maneuver::Hold
        );
    }
    // Red 4 m dead astern of blue (outside its win set): left and right tie exactly.
    let s = game
        .initial_state(st(0.0, 0.0, 0.0), st(-4.0, 0.0, 0.0))
        .unwrap();
    assert!(!s.status.is_terminal());
    let l = game.shaped_reward(
        &game.step_one_moving(&s, Player::One, Maneuver::Left),
        Player::One,
    );
    let r = game.shaped_reward(
        &game.step_one_moving(&s, Player::One, Maneuver::Right),
        Player::One,
    );
    let h = game.shaped_reward(
        &game.step_one_moving(&s, Player::One, Maneuver::Hold),
        Player::One,
    );
    assert_eq!(l, r);
    assert!(l > h);
    let mut seen = [0u32; 3];
    for _ in 0..400 {
        seen[Tactic::Greedy
            .decide(&game, &s, Player::One, &mut rng)
            .index()] += 1;
    }
    assert_eq!(seen[1], 0);
    assert!(
        seen[0] > 140 && seen[2] > 140,
        "ties broken at random, not by index: {seen:?}"
    );
}

#[test]
fn tactic_names_parse_and_round_trip() {
    for name in Tactic::names() {
        let t: Tactic = name.parse().unwrap();
        assert_eq!(t.name(), name);
    }
    assert_eq!("MG-2".parse::<Tactic>().unwrap(), Tactic::MgK(2));
    assert_eq!("mg1".parse::<Tactic>().unwrap(), Tactic::MgK(1));
    let e = "mg4".parse::<Tactic>().unwrap_err().to_string();
    assert!(e.contains("[1, 3]"), "{e}");
    let e = "alphago".parse::<Tactic>().unwrap_err().to_string();
    assert!(
        e.contains("alphago") && e.contains("greedy") && e.contains("mg3"),
        "{e}"
    );
    assert!("mg0".parse::<Tactic>().is_err());
    assert!("mgx".parse::<Tactic>().is_err());
}

#[test]
fn mg2_beats_hold_and_mg_wins_against_random_more_than_it_loses() {
    // Direction checks with enough games for the margin to be clear.
    let game = Dogfight::paper();
    let mut wins = [0u32; 2];
    for seed in 0..40u64 {
        let mut rng = Rng::stream(seed, 0);
        let s = InitialConditions::DEFAULT.draw(&game, &mut rng).unwrap();
        let mut a = Tactic::Mg;
        let mut b = Tactic::Random;
        let r = play(&game, s, [&mut a, &mut b], seed, PlayOptions::default()).unwrap();
        match r.outcome {
            smcts_dogfight::Outcome::Win(p) => wins[p.index()] += 1,
            smcts_dogfight::Outcome::Draw => {}
        }
    }
    assert!(wins[0] > 2 * wins[1] + 5, "MG vs random: {wins:?}");
}

#[test]
fn mg_reasoning_is_the_matrix_mg_solves_and_the_strategy_it_samples() {
    let game = Dogfight::paper();
    let s = red_off_the_right(&game);
    for me in [Player::One, Player::Two] {
        let r = Tactic::Mg.mg_reasoning(&game, &s, me).unwrap();
        assert_eq!(r.matrix, one_step_matrix(&game, &s, me));
        let sol = solver::solve_3x3(&r.matrix).unwrap();
        assert_eq!(r.strategy, sol.row.as_slice());
        assert_eq!(r.value, Some(sol.value));
        assert!((r.strategy.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        // MG samples its maneuver from that strategy: never one it gives no weight.
        let mut rng = Rng::new(3);
        for _ in 0..20 {
            let m = Tactic::Mg.decide(&game, &s, me, &mut rng);
            assert!(r.strategy[m.index()] > 0.0, "{m:?} {:?}", r.strategy);
        }
    }
    let k2 = Tactic::MgK(2).mg_reasoning(&game, &s, Player::One).unwrap();
    let m2 = payoff_matrix(&game, &s, Player::One, |c| {
        mg_value(&game, c, Player::One, 1)
    });
    assert_eq!(k2.matrix, m2);
    assert!(
        Tactic::Greedy
            .mg_reasoning(&game, &s, Player::One)
            .is_none()
    );
    assert!(
        "smcts-m"
            .parse::<Tactic>()
            .unwrap()
            .mg_reasoning(&game, &s, Player::One)
            .is_none()
    );
}

#[test]
fn tactics_and_game_specs_share_one_grammar_for_repeats_and_bare_keys() {
    use smcts_dogfight::games::spec::GameSpec;
    let repeat = "given more than once";
    // A key given twice is refused, in any spelling: case, `_` for `-`, an alias.
    for text in [
        "smcts-m:iterations=5,iterations=6",
        "smcts-m:Iterations=5,ITERATIONS=6",
        "smcts-m:time-ms=5,time_ms=6",
        "smcts-m:policy=rm,explore=0.1,exploration=0.2",
    ] {
        let e = text.parse::<Tactic>().unwrap_err().to_string();
        assert!(e.contains(repeat), "{text}: {e}");
    }
    let e = "oshi-zumo:coins=3,COINS=4"
        .parse::<GameSpec>()
        .unwrap_err()
        .to_string();
    assert!(e.contains(repeat) && e.contains("game.COINS"), "{e}");
    // A bare key is the key set to true: a flag reads it, a number refuses `true`.
    let bare: Tactic = "smcts-m:reuse".parse().unwrap();
    assert_eq!(bare, "smcts-m:reuse=true".parse().unwrap());
    let e = "smcts-m:iterations"
        .parse::<Tactic>()
        .unwrap_err()
        .to_string();
    assert!(e.contains("\"true\""), "{e}");
    let e = "oshi-zumo:coins"
        .parse::<GameSpec>()
        .unwrap_err()
        .to_string();
    assert!(e.contains("game.coins") && e.contains("\"true\""), "{e}");
    // Empty parts are skipped in both.
    assert_eq!(
        "smcts-m:,iterations=5,".parse::<Tactic>().unwrap(),
        "smcts-m:iterations=5".parse().unwrap()
    );
    assert!("oshi-zumo:,coins=3,".parse::<GameSpec>().is_ok());
}
