//! How long before the end the evaluation sides with the winner: the paper's four
//! cases, 20 seeds each (game 0 of each seed's study), the games that end with a win.
//! `cargo run --release --example evaluation_lead [SEEDS]`; docs/performance.md, "The
//! evaluation", quotes its output.

use smcts_dogfight::evaluation::lead_time;
use smcts_dogfight::rules::TerminalCheck;
use smcts_dogfight::runner::Outcome;
use smcts_dogfight::search::NoClock;
use smcts_dogfight::study::{Case, replay_frames};

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let (mut all_share, mut all_time) = (Vec::new(), Vec::new());
    println!("| case | won games | median lead, s | median game, s | median lead share |");
    println!("|---|---|---|---|---|");
    for case in Case::ALL {
        let (mut share, mut lead, mut length) = (Vec::new(), Vec::new(), Vec::new());
        for seed in 1..=seeds {
            let cfg = case.config(1, seed, TerminalCheck::Substep);
            let r = replay_frames(&cfg, 0, &|| Box::new(NoClock)).expect("a paper case replays");
            if let Outcome::Win(p) = r.outcome {
                let end = r.moves.last().map_or(0.0, |m| m.end);
                let t = lead_time(r.start_evaluation, &r.moves, p);
                share.push(t / end);
                lead.push(t);
                length.push(end);
            }
        }
        all_share.extend_from_slice(&share);
        all_time.extend_from_slice(&lead);
        let n = share.len();
        println!(
            "| {} | {n} of {seeds} | {:.1} | {:.1} | {:.2} |",
            case.name(),
            median(&mut lead),
            median(&mut length),
            median(&mut share)
        );
    }
    println!(
        "| all | {} | {:.1} | | {:.2} |",
        all_share.len(),
        median(&mut all_time),
        median(&mut all_share)
    );
}
