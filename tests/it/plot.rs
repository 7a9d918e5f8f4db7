#![cfg(all(not(target_arch = "wasm32"), feature = "plot"))]
//! Tests of the plotting module (`smcts_dogfight::plot`, the `plot` feature).

use smcts_dogfight::plot;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use plot::{Curve, OutcomeBars, Published, Series, TrackPoint, WinCone};

/// Aircraft 1's blue and aircraft 2's red as plot.rs writes them into SVG `stroke` attributes.
const BLUE: &str = "#1F5AB4";
const RED: &str = "#C82323";

const CONE: WinCone = WinCone {
    d_min: 0.1,
    d_max: 3.0,
    bearing_max: PI / 6.0,
};

// ---------------------------------------------------------------------------------------
// Helpers

/// A fresh directory under the system temp dir, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let dir = std::env::temp_dir().join(format!(
            "dogfight-plot-test-{}-{}-{name}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }

    fn path(&self, file: &str) -> PathBuf {
        self.0.join(file)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn artifacts() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/artifacts/plots");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Reads an SVG and checks it is one: an `<svg` root (optionally after an XML declaration)
/// that is closed at the end.
fn read_svg(path: &Path) -> String {
    let svg = std::fs::read_to_string(path).unwrap();
    let head = svg.trim_start();
    assert!(
        head.starts_with("<svg") || head.starts_with("<?xml"),
        "{} does not start like an SVG: {:?}",
        path.display(),
        &head[..head.len().min(60)]
    );
    assert!(
        svg.trim_end().ends_with("</svg>"),
        "{} is not closed",
        path.display()
    );
    svg
}

fn assert_contains(svg: &str, needles: &[&str]) {
    for needle in needles {
        assert!(svg.contains(needle), "the SVG lacks {needle:?}");
    }
}

/// Checks the PNG signature and header, and returns (width, height). Real plots (axes, text,
/// bars) compress far worse than a blank or single-colour image, which PNG shrinks to a few
/// kilobytes at these sizes, so a size floor catches an empty picture.
fn check_png(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(
        &bytes[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} has no PNG signature",
        path.display()
    );
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert!(
        bytes.len() > 20_000,
        "{} is only {} bytes: is it blank?",
        path.display(),
        bytes.len()
    );
    (w, h)
}

/// Asserts an error: one line, mentioning `needle`.
fn expect_err(result: Result<(), String>, needle: &str) -> String {
    let msg = result.expect_err("expected an error");
    assert!(
        !msg.contains('\n'),
        "error message is not one line: {msg:?}"
    );
    assert!(
        msg.contains(needle),
        "error message {msg:?} does not mention {needle:?}"
    );
    msg
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// The pixel points of every `<polyline>` drawn in `stroke` at full opacity.
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(i32, i32)>> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|rest| {
            let tag = &rest[..rest.find("/>")?];
            if attr(tag, "stroke")? != stroke || attr(tag, "opacity")? != "1" {
                return None;
            }
            let points = attr(tag, "points")?
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            Some(points)
        })
        .collect()
}

/// A track's polyline: among the full-opacity polylines in its colour (legend swatches are
/// two-point lines, win-cone outlines are translucent and so excluded) the one with the most
/// points.
fn track_polyline(svg: &str, stroke: &str) -> Vec<(i32, i32)> {
    polylines(svg, stroke)
        .into_iter()
        .max_by_key(Vec::len)
        .unwrap_or_else(|| panic!("no polyline in {stroke}"))
}

fn straight_track(from: (f64, f64), heading: f64, seconds: f64, n: usize) -> Vec<TrackPoint> {
    let v = 2.5;
    (0..n)
        .map(|i| {
            let t = seconds * i as f64 / (n - 1) as f64;
            TrackPoint {
                t,
                x: from.0 + v * t * heading.cos(),
                y: from.1 + v * t * heading.sin(),
                heading,
            }
        })
        .collect()
}

fn bars_example() -> Vec<OutcomeBars> {
    let g = |label: &str, p_w1: f64, p_w2: f64, games: u64| {
        let p_d = 1.0 - p_w1 - p_w2;
        let ci = |p: f64| {
            let half = 1.96 * (p * (1.0 - p) / games as f64).sqrt();
            [(p - half).max(0.0), (p + half).min(1.0)]
        };
        OutcomeBars {
            label: label.into(),
            p_w1,
            p_w2,
            p_d,
            ci_w1: ci(p_w1),
            ci_w2: ci(p_w2),
            ci_d: ci(p_d),
            games,
        }
    };
    vec![
        g("Case I", 0.41, 0.39, 200),
        g("Case II", 0.36, 0.08, 200),
        g("Case III", 0.70, 0.05, 200),
        g("Case IV", 0.21, 0.12, 1000),
    ]
}

/// A small engagement: aircraft 1 pursues with a rate-limited turn, aircraft 2 weaves.
fn engagement() -> (Vec<TrackPoint>, Vec<TrackPoint>) {
    let (dt, v) = (0.05, 2.5);
    let (mut a, mut b) = ((0.0, 0.0, 0.8), (4.0, -3.0, 3.6));
    let (mut t1, mut t2) = (Vec::new(), Vec::new());
    for k in 0..=324 {
        let t = k as f64 * dt;
        t1.push(TrackPoint {
            t,
            x: a.0,
            y: a.1,
            heading: a.2,
        });
        t2.push(TrackPoint {
            t,
            x: b.0,
            y: b.1,
            heading: b.2,
        });
        let bearing = (b.1 - a.1).atan2(b.0 - a.0);
        let mut off = bearing - a.2;
        off = (off + PI).rem_euclid(2.0 * PI) - PI;
        a.2 += (1.5 * off).clamp(-0.7, 0.7) * dt;
        b.2 += 0.55 * (0.45 * t).sin() * dt;
        a = (a.0 + v * dt * a.2.cos(), a.1 + v * dt * a.2.sin(), a.2);
        b = (b.0 + v * dt * b.2.cos(), b.1 + v * dt * b.2.sin(), b.2);
    }
    (t1, t2)
}

fn budget_sweep() -> (Vec<f64>, Vec<Series>) {
    let x = vec![9.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0];
    let make = |label: &str, y: Vec<f64>| {
        let lo = y.iter().map(|p| (p - 0.07_f64).max(0.0)).collect();
        let hi = y.iter().map(|p| (p + 0.07_f64).min(1.0)).collect();
        Series {
            label: label.into(),
            y,
            lo,
            hi,
        }
    };
    let w1 = vec![0.36, 0.40, 0.45, 0.50, 0.54, 0.56, 0.57];
    let w2 = vec![0.08, 0.07, 0.06, 0.05, 0.05, 0.04, 0.04];
    let d = w1.iter().zip(&w2).map(|(a, b)| 1.0 - a - b).collect();
    let series = vec![make("P_w1", w1), make("P_w2", w2), make("P_d", d)];
    (x, series)
}

/// Two NashConv curves at doubling checkpoints, one falling as 1/sqrt(n), one flat, and
/// two published points beyond their end.
fn nash_conv_curves() -> (Vec<Curve>, Vec<Published>) {
    let x: Vec<f64> = (4..=20).map(|k| f64::from(1u32 << k)).collect();
    let falling = Curve {
        label: "RM (explore 0.02)".into(),
        y: x.iter().map(|n| 2.0 / n.sqrt()).collect(),
        x: x.clone(),
    };
    let flat = Curve {
        label: "UCB1 c = 0.2".into(),
        y: x.iter().map(|_| 0.166).collect(),
        x,
    };
    let published = vec![
        Published {
            label: "Lisý et al. UCT: 0.05".into(),
            x: 1e5,
            y: 0.05,
        },
        Published {
            label: "Lisý et al. UCT: 0.02".into(),
            x: 1e6,
            y: 0.02,
        },
    ];
    (vec![falling, flat], published)
}

/// Cross-table cells: (P_w1, P_w2, P_d) per row and column.
type Cells = Vec<Vec<(f64, f64, f64)>>;

fn tactics() -> (Vec<String>, Cells) {
    let labels: Vec<String> = ["matrix-game", "smcts-m", "pure-pursuit", "random"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let strength: [f64; 4] = [0.5, 0.8, 0.3, 0.0];
    let cells = strength
        .iter()
        .map(|&a| {
            strength
                .iter()
                .map(|&b| {
                    let w1 = (0.3 + 0.5 * (a - b)).clamp(0.02, 0.9);
                    let w2 = (0.3 - 0.5 * (a - b)).clamp(0.02, 0.9);
                    (w1, w2, 1.0 - w1 - w2)
                })
                .collect()
        })
        .collect();
    (labels, cells)
}

// ---------------------------------------------------------------------------------------
// Each plot as SVG and PNG

#[test]
fn outcome_bars_svg_and_png() {
    let dir = TempDir::new("bars");
    let groups = bars_example();
    let svg_path = dir.path("bars.svg");
    plot::outcome_bars(&svg_path, "Outcomes, cases I-IV", &groups).unwrap();
    let svg = read_svg(&svg_path);
    assert_contains(
        &svg,
        &[
            "Outcomes, cases I-IV",
            "Case I",
            "Case IV",
            "n = 200",
            "n = 1,000",
            "P_w1 (aircraft 1 wins)",
            "P_w2 (aircraft 2 wins)",
            "P_d (draw)",
            "95% interval",
            "0.70",
            BLUE,
            RED,
        ],
    );
    let png_path = dir.path("bars.png");
    plot::outcome_bars(&png_path, "Outcomes, cases I-IV", &groups).unwrap();
    let (w, h) = check_png(&png_path);
    assert!(w >= 900 && h >= 500, "{w} x {h}");
}

#[test]
fn many_long_bar_labels_widen_the_figure() {
    let dir = TempDir::new("wide-bars");
    let mut groups = bars_example();
    for g in &mut groups {
        g.label = format!("{} with a rather long setting name", g.label);
    }
    groups.extend(bars_example());
    let path = dir.path("bars.png");
    plot::outcome_bars(&path, "wide", &groups).unwrap();
    let (w, _) = check_png(&path);
    assert!(
        w > 900,
        "8 groups with long labels should widen the plot, got {w}"
    );
}

#[test]
fn trajectory_svg_and_png() {
    let dir = TempDir::new("trajectory");
    let (t1, t2) = engagement();
    let svg_path = dir.path("traj.svg");
    plot::trajectory(
        &svg_path,
        "Case II, game 17",
        "aircraft 1 wins at t = 16.15 s",
        &t1,
        &t2,
        &CONE,
        4.0,
    )
    .unwrap();
    let svg = read_svg(&svg_path);
    assert_contains(
        &svg,
        &[
            "Case II, game 17",
            "aircraft 1 wins at t = 16.15 s",
            "aircraft 1",
            "aircraft 2",
            "start",
            "win cone",
            "4s",
            "8s",
            "16s",
            "east, y (m)",
            "north, x (m)",
        ],
    );
    assert!(
        !svg.contains("20s"),
        "no stamp beyond the end of the tracks"
    );
    // Dense samples are thinned to one point per few pixels, but the line keeps its ends.
    for (stroke, track) in [(BLUE, &t1), (RED, &t2)] {
        let line = track_polyline(&svg, stroke);
        assert!(
            line.len() > 40 && line.len() <= track.len(),
            "{}",
            line.len()
        );
    }

    let png_path = dir.path("traj.png");
    plot::trajectory(&png_path, "Case II", "draw", &t1, &t2, &CONE, 4.0).unwrap();
    let (w, h) = check_png(&png_path);
    assert_eq!(w, 800);
    assert!(h >= 750, "{h}");
}

#[test]
fn sweep_svg_and_png() {
    let dir = TempDir::new("sweep");
    let (x, series) = budget_sweep();
    let svg_path = dir.path("sweep.svg");
    plot::sweep(
        &svg_path,
        "Outcome vs tree budget",
        "M_tree",
        "probability",
        &x,
        &series,
        true,
    )
    .unwrap();
    let svg = read_svg(&svg_path);
    assert_contains(
        &svg,
        &[
            "Outcome vs tree budget",
            "M_tree, log scale",
            "probability",
            "P_w1",
            "P_w2",
            "P_d",
            "10,000",
            "100",
            BLUE,
            RED,
        ],
    );
    // One line per series through all 7 points.
    assert_eq!(track_polyline(&svg, BLUE).len(), x.len());

    let png_path = dir.path("sweep.png");
    plot::sweep(
        &png_path,
        "Outcome vs tree budget",
        "M_tree",
        "probability",
        &x,
        &series,
        true,
    )
    .unwrap();
    let (w, h) = check_png(&png_path);
    assert!(w >= 900 && h >= 550, "{w} x {h}");

    // A linear axis, unsorted x: the line is drawn in increasing x.
    let x = vec![22.5, 45.0, 11.25, 33.75];
    let s = Series {
        label: "P_w1".into(),
        y: vec![0.5, 0.3, 0.7, 0.4],
        lo: vec![0.4, 0.2, 0.6, 0.3],
        hi: vec![0.6, 0.4, 0.8, 0.5],
    };
    let path = dir.path("linear.svg");
    plot::sweep(
        &path,
        "P_w1 vs roll rate",
        "roll rate of aircraft 2 (deg/s)",
        "P_w1",
        &x,
        &[s],
        false,
    )
    .unwrap();
    let svg = read_svg(&path);
    let line = track_polyline(&svg, BLUE);
    assert_eq!(line.len(), 4);
    assert!(
        line.windows(2).all(|w| w[0].0 < w[1].0),
        "not in increasing x: {line:?}"
    );
    assert!(!svg.contains("log scale"));
}

#[test]
fn convergence_svg_and_png() {
    let dir = TempDir::new("convergence");
    let (curves, published) = nash_conv_curves();
    let svg_path = dir.path("convergence.svg");
    plot::convergence(
        &svg_path,
        "biased RPS: NashConv vs iterations",
        "iterations",
        "NashConv",
        &curves,
        &published,
    )
    .unwrap();
    let svg = read_svg(&svg_path);
    assert_contains(
        &svg,
        &[
            "biased RPS: NashConv vs iterations",
            "iterations, log scale",
            "NashConv, log scale",
            "RM (explore 0.02)",
            "UCB1 c = 0.2",
            "published",
            "Lisý et al. UCT: 0.05",
            "Lisý et al. UCT: 0.02",
            "1,000,000",
            BLUE,
            RED,
        ],
    );
    // One line per curve through its 17 checkpoints: the falling one runs down to the
    // right (SVG y grows downwards), the flat one stays level.
    let rm = track_polyline(&svg, BLUE);
    assert_eq!(rm.len(), curves[0].x.len());
    assert!(
        rm.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 < w[1].1),
        "{rm:?}"
    );
    let ucb = track_polyline(&svg, RED);
    assert_eq!(ucb.len(), curves[1].x.len());
    assert!(ucb.iter().all(|p| p.1 == ucb[0].1), "{ucb:?}");
    // On log axes equal ratios are equal distances: 1/sqrt(n) falls by the same pixels
    // per doubling.
    let drops: Vec<i32> = rm.windows(2).map(|w| w[1].1 - w[0].1).collect();
    assert!(drops.iter().all(|d| (d - drops[0]).abs() <= 1), "{drops:?}");
    // A ring per published point and one in the legend, the points at their values:
    // 0.02 sits lower on the plot than 0.05 and to its right.
    let rings: Vec<(i32, i32)> = svg
        .split("<circle")
        .skip(1)
        .filter_map(|rest| {
            let tag = &rest[..rest.find("/>")?];
            (attr(tag, "r")? == "8" && attr(tag, "fill")? == "none").then(|| {
                (
                    attr(tag, "cx").unwrap().parse().unwrap(),
                    attr(tag, "cy").unwrap().parse().unwrap(),
                )
            })
        })
        .collect();
    assert_eq!(rings.len(), published.len() + 1, "{rings:?}");
    let (at_1e5, at_1e6) = (rings[1], rings[2]);
    assert!(at_1e6.0 > at_1e5.0 && at_1e6.1 > at_1e5.1, "{rings:?}");

    let png_path = dir.path("convergence.png");
    plot::convergence(
        &png_path,
        "biased RPS: NashConv vs iterations",
        "iterations",
        "NashConv",
        &curves,
        &published,
    )
    .unwrap();
    let (w, h) = check_png(&png_path);
    assert!(w >= 900 && h >= 600, "{w} x {h}");

    // A curve that stays inside one decade still gets several ticks.
    let narrow = [Curve {
        label: "EXP3".into(),
        x: vec![1.0, 10.0, 100.0],
        y: vec![1.9, 1.5, 1.2],
    }];
    let path = dir.path("narrow.svg");
    plot::convergence(&path, "narrow", "seconds", "NashConv", &narrow, &[]).unwrap();
    let svg = read_svg(&path);
    assert_contains(&svg, &["1.2", "1.4", "1.6", "1.8"]);
    assert!(!svg.contains(">published<"));
}

#[test]
fn convergence_refuses_what_a_log_axis_cannot_show() {
    let dir = TempDir::new("convergence-bad");
    let path = dir.path("c.svg");
    let (curves, published) = nash_conv_curves();
    let with = |f: &dyn Fn(&mut Vec<Curve>, &mut Vec<Published>)| {
        let (mut c, mut p) = (curves.clone(), published.clone());
        f(&mut c, &mut p);
        plot::convergence(&path, "t", "x", "y", &c, &p)
    };
    expect_err(with(&|c, _| c[0].y[3] = 0.0), "log-scale");
    expect_err(with(&|c, _| c[1].x[0] = -1.0), "log-scale");
    expect_err(with(&|c, _| c[0].y[0] = f64::NAN), "not a finite number");
    expect_err(with(&|_, p| p[1].y = 0.0), "published point");
    expect_err(with(&|c, _| c[0].y.pop().map(|_| ()).unwrap()), "as many");
    expect_err(with(&|c, _| c.clear()), "no curves");
    assert!(!path.exists(), "a refused plot left a file");
}

#[test]
fn cross_table_svg_and_png() {
    let dir = TempDir::new("cross");
    let (labels, cells) = tactics();
    let svg_path = dir.path("cross.svg");
    plot::cross_table(&svg_path, "Round robin", &labels, &cells).unwrap();
    let svg = read_svg(&svg_path);
    assert_contains(
        &svg,
        &[
            "Round robin",
            "matrix-game",
            "smcts-m",
            "pure-pursuit",
            "random",
            "aircraft 1 (rows)",
            "aircraft 2 (columns)",
            "+0.00",
            "+0.30",
            "-0.30",
            "+0.68",
            "W 70%  L 2%  D 28%",
        ],
    );
    let png_path = dir.path("cross.png");
    plot::cross_table(&png_path, "Round robin", &labels, &cells).unwrap();
    let small = check_png(&png_path);

    // Twice as many tactics: a bigger figure.
    let labels8: Vec<String> = (0..8).map(|i| format!("tactic-{i}")).collect();
    let cells8 = vec![vec![(0.2, 0.5, 0.3); 8]; 8];
    let big_path = dir.path("cross8.png");
    plot::cross_table(&big_path, "Round robin", &labels8, &cells8).unwrap();
    let big = check_png(&big_path);
    assert!(big.0 > small.0 && big.1 > small.1, "{small:?} vs {big:?}");
}

#[test]
fn score_colours_diverge_blue_white_red() {
    // The cell fill is the only rect in these exact colours: blue when the row wins, red when
    // it loses, white when even.
    let dir = TempDir::new("colours");
    let labels = vec!["a".to_string(), "b".to_string()];
    let cells = vec![
        vec![(0.5, 0.5, 0.0), (1.0, 0.0, 0.0)],
        vec![(0.0, 1.0, 0.0), (0.3, 0.3, 0.4)],
    ];
    let path = dir.path("c.svg");
    plot::cross_table(&path, "", &labels, &cells).unwrap();
    let svg = read_svg(&path);
    assert_contains(
        &svg,
        &[
            &format!("fill=\"{BLUE}\""),
            &format!("fill=\"{RED}\""),
            "+1.00",
            "-1.00",
        ],
    );
}

#[test]
fn extensions_are_case_insensitive() {
    let dir = TempDir::new("ext");
    let groups = bars_example();
    let svg = dir.path("UPPER.SVG");
    plot::outcome_bars(&svg, "t", &groups).unwrap();
    read_svg(&svg);
    let png = dir.path("Mixed.Png");
    plot::outcome_bars(&png, "t", &groups).unwrap();
    check_png(&png);
}

// ---------------------------------------------------------------------------------------
// The trajectory frame: north up, east right, equal scales

#[test]
fn trajectory_draws_north_up() {
    // Aircraft 1 flies due north (x grows, y constant). SVG pixel rows grow downwards, so
    // north-up means the blue polyline's y pixels fall along the track while its x pixel stays.
    // The track is found as the full-opacity blue <polyline> with the most points (see
    // `track_polyline`).
    let dir = TempDir::new("north");
    let north = straight_track((0.0, 0.0), 0.0, 8.0, 41);
    let other = straight_track((5.0, 6.0), PI, 4.0, 21);
    let path = dir.path("north.svg");
    plot::trajectory(&path, "north", "", &north, &other, &CONE, 2.0).unwrap();
    let svg = read_svg(&path);
    let line = track_polyline(&svg, BLUE);
    assert_eq!(line.len(), north.len());
    assert!(
        line.windows(2).all(|w| w[1].1 <= w[0].1),
        "y pixels must not grow along a northbound track: {line:?}"
    );
    assert!(
        line[0].1 - line[line.len() - 1].1 > 200,
        "track too short on screen: {line:?}"
    );
    assert!(
        line.iter().all(|p| (p.0 - line[0].0).abs() <= 1),
        "x pixel drifts: {line:?}"
    );
}

#[test]
fn trajectory_draws_east_right_on_equal_scales() {
    // Aircraft 1 flies 20 m north and aircraft 2 20 m east from the same start. East must go
    // right (red x pixels grow), and equal scales make both lines equally long on screen.
    let dir = TempDir::new("east");
    let north = straight_track((0.0, 0.0), 0.0, 8.0, 9);
    let east = straight_track((0.0, 0.0), PI / 2.0, 8.0, 9);
    for file in ["east.svg", "east.png"] {
        plot::trajectory(&dir.path(file), "east", "", &north, &east, &CONE, 0.0).unwrap();
    }
    let svg = read_svg(&dir.path("east.svg"));
    let blue = track_polyline(&svg, BLUE);
    let red = track_polyline(&svg, RED);
    assert!(
        red.windows(2).all(|w| w[1].0 >= w[0].0),
        "east is not right: {red:?}"
    );
    assert!(
        red.iter().all(|p| (p.1 - red[0].1).abs() <= 1),
        "y pixel drifts: {red:?}"
    );
    let north_px = blue[0].1 - blue[blue.len() - 1].1;
    let east_px = red[red.len() - 1].0 - red[0].0;
    assert!(north_px > 100 && east_px > 100, "{north_px} {east_px}");
    assert!(
        (north_px - east_px).abs() <= 2,
        "unequal scales: 20 m north is {north_px} px, 20 m east is {east_px} px"
    );
    // Same start, so both lines start at the same pixel.
    assert!((blue[0].0 - red[0].0).abs() <= 1 && (blue[0].1 - red[0].1).abs() <= 1);
    check_png(&dir.path("east.png"));
}

#[test]
fn degenerate_tracks_give_a_plot() {
    let dir = TempDir::new("degenerate");
    let one = [TrackPoint {
        t: 0.0,
        x: 0.0,
        y: 0.0,
        heading: 0.0,
    }];
    let same = [TrackPoint {
        t: 0.0,
        x: 0.0,
        y: 0.0,
        heading: PI,
    }];
    let point_cone = WinCone {
        d_min: 0.0,
        d_max: 0.0,
        bearing_max: 0.0,
    };
    let far = [
        TrackPoint {
            t: 0.0,
            x: -1e11,
            y: 1e11,
            heading: 7.0,
        },
        TrackPoint {
            t: 0.0,
            x: 1e11,
            y: -1e11,
            heading: -7.0,
        },
    ];
    for (i, (a, b, cone)) in [
        (&one[..], &same[..], CONE),
        (&one[..], &same[..], point_cone),
        (&far[..], &one[..], CONE),
    ]
    .into_iter()
    .enumerate()
    {
        for ext in ["svg", "png"] {
            let path = dir.path(&format!("d{i}.{ext}"));
            plot::trajectory(&path, "", "", a, b, &cone, 1.0).unwrap();
            assert!(std::fs::metadata(&path).unwrap().len() > 1000);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Errors, never panics

#[test]
fn bad_extensions_are_errors() {
    let dir = TempDir::new("badext");
    let groups = bars_example();
    let (t1, t2) = engagement();
    let (x, series) = budget_sweep();
    let (labels, cells) = tactics();
    for name in ["plot.jpg", "plot", "plot.svg.txt", "plot."] {
        let path = dir.path(name);
        expect_err(plot::outcome_bars(&path, "t", &groups), ".svg or .png");
        expect_err(
            plot::trajectory(&path, "t", "", &t1, &t2, &CONE, 4.0),
            ".svg or .png",
        );
        expect_err(
            plot::sweep(&path, "t", "x", "y", &x, &series, true),
            ".svg or .png",
        );
        expect_err(
            plot::cross_table(&path, "t", &labels, &cells),
            ".svg or .png",
        );
        assert!(!path.exists(), "{name} was written");
    }
}

#[test]
fn nan_inputs_are_errors() {
    let dir = TempDir::new("nan");
    let svg = dir.path("p.svg");
    let png = dir.path("p.png");
    for path in [&svg, &png] {
        let mut groups = bars_example();
        groups[1].p_w2 = f64::NAN;
        let msg = expect_err(plot::outcome_bars(path, "t", &groups), "NaN");
        assert!(msg.contains("P_w2") && msg.contains("Case II"), "{msg}");
        let mut groups = bars_example();
        groups[0].ci_d[1] = f64::INFINITY;
        expect_err(plot::outcome_bars(path, "t", &groups), "P_d");

        let (t1, mut t2) = engagement();
        t2[10].x = f64::NAN;
        let msg = expect_err(plot::trajectory(path, "t", "", &t1, &t2, &CONE, 4.0), "NaN");
        assert!(
            msg.contains("point 10") && msg.contains("aircraft 2"),
            "{msg}"
        );
        let (mut t1, t2) = engagement();
        t1[3].heading = f64::NEG_INFINITY;
        expect_err(
            plot::trajectory(path, "t", "", &t1, &t2, &CONE, 4.0),
            "heading",
        );
        let (t1, t2) = engagement();
        let nan_cone = WinCone {
            d_max: f64::NAN,
            ..CONE
        };
        expect_err(
            plot::trajectory(path, "t", "", &t1, &t2, &nan_cone, 4.0),
            "d_max",
        );
        expect_err(
            plot::trajectory(path, "t", "", &t1, &t2, &CONE, f64::NAN),
            "stamp_every",
        );

        let (mut x, series) = budget_sweep();
        x[2] = f64::NAN;
        expect_err(plot::sweep(path, "t", "x", "y", &x, &series, false), "x[2]");
        let (x, mut series) = budget_sweep();
        series[1].hi[4] = f64::NAN;
        let msg = expect_err(plot::sweep(path, "t", "x", "y", &x, &series, true), "NaN");
        assert!(msg.contains("hi[4]") && msg.contains("P_w2"), "{msg}");

        let (labels, mut cells) = tactics();
        cells[2][1].2 = f64::NAN;
        let msg = expect_err(plot::cross_table(path, "t", &labels, &cells), "NaN");
        assert!(
            msg.contains("pure-pursuit") && msg.contains("smcts-m"),
            "{msg}"
        );
        assert!(!path.exists());
    }
}

#[test]
fn empty_inputs_are_errors() {
    let dir = TempDir::new("empty");
    let path = dir.path("p.svg");
    let (t1, t2) = engagement();
    let (x, series) = budget_sweep();
    expect_err(plot::outcome_bars(&path, "t", &[]), "no groups");
    expect_err(
        plot::trajectory(&path, "t", "", &[], &t2, &CONE, 4.0),
        "aircraft 1 is empty",
    );
    expect_err(
        plot::trajectory(&path, "t", "", &t1, &[], &CONE, 4.0),
        "aircraft 2 is empty",
    );
    expect_err(
        plot::sweep(&path, "t", "x", "y", &[], &series, false),
        "no x values",
    );
    expect_err(
        plot::sweep(&path, "t", "x", "y", &x, &[], false),
        "no series",
    );
    expect_err(plot::cross_table(&path, "t", &[], &[]), "no tactics");
    assert!(!path.exists());
}

#[test]
fn inconsistent_inputs_are_errors() {
    let dir = TempDir::new("inconsistent");
    let path = dir.path("p.svg");

    let mut groups = bars_example();
    groups[2].p_w1 = 1.5;
    expect_err(plot::outcome_bars(&path, "t", &groups), "outside [0, 1]");

    let (t1, mut t2) = engagement();
    t2[5].t = -1.0;
    expect_err(
        plot::trajectory(&path, "t", "", &t1, &t2, &CONE, 4.0),
        "time goes back",
    );
    let (t1, t2) = engagement();
    let degrees = WinCone {
        bearing_max: 30.0,
        ..CONE
    };
    expect_err(
        plot::trajectory(&path, "t", "", &t1, &t2, &degrees, 4.0),
        "radians",
    );
    let inside_out = WinCone {
        d_min: 3.0,
        d_max: 1.0,
        ..CONE
    };
    expect_err(
        plot::trajectory(&path, "t", "", &t1, &t2, &inside_out, 4.0),
        "d_min <= d_max",
    );
    expect_err(
        plot::trajectory(&path, "t", "", &t1, &t2, &CONE, 1e-9),
        "time stamps",
    );
    let huge = [TrackPoint {
        t: 0.0,
        x: 1e300,
        y: 0.0,
        heading: 0.0,
    }];
    expect_err(
        plot::trajectory(&path, "t", "", &huge, &t2, &CONE, 4.0),
        "beyond",
    );

    let (x, mut series) = budget_sweep();
    series[0].lo.pop();
    expect_err(
        plot::sweep(&path, "t", "x", "y", &x, &series, false),
        "6 lo values for 7",
    );
    let (mut x, series) = budget_sweep();
    x[0] = 0.0;
    expect_err(
        plot::sweep(&path, "t", "x", "y", &x, &series, true),
        "log-scale",
    );

    let (labels, mut cells) = tactics();
    cells[3].pop();
    expect_err(plot::cross_table(&path, "t", &labels, &cells), "row 3");
    let (labels, mut cells) = tactics();
    cells.pop();
    expect_err(plot::cross_table(&path, "t", &labels, &cells), "3 rows");
    assert!(!path.exists());
}

#[test]
fn unwritable_paths_are_errors() {
    let dir = TempDir::new("unwritable");
    let groups = bars_example();
    for name in ["missing/p.svg", "missing/p.png"] {
        expect_err(
            plot::outcome_bars(&dir.path(name), "t", &groups),
            "cannot write",
        );
    }
}

#[test]
fn odd_but_valid_inputs_never_panic() {
    let dir = TempDir::new("odd");
    let weird = [0.0, -0.0, 1.0, 1e-300, 1e-9, 0.5, 1.0 - 1e-12];
    let one_x = [3.0];
    let same_x = [5.0, 5.0, 5.0];
    for ext in ["svg", "png"] {
        let path = dir.path(&format!("odd.{ext}"));
        // Single points, repeated x, log axes inside one decade, values at the edges.
        for (x, log) in [(&one_x[..], false), (&one_x[..], true), (&same_x[..], true)] {
            let s = Series {
                label: String::new(),
                y: vec![weird[x.len()]; x.len()],
                lo: vec![0.0; x.len()],
                hi: vec![1.0; x.len()],
            };
            plot::sweep(&path, "", "", "", x, &[s], log).unwrap();
        }
        let x = [20.0, 30.0, 60.0];
        let s = Series {
            label: "s".into(),
            y: vec![-0.5, 0.2, 1.7],
            lo: vec![-0.6; 3],
            hi: vec![2.0; 3],
        };
        plot::sweep(&path, "beyond [0, 1]", "x", "y", &x, &[s], true).unwrap();
        // Many series wrap the legend instead of running off the figure.
        let many: Vec<Series> = (0..30)
            .map(|k| Series {
                label: format!("series number {k}"),
                y: vec![k as f64 / 30.0; 3],
                lo: vec![0.0; 3],
                hi: vec![1.0; 3],
            })
            .collect();
        plot::sweep(&path, "many", "x", "y", &x, &many, false).unwrap();

        let groups: Vec<OutcomeBars> = weird
            .iter()
            .map(|&p| OutcomeBars {
                label: "<&\"odd\">\n".into(),
                p_w1: p,
                p_w2: 1.0 - p,
                p_d: 0.0,
                ci_w1: [1.0, 0.0],
                ci_w2: [0.0, 1.0],
                ci_d: [0.0, 0.0],
                games: u64::MAX,
            })
            .collect();
        plot::outcome_bars(&path, &"a very long title ".repeat(30), &groups).unwrap();

        let labels = vec!["x".repeat(80)];
        plot::cross_table(&path, "", &labels, &[vec![(1.0, 0.0, 0.0)]]).unwrap();
    }
}

// ---------------------------------------------------------------------------------------
// Fonts

const CHILD_ENV: &str = "DOGFIGHT_PLOT_TEST_CHILD";

/// Runs in a child process (the font is registered once per process): with DOGFIGHT_FONT
/// pointing at something that is not a readable font, PNG output fails with the font message
/// and SVG output still works.
#[test]
fn png_needs_a_font_svg_does_not() {
    if let Some(expected) = std::env::var_os(CHILD_ENV) {
        let dir = TempDir::new("nofont");
        let groups = bars_example();
        let png = dir.path("p.png");
        expect_err(
            plot::outcome_bars(&png, "t", &groups),
            expected.to_str().unwrap(),
        );
        assert!(!png.exists());
        let svg = dir.path("p.svg");
        plot::outcome_bars(&svg, "No font here", &groups).unwrap();
        assert_contains(
            &read_svg(&svg),
            &["No font here", "P_d (draw)", "n = 1,000"],
        );
        let (t1, t2) = engagement();
        plot::trajectory(&svg, "t", "s", &t1, &t2, &CONE, 4.0).unwrap();
        let (labels, cells) = tactics();
        plot::cross_table(&svg, "t", &labels, &cells).unwrap();
        return;
    }
    let dir = TempDir::new("nofont-parent");
    let not_a_font = dir.path("not-a-font.ttf");
    std::fs::write(&not_a_font, b"definitely not a font").unwrap();
    let cases = [
        (dir.path("missing.ttf"), "cannot be read"),
        (not_a_font, "is not a TrueType or OpenType font"),
    ];
    for (font, expected) in cases {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "plot::png_needs_a_font_svg_does_not",
                "--test-threads=1",
            ])
            .env(CHILD_ENV, expected)
            .env("DOGFIGHT_FONT", &font)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && stdout.contains("1 passed"),
            "child with DOGFIGHT_FONT={} failed:\n{stdout}\n{}",
            font.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

// ---------------------------------------------------------------------------------------
// Examples to look at

#[test]
fn example_plots_to_artifacts() {
    let out = artifacts();
    for ext in ["svg", "png"] {
        let p = |name: &str| out.join(format!("{name}.{ext}"));
        plot::outcome_bars(
            &p("outcome_bars"),
            "Outcome probabilities, cases I-IV",
            &bars_example(),
        )
        .unwrap();
        let (t1, t2) = engagement();
        plot::trajectory(
            &p("trajectory"),
            "Case II: SMCTS-M (1) vs MG (2)",
            "aircraft 1 wins at t = 16.15 s",
            &t1,
            &t2,
            &CONE,
            2.0,
        )
        .unwrap();
        let (x, series) = budget_sweep();
        plot::sweep(
            &p("sweep_budget"),
            "Outcomes vs tree budget",
            "M_tree (nodes)",
            "probability",
            &x,
            &series,
            true,
        )
        .unwrap();
        let roll: Vec<f64> = (0..=8).map(|i| 11.25 + 5.625 * i as f64).collect();
        let w1: Vec<f64> = roll.iter().map(|r| 0.75 - 0.01 * (r - 11.25)).collect();
        let s = Series {
            label: "P_w1".into(),
            lo: w1.iter().map(|p| p - 0.08).collect(),
            hi: w1.iter().map(|p| p + 0.08).collect(),
            y: w1,
        };
        plot::sweep(
            &p("sweep_roll_rate"),
            "P_w1 vs aircraft 2's roll rate",
            "roll rate of aircraft 2 (deg/s)",
            "P_w1",
            &roll,
            &[s],
            false,
        )
        .unwrap();
        let (labels, cells) = tactics();
        plot::cross_table(&p("cross_table"), "Round robin of tactics", &labels, &cells).unwrap();
        let (curves, published) = nash_conv_curves();
        plot::convergence(
            &p("convergence"),
            "biased RPS: NashConv vs iterations",
            "iterations",
            "NashConv",
            &curves,
            &published,
        )
        .unwrap();
    }
    for name in [
        "outcome_bars",
        "trajectory",
        "sweep_budget",
        "sweep_roll_rate",
        "cross_table",
        "convergence",
    ] {
        read_svg(&out.join(format!("{name}.svg")));
        check_png(&out.join(format!("{name}.png")));
    }
}
