//! Every validation error is reached, names its field and states the rule.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use smcts_dogfight::aircraft::{AircraftParams, AircraftState};
use smcts_dogfight::rules::{Discount, Rules, Shaping, WinSet};
use smcts_dogfight::runner::{InitialConditions, PlayOptions, play};
use smcts_dogfight::{Dogfight, Error, MatrixGame, Player, Tactic};

const P: AircraftParams = AircraftParams::PAPER;

fn expect_err<T: std::fmt::Debug>(r: Result<T, Error>, words: &[&str]) -> Error {
    let e = r.expect_err("must be rejected");
    let msg = e.to_string();
    for w in words {
        assert!(msg.contains(w), "message {msg:?} lacks {w:?}");
    }
    e
}

fn with_a1(p: AircraftParams) -> Result<Dogfight, Error> {
    Dogfight::new([p, P], Rules::PAPER)
}

#[test]
fn aircraft_parameters() {
    let cases: Vec<(AircraftParams, &[&str])> = vec![
        (
            AircraftParams { speed: 0.0, ..P },
            &["aircraft1.speed", "[0.001, 10000]"],
        ),
        (AircraftParams { speed: -1.0, ..P }, &["aircraft1.speed"]),
        // Below any physical speed: the turn rate g / v tan(bank) would be infinite.
        (
            AircraftParams { speed: 5e-324, ..P },
            &["aircraft1.speed = 5e-324", "[0.001, 10000]"],
        ),
        // Subnormal numbers are refused even where the interval holds them.
        (
            AircraftParams {
                roll_rate: 1e-310,
                ..P
            },
            &["aircraft1.roll_rate = 1e-310", "normal number"],
        ),
        (
            AircraftParams {
                speed: f64::NAN,
                ..P
            },
            &["aircraft1.speed", "finite"],
        ),
        (
            AircraftParams {
                speed: f64::INFINITY,
                ..P
            },
            &["aircraft1.speed", "finite"],
        ),
        (
            AircraftParams {
                roll_rate: -0.1,
                ..P
            },
            &["aircraft1.roll_rate", "[0, 10000]"],
        ),
        (
            AircraftParams {
                bank_max: PI / 2.0,
                ..P
            },
            &["aircraft1.bank_max", "[0, "],
        ),
        (
            AircraftParams {
                bank_max: -0.1,
                ..P
            },
            &["aircraft1.bank_max"],
        ),
        (
            AircraftParams { dt: 0.0, ..P },
            &["aircraft1.dt", "[0.000001, 10]"],
        ),
        (AircraftParams { dt: 11.0, ..P }, &["aircraft1.dt"]),
        (
            AircraftParams { substeps: 0, ..P },
            &["aircraft1.substeps", "[1, 10000]"],
        ),
        (
            AircraftParams {
                substeps: 10_001,
                ..P
            },
            &["aircraft1.substeps"],
        ),
    ];
    for (p, words) in cases {
        let e = expect_err(with_a1(p), words);
        assert!(matches!(e, Error::OutOfRange { .. }), "{e:?}");
    }
    // Aircraft 2 is named as such.
    expect_err(
        Dogfight::new(
            [
                P,
                AircraftParams {
                    roll_rate: f64::NAN,
                    ..P
                },
            ],
            Rules::PAPER,
        ),
        &["aircraft2.roll_rate"],
    );
    // The two aircraft's substeps must line up.
    expect_err(
        Dogfight::new(
            [
                P,
                AircraftParams {
                    dt: 0.1,
                    substeps: 10,
                    ..P
                },
            ],
            Rules::PAPER,
        ),
        &["aircraft2.dt", "must equal aircraft1.dt"],
    );
    expect_err(
        Dogfight::new([P, AircraftParams { substeps: 10, ..P }], Rules::PAPER),
        &["aircraft2.substeps", "must equal"],
    );
    // The presets and a different roll rate per side are fine.
    Dogfight::new([AircraftParams::PAPER_SLOW_ROLL, P], Rules::PAPER).unwrap();
}

#[test]
fn rules() {
    let bad_win = |w: WinSet| {
        Dogfight::new(
            [P, P],
            Rules {
                win_set: w,
                ..Rules::PAPER
            },
        )
    };
    let w = WinSet::PAPER;
    expect_err(
        bad_win(WinSet { d_min: -0.1, ..w }),
        &["rules.win_set.d_min", "[0, 10000000]"],
    );
    expect_err(
        bad_win(WinSet { d_max: 0.1, ..w }),
        &["rules.win_set.d_max", "(0.1, 10000000]"],
    );
    expect_err(
        bad_win(WinSet {
            d_max: f64::NAN,
            ..w
        }),
        &["rules.win_set.d_max"],
    );
    expect_err(
        bad_win(WinSet {
            bearing_max: 0.0,
            ..w
        }),
        &["rules.win_set.bearing_max", "(0, pi]"],
    );
    expect_err(
        bad_win(WinSet {
            angle_off_max: 4.0,
            ..w
        }),
        &["rules.win_set.angle_off_max"],
    );
    expect_err(
        bad_win(WinSet {
            bearing_max: 2.0,
            angle_off_max: 2.0,
            ..w
        }),
        &[
            "rules.win_set.bearing_max + angle_off_max",
            "<= pi",
            "both hold",
        ],
    );
    let bad_shaping = |s: Shaping| {
        Dogfight::new(
            [P, P],
            Rules {
                shaping: s,
                ..Rules::PAPER
            },
        )
    };
    let s = Shaping::PAPER;
    expect_err(
        bad_shaping(Shaping { weight: 1.5, ..s }),
        &["rules.shaping.weight", "[0, 1]"],
    );
    expect_err(
        bad_shaping(Shaping { weight: -0.5, ..s }),
        &["rules.shaping.weight"],
    );
    expect_err(
        bad_shaping(Shaping { d_nom: -1.0, ..s }),
        &["rules.shaping.d_nom"],
    );
    expect_err(
        bad_shaping(Shaping { r_d: 0.0, ..s }),
        &["rules.shaping.r_d", "[0.000001, 10000000]"],
    );
    // Edge values that are allowed.
    bad_shaping(Shaping { weight: 0.0, ..s }).unwrap();
    bad_shaping(Shaping { weight: 1.0, ..s }).unwrap();
    bad_win(WinSet { d_min: 0.0, ..w }).unwrap();
}

#[test]
fn discount() {
    let d = Discount::PAPER;
    expect_err(
        Discount { gamma: 0.0, ..d }.validate(),
        &["gamma", "(0, 1]"],
    );
    expect_err(Discount { gamma: 1.01, ..d }.validate(), &["gamma"]);
    expect_err(
        Discount { horizon: 0, ..d }.validate(),
        &["horizon", "[1, 1000]"],
    );
    Discount { gamma: 1.0, ..d }.validate().unwrap();
}

#[test]
fn initial_states() {
    let game = Dogfight::paper();
    let ok = AircraftState::new(0.0, 0.0, 0.0, 0.0, &P);
    let cases: Vec<(AircraftState, &[&str])> = vec![
        (
            AircraftState { x: f64::NAN, ..ok },
            &["aircraft1.state.x", "finite"],
        ),
        (AircraftState { y: 2e6, ..ok }, &["aircraft1.state.y"]),
        (
            AircraftState {
                heading: f64::INFINITY,
                ..ok
            },
            &["aircraft1.state.heading"],
        ),
        (
            AircraftState { bank: 0.5, ..ok },
            &["aircraft1.state.bank", "[-0.40"],
        ),
    ];
    for (s, words) in cases {
        expect_err(game.initial_state(s, ok), words);
    }
    expect_err(
        game.initial_state(ok, AircraftState { bank: -1.0, ..ok }),
        &["aircraft2.state.bank"],
    );
    let ic = InitialConditions::DEFAULT;
    let mut rng = smcts_dogfight::Rng::new(0);
    expect_err(
        InitialConditions {
            half_width: 0.0,
            ..ic
        }
        .draw(&game, &mut rng),
        &["half_width"],
    );
    expect_err(
        InitialConditions { bank: 3.0, ..ic }.draw(&game, &mut rng),
        &["bank"],
    );
    // A bank the aircraft cannot fly is caught by the state check.
    expect_err(
        InitialConditions { bank: 1.0, ..ic }.draw(&game, &mut rng),
        &["state.bank"],
    );
}

#[test]
fn game_length_tactics_players_and_matrices() {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut smcts_dogfight::Rng::new(1))
        .unwrap();
    let (mut a, mut b) = (Tactic::Hold, Tactic::Hold);
    for k in [0, 100_001] {
        expect_err(
            play(
                &game,
                start,
                [&mut a, &mut b],
                0,
                PlayOptions {
                    k_game: k,
                    record_substeps: false,
                    record_reports: false,
                },
            ),
            &["k_game", "[1, 100000]"],
        );
    }
    expect_err("mg9".parse::<Tactic>(), &["depth", "[1, 3]"]);
    expect_err(
        "smcts-x".parse::<Tactic>(),
        &["tactic", "smcts-x", "one of"],
    );
    expect_err(Player::from_number(3), &["player", "1 or 2"]);
    assert_eq!(Player::from_number(2).unwrap(), Player::Two);
    expect_err(MatrixGame::new(&[]), &["empty"]);
    expect_err(MatrixGame::new(&[vec![1.0, 2.0], vec![1.0]]), &["row 1"]);
    expect_err(MatrixGame::new(&[vec![f64::NAN]]), &["NaN"]);
    expect_err(
        "sometimes".parse::<smcts_dogfight::TerminalCheck>(),
        &["substep or decision"],
    );
}

#[test]
fn an_angle_refused_is_told_in_radians_and_in_round_degrees() {
    use smcts_dogfight::{AircraftParams, AircraftState, Dogfight, Rules};
    let g = Dogfight::new([AircraftParams::PAPER; 2], Rules::PAPER).unwrap();
    let ok = AircraftState::new(0.0, 0.0, 0.0, 0.0, &AircraftParams::PAPER);
    let banked = AircraftState::new(0.0, 0.0, 0.0, 30f64.to_radians(), &AircraftParams::PAPER);
    let e = g.initial_state(banked, ok).unwrap_err().to_string();
    assert!(
        e.contains("[-23°, 23°]") && e.contains("30° given") && e.contains(" rad"),
        "{e}"
    );
    let fast = AircraftParams {
        roll_rate: 20_000.0,
        ..AircraftParams::PAPER
    };
    let e = fast.validate().unwrap_err().to_string();
    assert!(e.contains("°/s") && e.contains("rad/s"), "{e}");
    assert!(!e.contains("572957.795"), "degrees rounded: {e}");
}
