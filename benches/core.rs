//! Benchmarks of the engagement model and the matrix-game players.
//!
//! `cargo bench --bench core`. Figures are recorded in docs/performance.md.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use smcts_dogfight::aircraft::{AircraftParams, Maneuver, fly, substep};
use smcts_dogfight::runner::{InitialConditions, PlayOptions, play};
use smcts_dogfight::tactics::one_step_matrix;
use smcts_dogfight::{Dogfight, DogfightState, Player, Rng, Tactic};

fn starts(game: &Dogfight, n: usize) -> Vec<DogfightState> {
    let mut rng = Rng::new(7);
    (0..n)
        .map(|_| InitialConditions::DEFAULT.draw(game, &mut rng).unwrap())
        .collect()
}

fn model(c: &mut Criterion) {
    let game = Dogfight::paper();
    let p = AircraftParams::PAPER;
    let pool = starts(&game, 256);
    let mut g = c.benchmark_group("model");
    g.bench_function("substep", |b| {
        let s = pool[0].aircraft[0];
        b.iter(|| substep(black_box(&s), black_box(Maneuver::Right), &p))
    });
    g.bench_function("fly_one_aircraft_one_maneuver", |b| {
        let s = pool[0].aircraft[0];
        b.iter(|| fly(black_box(&s), black_box(Maneuver::Right), &p))
    });
    // The step-by-step reference integrator (the "before" of the tabulated fast path).
    g.bench_function("step_joint_maneuver_reference", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 255;
            game.step_reference(black_box(&pool[i]), [Maneuver::Left, Maneuver::Right])
        })
    });
    g.bench_function("successors_nine_joint_maneuvers", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 255;
            game.successors(black_box(&pool[i]))
        })
    });
    // One joint maneuver of both aircraft with a win check after each of the 20 substeps.
    g.bench_function("step_joint_maneuver_substep_checks", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 255;
            game.step(black_box(&pool[i]), [Maneuver::Left, Maneuver::Right])
        })
    });
    g.bench_function("shaped_rewards", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 255;
            game.shaped_rewards(black_box(&pool[i]))
        })
    });
    g.finish();
}

fn players(c: &mut Criterion) {
    let game = Dogfight::paper();
    let pool = starts(&game, 256);
    let mut g = c.benchmark_group("players");
    g.bench_function("mg_one_step_matrix", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) & 255;
            one_step_matrix(&game, black_box(&pool[i]), Player::One)
        })
    });
    for (name, t) in [
        ("mg_decision", Tactic::Mg),
        ("mg2_decision", Tactic::MgK(2)),
    ] {
        g.bench_function(name, |b| {
            let mut rng = Rng::new(1);
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) & 255;
                t.decide(&game, black_box(&pool[i]), Player::One, &mut rng)
            })
        });
    }
    g.sample_size(20);
    g.bench_function("mg_vs_mg_game_70_maneuvers", |b| {
        let mut i = 0u64;
        b.iter(|| {
            i += 1;
            let (mut a, mut bb) = (Tactic::Mg, Tactic::Mg);
            play(
                &game,
                pool[(i & 255) as usize],
                [&mut a, &mut bb],
                i,
                PlayOptions::default(),
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, model, players);
criterion_main!(benches);
