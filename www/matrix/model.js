// @ts-check
/**
 * The matrix view's numbers and words, no DOM: the policies (the core's) and budgets
 * of the pickers, the presets' table, the log-spaced schedule of budgets, log-scale ticks,
 * the formats of strategies, payoffs and exploitability, the points' normalisation
 * and domains, and the text alternatives of the charts.
 */

import { DASH, formatPercent } from '../shared/format.js';

/**
 * Exploitability is drawn on a log scale; zero (an exact equilibrium), tiny negative
 * float noise and anything below this are drawn at this floor.
 */
export const LOG_FLOOR = 1e-6;

/** @typedef {import('../pkg/smcts_dogfight.js').PolicyLabel} PolicyLabel */

/**
 * The policy the picker starts on: regret matching, the one that provably converges to
 * a Nash equilibrium.
 */
export const DEFAULT_POLICY = 'rm';

/**
 * The picker's policies: the core's (`describe().policies`, with their labels), the
 * default first.
 * @param {readonly PolicyLabel[]} policies
 * @returns {PolicyLabel[]}
 */
export function policyChoices(policies) {
  if (!Array.isArray(policies) || policies.length === 0) throw new TypeError('policies: expected the core\'s describe().policies list');
  return [...policies.filter((p) => p.value === DEFAULT_POLICY), ...policies.filter((p) => p.value !== DEFAULT_POLICY)];
}

/** The iteration budgets of the picker; the default is the last (1e5). */
export const MATRIX_ITERATIONS = Object.freeze([1000, 10000, 100000]);


/**
 * @typedef {{ key: string, label: string, rows: string[], cols: string[], matrix: number[][], note: string }} MatrixPreset
 *   A game of the core's `matrixPresets()` (row-player payoffs; the column player gets
 *   their negative).
 */

/**
 * The core's presets by key (a game lives in Rust once: the page reads the list from
 * the wasm and hands it to the views).
 * @param {MatrixPreset[]} presets
 * @returns {Record<string, MatrixPreset>}
 */
export function presetTable(presets) {
  if (!Array.isArray(presets) || presets.length === 0) throw new TypeError('presets: expected the core\'s matrixPresets() list');
  return Object.fromEntries(presets.map((p) => [p.key, p]));
}

/** The default game key. */
export const DEFAULT_PRESET = 'rps';

// ---------------------------------------------------------------------------------
// Pure helpers

/**
 * Log-spaced iteration budgets for a convergence curve: the 1-2-5 sequence
 * `10, 20, 50, 100, 200, 500, ...` from `start` up to `maxIterations`, always ending
 * with `maxIterations` itself (so the last point is the requested budget). Integers,
 * strictly increasing. A budget below `start` gives `[maxIterations]`.
 * @param {number} maxIterations  a whole number >= 1 (fractions are floored)
 * @param {{ start?: number }} [opts]  smallest budget, default 10
 * @returns {number[]}
 * @throws {RangeError} when `maxIterations` is not a finite number >= 1
 */
export function convergenceSchedule(maxIterations, { start = 10 } = {}) {
  const max = Math.floor(Number(maxIterations));
  if (typeof maxIterations !== 'number' || !Number.isFinite(max) || max < 1) {
    throw new RangeError(`maxIterations: expected a finite number >= 1, got ${String(maxIterations)}`);
  }
  const lo = Math.max(1, Math.floor(Number(start) || 10));
  const out = [];
  // Walk the decades with integer arithmetic so 10^k * 2 never picks up float error.
  for (let decade = 1; decade <= max; decade *= 10) {
    for (const m of [1, 2, 5]) {
      const n = m * decade;
      if (n >= lo && n < max) out.push(n);
    }
  }
  out.push(max);
  return out;
}

/**
 * `v` for a log axis: finite values are clamped below at `floor` (zero and float
 * noise such as -1e-17 become the floor); `NaN` for anything non-finite or missing.
 * @param {unknown} v
 * @param {number} [floor]
 * @returns {number}
 */
export function clampLog(v, floor = LOG_FLOOR) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return NaN;
  return Math.max(v, floor);
}

/**
 * A log-scale axis covering `[min, max]`: the domain `[lo, hi]` widened to whole
 * decades, and the decade ticks inside it (every decade, or every 2nd, 3rd, ...
 * decade when there would be more than `maxTicks`). A single value (`min == max`) is
 * centred in a two-decade domain. Non-positive or non-finite input gives `null`.
 * @param {number} min
 * @param {number} max
 * @param {number} [maxTicks]
 * @returns {{ lo: number, hi: number, ticks: number[] } | null}
 */
export function logTicks(min, max, maxTicks = 8) {
  if (!(Number.isFinite(min) && Number.isFinite(max) && min > 0 && max > 0)) return null;
  if (min > max) [min, max] = [max, min];
  // A small tolerance so 1000 is exactly the decade 3, not 2.9999999999999996.
  let e0 = Math.floor(Math.log10(min) + 1e-9);
  let e1 = Math.ceil(Math.log10(max) - 1e-9);
  if (e1 <= e0) {
    e0 -= 1;
    e1 = e0 + 2;
  }
  const limit = Math.max(2, Math.floor(Number(maxTicks) || 8));
  const step = Math.max(1, Math.ceil((e1 - e0) / (limit - 1)));
  const ticks = [];
  for (let e = e0; e <= e1; e += step) ticks.push(decade(e));
  return { lo: decade(e0), hi: decade(e1), ticks };
}

/** 10^e without the float error of `10 ** -3` (0.0010000000000000002). */
function decade(e) {
  return e >= 0 ? 10 ** e : Number(`1e${e}`);
}

/**
 * Position of `v` in `[lo, hi]` on a log scale: 0 at `lo`, 1 at `hi` (outside that
 * range below 0 or above 1); `NaN` for non-positive input.
 * @param {number} v
 * @param {number} lo
 * @param {number} hi
 * @returns {number}
 */
export function logFraction(v, lo, hi) {
  if (!(v > 0 && lo > 0 && hi > lo)) return NaN;
  return (Math.log10(v) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo));
}

/**
 * An iteration count for an axis or a label: 10, 200, "1k", "20k", "100k", "1M",
 * "2.5M"; en dash when not finite.
 * @param {number} n
 * @returns {string}
 */
export function formatIterations(n) {
  if (typeof n !== 'number' || !Number.isFinite(n)) return DASH;
  const a = Math.abs(n);
  const sign = n < 0 ? '-' : '';
  const trim = (x) => String(+x.toPrecision(3));
  if (a >= 1e9) return `${sign}${trim(a / 1e9)}G`;
  if (a >= 1e6) return `${sign}${trim(a / 1e6)}M`;
  if (a >= 1e3) return `${sign}${trim(a / 1e3)}k`;
  return sign + String(Math.round(a));
}

/**
 * A decade tick of the exploitability axis: "1", "0.1", "0.01", "0.001" and, further
 * out, "1e-4", "1e-6", "1e4"; any other value gets 2 significant digits.
 * @param {number} v
 * @returns {string}
 */
export function formatLogTick(v) {
  if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0) return DASH;
  const e = Math.log10(v);
  const k = Math.round(e);
  if (Math.abs(e - k) < 1e-9) {
    if (k >= -3 && k <= 3) return String(decade(k));
    return `1e${k}`;
  }
  return String(+v.toPrecision(2));
}

/**
 * An exploitability (payoff units) for the result line: 3 significant digits
 * ("0.0147", "0.92", "1.23e-5"), "0" for an exact 0 (or float noise below 1e-12), en
 * dash when not a finite number.
 * @param {unknown} e
 * @returns {string}
 */
export function formatExploitability(e) {
  if (typeof e !== 'number' || !Number.isFinite(e)) return DASH;
  if (Math.abs(e) < 1e-12) return '0';
  if (Math.abs(e) < 1e-3) {
    const [m, x] = e.toExponential(2).split('e');
    return `${+m}e${+x}`;
  }
  return String(+e.toPrecision(3));
}

/**
 * A mixed strategy as "rock 33.4% · paper 33.2% · scissors 33.4%" (names default to
 * 1, 2, ...); en dash for a missing strategy.
 * @param {number[] | null | undefined} probs
 * @param {string[]} [names]
 * @returns {string}
 */
export function formatStrategy(probs, names = []) {
  if (!Array.isArray(probs) || probs.length === 0) return DASH;
  return probs.map((p, i) => `${names[i] ?? String(i + 1)} ${formatPercent(p, 1)}`).join(' \u00b7 ');
}

/**
 * The payoff of a table cell: integers as is, other values with up to 3 decimals
 * ("0.5", "-1", "0.333"); en dash for a bad entry.
 * @param {unknown} v
 * @returns {string}
 */
export function formatPayoff(v) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return DASH;
  const s = String(+v.toFixed(3));
  return s === '-0' ? '0' : s.replace('-', '\u2212'); // a real minus sign reads better
}

/**
 * The short label of a policy value among the core's policies ("rm" -> "RM+"); the
 * value itself when unknown.
 * @param {string} policy
 * @param {readonly PolicyLabel[]} [policies] `describe().policies`
 * @returns {string}
 */
export function policyLabel(policy, policies = []) {
  return policies.find((p) => p.value === policy)?.short ?? String(policy ?? '');
}

function numberArray(a) {
  return Array.isArray(a) ? a.map((v) => (typeof v === 'number' ? v : NaN)) : null;
}

/**
 * Cleans the points the integrator passes: keeps objects with a finite positive
 * `iterations`, sorts them by it (searches may finish out of order in a pool) and
 * turns a missing or non-numeric field into `NaN` / `null`, so the charts and the
 * result line never see `undefined`.
 * @param {unknown} points
 * @returns {{iterations: number, exploitability: number, row: number[] | null, col: number[] | null, value: number, nashRow: number[] | null, nashCol: number[] | null}[]}
 */
export function normalizePoints(points) {
  if (!Array.isArray(points)) return [];
  return points
    .filter((p) => p && typeof p === 'object' && typeof p.iterations === 'number'
      && Number.isFinite(p.iterations) && p.iterations > 0)
    .map((p) => ({
      iterations: p.iterations,
      exploitability: typeof p.exploitability === 'number' ? p.exploitability : NaN,
      row: numberArray(p.row),
      col: numberArray(p.col),
      value: typeof p.value === 'number' ? p.value : NaN,
      nashRow: numberArray(p.nashRow),
      nashCol: numberArray(p.nashCol),
    }))
    .sort((a, b) => a.iterations - b.iterations);
}

/**
 * The log x domain of the charts: the iterations of the points and of the expected
 * schedule (so the axis does not jump while progress arrives); `null` when there is
 * nothing to show.
 * @param {{iterations: number}[]} points  normalised points
 * @param {number[]} [schedule]
 * @returns {{ lo: number, hi: number, ticks: number[] } | null}
 */
export function iterationDomain(points, schedule = []) {
  const xs = [...points.map((p) => p.iterations), ...(Array.isArray(schedule) ? schedule : [])]
    .filter((x) => Number.isFinite(x) && x > 0);
  if (xs.length === 0) return null;
  return logTicks(Math.min(...xs), Math.max(...xs));
}

/**
 * The log y domain of the exploitability chart over the points' clamped
 * exploitabilities; `null` when none is finite.
 * @param {{exploitability: number}[]} points  normalised points
 * @returns {{ lo: number, hi: number, ticks: number[] } | null}
 */
export function exploitabilityDomain(points) {
  const ys = points.map((p) => clampLog(p.exploitability)).filter(Number.isFinite);
  if (ys.length === 0) return null;
  return logTicks(Math.min(...ys), Math.max(...ys), 6);
}

/**
 * The result line: the row (and column) player's final strategy against the exact
 * Nash strategy, the exploitability and the game's value, for the last (largest
 * budget) of `points`. `running` marks an unfinished run.
 * @param {unknown} points
 * @param {{ rows?: string[], cols?: string[], policy?: string, policies?: readonly PolicyLabel[], running?: boolean }} [opts]
 * @returns {string}
 */
export function formatResult(points, { rows = [], cols = [], policy = '', policies = [], running = false } = {}) {
  const pts = normalizePoints(points);
  if (pts.length === 0) return running ? 'Running\u2026' : 'Press Run to watch the search converge.';
  const last = pts[pts.length - 1];
  const head = `${policy ? `${policyLabel(policy, policies)}, ` : ''}${formatIterations(last.iterations)} iterations`;
  const parts = [
    `${running ? 'Running\u2026 ' : ''}${head}: row player ${formatStrategy(last.row, rows)} `
      + `(Nash ${formatStrategy(last.nashRow, rows)})`,
    `column player ${formatStrategy(last.col, cols)} (Nash ${formatStrategy(last.nashCol, cols)})`,
    `exploitability ${formatExploitability(last.exploitability)}`,
    `game value ${formatPayoff(last.value)}`,
  ];
  return parts.join('; ');
}

/**
 * A one-sentence text alternative of the exploitability chart.
 * @param {unknown} points
 * @returns {string}
 */
export function describeConvergence(points) {
  const pts = normalizePoints(points);
  if (pts.length === 0) return 'Exploitability against iterations: no data yet.';
  const a = pts[0];
  const b = pts[pts.length - 1];
  if (pts.length === 1) {
    return `Exploitability ${formatExploitability(a.exploitability)} after ${formatIterations(a.iterations)} iterations.`;
  }
  return `Exploitability against iterations (log-log): ${formatExploitability(a.exploitability)} after `
    + `${formatIterations(a.iterations)}, ${formatExploitability(b.exploitability)} after `
    + `${formatIterations(b.iterations)} iterations.`;
}

/**
 * A one-sentence text alternative of the strategy chart.
 * @param {unknown} points
 * @param {string[]} [rows]
 * @returns {string}
 */
export function describeStrategy(points, rows = []) {
  const pts = normalizePoints(points);
  if (pts.length === 0) return 'Row player strategy against iterations: no data yet.';
  const last = pts[pts.length - 1];
  return `Row player strategy after ${formatIterations(last.iterations)} iterations: `
    + `${formatStrategy(last.row, rows)}; Nash ${formatStrategy(last.nashRow, rows)}.`;
}
