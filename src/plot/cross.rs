//! A round-robin cross-table of tactics.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::*;

pub(super) struct CrossFigure<'a> {
    pub(super) header: Header<'a>,
    pub(super) labels: &'a [String],
    pub(super) cells: &'a [Vec<(f64, f64, f64)>],
    pub(super) layout: CrossLayout,
}

pub(super) struct CrossLayout {
    pub(super) header_h: i32,
    pub(super) cell_w: i32,
    pub(super) cell_h: i32,
    pub(super) grid_x0: i32,
    pub(super) grid_y0: i32,
    pub(super) width: u32,
    pub(super) height: u32,
}

pub(super) const CELL_H: i32 = 72;
pub(super) const LABEL_PX: f64 = 16.0;
pub(super) const NOTE: &str = "score = P_w1 \u{2212} P_w2 of the row tactic flying aircraft 1; \
                    W / L / D = row wins / column wins / draws";
pub(super) const SCALE_LABELS: [&str; 3] = ["+1 row wins", "0 even", "\u{2212}1 column wins"];

/// Diverging blue-white-red for a score in [-1, 1]: blue where the row (aircraft 1) wins.
pub(super) fn score_colour(score: f64) -> RGBColor {
    let s = score.clamp(-1.0, 1.0);
    let (target, f) = if s >= 0.0 { (AC1, s) } else { (AC2, -s) };
    let mix = |c: u8| (255.0 + (f64::from(c) - 255.0) * f).round() as u8;
    RGBColor(mix(target.0), mix(target.1), mix(target.2))
}

pub(super) fn is_dark(c: RGBColor) -> bool {
    0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2) < 140.0
}

pub(super) fn fmt_score(s: f64) -> String {
    let s = (s * 100.0).round() / 100.0;
    // Rounding -0.001 gives -0.0, which would print as "-0.00".
    let s = if s == 0.0 { 0.0 } else { s };
    format!("{s:+.2}")
}

pub(super) fn pct(p: f64) -> String {
    format!("{:.0}%", p * 100.0)
}

impl<'a> CrossFigure<'a> {
    pub(super) fn new(
        title: &'a str,
        labels: &'a [String],
        cells: &'a [Vec<(f64, f64, f64)>],
    ) -> Self {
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
