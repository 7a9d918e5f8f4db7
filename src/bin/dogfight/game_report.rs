//! `dogfight game report`: docs/benchmarks.md and its figures from the JSON of
//! `game converge` and `game tournament` runs (what scripts/benchmarks.sh writes),
//! with the published figures beside the measured ones.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde::de::DeserializeOwned;

use smcts_dogfight::Error;
use smcts_dogfight::plot;
use smcts_dogfight::search::SelectionPolicy;

use crate::error::{CliError, CliResult};
use crate::game_converge::ConvergeJson;
use crate::game_tournament::TournamentJson;

/// Arguments of `dogfight game report`.
#[derive(Args, Debug)]
pub struct GameReportArgs {
    /// The folder of the runs' JSON: `converge-*.json` and `tournament-*.json`, each
    /// read as the types `converge` and `tournament` write (a file that is not one is
    /// refused, naming it and the field).
    #[arg(long)]
    pub dir: PathBuf,
    /// The Markdown file to write.
    #[arg(long, default_value = "docs/benchmarks.md")]
    pub out: PathBuf,
    /// The folder for the figures (SVG), relative to the Markdown file's folder.
    #[arg(long, default_value = "figures")]
    pub figures: String,
    /// A line of the introduction (how, when and under what load the runs were made);
    /// repeatable.
    #[arg(long)]
    pub note: Vec<String>,
}

/// What x a published figure is measured at.
#[derive(Clone, Copy, PartialEq)]
enum Axis {
    Iterations,
    Seconds,
}

/// A published figure on one of the games: who measured it, the policy, where and what.
struct Reference {
    source: &'static str,
    /// The source in a figure's label.
    short: &'static str,
    policy: &'static str,
    axis: Axis,
    x: f64,
    nash_conv: f64,
    /// The figure as the source words it.
    quoted: &'static str,
}

/// A benchmark game of the literature: the spec prefix its runs carry, its name and the
/// published figures on it (as quoted from Lisý et al. 2013 and
/// Bošanský et al. 2016).
struct Benchmark {
    spec_prefix: &'static str,
    name: &'static str,
    file: &'static str,
    references: &'static [Reference],
}

const LISY: &str = "Lisý et al. 2013";
const GTLIB: &str = "Bošanský et al. 2016 (GTLibrary)";

const BENCHMARKS: [Benchmark; 3] = [
    Benchmark {
        spec_prefix: "brps",
        name: "biased RPS",
        file: "brps",
        references: &[
            Reference {
                source: LISY,
                short: "Lisý et al.",
                policy: "UCT, ties 0.01",
                axis: Axis::Iterations,
                x: 1e5,
                nash_conv: 0.05,
                quoted: "0.05 at 1e5 iterations",
            },
            Reference {
                source: LISY,
                short: "Lisý et al.",
                policy: "UCT, ties 0.01",
                axis: Axis::Iterations,
                x: 1e6,
                nash_conv: 0.02,
                quoted: "about 0.02 at 1e6 iterations",
            },
        ],
    },
    Benchmark {
        spec_prefix: "oshi-zumo:coins=10,size=3,min-bid=1,",
        name: "Oshi-Zumo(10, 3, 1), win-tie-lose",
        file: "oshi_zumo",
        references: &[
            Reference {
                source: GTLIB,
                short: "GTLibrary",
                policy: "RM",
                axis: Axis::Seconds,
                x: 500.0,
                nash_conv: 1.0,
                quoted: "\"slightly over 1\" after 500 s at 1.6e5 iterations/s",
            },
            Reference {
                source: GTLIB,
                short: "GTLibrary",
                policy: "RM",
                axis: Axis::Iterations,
                x: 8e7,
                nash_conv: 1.0,
                quoted: "\"slightly over 1\" after 8e7 iterations (500 s at 1.6e5 iterations/s)",
            },
            Reference {
                source: GTLIB,
                short: "GTLibrary",
                policy: "UCT",
                axis: Axis::Seconds,
                x: 500.0,
                nash_conv: 1.5,
                quoted: "1.50 after 500 s",
            },
        ],
    },
    Benchmark {
        spec_prefix: "goofspiel:cards=5,order=descending,returns=wl",
        name: "Goofspiel(5), descending, win-loss",
        file: "goofspiel",
        references: &[Reference {
            source: GTLIB,
            short: "GTLibrary",
            policy: "UCT",
            axis: Axis::Seconds,
            x: 500.0,
            nash_conv: 0.35,
            quoted: "still above 0.35 after 500 s",
        }],
    },
];

/// One `game converge` run.
struct Run {
    game: String,
    label: String,
    /// Its time budget in seconds (`None` for an iteration budget).
    budget: Option<f64>,
    /// (iterations, seconds, NashConv, nodes) at each checkpoint.
    points: Vec<(f64, f64, f64, f64)>,
}

fn bad(file: &Path, rule: &str) -> Error {
    Error::Inconsistent {
        field: file.display().to_string(),
        rule: rule.into(),
    }
}

/// Largest run file read, bytes: a real run's JSON is a few kB (a tournament of the
/// most games a few MB).
const MAX_RUN_FILE: u64 = 64 << 20;

/// Most points a figure plots per curve, whatever the run holds: a real run's
/// doubling checkpoints are 35 at most.
const MAX_CURVE_POINTS: usize = 256;

/// A run's file read as the type it is (`T`), or the error naming the file and the
/// field.
fn read_json<T: DeserializeOwned>(file: &Path) -> CliResult<T> {
    let size = std::fs::metadata(file)
        .map_err(|e| bad(file, &e.to_string()))?
        .len();
    if size > MAX_RUN_FILE {
        return Err(bad(
            file,
            &format!("holds {size} bytes, more than a run writes ({MAX_RUN_FILE} at most)"),
        )
        .into());
    }
    let text = std::fs::read_to_string(file).map_err(|e| bad(file, &e.to_string()))?;
    // The error names the field: `converge-x.json.search.policy.gamma: invalid type`.
    smcts_dogfight::api::decode(&file.display().to_string(), &text).map_err(CliError::from)
}

/// `e` of a run's `file`, naming both.
fn invalid(file: &Path, e: Error) -> CliError {
    Error::Decode {
        path: file.display().to_string(),
        message: e.to_string(),
    }
    .into()
}

/// The runs' files named `{prefix}*.json` in `dir`, in name order.
fn files(dir: &Path, prefix: &str) -> CliResult<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir).map_err(|e| bad(dir, &e.to_string()))?;
    let mut out: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(prefix) && n.ends_with(".json"))
        })
        .collect();
    out.sort();
    Ok(out)
}

/// A search policy in the paper's words.
fn policy_label(p: &SelectionPolicy) -> String {
    match *p {
        SelectionPolicy::Ucb1 { c, ties } if ties > 0.0 => format!("UCB1 c = {c}, ties {ties}"),
        SelectionPolicy::Ucb1 { c, .. } => format!("UCB1 c = {c}"),
        // Neither is the published algorithm of its family (docs/games.md): RM+ clips
        // baseline-corrected regrets at zero and weights its average by t; EXP3-VR
        // gives every action a running-mean baseline and averages visit counts.
        SelectionPolicy::RegretMatching { gamma } => format!("RM+ (explore {gamma})"),
        SelectionPolicy::Exp3 { gamma } => format!("EXP3-VR (gamma {gamma})"),
        SelectionPolicy::Thompson { .. } => "thompson".into(),
        SelectionPolicy::Ucb1Tuned { .. } => "ucb1Tuned".into(),
    }
}

fn read_run(file: &Path) -> CliResult<Run> {
    let v = read_json::<ConvergeJson>(file)?
        .validate()
        .map_err(|e| invalid(file, e))?;
    let points = v
        .checkpoints
        .iter()
        .map(|c| (c.iterations as f64, c.seconds, c.nash_conv, c.nodes as f64))
        .collect();
    Ok(Run {
        game: v.game,
        label: policy_label(&v.search.policy),
        budget: v.search.seconds,
        points,
    })
}

/// Runs of one game with time budgets longer than the game's shortest (the 500 s runs
/// beside the 50 s ones) say their budget: the same policy appears once per budget.
fn label_budgets(runs: &mut [Run]) {
    let mut shortest: BTreeMap<String, f64> = BTreeMap::new();
    for r in runs.iter() {
        if let Some(b) = r.budget {
            let e = shortest.entry(r.game.clone()).or_insert(b);
            *e = e.min(b);
        }
    }
    for r in runs.iter_mut() {
        if let (Some(b), Some(&min)) = (r.budget, shortest.get(&r.game))
            && b > min
        {
            r.label = format!("{}, {} s", r.label, b);
        }
    }
}

fn fmt_int(v: f64) -> String {
    smcts_dogfight::explain::group_digits(v.max(0.0).round() as u64)
}

/// The NashConv at the checkpoint of `iterations` with its time, or blank.
fn at_checkpoint(run: &Run, iterations: f64) -> String {
    run.points
        .iter()
        .find(|p| p.0 == iterations)
        .map(|p| format!("{:.4} ({:.2} s)", p.2, p.1))
        .unwrap_or_default()
}

fn rate(run: &Run) -> f64 {
    run.points
        .last()
        .map(|p| if p.1 > 0.0 { p.0 / p.1 } else { f64::NAN })
        .unwrap_or(f64::NAN)
}

/// Where a policy's row goes: the order of scripts/benchmarks.sh (UCB1 without ties,
/// with them, EXP3, RM), then by name.
fn rank(label: &str) -> (u8, String) {
    let r = if label.starts_with("UCB1") && !label.contains("ties") {
        0
    } else if label.starts_with("UCB1") {
        1
    } else if label.starts_with("EXP3") {
        2
    } else if label.starts_with("RM") {
        3
    } else {
        4
    };
    (r, label.to_string())
}

/// Each run's end: NashConv, iterations, seconds, rate and tree size.
fn summary_table(runs: &[&Run]) -> String {
    let mut t = String::from(
        "| policy | NashConv at the end | iterations | seconds | iterations/s | nodes |\n|---|---|---|---|---|---|\n",
    );
    for r in runs {
        if let Some(p) = r.points.last() {
            let _ = writeln!(
                t,
                "| {} | {:.4} | {} | {:.1} | {:.2e} | {} |",
                r.label,
                p.2,
                fmt_int(p.0),
                p.1,
                rate(r),
                fmt_int(p.3)
            );
        }
    }
    t
}

/// NashConv (and the seconds of search so far) at every doubling checkpoint from
/// 2^`from` and at each run's last, one column per policy: at most 64 rows and one per
/// run, whatever the runs hold.
fn checkpoint_table(runs: &[&Run], from: u32) -> String {
    let mut t = String::from("| iterations |");
    for r in runs {
        let _ = write!(t, " {} |", r.label);
    }
    t.push_str("\n|---|");
    t.push_str(&"---|".repeat(runs.len()));
    t.push('\n');
    let doubling = |x: f64| x.fract() == 0.0 && (x as u64).is_power_of_two();
    let lasts = runs.iter().filter_map(|r| r.points.last().map(|p| p.0));
    let mut xs: Vec<f64> = runs
        .iter()
        .flat_map(|r| r.points.iter().map(|p| p.0).filter(|&x| doubling(x)))
        .chain(lasts)
        .filter(|&x| x >= f64::from(1u32 << from))
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    for x in xs {
        let _ = write!(t, "| {} |", fmt_int(x));
        for r in runs {
            let _ = write!(t, " {} |", at_checkpoint(r, x));
        }
        t.push('\n');
    }
    t
}

/// The curve of a run on one axis, leaving out checkpoints a log axis cannot show
/// (a NashConv of 0, a time of 0), thinned to [`MAX_CURVE_POINTS`].
fn curve(run: &Run, axis: Axis) -> plot::Curve {
    let points: Vec<(f64, f64)> = run
        .points
        .iter()
        .map(|p| (if axis == Axis::Iterations { p.0 } else { p.1 }, p.2))
        .filter(|&(x, y)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite())
        .collect();
    let (x, y) = thin(&points, MAX_CURVE_POINTS).into_iter().unzip();
    plot::Curve {
        label: run.label.clone(),
        x,
        y,
    }
}

/// At most `most` of `points` (x positive, in order), evenly spread on a log x axis:
/// the last point of each of `most - 1` equal spans of log x, and the first point.
/// A run's doubling checkpoints are a few per span at most, so all are kept.
fn thin(points: &[(f64, f64)], most: usize) -> Vec<(f64, f64)> {
    if points.len() <= most {
        return points.to_vec();
    }
    let lo = points
        .iter()
        .map(|p| p.0.ln())
        .fold(f64::INFINITY, f64::min);
    let hi = points
        .iter()
        .map(|p| p.0.ln())
        .fold(f64::NEG_INFINITY, f64::max);
    let spans = (most - 1) as f64;
    let span_of = |x: f64| {
        if hi > lo {
            (((x.ln() - lo) / (hi - lo)) * spans)
                .floor()
                .min(spans - 1.0) as usize
        } else {
            0
        }
    };
    let mut out = vec![points[0]];
    for (k, p) in points.iter().enumerate().skip(1) {
        let last_of_span = points
            .get(k + 1)
            .is_none_or(|q| span_of(q.0) != span_of(p.0));
        if last_of_span {
            out.push(*p);
        }
    }
    out
}

fn plot_err(e: String) -> Error {
    Error::Inconsistent {
        field: "plot".into(),
        rule: e,
    }
}

/// The measured figure to set beside a published one: the run of the same policy
/// family at the published x, or its last checkpoint when it stopped before.
fn beside(r: &Reference, runs: &[&Run]) -> String {
    let family = |label: &str| {
        let uct = r.policy.starts_with("UCT");
        let ties = r.policy.contains("ties");
        if uct {
            // The published UCT without a tie window is set beside both UCB1 runs.
            label.starts_with("UCB1") && (!ties || label.contains("ties"))
        } else {
            label.starts_with(r.policy)
        }
    };
    // A variant of the published algorithm is shown beside it, but judged against it
    // by no verdict: the figures measure two algorithms.
    let judge = |label: &str, here: f64| match variant_of(label) {
        Some(v) if !label.starts_with(&format!("{} ", r.policy)) => {
            format!(" ({v}, not the published {}: no verdict)", r.policy)
        }
        _ => verdict(here, r.nash_conv).to_string(),
    };
    let mut parts = Vec::new();
    for run in runs.iter().filter(|run| family(&run.label)) {
        let x_of = |p: &(f64, f64, f64, f64)| if r.axis == Axis::Iterations { p.0 } else { p.1 };
        let reached = run.points.iter().find(|p| x_of(p) >= r.x);
        let text = match (reached, run.points.last()) {
            (Some(p), _) => format!(
                "{}: {:.4} at {} iterations ({:.2} s){}",
                run.label,
                p.2,
                fmt_int(p.0),
                p.1,
                judge(&run.label, p.2)
            ),
            (None, Some(p)) => format!(
                "{}: {:.4} after {} iterations ({:.1} s), short of the published {}{}",
                run.label,
                p.2,
                fmt_int(p.0),
                p.1,
                if r.axis == Axis::Iterations {
                    format!("{} iterations", fmt_int(r.x))
                } else {
                    format!("{} s", r.x)
                },
                judge(&run.label, p.2)
            ),
            (None, None) => continue,
        };
        parts.push(text);
    }
    if parts.is_empty() {
        "not run".into()
    } else {
        parts.join("; ")
    }
}

/// This project's variant a label names, when it is one (`RM+`, `EXP3-VR`).
fn variant_of(label: &str) -> Option<&'static str> {
    ["RM+", "EXP3-VR"]
        .into_iter()
        .find(|v| label.starts_with(v))
}

fn verdict(here: f64, published: f64) -> &'static str {
    if here <= published {
        " (at or below)"
    } else {
        " (above)"
    }
}

fn convergence_section(
    md: &mut String,
    b: &Benchmark,
    runs: &[&Run],
    dir: &Path,
    rel: &str,
) -> CliResult {
    let _ = writeln!(md, "### {}\n", b.name);
    md.push_str(&summary_table(runs));
    md.push('\n');
    md.push_str(&checkpoint_table(runs, 4));
    md.push('\n');
    for (axis, what, x_label) in [
        (Axis::Iterations, "iterations", "iterations"),
        (Axis::Seconds, "seconds", "seconds of search"),
    ] {
        let curves: Vec<plot::Curve> = runs
            .iter()
            .map(|r| curve(r, axis))
            .filter(|c| !c.x.is_empty())
            .collect();
        if curves.is_empty() {
            continue;
        }
        let published: Vec<plot::Published> = b
            .references
            .iter()
            .filter(|r| r.axis == axis)
            .map(|r| plot::Published {
                label: format!("{} {}: {}", r.short, r.policy, r.nash_conv),
                x: r.x,
                y: r.nash_conv,
            })
            .collect();
        let name = format!("benchmarks_{}_{what}.svg", b.file);
        let path = dir.join(rel).join(&name);
        plot::convergence(
            &path,
            &format!("{}: NashConv vs {what}", b.name),
            x_label,
            "NashConv",
            &curves,
            &published,
        )
        .map_err(plot_err)?;
        let _ = writeln!(md, "![{}, NashConv vs {what}]({rel}/{name})\n", b.name);
    }
    if !b.references.is_empty() {
        md.push_str("| published | figure | here |\n|---|---|---|\n");
        for r in b.references {
            let _ = writeln!(
                md,
                "| {}, {} | {} | {} |",
                r.source,
                r.policy,
                r.quoted,
                beside(r, runs)
            );
        }
        md.push('\n');
    }
    Ok(())
}

/// One `game tournament` run, from its first search's side.
struct Match {
    game: String,
    p1: String,
    p2: String,
    games: u64,
    rates: [(f64, [f64; 2]); 3],
    mean_points: f64,
    seconds: f64,
    iterations: f64,
}

fn read_match(file: &Path) -> CliResult<Match> {
    let v = read_json::<TournamentJson>(file)?
        .validate()
        .map_err(|e| invalid(file, e))?;
    let r = |x: crate::game_tournament::RateJson| (x.rate, x.wilson95);
    Ok(Match {
        game: v.game,
        p1: policy_label(&v.p1.policy),
        p2: policy_label(&v.p2.policy),
        games: u64::from(v.games),
        rates: [r(v.wins), r(v.draws), r(v.losses)],
        mean_points: v.mean_points,
        seconds: v.seconds,
        iterations: v.p1.iterations.map_or(f64::NAN, |n| n as f64),
    })
}

fn pct(p: (f64, [f64; 2])) -> String {
    format!(
        "{:.1} [{:.1}, {:.1}]",
        100.0 * p.0,
        100.0 * p.1[0],
        100.0 * p.1[1]
    )
}

fn tournament_section(md: &mut String, game: &str, matches: &[&Match]) {
    let _ = writeln!(md, "### `{game}`\n");
    md.push_str("| p1 | p2 | games | iterations per move | p1 wins % [95%] | draws % [95%] | p1 losses % [95%] | p1 mean points | seconds per game |\n|---|---|---|---|---|---|---|---|---|\n");
    for m in matches {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {:+.3} | {:.3} |",
            m.p1,
            m.p2,
            m.games,
            fmt_int(m.iterations),
            pct(m.rates[0]),
            pct(m.rates[1]),
            pct(m.rates[2]),
            m.mean_points,
            m.seconds / m.games.max(1) as f64
        );
    }
    md.push('\n');
}

/// `dogfight game report`.
pub fn run(a: GameReportArgs, out: &mut dyn std::io::Write) -> CliResult {
    let text = write_report(&a)?;
    writeln!(out, "{text}").map_err(CliError::stdout)
}

fn write_report(a: &GameReportArgs) -> CliResult<String> {
    let mut runs: Vec<Run> = files(&a.dir, "converge-")?
        .iter()
        .map(|f| read_run(f))
        .collect::<CliResult<_>>()?;
    label_budgets(&mut runs);
    runs.sort_by_key(|r| rank(&r.label));
    let matches: Vec<Match> = files(&a.dir, "tournament-")?
        .iter()
        .map(|f| read_match(f))
        .collect::<CliResult<_>>()?;
    if runs.is_empty() && matches.is_empty() {
        return Err(bad(&a.dir, "holds no converge-*.json or tournament-*.json").into());
    }
    let dir = a.out.parent().map(PathBuf::from).unwrap_or_default();
    std::fs::create_dir_all(dir.join(&a.figures)).map_err(|e| Error::Inconsistent {
        field: "figures".into(),
        rule: e.to_string(),
    })?;
    let mut md =
        String::from("# Benchmarks: the engine on the standard simultaneous-move games\n\n");
    for n in &a.note {
        md.push_str(n);
        md.push('\n');
    }
    md.push_str(
        "\n<!-- discussion: intro -->\n\n## Convergence\n\n<!-- discussion: convergence -->\n\n",
    );
    let mut shown = vec![false; runs.len()];
    for b in &BENCHMARKS {
        let mine: Vec<&Run> = runs
            .iter()
            .enumerate()
            .filter(|(_, r)| r.game.starts_with(b.spec_prefix))
            .map(|(i, r)| {
                shown[i] = true;
                r
            })
            .collect();
        if !mine.is_empty() {
            convergence_section(&mut md, b, &mine, &dir, &a.figures)?;
        }
    }
    let mut others: BTreeMap<&str, Vec<&Run>> = BTreeMap::new();
    for (r, _) in runs.iter().zip(&shown).filter(|(_, s)| !**s) {
        others.entry(r.game.as_str()).or_default().push(r);
    }
    for (game, rs) in others {
        let _ = writeln!(md, "### `{game}`\n");
        md.push_str(&summary_table(&rs));
        md.push('\n');
        md.push_str(&checkpoint_table(&rs, 4));
        md.push('\n');
    }
    md.push_str("## Online round robins\n\n<!-- discussion: tournaments -->\n\n");
    let mut by_game: BTreeMap<&str, Vec<&Match>> = BTreeMap::new();
    for m in &matches {
        by_game.entry(m.game.as_str()).or_default().push(m);
    }
    for (game, ms) in by_game {
        tournament_section(&mut md, game, &ms);
    }
    md.push_str("## Where they agree\n\n<!-- discussion: agreement -->\n");
    let md =
        crate::results::insert_discussion(md, &a.out.with_file_name("benchmarks-discussion.md"));
    std::fs::write(&a.out, &md).map_err(|e| bad(&a.out, &e.to_string()))?;
    Ok(format!(
        "wrote {} ({} curves, {} matches)",
        a.out.display(),
        runs.len(),
        matches.len()
    ))
}
