//! The two-aircraft engagement as a simultaneous-move game (Section 4.1).
//!
//! The game state is both aircraft's states, the elapsed time and the [`Status`]. The
//! transition flies both aircraft through one maneuver substep by substep; with
//! [`TerminalCheck::Substep`] (default) the win sets are checked after every substep and
//! the state freezes at the first substep where one holds: the engagement ends at that
//! instant, so the winning geometry is what the rewards see. With
//! [`TerminalCheck::Decision`] they are checked only at the end of the maneuver, as in the
//! paper's game states. Both aircraft must share `dt` and `substeps` so that their
//! substeps line up in time.
//!
//! Four transition paths compute the same `T(s, a_1, a_2)`; which runs when, and what
//! pins each to the reference:
//!
//! | path | runs when | pinned by |
//! |---|---|---|
//! | tabulated pair (`step_both`, via [`Dogfight::step`]) | both banks on the tabulated lattice (always from a wings-level start with the paper's aircraft) | `tests/it/fast_path.rs` `fast_path_agrees_with_reference_*`; the native/wasm fixture (`tests/it/determinism.rs`, `tests/it/wasm_node.rs`) |
//! | shared tracks ([`Dogfight::successors`], the matrix players and playouts) | both lattices hit and at most 64 substeps a maneuver: 6 tracks placed once, paired 9 ways | `tests/it/fast_path.rs` `successors_are_the_nine_transitions` |
//! | one moving ([`Dogfight::step_one_moving`], greedy look-ahead) | the mover's bank on its lattice; the other held still | `tests/it/fast_path.rs` `one_moving_fast_path_agrees_with_reference` |
//! | reference integrator ([`Dogfight::step_reference`], Algorithm 2 substep by substep) | any bank off the lattice (a start banked at an odd angle), and as the oracle of the others | `tests/it/fast_path.rs` `off_lattice_banks_fall_back_to_the_reference`; `tests/it/dynamics.rs` (turn rate, radius, roll clamp); `tests/it/finite.rs` (every accepted parameter) |
//!
//! [`Dogfight::step_recording`] is the first or the last of these with every substep
//! kept (`recorded_substeps_end_where_the_step_ends`).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::tables::{AircraftTables, ManeuverTable, SharedTables};
use crate::engine::game::{Player, SimultaneousGame};
use crate::error::{Error, Result};
use crate::model::aircraft::{AircraftParams, AircraftState, Maneuver, substep};
use crate::model::geometry::{Relative, relative_cos_dirs};
use crate::model::rules::{Rules, Status, TerminalCheck, WinTest, shaping_term, terminal_reward};

/// Longest maneuver (in substeps) whose tracks [`Dogfight::successors`] keeps on the
/// stack; longer ones take the per-pair path.
const TRACK: usize = 64;

/// One aircraft's maneuver placed in the world: positions and directions per substep,
/// computed exactly as the tabulated transition computes them.
struct Track {
    len: usize,
    x: [f64; TRACK],
    y: [f64; TRACK],
    ux: [f64; TRACK],
    uy: [f64; TRACK],
}

impl Track {
    #[inline]
    fn new(a: &AircraftState, frame: (f64, f64), t: &ManeuverTable) -> Track {
        let len = t.len().min(TRACK);
        let mut tr = Track {
            len,
            x: [0.0; TRACK],
            y: [0.0; TRACK],
            ux: [0.0; TRACK],
            uy: [0.0; TRACK],
        };
        for (k, e) in t.substeps[..len].iter().enumerate() {
            (tr.x[k], tr.y[k]) = e.position(a, frame);
            (tr.ux[k], tr.uy[k]) = e.direction(frame);
        }
        tr
    }
}

fn all3<T>(t: [Option<T>; 3]) -> Option<[T; 3]> {
    let [a, b, c] = t;
    Some([a?, b?, c?])
}

/// (cos, sin) of an aircraft's heading: the rotation that puts its tables in the world.
#[inline]
fn frame(a: &AircraftState) -> (f64, f64) {
    (libm::cos(a.heading), libm::sin(a.heading))
}

/// A validated engagement: both aircraft's parameters and the rules (plus the
/// tabulated maneuvers derived from them; cloning shares those).
#[derive(Clone, Debug)]
pub struct Dogfight {
    aircraft: [AircraftParams; 2],
    rules: Rules,
    win: WinTest,
    tables: SharedTables,
}

impl PartialEq for Dogfight {
    fn eq(&self, other: &Self) -> bool {
        // The tables are a function of the parameters.
        self.aircraft == other.aircraft && self.rules == other.rules
    }
}

/// The game state `s = (x_1, x_2)` plus time and status.
///
/// Made by [`Dogfight::initial_state`] and the transitions. It also caches each
/// heading's (cos, sin), which the tabulated transitions carry forward by rotation, so
/// the inner loop of a search needs no trigonometry for directions; the cache is not
/// part of the state's identity (equality ignores it) and is rebuilt on deserialising.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", from = "StateData")]
pub struct DogfightState {
    /// Aircraft 1 and 2.
    pub aircraft: [AircraftState; 2],
    /// Integration substeps elapsed since the start.
    pub tick: u32,
    /// Elapsed time, s (`tick * dt`, not accumulated, so it never drifts).
    pub time: f64,
    /// Ongoing, or won by one aircraft (terminal).
    pub status: Status,
    #[serde(skip)]
    dirs: [(f64, f64); 2],
}

impl PartialEq for DogfightState {
    fn eq(&self, o: &Self) -> bool {
        self.aircraft == o.aircraft
            && self.tick == o.tick
            && self.time == o.time
            && self.status == o.status
    }
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase")]
struct StateData {
    aircraft: [AircraftState; 2],
    tick: u32,
    time: f64,
    status: Status,
}

impl From<StateData> for DogfightState {
    fn from(d: StateData) -> Self {
        DogfightState::new(d.aircraft, d.tick, d.time, d.status)
    }
}

impl DogfightState {
    /// A state from its parts (the direction cache is computed here).
    fn new(aircraft: [AircraftState; 2], tick: u32, time: f64, status: Status) -> Self {
        DogfightState {
            dirs: [frame(&aircraft[0]), frame(&aircraft[1])],
            aircraft,
            tick,
            time,
            status,
        }
    }

    /// The state of one aircraft.
    pub fn of(&self, p: Player) -> &AircraftState {
        &self.aircraft[p.index()]
    }

    /// Unit velocity direction (north, east) of aircraft `p`.
    #[inline]
    pub fn direction(&self, p: Player) -> (f64, f64) {
        self.dirs[p.index()]
    }
}

impl Default for Dogfight {
    fn default() -> Self {
        Dogfight::paper()
    }
}

impl Dogfight {
    /// Validates the parameters of both aircraft and the rules.
    pub fn new(aircraft: [AircraftParams; 2], rules: Rules) -> Result<Dogfight> {
        aircraft[0].validate().map_err(|e| e.within("aircraft1"))?;
        aircraft[1].validate().map_err(|e| e.within("aircraft2"))?;
        if aircraft[0].dt != aircraft[1].dt {
            return Err(Error::Inconsistent {
                field: "aircraft2.dt".into(),
                rule: format!(
                    "must equal aircraft1.dt ({} s) so that the substeps line up",
                    aircraft[0].dt
                ),
            });
        }
        if aircraft[0].substeps != aircraft[1].substeps {
            return Err(Error::Inconsistent {
                field: "aircraft2.substeps".into(),
                rule: format!(
                    "must equal aircraft1.substeps ({}) so that maneuvers last equally long",
                    aircraft[0].substeps
                ),
            });
        }
        rules.validate().map_err(|e| e.within("rules"))?;
        let tables = Arc::new([
            AircraftTables::new(&aircraft[0]),
            AircraftTables::new(&aircraft[1]),
        ]);
        Ok(Dogfight {
            aircraft,
            rules,
            win: rules.win_set.test(),
            tables,
        })
    }

    /// The paper's engagement (Table 1, two identical aircraft, substep checks).
    pub fn paper() -> Dogfight {
        Dogfight::new([AircraftParams::PAPER; 2], Rules::PAPER).expect("paper preset is valid")
    }

    /// The tabulated banks of each aircraft (the decision-point bank lattice).
    #[cfg(test)]
    pub(crate) fn tabulated_banks(&self, p: Player) -> &[f64] {
        self.tables[p.index()].banks()
    }

    /// Parameters of one aircraft.
    pub fn params(&self, p: Player) -> &AircraftParams {
        &self.aircraft[p.index()]
    }

    /// Both aircraft's parameters.
    pub fn aircraft(&self) -> &[AircraftParams; 2] {
        &self.aircraft
    }

    /// The rules.
    pub fn rules(&self) -> &Rules {
        &self.rules
    }

    /// Duration of one maneuver, s.
    pub fn maneuver_time(&self) -> f64 {
        self.aircraft[0].maneuver_time()
    }

    /// A validated initial state at time 0. Its status is checked at once: an aircraft
    /// that starts inside its win set has already won.
    pub fn initial_state(&self, a1: AircraftState, a2: AircraftState) -> Result<DogfightState> {
        a1.validate(&self.aircraft[0])
            .map_err(|e| e.within("aircraft1.state"))?;
        a2.validate(&self.aircraft[1])
            .map_err(|e| e.within("aircraft2.state"))?;
        let a1 = AircraftState::new(a1.x, a1.y, a1.heading, a1.bank, &self.aircraft[0]);
        let a2 = AircraftState::new(a2.x, a2.y, a2.heading, a2.bank, &self.aircraft[1]);
        let aircraft = [a1, a2];
        Ok(DogfightState::new(
            aircraft,
            0,
            0.0,
            self.status_of(&aircraft),
        ))
    }

    /// Who, if anyone, is in their win set in this geometry.
    #[inline]
    pub fn status_of(&self, a: &[AircraftState; 2]) -> Status {
        // Each heading's direction is needed by both aircraft's tests: compute it once.
        let (u1x, u1y) = a[0].direction();
        let (u2x, u2y) = a[1].direction();
        let (x1, y1, x2, y2) = (a[0].x, a[0].y, a[1].x, a[1].y);
        if self
            .win
            .contains(&relative_cos_dirs(x1, y1, u1x, u1y, x2, y2, u2x, u2y))
        {
            Status::Won(Player::One)
        } else if self
            .win
            .contains(&relative_cos_dirs(x2, y2, u2x, u2y, x1, y1, u1x, u1y))
        {
            Status::Won(Player::Two)
        } else {
            Status::Ongoing
        }
    }

    /// The transition `T(s, a_1, a_2)`: one maneuver of both aircraft. Uses the
    /// tabulated maneuvers when both banks are on the lattice (always, from a
    /// wings-level start), else the reference integrator.
    pub fn step(&self, s: &DogfightState, m: [Maneuver; 2]) -> DogfightState {
        if s.status.is_terminal() {
            return *s;
        }
        match self.tables_for(s, m) {
            Some((t1, t2)) => self.step_both(s, t1, t2, s.dirs[0], s.dirs[1]),
            None => self.step_reference_with(s, m, |_| {}),
        }
    }

    /// [`Self::step`], also appending every substep's pair of states to `out` (for plots).
    pub fn step_recording(
        &self,
        s: &DogfightState,
        m: [Maneuver; 2],
        out: &mut Vec<[AircraftState; 2]>,
    ) -> DogfightState {
        if s.status.is_terminal() {
            return *s;
        }
        match self.tables_for(s, m) {
            Some((t1, t2)) => self.step_tables(s, [Some(t1), Some(t2)], Some(out)),
            None => self.step_reference_with(s, m, |a| out.push(*a)),
        }
    }

    /// The transition by the step-by-step reference integrator (Algorithm 2 substep by
    /// substep), which the tabulated fast path is tested against.
    pub fn step_reference(&self, s: &DogfightState, m: [Maneuver; 2]) -> DogfightState {
        self.step_reference_with(s, m, |_| {})
    }

    /// All nine successors `T(s, a_1, a_2)`, indexed `[a_1][a_2]`; the trigonometry and
    /// table look-ups of the start state are shared.
    pub fn successors(&self, s: &DogfightState) -> [[DogfightState; 3]; 3] {
        let mut out = [[*s; 3]; 3];
        if s.status.is_terminal() {
            return out;
        }
        let t1 = Maneuver::ALL.map(|m| self.tables[0].get(s.aircraft[0].bank, m));
        let t2 = Maneuver::ALL.map(|m| self.tables[1].get(s.aircraft[1].bank, m));
        let n = self.aircraft[0].substeps as usize;
        if let (Some(a), Some(b)) = (all3(t1), all3(t2))
            && n <= TRACK
        {
            // Each aircraft's three tracks are the same whatever the other does: place
            // them in the world once (6 tracks instead of 18) and pair them up.
            let tracks1 = [0, 1, 2].map(|i| Track::new(&s.aircraft[0], s.dirs[0], a[i]));
            let tracks2 = [0, 1, 2].map(|j| Track::new(&s.aircraft[1], s.dirs[1], b[j]));
            for (i, row) in out.iter_mut().enumerate() {
                for (j, cell) in row.iter_mut().enumerate() {
                    *cell = self.pair(s, &tracks1[i], &tracks2[j], a[i], b[j]);
                }
            }
            return out;
        }
        for (i, row) in out.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = self.step(s, [Maneuver::ALL[i], Maneuver::ALL[j]]);
            }
        }
        out
    }

    /// The joint transition of two tracks placed in the world.
    fn pair(
        &self,
        s: &DogfightState,
        p: &Track,
        q: &Track,
        t1: &ManeuverTable,
        t2: &ManeuverTable,
    ) -> DogfightState {
        let n = p.len.min(q.len);
        let d_max2 = self.win.d_max * self.win.d_max;
        let mut end = n - 1;
        let mut status = Status::Ongoing;
        let check_all = self.rules.check == TerminalCheck::Substep;
        for k in (if check_all { 0 } else { n - 1 })..n {
            let (dx, dy) = (q.x[k] - p.x[k], q.y[k] - p.y[k]);
            if dx * dx + dy * dy < d_max2 {
                status = self.win_status(dx, dy, (p.ux[k], p.uy[k]), (q.ux[k], q.uy[k]));
                if status.is_terminal() {
                    end = k;
                    break;
                }
            }
        }
        let [a1, a2] = &s.aircraft;
        // The same arithmetic as the tracks, so the end state matches them bit for bit.
        let aircraft = [
            t1.substeps[end].state(a1, s.dirs[0], self.aircraft[0].speed),
            t2.substeps[end].state(a2, s.dirs[1], self.aircraft[1].speed),
        ];
        let dirs = [(p.ux[end], p.uy[end]), (q.ux[end], q.uy[end])];
        self.ended(s, end, aircraft, dirs, status)
    }

    /// The state at substep `end` of a tabulated maneuver begun in `s`.
    #[inline]
    fn ended(
        &self,
        s: &DogfightState,
        end: usize,
        aircraft: [AircraftState; 2],
        dirs: [(f64, f64); 2],
        status: Status,
    ) -> DogfightState {
        let tick = s.tick + end as u32 + 1;
        DogfightState {
            aircraft,
            tick,
            time: f64::from(tick) * self.aircraft[0].dt,
            status,
            dirs,
        }
    }

    /// How many substeps can certainly not hold a win when the range is `range`
    /// (>= `d_max`) and closes by at most `1 / per_closing` per substep: each substep
    /// moves an aircraft by exactly `v dt`, so whole runs of substeps far outside `d_max`
    /// are skipped (at least one; the closing bound has a margin for rounding).
    #[inline]
    fn clear_substeps(&self, range: f64, per_closing: f64) -> usize {
        (((range - self.win.d_max) * per_closing) as usize).max(1)
    }

    /// The reciprocal of the rounding-safe bound on how much the range can close per
    /// substep when the aircraft of `moving` move (a reciprocal, so that the hot loop
    /// multiplies instead of dividing).
    fn per_closing(&self, moving: [bool; 2]) -> f64 {
        let speeds: f64 = (0..2)
            .filter(|&i| moving[i])
            .map(|i| self.aircraft[i].speed)
            .sum();
        1.0 / (speeds * self.aircraft[0].dt * (1.0 + 1e-9) + 1e-12)
    }

    /// Who is in their win set, from the line of sight `d_1 = (dx, dy)` (aircraft 1 to
    /// 2) and the two unit velocity directions. The same test as [`Self::status_of`]
    /// with the divisions by the range multiplied out and the range shared: aircraft
    /// 2's bearing and angle-off cosines are the negated angle-off and bearing cosines
    /// of aircraft 1, since `d_2 = -d_1`.
    #[inline]
    fn win_status(&self, dx: f64, dy: f64, u1: (f64, f64), u2: (f64, f64)) -> Status {
        let w = &self.win;
        let r = (dx * dx + dy * dy).sqrt();
        if !(r > w.d_min && r < w.d_max) {
            return Status::Ongoing;
        }
        let bearing1 = dx * u1.0 + dy * u1.1; // r cos(psi_1)
        let angle_off1 = dx * u2.0 + dy * u2.1; // r cos(phi_1)
        if bearing1 > w.cos_bearing_max * r && angle_off1 > w.cos_angle_off_max * r {
            Status::Won(Player::One)
        } else if -angle_off1 > w.cos_bearing_max * r && -bearing1 > w.cos_angle_off_max * r {
            Status::Won(Player::Two)
        } else {
            Status::Ongoing
        }
    }

    /// The tabulated transition of both aircraft without recording, with the start
    /// headings' (cos, sin) given: the hot path of every search, kept free of closures
    /// and bounds checks.
    #[inline]
    fn step_both(
        &self,
        s: &DogfightState,
        t1: &ManeuverTable,
        t2: &ManeuverTable,
        f1: (f64, f64),
        f2: (f64, f64),
    ) -> DogfightState {
        let [a1, a2] = &s.aircraft;
        let n = t1.len().min(t2.len());
        // Slices of equal length n let the compiler drop the bounds checks in the loop.
        let (e1, e2) = (&t1.substeps[..n], &t2.substeps[..n]);
        let mut end = n - 1;
        let mut status = Status::Ongoing;
        let test = |k: usize, (x1, y1): (f64, f64), (x2, y2): (f64, f64)| {
            self.win_status(x2 - x1, y2 - y1, e1[k].direction(f1), e2[k].direction(f2))
        };
        if self.rules.check == TerminalCheck::Decision {
            let k = n - 1;
            status = test(k, e1[k].position(a1, f1), e2[k].position(a2, f2));
        } else {
            let per_closing = self.per_closing([true, true]);
            let d_max2 = self.win.d_max * self.win.d_max;
            let mut k = 0;
            while k < n {
                let (p1, p2) = (e1[k].position(a1, f1), e2[k].position(a2, f2));
                let (dx, dy) = (p2.0 - p1.0, p2.1 - p1.1);
                let d2 = dx * dx + dy * dy;
                if d2 >= d_max2 {
                    k += self.clear_substeps(d2.sqrt(), per_closing);
                    continue;
                }
                status = test(k, p1, p2);
                if status.is_terminal() {
                    end = k;
                    break;
                }
                k += 1;
            }
        }
        let aircraft = [
            e1[end].state(a1, f1, self.aircraft[0].speed),
            e2[end].state(a2, f2, self.aircraft[1].speed),
        ];
        let dirs = [e1[end].direction(f1), e2[end].direction(f2)];
        self.ended(s, end, aircraft, dirs, status)
    }

    #[inline]
    fn tables_for(
        &self,
        s: &DogfightState,
        m: [Maneuver; 2],
    ) -> Option<(&ManeuverTable, &ManeuverTable)> {
        let t1 = self.tables[0].get(s.aircraft[0].bank, m[0])?;
        let t2 = self.tables[1].get(s.aircraft[1].bank, m[1])?;
        Some((t1, t2))
    }

    /// The tabulated transition; an aircraft without a table is held still (the
    /// greedy look-ahead).
    fn step_tables(
        &self,
        s: &DogfightState,
        tables: [Option<&ManeuverTable>; 2],
        record: Option<&mut Vec<[AircraftState; 2]>>,
    ) -> DogfightState {
        let n = self.aircraft[0].substeps as usize;
        let frames = s.dirs;
        // Position, direction and state of aircraft i after substep k: from its table,
        // or where it started if it is held still.
        let pos = |i: usize, k: usize| {
            let a = &s.aircraft[i];
            tables[i].map_or((a.x, a.y), |t| t.substeps[k].position(a, frames[i]))
        };
        let dir = |i: usize, k: usize| {
            tables[i].map_or(frames[i], |t| t.substeps[k].direction(frames[i]))
        };
        let place = |k: usize| {
            [0, 1].map(|i| {
                let a = &s.aircraft[i];
                tables[i].map_or(*a, |t| {
                    t.substeps[k].state(a, frames[i], self.aircraft[i].speed)
                })
            })
        };
        let won_at = |k: usize, (x1, y1): (f64, f64), (x2, y2): (f64, f64)| {
            self.win_status(x2 - x1, y2 - y1, dir(0, k), dir(1, k))
        };
        let mut end = n - 1;
        let mut status = Status::Ongoing;
        if let Some(out) = record {
            // Plots want every substep, so nothing is skipped.
            for k in 0..n {
                out.push(place(k));
                if self.rules.check == TerminalCheck::Substep || k + 1 == n {
                    status = won_at(k, pos(0, k), pos(1, k));
                    if status.is_terminal() {
                        end = k;
                        break;
                    }
                }
            }
        } else if self.rules.check == TerminalCheck::Decision {
            status = won_at(n - 1, pos(0, n - 1), pos(1, n - 1));
        } else {
            let per_closing = self.per_closing([tables[0].is_some(), tables[1].is_some()]);
            let mut k = 0;
            while k < n {
                let (p1, p2) = (pos(0, k), pos(1, k));
                let (dx, dy) = (p2.0 - p1.0, p2.1 - p1.1);
                let range = (dx * dx + dy * dy).sqrt();
                if range >= self.win.d_max {
                    k += self.clear_substeps(range, per_closing);
                    continue;
                }
                status = won_at(k, p1, p2);
                if status.is_terminal() {
                    end = k;
                    break;
                }
                k += 1;
            }
        }
        self.ended(s, end, place(end), [dir(0, end), dir(1, end)], status)
    }

    fn step_reference_with(
        &self,
        s: &DogfightState,
        m: [Maneuver; 2],
        mut visit: impl FnMut(&[AircraftState; 2]),
    ) -> DogfightState {
        if s.status.is_terminal() {
            return *s;
        }
        let [p1, p2] = &self.aircraft;
        let n = p1.substeps;
        let mut a = s.aircraft;
        let mut tick = s.tick;
        let mut status = Status::Ongoing;
        for k in 0..n {
            a = [substep(&a[0], m[0], p1), substep(&a[1], m[1], p2)];
            tick += 1;
            visit(&a);
            if self.rules.check == TerminalCheck::Substep || k + 1 == n {
                status = self.status_of(&a);
                if status.is_terminal() {
                    break;
                }
            }
        }
        DogfightState::new(a, tick, f64::from(tick) * p1.dt, status)
    }

    /// One maneuver of `mover` while the other aircraft is held where it is (not moved):
    /// the one-step look-ahead of the greedy tactic and playout (docs/model.md, "Tactics").
    pub fn step_one_moving(&self, s: &DogfightState, mover: Player, m: Maneuver) -> DogfightState {
        if s.status.is_terminal() {
            return *s;
        }
        match self.tables[mover.index()].get(s.aircraft[mover.index()].bank, m) {
            Some(t) => {
                let mut tables = [None, None];
                tables[mover.index()] = Some(t);
                self.step_tables(s, tables, None)
            }
            None => self.step_one_moving_reference(s, mover, m),
        }
    }

    /// [`Self::step_one_moving`] by the step-by-step reference integrator.
    pub fn step_one_moving_reference(
        &self,
        s: &DogfightState,
        mover: Player,
        m: Maneuver,
    ) -> DogfightState {
        if s.status.is_terminal() {
            return *s;
        }
        let p = &self.aircraft[mover.index()];
        let n = p.substeps;
        let mut a = s.aircraft;
        let mut status = Status::Ongoing;
        let mut tick = s.tick;
        for k in 0..n {
            a[mover.index()] = substep(&a[mover.index()], m, p);
            tick += 1;
            if self.rules.check == TerminalCheck::Substep || k + 1 == n {
                status = self.status_of(&a);
                if status.is_terminal() {
                    break;
                }
            }
        }
        DogfightState::new(a, tick, f64::from(tick) * p.dt, status)
    }

    /// Bearing, angle-off and range of aircraft `p` relative to the other.
    pub fn relative(&self, s: &DogfightState, p: Player) -> Relative {
        let (me, other) = (s.of(p), s.of(p.other()));
        let (u, w) = (s.direction(p), s.direction(p.other()));
        relative_cos_dirs(me.x, me.y, u.0, u.1, other.x, other.y, w.0, w.1).angles()
    }

    /// Shaped reward `R^s_p` of aircraft `p` in `s` (Eq. 8).
    pub fn shaped_reward(&self, s: &DogfightState, p: Player) -> f64 {
        self.shaped_rewards(s)[p.index()]
    }

    /// Shaped rewards of both aircraft; they sum to `1 - w`. Aircraft 2's shaping term is
    /// taken as `1 - Rbar_1` (Eq. 9's identity), which halves the trigonometry and makes
    /// the constant sum hold by construction.
    pub fn shaped_rewards(&self, s: &DogfightState) -> [f64; 2] {
        let sh = &self.rules.shaping;
        let rbar1 = shaping_term(&self.relative(s, Player::One), sh);
        let w = sh.weight;
        [
            w * terminal_reward(s.status, Player::One) + (1.0 - w) * rbar1,
            w * terminal_reward(s.status, Player::Two) + (1.0 - w) * (1.0 - rbar1),
        ]
    }
}

impl SimultaneousGame for Dogfight {
    type State = DogfightState;

    fn num_actions(&self, _state: &DogfightState, _player: Player) -> usize {
        3
    }

    fn transition(&self, state: &DogfightState, a1: usize, a2: usize) -> DogfightState {
        let m = |i: usize| Maneuver::from_index(i).unwrap_or(Maneuver::Hold);
        self.step(state, [m(a1), m(a2)])
    }

    fn is_terminal(&self, state: &DogfightState) -> bool {
        state.status.is_terminal()
    }

    fn rewards(&self, state: &DogfightState) -> [f64; 2] {
        [
            terminal_reward(state.status, Player::One),
            terminal_reward(state.status, Player::Two),
        ]
    }

    fn state_rewards(&self, state: &DogfightState) -> [f64; 2] {
        self.shaped_rewards(state)
    }

    fn reward_bounds(&self) -> [(f64, f64); 2] {
        let b = self.rules.shaping.bounds();
        [b, b]
    }

    fn action_name(&self, _player: Player, action: usize) -> String {
        Maneuver::from_index(action)
            .map(|m| m.name().to_string())
            .unwrap_or_else(|| format!("action {action}"))
    }

    fn is_constant_sum(&self) -> bool {
        true
    }

    fn successors_into(&self, state: &DogfightState, out: &mut Vec<DogfightState>) {
        out.extend(self.successors(state).iter().flatten().copied());
    }

    fn unilateral(
        &self,
        state: &DogfightState,
        mover: Player,
        action: usize,
    ) -> Option<DogfightState> {
        Some(self.step_one_moving(state, mover, Maneuver::from_index(action)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_aircraft_lattice_is_small_and_closed() {
        let game = Dogfight::paper();
        let banks: Vec<f64> = game
            .tabulated_banks(Player::One)
            .iter()
            .map(|b| b.to_degrees())
            .collect();
        assert_eq!(banks.len(), 5, "{banks:?}");
        for want in [0.0, 22.0, -22.0, 23.0, -23.0] {
            assert!(
                banks.iter().any(|b| (b - want).abs() < 1e-9),
                "{banks:?} lacks {want}"
            );
        }
        let slow = Dogfight::new(
            [AircraftParams::PAPER, AircraftParams::PAPER_SLOW_ROLL],
            Rules::PAPER,
        )
        .unwrap();
        assert!(slow.tabulated_banks(Player::Two).len() < 64);
    }
}
