//! Tabulated maneuvers: the fast path of the dynamics.
//!
//! The dynamics are invariant under translation and rotation, and the bank angle at a
//! decision only ever takes values on a small finite lattice (from wings level the
//! paper's aircraft reach only 0, +-22 and +-23 degrees). So a maneuver flown from a
//! given bank is one fixed rigid motion: its substep offsets, heading changes and banks
//! in the aircraft's own frame can be computed once with the reference integrator
//! ([`crate::aircraft::substep`]'s arithmetic, from the origin heading north) and then
//! rotated and translated onto any state. That replaces a `tan`, `cos` and `sin` per
//! substep with a few multiplications. Banks outside the lattice (an unusual initial
//! bank) fall back to the reference integrator; the two agree to ~1e-13 (tested to 1e-9).

use std::sync::Arc;

use crate::aircraft::{AircraftParams, GRAVITY, Maneuver};

/// Most decision-point banks tabulated per aircraft; parameter sets whose bank lattice
/// is larger use the reference integrator for the rest.
pub const MAX_TABULATED_BANKS: usize = 64;

/// One maneuver from one bank, in the aircraft's frame (start at the origin, heading 0).
#[derive(Clone, Debug, PartialEq)]
pub struct ManeuverTable {
    /// North offset after substep `k + 1`.
    pub ox: Box<[f64]>,
    /// East offset after substep `k + 1`.
    pub oy: Box<[f64]>,
    /// cos of the heading change after substep `k + 1`.
    pub cos: Box<[f64]>,
    /// sin of the heading change after substep `k + 1`.
    pub sin: Box<[f64]>,
    /// Heading change after substep `k + 1` (not wrapped).
    pub turn: Box<[f64]>,
    /// Bank after substep `k + 1`.
    pub bank: Box<[f64]>,
}

impl ManeuverTable {
    fn build(bank0: f64, m: Maneuver, p: &AircraftParams) -> ManeuverTable {
        let n = p.substeps as usize;
        let mut t = ManeuverTable {
            ox: vec![0.0; n].into(),
            oy: vec![0.0; n].into(),
            cos: vec![0.0; n].into(),
            sin: vec![0.0; n].into(),
            turn: vec![0.0; n].into(),
            bank: vec![0.0; n].into(),
        };
        // The same operations, in the same order, as `aircraft::substep`, so the banks
        // come out bit-identical and the positions differ only by the rotation's rounding.
        let roll = p.roll_rate * p.dt;
        let step = p.speed * p.dt;
        let (mut x, mut y, mut h, mut b) = (0.0f64, 0.0f64, 0.0f64, bank0);
        for k in 0..n {
            b = match m {
                Maneuver::Left => (b - roll).max(-p.bank_max),
                Maneuver::Hold => b,
                Maneuver::Right => (b + roll).min(p.bank_max),
            };
            h += GRAVITY / p.speed * libm::tan(b) * p.dt;
            let (c, s) = (libm::cos(h), libm::sin(h));
            x += step * c;
            y += step * s;
            t.ox[k] = x;
            t.oy[k] = y;
            t.cos[k] = c;
            t.sin[k] = s;
            t.turn[k] = h;
            t.bank[k] = b;
        }
        t
    }

    /// The bank at the end of the maneuver.
    pub fn end_bank(&self) -> f64 {
        self.bank[self.bank.len() - 1]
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
    pub fn banks(&self) -> &[f64] {
        &self.banks
    }
}

/// Both aircraft's tables, shared (cheap to clone into threads and workers).
pub type SharedTables = Arc<[AircraftTables; 2]>;
