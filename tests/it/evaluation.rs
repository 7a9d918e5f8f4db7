//! The evaluation of a position and the move list: even where the position is, mirrored
//! when the aircraft swap, the same game as the one flown, and on the winner's side long
//! before the end in the paper's four cases.
#![cfg(not(target_arch = "wasm32"))]

use smcts_dogfight::evaluation::{MarkKind, SWING, evaluation, lead_time, move_rows};
use smcts_dogfight::rules::TerminalCheck;
use smcts_dogfight::runner::Outcome;
use smcts_dogfight::search::NoClock;
use smcts_dogfight::study::{Case, replay_frames};
use smcts_dogfight::{AircraftParams, AircraftState, Dogfight, Rules};

fn paper() -> Dogfight {
    Dogfight::new([AircraftParams::PAPER; 2], Rules::PAPER).unwrap()
}

fn at(x: f64, y: f64, heading_deg: f64, bank_deg: f64) -> AircraftState {
    AircraftState::new(
        x,
        y,
        heading_deg.to_radians(),
        bank_deg.to_radians(),
        &AircraftParams::PAPER,
    )
}

#[test]
fn a_mirrored_position_is_even_and_swapping_the_aircraft_mirrors_the_evaluation() {
    let g = paper();
    // Head on, 4 m apart: neither is ahead.
    let s = g
        .initial_state(at(0.0, 0.0, 0.0, 0.0), at(4.0, 0.0, 180.0, 0.0))
        .unwrap();
    assert!(
        (evaluation(&g, &s) - 0.5).abs() < 1e-12,
        "{}",
        evaluation(&g, &s)
    );
    // Blue 3.6 m behind red (out of range yet), both heading north: blue leads, and by as much as red
    // would in blue's place.
    let (a, b) = (at(0.0, 0.0, 0.0, 0.0), at(3.6, 0.2, 0.0, 0.0));
    let v = evaluation(&g, &g.initial_state(a, b).unwrap());
    let swapped = evaluation(&g, &g.initial_state(b, a).unwrap());
    assert!(v > 0.55, "blue behind red's tail: {v}");
    assert!(
        !g.initial_state(a, b).unwrap().status.is_terminal(),
        "not won yet"
    );
    assert!((v + swapped - 1.0).abs() < 1e-12, "{v} + {swapped}");
    assert!((0.0..=1.0).contains(&v));
}

#[test]
fn the_move_list_of_a_replayed_game_is_the_game_that_was_flown() {
    let mut checked = 0;
    for seed in 1..=6 {
        let cfg = Case::II.config(1, seed, TerminalCheck::Substep);
        let game = cfg.validate().unwrap();
        let r = replay_frames(&cfg, 0, &|| Box::new(NoClock)).unwrap();
        assert_eq!(r.moves.len(), r.maneuvers.len());
        let (start, rows) = move_rows(&game, &r.initial, &r.maneuvers);
        assert_eq!((start, &rows), (r.start_evaluation, &r.moves));
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(row.k as usize, i + 1);
            assert_eq!(row.maneuvers, r.maneuvers[i]);
            let before = if i == 0 {
                start
            } else {
                rows[i - 1].evaluation
            };
            assert!((row.change - (row.evaluation - before)).abs() < 1e-15);
            let swing = row.marks.iter().find(|m| m.kind == MarkKind::Swing);
            assert_eq!(swing.is_some(), row.change.abs() > SWING, "row {}", row.k);
            if let Some(m) = swing {
                // The size in the words is over the threshold as written, too.
                let shown: f64 = m
                    .text
                    .split_whitespace()
                    .find_map(|w| w.parse().ok())
                    .unwrap();
                assert!(shown.abs() > SWING, "{}", m.text);
            }
        }
        let last = rows.last().unwrap();
        let end = r.frames.last().unwrap().0 as f64 * cfg.aircraft[0].dt;
        assert!(
            (last.end - end).abs() < 1e-9,
            "the last row ends with the game: {} vs {end}",
            last.end
        );
        let wins: Vec<_> = rows
            .iter()
            .flat_map(|r| &r.marks)
            .filter(|m| m.kind == MarkKind::Win)
            .collect();
        match r.outcome {
            Outcome::Win(p) => {
                assert_eq!(wins.len(), 1);
                assert_eq!(wins[0].player, p.number());
                assert!(last.marks.iter().any(|m| m.kind == MarkKind::Win));
                checked += 1;
            }
            Outcome::Draw => assert!(wins.is_empty()),
        }
    }
    assert!(checked > 0, "at least one of the games is a win");
}

#[test]
fn the_evaluation_is_on_the_winners_side_for_a_quarter_of_the_game_or_more() {
    // The paper's four cases, 20 seeds each, the games that end with a win: the median
    // share of the game during which the evaluation was on the winner's side without a
    // break up to the end (docs/performance.md, "The evaluation").
    let mut shares = Vec::new();
    for case in Case::ALL {
        for seed in 1..=20 {
            let cfg = case.config(1, seed, TerminalCheck::Substep);
            let r = replay_frames(&cfg, 0, &|| Box::new(NoClock)).unwrap();
            if let Outcome::Win(p) = r.outcome {
                let end = r.moves.last().unwrap().end;
                shares.push(lead_time(r.start_evaluation, &r.moves, p) / end);
            }
        }
    }
    shares.sort_by(f64::total_cmp);
    let median = shares[shares.len() / 2];
    assert!(shares.len() >= 20, "{} won games", shares.len());
    assert!(
        median >= 0.25,
        "median lead share {median:.3} of {} won games",
        shares.len()
    );
}
