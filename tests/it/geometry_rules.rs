//! Geometry identities, win sets and rewards.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use proptest::prelude::*;
use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver};
use smcts_dogfight::geometry::{relative, relative_cos};
use smcts_dogfight::rules::{
    Discount, Rules, Shaping, Status, TerminalCheck, WinSet, shaped_reward, shaping_term,
    terminal_reward,
};
use smcts_dogfight::{Dogfight, Player, SimultaneousGame};

const P: AircraftParams = AircraftParams::PAPER;

fn st(x: f64, y: f64, heading_deg: f64) -> AircraftState {
    AircraftState::new(x, y, heading_deg.to_radians(), 0.0, &P)
}

fn arb_state() -> impl Strategy<Value = AircraftState> {
    (-5.0f64..5.0, -5.0f64..5.0, -PI..PI, -0.4f64..0.4)
        .prop_map(|(x, y, h, b)| AircraftState::new(x, y, h, b, &P))
}

#[test]
fn hand_computed_bearing_and_angle_off() {
    // Blue at the origin heading north; red 2 m north heading east.
    let blue = st(0.0, 0.0, 0.0);
    let red = st(2.0, 0.0, 90.0);
    let r1 = relative(&blue, &red);
    assert!(r1.bearing.abs() < 1e-12, "red is on blue's nose");
    assert!((r1.angle_off - PI / 2.0).abs() < 1e-12, "red flies across");
    assert!((r1.range - 2.0).abs() < 1e-15);
    let r2 = relative(&red, &blue);
    assert!(
        (r2.bearing - PI / 2.0).abs() < 1e-12,
        "blue is abeam of red"
    );
    assert!(
        (r2.angle_off - PI).abs() < 1e-12,
        "blue points straight at red"
    );
    // 45 degrees off the nose.
    let r = relative(&st(0.0, 0.0, 45.0), &st(1.0, 0.0, 0.0));
    assert!((r.bearing - PI / 4.0).abs() < 1e-12 && r.angle_off.abs() < 1e-12);
}

#[test]
fn zero_range_is_neutral_and_never_a_win() {
    let a = st(1.0, 1.0, 10.0);
    let b = st(1.0, 1.0, 10.0);
    let r = relative(&a, &b);
    assert_eq!((r.bearing, r.angle_off, r.range), (PI / 2.0, PI / 2.0, 0.0));
    let game = Dogfight::paper();
    assert_eq!(game.status_of(&[a, b]), Status::Ongoing);
    let s = game.initial_state(a, b).unwrap();
    let rs = game.shaped_rewards(&s);
    assert_eq!(rs[0], rs[1]);
}

#[test]
fn win_set_membership_by_hand() {
    let game = Dogfight::paper();
    // Blue 2 m behind red, both north: blue wins.
    assert_eq!(
        game.status_of(&[st(0.0, 0.0, 0.0), st(2.0, 0.0, 0.0)]),
        Status::Won(Player::One)
    );
    // Swapped roles: red wins.
    assert_eq!(
        game.status_of(&[st(2.0, 0.0, 0.0), st(0.0, 0.0, 0.0)]),
        Status::Won(Player::Two)
    );
    // Too far (3.5 m), too close (0.05 m), head-on (angle-off 180 deg): nobody.
    for pair in [
        [st(0.0, 0.0, 0.0), st(3.5, 0.0, 0.0)],
        [st(0.0, 0.0, 0.0), st(0.05, 0.0, 0.0)],
        [st(0.0, 0.0, 0.0), st(2.0, 0.0, 180.0)],
    ] {
        assert_eq!(game.status_of(&pair), Status::Ongoing, "{pair:?}");
    }
    // Bearing just inside / outside 30 deg at 2 m.
    let at = |deg: f64| {
        st(
            2.0 * deg.to_radians().cos(),
            2.0 * deg.to_radians().sin(),
            0.0,
        )
    };
    assert_eq!(
        game.status_of(&[st(0.0, 0.0, 0.0), at(29.9)]),
        Status::Won(Player::One)
    );
    assert_eq!(
        game.status_of(&[st(0.0, 0.0, 0.0), at(30.1)]),
        Status::Ongoing
    );
    // Angle-off just inside / outside 60 deg, target on the nose.
    assert_eq!(
        game.status_of(&[st(0.0, 0.0, 0.0), st(2.0, 0.0, 59.9)]),
        Status::Won(Player::One)
    );
    assert_eq!(
        game.status_of(&[st(0.0, 0.0, 0.0), st(2.0, 0.0, 60.1)]),
        Status::Ongoing
    );
}

proptest! {
    #[test]
    fn bearing_plus_angle_off_is_pi(a in arb_state(), b in arb_state()) {
        let r1 = relative(&a, &b);
        let r2 = relative(&b, &a);
        prop_assume!(r1.range > 1e-9);
        prop_assert!((r1.bearing + r2.angle_off - PI).abs() < 1e-9);
        prop_assert!((r2.bearing + r1.angle_off - PI).abs() < 1e-9);
        prop_assert!((0.0..=PI).contains(&r1.bearing) && (0.0..=PI).contains(&r1.angle_off));
        prop_assert_eq!(r1.range, r2.range);
    }

    /// The two win sets never both hold, even on the cosine test's boundaries, for any
    /// win set that validates.
    #[test]
    fn win_sets_never_both_hold(a in arb_state(), b in arb_state(),
        psi in 0.01f64..PI, phi in 0.01f64..PI) {
        let ws = WinSet { bearing_max: psi, angle_off_max: phi, ..WinSet::PAPER };
        prop_assume!(ws.validate().is_ok());
        let t = ws.test();
        let both = t.contains(&relative_cos(&a, &b)) && t.contains(&relative_cos(&b, &a));
        prop_assert!(!both);
    }

    /// Rbar_1 + Rbar_2 = 1 and so R^s_1 + R^s_2 = 1 - w, and the normalised values sum to 1.
    #[test]
    fn shaped_rewards_are_constant_sum(a in arb_state(), b in arb_state(), w in 0.0f64..=1.0) {
        let shaping = Shaping { weight: w, ..Shaping::PAPER };
        let r1 = relative(&a, &b);
        let r2 = relative(&b, &a);
        prop_assert!((shaping_term(&r1, &shaping) + shaping_term(&r2, &shaping) - 1.0).abs() < 1e-12);
        for status in [Status::Ongoing, Status::Won(Player::One), Status::Won(Player::Two)] {
            let s1 = shaped_reward(status, Player::One, &r1, &shaping);
            let s2 = shaped_reward(status, Player::Two, &r2, &shaping);
            prop_assert!((s1 + s2 - (1.0 - w)).abs() < 1e-12);
            let (lo, hi) = shaping.bounds();
            prop_assert!(s1 >= lo - 1e-12 && s1 <= hi + 1e-12);
            let d = Discount::PAPER;
            let n1 = d.normalise(d.value(&[s1]), lo, hi);
            let n2 = d.normalise(d.value(&[s2]), lo, hi);
            prop_assert!((n1 + n2 - 1.0).abs() < 1e-12 && (0.0..=1.0).contains(&n1));
        }
    }
}

#[test]
fn shaping_term_as_printed() {
    let s = Shaping::PAPER;
    // Dead astern of the target at d_nom: Rbar = 1/2 + 1/2 * 1 * 1 = 1.
    let best = relative(&st(0.0, 0.0, 0.0), &st(2.0, 0.0, 0.0));
    assert!((shaping_term(&best, &s) - 1.0).abs() < 1e-12);
    // Target dead astern of me: Rbar = 1/2 - 1/2 = 0.
    let worst = relative(&st(2.0, 0.0, 0.0), &st(0.0, 0.0, 0.0));
    assert!(shaping_term(&worst, &s).abs() < 1e-12);
    // Range factor exp(-|d - d_nom| / r_d) at d = 20 m: exp(-1).
    let far = relative(&st(0.0, 0.0, 0.0), &st(20.0, 0.0, 0.0));
    assert!((shaping_term(&far, &s) - (0.5 + 0.5 * (-1.0f64).exp())).abs() < 1e-12);
    // Terminal reward.
    assert_eq!(terminal_reward(Status::Won(Player::One), Player::One), 1.0);
    assert_eq!(terminal_reward(Status::Won(Player::One), Player::Two), -1.0);
    assert_eq!(terminal_reward(Status::Ongoing, Player::Two), 0.0);
}

#[test]
fn discounted_value_and_absorbing_terminal() {
    let d = Discount {
        gamma: 0.5,
        horizon: 4,
    };
    assert_eq!(d.total_weight(), 1.0 + 0.5 + 0.25 + 0.125);
    assert_eq!(d.value(&[1.0, 2.0, 3.0, 4.0]), 1.0 + 1.0 + 0.75 + 0.5);
    // Longer sequences are cut at the horizon.
    assert_eq!(d.value(&[1.0, 2.0, 3.0, 4.0, 100.0]), 3.25);
    // A playout that ended in a terminal state after 2 steps keeps its last reward.
    assert_eq!(d.value(&[1.0, 2.0]), 1.0 + 1.0 + 0.5 + 0.25);
    assert_eq!(d.value(&[]), 0.0);
    // Normalisation maps [lo, hi] per step onto [0, 1].
    let w = 0.5;
    assert!((d.normalise(d.value(&[1.0]), -w, 1.0) - 1.0).abs() < 1e-15);
    assert!(d.normalise(d.value(&[-w]), -w, 1.0).abs() < 1e-15);
    // Winning at once beats loitering near a win: with absorption, a win now is worth
    // the full horizon of +1s.
    let win_now = d.value(&[1.0]);
    let loiter = d.value(&[0.99, 0.99, 0.99, 0.99]);
    assert!(win_now > loiter);
}

#[test]
fn substep_check_catches_a_pass_through_the_zone() {
    // Aircraft close at up to 5 m/s and the zone is under 3 m deep, so a pair can fly
    // through it between two decisions. Search the starts with red ahead of blue on
    // various headings for one where the decision check misses a win that the substep
    // check sees.
    let sub = Dogfight::paper();
    let dec = Dogfight::new(
        [P, P],
        Rules {
            check: TerminalCheck::Decision,
            ..Rules::PAPER
        },
    )
    .unwrap();
    let mut found = false;
    'outer: for i in 0..40 {
        for j in 0..36 {
            let blue = st(0.0, 0.0, 0.0);
            let red = AircraftState::new(
                0.5 + 0.1 * f64::from(i),
                0.0,
                f64::from(j * 10).to_radians(),
                0.0,
                &P,
            );
            let Ok(s) = sub.initial_state(blue, red) else {
                continue;
            };
            if s.status.is_terminal() {
                continue;
            }
            let m = [Maneuver::Hold, Maneuver::Hold];
            let a = sub.step(&s, m);
            let b = dec.step(&s, m);
            if a.status.is_terminal() && !b.status.is_terminal() {
                // The substep check stopped the clock inside the maneuver.
                assert!(a.time < 1.0 && a.tick < 20, "{a:?}");
                assert_eq!(b.time, 1.0);
                assert_eq!(sub.status_of(&b.aircraft), Status::Ongoing);
                found = true;
                break 'outer;
            }
        }
    }
    assert!(
        found,
        "no start where the zone is flown through between decisions"
    );
}

#[test]
fn win_freezes_the_state_and_terminal_is_absorbing() {
    let game = Dogfight::paper();
    // Red 3.3 m ahead of blue, same heading and speed: the range never closes.
    let blue = st(0.0, 0.0, 0.0);
    let red = st(3.3, 0.0, 0.0);
    let s = game.initial_state(blue, red).unwrap();
    assert!(!s.status.is_terminal());
    // Red holds and blue holds: range stays 3.3 m, no win.
    let n = game.step(&s, [Maneuver::Hold, Maneuver::Hold]);
    assert_eq!(n.status, Status::Ongoing);
    // With red held still (the greedy look-ahead), blue closes and enters the zone
    // 0.12 s into the maneuver; the state freezes there.
    let w = game.step_one_moving(&s, Player::One, Maneuver::Hold);
    assert_eq!(w.status, Status::Won(Player::One));
    assert!(w.tick < 20 && w.time < 1.0);
    assert_eq!(w.aircraft[1], s.aircraft[1], "red was held still");
    // Terminal states do not move.
    assert_eq!(game.step(&w, [Maneuver::Left, Maneuver::Right]), w);
    assert!(game.is_terminal(&w));
    assert_eq!(game.rewards(&w), [1.0, -1.0]);
}
