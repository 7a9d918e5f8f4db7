//! Argument parsing and output of the `dogfight` command.

use std::fmt::Write as _;

use clap::{Args, Parser, Subcommand};
use serde_json::{Value, json};

use smcts_dogfight::aircraft::{AircraftParams, AircraftState, Maneuver, fly_sequence};
use smcts_dogfight::rules::{Rules, TerminalCheck};
use smcts_dogfight::runner::{self, InitialConditions, Outcome, PlayOptions, streams};
use smcts_dogfight::search::matrix::matrix_search as run_matrix_search;
use smcts_dogfight::search::{Budget, Clock, FinalMove, SearchConfig, SelectionPolicy};
use smcts_dogfight::{Dogfight, Error, Player, Rng, Tactic, solver};

use crate::bench;

/// Wall time from `std::time::Instant`, injected into the core's searches.
pub struct WallClock(std::time::Instant);

impl WallClock {
    /// A clock starting now.
    pub fn new() -> Self {
        WallClock(std::time::Instant::now())
    }
}

impl Clock for WallClock {
    fn now_ms(&self) -> f64 {
        self.0.elapsed().as_secs_f64() * 1e3
    }
}

/// Simultaneous-move MCTS for a two-aircraft dogfight: fly, solve matrix games, play.
#[derive(Parser, Debug)]
#[command(name = "dogfight", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Fly one aircraft through a maneuver sequence and print its states.
    Fly(FlyArgs),
    /// Solve a zero-sum matrix game (row player's payoffs) exactly.
    Solve(SolveArgs),
    /// Play one engagement (the paper's Algorithm 3) between two tactics.
    Play(Box<PlayArgs>),
    /// Run the SMCTS engine on a one-shot matrix game and show where each policy's
    /// mixed strategy ends up (regret matching converges to Nash; DUCT may not).
    MatrixSearch(MatrixSearchArgs),
    /// Measure the engine's speed (iterations per second, decision times).
    Bench(BenchArgs),
    /// A Monte Carlo study: a paper case (--case I..IV) or a custom setup, in parallel.
    Study(Box<crate::study::StudyArgs>),
    /// Combine the partial results of a sharded study exactly.
    Merge(crate::study::MergeArgs),
    /// Draw one game of a study like the paper's Figure 4 (.svg or .png).
    PlotGame(Box<crate::study::PlotGameArgs>),
    /// Regenerate docs/results.md and its figures (the paper's cases and beyond).
    Results(crate::results::ResultsArgs),
    /// A short tour: fly, solve and play, with explanations.
    Demo,
}

/// SMCTS knobs shared by both players' search tactics (a tactic string such as
/// `smcts-m:policy=rm,iterations=5000` sets them per player and wins over these).
#[derive(Args, Debug, Clone, Default)]
pub struct SearchOpts {
    /// Selection policy: ucb1, thompson, ucb1-tuned, exp3, rm.
    #[arg(long)]
    policy: Option<String>,
    /// Playout: random, epsilon-greedy, greedy, matrix.
    #[arg(long)]
    playout: Option<String>,
    /// Final move: max, robust, robust-max, secure, mixed, nash.
    #[arg(long = "final")]
    final_move: Option<String>,
    /// Tree-size budget M_tree (nodes below the root).
    #[arg(long)]
    nodes: Option<u64>,
    /// Iteration budget.
    #[arg(long)]
    iterations: Option<u64>,
    /// Time budget per decision, ms (wall clock).
    #[arg(long)]
    time_ms: Option<f64>,
    /// Keep the subtree of the joint maneuver flown as the next root.
    #[arg(long)]
    reuse: bool,
    /// UCB1 / UCB1-Tuned exploration constant c.
    #[arg(long, allow_hyphen_values = true)]
    c: Option<f64>,
    /// Thompson prior c1.
    #[arg(long, allow_hyphen_values = true)]
    c1: Option<f64>,
    /// Thompson prior c2.
    #[arg(long, allow_hyphen_values = true)]
    c2: Option<f64>,
    /// EXP3 / regret-matching exploration gamma.
    #[arg(long, allow_hyphen_values = true)]
    explore: Option<f64>,
    /// Epsilon of the epsilon-greedy playout.
    #[arg(long, allow_hyphen_values = true)]
    epsilon: Option<f64>,
    /// Width a of the secure final move's bound.
    #[arg(long, allow_hyphen_values = true)]
    secure_a: Option<f64>,
    /// Playout discount gamma.
    #[arg(long, allow_hyphen_values = true)]
    discount: Option<f64>,
    /// Playout horizon K_sim, maneuvers.
    #[arg(long)]
    horizon: Option<u64>,
}

impl SearchOpts {
    pub fn pairs(&self) -> Vec<(&'static str, String)> {
        let mut o: Vec<(&'static str, String)> = Vec::new();
        // Order matters: the policy before its parameters, the playout before epsilon.
        if let Some(v) = &self.policy {
            o.push(("policy", v.clone()));
        }
        if let Some(v) = &self.playout {
            o.push(("playout", v.clone()));
        }
        if let Some(v) = &self.final_move {
            o.push(("final", v.clone()));
        }
        let nums: [(&'static str, Option<f64>); 8] = [
            ("c", self.c),
            ("c1", self.c1),
            ("c2", self.c2),
            ("explore", self.explore),
            ("epsilon", self.epsilon),
            ("a", self.secure_a),
            ("discount", self.discount),
            ("time-ms", self.time_ms),
        ];
        for (k, v) in nums {
            if let Some(v) = v {
                o.push((k, v.to_string()));
            }
        }
        if let Some(v) = self.nodes {
            o.push(("nodes", v.to_string()));
        }
        if let Some(v) = self.iterations {
            o.push(("iterations", v.to_string()));
        }
        if let Some(v) = self.horizon {
            o.push(("horizon", v.to_string()));
        }
        if self.reuse {
            o.push(("reuse", "true".into()));
        }
        o
    }

    /// Applies the shared knobs to a search tactic, then the tactic's own options.
    pub fn tactic(&self, field: &str, text: &str) -> Result<Tactic, Error> {
        let (name, own) = text.split_once(':').unwrap_or((text, ""));
        let mut t: Tactic = name.parse().map_err(|e: Error| e.within(field))?;
        if t.is_search() {
            for (k, v) in self.pairs() {
                t = t.with_option(k, &v).map_err(|e| e.within(field))?;
            }
        }
        for kv in own.split(',').filter(|x| !x.trim().is_empty()) {
            let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
            t = t.with_option(k, v).map_err(|e| e.within(field))?;
        }
        Ok(t)
    }
}

#[derive(Args, Debug)]
struct MatrixSearchArgs {
    /// The row player's payoff matrix as JSON.
    #[arg(allow_hyphen_values = true)]
    matrix: String,
    /// Selection policy: ucb1, thompson, ucb1-tuned, exp3, rm.
    #[arg(long, default_value = "rm")]
    policy: String,
    /// Iterations.
    #[arg(long, default_value_t = 100_000)]
    iterations: u64,
    /// Final move whose distribution is reported: mixed (default), nash, robust, max.
    #[arg(long = "final", default_value = "mixed")]
    final_move: String,
    /// Exploration gamma for exp3 / rm, or c for ucb1.
    #[arg(long, allow_hyphen_values = true)]
    explore: Option<f64>,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct BenchArgs {
    /// Seconds to spend on each measurement.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    seconds: f64,
    /// Also time the paper's four cases at M_s = 100 (all cores and one).
    #[arg(long)]
    cases: bool,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Aircraft parameters; angles in degrees, the paper's Table 1 by default.
#[derive(Args, Debug, Clone)]
struct AircraftOpts {
    /// Airspeed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    speed: f64,
    /// Roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    roll_rate: f64,
    /// Bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    bank_max: f64,
    /// Integration time step, s.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    dt: f64,
    /// Substeps per maneuver.
    #[arg(long, default_value_t = 20)]
    substeps: u32,
}

impl AircraftOpts {
    fn params(&self) -> AircraftParams {
        AircraftParams {
            speed: self.speed,
            roll_rate: self.roll_rate.to_radians(),
            bank_max: self.bank_max.to_radians(),
            dt: self.dt,
            substeps: self.substeps,
        }
    }
}

#[derive(Args, Debug)]
struct FlyArgs {
    /// Initial state X,Y,HEADING_DEG,BANK_DEG (m, m, deg clockwise from north, deg).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    init: String,
    /// Maneuver letters: L (left), H or S (hold), R (right), e.g. LLHRR.
    #[arg(long)]
    maneuvers: String,
    #[command(flatten)]
    aircraft: AircraftOpts,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct SolveArgs {
    /// The row player's payoff matrix as JSON, e.g. '[[0,-1,1],[1,0,-1],[-1,1,0]]'.
    #[arg(allow_hyphen_values = true)]
    matrix: String,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct PlayArgs {
    /// Tactic of aircraft 1 (blue): hold, random, greedy, mg, mg2, mg3.
    #[arg(long, default_value = "mg")]
    p1: String,
    /// Tactic of aircraft 2 (red).
    #[arg(long, default_value = "mg")]
    p2: String,
    /// Aircraft 1's initial state X,Y,HEADING_DEG,BANK_DEG (drawn from the seed if absent).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    init1: Option<String>,
    /// Aircraft 2's initial state (drawn from the seed if absent).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    init2: Option<String>,
    /// Seed of the game (initial draw and both tactics' randomness).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Game length K_game, maneuvers.
    #[arg(long, default_value_t = runner::K_GAME_PAPER)]
    k_game: u32,
    /// When wins are checked: substep (default) or decision (between maneuvers only).
    #[arg(long, default_value = "substep")]
    check: String,
    /// Aircraft 1's roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    p1_roll_rate: f64,
    /// Aircraft 2's roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    p2_roll_rate: f64,
    /// Aircraft 1's speed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    p1_speed: f64,
    /// Aircraft 2's speed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    p2_speed: f64,
    /// Aircraft 1's bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    p1_bank_max: f64,
    /// Aircraft 2's bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    p2_bank_max: f64,
    /// Include every integration substep in the JSON trajectory.
    #[arg(long)]
    substeps: bool,
    #[command(flatten)]
    search: SearchOpts,
    /// Print JSON (with the whole trajectory).
    #[arg(long)]
    json: bool,
}

/// Runs the CLI; returns the process exit code (2 on any error).
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    let result = match cli.command {
        Command::Fly(a) => fly(a),
        Command::Solve(a) => solve(a),
        Command::Play(a) => play(*a),
        Command::MatrixSearch(a) => matrix_search(a),
        Command::Bench(a) => bench::run(a.seconds, a.json, a.cases),
        Command::Study(a) => crate::study::study(*a),
        Command::Merge(a) => crate::study::merge(a),
        Command::PlotGame(a) => crate::study::plot_game(*a),
        Command::Results(a) => crate::results::run(a),
        Command::Demo => demo(),
    };
    match result {
        Ok(text) => {
            println!("{text}");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

fn parse_init(field: &str, text: &str, params: &AircraftParams) -> Result<AircraftState, Error> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let expected = "four comma-separated numbers X,Y,HEADING_DEG,BANK_DEG, e.g. -3,2.5,-90,0";
    if parts.len() != 4 {
        return Err(Error::Parse {
            field: field.into(),
            input: text.into(),
            expected: expected.into(),
        });
    }
    let mut v = [0.0; 4];
    for (slot, part) in v.iter_mut().zip(&parts) {
        *slot = part.parse::<f64>().map_err(|_| Error::Parse {
            field: field.into(),
            input: text.into(),
            expected: expected.into(),
        })?;
    }
    let s = AircraftState::new(v[0], v[1], v[2].to_radians(), v[3].to_radians(), params);
    s.validate(params).map_err(|e| e.within(field))?;
    Ok(s)
}

fn state_json(t: f64, s: &AircraftState) -> Value {
    json!({"t": t, "x": s.x, "y": s.y, "heading": s.heading, "bank": s.bank})
}

fn fly(a: FlyArgs) -> Result<String, Error> {
    let params = a.aircraft.params();
    params.validate()?;
    let init = parse_init("init", &a.init, &params)?;
    let maneuvers = Maneuver::parse_sequence(&a.maneuvers)?;
    let states = fly_sequence(&init, &maneuvers, &params);
    let dt = params.maneuver_time();
    if a.json {
        let list: Vec<Value> = states
            .iter()
            .enumerate()
            .map(|(k, s)| state_json(k as f64 * dt, s))
            .collect();
        return Ok(json!({ "states": list }).to_string());
    }
    let mut out =
        String::from("    t (s)        x (m)        y (m)  heading (deg)  bank (deg)  next\n");
    for (k, s) in states.iter().enumerate() {
        let next = maneuvers.get(k).map(|m| m.name()).unwrap_or("");
        let _ = writeln!(
            out,
            "{:9.3} {:12.4} {:12.4} {:14.3} {:11.3}  {next}",
            k as f64 * dt,
            s.x,
            s.y,
            s.heading.to_degrees(),
            s.bank.to_degrees()
        );
    }
    Ok(out.trim_end().to_string())
}

fn solve(a: SolveArgs) -> Result<String, Error> {
    let rows: Vec<Vec<f64>> = serde_json::from_str(&a.matrix).map_err(|e| Error::Parse {
        field: "matrix".into(),
        input: a.matrix.clone(),
        expected: format!("a JSON array of rows of numbers, e.g. [[0,-1],[-1,0]] ({e})"),
    })?;
    let sol = solver::solve_rows(&rows)?;
    if a.json {
        return Ok(
            json!({"value": sol.value, "row": sol.row.as_slice(), "col": sol.col.as_slice()})
                .to_string(),
        );
    }
    let fmt = |p: &[f64]| {
        p.iter()
            .map(|x| format!("{x:.6}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    Ok(format!(
        "value of the game (row player's payoff): {:.9}\nrow player's maxmin strategy:    {}\ncolumn player's minmax strategy: {}",
        sol.value,
        fmt(sol.row.as_slice()),
        fmt(sol.col.as_slice())
    ))
}

fn play(a: PlayArgs) -> Result<String, Error> {
    let p1 = AircraftParams {
        speed: a.p1_speed,
        roll_rate: a.p1_roll_rate.to_radians(),
        bank_max: a.p1_bank_max.to_radians(),
        ..AircraftParams::PAPER
    };
    let p2 = AircraftParams {
        speed: a.p2_speed,
        roll_rate: a.p2_roll_rate.to_radians(),
        bank_max: a.p2_bank_max.to_radians(),
        ..AircraftParams::PAPER
    };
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
    if !t1.is_search() && !t2.is_search() && !a.search.pairs().is_empty() {
        return Err(Error::Inconsistent {
            field: "search options".into(),
            rule:
                "apply to SMCTS tactics only (smcts, smcts-g, smcts-m), and neither player uses one"
                    .into(),
        });
    }
    let mut pilot1 = t1.pilot(Box::new(WallClock::new()))?;
    let mut pilot2 = t2.pilot(Box::new(WallClock::new()))?;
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
            });
        }
    };
    let record = runner::play(
        &game,
        initial,
        [&mut *pilot1, &mut *pilot2],
        a.seed,
        PlayOptions {
            k_game: a.k_game,
            record_substeps: a.substeps,
            record_reports: false,
        },
    )?;
    let end_time = record.states.last().map(|s| s.time).unwrap_or(0.0);
    let seq = |p: usize| {
        record
            .maneuvers
            .iter()
            .map(|m| m[p].letter())
            .collect::<String>()
    };
    if a.json {
        let aircraft_json = |s: &[AircraftState; 2]| {
            json!([
                {"x": s[0].x, "y": s[0].y, "heading": s[0].heading, "bank": s[0].bank},
                {"x": s[1].x, "y": s[1].y, "heading": s[1].heading, "bank": s[1].bank},
            ])
        };
        let states: Vec<Value> = record
            .states
            .iter()
            .map(|s| json!({"t": s.time, "aircraft": aircraft_json(&s.aircraft)}))
            .collect();
        let mut out = json!({
            "p1": t1.name(),
            "p2": t2.name(),
            "seed": a.seed,
            "check": match check { TerminalCheck::Substep => "substep", TerminalCheck::Decision => "decision" },
            "outcome": record.outcome.code(),
            "winner": match record.outcome { Outcome::Win(p) => json!(p.number()), Outcome::Draw => Value::Null },
            "win_time": record.win_time,
            "time": end_time,
            "decisions": record.maneuvers.len(),
            "maneuvers": [seq(0), seq(1)],
            "states": states,
        });
        if let Some(sub) = &record.substeps {
            let dt = game.params(Player::One).dt;
            let list: Vec<Value> = sub
                .iter()
                .enumerate()
                .map(|(k, s)| json!({"t": k as f64 * dt, "aircraft": aircraft_json(s)}))
                .collect();
            out["substeps"] = Value::Array(list);
        }
        return Ok(out.to_string());
    }
    let s0 = &record.states[0].aircraft;
    let show = |s: &AircraftState| {
        format!(
            "x {:7.3} m, y {:7.3} m, heading {:7.2} deg, bank {:6.2} deg",
            s.x,
            s.y,
            s.heading.to_degrees(),
            s.bank.to_degrees()
        )
    };
    let verdict = match record.outcome {
        Outcome::Win(p) => format!(
            "aircraft {} ({}) wins at t = {:.2} s",
            p.number(),
            if p == Player::One {
                t1.name()
            } else {
                t2.name()
            },
            record.win_time.unwrap_or(end_time)
        ),
        Outcome::Draw => format!(
            "draw: no win within {} maneuvers ({end_time:.0} s)",
            a.k_game
        ),
    };
    Ok(format!(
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
        seq(0),
        seq(1),
    ))
}

/// The demo's games: the paper's aircraft, seed 7, human-readable output.
fn demo_game(p1: &str, p2: &str) -> PlayArgs {
    PlayArgs {
        p1: p1.into(),
        p2: p2.into(),
        init1: None,
        init2: None,
        seed: 7,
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

fn demo() -> Result<String, Error> {
    let mut out = String::new();
    out.push_str("== smcts-dogfight demo ==\n\n");
    out.push_str("1. Fly: the paper's aircraft (2.5 m/s, 45 deg/s roll, 23 deg bank limit) from the\n   origin heading north, rolling right for 2 s, holding that bank for 2 s, then rolling left.\n\n");
    out.push_str(&fly(FlyArgs {
        init: "0,0,0,0".into(),
        maneuvers: "RRHHLL".into(),
        aircraft: AircraftOpts {
            speed: 2.5,
            roll_rate: 45.0,
            bank_max: 23.0,
            dt: 0.05,
            substeps: 20,
        },
        json: false,
    })?);
    out.push_str(
        "\n\n2. Solve: rock-paper-scissors, whose maxmin strategy is uniform with value 0.\n\n",
    );
    out.push_str(&solve(SolveArgs {
        matrix: "[[0,-1,1],[1,0,-1],[-1,1,0]]".into(),
        json: false,
    })?);
    out.push_str(
        "\n\n3. Play: MG (the paper's one-step matrix game) against a greedy pilot, seed 7.\n\n",
    );
    out.push_str(&play(demo_game("mg", "greedy"))?);
    out.push_str("\n\n4. Play: the paper's SMCTS-M (M_tree = 9, UCB1 c = 0.2, matrix playouts) against MG, seed 7.\n\n");
    out.push_str(&play(demo_game("smcts-m", "mg"))?);
    out.push_str("\n\n5. Matrix search: regret matching on rock-paper-scissors converges to (1/3, 1/3, 1/3).\n\n");
    out.push_str(&matrix_search(MatrixSearchArgs {
        matrix: "[[0,-1,1],[1,0,-1],[-1,1,0]]".into(),
        policy: "rm".into(),
        iterations: 100_000,
        final_move: "mixed".into(),
        explore: None,
        seed: 1,
        json: false,
    })?);
    out.push_str("\n\nTry: dogfight play --p1 smcts-m --p2 mg --iterations 2000 --seed 3\n     dogfight play --p1 smcts-m:policy=rm,final=mixed,time-ms=20 --p2 mg2\n     dogfight matrix-search '[[0,-1,2],[1,0,-1],[-2,1,0]]' --policy ucb1\n     dogfight solve '[[3,-1],[-2,1]]'\n     dogfight fly --init -3,2.5,-90,0 --maneuvers LLHRR --json\n     dogfight bench\n");
    Ok(out)
}

fn matrix_search(a: MatrixSearchArgs) -> Result<String, Error> {
    let rows: Vec<Vec<f64>> = serde_json::from_str(&a.matrix).map_err(|e| Error::Parse {
        field: "matrix".into(),
        input: a.matrix.clone(),
        expected: format!("a JSON array of rows of numbers ({e})"),
    })?;
    let mut policy = SelectionPolicy::from_name(&a.policy)?;
    if let Some(x) = a.explore {
        match &mut policy {
            SelectionPolicy::Exp3 { gamma } | SelectionPolicy::RegretMatching { gamma } => {
                *gamma = x
            }
            SelectionPolicy::Ucb1 { c } | SelectionPolicy::Ucb1Tuned { c } => *c = x,
            SelectionPolicy::Thompson { .. } => {
                return Err(Error::Inconsistent {
                    field: "explore".into(),
                    rule: "does not apply to policy thompson".into(),
                });
            }
        }
    }
    let config = SearchConfig {
        policy,
        final_move: FinalMove::from_name(&a.final_move)?,
        budget: Budget {
            iterations: Some(a.iterations),
            ..Budget::default()
        },
        ..SearchConfig::PAPER_M
    };
    let r = run_matrix_search(&rows, &config, a.seed)?;
    if a.json {
        return Ok(json!({
            "policy": policy.name(),
            "iterations": r.iterations,
            "row": r.row,
            "col": r.col,
            "exploitability": r.exploitability,
            "value": r.value,
            "nash_row": r.nash_row,
            "nash_col": r.nash_col,
        })
        .to_string());
    }
    let fmt = |p: &[f64]| {
        p.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    Ok(format!(
        "{} after {} iterations ({} final move):\n  row player:    {}   (Nash {})\n  column player: {}   (Nash {})\n  exploitability {:.5} (game value {:.6})",
        policy.name(),
        r.iterations,
        config.final_move.name(),
        fmt(&r.row),
        fmt(&r.nash_row),
        fmt(&r.col),
        fmt(&r.nash_col),
        r.exploitability,
        r.value
    ))
}
