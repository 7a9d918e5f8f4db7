//! Palette, sizes and limits shared by every figure.

use plotters::prelude::*;

use super::*;

pub(super) const AC1: RGBColor = RGBColor(31, 90, 180);
pub(super) const AC2: RGBColor = RGBColor(200, 35, 35);
pub(super) const DRAW: RGBColor = RGBColor(150, 150, 150);
pub(super) const INK: RGBColor = RGBColor(25, 25, 25);
pub(super) const MUTED: RGBColor = RGBColor(85, 85, 85);
pub(super) const GRID: RGBColor = RGBColor(224, 224, 224);
pub(super) const SERIES_COLOURS: [RGBColor; 8] = [
    AC1,
    AC2,
    RGBColor(120, 120, 120),
    RGBColor(0, 135, 70),
    RGBColor(230, 120, 0),
    RGBColor(120, 60, 165),
    RGBColor(140, 85, 40),
    RGBColor(0, 140, 150),
];
pub(super) const SERIES_MARKERS: [Marker; 4] = [
    Marker::Circle,
    Marker::Triangle,
    Marker::Square,
    Marker::Diamond,
];

pub(super) const FAMILY: &str = "sans-serif";
pub(super) const TITLE_PX: f64 = 26.0;
pub(super) const SUBTITLE_PX: f64 = 18.0;
pub(super) const LEGEND_PX: f64 = 17.0;
pub(super) const TICK_PX: f64 = 16.0;
pub(super) const DESC_PX: f64 = 18.0;

/// Keeps allocations bounded (a PNG is 3 bytes per pixel) whatever the number of labels.
pub(super) const MAX_SIDE: u32 = 8000;
/// Slack for probabilities computed in floating point (e.g. 1 - p - q).
pub(super) const TOL: f64 = 1e-9;
/// Coordinates beyond this make spans overflow; no engagement is that large.
pub(super) const MAX_COORD: f64 = 1e12;
pub(super) const MAX_STAMPS: f64 = 2000.0;
pub(super) const MAX_ITEMS: usize = 200;
