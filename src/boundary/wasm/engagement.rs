//! One engagement stepped from JS (`Engagement`), its frames and their geometry, the
//! outcome explained, the paper's presets.

use super::*;
use crate::play::evaluation::{MoveRow, evaluation, move_row};

/// The state of an engagement.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
pub(super) struct EngagementState {
    time: f64,
    maneuvers: u32,
    #[tsify(type = "Outcome")]
    outcome: &'static str,
    aircraft: [AircraftState; 2],
    relative: [crate::model::geometry::Relative; 2],
}

#[wasm_bindgen]
extern "C" {
    /// A JS `EngagementConfig` object, typed so the constructor's argument is optional
    /// in the declarations (`config?: EngagementConfig | null`).
    #[wasm_bindgen(typescript_type = "EngagementConfig")]
    pub type EngagementConfigJs;

    /// An optional number argument, typed `number` in the declarations (any JS value
    /// is still accepted and checked by name).
    #[wasm_bindgen(typescript_type = "number")]
    pub type NumberArg;

    /// An optional heartbeat, typed `() => void` in the declarations.
    #[wasm_bindgen(typescript_type = "(() => void)")]
    pub type HeartbeatArg;

    /// An optional heartbeat of `runGames`, typed in the declarations: called with the
    /// maneuvers the game in play has flown.
    #[wasm_bindgen(typescript_type = "((maneuvers: number) => void)")]
    pub type GamesHeartbeatArg;

    /// An optional win set, typed in the declarations.
    #[wasm_bindgen(typescript_type = "WinSet")]
    pub type WinSetArg;

    /// Optional tree-snapshot limits, typed in the declarations.
    #[wasm_bindgen(typescript_type = "TreeLimits")]
    pub type TreeLimitsArg;

    /// Optional matrix-search options, typed in the declarations.
    #[wasm_bindgen(typescript_type = "MatrixSearchOptions")]
    pub type MatrixSearchOptionsArg;
}

/// An optional argument as the JS value it was (`undefined` when left out).
pub(super) fn given<T: Into<JsValue>>(v: Option<T>) -> JsValue {
    v.map_or(JsValue::UNDEFINED, Into::into)
}

/// One engagement between two aircraft that JS steps maneuver by maneuver.
#[wasm_bindgen]
pub struct Engagement {
    pub(super) m: Match,
    substeps: Vec<[AircraftState; 2]>,
    /// The evaluation of the current state, and the move-list row of the last step.
    evaluation: f64,
    last_move: Option<MoveRow>,
}

#[wasm_bindgen]
impl Engagement {
    /// A new engagement. `config` (all optional): `aircraft1`, `aircraft2`
    /// (`{ speed, rollRate, bankMax, dt, substeps }`), `rules` (`{ winSet, check,
    /// shaping }`), `start1`, `start2` (`{ x, y, heading, bank }`; both or neither: drawn
    /// from `seed` when absent), `seed`, `initialConditions` (`{ halfWidth, bank }`),
    /// `kGame`.
    #[wasm_bindgen(constructor)]
    pub fn new(config: Option<EngagementConfigJs>) -> Result<Engagement, JsValue> {
        let config: JsValue = config.map_or(JsValue::UNDEFINED, Into::into);
        let decode::EngagementSetup {
            game,
            initial,
            k_game,
            seed,
        } = decode::engagement(&json_of("config", &config)?).map_err(js_err)?;
        Ok(Engagement {
            substeps: vec![initial.aircraft],
            evaluation: evaluation(&game, &initial),
            last_move: None,
            m: Match::new(game, initial, seed, k_game).map_err(js_err)?,
        })
    }

    /// The current state: `{ time, maneuvers, outcome, aircraft: [{ x, y, v, heading,
    /// bank }, ...], relative: [{ bearing, angleOff, range }, ...] }`.
    #[wasm_bindgen(unchecked_return_type = "EngagementState")]
    pub fn state(&self) -> Result<JsValue, JsValue> {
        to_js(&EngagementState {
            time: self.m.state().time,
            maneuvers: self.m.maneuvers(),
            outcome: self.outcome_code(),
            aircraft: self.m.state().aircraft,
            relative: Player::BOTH.map(|p| self.m.game().relative(self.m.state(), p)),
        })
    }

    /// `"ongoing"`, `"win1"`, `"win2"` or `"draw"` (no win within `kGame` maneuvers).
    #[wasm_bindgen(unchecked_return_type = "Outcome")]
    pub fn outcome(&self) -> String {
        self.outcome_code().to_string()
    }
}

impl Engagement {
    fn outcome_code(&self) -> &'static str {
        self.m.standing().code()
    }
}

#[wasm_bindgen]
impl Engagement {
    /// Flies one maneuver of both aircraft (`"left" | "hold" | "right"`, chosen
    /// simultaneously) and returns the outcome. A finished engagement does not move.
    #[wasm_bindgen(unchecked_return_type = "Outcome")]
    pub fn step(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a2: JsValue,
    ) -> Result<String, JsValue> {
        let [m1, m2] = joint_of(&a1, &a2)?;
        self.substeps.clear();
        let (before, k) = (*self.m.state(), self.m.maneuvers());
        self.m.step([m1, m2], Some(&mut self.substeps));
        if self.m.maneuvers() > k {
            let row = move_row(
                self.m.game(),
                self.m.maneuvers(),
                [m1, m2],
                (&before, self.evaluation),
                self.m.state(),
            );
            self.evaluation = row.evaluation;
            self.last_move = Some(row);
        }
        Ok(self.outcome_code().to_string())
    }

    /// Blue's evaluation of the current state in [0, 1], 0.5 even: the two-maneuver
    /// matrix game value of the paper's shaped reward, the same at every maneuver
    /// whoever flies (`describe().evaluation` says it in words).
    pub fn evaluation(&self) -> f64 {
        self.evaluation
    }

    /// The move list's row of the last maneuver flown (`{ k, start, end, maneuvers,
    /// evaluation, change, marks }`), or null at the start.
    #[wasm_bindgen(js_name = lastMove, unchecked_return_type = "MoveRow | null")]
    pub fn last_move(&self) -> Result<JsValue, JsValue> {
        to_js(&self.last_move)
    }

    /// Both aircraft's substeps flown by the last `step` (after `reset`: the initial
    /// state), [`SNAPSHOT_STRIDE`] = 9 numbers per substep: `t, x1, y1, heading1, bank1,
    /// x2, y2, heading2, bank2` (s, m, rad).
    pub fn snapshot(&self) -> js_sys::Float64Array {
        let n = self.substeps.len() as u32;
        let tick = self.m.state().tick;
        let first_tick = tick + 1 - n.min(tick + 1);
        frames(
            &self.substeps,
            first_tick,
            self.m.game().params(Player::One).dt,
        )
    }

    /// `line` (joint maneuvers `[a1, a2]` as indices, a search report's
    /// `principalLine`) spelled out from the current state: `{ steps: [{ after, time,
    /// label, maneuvers }], text }`, `after` the seconds from now to each maneuver's end
    /// (`time` the game time then, `label` its mark on the drawn line, "+1 s") and
    /// `text` the sentence ("1 s: blue right, red left; 2 s: ...").
    #[wasm_bindgen(js_name = spellLine, unchecked_return_type = "SpelledLine")]
    pub fn spell_line(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] line: JsValue,
    ) -> Result<JsValue, JsValue> {
        let line: Vec<[usize; 2]> = from_js("line", line)?;
        let game = self.m.game();
        let spelled =
            crate::play::explain::spell_line(&line, game.maneuver_time(), self.m.state().time)
                .map_err(js_err)?;
        to_js(&spelled)
    }

    /// The substeps (same layout as `snapshot`, starting with the current state) of
    /// flying `line` from the current state without changing it: `line` is a list of
    /// joint maneuvers `[a1, a2]` as indices 0 = left, 1 = hold, 2 = right (a search
    /// report's `principalLine`). Stops at a win.
    pub fn preview(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] line: JsValue,
    ) -> Result<js_sys::Float64Array, JsValue> {
        let line: Vec<[usize; 2]> = from_js("line", line)?;
        let game = self.m.game();
        let substeps = u64::from(game.params(Player::One).substeps);
        let most = crate::play::study::MAX_REPLAY_FRAMES / substeps;
        if line.len() as u64 > most {
            return Err(fail(
                "line",
                &format!(
                    "{} maneuvers is too long: at most {most} at {substeps} substeps each \
                     (a preview holds at most {} substeps)",
                    line.len(),
                    crate::play::study::MAX_REPLAY_FRAMES
                ),
            ));
        }
        let mut out = vec![self.m.state().aircraft];
        let mut s = *self.m.state();
        for (k, [a1, a2]) in line.iter().enumerate() {
            let m = |a: usize| {
                Maneuver::from_index(a).ok_or_else(|| {
                    fail_value(
                        &format!("line[{k}]"),
                        format!("[{a1}, {a2}]"),
                        "maneuver indices are 0, 1 or 2",
                    )
                })
            };
            let joint = [m(*a1)?, m(*a2)?];
            if s.status.is_terminal() {
                break;
            }
            s = game.step_recording(&s, joint, &mut out);
        }
        Ok(frames(
            &out,
            self.m.state().tick,
            game.params(Player::One).dt,
        ))
    }

    /// Back to the initial state (and the tactics' random streams to their start).
    pub fn reset(&mut self) {
        self.m.reset();
        self.substeps = vec![self.m.initial().aircraft];
        self.evaluation = evaluation(self.m.game(), self.m.initial());
        self.last_move = None;
    }

    /// The maneuver `tactic` chooses for `player` (1 or 2) in the current state:
    /// `{ action, report }` (`report` is the search report of search tactics, else
    /// null). `tactic` is a name (`"mg"`, `"smcts-m"`, `"smcts-m:policy=rm,iterations=500"`)
    /// or an object `{ kind: "smcts-m", iterations: 500, policy: "rm", ... }` whose keys are
    /// the tactic options. Time budgets (`timeMs`) read `Date.now()`. Without `seed` the
    /// engagement's own random stream for that player is used (as in a native game);
    /// with `seed`, a fresh stream from it (a worker that only sees this position).
    /// Once the engagement is over (a win, or the draw after `kGame` maneuvers) there
    /// is nothing to decide: `{ action: "hold", report: null }`.
    #[wasm_bindgen(unchecked_return_type = "Decision")]
    pub fn decide(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "1 | 2")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
        seed: Option<NumberArg>,
    ) -> Result<JsValue, JsValue> {
        let seed = given(seed);
        let p = player_of(&player)?;
        let t = tactic_of(tactic)?;
        let mut pilot = within_tree_ceiling(t)
            .pilot(Box::new(JsClock))
            .map_err(js_err)?;
        let m = if seed.is_undefined() || seed.is_null() {
            self.m.decide(p, &mut *pilot)
        } else {
            // A worker that only sees this position: the player's stream of a fresh seed.
            let mut own = Rng::stream(seed_arg(&seed)?, streams::player(p));
            self.m.decide_from(p, &mut *pilot, &mut own)
        };
        to_js(&Decision {
            action: m.name(),
            report: pilot.last_report(),
        })
    }
}

/// A decision: the maneuver and, for search tactics, the report.
#[derive(Serialize, tsify::Tsify)]
pub(super) struct Decision<'a> {
    #[tsify(type = "Maneuver")]
    action: &'static str,
    report: Option<&'a crate::engine::search::SearchReport>,
}

/// A joint maneuver from the two JS names (`"left" | "hold" | "right"`).
pub(super) fn joint_of(a1: &JsValue, a2: &JsValue) -> Result<[Maneuver; 2], JsValue> {
    let m = |field: &str, a: &JsValue| {
        string_of(field, a)?
            .parse::<Maneuver>()
            .map_err(|e| js_err(e.with_field(field)))
    };
    Ok([m("a1", a1)?, m("a2", a2)?])
}

/// Player 1 or 2 from a JS value.
pub(super) fn player_of(player: &JsValue) -> Result<Player, JsValue> {
    let x = number_of("player", player)?;
    if x != 1.0 && x != 2.0 {
        return Err(fail_value("player", x, "must be 1 or 2"));
    }
    Player::from_number(x as i64).map_err(js_err)
}

/// Substeps as a flat `Float64Array`, [`SNAPSHOT_STRIDE`] numbers each, the first at
/// tick `first_tick`.
pub(super) fn frames(
    substeps: &[[AircraftState; 2]],
    first_tick: u32,
    dt: f64,
) -> js_sys::Float64Array {
    let mut out = Vec::with_capacity(substeps.len() * SNAPSHOT_STRIDE);
    for (k, s) in substeps.iter().enumerate() {
        out.push(f64::from(first_tick + k as u32) * dt);
        for a in s {
            out.extend_from_slice(&[a.x, a.y, a.heading, a.bank]);
        }
    }
    js_sys::Float64Array::from(&out[..])
}

pub use crate::boundary::describe::SNAPSHOT_STRIDE;

/// Numbers per substep in `Engagement.snapshot()` and `Engagement.preview()` (9).
#[wasm_bindgen(js_name = snapshotStride)]
pub fn snapshot_stride() -> u32 {
    SNAPSHOT_STRIDE as u32
}

/// A trajectory's frames from JS: a `Float64Array` laid out as `Engagement.snapshot()`,
/// its size checked before it is copied.
pub(super) fn frames_of(v: &JsValue) -> Result<Vec<f64>, JsValue> {
    use crate::play::explain::MAX_FRAMES;
    let a = v.dyn_ref::<js_sys::Float64Array>().ok_or_else(|| {
        fail(
            "frames",
            &format!("must be a Float64Array (got {})", type_name(v)),
        )
    })?;
    let n = a.length() as usize;
    if n > MAX_FRAMES * SNAPSHOT_STRIDE {
        return Err(fail(
            "frames",
            &format!(
                "at most {MAX_FRAMES} frames a call (got {}): pass a slice",
                n / SNAPSHOT_STRIDE
            ),
        ));
    }
    Ok(a.to_vec())
}

/// The relative geometry of every frame of `frames` (layout of
/// `Engagement.snapshot()`): [`crate::play::explain::GEOMETRY_STRIDE`] = 8 numbers per frame,
/// `t, range, bearing1, angleOff1, bearing2, angleOff2, inWinSet1, inWinSet2` (s, m,
/// rad; bearing and angle-off as aircraft k sees the other; the flags 0 or 1 under
/// `winSet`, the paper's by default), computed as the game checks its win sets.
#[wasm_bindgen(js_name = frameGeometry)]
pub fn frame_geometry(
    #[wasm_bindgen(unchecked_param_type = "Float64Array")] frames: JsValue,
    #[wasm_bindgen(js_name = "winSet")] win_set: Option<WinSetArg>,
) -> Result<js_sys::Float64Array, JsValue> {
    let frames = frames_of(&frames)?;
    let win_set: Option<crate::model::rules::WinSet> = from_js("winSet", given(win_set))?;
    let win_set = win_set.unwrap_or_default();
    let g = crate::play::explain::frame_geometry(&frames, &win_set).map_err(js_err)?;
    Ok(js_sys::Float64Array::from(&g[..]))
}

/// Why the game of `frames` (layout of `Engagement.snapshot()`, from the start to the
/// end) ended: `{ outcome, winner, time, maneuver, kGame, conditions, closest }`. For a
/// win, `conditions` are the winner's range, bearing and angle-off at the end with
/// their limits (angles in degrees); for a draw or a game still on, `closest` is each
/// player's closest approach to a win (docs/model.md, "Why it ended"). `options`:
/// `{ outcome, winSet?, kGame?, check?, aircraft? }`.
#[wasm_bindgen(js_name = explainOutcome, unchecked_return_type = "Explanation")]
pub fn explain_outcome(
    #[wasm_bindgen(unchecked_param_type = "Float64Array")] frames: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ExplainOptions")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let frames = frames_of(&frames)?;
    let options: crate::play::explain::ExplainOptions = from_js("options", options)?;
    to_js(&crate::play::explain::explain_outcome(&frames, &options).map_err(js_err)?)
}

/// The paper's presets: `{ aircraft, slowRoll, rules, smctsM, kGame }`.
#[wasm_bindgen(js_name = paperPresets, unchecked_return_type = "PaperPresets")]
pub fn paper_presets() -> Result<JsValue, JsValue> {
    js_sys::Reflect::get(&describe()?, &"presets".into())
}

#[wasm_bindgen]
impl Engagement {
    /// What MG or MG-k reasons from for `player` here: `{ matrix, strategy, value }`
    /// (the 3 x 3 payoff matrix from `player`'s side, rows its maneuvers left, hold,
    /// right; its maxmin mixed strategy; the matrix's value), or `null` for any other
    /// tactic and once the engagement is over (a win or the draw after `kGame`).
    #[wasm_bindgen(js_name = mgReasoning, unchecked_return_type = "MgReasoning | null")]
    pub fn mg_reasoning(
        &self,
        #[wasm_bindgen(unchecked_param_type = "1 | 2")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
    ) -> Result<JsValue, JsValue> {
        let p = player_of(&player)?;
        let t = tactic_of(tactic)?;
        match self.m.mg_reasoning(&t, p) {
            Some(r) => to_js(&r),
            None => Ok(JsValue::NULL),
        }
    }
}
