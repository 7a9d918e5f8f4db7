//! Same seed, same engagement, bit for bit; different seeds differ; and the native
//! fingerprint that the wasm test compares against (tests/fixtures/engagements.json).
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(not(target_arch = "wasm32"))]

use smcts_dogfight::runner::{InitialConditions, PlayOptions, play, streams};
use smcts_dogfight::{Dogfight, GameRecord, Rng, Tactic};

const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/engagements.json"
);

fn game_of(seed: u64, p1: Tactic, p2: Tactic) -> GameRecord {
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::stream(seed, streams::INITIAL))
        .unwrap();
    let (mut a, mut b) = (p1, p2);
    play(
        &game,
        start,
        [&mut a, &mut b],
        seed,
        PlayOptions {
            k_game: 70,
            record_substeps: true,
            record_reports: false,
        },
    )
    .unwrap()
}

#[test]
fn same_seed_same_engagement_bit_for_bit() {
    for seed in [0u64, 1, 17, 12345] {
        let a = game_of(seed, Tactic::Mg, Tactic::Random);
        let b = game_of(seed, Tactic::Mg, Tactic::Random);
        // PartialEq on f64 would accept -0.0 == 0.0; compare the bits.
        let bits = |r: &GameRecord| {
            r.substeps
                .as_ref()
                .unwrap()
                .iter()
                .flat_map(|p| p.iter().flat_map(|s| [s.x, s.y, s.heading, s.bank]))
                .map(f64::to_bits)
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&a), bits(&b));
        assert_eq!(a.maneuvers, b.maneuvers);
        assert_eq!(a.outcome, b.outcome);
    }
}

#[test]
fn different_seeds_differ() {
    let a = game_of(1, Tactic::Mg, Tactic::Mg);
    let b = game_of(2, Tactic::Mg, Tactic::Mg);
    assert_ne!(a.states[0], b.states[0], "initial draws differ");
    // Same start, different seeds: the mixed strategies sample differently.
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut Rng::new(9))
        .unwrap();
    let runs: Vec<_> = (0..4u64)
        .map(|seed| {
            let (mut x, mut y) = (Tactic::Random, Tactic::Random);
            play(&game, start, [&mut x, &mut y], seed, PlayOptions::default())
                .unwrap()
                .maneuvers
        })
        .collect();
    assert!(runs.windows(2).all(|w| w[0] != w[1]), "{runs:?}");
}

#[test]
fn player_streams_are_independent() {
    // Changing player 2's tactic must not change player 1's random draws: a random
    // player 1 flies the same maneuvers against hold and against greedy as long as the
    // game lasts in both.
    let a = game_of(8, Tactic::Random, Tactic::Hold);
    let b = game_of(8, Tactic::Random, Tactic::Greedy);
    let n = a.maneuvers.len().min(b.maneuvers.len());
    assert!(n > 3);
    for k in 0..n {
        assert_eq!(a.maneuvers[k][0], b.maneuvers[k][0]);
    }
}

#[test]
fn native_fingerprint_matches_the_fixture() {
    let now = crate::common::fixture::fingerprint();
    let text = serde_json::to_string_pretty(&now).unwrap() + "\n";
    if std::env::var_os("UPDATE_FIXTURES").is_some() {
        std::fs::write(FIXTURE, &text).unwrap();
    }
    let saved = std::fs::read_to_string(FIXTURE)
        .expect("fixture missing: run UPDATE_FIXTURES=1 cargo test --test it determinism::");
    let saved: serde_json::Value = serde_json::from_str(&saved).unwrap();
    assert_eq!(
        saved, now,
        "native results changed; if intended, regenerate with UPDATE_FIXTURES=1 cargo test --test it determinism::"
    );
    // The fixture is not trivial: games of several lengths and outcomes.
    let games = now["games"].as_array().unwrap();
    let outcomes: std::collections::HashSet<_> = games
        .iter()
        .map(|g| g["outcome"].as_str().unwrap())
        .collect();
    assert!(outcomes.len() >= 2, "{outcomes:?}");
}
