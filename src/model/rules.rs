//! Rules of the engagement: win sets, when they are checked, and the rewards.
//!
//! * Win set of aircraft `i` (Eq. 6): `d_min < d_i < d_max`, `phi_i < phi_max`,
//!   `psi_i < psi_max` (0.1 m, 3 m, 60 deg, 30 deg in Table 1). Tested on cosines:
//!   `psi < psi_max` iff `cos psi > cos psi_max` because arccos is decreasing.
//! * The two win sets cannot both hold when `psi_max + phi_max <= pi` (since
//!   `psi_2 = pi - phi_1`); validation enforces it on the computed cosines, so it holds in
//!   floating point too and a state never has two winners.
//! * Terminal reward `R_i` (Eq. 7): +1 if `i` has won, -1 if the other has, else 0.
//! * Shaping term (Eq. 9), exactly as printed:
//!   `Rbar_i = 1/2 - 1/2 [1 - (1 - phi_i/pi) - (1 - psi_i/pi)] exp(-|d_i - d_nom| / r_d)`,
//!   so `Rbar_1 + Rbar_2 = 1`; shaped reward `R^s_i = w R_i + (1 - w) Rbar_i` (Eq. 8),
//!   with `R^s_1 + R^s_2 = 1 - w`: the game is constant-sum.
//! * Playout value (Eq. 10): `sum_{k=0}^{K_sim-1} gamma^k R^s_i(s(k))`, a terminal state
//!   absorbing (it keeps paying its reward for the remaining steps), and its normalised
//!   form in [0, 1] for the bandit policies (docs/model.md, "Rewards").

use core::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Range, Result};
// The playout discount is the generic engine's; its public path stays here too.
use crate::engine::game::Player;
pub use crate::engine::search::{Discount, normalise_mean};
use crate::model::geometry::{Relative, RelativeCos};

/// Largest distance accepted in a rule (win-set ranges, shaping), m: ten times the
/// largest start position, so every rule still bites somewhere on the map.
pub const MAX_DISTANCE: f64 = 1.0e7;

/// Smallest shaping range scale `r_d` accepted, m: the shaping term divides a range by
/// it.
pub const MIN_RANGE_SCALE: f64 = 1.0e-6;

/// Parameters of the win set `T_i`, shared by both aircraft.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct WinSet {
    /// Lower range limit `d_min`, m (strict).
    pub d_min: f64,
    /// Upper range limit `d_max`, m (strict).
    pub d_max: f64,
    /// Bearing limit `psi_max`, rad.
    pub bearing_max: f64,
    /// Angle-off limit `phi_max`, rad.
    pub angle_off_max: f64,
}

impl WinSet {
    /// Table 1: 0.1 m, 3 m, 30 deg, 60 deg.
    pub const PAPER: WinSet = WinSet {
        d_min: 0.1,
        d_max: 3.0,
        bearing_max: 30f64.to_radians(),
        angle_off_max: 60f64.to_radians(),
    };

    /// Allowed range limits `d_min` (and, above `d_min`, `d_max`), m.
    pub const DISTANCE: Range = Range::closed(0.0, MAX_DISTANCE);
    /// Allowed angle limits `psi_max`, `phi_max`, rad (together at most pi).
    pub const ANGLE: Range = Range::open_closed(0.0, PI);

    /// Checks ranges and ordering; the error names the field.
    pub fn validate(&self) -> Result<()> {
        Self::DISTANCE.check("d_min", self.d_min)?;
        Self::DISTANCE
            .above(self.d_min)
            .check("d_max", self.d_max)?;
        Self::ANGLE.check_angle("bearing_max", self.bearing_max, false)?;
        Self::ANGLE.check_angle("angle_off_max", self.angle_off_max, false)?;
        if libm::cos(self.bearing_max) + libm::cos(self.angle_off_max) < 0.0 {
            return Err(Error::Inconsistent {
                field: "bearing_max + angle_off_max".into(),
                rule: format!(
                    "must be <= pi so that the two win sets cannot both hold (got {} rad)",
                    self.bearing_max + self.angle_off_max
                ),
            });
        }
        Ok(())
    }

    /// The win test in cosine form, precomputed.
    pub fn test(&self) -> WinTest {
        WinTest {
            d_min: self.d_min,
            d_max: self.d_max,
            cos_bearing_max: libm::cos(self.bearing_max),
            cos_angle_off_max: libm::cos(self.angle_off_max),
        }
    }
}

impl Default for WinSet {
    fn default() -> Self {
        WinSet::PAPER
    }
}

/// A win set with its angle limits as cosines, ready for the inner loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinTest {
    /// `d_min`, m.
    pub d_min: f64,
    /// `d_max`, m.
    pub d_max: f64,
    /// cos(psi_max).
    pub cos_bearing_max: f64,
    /// cos(phi_max).
    pub cos_angle_off_max: f64,
}

impl WinTest {
    /// Is the aircraft with this relative geometry in its win set?
    #[inline]
    pub fn contains(&self, r: &RelativeCos) -> bool {
        r.range > self.d_min
            && r.range < self.d_max
            && r.cos_bearing > self.cos_bearing_max
            && r.cos_angle_off > self.cos_angle_off_max
    }
}

/// When the win sets are checked.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum TerminalCheck {
    /// After every integration substep (default: a pass through the zone counts).
    #[default]
    Substep,
    /// Only between maneuvers, as the paper's game states are (docs/model.md, "Win sets and when they are checked").
    Decision,
}

impl core::str::FromStr for TerminalCheck {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "substep" => Ok(TerminalCheck::Substep),
            "decision" => Ok(TerminalCheck::Decision),
            _ => Err(Error::parse("check", s, "substep or decision")),
        }
    }
}

/// Reward-shaping parameters of Eqs. 8-9 (McGrew et al.'s shaping).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct Shaping {
    /// Weight `w` of the terminal reward, in [0, 1].
    pub weight: f64,
    /// Nominal range `d_nom`, m (>= 0).
    pub d_nom: f64,
    /// Range scale `r_d`, m (> 0).
    pub r_d: f64,
}

impl Shaping {
    /// Table 1 and Section 6: w = 0.5, d_nom = 2 m, r_d = 18 m.
    pub const PAPER: Shaping = Shaping {
        weight: 0.5,
        d_nom: 2.0,
        r_d: 18.0,
    };

    /// Allowed terminal-reward weights `w`.
    pub const WEIGHT: Range = Range::closed(0.0, 1.0);
    /// Allowed nominal ranges `d_nom`, m.
    pub const D_NOM: Range = Range::closed(0.0, MAX_DISTANCE);
    /// Allowed range scales `r_d`, m.
    pub const R_D: Range = Range::closed(MIN_RANGE_SCALE, MAX_DISTANCE);

    /// Checks ranges; the error names the field.
    pub fn validate(&self) -> Result<()> {
        Self::WEIGHT.check("weight", self.weight)?;
        Self::D_NOM.check("d_nom", self.d_nom)?;
        Self::R_D.check("r_d", self.r_d)?;
        Ok(())
    }

    /// Bounds of the shaped reward `R^s`: `[-w, 1]` (R in {-1, 0, 1}, Rbar in [0, 1]).
    pub fn bounds(&self) -> (f64, f64) {
        (-self.weight, 1.0)
    }
}

impl Default for Shaping {
    fn default() -> Self {
        Shaping::PAPER
    }
}

/// Everything about the engagement that is not an aircraft: win set, check mode, shaping.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct Rules {
    /// The win set (shared by both aircraft).
    pub win_set: WinSet,
    /// When the win sets are checked.
    pub check: TerminalCheck,
    /// Reward shaping.
    pub shaping: Shaping,
}

impl Rules {
    /// The paper's rules with the project's default check (after every substep).
    pub const PAPER: Rules = Rules {
        win_set: WinSet::PAPER,
        check: TerminalCheck::Substep,
        shaping: Shaping::PAPER,
    };

    /// Checks every part; the error names the field as `win_set.d_max` etc.
    pub fn validate(&self) -> Result<()> {
        self.win_set.validate().map_err(|e| e.within("win_set"))?;
        self.shaping.validate().map_err(|e| e.within("shaping"))?;
        Ok(())
    }
}

/// Where an engagement stands: still on, or won by one aircraft.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Status {
    /// Neither aircraft is (or has been) in its win set.
    #[default]
    Ongoing,
    /// This aircraft reached its win set; the state is terminal.
    Won(Player),
}

impl Status {
    /// True once someone has won.
    pub fn is_terminal(self) -> bool {
        matches!(self, Status::Won(_))
    }
}

/// Terminal reward `R_i` (Eq. 7): +1 won, -1 lost, 0 otherwise.
#[inline]
pub fn terminal_reward(status: Status, player: Player) -> f64 {
    match status {
        Status::Ongoing => 0.0,
        Status::Won(w) if w == player => 1.0,
        Status::Won(_) => -1.0,
    }
}

/// Shaping term `Rbar_i` (Eq. 9) from aircraft `i`'s angles and range, as printed.
#[inline]
pub fn shaping_term(rel: &Relative, s: &Shaping) -> f64 {
    let bracket = 1.0 - (1.0 - rel.angle_off / PI) - (1.0 - rel.bearing / PI);
    0.5 - 0.5 * bracket * libm::exp(-(rel.range - s.d_nom).abs() / s.r_d)
}

/// Shaped reward `R^s_i = w R_i + (1 - w) Rbar_i` (Eq. 8).
#[inline]
pub fn shaped_reward(status: Status, player: Player, rel: &Relative, s: &Shaping) -> f64 {
    s.weight * terminal_reward(status, player) + (1.0 - s.weight) * shaping_term(rel, s)
}
