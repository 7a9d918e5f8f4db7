//! Why a game ended: the relative geometry of a flown trajectory frame by frame, and
//! the win conditions measured against their limits at its end (docs/model.md, "Why it
//! ended").
//!
//! A trajectory is a list of frames laid out as `Engagement.snapshot()` (stride
//! [`SNAPSHOT_STRIDE`]: `t, x1, y1, heading1, bank1, x2, y2, heading2, bank2`). Its
//! geometry has [`GEOMETRY_STRIDE`] numbers per frame: `t, range, bearing1, angleOff1,
//! bearing2, angleOff2, inWinSet1, inWinSet2`, computed by the very functions the game
//! checks its win sets with ([`relative_cos_dirs`], [`WinTest::contains`]), so a page
//! that shows them cannot disagree with the engine.
//!
//! The explanation of an outcome gives, for a win, the winner's three conditions (range
//! `d_min < d < d_max`, bearing `psi < psi_max`, angle-off `phi < phi_max`) at the end;
//! for a draw (and a game still on), each player's closest approach to a win: the
//! frame where it met the most conditions, ties broken by the smallest total
//! normalised shortfall, then by the earliest time. The shortfall of a condition is how
//! far its measured value lies outside the allowed interval, divided by the interval's
//! width (`d_max - d_min` for the range, `psi_max` and `phi_max` for the angles); it is
//! 0 for a condition that holds.

use serde::{Deserialize, Serialize};

use crate::engine::game::Player;
use crate::error::{Error, Range, Result};
use crate::model::aircraft::{AircraftParams, AircraftState};
use crate::model::geometry::{RelativeCos, relative_cos_dirs};
use crate::model::rules::{TerminalCheck, WinSet};
use crate::play::engagement::check_k_game;
use crate::play::runner::K_GAME_PAPER;

/// Numbers per frame of a flown trajectory (`Engagement.snapshot()`, `preview()` and
/// replays): `t, x1, y1, heading1, bank1, x2, y2, heading2, bank2`. The layout belongs
/// to the core's trajectories; the boundary only passes it on.
pub const SNAPSHOT_STRIDE: usize = 9;

/// Where aircraft 1's and aircraft 2's `x, y, heading, bank` begin in a frame of
/// [`SNAPSHOT_STRIDE`] numbers (the frame's time is its first number).
pub const FRAME_AIRCRAFT: [usize; 2] = [1, 5];

/// Numbers per frame of a trajectory's geometry ([`frame_geometry`]): `t, range,
/// bearing1, angleOff1, bearing2, angleOff2, inWinSet1, inWinSet2`.
pub const GEOMETRY_STRIDE: usize = 8;

/// Most frames one call reads: a replay's frames (at most
/// [`crate::play::study::MAX_REPLAY_FRAMES`] substeps) with room to spare; a longer live game
/// is passed in slices.
pub const MAX_FRAMES: usize = 1_000_000;

/// Allowed positions in a frame, m: far beyond any flown game, small enough that a
/// squared distance stays finite.
pub const FRAME_POSITION: Range = Range::closed(-1.0e12, 1.0e12);

/// Allowed times in a frame, s.
pub const FRAME_TIME: Range = Range::closed(0.0, 1.0e12);

/// Allowed banks in a frame, rad (a bank is not used by the geometry, only checked).
pub const FRAME_BANK: Range = Range::closed(-1.0e3, 1.0e3);

/// One frame's two aircraft (their speed is not part of a frame and not needed).
fn aircraft_of(f: &[f64]) -> [AircraftState; 2] {
    let a = |k: usize| AircraftState {
        x: f[k],
        y: f[k + 1],
        v: 0.0,
        heading: f[k + 2],
        bank: f[k + 3],
    };
    FRAME_AIRCRAFT.map(a)
}

/// Checks a trajectory's frames: a whole number of frames, at most [`MAX_FRAMES`],
/// every number within its range, times not decreasing. Errors name the index into
/// `frames` (`frames[10]`) and the rule.
pub fn check_frames(frames: &[f64]) -> Result<()> {
    if !frames.len().is_multiple_of(SNAPSHOT_STRIDE) {
        return Err(Error::Inconsistent {
            field: "frames".into(),
            rule: format!(
                "must hold a whole number of frames of {SNAPSHOT_STRIDE} numbers \
                 (t, x1, y1, heading1, bank1, x2, y2, heading2, bank2); got {} numbers",
                frames.len()
            ),
        });
    }
    let n = frames.len() / SNAPSHOT_STRIDE;
    if n > MAX_FRAMES {
        return Err(Error::Inconsistent {
            field: "frames".into(),
            rule: format!("at most {MAX_FRAMES} frames a call (got {n}): pass a slice"),
        });
    }
    let mut last = 0.0;
    for (k, f) in frames.chunks_exact(SNAPSHOT_STRIDE).enumerate() {
        let at = |i: usize| format!("frames[{}]", k * SNAPSHOT_STRIDE + i);
        FRAME_TIME.check(&at(0), f[0])?;
        for base in FRAME_AIRCRAFT {
            FRAME_POSITION.check(&at(base), f[base])?;
            FRAME_POSITION.check(&at(base + 1), f[base + 1])?;
            AircraftState::HEADING.check(&at(base + 2), f[base + 2])?;
            FRAME_BANK.check(&at(base + 3), f[base + 3])?;
        }
        if f[0] < last {
            return Err(Error::Inconsistent {
                field: at(0),
                rule: format!(
                    "frame times must not decrease ({} s after {} s)",
                    f[0], last
                ),
            });
        }
        last = f[0];
    }
    Ok(())
}

/// Aircraft `p`'s cosines and range relative to the other in one frame, as the win
/// test sees them.
fn relative_in(a: &[AircraftState; 2], p: Player) -> RelativeCos {
    let (me, other) = (&a[p.index()], &a[p.other().index()]);
    let (u, w) = (me.direction(), other.direction());
    relative_cos_dirs(me.x, me.y, u.0, u.1, other.x, other.y, w.0, w.1)
}

/// The geometry of every frame ([`GEOMETRY_STRIDE`] numbers each, angles in radians,
/// win-set flags 0 or 1 under `win_set`), after checking the frames and the win set.
pub fn frame_geometry(frames: &[f64], win_set: &WinSet) -> Result<Vec<f64>> {
    check_frames(frames)?;
    win_set.validate().map_err(|e| e.within("winSet"))?;
    let test = win_set.test();
    let mut out = Vec::with_capacity(frames.len() / SNAPSHOT_STRIDE * GEOMETRY_STRIDE);
    for f in frames.chunks_exact(SNAPSHOT_STRIDE) {
        let a = aircraft_of(f);
        let r = Player::BOTH.map(|p| relative_in(&a, p));
        let [g1, g2] = r.map(|c| c.angles());
        out.extend_from_slice(&[
            f[0],
            g1.range,
            g1.bearing,
            g1.angle_off,
            g2.bearing,
            g2.angle_off,
            f64::from(u8::from(test.contains(&r[0]))),
            f64::from(u8::from(test.contains(&r[1]))),
        ]);
    }
    Ok(out)
}

/// Where a game stands, as the page knows it (`Engagement.outcome()`).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OutcomeCode {
    /// Aircraft 1 won.
    Win1,
    /// Aircraft 2 won.
    Win2,
    /// No win in `K_game` maneuvers.
    Draw,
    /// Still on.
    Ongoing,
}

impl OutcomeCode {
    /// The winner, if any.
    pub fn winner(self) -> Option<Player> {
        match self {
            OutcomeCode::Win1 => Some(Player::One),
            OutcomeCode::Win2 => Some(Player::Two),
            _ => None,
        }
    }
}

/// What an explanation needs besides the frames; all but `outcome` default to the paper.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ExplainOptions {
    /// How the game ended (or that it is still on).
    pub outcome: OutcomeCode,
    /// The win set of the game.
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub win_set: WinSet,
    /// The game length `K_game`, maneuvers.
    #[serde(default = "k_game_paper")]
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub k_game: u32,
    /// When wins were checked: under `decision` only the frames between maneuvers count.
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub check: TerminalCheck,
    /// The aircraft's parameters (both share the time step and the substeps, which are
    /// all that is read: they say which maneuver a frame belongs to).
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub aircraft: AircraftParams,
}

fn k_game_paper() -> u32 {
    K_GAME_PAPER
}

/// One win condition measured against its limit(s).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Condition {
    /// `range`, `bearing` or `angleOff` (as in the description's `winConditions`).
    pub key: &'static str,
    /// Its name in words with its symbol (`bearing ψ`).
    pub label: &'static str,
    /// The unit of `value` and the limits: `m`, or `°` for angles.
    pub unit: &'static str,
    /// The measured value.
    pub value: f64,
    /// The strict lower limit (`d_min` for the range; none for an angle).
    pub min: Option<f64>,
    /// The strict upper limit.
    pub max: f64,
    /// Does it hold (`min < value < max`)?
    pub holds: bool,
    /// How far the value lies outside the allowed interval, divided by its width; 0
    /// when it holds.
    pub shortfall: f64,
}

/// A player's closest approach to a win.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Approach {
    /// 1 or 2.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "1 | 2"))]
    pub player: u8,
    /// Time of the frame, s.
    pub time: f64,
    /// The maneuver being flown then (1 to `K_game`; 0 at the start).
    pub maneuver: u32,
    /// How many of the three conditions held.
    pub held: u8,
    /// The sum of the conditions' shortfalls.
    pub shortfall: f64,
    /// Range, bearing and angle-off at that frame.
    pub conditions: Vec<Condition>,
}

/// Why a game ended (or where it stands).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Explanation {
    /// The outcome code as given.
    pub outcome: OutcomeCode,
    /// The winner (1 or 2), if any.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "1 | 2 | null"))]
    pub winner: Option<u8>,
    /// Time of the last frame, s: the end of a finished game.
    pub time: f64,
    /// The maneuver being flown at the last frame (1 to `K_game`; 0 at the start).
    pub maneuver: u32,
    /// The game length `K_game`, maneuvers.
    pub k_game: u32,
    /// For a win: the winner's range, bearing and angle-off at the end (all hold);
    /// otherwise empty.
    pub conditions: Vec<Condition>,
    /// For a draw or a game still on: each player's closest approach to a win;
    /// otherwise empty.
    pub closest: Vec<Approach>,
}

/// The three conditions in their order (the description's `winConditions`): key, name
/// in words with its symbol, the win-set limits it is measured against.
pub const CONDITIONS: [(&str, &str, &[&str]); 3] = [
    ("range", "range d", &["dMin", "dMax"]),
    ("bearing", "bearing ψ", &["bearingMax"]),
    ("angleOff", "angle-off φ", &["angleOffMax"]),
];

/// Aircraft `p`'s three conditions in a frame.
fn conditions_in(a: &[AircraftState; 2], p: Player, w: &WinSet) -> Vec<Condition> {
    let rel = relative_in(a, p).angles();
    let deg = f64::to_degrees;
    let measure = |(key, label, _): (&'static str, &'static str, &[&str]),
                   value: f64,
                   min: Option<f64>,
                   max: f64,
                   unit: &'static str| {
        let lo = min.unwrap_or(0.0);
        let width = max - lo;
        let outside = (value - max).max(0.0) + min.map_or(0.0, |m| (m - value).max(0.0));
        let holds = value < max && min.is_none_or(|m| value > m);
        Condition {
            key,
            label,
            unit,
            value,
            min,
            max,
            holds,
            shortfall: if holds { 0.0 } else { outside / width },
        }
    };
    vec![
        measure(CONDITIONS[0], rel.range, Some(w.d_min), w.d_max, "m"),
        measure(
            CONDITIONS[1],
            deg(rel.bearing),
            None,
            deg(w.bearing_max),
            "°",
        ),
        measure(
            CONDITIONS[2],
            deg(rel.angle_off),
            None,
            deg(w.angle_off_max),
            "°",
        ),
    ]
}

/// The maneuver (1-based) being flown at time `t`, 0 at the start.
fn maneuver_at(t: f64, aircraft: &AircraftParams) -> u32 {
    let tick = (t / aircraft.dt).round();
    (tick / f64::from(aircraft.substeps))
        .ceil()
        .min(f64::from(u32::MAX)) as u32
}

/// Is the frame at time `t` between two maneuvers?
fn at_decision(t: f64, aircraft: &AircraftParams) -> bool {
    let tick = (t / aircraft.dt).round();
    tick % f64::from(aircraft.substeps) == 0.0
}

/// Why the game of `frames` ended: the winner's conditions at the end, or each
/// player's closest approach (module docs); checks every argument first.
pub fn explain_outcome(frames: &[f64], o: &ExplainOptions) -> Result<Explanation> {
    check_frames(frames)?;
    let w = &o.win_set;
    w.validate().map_err(|e| e.within("winSet"))?;
    check_k_game("kGame", o.k_game)?;
    o.aircraft.validate().map_err(|e| e.within("aircraft"))?;
    let Some(last) = frames.chunks_exact(SNAPSHOT_STRIDE).last() else {
        return Err(Error::Inconsistent {
            field: "frames".into(),
            rule: "needs at least one frame".into(),
        });
    };
    let end = aircraft_of(last);
    let mut out = Explanation {
        outcome: o.outcome,
        winner: o.outcome.winner().map(|p| p.number()),
        time: last[0],
        maneuver: maneuver_at(last[0], &o.aircraft),
        k_game: o.k_game,
        conditions: Vec::new(),
        closest: Vec::new(),
    };
    if let Some(p) = o.outcome.winner() {
        out.conditions = conditions_in(&end, p, w);
        return Ok(out);
    }
    let counted = |f: &&[f64]| o.check == TerminalCheck::Substep || at_decision(f[0], &o.aircraft);
    // A thinned replay may hold no frame between maneuvers: then every frame counts.
    let any_counted = frames.chunks_exact(SNAPSHOT_STRIDE).any(|f| counted(&f));
    out.closest = Player::BOTH
        .iter()
        // Every player has one (the frames are not empty and at least one counts).
        .filter_map(|&p| {
            let mut best: Option<Approach> = None;
            for f in frames.chunks_exact(SNAPSHOT_STRIDE) {
                if any_counted && !counted(&f) {
                    continue;
                }
                let conditions = conditions_in(&aircraft_of(f), p, w);
                let held = conditions.iter().filter(|c| c.holds).count() as u8;
                let shortfall: f64 = conditions.iter().map(|c| c.shortfall).sum();
                let better = best
                    .as_ref()
                    .is_none_or(|b| held > b.held || (held == b.held && shortfall < b.shortfall));
                if better {
                    best = Some(Approach {
                        player: p.number(),
                        time: f[0],
                        maneuver: maneuver_at(f[0], &o.aircraft),
                        held,
                        shortfall,
                        conditions,
                    });
                }
            }
            best
        })
        .collect();
    Ok(out)
}

/// The players' names in the texts, as in the paper's figures: aircraft 1 is blue,
/// aircraft 2 red.
pub const PLAYER_NAMES: [&str; 2] = ["blue", "red"];

/// Most joint maneuvers a spelled-out line reads (a search's deepest node path).
pub const MAX_LINE_STEPS: usize = crate::engine::search::MAX_PATH;

/// One joint maneuver of a line, spelled out.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LineStep {
    /// When the maneuver ends, s after the line starts (`k * maneuver time`).
    pub after: f64,
    /// When the maneuver ends, s of game time.
    pub time: f64,
    /// The step's label where the line is drawn: the seconds from the line's start to
    /// its end, `+1 s`.
    pub label: String,
    /// Both players' maneuvers (`left`, `hold`, `right`), player 1's first.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "[Maneuver, Maneuver]"))]
    pub maneuvers: [&'static str; 2],
}

/// A line of joint maneuvers (a search's principal line) spelled out: each step with
/// its time, and the sentence a page shows.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SpelledLine {
    /// The steps in order.
    pub steps: Vec<LineStep>,
    /// `"1 s: blue right, red left; 2 s: blue hold, red hold"`: each maneuver by the
    /// time it ends, counted from the line's start (empty for an empty line).
    pub text: String,
}

/// An integer with its thousands grouped as the texts show them: `2,000`.
pub fn group_digits(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// Seconds as the texts show them: at most two decimals, no trailing zeros (`1`, `0.5`).
fn seconds(t: f64) -> String {
    let s = format!("{t:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Spells out `line` (joint maneuvers `[a1, a2]` as action indices, player 1's first)
/// flown from game time `start` with maneuvers of `maneuver_time` s each: step `k`
/// (from 1) ends `k * maneuver_time` s after the start. An index that is no maneuver
/// is refused by its place (`line[2]`).
pub fn spell_line(line: &[[usize; 2]], maneuver_time: f64, start: f64) -> Result<SpelledLine> {
    use crate::model::aircraft::Maneuver;
    if line.len() > MAX_LINE_STEPS {
        return Err(Error::range(
            "line",
            line.len() as f64,
            format!("at most {MAX_LINE_STEPS} joint maneuvers"),
        ));
    }
    let mut steps = Vec::with_capacity(line.len());
    for (k, &[a1, a2]) in line.iter().enumerate() {
        let m = |a: usize| {
            Maneuver::from_index(a)
                .map(Maneuver::name)
                .ok_or_else(|| Error::Inconsistent {
                    field: format!("line[{k}]"),
                    rule: format!(
                        "[{a1}, {a2}]: maneuver indices are 0 (left), 1 (hold) or 2 (right)"
                    ),
                })
        };
        let after = (k + 1) as f64 * maneuver_time;
        steps.push(LineStep {
            after,
            time: start + after,
            label: format!("+{} s", seconds(after)),
            maneuvers: [m(a1)?, m(a2)?],
        });
    }
    let text = steps
        .iter()
        .map(|s| {
            format!(
                "{} s: {} {}, {} {}",
                seconds(s.after),
                PLAYER_NAMES[0],
                s.maneuvers[0],
                PLAYER_NAMES[1],
                s.maneuvers[1]
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    Ok(SpelledLine { steps, text })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::game::SimultaneousGame;
    use crate::engine::rng::Rng;
    use crate::engine::search::NoClock;
    use crate::model::dogfight::{Dogfight, DogfightState};
    use crate::model::rules::Rules;
    use crate::play::runner::{InitialConditions, PlayOptions, play, streams};
    use crate::play::tactics::Tactic;

    /// A frame of a state, as `Engagement.snapshot()` lays it out.
    fn push_frame(out: &mut Vec<f64>, t: f64, a: &[AircraftState; 2]) {
        out.push(t);
        for s in a {
            out.extend_from_slice(&[s.x, s.y, s.heading, s.bank]);
        }
    }

    /// The frames and outcome of a game of the determinism fixture
    /// (tests/it/common/fixture.rs: tactics, seed, check, K_game).
    fn fixture_game(
        p1: &str,
        p2: &str,
        seed: u64,
        check: TerminalCheck,
        k_game: u32,
    ) -> (Vec<f64>, OutcomeCode) {
        let game = Dogfight::new(
            [AircraftParams::PAPER; 2],
            Rules {
                check,
                ..Rules::PAPER
            },
        )
        .unwrap();
        let start = InitialConditions::DEFAULT
            .draw(&game, &mut Rng::stream(seed, streams::INITIAL))
            .unwrap();
        let t1: Tactic = p1.parse().unwrap();
        let t2: Tactic = p2.parse().unwrap();
        let mut a = t1.pilot(Box::new(NoClock)).unwrap();
        let mut b = t2.pilot(Box::new(NoClock)).unwrap();
        let options = PlayOptions {
            k_game,
            record_substeps: true,
            record_reports: false,
        };
        let rec = play(&game, start, [&mut *a, &mut *b], seed, options).unwrap();
        let dt = AircraftParams::PAPER.dt;
        let mut frames = Vec::new();
        for (k, a) in rec.substeps.unwrap().iter().enumerate() {
            push_frame(&mut frames, k as f64 * dt, a);
        }
        let code = serde_json::from_value(serde_json::to_value(rec.outcome).unwrap()).unwrap();
        (frames, code)
    }

    fn options(outcome: OutcomeCode, check: TerminalCheck, k_game: u32) -> ExplainOptions {
        ExplainOptions {
            outcome,
            win_set: WinSet::PAPER,
            k_game,
            check,
            aircraft: AircraftParams::PAPER,
        }
    }

    #[test]
    fn geometry_equals_the_game_relative() {
        let game = Dogfight::paper();
        let mut s = InitialConditions::DEFAULT
            .draw(&game, &mut Rng::new(7))
            .unwrap();
        for k in 0..40 {
            let mut frames = Vec::new();
            push_frame(&mut frames, s.time, &s.aircraft);
            let g = frame_geometry(&frames, &WinSet::PAPER).unwrap();
            // A frame carries the state as it is stored (headings, not the direction
            // cache a flown state carries forward by rotation): exactly the state read
            // back, and within rounding of the flown one.
            let read: DogfightState =
                serde_json::from_value(serde_json::to_value(s).unwrap()).unwrap();
            let [r1, r2] = Player::BOTH.map(|p| game.relative(&read, p));
            assert_eq!(
                g[..6],
                [
                    s.time,
                    r1.range,
                    r1.bearing,
                    r1.angle_off,
                    r2.bearing,
                    r2.angle_off
                ]
            );
            assert_eq!(r1.range, r2.range);
            let [f1, f2] = Player::BOTH.map(|p| game.relative(&s, p));
            for (x, y) in [f1.bearing, f1.angle_off, f2.bearing, f2.angle_off]
                .iter()
                .zip(&g[2..6])
            {
                assert!((x - y).abs() < 1e-12, "{x} vs {y}");
            }
            let won = |p| {
                f64::from(u8::from(
                    game.status_of(&s.aircraft) == crate::model::rules::Status::Won(p),
                ))
            };
            assert_eq!([g[6], g[7]], [won(Player::One), won(Player::Two)]);
            s = game.transition(&s, k % 3, (k / 3) % 3);
        }
    }

    #[test]
    fn a_win_ends_with_all_three_conditions_held() {
        let (frames, code) = fixture_game("mg", "greedy", 5, TerminalCheck::Substep, 70);
        assert_eq!(code, OutcomeCode::Win1);
        let e = explain_outcome(&frames, &options(code, TerminalCheck::Substep, 70)).unwrap();
        assert_eq!(e.winner, Some(1));
        assert_eq!(e.conditions.len(), 3);
        assert!(
            e.conditions.iter().all(|c| c.holds && c.shortfall == 0.0),
            "{e:?}"
        );
        assert!(e.closest.is_empty());
        let g = frame_geometry(&frames, &WinSet::PAPER).unwrap();
        let end = &g[g.len() - GEOMETRY_STRIDE..];
        assert_eq!(end[6..], [1.0, 0.0]);
        assert_eq!(e.conditions[0].value, end[1]);
        assert_eq!(e.conditions[1].value, end[2].to_degrees());
        assert_eq!(e.conditions[2].value, end[3].to_degrees());
        assert!((e.conditions[1].max - 30.0).abs() < 1e-12);
        assert_eq!(e.time, frames[frames.len() - SNAPSHOT_STRIDE]);
        // The fixture's win comes in the first maneuver (win time 0.95 s).
        assert_eq!(e.maneuver, 1);
        // No earlier frame was a win: the game stops at the first.
        assert!(
            g.chunks_exact(GEOMETRY_STRIDE)
                .rev()
                .skip(1)
                .all(|f| f[6] == 0.0)
        );
    }

    #[test]
    fn a_draw_has_closest_approaches_short_of_a_win() {
        let (frames, code) = fixture_game("mg2", "random", 7, TerminalCheck::Decision, 40);
        assert_eq!(code, OutcomeCode::Draw);
        let e = explain_outcome(&frames, &options(code, TerminalCheck::Decision, 40)).unwrap();
        assert_eq!((e.maneuver, e.k_game, e.winner), (40, 40, None));
        assert!(e.conditions.is_empty());
        assert_eq!(e.closest.len(), 2);
        for a in &e.closest {
            assert!(a.held < 3, "{a:?}");
            assert!(a.shortfall > 0.0);
            assert_eq!(
                usize::from(a.held),
                a.conditions.iter().filter(|c| c.holds).count()
            );
            // Under the decision check only frames between maneuvers count.
            assert_eq!(a.time.fract(), 0.0, "{a:?}");
        }
        // The closest approach is the best frame: none counted has more conditions held.
        let sub = explain_outcome(&frames, &options(code, TerminalCheck::Substep, 40)).unwrap();
        for (d, s) in e.closest.iter().zip(&sub.closest) {
            assert!(s.held > d.held || (s.held == d.held && s.shortfall <= d.shortfall));
        }
    }

    #[test]
    fn bad_arguments_are_refused_by_name() {
        let mut f = vec![0.0; 18];
        assert!(frame_geometry(&f[..10], &WinSet::PAPER).is_err());
        f[9 + 5] = f64::NAN;
        let e = frame_geometry(&f, &WinSet::PAPER).unwrap_err().to_string();
        assert!(e.contains("frames[14]"), "{e}");
        f[9 + 5] = 0.0;
        f[9] = -1.0;
        assert!(frame_geometry(&f, &WinSet::PAPER).is_err());
        let bad = WinSet {
            d_max: 0.0,
            ..WinSet::PAPER
        };
        let e = frame_geometry(&[0.0; 9], &bad).unwrap_err().to_string();
        assert!(e.contains("winSet.d_max"), "{e}");
        let o = options(OutcomeCode::Draw, TerminalCheck::Substep, 0);
        let e = explain_outcome(&[0.0; 9], &o).unwrap_err().to_string();
        assert!(e.contains("kGame"), "{e}");
        let o = options(OutcomeCode::Draw, TerminalCheck::Substep, 70);
        assert!(explain_outcome(&[], &o).is_err());
    }

    #[test]
    fn a_line_is_spelled_out_by_the_time_each_maneuver_ends() {
        let line = spell_line(&[[2, 0], [1, 1], [0, 2]], 1.0, 12.0).unwrap();
        assert_eq!(
            line.text,
            "1 s: blue right, red left; 2 s: blue hold, red hold; 3 s: blue left, red right"
        );
        assert_eq!(line.steps.len(), 3);
        assert_eq!(line.steps[1].maneuvers, ["hold", "hold"]);
        assert_eq!((line.steps[2].after, line.steps[2].time), (3.0, 15.0));
        assert_eq!(line.steps[2].label, "+3 s");
        let half = spell_line(&[[1, 2], [0, 0]], 0.5, 0.0).unwrap();
        assert_eq!(
            half.text,
            "0.5 s: blue hold, red right; 1 s: blue left, red left"
        );
        assert_eq!(spell_line(&[], 1.0, 0.0).unwrap().text, "");
        let e = spell_line(&[[0, 0], [1, 3]], 1.0, 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line[1]"), "{e}");
    }
}
