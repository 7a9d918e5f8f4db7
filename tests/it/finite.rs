//! No accepted parameter set produces a non-finite state: a property test over the
//! whole accepted ranges (their extremes included, drawn log-uniformly), flying random
//! maneuvers through every transition path and checking states, geometry, rewards and a
//! search's values.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;

use smcts_dogfight::aircraft::{AircraftParams, AircraftState, MIN_DT, MIN_SPEED, Maneuver};
use smcts_dogfight::rules::{MAX_DISTANCE, MIN_RANGE_SCALE, Rules, Shaping, TerminalCheck, WinSet};
use smcts_dogfight::search::{Budget, PlayoutPolicy, Search, SearchConfig};
use smcts_dogfight::{Dogfight, Player};

/// Log-uniform in `[lo, hi]` with the two ends themselves drawn often: the extremes
/// are where an accepted value turns into an infinity.
fn spread(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        6 => (0.0f64..=1.0).prop_map(move |u| (lo.ln() + u * (hi.ln() - lo.ln())).exp().clamp(lo, hi)),
    ]
}

/// Zero, or a spread value in `[tiny, hi]`.
fn zero_or(hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 5 => spread(f64::MIN_POSITIVE, hi)]
}

fn aircraft(substeps: u32, dt: f64) -> impl Strategy<Value = AircraftParams> {
    (
        spread(MIN_SPEED, 1.0e4),
        zero_or(1.0e4),
        prop_oneof![Just(0.0), 0.0f64..std::f64::consts::FRAC_PI_2],
    )
        .prop_map(move |(speed, roll_rate, bank_max)| AircraftParams {
            speed,
            roll_rate,
            bank_max,
            dt,
            substeps,
        })
}

fn rules() -> impl Strategy<Value = Rules> {
    (
        zero_or(MAX_DISTANCE / 2.0),
        spread(1e-300, MAX_DISTANCE / 2.0),
        spread(1e-300, std::f64::consts::PI),
        0.0f64..=1.0,
        (
            0.0f64..=1.0,
            zero_or(MAX_DISTANCE),
            spread(MIN_RANGE_SCALE, MAX_DISTANCE),
        ),
        any::<bool>(),
    )
        .prop_map(
            |(d_min, width, bearing_max, share, (weight, d_nom, r_d), substep)| {
                // The two angle limits must add up to at most pi.
                let angle_off_max = (std::f64::consts::PI - bearing_max) * share;
                Rules {
                    win_set: WinSet {
                        d_min,
                        // Strictly above d_min even where the width is lost to rounding.
                        d_max: if d_min + width > d_min {
                            d_min + width
                        } else {
                            d_min * (1.0 + 1e-12) + 1e-300
                        }
                        .min(MAX_DISTANCE),
                        bearing_max,
                        angle_off_max: angle_off_max.max(1e-300),
                    },
                    check: if substep {
                        TerminalCheck::Substep
                    } else {
                        TerminalCheck::Decision
                    },
                    shaping: Shaping { weight, d_nom, r_d },
                }
            },
        )
}

fn start() -> impl Strategy<Value = (f64, f64, f64, f64)> {
    let pos = prop_oneof![Just(-1.0e6), Just(1.0e6), -1.0e6f64..=1.0e6];
    (pos.clone(), pos, -1.0e3f64..=1.0e3, -1.0f64..=1.0)
}

fn finite_state(s: &AircraftState) -> bool {
    [s.x, s.y, s.v, s.heading, s.bank]
        .iter()
        .all(|x| x.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn every_accepted_engagement_stays_finite(
        seed in any::<u64>(),
        case in (1u32..=40, spread(MIN_DT, 10.0)).prop_flat_map(|(n, dt)| {
            (aircraft(n, dt), aircraft(n, dt), rules(), start(), start(),
             proptest::collection::vec(0usize..3, 1..12))
        }),
    ) {
        let (p1, p2, rules, s1, s2, line) = case;
        let game = Dogfight::new([p1, p2], rules).expect("drawn inside the accepted ranges");
        // Banks inside each aircraft's limit, as validation asks.
        let st = |s: (f64, f64, f64, f64), p: &AircraftParams| {
            AircraftState::new(s.0, s.1, s.2, s.3.clamp(-1.0, 1.0) * p.bank_max, p)
        };
        let Ok(mut s) = game.initial_state(st(s1, &p1), st(s2, &p2)) else {
            // A start already inside a win set is refused: nothing to fly.
            return Ok(());
        };
        let mut recorded = Vec::new();
        for (k, &a) in line.iter().enumerate() {
            let joint = [
                Maneuver::from_index(a).unwrap(),
                Maneuver::from_index((a + k) % 3).unwrap(),
            ];
            let fast = game.step(&s, joint);
            let reference = game.step_reference(&s, joint);
            recorded.clear();
            let logged = game.step_recording(&s, joint, &mut recorded);
            for next in [&fast, &reference, &logged] {
                prop_assert!(next.aircraft.iter().all(finite_state), "{next:?}");
                prop_assert!(next.time.is_finite());
                for p in Player::BOTH {
                    let r = game.relative(next, p);
                    prop_assert!(r.range.is_finite() && r.bearing.is_finite() && r.angle_off.is_finite(), "{r:?}");
                    prop_assert!(game.shaped_reward(next, p).is_finite());
                }
            }
            prop_assert!(recorded.iter().flatten().all(finite_state));
            s = fast;
        }
        // A search's values from here are finite too (a few iterations of each playout).
        for playout in [PlayoutPolicy::Random, PlayoutPolicy::Greedy, PlayoutPolicy::Matrix] {
            let config = SearchConfig {
                playout,
                budget: Budget { iterations: Some(30), ..Budget::default() },
                ..SearchConfig::PAPER_M
            };
            let mut search = Search::new(game.clone(), s, config, seed).unwrap();
            search.complete(&smcts_dogfight::search::NoClock).unwrap();
            let stats = search.root_stats();
            prop_assert!(stats.value.iter().all(|v| v.is_finite()), "{stats:?}");
            prop_assert!(stats.marginals.iter().flatten().all(|m| m.sum.is_finite() && m.score.is_finite()));
        }
    }
}
