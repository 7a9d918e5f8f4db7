//! Relative geometry of the two aircraft (Section 4, Fig. 3).
//!
//! For aircraft `i`, the line of sight `d_i` points from `i` to the other aircraft.
//! The bearing `psi_i` (antenna-train angle) is the angle between `d_i` and `i`'s own
//! velocity; the angle-off `phi_i` (aspect) is the angle between `d_i` and the other's
//! velocity. Both lie in `[0, pi]` (clamped arccos). Since `d_2 = -d_1`,
//! `psi_1 + phi_2 = pi` and `psi_2 + phi_1 = pi`.
//!
//! At `d = 0` the angles are undefined; both are taken as `pi/2` (cosine 0), the neutral
//! value: it gives each aircraft the same shaped reward, and `d = 0` is never inside a
//! win set because `d_min >= 0` is a strict lower bound.

use serde::{Deserialize, Serialize};

use crate::model::aircraft::AircraftState;

/// Bearing, angle-off and range of one aircraft relative to the other.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Relative {
    /// Bearing `psi`, rad in [0, pi]: how far the target is off my nose.
    pub bearing: f64,
    /// Angle-off `phi`, rad in [0, pi]: how far the target's tail is from pointing at me.
    pub angle_off: f64,
    /// Range `d`, m.
    pub range: f64,
}

/// The cosines of bearing and angle-off with the range: all a win test needs
/// (no arccos in the inner loop).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelativeCos {
    /// cos(psi).
    pub cos_bearing: f64,
    /// cos(phi).
    pub cos_angle_off: f64,
    /// Range `d`, m.
    pub range: f64,
}

/// Cosines and range of `own` relative to `other`.
#[inline]
pub fn relative_cos(own: &AircraftState, other: &AircraftState) -> RelativeCos {
    let (ux, uy) = own.direction();
    let (wx, wy) = other.direction();
    relative_cos_dirs(own.x, own.y, ux, uy, other.x, other.y, wx, wy)
}

/// [`relative_cos`] from positions and unit velocity directions already at hand.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn relative_cos_dirs(
    x1: f64,
    y1: f64,
    ux: f64,
    uy: f64,
    x2: f64,
    y2: f64,
    wx: f64,
    wy: f64,
) -> RelativeCos {
    let dx = x2 - x1;
    let dy = y2 - y1;
    let range = (dx * dx + dy * dy).sqrt();
    if range == 0.0 {
        return RelativeCos {
            cos_bearing: 0.0,
            cos_angle_off: 0.0,
            range,
        };
    }
    RelativeCos {
        cos_bearing: ((dx * ux + dy * uy) / range).clamp(-1.0, 1.0),
        cos_angle_off: ((dx * wx + dy * wy) / range).clamp(-1.0, 1.0),
        range,
    }
}

impl RelativeCos {
    /// The angles themselves (clamped arccos).
    pub fn angles(&self) -> Relative {
        Relative {
            bearing: libm::acos(self.cos_bearing),
            angle_off: libm::acos(self.cos_angle_off),
            range: self.range,
        }
    }
}

/// Bearing, angle-off and range of `own` relative to `other`.
pub fn relative(own: &AircraftState, other: &AircraftState) -> Relative {
    relative_cos(own, other).angles()
}
