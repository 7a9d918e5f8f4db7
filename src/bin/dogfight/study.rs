//! `dogfight study`, `merge` and `plot-game`: Monte Carlo studies across threads and
//! machines, and plots.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::{Value, json};

use smcts_dogfight::Error;
use smcts_dogfight::aircraft::AircraftParams;
use smcts_dogfight::rules::TerminalCheck;
use smcts_dogfight::runner::Outcome;
use smcts_dogfight::search::Clock;
use smcts_dogfight::study::{
    self, Case, GameResult, Partial, StudyConfig, Summary, play_game_with_clock, summarize,
};

use crate::cli::{SearchOpts, WallClock};
use crate::plot;

/// What defines a study on the command line: a paper case or a custom setup.
#[derive(Args, Debug, Clone)]
pub struct StudySpec {
    /// One of the paper's cases (Table 3): I, II, III, IV. Without it: the custom setup.
    #[arg(long)]
    pub case: Option<String>,
    /// Aircraft 1's tactic (custom setup; a search tactic also takes the search flags).
    #[arg(long, default_value = "mg")]
    pub p1: String,
    /// Aircraft 2's tactic.
    #[arg(long, default_value = "mg")]
    pub p2: String,
    /// Aircraft 1's roll rate, deg/s (custom setup).
    #[arg(long, allow_hyphen_values = true)]
    pub p1_roll_rate: Option<f64>,
    /// Aircraft 2's roll rate, deg/s (custom setup).
    #[arg(long, allow_hyphen_values = true)]
    pub p2_roll_rate: Option<f64>,
    /// Aircraft 1's speed, m/s.
    #[arg(long, allow_hyphen_values = true)]
    pub p1_speed: Option<f64>,
    /// Aircraft 2's speed, m/s.
    #[arg(long, allow_hyphen_values = true)]
    pub p2_speed: Option<f64>,
    /// Aircraft 1's bank limit, deg.
    #[arg(long, allow_hyphen_values = true)]
    pub p1_bank_max: Option<f64>,
    /// Aircraft 2's bank limit, deg.
    #[arg(long, allow_hyphen_values = true)]
    pub p2_bank_max: Option<f64>,
    /// Number of games M_s (each draw of initial conditions is played twice, swapped).
    #[arg(long, default_value_t = 100)]
    pub games: u32,
    /// Study seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// When wins are checked: substep (default) or decision.
    #[arg(long, default_value = "substep")]
    pub check: String,
    /// Game length K_game, maneuvers.
    #[arg(long, default_value_t = smcts_dogfight::runner::K_GAME_PAPER)]
    pub k_game: u32,
    /// Half-width of the square the initial positions are drawn from, m.
    #[arg(long, default_value_t = 2.5)]
    pub box_half_width: f64,
    #[command(flatten)]
    pub search: SearchOpts,
}

impl StudySpec {
    /// The study this describes.
    pub fn config(&self) -> Result<StudyConfig, Error> {
        let check: TerminalCheck = self.check.parse()?;
        let mut cfg = match &self.case {
            Some(c) => c.parse::<Case>()?.config(self.games, self.seed, check),
            None => StudyConfig {
                k_game: self.k_game,
                ..StudyConfig::paper(
                    [self.p1.parse()?, self.p2.parse()?],
                    self.games,
                    self.seed,
                    check,
                )
            },
        };
        if self.case.is_some() && (self.p1 != "mg" || self.p2 != "mg") {
            return Err(Error::Inconsistent {
                field: "p1/p2".into(),
                rule: "a --case fixes both tactics; use the search flags to change SMCTS-M's knobs, or leave out --case".into(),
            });
        }
        let names = [
            if self.case.is_some() {
                None
            } else {
                Some(&self.p1)
            },
            if self.case.is_some() {
                None
            } else {
                Some(&self.p2)
            },
        ];
        for (i, field) in ["p1", "p2"].iter().enumerate() {
            let t = match names[i] {
                Some(text) => self.search.tactic(field, text)?,
                None => {
                    let mut t = cfg.tactics[i];
                    if t.is_search() {
                        for (k, v) in self.search.pairs() {
                            t = t.with_option(k, &v).map_err(|e| e.within(field))?;
                        }
                    }
                    t
                }
            };
            cfg.tactics[i] = t;
        }
        let set =
            |p: &mut AircraftParams, roll: Option<f64>, speed: Option<f64>, bank: Option<f64>| {
                if let Some(r) = roll {
                    p.roll_rate = r.to_radians();
                }
                if let Some(v) = speed {
                    p.speed = v;
                }
                if let Some(b) = bank {
                    p.bank_max = b.to_radians();
                }
            };
        set(
            &mut cfg.aircraft[0],
            self.p1_roll_rate,
            self.p1_speed,
            self.p1_bank_max,
        );
        set(
            &mut cfg.aircraft[1],
            self.p2_roll_rate,
            self.p2_speed,
            self.p2_bank_max,
        );
        cfg.k_game = self.k_game;
        cfg.initial.half_width = self.box_half_width;
        cfg.validate()?;
        Ok(cfg)
    }
}

/// Arguments of `dogfight study`.
#[derive(Args, Debug)]
pub struct StudyArgs {
    #[command(flatten)]
    pub spec: StudySpec,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only the K-th of N disjoint slices (1-based), e.g. 3/8, and write a partial
    /// result for `dogfight merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Where to write the partial result of a shard (default: stdout).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write per-game results as CSV.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the win/loss/draw bars with 95% intervals (.svg or .png).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `dogfight merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Partial results written by `dogfight study --shard K/N --out FILE`.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Write per-game results as CSV.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the bars (.svg or .png).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `dogfight plot-game`.
#[derive(Args, Debug)]
pub struct PlotGameArgs {
    #[command(flatten)]
    pub spec: StudySpec,
    /// Index of the game in the study (0-based; odd games are the swapped replays).
    #[arg(long, default_value_t = 0)]
    pub game: u32,
    /// Output file (.svg or .png).
    #[arg(long)]
    pub out: PathBuf,
    /// Time stamps every this many seconds.
    #[arg(long, default_value_t = 5.0)]
    pub stamp_every: f64,
}

fn clock() -> Box<dyn Clock + Send> {
    Box::new(WallClock::new())
}

fn parse_shard(text: &str) -> Result<(u32, u32), Error> {
    let bad = || Error::parse("shard", text, "K/N with integers 1 <= K <= N, e.g. 2/4");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    Ok((
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    ))
}

/// Runs games `[from, to)` on `threads` threads with a progress bar on stderr.
pub fn run_games(
    cfg: &StudyConfig,
    from: u32,
    to: u32,
    threads: usize,
) -> Result<(Vec<GameResult>, f64), Error> {
    let game = cfg.validate()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Inconsistent {
            field: "threads".into(),
            rule: format!("could not start the thread pool: {e}"),
        })?;
    let bar = ProgressBar::new(u64::from(to - from));
    bar.set_style(
        ProgressStyle::with_template("{spinner} {bar:40} {pos}/{len} games  {per_sec}  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let t0 = Instant::now();
    let results: Result<Vec<GameResult>, Error> = pool.install(|| {
        (from..to)
            .into_par_iter()
            .map(|g| {
                let r = play_game_with_clock(cfg, &game, g, &clock);
                bar.inc(1);
                r
            })
            .collect()
    });
    bar.finish_and_clear();
    Ok((results?, t0.elapsed().as_secs_f64()))
}

fn summary_json(s: &Summary) -> Value {
    json!({
        "games": s.games,
        "wins1": s.wins1,
        "wins2": s.wins2,
        "draws": s.draws,
        "p_w1": s.p_w1,
        "p_w2": s.p_w2,
        "p_d": s.p_d,
        "ci": {"p_w1": s.ci.p_w1, "p_w2": s.ci.p_w2, "p_d": s.ci.p_d},
        "mean_win_time1": s.mean_win_time1,
        "mean_win_time2": s.mean_win_time2,
        "mean_win_time": s.mean_win_time,
        "decisions": s.decisions,
    })
}

fn describe(cfg: &StudyConfig) -> String {
    format!(
        "aircraft 1 ({}, roll {:.1} deg/s) vs aircraft 2 ({}, roll {:.1} deg/s), wins checked per {}",
        cfg.tactics[0].name(),
        cfg.aircraft[0].roll_rate.to_degrees(),
        cfg.tactics[1].name(),
        cfg.aircraft[1].roll_rate.to_degrees(),
        match cfg.rules.check {
            TerminalCheck::Substep => "substep",
            TerminalCheck::Decision => "decision",
        }
    )
}

fn report(
    cfg: &StudyConfig,
    results: &[GameResult],
    wall: Option<(f64, usize)>,
    csv: &Option<PathBuf>,
    plot_path: &Option<PathBuf>,
    as_json: bool,
    label: &str,
) -> Result<String, Error> {
    let s = summarize(results);
    if let Some(path) = csv {
        std::fs::write(path, study::to_csv(results)).map_err(|e| io_error(path, e))?;
    }
    if let Some(path) = plot_path {
        plot::outcome_bars(
            path,
            &format!("{label}: {}", describe_short(cfg)),
            &[bars(label, &s)],
        )
        .map_err(|e| Error::Inconsistent {
            field: "plot".into(),
            rule: e,
        })?;
    }
    if as_json {
        let mut v = summary_json(&s);
        v["config"] = serde_json::to_value(cfg).unwrap_or(Value::Null);
        if let Some((wall_s, threads)) = wall {
            v["wall_s"] = json!(wall_s);
            v["threads"] = json!(threads);
            v["games_per_s"] = json!(s.games as f64 / wall_s);
            v["decisions_per_s"] = json!(s.decisions as f64 / wall_s);
        }
        return Ok(v.to_string());
    }
    let pct = |p: f64, ci: [f64; 2]| {
        format!(
            "{:5.1}%  [{:5.1}, {:5.1}]",
            100.0 * p,
            100.0 * ci[0],
            100.0 * ci[1]
        )
    };
    let t = |x: Option<f64>| x.map(|v| format!("{v:.2} s")).unwrap_or_else(|| "-".into());
    let mut out = format!(
        "{label}: {}\n{} games (M_s), seed {}\n\n             share   95% interval       games  mean time to win\n\
         P_w1   {}   {:>5}  {}\n\
         P_w2   {}   {:>5}  {}\n\
         P_d    {}   {:>5}",
        describe(cfg),
        s.games,
        cfg.seed,
        pct(s.p_w1, s.ci.p_w1),
        s.wins1,
        t(s.mean_win_time1),
        pct(s.p_w2, s.ci.p_w2),
        s.wins2,
        t(s.mean_win_time2),
        pct(s.p_d, s.ci.p_d),
        s.draws,
    );
    if let Some((wall_s, threads)) = wall {
        out.push_str(&format!(
            "\n\n{wall_s:.2} s on {threads} thread(s): {:.1} games/s, {:.0} decisions/s",
            s.games as f64 / wall_s,
            s.decisions as f64 / wall_s
        ));
    }
    Ok(out)
}

fn describe_short(cfg: &StudyConfig) -> String {
    format!("{} vs {}", cfg.tactics[0].name(), cfg.tactics[1].name())
}

/// The bar group of a summary.
pub fn bars(label: &str, s: &Summary) -> plot::OutcomeBars {
    plot::OutcomeBars {
        label: label.to_string(),
        p_w1: s.p_w1,
        p_w2: s.p_w2,
        p_d: s.p_d,
        ci_w1: s.ci.p_w1,
        ci_w2: s.ci.p_w2,
        ci_d: s.ci.p_d,
        games: s.games,
    }
}

fn io_error(path: &Path, e: std::io::Error) -> Error {
    Error::Inconsistent {
        field: path.display().to_string(),
        rule: format!("could not be written or read: {e}"),
    }
}

fn label_of(spec: &StudySpec) -> String {
    match &spec.case {
        Some(c) => format!("Case {}", c.to_ascii_uppercase()),
        None => "Study".into(),
    }
}

/// `dogfight study`.
pub fn study(a: StudyArgs) -> Result<String, Error> {
    let cfg = a.spec.config()?;
    let threads = match a.threads {
        Some(0) => {
            return Err(Error::range("threads", 0.0, "must be an integer >= 1"));
        }
        Some(t) => t,
        None => std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
    };
    let (from, to) = match &a.shard {
        Some(text) => {
            let (k, n) = parse_shard(text)?;
            cfg.shard(k, n)?
        }
        None => (0, cfg.games),
    };
    let (results, wall) = run_games(&cfg, from, to, threads)?;
    if a.shard.is_some() {
        let part = Partial {
            version: 1,
            config: cfg,
            range: [from, to],
            results,
        };
        let text = serde_json::to_string(&part).map_err(|e| Error::Inconsistent {
            field: "shard".into(),
            rule: e.to_string(),
        })?;
        return match &a.out {
            Some(path) => {
                std::fs::write(path, &text).map_err(|e| io_error(path, e))?;
                Ok(format!(
                    "games [{from}, {to}) of {} written to {} ({wall:.2} s)",
                    part.config.games,
                    path.display()
                ))
            }
            None => Ok(text),
        };
    }
    report(
        &cfg,
        &results,
        Some((wall, threads)),
        &a.csv,
        &a.plot,
        a.json,
        &label_of(&a.spec),
    )
}

/// `dogfight merge`.
pub fn merge(a: MergeArgs) -> Result<String, Error> {
    let mut parts = Vec::new();
    for path in &a.files {
        let text = std::fs::read_to_string(path).map_err(|e| io_error(path, e))?;
        let part: Partial = serde_json::from_str(&text).map_err(|e| Error::Parse {
            field: path.display().to_string(),
            input: text.chars().take(60).collect(),
            expected: format!(
                "a partial result written by `dogfight study --shard K/N --out FILE` ({e})"
            ),
        })?;
        parts.push(part);
    }
    let (cfg, results) = study::merge(&parts)?;
    report(
        &cfg,
        &results,
        None,
        &a.csv,
        &a.plot,
        a.json,
        "Merged study",
    )
}

/// Replays game `index` of the study and draws it like the paper's Figure 4; returns
/// the outcome in words.
pub fn draw_game(
    cfg: &StudyConfig,
    index: u32,
    path: &Path,
    title: &str,
    stamp_every: f64,
) -> Result<String, Error> {
    let rec = study::replay_game(cfg, index, &clock)?;
    let dt = cfg.aircraft[0].dt;
    let sub = rec.substeps.as_deref().unwrap_or(&[]);
    let track = |i: usize| -> Vec<plot::TrackPoint> {
        sub.iter()
            .enumerate()
            .map(|(k, s)| plot::TrackPoint {
                t: k as f64 * dt,
                x: s[i].x,
                y: s[i].y,
                heading: s[i].heading,
            })
            .collect()
    };
    let outcome = match rec.outcome {
        Outcome::Win(p) => format!(
            "aircraft {} wins at t = {:.2} s",
            p.number(),
            rec.win_time.unwrap_or(0.0)
        ),
        Outcome::Draw => format!("draw after {} s", rec.maneuvers.len()),
    };
    let ws = &cfg.rules.win_set;
    let cone = plot::WinCone {
        d_min: ws.d_min,
        d_max: ws.d_max,
        bearing_max: ws.bearing_max,
    };
    plot::trajectory(
        path,
        title,
        &outcome,
        &track(0),
        &track(1),
        &cone,
        stamp_every,
    )
    .map_err(|e| Error::Inconsistent {
        field: "plot".into(),
        rule: e,
    })?;
    Ok(outcome)
}

/// `dogfight plot-game`.
pub fn plot_game(a: PlotGameArgs) -> Result<String, Error> {
    let cfg = a.spec.config()?;
    let title = format!(
        "{} game {}{}: {} (blue) vs {} (red)",
        label_of(&a.spec),
        a.game,
        if a.game % 2 == 1 { " (swapped)" } else { "" },
        cfg.tactics[0].name(),
        cfg.tactics[1].name()
    );
    let outcome = draw_game(&cfg, a.game, &a.out, &title, a.stamp_every)?;
    Ok(format!("{outcome}; plot written to {}", a.out.display()))
}
