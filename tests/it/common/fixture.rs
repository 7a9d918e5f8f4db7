//! Shared by the native and the wasm determinism tests: a fingerprint of seeded
//! engagements, every float as its exact bits, so that the two platforms can be compared
//! bit for bit against one fixture file.

use smcts_dogfight::rules::{Rules, TerminalCheck};
use smcts_dogfight::runner::{InitialConditions, PlayOptions, play, streams};
use smcts_dogfight::search::NoClock;
use smcts_dogfight::{AircraftParams, Dogfight, Rng, Tactic};

/// The engagements in the fixture: (p1, p2, seed, check, k_game, aircraft 2 slow roll).
pub const SCENARIOS: &[(&str, &str, u64, &str, u32, bool)] = &[
    ("mg", "greedy", 5, "substep", 70, false),
    ("mg2", "random", 7, "decision", 40, false),
    ("mg", "mg", 1, "substep", 70, false),
    ("mg", "mg", 3, "substep", 70, true),
    ("mg3", "mg", 11, "substep", 12, false),
    ("random", "hold", 1, "substep", 70, false),
    ("greedy", "mg", 10, "decision", 70, false),
    ("smcts-m", "mg", 4, "substep", 70, false),
    (
        "smcts:policy=thompson,iterations=150,final=mixed",
        "smcts-g:policy=ucb1-tuned,iterations=100,reuse=true",
        8,
        "substep",
        25,
        false,
    ),
    (
        "smcts-m:policy=exp3,iterations=120,final=nash",
        "smcts-m:policy=rm,iterations=120,final=robust-max",
        9,
        "decision",
        20,
        true,
    ),
    (
        "smcts:policy=rm,epsilon=0.3,iterations=200,final=secure",
        "mg2",
        12,
        "substep",
        20,
        false,
    ),
];

fn hex(x: f64) -> String {
    format!("{:016x}", x.to_bits())
}

/// The fingerprint as a JSON value.
pub fn fingerprint() -> serde_json::Value {
    let mut rng = Rng::new(1);
    let mut draws: Vec<String> = Vec::new();
    for _ in 0..4 {
        draws.push(format!("{:016x}", rng.next_u64()));
        draws.push(rng.below(3).to_string());
        draws.push(hex(rng.unit()));
    }
    let mut games = Vec::new();
    for &(p1, p2, seed, check, k_game, slow) in SCENARIOS {
        let check: TerminalCheck = check.parse().unwrap();
        let a2 = if slow {
            AircraftParams::PAPER_SLOW_ROLL
        } else {
            AircraftParams::PAPER
        };
        let game = Dogfight::new(
            [AircraftParams::PAPER, a2],
            Rules {
                check,
                ..Rules::PAPER
            },
        )
        .unwrap();
        let start = InitialConditions::DEFAULT
            .draw(&game, &mut Rng::stream(seed, streams::INITIAL))
            .unwrap();
        let t1: Tactic = p1.parse().unwrap();
        let t2: Tactic = p2.parse().unwrap();
        // Pilots, so that the reuse scenario really keeps its tree between decisions.
        let mut a = t1.pilot(Box::new(NoClock)).unwrap();
        let mut b = t2.pilot(Box::new(NoClock)).unwrap();
        let rec = play(
            &game,
            start,
            [&mut *a, &mut *b],
            seed,
            PlayOptions {
                k_game,
                record_substeps: false,
                record_reports: false,
            },
        )
        .unwrap();
        let states: Vec<String> = rec
            .states
            .iter()
            .map(|s| {
                s.aircraft
                    .iter()
                    .flat_map(|a| [a.x, a.y, a.heading, a.bank])
                    .map(hex)
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect();
        let maneuvers: String = rec
            .maneuvers
            .iter()
            .map(|m| format!("{}{}", m[0].letter(), m[1].letter()))
            .collect::<Vec<_>>()
            .join(" ");
        games.push(serde_json::json!({
            "p1": p1, "p2": p2, "seed": seed,
            "outcome": rec.outcome.code(),
            "winTime": rec.win_time.map(hex),
            "maneuvers": maneuvers,
            "states": states,
        }));
    }
    serde_json::json!({ "rng": draws, "games": games })
}
