//! `dogfight bench`: the engine's speed at the paper's settings, single thread.

use std::hint::black_box;
use std::time::Instant;

use serde_json::json;

use smcts_dogfight::aircraft::Maneuver;
use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::search::{Budget, NoClock, PlayoutPolicy, Search, SearchConfig};
use smcts_dogfight::{Dogfight, DogfightState, Error, Player, Rng, Tactic, solver};

fn starts(game: &Dogfight, n: usize) -> Vec<DogfightState> {
    let mut rng = Rng::new(2026);
    (0..n)
        .map(|_| {
            InitialConditions::DEFAULT
                .draw(game, &mut rng)
                .expect("paper draws work")
        })
        .collect()
}

/// Calls `f` on successive items until `seconds` have passed; returns calls and time.
fn time_loop(seconds: f64, mut f: impl FnMut(usize) -> u64) -> (u64, f64) {
    let t0 = Instant::now();
    let mut work = 0;
    let mut i = 0;
    loop {
        work += f(i);
        i += 1;
        let dt = t0.elapsed().as_secs_f64();
        if dt >= seconds {
            return (work, dt);
        }
    }
}

/// Iterations per second of SMCTS with this playout at the paper's settings (UCB1
/// c = 0.2, K_sim = 10, gamma = 0.8, M_tree = 9), searches of 10,000 iterations each
/// (with the node cap the tree stops at 9 nodes and iterations go on without
/// expanding, so this measures playouts plus selection and backup).
fn iterations_per_s(
    game: &Dogfight,
    pool: &[DogfightState],
    playout: PlayoutPolicy,
    seconds: f64,
) -> f64 {
    let config = SearchConfig {
        playout,
        budget: Budget {
            nodes: Some(9),
            iterations: Some(10_000),
            time_ms: None,
        },
        ..SearchConfig::PAPER_M
    };
    let (work, dt) = time_loop(seconds, |i| {
        let mut s = Search::new(game.clone(), pool[i % pool.len()], config, i as u64)
            .expect("valid config");
        s.complete(&NoClock).expect("iteration budget");
        black_box(s.best(Player::One));
        s.iterations()
    });
    work as f64 / dt
}

/// Wall time of the paper's four cases at M_s = 100 each on `threads` threads.
fn cases_wall(threads: usize) -> crate::error::CliResult<f64> {
    use smcts_dogfight::rules::TerminalCheck;
    use smcts_dogfight::study::Case;
    let t0 = Instant::now();
    for case in Case::ALL {
        let cfg = case.config(100, 2026, TerminalCheck::Substep);
        crate::study::run_games(&cfg, 0, cfg.games, threads)?;
    }
    Ok(t0.elapsed().as_secs_f64())
}

/// Runs the benchmarks and formats the figures; with `cases`, also times the paper's
/// four cases at M_s = 100 on all cores and on one.
/// Arguments of `dogfight bench`.
#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// Seconds to spend on each measurement.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub seconds: f64,
    /// Also time the paper's four cases at M_s = 100 (all cores and one).
    #[arg(long)]
    pub cases: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// `dogfight bench`.
pub fn run(a: BenchArgs, out: &mut dyn std::io::Write) -> crate::error::CliResult {
    let text = figures(a.seconds, a.json, a.cases)?;
    writeln!(out, "{text}").map_err(crate::error::CliError::stdout)
}

fn figures(seconds: f64, as_json: bool, cases: bool) -> crate::error::CliResult<String> {
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= 600.0) {
        return Err(Error::OutOfRange {
            field: "seconds".into(),
            value: seconds,
            rule: "must be a finite number in (0, 600]".into(),
        }
        .into());
    }
    let game = Dogfight::paper();
    let pool = starts(&game, 512);
    let random = iterations_per_s(&game, &pool, PlayoutPolicy::Random, seconds);
    let greedy = iterations_per_s(&game, &pool, PlayoutPolicy::Greedy, seconds);
    let matrix = iterations_per_s(&game, &pool, PlayoutPolicy::Matrix, seconds);
    let mut rng = Rng::new(1);
    let paper = Tactic::smcts(PlayoutPolicy::Matrix);
    let (n, dt) = time_loop(seconds, |i| {
        black_box(paper.decide(&game, &pool[i % pool.len()], Player::One, &mut rng));
        1
    });
    let paper_decision_ms = dt * 1e3 / n as f64;
    let (n, dt) = time_loop(seconds, |i| {
        black_box(Tactic::Mg.decide(&game, &pool[i % pool.len()], Player::One, &mut rng));
        1
    });
    let mg_decision_ms = dt * 1e3 / n as f64;
    let (n, dt) = time_loop(seconds, |i| {
        black_box(game.step(&pool[i % pool.len()], [Maneuver::Left, Maneuver::Right]));
        1
    });
    let maneuver_ns = dt * 1e9 / n as f64;
    let games: Vec<[[f64; 3]; 3]> = (0..1024)
        .map(|_| {
            let mut m = [[0.0; 3]; 3];
            m.iter_mut().flatten().for_each(|x| *x = rng.unit());
            m
        })
        .collect();
    let (n, dt) = time_loop(seconds, |i| {
        black_box(solver::solve_3x3(&games[i % games.len()]).ok());
        1
    });
    let solver_ns = dt * 1e9 / n as f64;
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let cases_timing = if cases {
        let all = cases_wall(cores)?;
        let one = cases_wall(1)?;
        Some((all, one))
    } else {
        None
    };
    if as_json {
        let mut v = json!({
            "randomPlayoutIterationsPerSecond": random,
            "greedyPlayoutIterationsPerSecond": greedy,
            "matrixPlayoutIterationsPerSecond": matrix,
            "paperDecisionMs": paper_decision_ms,
            "mgDecisionMs": mg_decision_ms,
            "jointManeuverNs": maneuver_ns,
            "solver3x3RandomNs": solver_ns,
            "threads": 1,
            "secondsPerMeasurement": seconds,
        });
        if let Some((all, one)) = cases_timing {
            v["paperCasesM100WallSeconds"] = json!(all);
            v["paperCasesM100Threads"] = json!(cores);
            v["paperCasesM100WallSeconds1Thread"] = json!(one);
            v["paperCasesSpeedup"] = json!(one / all);
        }
        return Ok(v.to_string());
    }
    let cases_text = match cases_timing {
        Some((all, one)) => format!(
            "\nCases I-IV, M_s = 100 each: {all:.2} s on {cores} threads, {one:.2} s on 1 (speed-up {:.2}x; target < 5 s)",
            one / all
        ),
        None => String::new(),
    };
    Ok(format!(
        "single thread, paper settings (UCB1 c = 0.2, K_sim = 10, gamma = 0.8, M_tree = 9)\n\
         random playout   {random:>12.0} iterations/s   (target >= 500,000)\n\
         greedy playout   {greedy:>12.0} iterations/s\n\
         matrix playout   {matrix:>12.0} iterations/s   (target >= 50,000)\n\
         SMCTS-M decision {paper_decision_ms:>12.4} ms           (paper preset; target <= 0.2 ms)\n\
         MG decision      {mg_decision_ms:>12.4} ms\n\
         joint maneuver   {maneuver_ns:>12.1} ns           (both aircraft, 20 substeps, win checks)\n\
         3 x 3 solve      {solver_ns:>12.1} ns           (random entries; target < 1,000 ns){cases_text}"
    ))
}
