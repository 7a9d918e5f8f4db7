// @ts-check
/**
 * A teaching view of the SMCTS engine on a one-shot zero-sum matrix game: pick a game
 * and a selection policy, press Run, and watch the exploitability of the engine's
 * final mixed strategy fall (or not) as the iteration budget grows, and the row
 * player's strategy settle on the exact Nash strategy.
 *
 * The view does not run searches itself: `onRun` hands the integrator the matrix, the
 * policy and a log-spaced schedule of budgets; the integrator runs one
 * `matrixSearch(matrix, { policy, iterations, final: "mixed", seed })` per budget
 * (in a worker) and feeds the results back with `showProgress` / `showResult`.
 *
 * DOM is built with `createElement` + `textContent` only and carries no inline styles
 * or handlers, so the view works under a strict Content-Security-Policy; the layout
 * is `matrix-view.css` (which also gives the canvases their CSS size: it is required).
 * Chart colours are read from the CSS custom properties `--fg --bg --muted --grid
 * --accent --blue --red` at every draw, with light-theme fallbacks.
 *
 * The pure helpers (schedule, log-scale ticks, formatting, point normalisation) are
 * exported for the tests and for the integrator.
 */

import { readTheme, fitCanvas } from '../canvas/canvas.js';
import { DASH, formatPercent } from '../shared/format.js';

/**
 * Exploitability is drawn on a log scale; zero (an exact equilibrium), tiny negative
 * float noise and anything below this are drawn at this floor.
 */
export const LOG_FLOOR = 1e-6;

/**
 * The selection policies of `matrixSearch`, in the order of the picker (regret
 * matching first: it is the one that provably converges to a Nash equilibrium).
 */
export const MATRIX_POLICIES = Object.freeze([
  Object.freeze({ value: 'rm', label: 'Regret matching plus (RM+)', short: 'RM+' }),
  Object.freeze({ value: 'exp3', label: 'Variance-reduced EXP3 (EXP3-VR)', short: 'EXP3-VR' }),
  Object.freeze({ value: 'ucb1', label: 'UCB1 (DUCT)', short: 'UCB1' }),
  Object.freeze({ value: 'thompson', label: 'Thompson sampling', short: 'Thompson' }),
  Object.freeze({ value: 'ucb1-tuned', label: 'UCB1-Tuned', short: 'UCB1-Tuned' }),
]);

/** The iteration budgets of the picker; the default is the last (1e5). */
export const MATRIX_ITERATIONS = Object.freeze([1000, 10000, 100000]);

/**
 * The panels' element factory: `el(tag, { class, ...attributes }, text)`, text by
 * `textContent` only (so no markup is ever parsed, as the CSP wants).
 * @param {Document} doc
 * @returns {(tag: string, attrs?: Record<string, string>, text?: string | null) => any}
 */
export function elementMaker(doc) {
  return (tag, attrs = {}, text) => {
    const e = doc.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === 'class') e.className = v;
      else e.setAttribute(k, v);
    }
    if (text != null) e.textContent = text;
    return e;
  };
}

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
 * The label of a policy value ("rm" -> "RM"); the value itself when unknown.
 * @param {string} policy
 * @returns {string}
 */
export function policyLabel(policy) {
  return MATRIX_POLICIES.find((p) => p.value === policy)?.short ?? String(policy ?? '');
}

/**
 * Checks a payoff matrix the way the wasm does (1 to 9 rows of equal length 1 to 9,
 * finite numbers) and returns a copy, so that a bad preset fails here with a clear
 * message rather than later inside a worker.
 * @param {unknown} matrix
 * @returns {number[][]}
 * @throws {TypeError}
 */
export function checkMatrix(matrix) {
  if (!Array.isArray(matrix) || matrix.length < 1 || matrix.length > 9) {
    throw new TypeError('matrix: expected 1 to 9 rows');
  }
  const cols = Array.isArray(matrix[0]) ? matrix[0].length : 0;
  if (cols < 1 || cols > 9) throw new TypeError('matrix: expected 1 to 9 columns');
  return matrix.map((row, i) => {
    if (!Array.isArray(row) || row.length !== cols) {
      throw new TypeError(`matrix[${i}]: expected ${cols} entries like row 0`);
    }
    return row.map((v, j) => {
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        throw new TypeError(`matrix[${i}][${j}]: expected a finite number`);
      }
      return v;
    });
  });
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
 * @param {{ rows?: string[], cols?: string[], policy?: string, running?: boolean }} [opts]
 * @returns {string}
 */
export function formatResult(points, { rows = [], cols = [], policy = '', running = false } = {}) {
  const pts = normalizePoints(points);
  if (pts.length === 0) return running ? 'Running\u2026' : 'Press Run to watch the search converge.';
  const last = pts[pts.length - 1];
  const head = `${policy ? `${policyLabel(policy)}, ` : ''}${formatIterations(last.iterations)} iterations`;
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

// ---------------------------------------------------------------------------------
// Colours

/**
 * The colour of action `i` of the row player: blue, red, accent, then the text
 * colours (the presets have at most 5 actions; beyond that the colours repeat and the
 * legend tells them apart).
 * @param {ReturnType<typeof readTheme>} theme
 * @param {number} i
 * @returns {string}
 */
export function actionColor(theme, i) {
  const palette = [theme.blue, theme.red, theme.accent, theme.fg, theme.muted];
  return palette[((i % palette.length) + palette.length) % palette.length];
}

function setFont(ctx, theme, size, weight = 'normal') {
  ctx.font = `${weight} ${size}px ${theme.font}`;
}

function textWidth(ctx, s) {
  const m = ctx.measureText(s);
  return m && Number.isFinite(m.width) ? m.width : s.length * 6;
}

function clear(ctx, theme, width, height) {
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  ctx.fillStyle = theme.bg;
  ctx.fillRect(0, 0, width, height);
}

function emptyMessage(ctx, theme, width, height, text) {
  setFont(ctx, theme, 12);
  ctx.fillStyle = theme.muted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, width / 2, height / 2);
}

/** Draws a chart title at the top left and returns where it ends (CSS px). */
function title(ctx, theme, text, x) {
  setFont(ctx, theme, 12, '600');
  ctx.fillStyle = theme.fg;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(text, x, 4);
  return x + textWidth(ctx, text);
}

const LEGEND_ROW = 15; // CSS px per legend row
const SWATCH = 20; // swatch line + gap before the text

/**
 * Places legend entries right-aligned: on the title's line when they all fit to the
 * right of it, else on as many rows under the title as the width needs (a narrow
 * screen or many actions). Returns each entry's `{ x, y }` (swatch start, text
 * middle) and the y where the plot may start.
 * @param {number[]} widths  text widths of the entries (CSS px)
 * @param {number} titleEnd  x where the title ends
 * @param {number} left  leftmost x the legend may use
 * @param {number} right  rightmost x
 * @param {number} plotTop  the plot's top when the legend shares the title's line
 * @returns {{ positions: {x: number, y: number}[], top: number }}
 */
export function legendLayout(widths, titleEnd, left, right, plotTop) {
  const gap = 10;
  const sizes = widths.map((w) => SWATCH + (Number.isFinite(w) ? w : 0));
  const total = sizes.reduce((a, b) => a + b, 0) + gap * Math.max(0, sizes.length - 1);
  if (sizes.length === 0) return { positions: [], top: plotTop };
  if (right - total >= titleEnd + 16) {
    let x = right - total;
    const positions = sizes.map((w) => {
      const at = { x, y: 11 };
      x += w + gap;
      return at;
    });
    return { positions, top: plotTop };
  }
  // Greedy rows, each right-aligned; an entry wider than the room gets a row alone.
  const rows = [];
  let row = [];
  let used = 0;
  sizes.forEach((w, i) => {
    const need = row.length ? used + gap + w : w;
    if (row.length && need > right - left) {
      rows.push(row);
      row = [];
      used = 0;
    }
    used = row.length ? used + gap + w : w;
    row.push(i);
  });
  rows.push(row);
  const positions = new Array(sizes.length);
  rows.forEach((r, k) => {
    const width = r.reduce((a, i) => a + sizes[i], 0) + gap * (r.length - 1);
    let x = Math.max(left, right - width);
    for (const i of r) {
      positions[i] = { x, y: 11 + LEGEND_ROW * (k + 1) };
      x += sizes[i] + gap;
    }
  });
  return { positions, top: plotTop + LEGEND_ROW * rows.length };
}

function drawLegend(ctx, theme, items, titleEnd, left, right, plotTop) {
  setFont(ctx, theme, 11);
  const { positions, top } = legendLayout(items.map((it) => textWidth(ctx, it.text)), titleEnd, left, right, plotTop);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  items.forEach((it, i) => legendSwatch(ctx, it, positions[i].x, positions[i].y, theme));
  return top;
}

// Plot-area margins (CSS px): room for the y tick labels on the left and the x tick
// labels plus axis title below.
const MARGIN = Object.freeze({ left: 50, right: 14, top: 24, bottom: 32 });

function xAxis(ctx, theme, xd, plot, label) {
  const { x0, x1, y1 } = plot;
  setFont(ctx, theme, 11);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const t of xd.ticks) {
    const x = x0 + logFraction(t, xd.lo, xd.hi) * (x1 - x0);
    ctx.strokeStyle = theme.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(Math.round(x) + 0.5, plot.y0);
    ctx.lineTo(Math.round(x) + 0.5, y1);
    ctx.stroke();
    ctx.fillStyle = theme.muted;
    ctx.fillText(formatIterations(t), x, y1 + 4);
  }
  ctx.textAlign = 'right';
  ctx.fillText(label, x1, y1 + 17);
}

function frame(ctx, theme, plot) {
  ctx.strokeStyle = theme.muted;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(plot.x0 + 0.5, plot.y0);
  ctx.lineTo(plot.x0 + 0.5, plot.y1 + 0.5);
  ctx.lineTo(plot.x1, plot.y1 + 0.5);
  ctx.stroke();
}

/**
 * Draws the convergence chart on `canvas`: exploitability against iterations, both on
 * log scales, as a line with a marker per point (a hollow marker where the value was
 * clamped at `LOG_FLOOR`), with a dotted `1/sqrt(n)` guide from the first point for
 * the rate regret matching is known to achieve. `schedule` fixes the x range while a
 * run is in progress. Returns what was drawn, for the tests: `null` when the canvas
 * is not laid out, else `{ markers, domain }`.
 * @param {HTMLCanvasElement} canvas
 * @param {unknown} points
 * @param {{ schedule?: number[], title?: string }} [opts]
 * @returns {{ markers: {x: number, y: number, clamped: boolean}[], domain: {x: object, y: object} | null } | null}
 */
export function drawConvergence(canvas, points, opts = {}) {
  const fit = fitCanvas(canvas, { laidOut: true });
  if (!fit) return null;
  const { ctx, width, height } = fit;
  const theme = readTheme(canvas);
  const pts = normalizePoints(points);
  clear(ctx, theme, width, height);
  const titleEnd = title(ctx, theme, opts.title ?? 'Exploitability of the final strategies', MARGIN.left);
  const xd = iterationDomain(pts, opts.schedule);
  const yd = exploitabilityDomain(pts);
  if (!xd || !yd) {
    emptyMessage(ctx, theme, width, height, pts.length ? 'No finite exploitability yet' : 'Press Run to see the convergence');
    return { markers: [], domain: null };
  }
  // The 1/sqrt(n) guide starts at the first finite point (and needs a second one).
  const anchor = pts.length > 1 ? pts.find((p) => Number.isFinite(clampLog(p.exploitability))) : undefined;
  /** @type {Array<{ text: string, color: string, dash: number[] }>} */
  const items = [{ text: 'exploitability', color: theme.accent, dash: [] }];
  if (anchor) items.push({ text: '\u221d 1/\u221an', color: theme.muted, dash: [2, 4] });
  const top = drawLegend(ctx, theme, items, titleEnd, MARGIN.left, width - MARGIN.right, MARGIN.top);
  const plot = { x0: MARGIN.left, x1: width - MARGIN.right, y0: top, y1: height - MARGIN.bottom };
  if (plot.x1 - plot.x0 < 20 || plot.y1 - plot.y0 < 20) return { markers: [], domain: { x: xd, y: yd } };
  const sx = (v) => plot.x0 + logFraction(v, xd.lo, xd.hi) * (plot.x1 - plot.x0);
  const sy = (v) => plot.y1 - logFraction(v, yd.lo, yd.hi) * (plot.y1 - plot.y0);

  // Horizontal grid and y ticks.
  setFont(ctx, theme, 11);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const t of yd.ticks) {
    const y = Math.round(sy(t)) + 0.5;
    ctx.strokeStyle = theme.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(plot.x0, y);
    ctx.lineTo(plot.x1, y);
    ctx.stroke();
    ctx.fillStyle = theme.muted;
    ctx.fillText(formatLogTick(t), plot.x0 - 5, y);
  }
  xAxis(ctx, theme, xd, plot, 'iterations (log)');
  frame(ctx, theme, plot);

  ctx.save();
  ctx.beginPath();
  ctx.rect(plot.x0, plot.y0 - 4, plot.x1 - plot.x0 + 4, plot.y1 - plot.y0 + 8);
  ctx.clip();

  // The 1/sqrt(n) guide, anchored at the first finite point and drawn to the end of
  // the x range: a slope to compare the measured curve with, not a prediction.
  if (anchor) {
    const e0 = clampLog(anchor.exploitability);
    const n0 = anchor.iterations;
    const n1 = xd.hi;
    ctx.strokeStyle = theme.muted;
    ctx.lineWidth = 1;
    ctx.setLineDash([2, 4]);
    ctx.beginPath();
    ctx.moveTo(sx(n0), sy(e0));
    ctx.lineTo(sx(n1), sy(e0 * Math.sqrt(n0 / n1)));
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // The measured curve: a line through the finite points (NaN leaves a gap).
  ctx.strokeStyle = theme.accent;
  ctx.lineWidth = 2;
  ctx.lineJoin = 'round';
  ctx.beginPath();
  let pen = false;
  const markers = [];
  for (const p of pts) {
    const v = clampLog(p.exploitability);
    if (!Number.isFinite(v)) {
      pen = false;
      continue;
    }
    const x = sx(p.iterations);
    const y = sy(v);
    if (pen) ctx.lineTo(x, y);
    else ctx.moveTo(x, y);
    pen = true;
    markers.push({ x, y, clamped: !(p.exploitability > LOG_FLOOR) });
  }
  ctx.stroke();
  for (const m of markers) {
    ctx.beginPath();
    ctx.arc(m.x, m.y, 3.5, 0, 2 * Math.PI);
    if (m.clamped) {
      // At (or below) the floor: hollow, since the true value is lower than drawn.
      ctx.fillStyle = theme.bg;
      ctx.fill();
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = theme.accent;
      ctx.stroke();
    } else {
      ctx.fillStyle = theme.accent;
      ctx.fill();
    }
  }
  ctx.restore();

  return { markers, domain: { x: xd, y: yd } };
}

function legendSwatch(ctx, item, x, y, theme) {
  ctx.strokeStyle = item.color;
  ctx.lineWidth = 2;
  ctx.setLineDash(item.dash);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + 16, y);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = theme.fg;
  ctx.fillText(item.text, x + 20, y);
}

/**
 * Draws the row player's strategy against iterations (log x, probability 0..1): one
 * solid line per action and, in the same colour, a dashed horizontal line at its
 * exact Nash probability (from the last point's `nashRow`). Returns `null` when the
 * canvas is not laid out, else `{ lines, nash }` (pixel polylines per action and the
 * Nash line heights), for the tests.
 * @param {HTMLCanvasElement} canvas
 * @param {unknown} points
 * @param {{ rows?: string[], schedule?: number[], title?: string }} [opts]
 * @returns {{ lines: {x: number, y: number}[][], nash: number[] } | null}
 */
export function drawStrategy(canvas, points, opts = {}) {
  const fit = fitCanvas(canvas, { laidOut: true });
  if (!fit) return null;
  const { ctx, width, height } = fit;
  const theme = readTheme(canvas);
  const pts = normalizePoints(points);
  const names = Array.isArray(opts.rows) ? opts.rows : [];
  clear(ctx, theme, width, height);
  const titleEnd = title(ctx, theme, opts.title ?? 'Row player\u2019s strategy (dashed: Nash)', MARGIN.left);
  const xd = iterationDomain(pts, opts.schedule);
  const withRow = /** @type {Array<(typeof pts)[number] & { row: number[] }>} */ (pts.filter((p) => Array.isArray(p.row) && p.row.length > 0));
  if (!xd || withRow.length === 0) {
    emptyMessage(ctx, theme, width, height, 'Press Run to see the strategy');
    return { lines: [], nash: [] };
  }
  const k = Math.max(...withRow.map((p) => p.row.length));
  const items = Array.from({ length: k }, (_, i) => ({ text: names[i] ?? String(i + 1), color: actionColor(theme, i), dash: [] }));
  // A little headroom so a line at 100% is not drawn on the legend.
  const top = drawLegend(ctx, theme, items, titleEnd, MARGIN.left, width - MARGIN.right, MARGIN.top) + 4;
  const plot = { x0: MARGIN.left, x1: width - MARGIN.right, y0: top, y1: height - MARGIN.bottom };
  if (plot.x1 - plot.x0 < 20 || plot.y1 - plot.y0 < 20) return { lines: [], nash: [] };
  const sx = (v) => plot.x0 + logFraction(v, xd.lo, xd.hi) * (plot.x1 - plot.x0);
  const sy = (p) => plot.y1 - Math.min(1, Math.max(0, p)) * (plot.y1 - plot.y0);

  setFont(ctx, theme, 11);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const t of [0, 0.5, 1]) {
    const y = Math.round(sy(t)) + 0.5;
    ctx.strokeStyle = theme.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(plot.x0, y);
    ctx.lineTo(plot.x1, y);
    ctx.stroke();
    ctx.fillStyle = theme.muted;
    ctx.fillText(`${t * 100}%`, plot.x0 - 5, y);
  }
  xAxis(ctx, theme, xd, plot, 'iterations (log)');
  frame(ctx, theme, plot);

  const nashRow = [...pts].reverse().find((p) => Array.isArray(p.nashRow))?.nashRow ?? [];
  const nash = [];
  // Nash lines first, so the measured lines are drawn over them.
  ctx.lineWidth = 1.5;
  ctx.setLineDash([6, 4]);
  for (let i = 0; i < k; i++) {
    const q = nashRow[i];
    if (!Number.isFinite(q)) {
      nash.push(NaN);
      continue;
    }
    const y = sy(q);
    nash.push(y);
    ctx.strokeStyle = actionColor(theme, i);
    ctx.globalAlpha = 0.7;
    ctx.beginPath();
    ctx.moveTo(plot.x0, y);
    ctx.lineTo(plot.x1, y);
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);

  const lines = [];
  for (let i = 0; i < k; i++) {
    const line = [];
    ctx.strokeStyle = actionColor(theme, i);
    ctx.fillStyle = actionColor(theme, i);
    ctx.lineWidth = 2;
    ctx.beginPath();
    let pen = false;
    for (const p of withRow) {
      const v = p.row[i];
      if (!Number.isFinite(v)) {
        pen = false;
        continue;
      }
      const x = sx(p.iterations);
      const y = sy(v);
      if (pen) ctx.lineTo(x, y);
      else ctx.moveTo(x, y);
      pen = true;
      line.push({ x, y });
    }
    ctx.stroke();
    // A single point is not a line: mark every point so one point still shows.
    for (const { x, y } of line) {
      ctx.beginPath();
      ctx.arc(x, y, 2.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    lines.push(line);
  }

  return { lines, nash };
}

// ---------------------------------------------------------------------------------
// The panel

function resolvePreset(preset, known) {
  if (typeof preset === 'string') {
    const p = known[preset];
    if (!p) throw new RangeError(`preset: unknown game "${preset}" (known: ${Object.keys(known).join(', ')})`);
    return { key: preset, ...p };
  }
  if (!preset || typeof preset !== 'object') throw new TypeError('preset: expected a preset key or { label, rows, cols, matrix }');
  const matrix = checkMatrix(preset.matrix);
  const key = Object.keys(known).find((k) => known[k] === preset)
    ?? (typeof preset.key === 'string' && known[preset.key] ? preset.key : 'custom');
  const labels = (names, n, what) => {
    if (names == null) return Array.from({ length: n }, (_, i) => String(i + 1));
    if (!Array.isArray(names) || names.length !== n) throw new TypeError(`preset.${what}: expected ${n} labels`);
    return names.map(String);
  };
  return {
    key,
    label: typeof preset.label === 'string' ? preset.label : 'Custom game',
    rows: labels(preset.rows, matrix.length, 'rows'),
    cols: labels(preset.cols, matrix[0].length, 'cols'),
    matrix,
    note: typeof preset.note === 'string' ? preset.note : '',
  };
}

/**
 * Builds the matrix-game panel in `container` (appended; `destroy()` removes it):
 * game, policy and iteration pickers with a Run button, the payoff table, the
 * exploitability chart (`data-testid="matrix-chart"`), the strategy chart
 * (`data-testid="matrix-strategy"`) and the result line (`data-testid="matrix-result"`,
 * whose `data-exploitability` is the last point's exploitability and `data-state` is
 * `idle`, `running` or `done`).
 *
 * Run calls `onRun({ matrix, policy, iterations, schedule, presetKey })` (a fresh
 * copy of the matrix; `schedule = convergenceSchedule(iterations)`). The view does not
 * set itself busy: the integrator calls `setBusy(true)` when it starts the searches
 * and `setBusy(false)` when they end (busy disables the pickers and Run, so the game
 * cannot change under a run). A sync throw or a rejected promise from `onRun` is
 * shown in the result line (`data-state="error"`).
 *
 * @param {HTMLElement} container
 * @param {{ presets?: MatrixPreset[], onRun?: (run: {matrix: number[][], policy: string, iterations: number, schedule: number[], presetKey: string}) => unknown, preset?: string, policy?: string, iterations?: number }} [options]
 * @returns {{ showGame(preset: string | {label?: string, rows?: string[], cols?: string[], matrix: number[][]}): void, showProgress(points: object[]): void, showResult(points: object[]): void, showError(error: unknown): void, setBusy(busy: boolean): void, redraw(): void, destroy(): void }}
 */
export function renderMatrixView(container, { presets, onRun, preset = DEFAULT_PRESET, policy = 'rm', iterations = 100000 } = {}) {
  if (!container || typeof container.appendChild !== 'function') {
    throw new TypeError('renderMatrixView: container must be an element');
  }
  const known = presetTable(/** @type {MatrixPreset[]} */ (presets));
  const el = elementMaker(container.ownerDocument ?? globalThis.document);
  const uid = `mv${Math.random().toString(36).slice(2, 8)}`;

  const root = el('section', { class: 'mv-panel', 'aria-label': 'Matrix game: convergence of the selection policies' });

  // Controls.
  const controls = el('div', { class: 'mv-controls' });
  const field = (labelText, select) => {
    const id = `${uid}-${select.getAttribute('data-testid')}`;
    select.setAttribute('id', id);
    const wrap = el('div', { class: 'mv-field' });
    wrap.append(el('label', { for: id }, labelText), select);
    return wrap;
  };
  const gameSelect = el('select', { 'data-testid': 'matrix-game' });
  for (const [k, p] of Object.entries(known)) gameSelect.append(el('option', { value: k }, p.label));
  let customOption = null;
  const policySelect = el('select', { 'data-testid': 'matrix-policy' });
  for (const p of MATRIX_POLICIES) policySelect.append(el('option', { value: p.value }, p.label));
  policySelect.value = MATRIX_POLICIES.some((p) => p.value === policy) ? policy : 'rm';
  const iterSelect = el('select', { 'data-testid': 'matrix-iterations' });
  for (const n of MATRIX_ITERATIONS) iterSelect.append(el('option', { value: String(n) }, n.toLocaleString('en-US')));
  iterSelect.value = String(MATRIX_ITERATIONS.includes(iterations) ? iterations : 100000);
  const runButton = el('button', { type: 'button', class: 'mv-run', 'data-testid': 'matrix-run' }, 'Run');
  controls.append(field('Game', gameSelect), field('Policy', policySelect), field('Iterations', iterSelect), runButton);

  const note = el('p', { class: 'mv-note', 'data-testid': 'matrix-note' });

  // Payoff table.
  // Focusable, so that a keyboard can scroll it when it is wider than a phone.
  const tableWrap = el('div', { class: 'mv-table-wrap', tabindex: '0', role: 'group', 'aria-label': 'Payoff table' });
  const table = el('table', { class: 'mv-table', 'data-testid': 'matrix-table' });
  tableWrap.append(table);

  // Charts: each canvas is an image with a text alternative kept in step with it.
  const charts = el('div', { class: 'mv-charts' });
  const chart = el('canvas', { class: 'mv-chart', 'data-testid': 'matrix-chart', role: 'img' });
  const strategyChart = el('canvas', { class: 'mv-chart mv-chart-strategy', 'data-testid': 'matrix-strategy', role: 'img' });
  charts.append(chart, strategyChart);

  const result = el('p', { class: 'mv-result', 'data-testid': 'matrix-result', 'aria-live': 'polite', 'data-state': 'idle' });

  root.append(controls, note, tableWrap, charts, result);
  container.appendChild(root);

  let game = null;
  let points = [];
  let schedule = [];
  let runPolicy = policySelect.value;
  let busy = false;
  let destroyed = false;
  /** @type {{ rows: HTMLElement[], cols: HTMLElement[] }} */
  let nashCells = { rows: [], cols: [] };

  function buildTable() {
    const nRows = game.matrix.length;
    const nCols = game.matrix[0].length;
    const caption = el('caption', {}, `${game.label}: payoff to the row player (the column player gets the negative)`);
    const thead = el('thead');
    const top = el('tr');
    top.append(el('td', { class: 'mv-corner' }), el('th', { scope: 'colgroup', colspan: String(nCols), class: 'mv-side' }, 'Column player'), el('td', { class: 'mv-corner' }));
    const head = el('tr');
    head.append(el('th', { class: 'mv-side' }, 'Row player'));
    for (const c of game.cols) head.append(el('th', { scope: 'col' }, c));
    head.append(el('th', { scope: 'col', class: 'mv-nash-head' }, 'Nash'));
    thead.append(top, head);
    const tbody = el('tbody');
    nashCells = { rows: [], cols: [] };
    for (let i = 0; i < nRows; i++) {
      const tr = el('tr');
      tr.append(el('th', { scope: 'row' }, game.rows[i]));
      for (let j = 0; j < nCols; j++) {
        const v = game.matrix[i][j];
        const sign = v > 0 ? 'mv-pos' : v < 0 ? 'mv-neg' : 'mv-zero';
        tr.append(el('td', { class: `mv-cell ${sign}` }, formatPayoff(v)));
      }
      const nc = el('td', { class: 'mv-nash' }, DASH);
      nashCells.rows.push(nc);
      tr.append(nc);
      tbody.append(tr);
    }
    const tfoot = el('tfoot');
    const foot = el('tr');
    foot.append(el('th', { scope: 'row', class: 'mv-nash-head' }, 'Nash'));
    for (let j = 0; j < nCols; j++) {
      const nc = el('td', { class: 'mv-nash' }, DASH);
      nashCells.cols.push(nc);
      foot.append(nc);
    }
    foot.append(el('td', { class: 'mv-corner' }));
    tfoot.append(foot);
    table.replaceChildren(caption, thead, tbody, tfoot);
  }

  function fillNash() {
    const last = points[points.length - 1];
    nashCells.rows.forEach((c, i) => { c.textContent = formatPercent(last?.nashRow?.[i], 1); });
    nashCells.cols.forEach((c, j) => { c.textContent = formatPercent(last?.nashCol?.[j], 1); });
  }

  function redraw() {
    if (destroyed || !game) return;
    drawConvergence(chart, points, { schedule });
    drawStrategy(strategyChart, points, { rows: game.rows, schedule });
    chart.setAttribute('aria-label', describeConvergence(points));
    strategyChart.setAttribute('aria-label', describeStrategy(points, game.rows));
  }

  function updateResult(state) {
    result.textContent = formatResult(points, {
      rows: game.rows, cols: game.cols, policy: runPolicy, running: state === 'running',
    });
    result.setAttribute('data-state', state);
    const last = points[points.length - 1];
    if (last) result.setAttribute('data-exploitability', String(last.exploitability));
    else result.removeAttribute('data-exploitability');
  }

  function show(p, state) {
    if (destroyed || !game) return;
    points = normalizePoints(p);
    fillNash();
    redraw();
    updateResult(state);
  }

  function showError(error) {
    if (destroyed) return;
    const msg = error instanceof Error ? error.message : String(error);
    result.textContent = `Error: ${msg}`;
    result.setAttribute('data-state', 'error');
  }

  function showGame(p) {
    if (destroyed) return;
    const g = resolvePreset(p, known);
    game = g;
    if (g.key === 'custom') {
      if (!customOption) {
        customOption = el('option', { value: 'custom' });
        gameSelect.append(customOption);
      }
      customOption.textContent = g.label;
    } else if (customOption) {
      customOption.remove();
      customOption = null;
    }
    gameSelect.value = g.key;
    note.textContent = g.note;
    points = [];
    schedule = [];
    buildTable();
    redraw();
    updateResult('idle');
  }

  function setBusy(b) {
    if (destroyed) return;
    busy = Boolean(b);
    for (const c of [gameSelect, policySelect, iterSelect, runButton]) c.disabled = busy;
    runButton.textContent = busy ? 'Running\u2026' : 'Run';
    if (busy) root.setAttribute('aria-busy', 'true');
    else root.removeAttribute('aria-busy');
  }

  function onRunClick() {
    if (destroyed || busy || !game) return;
    const n = Number(iterSelect.value);
    runPolicy = policySelect.value;
    schedule = convergenceSchedule(n);
    points = [];
    fillNash();
    redraw();
    updateResult('running');
    if (typeof onRun !== 'function') return;
    const run = {
      matrix: game.matrix.map((r) => [...r]),
      policy: runPolicy,
      iterations: n,
      schedule: [...schedule],
      presetKey: game.key,
    };
    try {
      const r = onRun(run);
      // An async onRun: its failure is shown like a thrown one.
      const thenable = /** @type {any} */ (r);
      if (thenable && typeof thenable.then === 'function') thenable.then(undefined, showError);
    } catch (e) {
      showError(e);
    }
  }

  function onGameChange() {
    if (gameSelect.value === 'custom' && game?.key === 'custom') return;
    showGame(gameSelect.value);
  }

  runButton.addEventListener('click', onRunClick);
  gameSelect.addEventListener('change', onGameChange);

  // Redraw on resize (coalesced to one per frame: drawing inside the observer callback
  // would also risk a "ResizeObserver loop" error) and on a colour-scheme switch, as
  // the colours are read at each draw.
  let frameId = 0;
  const requestRedraw = () => {
    if (destroyed) return;
    if (typeof globalThis.requestAnimationFrame !== 'function') {
      redraw();
      return;
    }
    if (!frameId) frameId = globalThis.requestAnimationFrame(() => { frameId = 0; redraw(); });
  };
  const observer = typeof globalThis.ResizeObserver === 'function' ? new globalThis.ResizeObserver(requestRedraw) : null;
  observer?.observe(chart);
  observer?.observe(strategyChart);
  const media = typeof globalThis.matchMedia === 'function' ? globalThis.matchMedia('(prefers-color-scheme: dark)') : null;
  media?.addEventListener?.('change', requestRedraw);

  showGame(preset);

  return {
    showGame,
    showProgress: (p) => show(p, 'running'),
    showResult: (p) => show(p, 'done'),
    showError,
    setBusy,
    redraw,
    destroy() {
      if (destroyed) return;
      destroyed = true;
      observer?.disconnect();
      media?.removeEventListener?.('change', requestRedraw);
      if (frameId && typeof globalThis.cancelAnimationFrame === 'function') globalThis.cancelAnimationFrame(frameId);
      frameId = 0;
      runButton.removeEventListener('click', onRunClick);
      gameSelect.removeEventListener('change', onGameChange);
      root.remove();
    },
  };
}
