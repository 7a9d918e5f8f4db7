//! The aircraft model against hand-derived cases, symmetry and invariance.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use proptest::prelude::*;
use smcts_dogfight::aircraft::{
    AircraftParams, AircraftState, GRAVITY, Maneuver, fly, fly_sequence, substep, wrap_angle,
};

const P: AircraftParams = AircraftParams::PAPER;

fn state(x: f64, y: f64, heading_deg: f64, bank_deg: f64) -> AircraftState {
    AircraftState::new(x, y, heading_deg.to_radians(), bank_deg.to_radians(), &P)
}

#[test]
fn hold_at_zero_bank_flies_straight_at_constant_speed() {
    let s0 = state(1.0, -2.0, 30.0, 0.0);
    let s = fly(&s0, Maneuver::Hold, &P);
    let dist = P.speed * P.maneuver_time();
    let h = 30f64.to_radians();
    assert!((s.x - (1.0 + dist * h.cos())).abs() < 1e-12, "x {}", s.x);
    assert!((s.y - (-2.0 + dist * h.sin())).abs() < 1e-12, "y {}", s.y);
    assert_eq!(s.heading, s0.heading);
    assert_eq!(s.bank, 0.0);
    assert_eq!(s.v, P.speed);
}

#[test]
fn one_maneuver_is_twenty_substeps_of_a_twentieth_second() {
    let s0 = state(0.0, 0.0, 0.0, 10.0);
    let mut s = s0;
    for _ in 0..20 {
        s = substep(&s, Maneuver::Right, &P);
    }
    assert_eq!(s, fly(&s0, Maneuver::Right, &P));
    assert!((P.maneuver_time() - 1.0).abs() < 1e-15);
}

#[test]
fn full_bank_turn_matches_coordinated_turn_rate_and_radius() {
    // Start at the bank limit and hold it: a steady turn.
    let s0 = state(0.0, 0.0, 0.0, 23.0);
    let bank = 23f64.to_radians();
    let rate = GRAVITY / P.speed * bank.tan(); // rad/s
    let radius = P.speed * P.speed / (GRAVITY * bank.tan());
    let s = fly(&s0, Maneuver::Hold, &P);
    // The heading update is exact for a constant bank.
    let turned = wrap_angle(s.heading - s0.heading);
    assert!((turned - wrap_angle(rate * P.maneuver_time())).abs() < 1e-12);
    // Held at a constant bank, the semi-implicit Euler track is a regular polygon: all
    // its vertices lie on one circle (checked to 1e-9 over 10 s, so nothing drifts),
    // whose radius matches v^2 / (g tan bank) within the Euler error O(v dt).
    let mut pts = vec![];
    let mut cur = s0;
    for _ in 0..200 {
        cur = substep(&cur, Maneuver::Hold, &P);
        pts.push((cur.x, cur.y));
    }
    let (cx, cy) = circumcentre(pts[0], pts[7], pts[19]);
    let r0 = ((pts[0].0 - cx).powi(2) + (pts[0].1 - cy).powi(2)).sqrt();
    for &(x, y) in &pts {
        let r = ((x - cx).powi(2) + (y - cy).powi(2)).sqrt();
        assert!((r - r0).abs() < 1e-9, "off the circle: {r} vs {r0}");
    }
    let dtheta = rate * P.dt;
    let discrete = P.speed * P.dt / (2.0 * (dtheta / 2.0).sin());
    assert!(
        (r0 - discrete).abs() < 1e-9,
        "{r0} vs polygon radius {discrete}"
    );
    let euler_bound = P.speed * P.dt;
    assert!(
        (r0 - radius).abs() < euler_bound,
        "radius {r0} vs analytical {radius}"
    );
    // Sanity of the hand numbers: 1.666 rad/s and 1.50 m at the paper's settings.
    assert!(
        (rate - 1.6664).abs() < 1e-3 && (radius - 1.5002).abs() < 1e-3,
        "{rate} {radius}"
    );
}

fn circumcentre(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> (f64, f64) {
    let d = 2.0 * (a.0 * (b.1 - c.1) + b.0 * (c.1 - a.1) + c.0 * (a.1 - b.1));
    let n = |p: (f64, f64)| p.0 * p.0 + p.1 * p.1;
    let ux = (n(a) * (b.1 - c.1) + n(b) * (c.1 - a.1) + n(c) * (a.1 - b.1)) / d;
    let uy = (n(a) * (c.0 - b.0) + n(b) * (a.0 - c.0) + n(c) * (b.0 - a.0)) / d;
    (ux, uy)
}

#[test]
fn full_bank_turn_radius_converges_as_dt_shrinks() {
    let bank = 23f64.to_radians();
    let radius = P.speed * P.speed / (GRAVITY * bank.tan());
    let mut errors = vec![];
    for dt in [0.05, 0.005, 0.0005] {
        let p = AircraftParams {
            dt,
            substeps: (1.0 / dt).round() as u32,
            ..P
        };
        let mut s = AircraftState::new(0.0, 0.0, 0.0, bank, &p);
        let mut worst: f64 = 0.0;
        for _ in 0..3 {
            s = fly(&s, Maneuver::Hold, &p);
            let r = (s.x.powi(2) + (s.y - radius).powi(2)).sqrt();
            worst = worst.max((r - radius).abs());
        }
        errors.push(worst);
    }
    // First order: ten times smaller steps, about ten times smaller error.
    assert!(
        errors[1] < errors[0] / 5.0 && errors[2] < errors[1] / 5.0,
        "{errors:?}"
    );
}

#[test]
fn roll_rate_and_clamp() {
    let s0 = state(0.0, 0.0, 0.0, 0.0);
    let per_substep = P.roll_rate * P.dt;
    let s1 = substep(&s0, Maneuver::Right, &P);
    assert!((s1.bank - per_substep).abs() < 1e-15);
    // 45 deg/s for 1 s would reach 45 deg: clamped at 23.
    let s = fly(&s0, Maneuver::Right, &P);
    assert_eq!(s.bank, P.bank_max);
    let s = fly(&s, Maneuver::Right, &P);
    assert_eq!(s.bank, P.bank_max);
    // From +23 deg one left maneuver rolls 45 deg to -22 deg, the next hits the clamp.
    let s = fly(&s, Maneuver::Left, &P);
    assert!(
        (s.bank + 22f64.to_radians()).abs() < 1e-12,
        "{}",
        s.bank.to_degrees()
    );
    let s = fly(&s, Maneuver::Left, &P);
    assert_eq!(s.bank, -P.bank_max);
    // Hold keeps whatever bank it has.
    let mid = state(0.0, 0.0, 0.0, 7.0);
    assert_eq!(fly(&mid, Maneuver::Hold, &P).bank, mid.bank);
    // The slow-roll preset needs about 1.02 s to reach the limit from wings level.
    let slow = AircraftParams::PAPER_SLOW_ROLL;
    let s = fly(
        &AircraftState::new(0.0, 0.0, 0.0, 0.0, &slow),
        Maneuver::Left,
        &slow,
    );
    assert!(s.bank > -slow.bank_max && (s.bank + 22.5f64.to_radians()).abs() < 1e-12);
}

#[test]
fn heading_stays_wrapped() {
    let mut s = state(0.0, 0.0, 179.0, 23.0);
    for _ in 0..50 {
        s = fly(&s, Maneuver::Hold, &P);
        assert!(s.heading > -PI && s.heading <= PI, "{}", s.heading);
    }
    for a in [-7.0 * PI, -PI, PI, 3.0 * PI + 0.1, 1e3] {
        let w = wrap_angle(a);
        assert!(w > -PI && w <= PI, "{a} -> {w}");
        let turns = (a - w) / (2.0 * PI);
        assert!((turns - turns.round()).abs() < 1e-9, "{a} -> {w}");
    }
}

proptest! {
    /// Left and right mirror each other exactly: flying the mirror image with mirrored
    /// maneuvers gives the mirror image, bit for bit.
    #[test]
    fn left_and_right_mirror_exactly(
        x in -10.0f64..10.0, y in -10.0f64..10.0, h in -179.0f64..179.0, b in -23.0f64..23.0,
        seq in proptest::collection::vec(0usize..3, 1..12),
    ) {
        let s0 = state(x, y, h, b);
        let ms: Vec<Maneuver> = seq.iter().map(|&i| Maneuver::ALL[i]).collect();
        let mirrored: Vec<Maneuver> = ms.iter().map(|m| m.mirror()).collect();
        let a = fly_sequence(&s0, &ms, &P);
        let b = fly_sequence(&s0.mirror(), &mirrored, &P);
        for (sa, sb) in a.iter().zip(&b) {
            prop_assert_eq!(sa.mirror(), *sb);
        }
    }

    /// Translating the start translates the track; rotating it rotates the track.
    #[test]
    fn translation_and_rotation_invariance(
        x in -10.0f64..10.0, y in -10.0f64..10.0, h in -179.0f64..179.0, b in -23.0f64..23.0,
        dx in -50.0f64..50.0, dy in -50.0f64..50.0, rot in -180.0f64..180.0,
        seq in proptest::collection::vec(0usize..3, 1..10),
    ) {
        let s0 = state(x, y, h, b);
        let ms: Vec<Maneuver> = seq.iter().map(|&i| Maneuver::ALL[i]).collect();
        let base = fly_sequence(&s0, &ms, &P);
        let moved = fly_sequence(&AircraftState { x: x + dx, y: y + dy, ..s0 }, &ms, &P);
        for (a, m) in base.iter().zip(&moved) {
            prop_assert!((a.x + dx - m.x).abs() < 1e-9 && (a.y + dy - m.y).abs() < 1e-9);
            prop_assert!((a.heading - m.heading).abs() < 1e-12);
        }
        let r = rot.to_radians();
        let (c, s) = (r.cos(), r.sin());
        let turned0 = AircraftState { x: c * x - s * y, y: s * x + c * y, heading: wrap_angle(s0.heading + r), ..s0 };
        let turned = fly_sequence(&turned0, &ms, &P);
        for (a, t) in base.iter().zip(&turned) {
            let (rx, ry) = (c * a.x - s * a.y, s * a.x + c * a.y);
            prop_assert!((rx - t.x).abs() < 1e-9 && (ry - t.y).abs() < 1e-9, "{:?} vs {:?}", (rx, ry), t);
            prop_assert!(wrap_angle(a.heading + r - t.heading).abs() < 1e-9);
            prop_assert_eq!(a.bank, t.bank);
        }
    }
}

#[test]
fn maneuver_letters_and_names() {
    assert_eq!(
        Maneuver::parse_sequence("LlHhSsRr, L").unwrap(),
        vec![
            Maneuver::Left,
            Maneuver::Left,
            Maneuver::Hold,
            Maneuver::Hold,
            Maneuver::Hold,
            Maneuver::Hold,
            Maneuver::Right,
            Maneuver::Right,
            Maneuver::Left
        ]
    );
    let e = Maneuver::parse_sequence("LXR").unwrap_err().to_string();
    assert!(e.contains("\"X\"") && e.contains("L (left)"), "{e}");
    for m in Maneuver::ALL {
        assert_eq!(Maneuver::from_index(m.index()), Some(m));
        assert_eq!(m.name().parse::<Maneuver>().unwrap(), m);
        assert_eq!(Maneuver::from_letter(m.letter()), Some(m));
        assert_eq!(m.mirror().mirror(), m);
    }
    assert_eq!(Maneuver::from_index(3), None);
    assert!("sideways".parse::<Maneuver>().is_err());
}
