//! An engagement's two tracks with time stamps and win cones (the paper's Figure 4).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::*;

pub(super) struct TrajectoryFigure<'a> {
    pub(super) header: Header<'a>,
    pub(super) tracks: [&'a [TrackPoint]; 2],
    pub(super) cone: WinCone,
    pub(super) stamp_every: f64,
}

pub(super) const TRAJ_W: u32 = 800;
pub(super) const STAMP_PX: f64 = 14.0;
pub(super) const TRAJ_BODY_H: u32 = 700;

/// Where a track is at time `t` (linear between points) and which way it is going there.
pub(super) fn track_at(track: &[TrackPoint], t: f64) -> (f64, f64, f64) {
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
pub(super) fn cone_points(cone: &WinCone, x: f64, y: f64, heading: f64) -> Vec<(f64, f64)> {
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
    pub(super) fn new(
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
    pub(super) fn bounds(&self) -> (f64, f64, f64, f64) {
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
