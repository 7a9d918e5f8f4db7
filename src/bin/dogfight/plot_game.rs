//! `dogfight plot-game`: one game of a study drawn like the paper's Figure 4.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Args;

use smcts_dogfight::runner::Outcome;
use smcts_dogfight::study::{self, StudyConfig};

use crate::error::{CliError, CliResult};
use crate::options::clock;
use crate::study::{StudySpec, label_of};
use smcts_dogfight::plot;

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
    #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
    pub stamp_every: f64,
}

/// Replays game `index` of the study (its frames bounded in number however long the
/// game) and draws it like the paper's Figure 4; returns the outcome in words.
pub fn draw_game(
    cfg: &StudyConfig,
    index: u32,
    path: &Path,
    title: &str,
    stamp_every: f64,
) -> CliResult<String> {
    plot::check_target(path).map_err(CliError::Plot)?;
    let rec = study::replay_frames(cfg, index, &clock)?;
    let dt = cfg.aircraft[0].dt;
    let track = |i: usize| -> Vec<plot::TrackPoint> {
        rec.frames
            .iter()
            .map(|(tick, s)| plot::TrackPoint {
                t: f64::from(*tick) * dt,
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
    .map_err(CliError::Plot)?;
    Ok(outcome)
}

/// `dogfight plot-game`.
pub fn run(a: PlotGameArgs, out: &mut dyn Write) -> CliResult {
    let cfg = a.spec.config()?;
    crate::options::check_memory(&crate::options::search_trees(&cfg.tactics), 1)?;
    let title = format!(
        "{} game {}{}: {} (blue) vs {} (red)",
        label_of(&a.spec),
        a.game,
        if a.game % 2 == 1 { " (swapped)" } else { "" },
        cfg.tactics[0].name(),
        cfg.tactics[1].name()
    );
    let outcome = draw_game(&cfg, a.game, &a.out, &title, a.stamp_every)?;
    writeln!(out, "{outcome}; plot written to {}", a.out.display()).map_err(CliError::stdout)
}
