// @ts-check
/**
 * The move list's pure parts (Node tests them): which row the shown time is in, which
 * rows a scrolled list draws, and a mark's short label. The rows themselves (their
 * maneuvers, evaluations and key moments, with the marks' words) are the core's
 * (`Engagement.lastMove()`, a replay's `moves`).
 */

/** @typedef {import('../pkg/smcts_dogfight.js').MoveRow} MoveRow */

/**
 * A game's move list as the session keeps it: the core's rows and the evaluations of
 * the chart (at the start, then after every maneuver), appended to as a live game goes
 * on, replaced by an engagement's start or a replay.
 */
export class MoveRecord {
  /** @type {MoveRow[]} */
  rows = [];
  /** @type {Array<{ t: number, value: number }>} */
  evaluations = [];

  /**
   * @param {MoveRow[]} rows
   * @param {number} start the evaluation at the start
   */
  reset(rows, start) {
    this.rows = rows;
    this.evaluations = [{ t: 0, value: start }, ...rows.map((r) => ({ t: r.end, value: r.evaluation }))];
  }

  /** @param {MoveRow} row */
  add(row) {
    this.rows.push(row);
    this.evaluations.push({ t: row.end, value: row.evaluation });
  }
}
/** @typedef {import('../pkg/smcts_dogfight.js').Mark} Mark */

/**
 * The index of the row the time `t` (s) is in: the maneuver flown over it (`start < t
 * <= end`); -1 at the start (before any maneuver) or with no rows.
 * @param {ArrayLike<{ start: number, end: number }>} rows in time order
 * @param {number} t
 * @returns {number}
 */
export function rowAt(rows, t) {
  const eps = 1e-9;
  if (!rows.length || t <= rows[0].start + eps) return -1;
  let lo = 0;
  let hi = rows.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (rows[mid].end + eps < t) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/**
 * The rows a list scrolled to `scrollTop` draws, a few beyond its edges: `[from, to)`.
 * A game may be 100,000 maneuvers long, so the list holds only what shows.
 * @param {number} count rows in all
 * @param {number} scrollTop px
 * @param {number} viewport the list's height, px
 * @param {number} rowHeight px
 * @param {number} [spare] rows drawn beyond each edge
 * @returns {[number, number]}
 */
export function visibleRows(count, scrollTop, viewport, rowHeight, spare = 8) {
  const first = Math.floor(Math.max(0, scrollTop) / rowHeight);
  const shown = Math.ceil(Math.max(0, viewport) / rowHeight) + 1;
  return [Math.max(0, first - spare), Math.min(count, first + shown + spare)];
}

/**
 * A mark's label in the list, short (its full words, the core's `text`, are its
 * title): "in blue's cone" when red comes into blue's win cone, "out of blue's cone",
 * "swing +0.07", "blue wins".
 * @param {Mark} mark
 * @param {number} change the row's evaluation change
 * @param {number} [swing] the core's swing threshold (`describe().evaluation.swing`)
 * @returns {string}
 */
export function markLabel(mark, change, swing = 0) {
  const who = mark.player === 1 ? 'blue' : 'red';
  switch (mark.kind) {
    // As many decimals as show it over the threshold (0.0504 is not "0.05").
    case 'swing': {
      const size = Math.abs(change);
      let d = 2;
      while (d < 6 && !(Number(size.toFixed(d)) > swing)) d++;
      return `swing ${change > 0 ? '+' : '−'}${size.toFixed(d)}`;
    }
    case 'win': return `${who} wins`;
    case 'entersCone': return `in ${who}'s cone`;
    default: return `out of ${who}'s cone`;
  }
}
