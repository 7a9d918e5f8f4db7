//! `dogfight results`: regenerates docs/results.md and its figures: the paper's Cases
//! I-IV, then the questions the paper leaves open. Everything is seeded, so a rerun
//! gives the same tables.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use clap::Args;

use smcts_dogfight::aircraft::AircraftParams;
use smcts_dogfight::rules::{Rules, TerminalCheck};
use smcts_dogfight::runner::{InitialConditions, K_GAME_PAPER, Outcome};
use smcts_dogfight::search::PlayoutPolicy;
use smcts_dogfight::study::{self, Case, StudyConfig, Summary, summarize};
use smcts_dogfight::{Error, Player, Tactic};

use crate::error::{CliError, CliResult};
use crate::study::{bars, run_games};
use smcts_dogfight::plot;

/// Arguments of `dogfight results`.
#[derive(Args, Debug)]
pub struct ResultsArgs {
    /// The Markdown file to write.
    #[arg(long, default_value = "docs/results.md")]
    pub out: PathBuf,
    /// The folder for the figures (SVG), relative to the Markdown file's folder.
    #[arg(long, default_value = "figures")]
    pub figures: String,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Scale every game count by this factor (e.g. 0.1 for a quick look).
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Study seed.
    #[arg(long, default_value_t = 2026, value_parser = crate::options::parse_seed, allow_hyphen_values = true)]
    pub seed: u64,
}

struct Ctx {
    threads: usize,
    scale: f64,
    seed: u64,
    dir: PathBuf,
    rel: String,
    log_t0: Instant,
}

impl Ctx {
    fn games(&self, n: u32) -> u32 {
        // Keep an even count so every draw is also played swapped.
        ((f64::from(n) * self.scale / 2.0).round().max(1.0) as u32) * 2
    }

    fn run(
        &self,
        label: &str,
        cfg: &StudyConfig,
    ) -> CliResult<(Summary, Vec<study::GameResult>, f64)> {
        let (results, wall) = run_games(cfg, 0, cfg.games, self.threads)?;
        let s = summarize(&results);
        eprintln!(
            "[{:7.1} s] {label}: {} games in {wall:.1} s: P_w1 {:.3} P_w2 {:.3} P_d {:.3}",
            self.log_t0.elapsed().as_secs_f64(),
            s.games,
            s.p_w1,
            s.p_w2,
            s.p_d
        );
        Ok((s, results, wall))
    }

    fn figure(&self, name: &str) -> (PathBuf, String) {
        (
            self.dir.join(&self.rel).join(name),
            format!("{}/{name}", self.rel),
        )
    }
}

fn pct(p: f64, ci: [f64; 2]) -> String {
    format!(
        "{:.1} [{:.1}, {:.1}]",
        100.0 * p,
        100.0 * ci[0],
        100.0 * ci[1]
    )
}

fn row(label: &str, s: &Summary) -> String {
    format!(
        "| {label} | {} | {} | {} | {} | {} |\n",
        s.games,
        pct(s.p_w1, s.ci.p_w1),
        pct(s.p_w2, s.ci.p_w2),
        pct(s.p_d, s.ci.p_d),
        s.mean_win_time
            .map(|t| format!("{t:.1}"))
            .unwrap_or_else(|| "-".into())
    )
}

/// A proportion with its 95% interval.
type Point = (f64, [f64; 2]);

const TABLE_HEAD: &str = "| setting | games | P_w1 % [95% CI] | P_w2 % [95% CI] | P_d % [95% CI] | mean time to win (s) |\n|---|---|---|---|---|---|\n";

fn plot_err(e: String) -> Error {
    Error::Inconsistent {
        field: "plot".into(),
        rule: e,
    }
}

fn custom(
    tactics: [Tactic; 2],
    aircraft: [AircraftParams; 2],
    games: u32,
    seed: u64,
) -> StudyConfig {
    StudyConfig {
        aircraft,
        rules: Rules::PAPER,
        tactics,
        initial: InitialConditions::DEFAULT,
        k_game: K_GAME_PAPER,
        games,
        seed,
    }
}

/// `dogfight results`.
pub fn run(a: ResultsArgs, out: &mut dyn std::io::Write) -> CliResult {
    let text = write_results(a)?;
    writeln!(out, "{text}").map_err(CliError::stdout)
}

fn write_results(a: ResultsArgs) -> CliResult<String> {
    if !(a.scale.is_finite() && a.scale > 0.0 && a.scale <= 100.0) {
        return Err(Error::range("scale", a.scale, "must be a finite number in (0, 100]").into());
    }
    // An hour of work must not end on a missing folder: check it first, create nothing.
    if let Some(dir) = a.out.parent()
        && !dir.as_os_str().is_empty()
        && !dir.is_dir()
    {
        return Err(Error::Inconsistent {
            field: "out".into(),
            rule: format!("its folder {} does not exist", dir.display()),
        }
        .into());
    }
    let threads = a
        .threads
        .unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        })
        .max(1);
    let dir = a.out.parent().map(PathBuf::from).unwrap_or_default();
    let ctx = Ctx {
        threads,
        scale: a.scale,
        seed: a.seed,
        rel: a.figures.clone(),
        log_t0: Instant::now(),
        dir,
    };
    std::fs::create_dir_all(ctx.dir.join(&ctx.rel)).map_err(|e| Error::Inconsistent {
        field: "figures".into(),
        rule: e.to_string(),
    })?;
    let mut md = String::new();
    let t0 = Instant::now();
    md.push_str(&format!(
        "# Results\n\nGenerated by `bash scripts/results.sh` (that is, `dogfight results --seed {} --scale {}` on {} thread(s)); every number below comes from that run and a rerun reproduces it exactly. Proportions are percentages of games with Wilson 95% intervals. Each draw of initial conditions (docs/model.md, \"The game runner\") is played twice, the second time with the aircraft's starting states swapped, so `games` counts games as the paper's `M_s` does. `P_w1` is aircraft 1's (blue's) share of wins.\n\n",
        a.seed, a.scale, threads
    ));

    // 1. The paper's cases.
    md.push_str("## 1. The paper's Cases I-IV\n\nTable 3 of the paper: I MG vs MG; II SMCTS-M vs MG; III SMCTS-M vs MG with aircraft 2 rolling at 22.5 deg/s; IV the same with aircraft 1 rolling at 22.5 deg/s. SMCTS-M is the paper's preset (M_tree = 9, UCB1 c = 0.2, matrix playouts, K_sim = 10, gamma = 0.8, w = 0.5, max child).\n\n");
    let mut speed = None;
    let mut case_summaries = Vec::new();
    for check in [TerminalCheck::Substep, TerminalCheck::Decision] {
        for ms in [100u32, 1000] {
            let games = ctx.games(ms);
            let mode = match check {
                TerminalCheck::Substep => "wins checked after every substep (default)",
                TerminalCheck::Decision => {
                    "wins checked between maneuvers only (the paper's game states)"
                }
            };
            writeln!(md, "### M_s = {games}, {mode}\n").ok();
            md.push_str(TABLE_HEAD);
            let mut groups = Vec::new();
            let mut wall_total = 0.0;
            for case in Case::ALL {
                let cfg = case.config(games, ctx.seed, check);
                let (s, _, wall) =
                    ctx.run(&format!("Case {} M_s={games} {check:?}", case.name()), &cfg)?;
                wall_total += wall;
                md.push_str(&row(&format!("Case {}", case.name()), &s));
                groups.push(bars(&format!("Case {}", case.name()), &s));
                case_summaries.push((check, games, case, s));
            }
            let name = format!(
                "cases_{}_{}.svg",
                games,
                if check == TerminalCheck::Substep {
                    "substep"
                } else {
                    "decision"
                }
            );
            let (path, rel) = ctx.figure(&name);
            plot::outcome_bars(
                &path,
                &format!("Cases I-IV, M_s = {games}, {mode}"),
                &groups,
            )
            .map_err(plot_err)?;
            writeln!(md, "\n![Cases I-IV, M_s = {games}]({rel})\n\nAll four cases took {wall_total:.1} s on {threads} thread(s).\n").ok();
            if ms == 100 && check == TerminalCheck::Substep {
                speed = Some(wall_total);
            }
        }
    }
    md.push_str("### Side by side with the paper\n\n| case | the paper reports | here (M_s = 1000, substep checks) | here (M_s = 1000, decision checks) |\n|---|---|---|---|\n");
    for case in Case::ALL {
        let find = |check: TerminalCheck| {
            case_summaries
                .iter()
                .filter(|(c, g, k, _)| *c == check && *k == case && *g == ctx.games(1000))
                .map(|(_, _, _, s)| {
                    format!(
                        "P_w1 {:.0}%, P_w2 {:.0}%, P_d {:.0}%",
                        100.0 * s.p_w1,
                        100.0 * s.p_w2,
                        100.0 * s.p_d
                    )
                })
                .next()
                .unwrap_or_default()
        };
        writeln!(
            md,
            "| {} | {} | {} | {} |",
            case.name(),
            case.paper_finding(),
            find(TerminalCheck::Substep),
            find(TerminalCheck::Decision)
        )
        .ok();
    }
    md.push_str("\n<!-- discussion: cases -->\n\n");

    // Figure 4: a pair of games of Case II.
    let cfg = Case::II.config(ctx.games(200), ctx.seed, TerminalCheck::Substep);
    let (_, results, _) = ctx.run("Case II for the Figure 4 pair", &cfg)?;
    let pair = results
        .chunks(2)
        .find(|p| {
            p.len() == 2
                && p[0].outcome == Outcome::Win(Player::One)
                && p[1].outcome == Outcome::Draw
        })
        .or_else(|| {
            results
                .chunks(2)
                .find(|p| p.len() == 2 && p[0].outcome != p[1].outcome)
        });
    if let Some(p) = pair {
        md.push_str("### One pair of games (the paper's Figure 4)\n\nA draw of Case II played both ways round: first aircraft 1 starts in the advantageous position, then (swapped) aircraft 2 does.\n\n");
        for r in p {
            let name = format!("case_ii_game_{}.svg", r.index);
            let (path, rel) = ctx.figure(&name);
            trajectory(&cfg, r.index, &path)?;
            writeln!(md, "![Case II game {}]({rel})\n", r.index).ok();
        }
    }

    // 2. Budget sweep.
    md.push_str("## 2. Budget sweep: SMCTS-M vs MG as the tree grows\n\nThe paper's SMCTS-M searches only M_tree = 9 nodes: the root's nine joint actions, one matrix playout each. Here the node budget grows to 10,000 (each node one iteration), everything else as in Case II.\n\n");
    md.push_str(TABLE_HEAD);
    let budgets = [9u32, 30, 100, 300, 1000, 3000, 10000];
    let mut sweep_x = Vec::new();
    let mut sweep = [Vec::new(), Vec::new(), Vec::new()];
    for nodes in budgets {
        let t: Tactic = format!("smcts-m:nodes={nodes}").parse()?;
        let games = ctx.games(if nodes >= 3000 { 60 } else { 100 });
        let cfg = custom([t, Tactic::Mg], [AircraftParams::PAPER; 2], games, ctx.seed);
        let (s, _, _) = ctx.run(&format!("budget {nodes}"), &cfg)?;
        md.push_str(&row(&format!("M_tree = {nodes}"), &s));
        sweep_x.push(f64::from(nodes));
        sweep[0].push((s.p_w1, s.ci.p_w1));
        sweep[1].push((s.p_w2, s.ci.p_w2));
        sweep[2].push((s.p_d, s.ci.p_d));
    }
    let series = |label: &str, v: &[(f64, [f64; 2])]| plot::Series {
        label: label.into(),
        y: v.iter().map(|x| x.0).collect(),
        lo: v.iter().map(|x| x.1[0]).collect(),
        hi: v.iter().map(|x| x.1[1]).collect(),
    };
    let (path, rel) = ctx.figure("budget_sweep.svg");
    plot::sweep(
        &path,
        "SMCTS-M (aircraft 1) vs MG as the tree budget grows",
        "M_tree (nodes below the root)",
        "share of games",
        &sweep_x,
        &[
            series("P_w1 (SMCTS-M wins)", &sweep[0]),
            series("P_w2 (MG wins)", &sweep[1]),
            series("P_d", &sweep[2]),
        ],
        true,
    )
    .map_err(plot_err)?;
    writeln!(
        md,
        "\n![budget sweep]({rel})\n\n<!-- discussion: budget -->\n"
    )
    .ok();

    // 3. Policy comparison.
    md.push_str("## 3. Selection policies\n\nWith the paper's M_tree = 9 every joint action is expanded once and no selection ever happens, so the policies only differ with a larger budget: here 1,000 iterations per decision, SMCTS-M vs MG, robust final move for the UCB family and Thompson, mixed for EXP3 and regret matching (their guarantees are for the mixed strategy).\n\n");
    md.push_str(TABLE_HEAD);
    let mut groups = Vec::new();
    for (name, spec) in [
        (
            "UCB1 (c = 0.2)",
            "smcts-m:policy=ucb1,iterations=1000,final=robust",
        ),
        (
            "Thompson",
            "smcts-m:policy=thompson,iterations=1000,final=robust",
        ),
        (
            "UCB1-Tuned",
            "smcts-m:policy=ucb1-tuned,iterations=1000,final=robust",
        ),
        ("EXP3", "smcts-m:policy=exp3,iterations=1000,final=mixed"),
        ("RM", "smcts-m:policy=rm,iterations=1000,final=mixed"),
    ] {
        let t: Tactic = spec.parse()?;
        let cfg = custom(
            [t, Tactic::Mg],
            [AircraftParams::PAPER; 2],
            ctx.games(100),
            ctx.seed,
        );
        let (s, _, _) = ctx.run(name, &cfg)?;
        md.push_str(&row(name, &s));
        groups.push(bars(name, &s));
    }
    let (path, rel) = ctx.figure("policies.svg");
    plot::outcome_bars(
        &path,
        "Selection policies: SMCTS-M (1,000 iterations) vs MG",
        &groups,
    )
    .map_err(plot_err)?;
    writeln!(
        md,
        "\n![policies]({rel})\n\n<!-- discussion: policies -->\n"
    )
    .ok();

    // 4. Round robin.
    md.push_str("## 4. Round robin\n\nEvery tactic as aircraft 1 against every tactic as aircraft 2 (identical aircraft). A cell is the row's result as aircraft 1. The paper presets throughout (SMCTS variants with M_tree = 9).\n\n");
    let names = ["mg", "mg2", "mg3", "smcts", "smcts-g", "smcts-m"];
    let mut cells = Vec::new();
    md.push_str("| aircraft 1 \\ aircraft 2 |");
    for n in names {
        write!(md, " {n} |").ok();
    }
    md.push_str("\n|---|");
    md.push_str(&"---|".repeat(names.len()));
    md.push('\n');
    for a in names {
        let mut line = Vec::new();
        write!(md, "| **{a}** |").ok();
        for b in names {
            let cfg = custom(
                [a.parse()?, b.parse()?],
                [AircraftParams::PAPER; 2],
                ctx.games(100),
                ctx.seed,
            );
            let (s, _, _) = ctx.run(&format!("{a} vs {b}"), &cfg)?;
            write!(
                md,
                " {:.0} / {:.0} / {:.0} |",
                100.0 * s.p_w1,
                100.0 * s.p_w2,
                100.0 * s.p_d
            )
            .ok();
            line.push((s.p_w1, s.p_w2, s.p_d));
        }
        md.push('\n');
        cells.push(line);
    }
    let labels: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let (path, rel) = ctx.figure("round_robin.svg");
    plot::cross_table(
        &path,
        "Round robin: row as aircraft 1 vs column as aircraft 2",
        &labels,
        &cells,
    )
    .map_err(plot_err)?;
    writeln!(md, "\nCells: P_w1 / P_w2 / P_d in %, {} games each.\n\n![round robin]({rel})\n\n<!-- discussion: round robin -->\n", ctx.games(100)).ok();

    // 5. Maneuverability.
    md.push_str("## 5. Maneuverability: aircraft 2's roll rate\n\nAircraft 1 keeps the paper's 45 deg/s; aircraft 2's roll rate varies. Two pairings: MG vs MG and SMCTS-M vs MG.\n\n");
    md.push_str(TABLE_HEAD);
    let rates = [11.25f64, 22.5, 33.75, 45.0, 67.5, 90.0];
    let mut lines: Vec<(String, Vec<Point>)> = Vec::new();
    for (label, t1) in [
        ("MG vs MG", Tactic::Mg),
        ("SMCTS-M vs MG", Tactic::smcts(PlayoutPolicy::Matrix)),
    ] {
        let mut pts = Vec::new();
        for r in rates {
            let a2 = AircraftParams {
                roll_rate: r.to_radians(),
                ..AircraftParams::PAPER
            };
            let cfg = custom(
                [t1, Tactic::Mg],
                [AircraftParams::PAPER, a2],
                ctx.games(200),
                ctx.seed,
            );
            let (s, _, _) = ctx.run(&format!("{label} roll {r}"), &cfg)?;
            md.push_str(&row(&format!("{label}, aircraft 2 at {r} deg/s"), &s));
            pts.push((s.p_w1, s.ci.p_w1));
        }
        lines.push((format!("P_w1, {label}"), pts));
    }
    let (path, rel) = ctx.figure("roll_rate.svg");
    plot::sweep(
        &path,
        "Aircraft 1's win share as aircraft 2's roll rate varies",
        "aircraft 2 roll rate (deg/s)",
        "P_w1",
        &rates,
        &lines.iter().map(|(l, v)| series(l, v)).collect::<Vec<_>>(),
        false,
    )
    .map_err(plot_err)?;
    writeln!(
        md,
        "\n![roll rate]({rel})\n\n<!-- discussion: roll rate -->\n"
    )
    .ok();

    // 6. Speed.
    if let Some(w) = speed {
        let cfgs: Vec<StudyConfig> = Case::ALL
            .iter()
            .map(|c| c.config(ctx.games(100), ctx.seed, TerminalCheck::Substep))
            .collect();
        let t1 = Instant::now();
        for c in &cfgs {
            run_games(c, 0, c.games, 1)?;
        }
        let one = t1.elapsed().as_secs_f64();
        writeln!(md, "## Speed\n\nThe four cases at M_s = {}: {w:.2} s wall on {threads} thread(s), {one:.2} s on 1 thread (speed-up {:.2}x).\n", ctx.games(100), one / w).ok();
    }
    writeln!(md, "Whole run: {:.0} s.", t0.elapsed().as_secs_f64()).ok();
    let md = insert_discussion(md, &ctx.dir.join("results-discussion.md"));
    std::fs::write(&a.out, &md).map_err(|e| Error::Inconsistent {
        field: a.out.display().to_string(),
        rule: e.to_string(),
    })?;
    Ok(format!(
        "wrote {} ({:.0} s)",
        a.out.display(),
        t0.elapsed().as_secs_f64()
    ))
}

fn trajectory(cfg: &StudyConfig, index: u32, path: &std::path::Path) -> CliResult {
    let title = format!(
        "Case II, game {index}{}",
        if index % 2 == 1 {
            " (swapped start)"
        } else {
            ""
        }
    );
    crate::plot_game::draw_game(cfg, index, path, &title, 10.0).map(|_| ())
}

/// Puts the hand-written discussion (`results-discussion.md` beside the output, one
/// `## key` section per `<!-- discussion: key -->` marker) into the generated text, so a
/// rerun regenerates the numbers without losing the prose.
pub(crate) fn insert_discussion(mut md: String, path: &std::path::Path) -> String {
    let Ok(text) = std::fs::read_to_string(path) else {
        return md;
    };
    let mut key: Option<String> = None;
    let mut body = String::new();
    let mut sections: Vec<(String, String)> = Vec::new();
    for line in text.lines() {
        if let Some(k) = line.strip_prefix("## ") {
            if let Some(prev) = key.take() {
                sections.push((prev, body.trim().to_string()));
            }
            key = Some(k.trim().to_string());
            body.clear();
        } else if key.is_some() {
            body.push_str(line);
            body.push('\n');
        }
    }
    if let Some(prev) = key {
        sections.push((prev, body.trim().to_string()));
    }
    for (k, b) in sections {
        md = md.replace(&format!("<!-- discussion: {k} -->"), &b);
    }
    md
}
