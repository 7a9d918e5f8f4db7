// @ts-check
/**
 * The core's words on the shown trajectory, for the readout, the outcome card and the
 * announcements: its geometry frame by frame (`frameGeometry`, cached and extended as a
 * live game grows) and why it ended (`explainOutcome`). Nothing here computes a
 * geometry or a win: every number comes from the wasm.
 */

import { shownOutcome } from './outcome.js';
import { frameLayout } from './arena/geometry.js';

/** @typedef {typeof import('../pkg/smcts_dogfight.js')} Wasm */
/** @typedef {import('../pkg/smcts_dogfight.js').Explanation} Explanation */
/** @typedef {import('../pkg/smcts_dogfight.js').WinSet} WinSet */

/**
 * The strides, the frames' layout, condition names and default win set of a core, read
 * from its description once.
 * @typedef {{ snapshot: number, frames: import('./arena/geometry.js').FrameLayout, geometry: number, conditions: import('../pkg/smcts_dogfight.js').ConditionInfo[], winSet: WinSet }} Layout
 */
/** @type {WeakMap<object, Layout>} */
const layouts = new WeakMap();

/**
 * @param {Wasm} wasm
 * @returns {Layout}
 */
export function layoutOf(wasm) {
  const known = layouts.get(wasm);
  if (known) return known;
  const d = wasm.describe();
  /** @type {Layout} */
  const l = { snapshot: d.snapshotStride, frames: frameLayout(d), geometry: d.geometryStride, conditions: d.winConditions, winSet: d.presets.rules.winSet };
  layouts.set(wasm, l);
  return l;
}

/**
 * The rules of what the session shows: the replayed study's, or the engagement's
 * (fields left out are the core's defaults).
 * @param {import('./session.js').Session} session
 * @returns {{ winSet?: WinSet, check?: import('../pkg/smcts_dogfight.js').TerminalCheck, kGame?: number }}
 */
export function rulesShown(session) {
  const study = session.replayed?.config;
  if (study) return { winSet: study.winSet ?? undefined, check: study.check ?? undefined, kGame: study.kGame ?? undefined };
  const c = session.config;
  return { winSet: c?.rules?.winSet, check: c?.rules?.check, kGame: c?.kGame ?? undefined };
}

/** The last geometry of each core. @type {WeakMap<object, { frames: Float64Array, key: string, geometry: Float64Array }>} */
const cache = new WeakMap();

/**
 * The core's geometry of `frames` under `winSet` (`describe().geometryStride` numbers a
 * frame): the last result is kept, and when `frames` extends the frames it was made
 * of (a live game appends its maneuvers), only the new frames are computed.
 * @param {Wasm} wasm
 * @param {Float64Array} frames
 * @param {WinSet | undefined} winSet
 * @returns {Float64Array}
 */
export function geometryOf(wasm, frames, winSet) {
  const key = JSON.stringify(winSet ?? null);
  const prev = cache.get(wasm);
  if (prev && prev.key === key && prev.frames === frames) return prev.geometry;
  let geometry;
  const n = prev?.frames.length ?? 0;
  if (prev && prev.key === key && n > 0 && frames.length > n && extends_(prev.frames, frames, layoutOf(wasm).snapshot)) {
    const tail = wasm.frameGeometry(frames.subarray(n), winSet);
    geometry = new Float64Array(prev.geometry.length + tail.length);
    geometry.set(prev.geometry);
    geometry.set(tail, prev.geometry.length);
  } else {
    geometry = wasm.frameGeometry(frames, winSet);
  }
  cache.set(wasm, { frames, key, geometry });
  return geometry;
}

/**
 * Does `next` start with `prev`? Its last frame is compared: frames are only ever
 * appended to, so a different trajectory differs there.
 * @param {Float64Array} prev
 * @param {Float64Array} next
 * @param {number} stride
 */
function extends_(prev, next, stride) {
  for (let i = prev.length - stride; i < prev.length; i++) if (!Object.is(prev[i], next[i])) return false;
  return true;
}

/**
 * One frame of a geometry, named.
 * @param {Float64Array} g
 * @param {number} index frame index
 * @param {number} stride `describe().geometryStride`
 * @returns {{ t: number, range: number, bearing: [number, number], angleOff: [number, number], inWinSet: [boolean, boolean] } | null}
 */
export function geometryAt(g, index, stride) {
  const o = index * stride;
  if (index < 0 || o + stride > g.length) return null;
  return {
    t: g[o],
    range: g[o + 1],
    bearing: [g[o + 2], g[o + 4]],
    angleOff: [g[o + 3], g[o + 5]],
    inWinSet: [g[o + 6] === 1, g[o + 7] === 1],
  };
}

/** The last explanation of each session. @type {WeakMap<object, { frames: Float64Array, outcome: string, explanation: Explanation }>} */
const explained = new WeakMap();

/**
 * Why the shown game ended, once the animation has reached its end (no spoilers:
 * null before, and while the game is still on).
 * @param {import('./session.js').Session} session
 * @returns {Explanation | null}
 */
export function explanationShown(session) {
  const s = session.status();
  if (!s) return null;
  const outcome = shownOutcome(s);
  if (outcome === 'ongoing') return null;
  const frames = session.frames;
  const prev = explained.get(session);
  if (prev && prev.frames === frames && prev.outcome === outcome) return prev.explanation;
  const { winSet, check, kGame } = rulesShown(session);
  const explanation = session.wasm.explainOutcome(frames, { outcome: /** @type {import('../pkg/smcts_dogfight.js').OutcomeCode} */ (outcome), winSet, check, kGame });
  explained.set(session, { frames, outcome, explanation });
  return explanation;
}

/** Blue and red, as the page names the aircraft. */
export const NAMES = /** @type {const} */ (['Blue', 'Red']);

/** The page's usual decimals: metres to 2, degrees to 1. @param {string} unit */
const usualDecimals = (unit) => (unit === 'm' ? 2 : 1);

/** More decimals than any double near a limit needs to tell it from the limit. */
const MAX_DECIMALS = 17;

/**
 * A number as the page shows it with its unit: metres to 2 decimals, degrees to 1, or
 * `decimals`.
 * @param {number} v
 * @param {string} unit `m` or `°`
 * @param {number} [decimals]
 */
export function withUnit(v, unit, decimals = usualDecimals(unit)) {
  return unit === 'm' ? `${v.toFixed(decimals)} m` : `${v.toFixed(decimals)}${unit}`;
}

/**
 * A limit as the page shows it: as few decimals as it needs ("3 m", "0.1 m", "30°"), at
 * most the usual or `decimals`.
 * @param {number} v
 * @param {string} unit
 * @param {number} [decimals]
 */
export function limitText(v, unit, decimals = usualDecimals(unit)) {
  const s = String(+v.toFixed(decimals));
  return unit === 'm' ? `${s} m` : `${s}${unit}`;
}

/**
 * The decimals that show a condition's verdict: the usual ones, or as many more as it
 * takes for the rounded value and limits to say it too. Rounding a value that holds
 * can carry it onto its limit ("30.0° < 30°" for 29.97°); rounding never moves a value
 * past a limit, so one that fails needs no more.
 * @param {{ value: number, min?: number | null, max: number, holds: boolean, unit: string }} c
 * @returns {number}
 */
export function decidingDecimals(c) {
  const lower = c.min === null || c.min === undefined ? null : c.min;
  let d = usualDecimals(c.unit);
  if (!c.holds) return d;
  for (; d < MAX_DECIMALS; d++) {
    const r = (/** @type {number} */ x) => Number(x.toFixed(d));
    if (r(c.value) < r(c.max) && (lower === null || r(c.value) > r(lower))) break;
  }
  return d;
}

/**
 * One condition in words against its limits: "bearing ψ 27.8° < 30°" (the range with
 * its lower limit too: "0.1 m < range d 2.62 m < 3 m"); one that fails says on which
 * side and what it needed: "range d 3.42 m ≥ 3 m (needs 0.1 m to 3 m)". The numbers
 * have the digits that decide it ("bearing ψ 29.97° < 30°").
 * @param {import('../pkg/smcts_dogfight.js').Condition} c
 * @returns {string}
 */
export function conditionText(c) {
  const d = decidingDecimals(c);
  const lim = (/** @type {number} */ x) => limitText(x, c.unit, d);
  const v = `${c.label} ${withUnit(c.value, c.unit, d)}`;
  const lower = c.min === null || c.min === undefined ? null : c.min;
  if (c.holds) {
    const upper = `< ${lim(c.max)}`;
    return lower === null ? `${v} ${upper}` : `${lim(lower)} < ${v} ${upper}`;
  }
  // A condition that fails says which side it fails on, then what it needed: a chained
  // "0.1 m < d 3.42 m ≥ 3 m" reads as a riddle.
  const side = lower !== null && !(c.value > lower) ? `≤ ${lim(lower)}` : `≥ ${lim(c.max)}`;
  const needed = lower === null ? `< ${lim(c.max)}` : `${lim(lower)} to ${lim(c.max)}`;
  return `${v} ${side} (needs ${needed})`;
}

/**
 * The outcome in one line: who won, when, and why (or that nobody did).
 * @param {Explanation} e
 * @returns {string}
 */
export function outcomeSummary(e) {
  if (e.winner) {
    const why = e.conditions.map(conditionText).join(', ');
    return `${NAMES[e.winner - 1]} wins at ${e.time.toFixed(2)} s (maneuver ${e.maneuver}): ${why}`;
  }
  return `Draw: no win in K_game = ${e.kGame} maneuvers`;
}
