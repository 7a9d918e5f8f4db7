//! The tabulated fast path of the dynamics against the step-by-step reference.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver};
use smcts_dogfight::rules::{Rules, TerminalCheck};
use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::{Dogfight, DogfightState, Player, Rng};

fn close(a: &DogfightState, b: &DogfightState, tol: f64) -> bool {
    a.tick == b.tick
        && a.status == b.status
        && a.aircraft.iter().zip(&b.aircraft).all(|(x, y)| {
            (x.x - y.x).abs() < tol
                && (x.y - y.y).abs() < tol
                && smcts_dogfight::aircraft::wrap_angle(x.heading - y.heading).abs() < tol
                && x.bank == y.bank
        })
}

fn compare(game: &Dogfight, seed: u64, games: usize, len: usize) -> (usize, usize) {
    let mut rng = Rng::new(seed);
    let mut wins = 0;
    let mut steps = 0;
    for _ in 0..games {
        let mut fast = InitialConditions::DEFAULT.draw(game, &mut rng).unwrap();
        let mut slow = fast;
        for _ in 0..len {
            let m = [
                Maneuver::ALL[rng.below(3) as usize],
                Maneuver::ALL[rng.below(3) as usize],
            ];
            fast = game.step(&fast, m);
            slow = game.step_reference(&slow, m);
            steps += 1;
            assert!(close(&fast, &slow, 1e-9), "fast {fast:?}\nslow {slow:?}");
            // Keep the two in lock-step so errors cannot compound past the check.
            fast = slow;
            if slow.status.is_terminal() {
                wins += 1;
                break;
            }
        }
    }
    (wins, steps)
}

#[test]
fn fast_path_agrees_with_reference_substep_checks() {
    let (wins, steps) = compare(&Dogfight::paper(), 1, 3000, 70);
    assert!(
        wins > 100 && steps > 10_000,
        "{wins} wins in {steps} steps: test must cover wins"
    );
}

#[test]
fn fast_path_agrees_with_reference_decision_checks_and_slow_roll() {
    let rules = Rules {
        check: TerminalCheck::Decision,
        ..Rules::PAPER
    };
    let game = Dogfight::new(
        [AircraftParams::PAPER_SLOW_ROLL, AircraftParams::PAPER],
        rules,
    )
    .unwrap();
    let (wins, _) = compare(&game, 2, 1500, 70);
    assert!(wins > 50);
    let game = Dogfight::new(
        [AircraftParams::PAPER, AircraftParams::PAPER_SLOW_ROLL],
        Rules::PAPER,
    )
    .unwrap();
    compare(&game, 3, 1500, 70);
}

#[test]
fn one_moving_fast_path_agrees_with_reference() {
    let game = Dogfight::paper();
    let mut rng = Rng::new(6);
    let mut wins = 0;
    for _ in 0..3000 {
        let s = InitialConditions::DEFAULT.draw(&game, &mut rng).unwrap();
        for p in Player::BOTH {
            for m in Maneuver::ALL {
                let a = game.step_one_moving(&s, p, m);
                let b = game.step_one_moving_reference(&s, p, m);
                assert!(close(&a, &b, 1e-9), "{a:?}\n{b:?}");
                assert_eq!(a.aircraft[p.other().index()], s.aircraft[p.other().index()]);
                wins += usize::from(a.status.is_terminal());
            }
        }
    }
    assert!(wins > 100, "{wins}");
}

#[test]
fn off_lattice_banks_fall_back_to_the_reference() {
    let game = Dogfight::paper();
    let p = AircraftParams::PAPER;
    let a = AircraftState::new(0.0, 0.0, 0.3, 7f64.to_radians(), &p);
    let b = AircraftState::new(4.0, 1.0, -0.2, -3f64.to_radians(), &p);
    let s = game.initial_state(a, b).unwrap();
    let m = [Maneuver::Hold, Maneuver::Right];
    assert_eq!(game.step(&s, m), game.step_reference(&s, m));
}

#[test]
fn recorded_substeps_end_where_the_step_ends() {
    let game = Dogfight::paper();
    let mut rng = Rng::new(4);
    for _ in 0..300 {
        let s = InitialConditions::DEFAULT.draw(&game, &mut rng).unwrap();
        let m = [Maneuver::Left, Maneuver::Right];
        let mut out = Vec::new();
        let r = game.step_recording(&s, m, &mut out);
        assert_eq!(r, game.step(&s, m));
        assert_eq!(out.len() as u32, r.tick - s.tick);
        assert_eq!(*out.last().unwrap(), r.aircraft);
    }
}

#[test]
fn successors_are_the_nine_transitions() {
    let game = Dogfight::paper();
    let mut rng = Rng::new(5);
    for _ in 0..100 {
        let s = InitialConditions::DEFAULT.draw(&game, &mut rng).unwrap();
        let all = game.successors(&s);
        for (i, row) in all.iter().enumerate() {
            for (j, next) in row.iter().enumerate() {
                assert_eq!(*next, game.step(&s, [Maneuver::ALL[i], Maneuver::ALL[j]]));
            }
        }
    }
}
