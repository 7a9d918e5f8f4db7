// @ts-check
/**
 * The matrix view's two charts on a canvas: the exploitability of the final mixed
 * strategy against the iteration budget (log-log), and the row player's strategy
 * against the budget beside the exact Nash strategy.
 */

import { readTheme, fitCanvas } from '../canvas/canvas.js';
import { MARGIN, clear, drawLegend, emptyMessage, frame, setFont, textWidth, title } from '../canvas/chart-kit.js';
import { clampLog, iterationDomain, exploitabilityDomain, logFraction, logTicks, formatIterations, formatLogTick, normalizePoints, LOG_FLOOR } from './model.js';

// ---------------------------------------------------------------------------------
// Colours

/** The log-scale iteration axis under a plot, with its label at the right end. */
export function xAxis(ctx, theme, xd, plot, label) {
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

/**
 * Strokes one line through the points whose value is finite, at (iterations, value);
 * a non-finite value leaves a gap. Returns the points drawn, each with its source.
 * @template {{ iterations: number }} P
 * @param {CanvasRenderingContext2D} ctx
 * @param {P[]} points
 * @param {(n: number) => number} sx
 * @param {(v: number) => number} sy
 * @param {(p: P) => number} valueOf
 * @returns {{ x: number, y: number, p: P }[]}
 */
function strokeSeries(ctx, points, sx, sy, valueOf) {
  const drawn = [];
  ctx.beginPath();
  let pen = false;
  for (const p of points) {
    const v = valueOf(p);
    if (!Number.isFinite(v)) {
      pen = false;
      continue;
    }
    const x = sx(p.iterations);
    const y = sy(v);
    if (pen) ctx.lineTo(x, y);
    else ctx.moveTo(x, y);
    pen = true;
    drawn.push({ x, y, p });
  }
  ctx.stroke();
  return drawn;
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
  const markers = strokeSeries(ctx, pts, sx, sy, (p) => clampLog(p.exploitability))
    .map(({ x, y, p }) => ({ x, y, clamped: !(p.exploitability > LOG_FLOOR) }));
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
    for (const { x, y } of strokeSeries(ctx, withRow, sx, sy, (p) => p.row[i])) line.push({ x, y });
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
