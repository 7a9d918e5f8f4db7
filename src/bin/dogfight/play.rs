//! `dogfight play`: one engagement (the paper's Algorithm 3) between two tactics.

use std::io::Write;

use clap::Args;
use serde_json::{Value, json};

use smcts_dogfight::aircraft::{AircraftParams, AircraftState};
use smcts_dogfight::rules::{Rules, TerminalCheck};
use smcts_dogfight::runner::{self, InitialConditions, Outcome, PlayOptions, streams};
use smcts_dogfight::{Dogfight, DogfightState, Error, Player, Rng};

use crate::error::{CliError, CliResult};
use crate::options::{SearchOpts, clock, parse_init, parse_seed, tactic_help};

/// Arguments of `dogfight play`.
#[derive(Args, Debug)]
pub struct PlayArgs {
    /// Tactic of aircraft 1 (blue), one of the core's tactic names (with options:
    /// smcts-m:policy=rm,iterations=500).
    #[arg(long, default_value = "mg", help = tactic_help("Tactic of aircraft 1 (blue)"))]
    pub p1: String,
    /// Tactic of aircraft 2 (red).
    #[arg(long, default_value = "mg")]
    pub p2: String,
    /// Aircraft 1's initial state X,Y,HEADING_DEG,BANK_DEG (drawn from the seed if absent).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    pub init1: Option<String>,
    /// Aircraft 2's initial state (drawn from the seed if absent).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    pub init2: Option<String>,
    /// Seed of the game (initial draw and both tactics' randomness).
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// Game length K_game, maneuvers.
    #[arg(long, default_value_t = runner::K_GAME_PAPER)]
    pub k_game: u32,
    /// When wins are checked: substep (default) or decision (between maneuvers only).
    #[arg(long, default_value = "substep")]
    pub check: String,
    /// Aircraft 1's roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    pub p1_roll_rate: f64,
    /// Aircraft 2's roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    pub p2_roll_rate: f64,
    /// Aircraft 1's speed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    pub p1_speed: f64,
    /// Aircraft 2's speed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    pub p2_speed: f64,
    /// Aircraft 1's bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    pub p1_bank_max: f64,
    /// Aircraft 2's bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    pub p2_bank_max: f64,
    /// Include every integration substep in the JSON trajectory.
    #[arg(long)]
    pub substeps: bool,
    #[command(flatten)]
    pub search: SearchOpts,
    /// Print JSON (with the whole trajectory).
    #[arg(long)]
    pub json: bool,
}

impl PlayArgs {
    /// A game between `p1` and `p2` with the paper's aircraft and everything else at
    /// its default.
    pub fn paper(p1: &str, p2: &str, seed: u64) -> PlayArgs {
        PlayArgs {
            p1: p1.into(),
            p2: p2.into(),
            init1: None,
            init2: None,
            seed,
            k_game: runner::K_GAME_PAPER,
            check: "substep".into(),
            p1_roll_rate: 45.0,
            p2_roll_rate: 45.0,
            p1_speed: 2.5,
            p2_speed: 2.5,
            p1_bank_max: 23.0,
            p2_bank_max: 23.0,
            substeps: false,
            search: SearchOpts::default(),
            json: false,
        }
    }
}

/// One aircraft in the JSON trajectory (fields in the order the output has always had).
#[derive(serde::Serialize)]
struct AircraftJson {
    bank: f64,
    heading: f64,
    x: f64,
    y: f64,
}

/// Both aircraft at time `t`: one element of `states` and `substeps`.
#[derive(serde::Serialize)]
struct Frame {
    aircraft: [AircraftJson; 2],
    t: f64,
}

fn frame(t: f64, s: &[AircraftState; 2]) -> Frame {
    let a = |s: &AircraftState| AircraftJson {
        bank: s.bank,
        heading: s.heading,
        x: s.x,
        y: s.y,
    };
    Frame {
        aircraft: [a(&s[0]), a(&s[1])],
        t,
    }
}

/// Writes one frame (serialized directly: a long game writes millions).
fn put_frame(out: &mut dyn Write, f: &Frame) -> std::io::Result<()> {
    serde_json::to_writer(&mut *out, f).map_err(Into::into)
}

/// Writes a JSON value (one field's value of the streamed object).
fn put(out: &mut dyn Write, v: &Value) -> CliResult {
    serde_json::to_writer(&mut *out, v).map_err(|e| CliError::stdout(e.into()))
}

fn raw(out: &mut dyn Write, text: &str) -> CliResult {
    out.write_all(text.as_bytes()).map_err(CliError::stdout)
}

/// Plays the game. With `--json` the object is written as the game goes: the
/// substeps (if asked for) stream out maneuver by maneuver, so even `--k-game 100000
/// --substeps` runs in bounded memory; the per-maneuver states and the outcome follow.
pub fn run(a: PlayArgs, out: &mut dyn Write) -> CliResult {
    let air = |speed, roll: f64, bank: f64| AircraftParams {
        speed,
        roll_rate: roll.to_radians(),
        bank_max: bank.to_radians(),
        ..AircraftParams::PAPER
    };
    let p1 = air(a.p1_speed, a.p1_roll_rate, a.p1_bank_max);
    let p2 = air(a.p2_speed, a.p2_roll_rate, a.p2_bank_max);
    let check: TerminalCheck = a.check.parse()?;
    let game = Dogfight::new(
        [p1, p2],
        Rules {
            check,
            ..Rules::PAPER
        },
    )?;
    let t1 = a.search.tactic("p1", &a.p1)?;
    let t2 = a.search.tactic("p2", &a.p2)?;
    a.search.check_used(&[t1, t2])?;
    crate::options::check_memory(&crate::options::search_trees(&[t1, t2]), 1)?;
    let mut pilot1 = t1.pilot(clock())?;
    let mut pilot2 = t2.pilot(clock())?;
    let initial = match (&a.init1, &a.init2) {
        (Some(i1), Some(i2)) => {
            let s1 = parse_init("init1", i1, &p1)?;
            let s2 = parse_init("init2", i2, &p2)?;
            game.initial_state(s1, s2)?
        }
        (None, None) => {
            InitialConditions::DEFAULT.draw(&game, &mut Rng::stream(a.seed, streams::INITIAL))?
        }
        _ => {
            return Err(Error::Inconsistent {
                field: "init1/init2".into(),
                rule: "give both initial states or neither (then both are drawn from --seed)"
                    .into(),
            }
            .into());
        }
    };
    let options = PlayOptions {
        k_game: a.k_game,
        record_substeps: a.json && a.substeps,
        record_reports: false,
    };
    let check_name = match check {
        TerminalCheck::Substep => "substep",
        TerminalCheck::Decision => "decision",
    };
    let dt = game.params(Player::One).dt;
    let mut states: Vec<DogfightState> = vec![initial];
    let mut letters = [String::new(), String::new()];
    if a.json {
        raw(out, "{")?;
        for (k, v) in [
            ("p1", json!(t1.name())),
            ("p2", json!(t2.name())),
            ("seed", json!(a.seed)),
            ("check", json!(check_name)),
        ] {
            raw(out, &format!("\"{k}\":"))?;
            put(out, &v)?;
            raw(out, ",")?;
        }
        if a.substeps {
            raw(out, "\"substeps\":[")?;
            put_frame(out, &frame(0.0, &initial.aircraft)).map_err(CliError::stdout)?;
        }
    }
    let mut tick = 0u64;
    let streaming = a.json && a.substeps;
    let mut stream_error: Option<std::io::Error> = None;
    let played = runner::play_observed(
        &game,
        initial,
        [&mut *pilot1, &mut *pilot2],
        a.seed,
        options,
        &mut |f| {
            states.push(*f.state);
            letters[0].push(f.joint[0].letter());
            letters[1].push(f.joint[1].letter());
            if streaming {
                for s in f.substeps {
                    tick += 1;
                    let v = frame(tick as f64 * dt, s);
                    // The observer's error type is the core's: an I/O failure ends the
                    // game here and is reported below as what it is.
                    let write = out.write_all(b",").and_then(|_| put_frame(out, &v));
                    if let Err(e) = write {
                        stream_error = Some(e);
                        return Err(Error::Inconsistent {
                            field: "output".into(),
                            rule: "could not be written".into(),
                        });
                    }
                }
            }
            Ok(())
        },
    );
    let (outcome, win_time) = played.map_err(|e| match stream_error.take() {
        Some(io) => CliError::stdout(io),
        None => e.into(),
    })?;
    let end_time = states.last().map(|s| s.time).unwrap_or(0.0);
    if a.json {
        if a.substeps {
            raw(out, "],")?;
        }
        raw(out, "\"states\":[")?;
        for (k, s) in states.iter().enumerate() {
            if k > 0 {
                raw(out, ",")?;
            }
            put_frame(out, &frame(s.time, &s.aircraft)).map_err(CliError::stdout)?;
        }
        raw(out, "],")?;
        let tail = json!({
            "outcome": outcome.code(),
            "winner": match outcome { Outcome::Win(p) => json!(p.number()), Outcome::Draw => Value::Null },
            "winTime": win_time,
            "time": end_time,
            "decisions": states.len() - 1,
            "maneuvers": letters,
        });
        // The tail's fields, without its braces, close the object.
        let tail = tail.to_string();
        raw(out, &tail[1..])?;
        return raw(out, "\n");
    }
    let s0 = &initial.aircraft;
    let show = |s: &AircraftState| {
        format!(
            "x {:7.3} m, y {:7.3} m, heading {:7.2} deg, bank {:6.2} deg",
            s.x,
            s.y,
            s.heading.to_degrees(),
            s.bank.to_degrees()
        )
    };
    let verdict = match outcome {
        Outcome::Win(p) => format!(
            "aircraft {} ({}) wins at t = {:.2} s",
            p.number(),
            if p == Player::One {
                t1.name()
            } else {
                t2.name()
            },
            win_time.unwrap_or(end_time)
        ),
        Outcome::Draw => format!(
            "draw: no win within {} maneuvers ({end_time:.0} s)",
            a.k_game
        ),
    };
    writeln!(
        out,
        "aircraft 1 (blue, {}): {}\naircraft 2 (red,  {}): {}\nseed {}, wins checked after every {}\n\n{verdict}\n\nmaneuvers flown (L left, H hold, R right):\n  1: {}\n  2: {}",
        t1.name(),
        show(&s0[0]),
        t2.name(),
        show(&s0[1]),
        a.seed,
        match check {
            TerminalCheck::Substep => "substep",
            TerminalCheck::Decision => "maneuver",
        },
        letters[0],
        letters[1],
    )
    .map_err(CliError::stdout)
}
