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

/**
 * A number as the page shows it with its unit: metres to 2 decimals, degrees to 1.
 * @param {number} v
 * @param {string} unit `m` or `°`
 */
export function withUnit(v, unit) {
  return unit === 'm' ? `${v.toFixed(2)} m` : `${v.toFixed(1)}${unit}`;
}

/**
 * A limit as the page shows it: as few decimals as it needs ("3 m", "0.1 m", "30°").
 * @param {number} v
 * @param {string} unit
 */
export function limitText(v, unit) {
  const s = String(+v.toFixed(unit === 'm' ? 2 : 1));
  return unit === 'm' ? `${s} m` : `${s}${unit}`;
}

/**
 * One condition in words against its limits: "bearing ψ 27.8° < 30°" (the range with
 * its lower limit too: "0.1 m < range d 2.62 m < 3 m"); one that fails says on which
 * side and what it needed: "range d 3.42 m ≥ 3 m (needs 0.1 m to 3 m)".
 * @param {import('../pkg/smcts_dogfight.js').Condition} c
 * @returns {string}
 */
export function conditionText(c) {
  const v = `${c.label} ${withUnit(c.value, c.unit)}`;
  const lower = c.min === null || c.min === undefined ? null : c.min;
  if (c.holds) {
    const upper = `< ${limitText(c.max, c.unit)}`;
    return lower === null ? `${v} ${upper}` : `${limitText(lower, c.unit)} < ${v} ${upper}`;
  }
  // A condition that fails says which side it fails on, then what it needed: a chained
  // "0.1 m < d 3.42 m ≥ 3 m" reads as a riddle.
  const side = lower !== null && !(c.value > lower) ? `≤ ${limitText(lower, c.unit)}` : `≥ ${limitText(c.max, c.unit)}`;
  const needed = lower === null ? `< ${limitText(c.max, c.unit)}` : `${limitText(lower, c.unit)} to ${limitText(c.max, c.unit)}`;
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
