//! Who leads: an evaluation of a position computed the same way at every maneuver,
//! whoever is flying, and the move list of a game with its key moments (docs/model.md,
//! "The evaluation and the move list").
//!
//! The evaluation is MG-2's value for blue: the value of the two-maneuver matrix game
//! of the paper's shaped reward `R^s` (Eqs. 8-9, the `mg2` tactic's look-ahead),
//! normalised to `[0, 1]` by `(v + w) / (1 + w)` so that 0.5 is even (the shaped game is
//! constant-sum, `R^s_1 + R^s_2 = 1 - w`) and 1 is a sure win for blue. It is neither
//! side's search value: a search's root value depends on its budget and is there only
//! for a searching side, so a chart of it cannot say who leads in a game of MG against
//! MG. One maneuver of look-ahead (MG's own matrix) is too short-sighted: over the
//! paper's four cases it sides with the eventual winner only in the last few maneuvers;
//! two maneuvers see the closing geometry early (the figures are in docs/performance.md,
//! "The evaluation").

use serde::Serialize;

use crate::engine::game::Player;
use crate::model::aircraft::Maneuver;
use crate::model::dogfight::{Dogfight, DogfightState};
use crate::play::explain::PLAYER_NAMES;
use crate::play::tactics::mg_value;

/// Maneuvers of look-ahead in [`evaluation`].
pub const EVALUATION_DEPTH: u8 = 2;

/// A change of the evaluation between two maneuvers larger than this is a key moment
/// (a swing): the evaluation moves by less than 0.05 in nine maneuvers of ten of the
/// paper's games, so a swing is news.
pub const SWING: f64 = 0.05;

/// What the evaluation is, in words (the chart's label).
pub const EVALUATION_LABEL: &str = "Evaluation for blue: the two-maneuver matrix game value of the paper's shaped reward (0.5 = even)";

/// Blue's evaluation of `state` in `[0, 1]` (module docs): above 0.5 blue leads.
pub fn evaluation(game: &Dogfight, state: &DogfightState) -> f64 {
    let w = game.rules().shaping.weight;
    let v = mg_value(game, state, Player::One, EVALUATION_DEPTH);
    ((v + w) / (1.0 + w)).clamp(0.0, 1.0)
}

/// What makes a maneuver a key moment.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum MarkKind {
    /// The other aircraft came into `player`'s win cone (range and bearing inside the
    /// win set's limits, the shaded sector the arena draws).
    EntersCone,
    /// The other aircraft left `player`'s win cone.
    LeavesCone,
    /// The evaluation moved by more than [`SWING`] towards `player`.
    Swing,
    /// `player` won.
    Win,
}

/// A key moment of one maneuver.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Mark {
    /// What happened.
    pub kind: MarkKind,
    /// Whose cone, whose swing, whose win.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "1 | 2"))]
    pub player: u8,
    /// In words ("red enters blue's win cone").
    pub text: String,
}

/// One row of the move list: one maneuver of both aircraft.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MoveRow {
    /// The maneuver's number, 1 for the first.
    pub k: u32,
    /// When it began, s.
    pub start: f64,
    /// When it ended (the game's time after it; a win ends it early), s.
    pub end: f64,
    /// Blue's and red's maneuver.
    pub maneuvers: [Maneuver; 2],
    /// The evaluation after it.
    pub evaluation: f64,
    /// The evaluation after it minus the one before.
    pub change: f64,
    /// Its key moments, if any.
    pub marks: Vec<Mark>,
}

/// The range-and-bearing part of `player`'s win set: the cone the arena shades.
fn in_cone(game: &Dogfight, state: &DogfightState, player: Player) -> bool {
    let w = &game.rules().win_set;
    let r = game.relative(state, player);
    r.range > w.d_min && r.range < w.d_max && r.bearing < w.bearing_max
}

fn name(p: Player) -> &'static str {
    PLAYER_NAMES[p.index()]
}

/// Decimals (2 to 6) that show `x` above `threshold`: a swing of 0.0504 reads
/// "0.0504", not "0.05", the threshold itself.
fn decimals_over(x: f64, threshold: f64) -> usize {
    (2..6)
        .find(|&d| {
            format!("{x:.d$}")
                .parse::<f64>()
                .is_ok_and(|v| v > threshold)
        })
        .unwrap_or(6)
}

/// The row of maneuver `k`, flown as `joint` from `before` (evaluated `before_value`)
/// to `after`.
pub fn move_row(
    game: &Dogfight,
    k: u32,
    joint: [Maneuver; 2],
    (before, before_value): (&DogfightState, f64),
    after: &DogfightState,
) -> MoveRow {
    let value = evaluation(game, after);
    let change = value - before_value;
    let mut marks = Vec::new();
    for p in Player::BOTH {
        let (was, is) = (in_cone(game, before, p), in_cone(game, after, p));
        let (me, other) = (name(p), name(p.other()));
        if !was && is {
            marks.push(Mark {
                kind: MarkKind::EntersCone,
                player: p.number(),
                text: format!("{other} enters {me}'s win cone"),
            });
        } else if was && !is {
            marks.push(Mark {
                kind: MarkKind::LeavesCone,
                player: p.number(),
                text: format!("{other} leaves {me}'s win cone"),
            });
        }
    }
    if change.abs() > SWING {
        let p = if change > 0.0 {
            Player::One
        } else {
            Player::Two
        };
        marks.push(Mark {
            kind: MarkKind::Swing,
            player: p.number(),
            text: format!(
                "the evaluation swings {:+.*} towards {}",
                decimals_over(change.abs(), SWING),
                change,
                name(p)
            ),
        });
    }
    if let crate::model::rules::Status::Won(p) = after.status {
        marks.push(Mark {
            kind: MarkKind::Win,
            player: p.number(),
            text: format!("{} wins", name(p)),
        });
    }
    let dt = game.maneuver_time();
    MoveRow {
        k,
        start: f64::from(k.saturating_sub(1)) * dt,
        end: after.time,
        maneuvers: joint,
        evaluation: value,
        change,
        marks,
    }
}

/// The evaluation at the start and one row per maneuver of `joints` flown from
/// `initial` (a replayed game).
pub fn move_rows(
    game: &Dogfight,
    initial: &DogfightState,
    joints: &[[Maneuver; 2]],
) -> (f64, Vec<MoveRow>) {
    let start = evaluation(game, initial);
    let (mut s, mut v) = (*initial, start);
    let mut rows = Vec::with_capacity(joints.len());
    for (i, &j) in joints.iter().enumerate() {
        let next = game.successors(&s)[j[0].index()][j[1].index()];
        let row = move_row(game, i as u32 + 1, j, (&s, v), &next);
        v = row.evaluation;
        s = next;
        rows.push(row);
    }
    (start, rows)
}

/// How long before the end of a game won by `winner` the evaluation had been on the
/// winner's side without a break, s: from the last maneuver it was on the other side
/// (or even) to the end. `start` and `rows` as [`move_rows`] gives them.
pub fn lead_time(start: f64, rows: &[MoveRow], winner: Player) -> f64 {
    let ahead = |v: f64| match winner {
        Player::One => v > 0.5,
        Player::Two => v < 0.5,
    };
    let end = rows.last().map_or(0.0, |r| r.end);
    // The evaluations in time order: at 0, then after each maneuver.
    let mut since = 0.0;
    let mut led = ahead(start);
    for r in rows {
        if !ahead(r.evaluation) {
            led = false;
        } else if !led {
            led = true;
            since = r.end;
        }
    }
    if led { end - since } else { 0.0 }
}
