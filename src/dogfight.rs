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

use serde::{Deserialize, Serialize};

use crate::aircraft::{AircraftParams, AircraftState, Maneuver, substep};
use crate::error::{Error, Result};
use crate::game::{Player, SimultaneousGame};
use crate::geometry::{Relative, relative, relative_cos_dirs};
use crate::rules::{Rules, Status, TerminalCheck, WinTest, shaped_reward, terminal_reward};

/// A validated engagement: both aircraft's parameters and the rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dogfight {
    aircraft: [AircraftParams; 2],
    rules: Rules,
    win: WinTest,
}

/// The game state `s = (x_1, x_2)` plus time and status.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct DogfightState {
    /// Aircraft 1 and 2.
    pub aircraft: [AircraftState; 2],
    /// Integration substeps elapsed since the start.
    pub tick: u32,
    /// Elapsed time, s (`tick * dt`, not accumulated, so it never drifts).
    pub time: f64,
    /// Ongoing, or won by one aircraft (terminal).
    pub status: Status,
}

impl DogfightState {
    /// The state of one aircraft.
    pub fn of(&self, p: Player) -> &AircraftState {
        &self.aircraft[p.index()]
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
        Ok(Dogfight {
            aircraft,
            rules,
            win: rules.win_set.test(),
        })
    }

    /// The paper's engagement (Table 1, two identical aircraft, substep checks).
    pub fn paper() -> Dogfight {
        Dogfight::new([AircraftParams::PAPER; 2], Rules::PAPER).expect("paper preset is valid")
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
        Ok(DogfightState {
            aircraft,
            tick: 0,
            time: 0.0,
            status: self.status_of(&aircraft),
        })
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

    /// The transition `T(s, a_1, a_2)`: one maneuver of both aircraft.
    pub fn step(&self, s: &DogfightState, m: [Maneuver; 2]) -> DogfightState {
        self.step_with(s, m, |_| {})
    }

    /// [`Self::step`], also appending every substep's pair of states to `out` (for plots).
    pub fn step_recording(
        &self,
        s: &DogfightState,
        m: [Maneuver; 2],
        out: &mut Vec<[AircraftState; 2]>,
    ) -> DogfightState {
        self.step_with(s, m, |a| out.push(*a))
    }

    fn step_with(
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
        DogfightState {
            aircraft: a,
            tick,
            time: f64::from(tick) * p1.dt,
            status,
        }
    }

    /// One maneuver of `mover` while the other aircraft is held where it is (not moved):
    /// the one-step look-ahead of the greedy tactic and playout (reading notes, item 15).
    pub fn step_one_moving(&self, s: &DogfightState, mover: Player, m: Maneuver) -> DogfightState {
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
        DogfightState {
            aircraft: a,
            tick,
            time: f64::from(tick) * p.dt,
            status,
        }
    }

    /// Bearing, angle-off and range of aircraft `p` relative to the other.
    pub fn relative(&self, s: &DogfightState, p: Player) -> Relative {
        relative(s.of(p), s.of(p.other()))
    }

    /// Shaped reward `R^s_p` of aircraft `p` in `s` (Eq. 8).
    pub fn shaped_reward(&self, s: &DogfightState, p: Player) -> f64 {
        shaped_reward(s.status, p, &self.relative(s, p), &self.rules.shaping)
    }

    /// Shaped rewards of both aircraft; they sum to `1 - w`.
    pub fn shaped_rewards(&self, s: &DogfightState) -> [f64; 2] {
        [
            self.shaped_reward(s, Player::One),
            self.shaped_reward(s, Player::Two),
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
}
