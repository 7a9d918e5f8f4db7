//! The aircraft model: the paper's Algorithm 2 with Table 1's parameters.
//!
//! Frame: `x` north, `y` east, heading `theta` clockwise from north, so a positive bank
//! turns right (docs/model.md, "Frame and units"). Angles are radians, lengths metres, times seconds.
//! Each maneuver is held for `substeps` integration steps of `dt` (20 x 0.05 s = 1 s in the
//! paper; Algorithm 2's `k <= N_s` would run 21, read as a typo). Per substep, in the
//! paper's order: the bank rolls toward the commanded side and is clamped to
//! `+-bank_max`, the heading turns at the coordinated-turn rate `g/v tan(bank)`, then the
//! position moves along the *new* heading (semi-implicit Euler, exactly as printed).
//! "Hold" keeps the current bank (docs/model.md, "Aircraft"): it is not "fly straight".

use serde::{Deserialize, Serialize};

use crate::error::{Range, Result};

/// Standard gravity used by the coordinated-turn rate, m/s^2 (the paper's g = 9.81).
pub const GRAVITY: f64 = 9.81;

/// Largest substep count accepted per maneuver: a guard against inputs that would
/// make a single step take seconds, not a physical limit.
pub const MAX_SUBSTEPS: u32 = 10_000;

/// Slowest airspeed accepted, m/s: the turn rate `g / v tan(bank)` divides by it, and a
/// millimetre per second is already far below anything that flies.
pub const MIN_SPEED: f64 = 1.0e-3;

/// Shortest integration step accepted, s: a microsecond, far below any use.
pub const MIN_DT: f64 = 1.0e-6;

/// One of the three basic maneuvers, held for one decision period.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Maneuver {
    /// Roll left (bank decreases toward `-bank_max`).
    Left,
    /// Keep the current bank angle (the paper's "straight"; McGrew's "maintain bank").
    Hold,
    /// Roll right (bank increases toward `+bank_max`).
    Right,
}

impl Maneuver {
    /// All maneuvers in action-index order: left = 0, hold = 1, right = 2.
    pub const ALL: [Maneuver; 3] = [Maneuver::Left, Maneuver::Hold, Maneuver::Right];

    /// The maneuver of an action index (0, 1, 2); `None` for any other index.
    pub fn from_index(i: usize) -> Option<Maneuver> {
        Maneuver::ALL.get(i).copied()
    }

    /// The action index: left = 0, hold = 1, right = 2.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The mirror image: left and right swap, hold stays.
    pub fn mirror(self) -> Maneuver {
        match self {
            Maneuver::Left => Maneuver::Right,
            Maneuver::Hold => Maneuver::Hold,
            Maneuver::Right => Maneuver::Left,
        }
    }

    /// One-letter code: `L`, `H`, `R`.
    pub fn letter(self) -> char {
        match self {
            Maneuver::Left => 'L',
            Maneuver::Hold => 'H',
            Maneuver::Right => 'R',
        }
    }

    /// Lower-case name: `left`, `hold`, `right`.
    pub fn name(self) -> &'static str {
        match self {
            Maneuver::Left => "left",
            Maneuver::Hold => "hold",
            Maneuver::Right => "right",
        }
    }

    /// Reads one letter (`L`, `H`, `S` for the paper's "straight", `R`, any case).
    pub fn from_letter(c: char) -> Option<Maneuver> {
        match c.to_ascii_uppercase() {
            'L' => Some(Maneuver::Left),
            'H' | 'S' => Some(Maneuver::Hold),
            'R' => Some(Maneuver::Right),
            _ => None,
        }
    }

    /// Reads a maneuver sequence such as `LLHRR` (spaces and commas ignored).
    pub fn parse_sequence(text: &str) -> Result<Vec<Maneuver>> {
        text.chars()
            .filter(|c| !c.is_whitespace() && *c != ',')
            .map(|c| {
                Maneuver::from_letter(c).ok_or_else(|| {
                    crate::error::Error::parse(
                        "maneuvers",
                        c.to_string(),
                        "one letter per maneuver: L (left), H or S (hold), R (right)",
                    )
                })
            })
            .collect()
    }
}

impl core::str::FromStr for Maneuver {
    type Err = crate::error::Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "left" | "l" => Ok(Maneuver::Left),
            "hold" | "h" | "straight" | "s" => Ok(Maneuver::Hold),
            "right" | "r" => Ok(Maneuver::Right),
            _ => Err(crate::error::Error::parse(
                "maneuver",
                s,
                "one of left, hold (or straight), right",
            )),
        }
    }
}

/// Per-aircraft parameters `p = (v, roll rate, bank_max, dt, N_s)` of Table 1.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct AircraftParams {
    /// Constant airspeed `v`, m/s (> 0).
    pub speed: f64,
    /// Roll rate, rad/s (>= 0).
    pub roll_rate: f64,
    /// Bank limit, rad, in [0, pi/2).
    pub bank_max: f64,
    /// Integration time step, s (> 0).
    pub dt: f64,
    /// Integration substeps per maneuver (1 to [`MAX_SUBSTEPS`]).
    pub substeps: u32,
}

impl Default for AircraftParams {
    fn default() -> Self {
        AircraftParams::PAPER
    }
}

impl AircraftParams {
    /// Table 1: 2.5 m/s, 45 deg/s, 23 deg, dt = 0.05 s, 20 substeps (1 s per maneuver).
    pub const PAPER: AircraftParams = AircraftParams {
        speed: 2.5,
        roll_rate: 45f64.to_radians(),
        bank_max: 23f64.to_radians(),
        dt: 0.05,
        substeps: 20,
    };

    /// Table 3, cases III and IV: the paper's aircraft with half the roll rate (22.5 deg/s).
    pub const PAPER_SLOW_ROLL: AircraftParams = AircraftParams {
        roll_rate: 22.5f64.to_radians(),
        ..AircraftParams::PAPER
    };

    /// Duration of one maneuver, s.
    pub fn maneuver_time(&self) -> f64 {
        self.dt * f64::from(self.substeps)
    }

    // The upper limits are far beyond any aircraft; they keep positions and turn rates
    // finite whatever the input.
    /// Allowed airspeeds, m/s.
    pub const SPEED: Range = Range::closed(MIN_SPEED, 1.0e4);
    /// Allowed roll rates, rad/s.
    pub const ROLL_RATE: Range = Range::closed(0.0, 1.0e4);
    /// Allowed bank limits, rad (a bank of pi/2 would turn infinitely fast).
    pub const BANK_MAX: Range = Range::closed_open(0.0, core::f64::consts::FRAC_PI_2);
    /// Allowed integration steps, s.
    pub const DT: Range = Range::closed(MIN_DT, 10.0);
    /// Allowed substep counts per maneuver.
    pub const SUBSTEPS: Range = Range::integers(1, MAX_SUBSTEPS as u64);

    /// Checks every field; the error names the field and its allowed range.
    pub fn validate(&self) -> Result<()> {
        Self::SPEED.check("speed", self.speed)?;
        Self::ROLL_RATE.check_angle("roll_rate", self.roll_rate, true)?;
        Self::BANK_MAX.check_angle("bank_max", self.bank_max, false)?;
        Self::DT.check("dt", self.dt)?;
        Self::SUBSTEPS.check_int("substeps", u64::from(self.substeps))?;
        Ok(())
    }
}

/// Kinematic state `x = (x, y, v, theta, bank)` of one aircraft.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct AircraftState {
    /// North position, m.
    pub x: f64,
    /// East position, m.
    pub y: f64,
    /// Airspeed, m/s (constant: each step writes the aircraft's `speed` here).
    pub v: f64,
    /// Heading, rad, clockwise from north, kept in (-pi, pi].
    pub heading: f64,
    /// Bank angle, rad, positive to the right.
    pub bank: f64,
}

/// Largest |x| or |y| accepted in a state, m: far beyond any engagement, but small
/// enough that no arithmetic on positions overflows or loses all precision.
pub const MAX_POSITION: f64 = 1.0e6;

impl AircraftState {
    /// A state at `(x, y)` with the given heading and bank (radians) flying at `params.speed`.
    pub fn new(x: f64, y: f64, heading: f64, bank: f64, params: &AircraftParams) -> Self {
        AircraftState {
            x,
            y,
            v: params.speed,
            heading: wrap_angle(heading),
            bank,
        }
    }

    /// Allowed positions (north and east), m.
    pub const POSITION: Range = Range::closed(-MAX_POSITION, MAX_POSITION);
    /// Allowed headings, rad (wrapped into (-pi, pi] when read).
    pub const HEADING: Range = Range::closed(-1.0e3, 1.0e3);

    /// Allowed banks of an aircraft with bank limit `bank_max`, rad.
    pub const fn bank_range(bank_max: f64) -> Range {
        Range::closed(-bank_max, bank_max)
    }

    /// Checks that the state is finite, in range and within the aircraft's bank limit.
    pub fn validate(&self, params: &AircraftParams) -> Result<()> {
        Self::POSITION.check("x", self.x)?;
        Self::POSITION.check("y", self.y)?;
        Self::HEADING.check_angle("heading", self.heading, false)?;
        Self::bank_range(params.bank_max).check_angle("bank", self.bank, false)?;
        Ok(())
    }

    /// The mirror image across the north axis (y -> -y, heading and bank negated).
    pub fn mirror(&self) -> AircraftState {
        AircraftState {
            x: self.x,
            y: -self.y,
            v: self.v,
            heading: -self.heading,
            bank: -self.bank,
        }
    }

    /// Unit vector along the velocity, (north, east).
    #[inline]
    pub fn direction(&self) -> (f64, f64) {
        (libm::cos(self.heading), libm::sin(self.heading))
    }
}

/// Maps an angle into (-pi, pi].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    // One exact subtraction covers every angle a substep can produce; the general
    // formula is only for inputs far outside.
    let r = if a > PI {
        a - TAU
    } else if a <= -PI {
        a + TAU
    } else {
        return a;
    };
    if r > -PI && r <= PI {
        return r;
    }
    let r = a - TAU * libm::floor((a + PI) / TAU);
    if r <= -PI {
        r + TAU
    } else if r > PI {
        r - TAU
    } else {
        r
    }
}

/// One integration substep of Algorithm 2 (roll, turn, translate), for per-substep checks.
#[inline]
pub fn substep(s: &AircraftState, maneuver: Maneuver, p: &AircraftParams) -> AircraftState {
    let roll = p.roll_rate * p.dt;
    let bank = match maneuver {
        Maneuver::Left => (s.bank - roll).max(-p.bank_max),
        Maneuver::Hold => s.bank,
        Maneuver::Right => (s.bank + roll).min(p.bank_max),
    };
    let heading = wrap_angle(s.heading + GRAVITY / p.speed * libm::tan(bank) * p.dt);
    let step = p.speed * p.dt;
    AircraftState {
        x: s.x + step * libm::cos(heading),
        y: s.y + step * libm::sin(heading),
        v: p.speed,
        heading,
        bank,
    }
}

/// One maneuver: `substeps` substeps of [`substep`] (the paper's `f(x, a; p)`).
pub fn fly(s: &AircraftState, maneuver: Maneuver, p: &AircraftParams) -> AircraftState {
    let mut s = *s;
    for _ in 0..p.substeps {
        s = substep(&s, maneuver, p);
    }
    s
}

/// Flies a sequence of maneuvers and returns the initial state and the state after each.
pub fn fly_sequence(
    s: &AircraftState,
    maneuvers: &[Maneuver],
    p: &AircraftParams,
) -> Vec<AircraftState> {
    let mut out = Vec::with_capacity(maneuvers.len() + 1);
    out.push(*s);
    let mut cur = *s;
    for &m in maneuvers {
        cur = fly(&cur, m, p);
        out.push(cur);
    }
    out
}
