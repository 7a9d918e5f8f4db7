//! `dogfight study`: a Monte Carlo study across threads, with per-game rows streamed
//! to files so that any accepted number of games runs in bounded memory.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::{Value, json};

use smcts_dogfight::Error;
use smcts_dogfight::aircraft::AircraftParams;
use smcts_dogfight::rules::TerminalCheck;
use smcts_dogfight::study::{self, GameResult, StudyConfig, Summary, Tally, play_game_with_clock};

use crate::error::{CliError, CliResult};
use crate::options::{SearchOpts, clock, parse_seed, threads};
use smcts_dogfight::plot;

/// What defines a study on the command line: a paper case or a custom setup.
#[derive(Args, Debug, Clone)]
pub struct StudySpec {
    /// One of the paper's cases (Table 3): I, II, III, IV. Without it: the custom setup.
    #[arg(long)]
    pub case: Option<String>,
    /// Aircraft 1's tactic (custom setup, default mg; a search tactic also takes the
    /// search flags).
    #[arg(long)]
    pub p1: Option<String>,
    /// Aircraft 2's tactic (custom setup, default mg).
    #[arg(long)]
    pub p2: Option<String>,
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
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// When wins are checked: substep (default) or decision.
    #[arg(long, default_value = "substep")]
    pub check: String,
    /// Game length K_game, maneuvers.
    #[arg(long, default_value_t = smcts_dogfight::runner::K_GAME_PAPER)]
    pub k_game: u32,
    /// Half-width of the square the initial positions are drawn from, m.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    pub box_half_width: f64,
    #[command(flatten)]
    pub search: SearchOpts,
}

impl StudySpec {
    /// The study this describes.
    pub fn config(&self) -> Result<StudyConfig, Error> {
        let check: TerminalCheck = self.check.parse()?;
        let named = |field: &str, t: &Option<String>| {
            t.as_deref()
                .map(|text| self.search.tactic(field, text))
                .transpose()
        };
        let tactics = [named("p1", &self.p1)?, named("p2", &self.p2)?];
        let mut cfg =
            StudyConfig::named(self.case.as_deref(), tactics, self.games, self.seed, check)?;
        // The search flags also reach a case's SMCTS-M (its only way to change knobs).
        if self.case.is_some() {
            for (i, field) in ["p1", "p2"].iter().enumerate() {
                cfg.tactics[i] = self.search.apply(field, cfg.tactics[i])?;
            }
        }
        // As in `play`: knobs that no player can use are a mistake, not a no-op.
        self.search.check_used(&cfg.tactics)?;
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
    /// Worker threads (default: all cores; at most 4 per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only the K-th of N disjoint slices (1-based), e.g. 3/8, for `dogfight merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Write the games' results for `dogfight merge` to this file (the whole study, or
    /// the shard). A shard without it prints them on stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write per-game results as CSV.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the win/loss/draw bars with 95% intervals (.svg or .png).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Games held in memory at once: one chunk is played in parallel, then handed on in
/// index order (a few hundred kB however long the study).
const CHUNK: u32 = 4096;

fn parse_shard(text: &str) -> Result<(u32, u32), Error> {
    let bad = || Error::parse("shard", text, "K/N with integers 1 <= K <= N, e.g. 2/4");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    Ok((
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    ))
}

/// Plays games `[from, to)` on `threads` threads with a progress bar on stderr and hands
/// each result to `each` in index order; returns the wall time, s.
pub fn for_each_game(
    cfg: &StudyConfig,
    from: u32,
    to: u32,
    threads: usize,
    each: &mut dyn FnMut(&GameResult) -> CliResult,
) -> CliResult<f64> {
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
    let mut start = from;
    while start < to {
        let end = to.min(start.saturating_add(CHUNK));
        let chunk: Result<Vec<GameResult>, Error> = pool.install(|| {
            (start..end)
                .into_par_iter()
                .map(|g| {
                    let r = play_game_with_clock(cfg, &game, g, &clock);
                    bar.inc(1);
                    r
                })
                .collect()
        });
        for r in &chunk? {
            each(r)?;
        }
        start = end;
    }
    bar.finish_and_clear();
    Ok(t0.elapsed().as_secs_f64())
}

/// Every game's result in memory: for the bounded studies of `dogfight results`.
pub fn run_games(
    cfg: &StudyConfig,
    from: u32,
    to: u32,
    threads: usize,
) -> CliResult<(Vec<GameResult>, f64)> {
    let mut all = Vec::with_capacity((to - from) as usize);
    let wall = for_each_game(cfg, from, to, threads, &mut |r| {
        all.push(r.clone());
        Ok(())
    })?;
    Ok((all, wall))
}

/// The summary as JSON: the core's own encoding, the same as the JS API's.
pub fn summary_json(s: &Summary) -> Value {
    serde_json::to_value(s).unwrap_or(Value::Null)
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

/// Checks before a long run that each output can be written: plots by extension and
/// folder, the other files by creating them.
pub fn create(path: &Path) -> CliResult<BufWriter<File>> {
    File::create(path)
        .map(BufWriter::new)
        .map_err(|e| CliError::io(path, e))
}

/// Streams per-game CSV rows.
pub struct CsvOut {
    path: PathBuf,
    w: BufWriter<File>,
}

impl CsvOut {
    /// Creates the file and writes the header.
    pub fn create(path: &Path) -> CliResult<CsvOut> {
        let mut w = create(path)?;
        writeln!(w, "{}", study::CSV_HEADER).map_err(|e| CliError::io(path, e))?;
        Ok(CsvOut {
            path: path.to_path_buf(),
            w,
        })
    }

    /// One game's row.
    pub fn row(&mut self, r: &GameResult) -> CliResult {
        self.w
            .write_all(study::csv_row(r).as_bytes())
            .map_err(|e| CliError::io(&self.path, e))
    }

    /// Flushes the file.
    pub fn finish(mut self) -> CliResult {
        self.w.flush().map_err(|e| CliError::io(&self.path, e))
    }
}

/// Streams a partial result (`study::Partial`'s JSON form, row by row, each with its
/// checksum).
struct PartialOut<'a> {
    what: Option<PathBuf>,
    w: Box<dyn Write + 'a>,
    rows: u64,
    check: study::ShardCheck,
}

impl<'a> PartialOut<'a> {
    fn begin(
        what: Option<PathBuf>,
        mut w: Box<dyn Write + 'a>,
        cfg: &StudyConfig,
        range: [u32; 2],
    ) -> CliResult<PartialOut<'a>> {
        let fail = |e: std::io::Error| match &what {
            Some(p) => CliError::io(p, e),
            None => CliError::stdout(e),
        };
        let config = serde_json::to_string(cfg).map_err(|e| fail(e.into()))?;
        write!(
            w,
            "{{\"version\":{},\"config\":{config},\"range\":[{},{}],\"results\":[",
            study::PARTIAL_VERSION,
            range[0],
            range[1]
        )
        .map_err(fail)?;
        Ok(PartialOut {
            what,
            w,
            rows: 0,
            check: study::ShardCheck::new(cfg)?,
        })
    }

    fn fail(&self, e: std::io::Error) -> CliError {
        match &self.what {
            Some(p) => CliError::io(p, e),
            None => CliError::stdout(e),
        }
    }

    fn row(&mut self, r: &GameResult) -> CliResult {
        if self.rows > 0 {
            self.w.write_all(b",").map_err(|e| self.fail(e))?;
        }
        self.rows += 1;
        let row = self.check.row(r);
        serde_json::to_writer(&mut self.w, &row).map_err(|e| self.fail(e.into()))
    }

    fn finish(mut self) -> CliResult {
        let end = self.w.write_all(b"]}\n").and_then(|_| self.w.flush());
        end.map_err(|e| self.fail(e))
    }
}

/// Writes the summary (text or JSON) and the plot.
#[allow(clippy::too_many_arguments)]
pub fn report(
    cfg: &StudyConfig,
    s: &Summary,
    wall: Option<(f64, usize)>,
    plot_path: &Option<PathBuf>,
    as_json: bool,
    label: &str,
    extra: Option<(String, Value)>,
    out: &mut dyn Write,
) -> CliResult {
    if let Some(path) = plot_path {
        plot::outcome_bars(
            path,
            &format!("{label}: {}", describe_short(cfg)),
            &[bars(label, s)],
        )
        .map_err(CliError::Plot)?;
    }
    if as_json {
        let mut v = summary_json(s);
        v["config"] = serde_json::to_value(cfg).unwrap_or(Value::Null);
        if let Some((wall_s, threads)) = wall {
            v["wallSeconds"] = json!(wall_s);
            v["threads"] = json!(threads);
            v["gamesPerSecond"] = json!(s.games as f64 / wall_s);
            v["decisionsPerSecond"] = json!(s.decisions as f64 / wall_s);
        }
        if let Some((k, x)) = extra {
            v[k] = x;
        }
        return writeln!(out, "{v}").map_err(CliError::stdout);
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
    let mut text = format!(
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
        text.push_str(&format!(
            "\n\n{wall_s:.2} s on {threads} thread(s): {:.1} games/s, {:.0} decisions/s",
            s.games as f64 / wall_s,
            s.decisions as f64 / wall_s
        ));
    }
    if let Some((_, Value::String(note))) = extra {
        text.push_str(&format!("\n{note}"));
    }
    writeln!(out, "{text}").map_err(CliError::stdout)
}

/// The label of a study in reports.
pub fn label_of(spec: &StudySpec) -> String {
    match &spec.case {
        Some(c) => format!("Case {}", c.to_ascii_uppercase()),
        None => "Study".into(),
    }
}

/// `dogfight study`.
pub fn run(a: StudyArgs, out: &mut dyn Write) -> CliResult {
    let cfg = a.spec.config()?;
    let threads = threads(a.threads)?;
    let (from, to) = match &a.shard {
        Some(text) => {
            let (k, n) = parse_shard(text)?;
            cfg.shard(k, n)?
        }
        None => (0, cfg.games),
    };
    // Each thread plays one game at a time, holding both players' trees.
    let at_once = threads.min((to - from).max(1) as usize);
    crate::options::check_memory(&crate::options::search_trees(&cfg.tactics), at_once)?;
    // The partial result of a shard without --out takes stdout: a summary cannot share it.
    let partial_on_stdout = a.shard.is_some() && a.out.is_none();
    if partial_on_stdout && a.json {
        return Err(Error::Inconsistent {
            field: "json".into(),
            rule: "a shard without --out prints its partial result on stdout; add --out FILE to also print the summary".into(),
        }
        .into());
    }
    // Every output is checked (and every file created) before the long run.
    if let Some(p) = &a.plot {
        plot::check_target(p).map_err(CliError::Plot)?;
    }
    let mut csv = a.csv.as_deref().map(CsvOut::create).transpose()?;
    let mut partial = match (&a.out, partial_on_stdout) {
        (Some(path), _) => Some(PartialOut::begin(
            Some(path.clone()),
            Box::new(create(path)?),
            &cfg,
            [from, to],
        )?),
        (None, true) => Some(PartialOut::begin(
            None,
            Box::new(&mut *out),
            &cfg,
            [from, to],
        )?),
        (None, false) => None,
    };
    let mut tally = Tally::default();
    let wall = for_each_game(&cfg, from, to, threads, &mut |r| {
        tally.add(r);
        if let Some(c) = csv.as_mut() {
            c.row(r)?;
        }
        if let Some(p) = partial.as_mut() {
            p.row(r)?;
        }
        Ok(())
    })?;
    if let Some(c) = csv {
        c.finish()?;
    }
    // Moved whatever it holds, so that its borrow of stdout ends here.
    partial.map(PartialOut::finish).transpose()?;
    if partial_on_stdout {
        return Ok(());
    }
    let label = match &a.shard {
        Some(text) => format!("{} shard {text}", label_of(&a.spec)),
        None => label_of(&a.spec),
    };
    let extra = a.out.as_ref().map(|p| {
        if a.json {
            (
                "out".to_string(),
                json!({"file": p.display().to_string(), "range": [from, to]}),
            )
        } else {
            (
                "out".to_string(),
                json!(format!(
                    "games [{from}, {to}) of {} written to {}",
                    cfg.games,
                    p.display()
                )),
            )
        }
    });
    report(
        &cfg,
        &tally.summary(),
        Some((wall, threads)),
        &a.plot,
        a.json,
        &label,
        extra,
        out,
    )
}
