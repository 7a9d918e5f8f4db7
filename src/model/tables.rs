//! Tabulated maneuvers: the fast path of the dynamics.
//!
//! The dynamics are invariant under translation and rotation, and the bank angle at a
//! decision only ever takes values on a small finite lattice (from wings level the
//! paper's aircraft reach only 0, +-22 and +-23 degrees). So a maneuver flown from a
//! given bank is one fixed rigid motion: its substep offsets, heading changes and banks
//! in the aircraft's own frame can be computed once with the reference integrator
//! ([`crate::model::aircraft::substep`]'s arithmetic, from the origin heading north) and then
//! rotated and translated onto any state. That replaces a `tan`, `cos` and `sin` per
//! substep with a few multiplications. Banks outside the lattice (an unusual initial
//! bank) fall back to the reference integrator; the two agree to ~1e-13 (tested to 1e-9).

use std::sync::Arc;

use crate::model::aircraft::{AircraftParams, AircraftState, GRAVITY, Maneuver, wrap_angle};

/// Most decision-point banks tabulated per aircraft; parameter sets whose bank lattice
/// is larger use the reference integrator for the rest.
pub const MAX_TABULATED_BANKS: usize = 64;

/// One substep of a tabulated maneuver, in the aircraft's frame at the maneuver's start
/// (origin, heading 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Substep {
    /// North offset.
    pub ox: f64,
    /// East offset.
    pub oy: f64,
    /// cos of the heading change.
    pub cos: f64,
    /// sin of the heading change.
    pub sin: f64,
    /// Heading change (not wrapped).
    pub turn: f64,
    /// Bank.
    pub bank: f64,
}

impl Substep {
    /// Position (north, east) of an aircraft that began the maneuver at `a`, its
    /// heading's (cos, sin) being `frame`: the entry rotated and translated into the
    /// world.
    #[inline]
    pub fn position(&self, a: &AircraftState, (c, s): (f64, f64)) -> (f64, f64) {
        (
            a.x + c * self.ox - s * self.oy,
            a.y + s * self.ox + c * self.oy,
        )
    }

    /// Unit velocity direction: the start direction `frame` rotated by the tabulated
    /// heading change (no trigonometry).
    #[inline]
    pub fn direction(&self, (c, s): (f64, f64)) -> (f64, f64) {
        (c * self.cos - s * self.sin, s * self.cos + c * self.sin)
    }

    /// The aircraft's whole state (see [`Self::position`]).
    #[inline]
    pub fn state(&self, a: &AircraftState, frame: (f64, f64), speed: f64) -> AircraftState {
        let (x, y) = self.position(a, frame);
        AircraftState {
            x,
            y,
            v: speed,
            heading: wrap_angle(a.heading + self.turn),
            bank: self.bank,
        }
    }
}

/// One maneuver from one bank: its substeps in the aircraft's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ManeuverTable {
    /// Substep `k` is the state after `k + 1` integration steps.
    pub substeps: Box<[Substep]>,
}

impl ManeuverTable {
    fn build(bank0: f64, m: Maneuver, p: &AircraftParams) -> ManeuverTable {
        let n = p.substeps as usize;
        let mut substeps = Vec::with_capacity(n);
        // The same operations, in the same order, as `aircraft::substep`, so the banks
        // come out bit-identical and the positions differ only by the rotation's rounding.
        let roll = p.roll_rate * p.dt;
        let step = p.speed * p.dt;
        let (mut x, mut y, mut h, mut b) = (0.0f64, 0.0f64, 0.0f64, bank0);
        for _ in 0..n {
            b = match m {
                Maneuver::Left => (b - roll).max(-p.bank_max),
                Maneuver::Hold => b,
                Maneuver::Right => (b + roll).min(p.bank_max),
            };
            h += GRAVITY / p.speed * libm::tan(b) * p.dt;
            let (c, s) = (libm::cos(h), libm::sin(h));
            x += step * c;
            y += step * s;
            substeps.push(Substep {
                ox: x,
                oy: y,
                cos: c,
                sin: s,
                turn: h,
                bank: b,
            });
        }
        ManeuverTable {
            substeps: substeps.into(),
        }
    }

    /// Number of substeps.
    pub fn len(&self) -> usize {
        self.substeps.len()
    }

    /// The bank at the end of the maneuver.
    pub fn end_bank(&self) -> f64 {
        self.substeps[self.substeps.len() - 1].bank
    }
}

/// The tabulated maneuvers of one aircraft: for each lattice bank, left / hold / right.
#[derive(Clone, Debug, PartialEq)]
pub struct AircraftTables {
    banks: Vec<f64>,
    tables: Vec<[ManeuverTable; 3]>,
}

impl AircraftTables {
    /// Tabulates every decision-point bank reachable from wings level (breadth first,
    /// at most [`MAX_TABULATED_BANKS`]).
    pub fn new(p: &AircraftParams) -> AircraftTables {
        let mut t = AircraftTables {
            banks: Vec::new(),
            tables: Vec::new(),
        };
        let mut queue = std::collections::VecDeque::from([0.0f64]);
        while let Some(b) = queue.pop_front() {
            if t.banks.len() >= MAX_TABULATED_BANKS {
                break;
            }
            if t.banks.contains(&b) {
                continue;
            }
            let row = Maneuver::ALL.map(|m| ManeuverTable::build(b, m, p));
            for table in &row {
                let e = table.end_bank();
                if !t.banks.contains(&e) && !queue.contains(&e) {
                    queue.push_back(e);
                }
            }
            t.banks.push(b);
            t.tables.push(row);
        }
        t
    }

    /// The table of maneuver `m` from bank `bank`, if that bank is on the lattice.
    #[inline]
    pub fn get(&self, bank: f64, m: Maneuver) -> Option<&ManeuverTable> {
        // A handful of banks: a linear scan beats hashing. `==` also matches -0.0 to 0.0,
        // which fly identically.
        let i = self.banks.iter().position(|&b| b == bank)?;
        Some(&self.tables[i][m.index()])
    }

    /// The tabulated banks.
    #[cfg(test)]
    pub fn banks(&self) -> &[f64] {
        &self.banks
    }
}

/// Both aircraft's tables, shared (cheap to clone into threads and workers).
pub type SharedTables = Arc<[AircraftTables; 2]>;
