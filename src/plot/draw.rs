//! Drawing helpers: text, numbers, axes and ticks, markers, legends, headers.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::*;

pub(super) fn font(size: f64, bold: bool) -> FontDesc<'static> {
    let style = if bold {
        FontStyle::Bold
    } else {
        FontStyle::Normal
    };
    (FAMILY, size, style).into_font()
}

pub(super) fn style(
    size: f64,
    colour: RGBColor,
    bold: bool,
    h: HPos,
    v: VPos,
) -> TextStyle<'static> {
    font(size, bold).color(&colour).pos(Pos::new(h, v))
}

/// Pixel width of `s`; without a registered font (SVG on a machine without DejaVu) an
/// estimate that errs on the wide side, so that nothing overlaps.
pub(super) fn text_width(s: &str, size: f64, bold: bool) -> i32 {
    match font(size, bold).box_size(s) {
        Ok((w, _)) => i32::try_from(w).unwrap_or(i32::MAX),
        Err(_) => (s.chars().count() as f64 * size * 0.58).ceil() as i32,
    }
}

/// The largest size up to `size` at which `s` fits in `max_w` pixels.
pub(super) fn fit(s: &str, size: f64, bold: bool, max_w: i32) -> f64 {
    let w = text_width(s, size, bold);
    if w <= max_w || w <= 0 {
        size
    } else {
        (size * f64::from(max_w.max(1)) / f64::from(w)).max(9.0)
    }
}

pub(super) fn put<DB: DrawingBackend>(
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

pub(super) use crate::play::explain::group_digits;

/// A short label for an axis tick or a time stamp: no float noise, thousands grouped.
pub(super) fn fmt_num(v: f64) -> String {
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
pub(super) fn fmt_tick(v: f64, step: f64) -> String {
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
pub(super) fn nice_step(raw: f64) -> f64 {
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
pub(super) fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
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
pub(super) fn linear_ticks(lo: f64, hi: f64, n: f64) -> Vec<f64> {
    ticks(lo, hi, nice_step((hi - lo) / n))
}

/// Ticks for a log axis drawn in log10 space: 1-2-5 per decade over short ranges, whole
/// decades (thinned) over long ones.
pub(super) fn log_ticks(lo10: f64, hi10: f64) -> Vec<f64> {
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
        out = value_ticks_in_log(lo10, hi10, 4.0);
    }
    out
}

/// About `n` plain ticks in value space across a log axis's `[lo10, hi10]` (in log10).
pub(super) fn value_ticks_in_log(lo10: f64, hi10: f64, n: f64) -> Vec<f64> {
    linear_ticks(10f64.powf(lo10), 10f64.powf(hi10), n)
        .into_iter()
        .filter(|v| *v > 0.0)
        .map(f64::log10)
        .collect()
}

/// A linear axis with exactly the given ticks. plotters' own `WithKeyPoints` over `f64`
/// cannot take a mesh (no value formatter), and its automatic ticks cannot share one step
/// between the two axes of the trajectory plot.
#[derive(Debug, Clone)]
pub(super) struct Axis {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) ticks: Vec<f64>,
}

impl Axis {
    pub(super) fn new(lo: f64, hi: f64, ticks: Vec<f64>) -> Self {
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

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Marker {
    Circle,
    Triangle,
    Square,
    Diamond,
}

#[derive(Debug, Clone, Copy)]
pub(super) enum Swatch {
    Bar(RGBColor),
    Whisker,
    Line(RGBColor, Option<Marker>),
    Start,
    Heading,
    Cone,
    Published,
}

pub(super) struct LegendItem {
    pub(super) swatch: Swatch,
    pub(super) label: String,
}

pub(super) const SWATCH_W: i32 = 32;
pub(super) const LEGEND_GAP: i32 = 22;
pub(super) const LEGEND_ROW_H: i32 = 26;

pub(super) fn draw_marker<DB: DrawingBackend>(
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

/// A published figure: a black ring with a cross, unlike every series' filled marker.
pub(super) fn published_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
) -> Result<(), String> {
    area.draw(&Circle::new((x, y), 8, INK.stroke_width(2)))
        .map_err(draw_err)?;
    for line in [vec![(x - 8, y), (x + 8, y)], vec![(x, y - 8), (x, y + 8)]] {
        area.draw(&PathElement::new(line, INK.stroke_width(2)))
            .map_err(draw_err)?;
    }
    Ok(())
}

pub(super) fn start_marker<DB: DrawingBackend>(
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
pub(super) fn heading_marker<DB: DrawingBackend>(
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
pub(super) fn pixel_path(points: impl Iterator<Item = (i32, i32)>) -> Vec<(i32, i32)> {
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
pub(super) fn thick_line<DB: DrawingBackend>(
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

pub(super) fn whisker<DB: DrawingBackend>(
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

pub(super) fn draw_swatch<DB: DrawingBackend>(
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
        Swatch::Published => published_marker(area, mid),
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
pub(super) struct Header<'a> {
    pub(super) title: &'a str,
    pub(super) subtitle: &'a str,
    pub(super) legend: Vec<LegendItem>,
}

impl Header<'_> {
    pub(super) fn item_width(item: &LegendItem) -> i32 {
        SWATCH_W + 8 + text_width(&item.label, LEGEND_PX, false)
    }

    /// Legend rows as lists of item indices, wrapped to fit `width`.
    pub(super) fn rows(&self, width: u32) -> Vec<Vec<usize>> {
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

    pub(super) fn title_size(&self, width: u32) -> f64 {
        fit(self.title, TITLE_PX, true, width as i32 - 40)
    }

    pub(super) fn subtitle_size(&self, width: u32) -> f64 {
        fit(self.subtitle, SUBTITLE_PX, false, width as i32 - 40)
    }

    pub(super) fn height(&self, width: u32) -> u32 {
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
    pub(super) fn draw<DB: DrawingBackend>(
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

pub(super) fn tick_style() -> TextStyle<'static> {
    font(TICK_PX, false).color(&INK)
}

pub(super) fn desc_style() -> TextStyle<'static> {
    font(DESC_PX, false).color(&INK)
}
