//! Plots for the native `dogfight` CLI: outcome bars (the paper's Figures 2-3), engagement
//! trajectories (Figure 4), parameter sweeps and round-robin cross-tables, written as SVG or
//! PNG depending on the output file's extension.
//!
//! Every function checks its whole input before it creates a file, so a bad call leaves
//! nothing behind and returns a one-line message; no input (NaN, empty slices, a track of
//! one point) makes these functions panic.
//!
//! Colours follow the paper's Figure 4: aircraft 1 is blue, aircraft 2 red, draws grey, on a
//! white background, with dark text so that the plots survive black-and-white printing.
//!
//! Fonts: an SVG names the family (`sans-serif`) and lets the viewer render the text, so SVG
//! output needs no font file. A PNG is rasterised here and needs a TrueType font, read at run
//! time from `DOGFIGHT_FONT` or from DejaVu Sans in the usual system locations. plotters
//! measures text through the same font registry, so the layout here never lets plotters
//! measure (no `caption`, no series-label box): it measures with the font when one is
//! registered and falls back to an estimate, which is what keeps SVG working without fonts.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;
use plotters::style::register_font;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One group of bars: a case or a setting, with the three outcome probabilities and their 95%
/// intervals.
#[derive(Debug, Clone, PartialEq)]
pub struct OutcomeBars {
    /// Group label on the x axis, e.g. `"Case II"`.
    pub label: String,
    /// Probability that aircraft 1 wins.
    pub p_w1: f64,
    /// Probability that aircraft 2 wins.
    pub p_w2: f64,
    /// Probability of a draw.
    pub p_d: f64,
    /// 95% interval `[lo, hi]` of `p_w1`.
    pub ci_w1: [f64; 2],
    /// 95% interval `[lo, hi]` of `p_w2`.
    pub ci_w2: [f64; 2],
    /// 95% interval `[lo, hi]` of `p_d`.
    pub ci_d: [f64; 2],
    /// Number of games behind the estimates, shown as `n = games` under the label.
    pub games: u64,
}

/// One point of a track, in the crate's frame: `x` north and `y` east in metres, `heading` in
/// radians clockwise from north, `t` in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Time (s); must not decrease along a track.
    pub t: f64,
    /// North coordinate (m).
    pub x: f64,
    /// East coordinate (m).
    pub y: f64,
    /// Heading (rad), clockwise from north.
    pub heading: f64,
}

/// What the trajectory plot needs to draw the win cones: the sector from `d_min` to `d_max`
/// metres within `+-bearing_max` radians of an aircraft's heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinCone {
    /// Inner radius (m), at least 0.
    pub d_min: f64,
    /// Outer radius (m), at least `d_min`.
    pub d_max: f64,
    /// Half-angle of the sector (rad), in `[0, pi]`.
    pub bearing_max: f64,
}

/// One line of a sweep plot with its 95% band; `y`, `lo` and `hi` run parallel to the sweep's
/// `x`.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label, e.g. `"P_w1"`.
    pub label: String,
    /// Estimates, one per x value.
    pub y: Vec<f64>,
    /// Lower ends of the 95% band, one per x value.
    pub lo: Vec<f64>,
    /// Upper ends of the 95% band, one per x value.
    pub hi: Vec<f64>,
}

/// The paper's Figures 2-3: for each group, three bars (P_w1 blue, P_w2 red, P_d grey) with
/// 95% interval whiskers and the value above each bar, y from 0 to 1, a legend, the title, and
/// the group labels with `n = games` under them.
///
/// Probabilities and interval ends must lie in `[0, 1]`; `groups` must not be empty. The
/// figure is 900 px wide or wider when many or long labels need the room.
pub fn outcome_bars(path: &Path, title: &str, groups: &[OutcomeBars]) -> Result<(), String> {
    let format = format_of(path)?;
    validate_bars(groups)?;
    prepare_text(format)?;
    render(path, format, &BarsFigure::new(title, groups))
}

/// The paper's Figure 4: both aircraft's tracks (blue = 1, red = 2), a circle at each start, a
/// triangle at each final position pointing along the final heading, time stamps (`"12s"`)
/// every `stamp_every` seconds along each track, and each aircraft's win cone, translucent at
/// its final position and fainter at its start.
///
/// East (`y`) runs to the right and north (`x`) upwards, on equal scales. `subtitle` is shown
/// under the title (e.g. the outcome). `stamp_every <= 0` draws no time stamps. Both tracks
/// must have at least one point.
pub fn trajectory(
    path: &Path,
    title: &str,
    subtitle: &str,
    track1: &[TrackPoint],
    track2: &[TrackPoint],
    cone: &WinCone,
    stamp_every: f64,
) -> Result<(), String> {
    let format = format_of(path)?;
    validate_trajectory(track1, track2, cone, stamp_every)?;
    prepare_text(format)?;
    let figure = TrajectoryFigure::new(title, subtitle, [track1, track2], cone, stamp_every);
    render(path, format, &figure)
}

/// A sweep (e.g. P_w1, P_w2, P_d as the tree budget grows, or P_w1 against aircraft 2's roll
/// rate): one line with markers per series over `x`, a translucent 95% band between `lo` and
/// `hi`, axis labels and a legend. y runs from 0 to 1 (wider only if the data leave it).
///
/// Series take colours in order: blue, red, grey (so P_w1, P_w2, P_d get the aircraft's
/// colours), then green, orange, purple, brown, teal. `log_x` needs every x > 0. Points are
/// joined in increasing x whatever their order in `x`.
pub fn sweep(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    series: &[Series],
    log_x: bool,
) -> Result<(), String> {
    let format = format_of(path)?;
    validate_sweep(x, series, log_x)?;
    prepare_text(format)?;
    let figure = SweepFigure::new(title, x_label, y_label, x, series, log_x);
    render(path, format, &figure)
}

/// A round-robin cross-table: `cells[i][j]` is `(P_w1, P_w2, P_d)` of row tactic `i` flying
/// aircraft 1 against column tactic `j` flying aircraft 2.
///
/// Draws a heat map of the score `P_w1 - P_w2` (blue where the row wins, white when even, red
/// where the column wins) with the score and the win/loss/draw percentages in each cell,
/// tactic names on both axes and a colour scale. The figure grows with the number of tactics.
pub fn cross_table(
    path: &Path,
    title: &str,
    labels: &[String],
    cells: &[Vec<(f64, f64, f64)>],
) -> Result<(), String> {
    let format = format_of(path)?;
    validate_cross(labels, cells)?;
    prepare_text(format)?;
    render(path, format, &CrossFigure::new(title, labels, cells))
}

// ---------------------------------------------------------------------------------------
// Palette and sizes

const AC1: RGBColor = RGBColor(31, 90, 180);
const AC2: RGBColor = RGBColor(200, 35, 35);
const DRAW: RGBColor = RGBColor(150, 150, 150);
const INK: RGBColor = RGBColor(25, 25, 25);
const MUTED: RGBColor = RGBColor(85, 85, 85);
const GRID: RGBColor = RGBColor(224, 224, 224);
const SERIES_COLOURS: [RGBColor; 8] = [
    AC1,
    AC2,
    RGBColor(120, 120, 120),
    RGBColor(0, 135, 70),
    RGBColor(230, 120, 0),
    RGBColor(120, 60, 165),
    RGBColor(140, 85, 40),
    RGBColor(0, 140, 150),
];
const SERIES_MARKERS: [Marker; 4] = [
    Marker::Circle,
    Marker::Triangle,
    Marker::Square,
    Marker::Diamond,
];

const FAMILY: &str = "sans-serif";
const TITLE_PX: f64 = 26.0;
const SUBTITLE_PX: f64 = 18.0;
const LEGEND_PX: f64 = 17.0;
const TICK_PX: f64 = 16.0;
const DESC_PX: f64 = 18.0;

/// Keeps allocations bounded (a PNG is 3 bytes per pixel) whatever the number of labels.
const MAX_SIDE: u32 = 8000;
/// Slack for probabilities computed in floating point (e.g. 1 - p - q).
const TOL: f64 = 1e-9;
/// Coordinates beyond this make spans overflow; no engagement is that large.
const MAX_COORD: f64 = 1e12;
const MAX_STAMPS: f64 = 2000.0;
const MAX_ITEMS: usize = 200;

// ---------------------------------------------------------------------------------------
// Output format, fonts, rendering

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

fn format_of(path: &Path) -> Result<Format, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => Ok(Format::Svg),
        Some("png") => Ok(Format::Png),
        _ => Err(format!(
            "cannot plot to {}: the file name must end in .svg or .png",
            show_path(path)
        )),
    }
}

/// Checks before a long run that a plot can go to `path`: a known extension and an
/// existing folder.
pub fn check_target(path: &Path) -> Result<(), String> {
    format_of(path)?;
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => Err(format!(
            "cannot plot to {}: the folder {} does not exist",
            show_path(path),
            show_path(dir)
        )),
        _ => Ok(()),
    }
}

const FONT_PATHS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];
const NO_FONT: &str = "PNG output needs a TrueType font: install fonts-dejavu-core (apt) or set DOGFIGHT_FONT, or write .svg";

/// plotters keeps registered fonts for the life of the process, so the lookup runs once.
static FONT: OnceLock<Result<(), String>> = OnceLock::new();

fn ensure_font() -> Result<(), String> {
    FONT.get_or_init(load_font).clone()
}

fn prepare_text(format: Format) -> Result<(), String> {
    match format {
        Format::Png => ensure_font(),
        // A font only sharpens the text-width estimates of an SVG's layout.
        Format::Svg => {
            let _ = ensure_font();
            Ok(())
        }
    }
}

fn load_font() -> Result<(), String> {
    // An explicit DOGFIGHT_FONT wins and is not second-guessed: falling back to another font
    // would hide a typo in the variable.
    let (path, bytes) = match std::env::var_os("DOGFIGHT_FONT").filter(|v| !v.is_empty()) {
        Some(p) => {
            let p = PathBuf::from(p);
            let bytes = std::fs::read(&p).map_err(|e| {
                format!(
                    "PNG output needs a TrueType font: DOGFIGHT_FONT={} cannot be read ({}); \
                     point it at a .ttf file, unset it, or write .svg",
                    show_path(&p),
                    one_line(&e.to_string())
                )
            })?;
            (p, bytes)
        }
        None => FONT_PATHS
            .iter()
            .find_map(|p| std::fs::read(p).ok().map(|b| (PathBuf::from(p), b)))
            .ok_or_else(|| NO_FONT.to_string())?,
    };
    register_font(FAMILY, FontStyle::Normal, leak(bytes)).map_err(|_| {
        format!(
            "PNG output needs a TrueType font: {} is not a TrueType or OpenType font; \
             set DOGFIGHT_FONT to one, or write .svg",
            show_path(&path)
        )
    })?;
    if let Some(bold) = bold_sibling(&path)
        && let Ok(bytes) = std::fs::read(bold)
    {
        // Without a bold face plotters falls back to the normal one; only titles lose weight.
        let _ = register_font(FAMILY, FontStyle::Bold, leak(bytes));
    }
    Ok(())
}

/// plotters wants `&'static` font bytes; they are read once per process (see [`FONT`]).
fn leak(bytes: Vec<u8>) -> &'static [u8] {
    Box::leak(bytes.into_boxed_slice())
}

fn bold_sibling(path: &Path) -> Option<PathBuf> {
    let stem = path.file_stem()?.to_str()?;
    let ext = path.extension()?.to_str()?;
    Some(path.with_file_name(format!("{stem}-Bold.{ext}")))
}

/// A figure that can be drawn on any plotters backend, so one drawing routine serves SVG
/// and PNG.
trait Figure {
    fn size(&self) -> (u32, u32);
    /// `format` matters only where plotters' two backends draw differently (thick lines).
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), String>;
}

fn render<F: Figure>(path: &Path, format: Format, figure: &F) -> Result<(), String> {
    let (w, h) = figure.size();
    let (w, h) = (w.clamp(200, MAX_SIDE), h.clamp(200, MAX_SIDE));
    match format {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root, format)?;
                root.present().map_err(draw_err)?;
            }
            std::fs::write(path, svg).map_err(|e| write_err(path, e))
        }
        Format::Png => {
            // Drawing into memory first means a failed drawing never leaves a half-made file
            // (the file backend saves itself when dropped).
            let mut pixels = vec![0u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root, format)?;
                root.present().map_err(draw_err)?;
            }
            // The encoder's own errors carry Rust's debug text: find out first, with the
            // operating system's words, whether the file can be written at all.
            std::fs::File::create(path).map_err(|e| write_err(path, e))?;
            let mut file = BitMapBackend::new(path, (w, h));
            file.blit_bitmap((0, 0), (w, h), &pixels)
                .map_err(draw_err)?;
            file.present()
                .map_err(|_| write_err(path, "the PNG encoder could not write it"))
        }
    }
}

fn draw_err<E: std::fmt::Display>(e: E) -> String {
    // plotters' errors print their inner error's debug form; keep only the first part.
    let text = e.to_string();
    let cut = text.find(['(', '{']).unwrap_or(text.len());
    one_line(&format!("drawing the plot failed: {}", text[..cut].trim()))
}

fn write_err<E: std::fmt::Display>(path: &Path, e: E) -> String {
    one_line(&format!("cannot write {}: {e}", show_path(path)))
}

fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

fn show_path(path: &Path) -> String {
    one_line(&path.display().to_string())
}

fn quoted(label: &str) -> String {
    format!("\"{}\"", one_line(label))
}

// ---------------------------------------------------------------------------------------
// Validation

fn finite(what: impl FnOnce() -> String, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{} is {v}, not a finite number", what()))
    }
}

fn probability(what: impl Fn() -> String, v: f64) -> Result<f64, String> {
    let v = finite(&what, v)?;
    if !(-TOL..=1.0 + TOL).contains(&v) {
        return Err(format!("{} is {v}, outside [0, 1]", what()));
    }
    Ok(v.clamp(0.0, 1.0))
}

fn too_many(what: &str, n: usize) -> Result<(), String> {
    if n > MAX_ITEMS {
        Err(format!(
            "{what}: {n} is too many to draw readably (at most {MAX_ITEMS})"
        ))
    } else {
        Ok(())
    }
}

fn validate_bars(groups: &[OutcomeBars]) -> Result<(), String> {
    if groups.is_empty() {
        return Err("outcome_bars: no groups to plot".into());
    }
    too_many("outcome_bars: groups", groups.len())?;
    for g in groups {
        let values = [
            ("P_w1", g.p_w1, g.ci_w1),
            ("P_w2", g.p_w2, g.ci_w2),
            ("P_d", g.p_d, g.ci_d),
        ];
        for (name, p, ci) in values {
            let what =
                |part: &str| format!("outcome_bars: {part}{name} of group {}", quoted(&g.label));
            probability(|| what(""), p)?;
            probability(|| what("the interval's low end of "), ci[0])?;
            probability(|| what("the interval's high end of "), ci[1])?;
        }
    }
    Ok(())
}

fn validate_track(which: u8, track: &[TrackPoint]) -> Result<(), String> {
    if track.is_empty() {
        return Err(format!(
            "trajectory: the track of aircraft {which} is empty"
        ));
    }
    let mut last_t = f64::NEG_INFINITY;
    for (i, p) in track.iter().enumerate() {
        for (name, v) in [("t", p.t), ("x", p.x), ("y", p.y), ("heading", p.heading)] {
            let v = finite(
                || format!("trajectory: {name} of point {i} of aircraft {which}"),
                v,
            )?;
            if name != "heading" && v.abs() > MAX_COORD {
                return Err(format!(
                    "trajectory: {name} of point {i} of aircraft {which} is {v}, beyond +-{MAX_COORD:e}"
                ));
            }
        }
        if p.t < last_t {
            return Err(format!(
                "trajectory: time goes back at point {i} of aircraft {which} ({} s after {last_t} s)",
                p.t
            ));
        }
        last_t = p.t;
    }
    Ok(())
}

fn validate_trajectory(
    track1: &[TrackPoint],
    track2: &[TrackPoint],
    cone: &WinCone,
    stamp_every: f64,
) -> Result<(), String> {
    validate_track(1, track1)?;
    validate_track(2, track2)?;
    let d_min = finite(|| "trajectory: cone d_min".into(), cone.d_min)?;
    let d_max = finite(|| "trajectory: cone d_max".into(), cone.d_max)?;
    let b = finite(|| "trajectory: cone bearing_max".into(), cone.bearing_max)?;
    if d_min < 0.0 || d_max < d_min || d_max > MAX_COORD {
        return Err(format!(
            "trajectory: cone radii must satisfy 0 <= d_min <= d_max, got d_min = {d_min}, d_max = {d_max}"
        ));
    }
    if !(0.0..=std::f64::consts::PI).contains(&b) {
        return Err(format!(
            "trajectory: cone bearing_max is {b}; expected radians in [0, pi]"
        ));
    }
    let stamp_every = finite(|| "trajectory: stamp_every".into(), stamp_every)?;
    if stamp_every > 0.0 {
        for (which, track) in [(1, track1), (2, track2)] {
            let span = track[track.len() - 1].t - track[0].t;
            let stamps = span / stamp_every;
            if !stamps.is_finite() || stamps > MAX_STAMPS {
                return Err(format!(
                    "trajectory: stamp_every = {stamp_every} s gives {stamps:.0} time stamps on aircraft {which}'s track \
                     (at most {MAX_STAMPS}); use a longer interval or 0 for none"
                ));
            }
        }
    }
    Ok(())
}

fn validate_sweep(x: &[f64], series: &[Series], log_x: bool) -> Result<(), String> {
    if x.is_empty() {
        return Err("sweep: no x values to plot".into());
    }
    if series.is_empty() {
        return Err("sweep: no series to plot".into());
    }
    too_many("sweep: series", series.len())?;
    for (i, &v) in x.iter().enumerate() {
        finite(|| format!("sweep: x[{i}]"), v)?;
        if v.abs() > MAX_COORD * MAX_COORD {
            return Err(format!("sweep: x[{i}] = {v} is too large to plot"));
        }
        if log_x && v <= 0.0 {
            return Err(format!(
                "sweep: x[{i}] = {v} cannot go on a log-scale axis (every x must be > 0)"
            ));
        }
    }
    for s in series {
        for (name, values) in [("y", &s.y), ("lo", &s.lo), ("hi", &s.hi)] {
            if values.len() != x.len() {
                return Err(format!(
                    "sweep: series {} has {} {name} values for {} x values",
                    quoted(&s.label),
                    values.len(),
                    x.len()
                ));
            }
            for (i, &v) in values.iter().enumerate() {
                finite(
                    || format!("sweep: {name}[{i}] of series {}", quoted(&s.label)),
                    v,
                )?;
                if v.abs() > MAX_COORD {
                    return Err(format!(
                        "sweep: {name}[{i}] = {v} of series {} is too large to plot",
                        quoted(&s.label)
                    ));
                }
            }
        }
    }
    Ok(())
}

fn validate_cross(labels: &[String], cells: &[Vec<(f64, f64, f64)>]) -> Result<(), String> {
    if labels.is_empty() {
        return Err("cross_table: no tactics to plot".into());
    }
    too_many("cross_table: tactics", labels.len())?;
    if cells.len() != labels.len() {
        return Err(format!(
            "cross_table: {} rows of cells for {} tactics",
            cells.len(),
            labels.len()
        ));
    }
    for (i, row) in cells.iter().enumerate() {
        if row.len() != labels.len() {
            return Err(format!(
                "cross_table: row {} ({}) has {} cells for {} tactics",
                i,
                quoted(&labels[i]),
                row.len(),
                labels.len()
            ));
        }
        for (j, &(w1, w2, d)) in row.iter().enumerate() {
            for (name, v) in [("P_w1", w1), ("P_w2", w2), ("P_d", d)] {
                probability(
                    || {
                        format!(
                            "cross_table: {name} of {} against {}",
                            quoted(&labels[i]),
                            quoted(&labels[j])
                        )
                    },
                    v,
                )?;
            }
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Text, numbers, ticks

fn font(size: f64, bold: bool) -> FontDesc<'static> {
    let style = if bold {
        FontStyle::Bold
    } else {
        FontStyle::Normal
    };
    (FAMILY, size, style).into_font()
}

fn style(size: f64, colour: RGBColor, bold: bool, h: HPos, v: VPos) -> TextStyle<'static> {
    font(size, bold).color(&colour).pos(Pos::new(h, v))
}

/// Pixel width of `s`; without a registered font (SVG on a machine without DejaVu) an
/// estimate that errs on the wide side, so that nothing overlaps.
fn text_width(s: &str, size: f64, bold: bool) -> i32 {
    match font(size, bold).box_size(s) {
        Ok((w, _)) => i32::try_from(w).unwrap_or(i32::MAX),
        Err(_) => (s.chars().count() as f64 * size * 0.58).ceil() as i32,
    }
}

/// The largest size up to `size` at which `s` fits in `max_w` pixels.
fn fit(s: &str, size: f64, bold: bool, max_w: i32) -> f64 {
    let w = text_width(s, size, bold);
    if w <= max_w || w <= 0 {
        size
    } else {
        (size * f64::from(max_w.max(1)) / f64::from(w)).max(9.0)
    }
}

fn put<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &str,
    at: (i32, i32),
    style: &TextStyle,
) -> Result<(), String> {
    if s.is_empty() {
        return Ok(());
    }
    area.draw_text(s, style, at).map_err(draw_err)
}

fn group_digits(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// A short label for an axis tick or a time stamp: no float noise, thousands grouped.
fn fmt_num(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let a = v.abs();
    if a < 1e-12 {
        return "0".into();
    }
    if !(1e-4..1e15).contains(&a) {
        return format!("{v:.2e}");
    }
    if a >= 1000.0 && (v - v.round()).abs() < 1e-6 * a {
        let sign = if v < 0.0 { "-" } else { "" };
        return format!("{sign}{}", group_digits(a.round() as u64));
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A tick label with as many decimals as the tick step has, so that 0.5 and 1.0 match.
fn fmt_tick(v: f64, step: f64) -> String {
    if !(step > 0.0 && step.is_finite()) || step >= 1.0 || v.abs() >= 1e6 {
        return fmt_num(v);
    }
    let decimals = (-step.log10().floor()).clamp(0.0, 10.0) as usize;
    let s = format!("{v:.decimals$}");
    // Ticks are multiples of the step, so a "-0.0" is a zero that floating point nudged.
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// The smallest 1, 2 or 5 times a power of ten that is at least `raw`.
fn nice_step(raw: f64) -> f64 {
    if !raw.is_finite() || raw <= 0.0 {
        return 1.0;
    }
    let e = 10f64.powf(raw.log10().floor());
    let f = raw / e;
    let m = if f <= 1.0 + 1e-9 {
        1.0
    } else if f <= 2.0 + 1e-9 {
        2.0
    } else if f <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    m * e
}

/// Multiples of `step` in `[lo, hi]`.
fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(step > 0.0 && lo.is_finite() && hi.is_finite() && hi >= lo) {
        return Vec::new();
    }
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    if !(last - first).is_finite() || last - first > 500.0 {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut k = first;
    while k <= last {
        // Snap so that 0.1 * 3 prints and compares as 0.3.
        let v = k * step;
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        k += 1.0;
    }
    out
}

/// About `n` nice ticks across `[lo, hi]`.
fn linear_ticks(lo: f64, hi: f64, n: f64) -> Vec<f64> {
    ticks(lo, hi, nice_step((hi - lo) / n))
}

/// Ticks for a log axis drawn in log10 space: 1-2-5 per decade over short ranges, whole
/// decades (thinned) over long ones.
fn log_ticks(lo10: f64, hi10: f64) -> Vec<f64> {
    let (d0, d1) = (lo10.floor(), hi10.ceil());
    let decades = d1 - d0;
    let mantissas: &[f64] = if decades <= 3.0 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    let every = (decades / 8.0).ceil().max(1.0);
    let mut out = Vec::new();
    let mut d = d0;
    while d <= d1 && out.len() < 100 {
        if ((d - d0) / every).fract() == 0.0 {
            for &m in mantissas {
                let v = m.log10() + d;
                if v >= lo10 - 1e-9 && v <= hi10 + 1e-9 {
                    out.push(v);
                }
            }
        }
        d += 1.0;
    }
    if out.len() < 2 {
        // A range inside one decade (say 20 to 60): plain ticks in value space.
        out = linear_ticks(10f64.powf(lo10), 10f64.powf(hi10), 4.0)
            .into_iter()
            .filter(|v| *v > 0.0)
            .map(f64::log10)
            .collect();
    }
    out
}

/// A linear axis with exactly the given ticks. plotters' own `WithKeyPoints` over `f64`
/// cannot take a mesh (no value formatter), and its automatic ticks cannot share one step
/// between the two axes of the trajectory plot.
#[derive(Debug, Clone)]
struct Axis {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Axis {
    fn new(lo: f64, hi: f64, ticks: Vec<f64>) -> Self {
        Self { lo, hi, ticks }
    }
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let span = self.hi - self.lo;
        let f = if span > 0.0 {
            (value - self.lo) / span
        } else {
            0.5
        };
        // `as` saturates, so a wild value lands off-screen instead of wrapping around.
        (f64::from(limit.0) + f * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

// ---------------------------------------------------------------------------------------
// Markers, legend, header

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Circle,
    Triangle,
    Square,
    Diamond,
}

#[derive(Debug, Clone, Copy)]
enum Swatch {
    Bar(RGBColor),
    Whisker,
    Line(RGBColor, Option<Marker>),
    Start,
    Heading,
    Cone,
}

struct LegendItem {
    swatch: Swatch,
    label: String,
}

const SWATCH_W: i32 = 32;
const LEGEND_GAP: i32 = 22;
const LEGEND_ROW_H: i32 = 26;

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    marker: Marker,
    (x, y): (i32, i32),
    colour: RGBColor,
) -> Result<(), String> {
    let fill = colour.filled();
    match marker {
        Marker::Circle => area.draw(&Circle::new((x, y), 5, fill)),
        Marker::Square => area.draw(&Rectangle::new([(x - 5, y - 5), (x + 5, y + 5)], fill)),
        Marker::Triangle => area.draw(&Polygon::new(
            vec![(x, y - 7), (x - 6, y + 4), (x + 6, y + 4)],
            fill,
        )),
        Marker::Diamond => area.draw(&Polygon::new(
            vec![(x, y - 7), (x + 6, y), (x, y + 7), (x - 6, y)],
            fill,
        )),
    }
    .map_err(draw_err)
}

fn start_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    at: (i32, i32),
    colour: RGBColor,
) -> Result<(), String> {
    area.draw(&Circle::new(at, 6, WHITE.filled()))
        .map_err(draw_err)?;
    area.draw(&Circle::new(at, 6, colour.stroke_width(2)))
        .map_err(draw_err)
}

/// A triangle at `at` pointing along the pixel direction `(dx, dy)` (a unit vector).
fn heading_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    (dx, dy): (f64, f64),
    colour: RGBColor,
) -> Result<(), String> {
    let (x, y) = (f64::from(x), f64::from(y));
    let (nx, ny) = (-dy, dx);
    let px = |a: f64, b: f64| ((x + a).round() as i32, (y + b).round() as i32);
    let points = vec![
        px(12.0 * dx, 12.0 * dy),
        px(-6.0 * dx + 7.0 * nx, -6.0 * dy + 7.0 * ny),
        px(-6.0 * dx - 7.0 * nx, -6.0 * dy - 7.0 * ny),
    ];
    let mut outline = points.clone();
    outline.push(points[0]);
    area.draw(&Polygon::new(points, colour.filled()))
        .map_err(draw_err)?;
    area.draw(&PathElement::new(outline, INK.stroke_width(1)))
        .map_err(draw_err)
}

/// A polyline in pixels without points closer than 5 px to the previous one: plotters
/// outlines a thick line segment by segment on whole pixels, so dense samples come out beaded,
/// and a repeated point gives a zero-length segment with no direction.
fn pixel_path(points: impl Iterator<Item = (i32, i32)>) -> Vec<(i32, i32)> {
    const MIN_SQ: i64 = 25;
    let dist_sq = |a: (i32, i32), b: (i32, i32)| {
        let (dx, dy) = (
            i64::from(a.0) - i64::from(b.0),
            i64::from(a.1) - i64::from(b.1),
        );
        dx * dx + dy * dy
    };
    let mut out: Vec<(i32, i32)> = Vec::new();
    let mut last_dropped = None;
    for p in points {
        match out.last() {
            Some(&q) if dist_sq(p, q) < MIN_SQ => last_dropped = Some(p),
            _ => {
                out.push(p);
                last_dropped = None;
            }
        }
    }
    // The line must still end where the data end.
    if let Some(p) = last_dropped {
        if out.len() > 1 {
            out.pop();
        }
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    out
}

/// A 3 px line along `path`. An SVG gets one polyline and the viewer strokes it; in a PNG,
/// plotters outlines thick paths on truncated pixel coordinates, so steep stretches come out
/// 1 px thin. There each segment is filled as its own rounded quad, with a disc at each joint.
fn thick_line<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    path: Vec<(i32, i32)>,
    colour: RGBColor,
    format: Format,
) -> Result<(), String> {
    const HALF: f64 = 1.5;
    if format == Format::Svg || path.len() < 2 {
        return area
            .draw(&PathElement::new(path, colour.stroke_width(3)))
            .map_err(draw_err);
    }
    let fill = colour.filled();
    for pair in path.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
        let len = dx.hypot(dy);
        if len == 0.0 {
            continue;
        }
        let (nx, ny) = (-dy / len * HALF, dx / len * HALF);
        let corner = |p: (i32, i32), s: f64| {
            (
                (f64::from(p.0) + s * nx).round() as i32,
                (f64::from(p.1) + s * ny).round() as i32,
            )
        };
        let quad = vec![
            corner(a, 1.0),
            corner(b, 1.0),
            corner(b, -1.0),
            corner(a, -1.0),
        ];
        area.draw(&Polygon::new(quad, fill)).map_err(draw_err)?;
    }
    for &p in &path[1..path.len() - 1] {
        area.draw(&Circle::new(p, 1, fill)).map_err(draw_err)?;
    }
    Ok(())
}

fn whisker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x: i32,
    top: i32,
    bottom: i32,
) -> Result<(), String> {
    let s = INK.stroke_width(2);
    for line in [
        vec![(x, top), (x, bottom)],
        vec![(x - 6, top), (x + 6, top)],
        vec![(x - 6, bottom), (x + 6, bottom)],
    ] {
        area.draw(&PathElement::new(line, s)).map_err(draw_err)?;
    }
    Ok(())
}

fn draw_swatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    swatch: Swatch,
    x: i32,
    yc: i32,
) -> Result<(), String> {
    let mid = (x + SWATCH_W / 2, yc);
    match swatch {
        Swatch::Bar(c) => {
            let corners = [(x + 6, yc - 8), (x + SWATCH_W - 6, yc + 8)];
            area.draw(&Rectangle::new(corners, c.filled()))
                .map_err(draw_err)?;
            area.draw(&Rectangle::new(corners, INK.stroke_width(1)))
                .map_err(draw_err)
        }
        Swatch::Whisker => whisker(area, mid.0, yc - 9, yc + 9),
        Swatch::Line(c, marker) => {
            area.draw(&PathElement::new(
                vec![(x, yc), (x + SWATCH_W, yc)],
                c.stroke_width(3),
            ))
            .map_err(draw_err)?;
            match marker {
                Some(m) => draw_marker(area, m, mid, c),
                None => Ok(()),
            }
        }
        Swatch::Start => start_marker(area, mid, INK),
        Swatch::Heading => heading_marker(area, (mid.0 - 2, yc), (1.0, 0.0), MUTED),
        Swatch::Cone => {
            let apex = (f64::from(x + 2), f64::from(yc));
            let mut points = vec![(x + 2, yc)];
            for k in 0..=12 {
                let a = (-30.0 + 5.0 * f64::from(k)).to_radians();
                points.push((
                    (apex.0 + 28.0 * a.cos()).round() as i32,
                    (apex.1 + 28.0 * a.sin()).round() as i32,
                ));
            }
            let mut outline = points.clone();
            outline.push(points[0]);
            area.draw(&Polygon::new(points, MUTED.mix(0.2).filled()))
                .map_err(draw_err)?;
            area.draw(&PathElement::new(outline, MUTED.mix(0.7).stroke_width(1)))
                .map_err(draw_err)
        }
    }
}

/// Title, optional subtitle and a centred, wrapped legend across the top of a figure.
struct Header<'a> {
    title: &'a str,
    subtitle: &'a str,
    legend: Vec<LegendItem>,
}

impl Header<'_> {
    fn item_width(item: &LegendItem) -> i32 {
        SWATCH_W + 8 + text_width(&item.label, LEGEND_PX, false)
    }

    /// Legend rows as lists of item indices, wrapped to fit `width`.
    fn rows(&self, width: u32) -> Vec<Vec<usize>> {
        let avail = (i32::try_from(width).unwrap_or(i32::MAX) - 40).max(100);
        let mut rows: Vec<Vec<usize>> = Vec::new();
        let mut row = Vec::new();
        let mut used = 0;
        for (i, item) in self.legend.iter().enumerate() {
            let w = Self::item_width(item);
            if !row.is_empty() && used + LEGEND_GAP + w > avail {
                rows.push(std::mem::take(&mut row));
                used = 0;
            }
            used += if row.is_empty() { w } else { LEGEND_GAP + w };
            row.push(i);
        }
        if !row.is_empty() {
            rows.push(row);
        }
        rows
    }

    fn title_size(&self, width: u32) -> f64 {
        fit(self.title, TITLE_PX, true, width as i32 - 40)
    }

    fn subtitle_size(&self, width: u32) -> f64 {
        fit(self.subtitle, SUBTITLE_PX, false, width as i32 - 40)
    }

    fn height(&self, width: u32) -> u32 {
        let mut h = 12.0;
        if !self.title.is_empty() {
            h += self.title_size(width) + 6.0;
        }
        if !self.subtitle.is_empty() {
            h += self.subtitle_size(width) + 6.0;
        }
        h += f64::from(LEGEND_ROW_H) * self.rows(width).len() as f64;
        (h + 8.0).ceil() as u32
    }

    /// Draws the header and returns the area below it.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<DrawingArea<DB, Shift>, String> {
        let (w, _) = root.dim_in_pixel();
        let cx = (w / 2) as i32;
        let mut y = 12.0;
        if !self.title.is_empty() {
            let size = self.title_size(w);
            let s = style(size, INK, true, HPos::Center, VPos::Top);
            put(root, self.title, (cx, y as i32), &s)?;
            y += size + 6.0;
        }
        if !self.subtitle.is_empty() {
            let size = self.subtitle_size(w);
            let s = style(size, MUTED, false, HPos::Center, VPos::Top);
            put(root, self.subtitle, (cx, y as i32), &s)?;
            y += size + 6.0;
        }
        let label_style = style(LEGEND_PX, INK, false, HPos::Left, VPos::Center);
        for row in self.rows(w) {
            let widths: Vec<i32> = row
                .iter()
                .map(|&i| Self::item_width(&self.legend[i]))
                .collect();
            let total: i32 = widths.iter().sum::<i32>() + LEGEND_GAP * (widths.len() as i32 - 1);
            let mut x = (cx - total / 2).max(10);
            let yc = y as i32 + LEGEND_ROW_H / 2;
            for (&i, iw) in row.iter().zip(widths) {
                let item = &self.legend[i];
                draw_swatch(root, item.swatch, x, yc)?;
                put(root, &item.label, (x + SWATCH_W + 8, yc), &label_style)?;
                x += iw + LEGEND_GAP;
            }
            y += f64::from(LEGEND_ROW_H);
        }
        let (_, body) = root.split_vertically(self.height(w));
        Ok(body)
    }
}

fn tick_style() -> TextStyle<'static> {
    font(TICK_PX, false).color(&INK)
}

fn desc_style() -> TextStyle<'static> {
    font(DESC_PX, false).color(&INK)
}

// ---------------------------------------------------------------------------------------
// Outcome bars

struct BarsFigure<'a> {
    header: Header<'a>,
    groups: &'a [OutcomeBars],
    width: u32,
}

const BARS_BODY_H: u32 = 500;
const BARS_Y_AREA: i32 = 70;
const BARS_X_AREA: i32 = 62;

impl<'a> BarsFigure<'a> {
    fn new(title: &'a str, groups: &'a [OutcomeBars]) -> Self {
        let legend = vec![
            LegendItem {
                swatch: Swatch::Bar(AC1),
                label: "P_w1 (aircraft 1 wins)".into(),
            },
            LegendItem {
                swatch: Swatch::Bar(AC2),
                label: "P_w2 (aircraft 2 wins)".into(),
            },
            LegendItem {
                swatch: Swatch::Bar(DRAW),
                label: "P_d (draw)".into(),
            },
            LegendItem {
                swatch: Swatch::Whisker,
                label: "95% interval".into(),
            },
        ];
        let group_w = groups
            .iter()
            .map(|g| {
                text_width(&g.label, TICK_PX, false).max(text_width(
                    &Self::games_label(g),
                    TICK_PX - 2.0,
                    false,
                )) + 24
            })
            .fold(170, i32::max);
        let plot_w = i64::from(group_w) * groups.len() as i64;
        let width = (plot_w + i64::from(BARS_Y_AREA) + 50).clamp(900, i64::from(MAX_SIDE)) as u32;
        Self {
            header: Header {
                title,
                subtitle: "",
                legend,
            },
            groups,
            width,
        }
    }

    fn games_label(g: &OutcomeBars) -> String {
        format!("n = {}", group_digits(g.games))
    }
}

impl Figure for BarsFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (self.width, self.header.height(self.width) + BARS_BODY_H)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _format: Format,
    ) -> Result<(), String> {
        let body = self.header.draw(root)?;
        let n = self.groups.len() as f64;
        let mut chart = ChartBuilder::on(&body)
            .margin_left(10)
            .margin_right(30)
            .margin_top(26)
            .margin_bottom(8)
            .x_label_area_size(BARS_X_AREA)
            .y_label_area_size(BARS_Y_AREA)
            .build_cartesian_2d(
                Axis::new(0.0, n, Vec::new()),
                Axis::new(0.0, 1.0, ticks(0.0, 1.0, 0.1)),
            )
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .bold_line_style(GRID.stroke_width(1))
            .axis_style(INK.stroke_width(1))
            .y_label_formatter(&|v| format!("{v:.1}"))
            .y_label_style(tick_style())
            .y_desc("probability")
            .axis_desc_style(desc_style())
            .draw()
            .map_err(draw_err)?;

        let value_style = style(TICK_PX - 2.0, INK, false, HPos::Center, VPos::Bottom);
        let label_style = style(TICK_PX, INK, false, HPos::Center, VPos::Top);
        let games_style = style(TICK_PX - 2.0, MUTED, false, HPos::Center, VPos::Top);
        let bottom = chart.backend_coord(&(0.0, 0.0)).1;
        for (i, g) in self.groups.iter().enumerate() {
            let centre = i as f64 + 0.5;
            let bars = [
                (g.p_w1, g.ci_w1, AC1),
                (g.p_w2, g.ci_w2, AC2),
                (g.p_d, g.ci_d, DRAW),
            ];
            for (k, (p, ci, colour)) in bars.into_iter().enumerate() {
                let xc = centre + (k as f64 - 1.0) * 0.27;
                let p = p.clamp(0.0, 1.0);
                let corners = [(xc - 0.12, 0.0), (xc + 0.12, p)];
                chart
                    .draw_series(std::iter::once(Rectangle::new(corners, colour.filled())))
                    .map_err(draw_err)?;
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        corners,
                        INK.stroke_width(1),
                    )))
                    .map_err(draw_err)?;
                // Whiskers and values go on in pixels so that caps and text keep their size.
                let (lo, hi) = (
                    ci[0].min(ci[1]).clamp(0.0, 1.0),
                    ci[0].max(ci[1]).clamp(0.0, 1.0),
                );
                let (x, top) = chart.backend_coord(&(xc, hi));
                let (_, low) = chart.backend_coord(&(xc, lo));
                whisker(root, x, top, low)?;
                let bar_top = chart.backend_coord(&(xc, p)).1;
                put(
                    root,
                    &format!("{p:.2}"),
                    (x, top.min(bar_top) - 4),
                    &value_style,
                )?;
            }
            let (x, _) = chart.backend_coord(&(centre, 0.0));
            put(root, &g.label, (x, bottom + 10), &label_style)?;
            put(root, &Self::games_label(g), (x, bottom + 32), &games_style)?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Trajectory

struct TrajectoryFigure<'a> {
    header: Header<'a>,
    tracks: [&'a [TrackPoint]; 2],
    cone: WinCone,
    stamp_every: f64,
}

const TRAJ_W: u32 = 800;
const STAMP_PX: f64 = 14.0;
const TRAJ_BODY_H: u32 = 700;

/// Where a track is at time `t` (linear between points) and which way it is going there.
fn track_at(track: &[TrackPoint], t: f64) -> (f64, f64, f64) {
    let i = track.partition_point(|p| p.t < t);
    if i == 0 {
        return (track[0].x, track[0].y, track[0].heading);
    }
    if i >= track.len() {
        let p = track[track.len() - 1];
        return (p.x, p.y, p.heading);
    }
    let (a, b) = (track[i - 1], track[i]);
    let f = if b.t > a.t {
        (t - a.t) / (b.t - a.t)
    } else {
        1.0
    };
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    // The segment's own direction matches the drawn line better than an interpolated heading.
    let heading = if dx.hypot(dy) > 0.0 {
        dy.atan2(dx)
    } else {
        a.heading
    };
    (a.x + f * dx, a.y + f * dy, heading)
}

/// The win-cone sector of an aircraft at `(x, y)` with `heading`, as (east, north) points.
fn cone_points(cone: &WinCone, x: f64, y: f64, heading: f64) -> Vec<(f64, f64)> {
    const N: i32 = 32;
    let at = |r: f64, a: f64| (y + r * a.sin(), x + r * a.cos());
    let b = cone.bearing_max;
    let mut points: Vec<(f64, f64)> = (0..=N)
        .map(|k| {
            at(
                cone.d_max,
                heading - b + 2.0 * b * f64::from(k) / f64::from(N),
            )
        })
        .collect();
    if cone.d_min > 0.0 {
        points.extend((0..=N).map(|k| {
            at(
                cone.d_min,
                heading + b - 2.0 * b * f64::from(k) / f64::from(N),
            )
        }));
    } else {
        points.push((y, x));
    }
    points
}

impl<'a> TrajectoryFigure<'a> {
    fn new(
        title: &'a str,
        subtitle: &'a str,
        tracks: [&'a [TrackPoint]; 2],
        cone: &WinCone,
        stamp_every: f64,
    ) -> Self {
        let deg = cone.bearing_max.to_degrees();
        let legend = vec![
            LegendItem {
                swatch: Swatch::Line(AC1, None),
                label: "aircraft 1".into(),
            },
            LegendItem {
                swatch: Swatch::Line(AC2, None),
                label: "aircraft 2".into(),
            },
            LegendItem {
                swatch: Swatch::Start,
                label: "start".into(),
            },
            LegendItem {
                swatch: Swatch::Heading,
                label: "final heading".into(),
            },
            LegendItem {
                swatch: Swatch::Cone,
                label: format!(
                    "win cone ({}\u{2013}{} m, \u{b1}{}\u{b0})",
                    fmt_num(cone.d_min),
                    fmt_num(cone.d_max),
                    fmt_num((deg * 10.0).round() / 10.0)
                ),
            },
        ];
        Self {
            header: Header {
                title,
                subtitle,
                legend,
            },
            tracks,
            cone: *cone,
            stamp_every,
        }
    }

    /// Bounding box (east_lo, east_hi, north_lo, north_hi) of everything drawn in data space.
    fn bounds(&self) -> (f64, f64, f64, f64) {
        let mut b = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        let mut add = |e: f64, n: f64| {
            b = (b.0.min(e), b.1.max(e), b.2.min(n), b.3.max(n));
        };
        for track in self.tracks {
            for p in track {
                add(p.y, p.x);
            }
            for p in [track[0], track[track.len() - 1]] {
                for (e, n) in cone_points(&self.cone, p.x, p.y, p.heading) {
                    add(e, n);
                }
            }
        }
        b
    }
}

impl Figure for TrajectoryFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (TRAJ_W, self.header.height(TRAJ_W) + TRAJ_BODY_H)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), String> {
        let body = self.header.draw(root)?;
        let builder = |area| {
            let mut b = ChartBuilder::on(area);
            b.margin_left(10)
                .margin_right(30)
                .margin_top(10)
                .margin_bottom(10)
                .x_label_area_size(60)
                .y_label_area_size(70);
            b
        };
        // The plotting area's size is only known once plotters has laid out the label areas,
        // and equal scales need it before the real ranges are chosen.
        let (pw, ph) = {
            let probe = builder(&body)
                .build_cartesian_2d(0.0..1.0, 0.0..1.0)
                .map_err(draw_err)?;
            probe.plotting_area().dim_in_pixel()
        };
        let (pw, ph) = (f64::from(pw.max(1)), f64::from(ph.max(1)));

        let (e_lo, e_hi, n_lo, n_hi) = self.bounds();
        let span = (e_hi - e_lo).max(n_hi - n_lo);
        let span = if span > 1e-9 { span } else { 1.0 };
        let pad = 0.06 * span;
        let metres_per_px = ((e_hi - e_lo + 2.0 * pad) / pw).max((n_hi - n_lo + 2.0 * pad) / ph);
        let (e_mid, n_mid) = ((e_lo + e_hi) / 2.0, (n_lo + n_hi) / 2.0);
        let (e_half, n_half) = (metres_per_px * pw / 2.0, metres_per_px * ph / 2.0);
        let (e0, e1, n0, n1) = (
            e_mid - e_half,
            e_mid + e_half,
            n_mid - n_half,
            n_mid + n_half,
        );
        // One step for both axes, so the grid squares are squares too.
        let step = nice_step(metres_per_px * 90.0);

        let mut chart = builder(&body)
            .build_cartesian_2d(
                Axis::new(e0, e1, ticks(e0, e1, step)),
                Axis::new(n0, n1, ticks(n0, n1, step)),
            )
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .bold_line_style(GRID.stroke_width(1))
            .axis_style(INK.stroke_width(1))
            .x_label_formatter(&|v| fmt_tick(*v, step))
            .y_label_formatter(&|v| fmt_tick(*v, step))
            .x_label_style(tick_style())
            .y_label_style(tick_style())
            .x_desc("east, y (m)")
            .y_desc("north, x (m)")
            .axis_desc_style(desc_style())
            .draw()
            .map_err(draw_err)?;

        let colours = [AC1, AC2];
        for (track, colour) in self.tracks.iter().zip(colours) {
            let (first, last) = (track[0], track[track.len() - 1]);
            for (p, alpha) in [(first, 0.07), (last, 0.2)] {
                let points = cone_points(&self.cone, p.x, p.y, p.heading);
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        points.clone(),
                        colour.mix(alpha).filled(),
                    )))
                    .map_err(draw_err)?;
                if p == last {
                    let mut outline = points;
                    outline.push(outline[0]);
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            outline,
                            colour.mix(0.6).stroke_width(1),
                        )))
                        .map_err(draw_err)?;
                }
            }
        }
        for (track, colour) in self.tracks.iter().zip(colours) {
            let path = pixel_path(track.iter().map(|p| chart.backend_coord(&(p.y, p.x))));
            thick_line(root, path, colour, format)?;
        }

        let stamp_style = |colour| style(STAMP_PX, colour, false, HPos::Center, VPos::Center);
        // Circling aircraft pass the same spot again and again; a label that would cover an
        // earlier one is left out (its tick stays), which keeps the rest readable.
        let mut placed: Vec<[i32; 4]> = Vec::new();
        for (k, (track, colour)) in self.tracks.iter().zip(colours).enumerate() {
            let (first, last) = (track[0], track[track.len() - 1]);
            if self.stamp_every > 0.0 {
                // Aircraft 1's stamps sit left of its track and aircraft 2's right of it, so
                // that crossing tracks keep their labels apart.
                let side = if k == 0 { 1.0 } else { -1.0 };
                let mut i = (first.t / self.stamp_every).floor() + 1.0;
                while i * self.stamp_every <= last.t + 1e-9 * self.stamp_every.max(1.0) {
                    let t = i * self.stamp_every;
                    let (x, y, h) = track_at(track, t);
                    let (px, py) = chart.backend_coord(&(y, x));
                    // Hollow, so that the tick stands out on a line of its own colour.
                    root.draw(&Circle::new((px, py), 3, WHITE.filled()))
                        .map_err(draw_err)?;
                    root.draw(&Circle::new((px, py), 3, colour.stroke_width(1)))
                        .map_err(draw_err)?;
                    let (ox, oy) = (-h.cos() * side * 14.0, -h.sin() * side * 14.0);
                    let at = (px + ox.round() as i32, py + oy.round() as i32);
                    let label = format!("{}s", fmt_num(t));
                    let half_w = text_width(&label, STAMP_PX, false) / 2 + 2;
                    let half_h = STAMP_PX as i32 / 2;
                    let rect = [at.0 - half_w, at.1 - half_h, at.0 + half_w, at.1 + half_h];
                    let free = placed.iter().all(|r| {
                        rect[2] < r[0] || r[2] < rect[0] || rect[3] < r[1] || r[3] < rect[1]
                    });
                    if free {
                        put(root, &label, at, &stamp_style(colour))?;
                        placed.push(rect);
                    }
                    i += 1.0;
                }
            }
            start_marker(root, chart.backend_coord(&(first.y, first.x)), colour)?;
            // On screen east is +x and north is -y (pixel rows grow downwards).
            let dir = (last.heading.sin(), -last.heading.cos());
            heading_marker(root, chart.backend_coord(&(last.y, last.x)), dir, colour)?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Sweep

struct SweepFigure<'a> {
    header: Header<'a>,
    x_label: &'a str,
    y_label: &'a str,
    x: &'a [f64],
    series: &'a [Series],
    log_x: bool,
    order: Vec<usize>,
}

const SWEEP_W: u32 = 900;
const SWEEP_BODY_H: u32 = 520;

impl<'a> SweepFigure<'a> {
    fn new(
        title: &'a str,
        x_label: &'a str,
        y_label: &'a str,
        x: &'a [f64],
        series: &'a [Series],
        log_x: bool,
    ) -> Self {
        let legend = series
            .iter()
            .enumerate()
            .map(|(k, s)| LegendItem {
                swatch: Swatch::Line(Self::colour(k), Some(Self::marker(k))),
                label: s.label.clone(),
            })
            .collect();
        let mut order: Vec<usize> = (0..x.len()).collect();
        order.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
        Self {
            header: Header {
                title,
                subtitle: "",
                legend,
            },
            x_label,
            y_label,
            x,
            series,
            log_x,
            order,
        }
    }

    fn colour(k: usize) -> RGBColor {
        SERIES_COLOURS[k % SERIES_COLOURS.len()]
    }

    fn marker(k: usize) -> Marker {
        // Shifting the marker once per colour cycle keeps the first 32 series distinct.
        SERIES_MARKERS[(k + k / SERIES_COLOURS.len()) % SERIES_MARKERS.len()]
    }

    /// Where `x` goes on the axis: log10 of it on a log axis (drawn linearly).
    fn axis_x(&self, x: f64) -> f64 {
        if self.log_x { x.log10() } else { x }
    }
}

impl Figure for SweepFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (SWEEP_W, self.header.height(SWEEP_W) + SWEEP_BODY_H)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), String> {
        let body = self.header.draw(root)?;
        let xs: Vec<f64> = self.x.iter().map(|&v| self.axis_x(v)).collect();
        let (lo, hi) = xs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let (x0, x1) = if hi - lo > 1e-12 * lo.abs().max(1.0) {
            let pad = 0.04 * (hi - lo);
            (lo - pad, hi + pad)
        } else {
            let half = if self.log_x {
                0.5
            } else {
                (lo.abs() * 0.1).max(0.5)
            };
            (lo - half, hi + half)
        };
        let x_step = nice_step((x1 - x0) / 7.0);
        let x_ticks = if self.log_x {
            log_ticks(x0, x1)
        } else {
            ticks(x0, x1, x_step)
        };
        let (mut y0, mut y1) = (0.0f64, 1.0f64);
        for s in self.series {
            for v in s.y.iter().chain(&s.lo).chain(&s.hi) {
                y0 = y0.min(*v);
                y1 = y1.max(*v);
            }
        }
        let y_step = nice_step((y1 - y0) / 10.0);
        let y_ticks = ticks(y0, y1, y_step);
        let log_x = self.log_x;
        let x_fmt = move |v: &f64| {
            if log_x {
                fmt_num(10f64.powf(*v))
            } else {
                fmt_tick(*v, x_step)
            }
        };

        let mut chart = ChartBuilder::on(&body)
            .margin_left(10)
            .margin_right(30)
            .margin_top(12)
            .margin_bottom(10)
            .x_label_area_size(64)
            .y_label_area_size(70)
            .build_cartesian_2d(Axis::new(x0, x1, x_ticks), Axis::new(y0, y1, y_ticks))
            .map_err(draw_err)?;
        let x_desc = if self.log_x && !self.x_label.is_empty() {
            format!("{}, log scale", self.x_label)
        } else {
            self.x_label.to_string()
        };
        chart
            .configure_mesh()
            .bold_line_style(GRID.stroke_width(1))
            .axis_style(INK.stroke_width(1))
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&|v| fmt_tick(*v, y_step))
            .x_label_style(tick_style())
            .y_label_style(tick_style())
            .x_desc(x_desc)
            .y_desc(self.y_label)
            .axis_desc_style(desc_style())
            .draw()
            .map_err(draw_err)?;

        // Bands first, so that no band veils another series' line.
        for (k, s) in self.series.iter().enumerate() {
            let mut band: Vec<(f64, f64)> = self.order.iter().map(|&i| (xs[i], s.lo[i])).collect();
            band.extend(self.order.iter().rev().map(|&i| (xs[i], s.hi[i])));
            chart
                .draw_series(std::iter::once(Polygon::new(
                    band,
                    Self::colour(k).mix(0.15).filled(),
                )))
                .map_err(draw_err)?;
        }
        for (k, s) in self.series.iter().enumerate() {
            let colour = Self::colour(k);
            let path = pixel_path(
                self.order
                    .iter()
                    .map(|&i| chart.backend_coord(&(xs[i], s.y[i]))),
            );
            thick_line(root, path, colour, format)?;
            for &i in &self.order {
                let at = chart.backend_coord(&(xs[i], s.y[i]));
                draw_marker(root, Self::marker(k), at, colour)?;
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Cross-table

struct CrossFigure<'a> {
    header: Header<'a>,
    labels: &'a [String],
    cells: &'a [Vec<(f64, f64, f64)>],
    layout: CrossLayout,
}

struct CrossLayout {
    header_h: i32,
    cell_w: i32,
    cell_h: i32,
    grid_x0: i32,
    grid_y0: i32,
    width: u32,
    height: u32,
}

const CELL_H: i32 = 72;
const LABEL_PX: f64 = 16.0;
const NOTE: &str = "score = P_w1 \u{2212} P_w2 of the row tactic flying aircraft 1; \
                    W / L / D = row wins / column wins / draws";
const SCALE_LABELS: [&str; 3] = ["+1 row wins", "0 even", "\u{2212}1 column wins"];

/// Diverging blue-white-red for a score in [-1, 1]: blue where the row (aircraft 1) wins.
fn score_colour(score: f64) -> RGBColor {
    let s = score.clamp(-1.0, 1.0);
    let (target, f) = if s >= 0.0 { (AC1, s) } else { (AC2, -s) };
    let mix = |c: u8| (255.0 + (f64::from(c) - 255.0) * f).round() as u8;
    RGBColor(mix(target.0), mix(target.1), mix(target.2))
}

fn is_dark(c: RGBColor) -> bool {
    0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2) < 140.0
}

fn fmt_score(s: f64) -> String {
    let s = (s * 100.0).round() / 100.0;
    // Rounding -0.001 gives -0.0, which would print as "-0.00".
    let s = if s == 0.0 { 0.0 } else { s };
    format!("{s:+.2}")
}

fn pct(p: f64) -> String {
    format!("{:.0}%", p * 100.0)
}

impl<'a> CrossFigure<'a> {
    fn new(title: &'a str, labels: &'a [String], cells: &'a [Vec<(f64, f64, f64)>]) -> Self {
        let header = Header {
            title,
            subtitle: "",
            legend: Vec::new(),
        };
        let n = labels.len() as i32;
        let max_label = labels
            .iter()
            .map(|l| text_width(l, LABEL_PX, true))
            .max()
            .unwrap_or(0);
        let cell_w = (max_label + 16)
            .max(text_width("W 100%  L 100%  D 100%", 13.0, false) + 14)
            .max(120);
        let corner_w = text_width("aircraft 1 (rows)", 14.0, false);
        let grid_x0 = 20 + max_label.max(corner_w) + 16;
        let scale_w = 30
            + 22
            + 10
            + SCALE_LABELS
                .iter()
                .map(|s| text_width(s, 14.0, false))
                .max()
                .unwrap_or(0)
            + 20;
        let grid_w = cell_w.saturating_mul(n);
        let note_w = text_width(NOTE, 14.0, false) + 40;
        let width = i64::from(grid_x0 + grid_w + scale_w)
            .max(i64::from(note_w).min(1400))
            .max(520)
            .min(i64::from(MAX_SIDE)) as u32;
        let header_h = header.height(width) as i32;
        let grid_y0 = header_h + 56;
        let height = i64::from(grid_y0) + i64::from(CELL_H) * i64::from(n) + 50;
        let height = height.clamp(300, i64::from(MAX_SIDE)) as u32;
        Self {
            header,
            labels,
            cells,
            layout: CrossLayout {
                header_h,
                cell_w,
                cell_h: CELL_H,
                grid_x0,
                grid_y0,
                width,
                height,
            },
        }
    }
}

impl Figure for CrossFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (self.layout.width, self.layout.height)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _format: Format,
    ) -> Result<(), String> {
        self.header.draw(root)?;
        let l = &self.layout;
        let n = self.labels.len() as i32;
        let (cw, ch) = (l.cell_w, l.cell_h);
        let grid_x1 = l.grid_x0 + cw * n;
        let grid_y1 = l.grid_y0 + ch * n;

        let axis_style = style(14.0, MUTED, false, HPos::Center, VPos::Top);
        put(
            root,
            "aircraft 2 (columns)",
            ((l.grid_x0 + grid_x1) / 2, l.header_h),
            &axis_style,
        )?;
        let corner = style(14.0, MUTED, false, HPos::Right, VPos::Bottom);
        put(
            root,
            "aircraft 1 (rows)",
            (l.grid_x0 - 12, l.grid_y0 - 4),
            &corner,
        )?;

        let col_style = style(LABEL_PX, INK, true, HPos::Center, VPos::Bottom);
        let row_style = style(LABEL_PX, INK, true, HPos::Right, VPos::Center);
        let score_style = |c| style(20.0, c, true, HPos::Center, VPos::Center);
        let wld_style = |c| style(13.0, c, false, HPos::Center, VPos::Center);
        for (j, label) in self.labels.iter().enumerate() {
            let x = l.grid_x0 + cw * j as i32 + cw / 2;
            put(root, label, (x, l.grid_y0 - 8), &col_style)?;
        }
        for (i, (label, row)) in self.labels.iter().zip(self.cells).enumerate() {
            let y = l.grid_y0 + ch * i as i32;
            put(root, label, (l.grid_x0 - 12, y + ch / 2), &row_style)?;
            for (j, &(w1, w2, d)) in row.iter().enumerate() {
                let x = l.grid_x0 + cw * j as i32;
                let fill = score_colour(w1 - w2);
                // A one-pixel white gutter separates cells without extra grid lines.
                root.draw(&Rectangle::new(
                    [(x + 1, y + 1), (x + cw - 1, y + ch - 1)],
                    fill.filled(),
                ))
                .map_err(draw_err)?;
                let text = if is_dark(fill) { WHITE } else { INK };
                let cx = x + cw / 2;
                put(
                    root,
                    &fmt_score(w1 - w2),
                    (cx, y + ch / 2 - 11),
                    &score_style(text),
                )?;
                let wld = format!("W {}  L {}  D {}", pct(w1), pct(w2), pct(d));
                put(root, &wld, (cx, y + ch / 2 + 15), &wld_style(text))?;
            }
        }
        root.draw(&Rectangle::new(
            [(l.grid_x0, l.grid_y0), (grid_x1, grid_y1)],
            MUTED.stroke_width(1),
        ))
        .map_err(draw_err)?;

        // Colour scale beside the grid.
        let bar_x = grid_x1 + 30;
        let bar_h = (grid_y1 - l.grid_y0).clamp(60, 320);
        let bar_y0 = l.grid_y0 + ((grid_y1 - l.grid_y0) - bar_h) / 2;
        for k in 0..bar_h {
            let s = 1.0 - 2.0 * f64::from(k) / f64::from((bar_h - 1).max(1));
            root.draw(&Rectangle::new(
                [(bar_x, bar_y0 + k), (bar_x + 22, bar_y0 + k + 1)],
                score_colour(s).filled(),
            ))
            .map_err(draw_err)?;
        }
        root.draw(&Rectangle::new(
            [(bar_x, bar_y0), (bar_x + 22, bar_y0 + bar_h)],
            MUTED.stroke_width(1),
        ))
        .map_err(draw_err)?;
        let scale_style = style(14.0, INK, false, HPos::Left, VPos::Center);
        for (label, y) in SCALE_LABELS
            .iter()
            .zip([bar_y0, bar_y0 + bar_h / 2, bar_y0 + bar_h])
        {
            put(root, label, (bar_x + 32, y), &scale_style)?;
        }

        let note_size = fit(NOTE, 14.0, false, l.width as i32 - 40);
        let note_style = style(note_size, MUTED, false, HPos::Center, VPos::Top);
        put(
            root,
            NOTE,
            ((l.width / 2) as i32, grid_y1 + 16),
            &note_style,
        )?;
        Ok(())
    }
}
