//! The outcome bars (the paper's Figures 2-3).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::*;

pub(super) struct BarsFigure<'a> {
    pub(super) header: Header<'a>,
    pub(super) groups: &'a [OutcomeBars],
    pub(super) width: u32,
}

pub(super) const BARS_BODY_H: u32 = 500;
pub(super) const BARS_Y_AREA: i32 = 70;
pub(super) const BARS_X_AREA: i32 = 62;

impl<'a> BarsFigure<'a> {
    pub(super) fn new(title: &'a str, groups: &'a [OutcomeBars]) -> Self {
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

    pub(super) fn games_label(g: &OutcomeBars) -> String {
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
