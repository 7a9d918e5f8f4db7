// @ts-check
/**
 * The evaluation chart under the arena, the dogfight's equivalent of a chess site's
 * evaluation graph: over time, the core's evaluation of the position after every
 * maneuver (top panel: above the middle line blue leads, below it red; the same value
 * whoever flies, with a search's own root values as dots beside it), the range d
 * (middle panel) and the bearing ψ and angle-off φ of both aircraft (bottom panel)
 * against the win set's limits, and the spans where an aircraft had the other in its
 * win set. A cursor marks the shown time. Every number is the core's
 * (`Engagement.evaluation()`, the move list, `frameGeometry`); this module only draws
 * them. The layout and text helpers are pure (Node tests them); `drawEvalChart` needs
 * a canvas.
 */

import { fitCanvas, readTheme } from '../../canvas/canvas.js';
import { niceTicks } from '../../canvas/ticks.js';
import { formatValue } from '../../shared/format.js';

/**
 * Where each number sits in a frame of `frameGeometry` (its stride is the core's
 * `geometryStride`): `t, range, bearing1, angleOff1, bearing2, angleOff2, inWinSet1,
 * inWinSet2`.
 */
export const GEOMETRY = Object.freeze({ t: 0, range: 1, bearing: [2, 4], angleOff: [3, 5], inWinSet: [6, 7] });

/** A search's root value at one decision: blue's (player 1's) normalised value. @typedef {{ t: number, value: number, player: 1 | 2 }} RootValue */
/** The core's evaluation of the position at time `t` (s): blue's, 0.5 even. @typedef {{ t: number, value: number }} Evaluation */
/**
 * What the chart shows.
 * @typedef {object} EvalData
 * @property {Float64Array} geometry frames of `frameGeometry`
 * @property {number} stride numbers per frame (`geometryStride`)
 * @property {number} count frames drawn (those shown so far)
 * @property {number} duration the time axis' end, s
 * @property {{ dMin: number, dMax: number, bearingMax: number, angleOffMax: number }} winSet m, rad
 * @property {RootValue[]} values
 * @property {Evaluation[]} [evaluations] the position's evaluation at each maneuver shown
 * @property {number} cursor the shown time, s
 */
/** A panel: its box in CSS px. @typedef {{ x: number, y: number, w: number, h: number }} Box */
/** @typedef {{ value: Box, range: Box, angles: Box, left: number, right: number, bottom: number }} EvalLayout */

const DEG = 180 / Math.PI;
const MARGIN = { left: 44, right: 10, top: 4, bottom: 18 };
const GAP = 12;

/**
 * The panels of a `width` x `height` chart: the evaluation, the range and the angles,
 * stacked, sharing one time axis.
 * @param {number} width CSS px
 * @param {number} height CSS px
 * @returns {EvalLayout}
 */
export function evalLayout(width, height) {
  const x = MARGIN.left;
  const w = Math.max(10, width - MARGIN.left - MARGIN.right);
  const free = Math.max(30, height - MARGIN.top - MARGIN.bottom - GAP * 2);
  const [hv, hr, ha] = [0.36, 0.26, 0.38].map((s) => free * s);
  const value = { x, y: MARGIN.top, w, h: hv };
  const range = { x, y: value.y + value.h + GAP, w, h: hr };
  const angles = { x, y: range.y + range.h + GAP, w, h: ha };
  return { value, range, angles, left: x, right: x + w, bottom: angles.y + angles.h };
}

/**
 * Where an evaluation sits in its panel, 0 (bottom: red sure to win) to 1 (top: blue
 * sure to win), 0.5 the middle line: the distance from even is stretched by a square
 * root, because most positions of a game lie within 0.05 of even and a straight scale
 * would draw them on the middle line.
 * @param {number} v an evaluation in [0, 1]
 * @returns {number}
 */
export function evaluationScale(v) {
  const x = Math.min(1, Math.max(-1, 2 * v - 1));
  return 0.5 + 0.5 * Math.sign(x) * Math.sqrt(Math.abs(x));
}

/**
 * Who leads at an evaluation, in words: "blue leads" above even, "red leads" below
 * it, "even" within `even` of 0.5 (a thousandth: the evaluation's last digits are not
 * news).
 * @param {number} v
 * @param {number} [even]
 * @returns {{ leader: 0 | 1 | 2, text: string }}
 */
export function leaderAt(v, even = 1e-3) {
  if (v > 0.5 + even) return { leader: 1, text: 'blue leads' };
  if (v < 0.5 - even) return { leader: 2, text: 'red leads' };
  return { leader: 0, text: 'even' };
}

/**
 * The last evaluation at or before `t`, or null.
 * @param {Evaluation[]} evaluations in time order
 * @param {number} t
 * @returns {Evaluation | null}
 */
export function evaluationAt(evaluations, t) {
  let lo = 0;
  let hi = evaluations.length - 1;
  if (hi < 0 || evaluations[0].t > t + 1e-9) return null;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (evaluations[mid].t <= t + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return evaluations[lo];
}

/**
 * The time (s) under a horizontal position (CSS px), clamped to [0, duration].
 * @param {EvalLayout} layout
 * @param {number} x
 * @param {number} duration
 * @returns {number}
 */
export function timeAtX(layout, x, duration) {
  const u = (x - layout.left) / (layout.right - layout.left);
  return Math.min(duration, Math.max(0, u * duration));
}

/**
 * The first time of the `count` first frames at which aircraft `player` had the other
 * in its win set (the core's flag), or null.
 * @param {Float64Array} geometry
 * @param {number} stride
 * @param {number} count
 * @param {1 | 2} player
 * @returns {number | null}
 */
export function firstInWinSet(geometry, stride, count, player) {
  const o = GEOMETRY.inWinSet[player - 1];
  for (let i = 0; i < count; i++) if (geometry[i * stride + o] > 0) return geometry[i * stride];
  return null;
}

/**
 * The chart's text alternative: what it shows, over which time, against which
 * limits, and when an aircraft first had the other in its win set.
 * @param {EvalData} d
 * @returns {string}
 */
export function describeEval(d) {
  const shownTo = d.count > 0 ? d.geometry[(d.count - 1) * d.stride] : 0;
  const w = d.winSet;
  const parts = [
    `Range d, bearing ψ and angle-off φ of both aircraft from 0 to ${shownTo.toFixed(1)} s`
    + ` against the win set (range under ${formatValue(w.dMax, 2)} m, bearing under ${formatValue(w.bearingMax * DEG, 0)}°,`
    + ` angle-off under ${formatValue(w.angleOffMax * DEG, 0)}°).`,
  ];
  for (const [p, name] of /** @type {const} */ ([[1, 'Blue'], [2, 'Red']])) {
    const t = firstInWinSet(d.geometry, d.stride, d.count, p);
    if (t !== null) parts.push(`${name} had the other in its win set at ${t.toFixed(2)} s.`);
  }
  const shown = evaluationAt(d.evaluations ?? [], d.cursor);
  if (shown) parts.unshift(`Evaluation for blue at ${shown.t.toFixed(0)} s: ${formatValue(shown.value, 3)}, ${leaderAt(shown.value).text}.`);
  if (d.values.length) {
    const last = d.values[d.values.length - 1];
    parts.push(`${d.values.length} root values of the search; the last, at ${last.t.toFixed(0)} s, ${formatValue(last.value, 2)} for blue.`);
  }
  return parts.join(' ');
}

/**
 * Draws the chart on `canvas` (sized by CSS) and returns its layout, or null when it
 * has no layout (hidden).
 * @param {HTMLCanvasElement} canvas
 * @param {EvalData} d
 * @returns {EvalLayout | null}
 */
export function drawEvalChart(canvas, d) {
  const fit = fitCanvas(canvas, { laidOut: true });
  if (!fit) return null;
  const { ctx, width, height } = fit;
  const theme = readTheme(canvas);
  const colour = [theme.blue, theme.red];
  ctx.fillStyle = theme.bg;
  ctx.fillRect(0, 0, width, height);
  const L = evalLayout(width, height);
  const duration = d.duration > 0 ? d.duration : 1;
  const xOf = (/** @type {number} */ t) => L.left + (t / duration) * (L.right - L.left);
  const small = `11px ${theme.font}`;
  ctx.font = small;
  ctx.lineJoin = 'round';

  // Spans where an aircraft had the other in its win set: shaded through every panel.
  for (const p of /** @type {const} */ ([1, 2])) {
    const o = GEOMETRY.inWinSet[p - 1];
    ctx.fillStyle = colour[p - 1];
    let from = -1;
    for (let i = 0; i <= d.count; i++) {
      const on = i < d.count && d.geometry[i * d.stride + o] > 0;
      if (on && from < 0) from = i;
      if (!on && from >= 0) {
        const x0 = xOf(d.geometry[from * d.stride]);
        const x1 = xOf(d.geometry[(i - 1) * d.stride]);
        ctx.globalAlpha = 0.16;
        ctx.fillRect(x0, L.range.y, Math.max(3, x1 - x0), L.bottom - L.range.y);
        // A mark on top of the geometry: a span of a few substeps is narrow.
        ctx.globalAlpha = 1;
        ctx.beginPath();
        ctx.moveTo(x0 - 5, L.range.y);
        ctx.lineTo(x0 + 5, L.range.y);
        ctx.lineTo(x0, L.range.y + 8);
        ctx.closePath();
        ctx.fill();
        from = -1;
      }
    }
    ctx.globalAlpha = 1;
  }

  // Range panel.
  const rangeMax = Math.max(d.winSet.dMax * 1.25, maxOf(d, GEOMETRY.range));
  const rTicks = niceTicks(0, rangeMax, 3);
  const rTop = Math.max(rangeMax, rTicks[rTicks.length - 1] ?? rangeMax);
  const yRange = (/** @type {number} */ v) => L.range.y + L.range.h * (1 - v / rTop);
  frame(ctx, theme, L.range, rTicks.map((v) => [yRange(v), `${v}`]));
  limit(ctx, theme, L.range, yRange(d.winSet.dMax));
  if (d.winSet.dMin > 0) limit(ctx, theme, L.range, yRange(d.winSet.dMin));
  series(ctx, d, GEOMETRY.range, xOf, yRange, L.range.w, theme.fg, []);
  limitLabel(ctx, theme, L.range, yRange(d.winSet.dMax), `d < ${formatValue(d.winSet.dMax, 2)} m`);
  title(ctx, theme, L.range, 'range d (m)');

  // Angles panel: 0 to 180 degrees; bearing solid, angle-off dashed.
  const yAngle = (/** @type {number} */ rad) => L.angles.y + L.angles.h * (1 - (rad * DEG) / 180);
  frame(ctx, theme, L.angles, [0, 60, 120, 180].map((v) => [L.angles.y + L.angles.h * (1 - v / 180), `${v}°`]));
  limit(ctx, theme, L.angles, yAngle(d.winSet.bearingMax));
  limit(ctx, theme, L.angles, yAngle(d.winSet.angleOffMax));
  for (const k of [0, 1]) {
    series(ctx, d, GEOMETRY.bearing[k], xOf, yAngle, L.angles.w, colour[k], []);
    series(ctx, d, GEOMETRY.angleOff[k], xOf, yAngle, L.angles.w, colour[k], [5, 3]);
  }
  limitLabel(ctx, theme, L.angles, yAngle(d.winSet.bearingMax), `ψ < ${formatValue(d.winSet.bearingMax * DEG, 0)}°`);
  limitLabel(ctx, theme, L.angles, yAngle(d.winSet.angleOffMax), `φ < ${formatValue(d.winSet.angleOffMax * DEG, 0)}°`);
  title(ctx, theme, L.angles, 'bearing ψ — angle-off φ - - (°)');

  // The evaluation: blue's side above the middle line, red's below, filled so that
  // who leads reads at a glance; a search's root values as dots beside it.
  {
    const box = L.value;
    const yValue = (/** @type {number} */ v) => box.y + box.h * (1 - evaluationScale(v));
    frame(ctx, theme, box, [[yValue(0.5), '0.5']]);
    ctx.fillStyle = theme.muted;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    ctx.fillText('blue', box.x - 4, box.y + 1);
    ctx.textBaseline = 'bottom';
    ctx.fillText('red', box.x - 4, box.y + box.h - 1);
    const ev = d.evaluations ?? [];
    const mid = yValue(0.5);
    if (ev.length) {
      // Steps: an evaluation holds from its maneuver to the next.
      /** @type {Array<[number, number]>} */
      const pts = [];
      ev.forEach((e, i) => {
        const y = yValue(e.value);
        if (i) pts.push([xOf(e.t), pts[pts.length - 1][1]]);
        pts.push([xOf(e.t), y]);
      });
      const lastX = xOf(Math.min(duration, Math.max(ev[ev.length - 1].t, Math.min(d.cursor, duration))));
      pts.push([lastX, pts[pts.length - 1][1]]);
      for (const [side, colourOf] of /** @type {const} */ ([[1, colour[0]], [-1, colour[1]]])) {
        ctx.save();
        ctx.beginPath();
        if (side > 0) ctx.rect(box.x, box.y, box.w, mid - box.y);
        else ctx.rect(box.x, mid, box.w, box.y + box.h - mid);
        ctx.clip();
        ctx.fillStyle = colourOf;
        ctx.globalAlpha = 0.3;
        ctx.beginPath();
        ctx.moveTo(pts[0][0], mid);
        for (const [x, y] of pts) ctx.lineTo(x, y);
        ctx.lineTo(pts[pts.length - 1][0], mid);
        ctx.closePath();
        ctx.fill();
        ctx.restore();
      }
      ctx.strokeStyle = theme.fg;
      ctx.lineWidth = 1.8;
      ctx.beginPath();
      pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.stroke();
    }
    for (const p of /** @type {const} */ ([1, 2])) {
      ctx.fillStyle = colour[p - 1];
      for (const v of d.values) {
        if (v.player !== p) continue;
        ctx.beginPath();
        ctx.arc(xOf(v.t), yValue(v.value), 2.2, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    const now = evaluationAt(ev, d.cursor);
    title(ctx, theme, box, now ? `evaluation ${formatValue(now.value, 3)}: ${leaderAt(now.value).text}` : 'evaluation for blue');
  }

  // Time axis and the cursor at the shown time.
  ctx.fillStyle = theme.muted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const per = Math.max(2, Math.floor((L.right - L.left) / 60));
  for (const v of niceTicks(0, duration, per)) {
    const text = `${v} s`;
    const half = ctx.measureText(text).width / 2;
    ctx.fillText(text, Math.min(width - half - 1, xOf(v)), L.bottom + 3);
  }
  const cx = xOf(Math.min(duration, Math.max(0, d.cursor)));
  ctx.strokeStyle = theme.accent;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(cx, L.value.y);
  ctx.lineTo(cx, L.bottom);
  ctx.stroke();
  ctx.textAlign = 'start';
  ctx.textBaseline = 'alphabetic';
  return L;
}

/** The largest value at `offset` over the frames drawn. @param {EvalData} d @param {number} offset */
function maxOf(d, offset) {
  let m = 0;
  for (let i = 0; i < d.count; i++) m = Math.max(m, d.geometry[i * d.stride + offset]);
  return m;
}

/**
 * A panel's box and grid lines with their labels.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof readTheme>} theme
 * @param {Box} b
 * @param {Array<[number, string]>} ticks y (CSS px) and label
 */
function frame(ctx, theme, b, ticks) {
  ctx.strokeStyle = theme.grid;
  ctx.lineWidth = 1;
  ctx.fillStyle = theme.muted;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const [y, label] of ticks) {
    ctx.beginPath();
    ctx.moveTo(b.x, y);
    ctx.lineTo(b.x + b.w, y);
    ctx.stroke();
    ctx.fillText(label, b.x - 4, y);
  }
  ctx.strokeRect(b.x, b.y, b.w, b.h);
}

/**
 * A win set limit: a dashed line across the panel.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof readTheme>} theme
 * @param {Box} b
 * @param {number} y
 */
function limit(ctx, theme, b, y) {
  if (!(y >= b.y - 0.5 && y <= b.y + b.h + 0.5)) return;
  ctx.strokeStyle = theme.muted;
  ctx.lineWidth = 1;
  ctx.setLineDash([2, 3]);
  ctx.beginPath();
  ctx.moveTo(b.x, y);
  ctx.lineTo(b.x + b.w, y);
  ctx.stroke();
  ctx.setLineDash([]);
}

/**
 * A limit's label at the right end of its line (drawn over the series).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof readTheme>} theme
 * @param {Box} b
 * @param {number} y
 * @param {string} label
 */
function limitLabel(ctx, theme, b, y, label) {
  if (!(y >= b.y - 0.5 && y <= b.y + b.h + 0.5)) return;
  const w = ctx.measureText(label).width;
  // Above the line when there is room, else below it.
  const top = y - b.y > 16 ? y - 15 : y + 2;
  boxed(ctx, theme, label, b.x + b.w - w - 8, top);
}

/**
 * Text on a faint box of the background, so it reads over the series.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof readTheme>} theme
 * @param {string} text
 * @param {number} x left, CSS px
 * @param {number} y top, CSS px
 */
function boxed(ctx, theme, text, x, y) {
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.globalAlpha = 0.8;
  ctx.fillStyle = theme.bg;
  ctx.fillRect(x - 3, y - 1, ctx.measureText(text).width + 6, 14);
  ctx.globalAlpha = 1;
  ctx.fillStyle = theme.fg;
  ctx.fillText(text, x, y);
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof readTheme>} theme
 * @param {Box} b
 * @param {string} text
 */
function title(ctx, theme, b, text) {
  boxed(ctx, theme, text, b.x + 6, b.y + 3);
}

/**
 * One series of the frames drawn, at most about two points a pixel.
 * @param {CanvasRenderingContext2D} ctx
 * @param {EvalData} d
 * @param {number} offset
 * @param {(t: number) => number} xOf
 * @param {(v: number) => number} yOf
 * @param {number} px the panel's width
 * @param {string} colour
 * @param {number[]} dash
 */
function series(ctx, d, offset, xOf, yOf, px, colour, dash) {
  if (d.count === 0) return;
  const every = Math.max(1, Math.floor(d.count / (2 * px)));
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.5;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (let i = 0; i < d.count; i += every) {
    const x = xOf(d.geometry[i * d.stride]);
    const y = yOf(d.geometry[i * d.stride + offset]);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  const last = d.count - 1;
  ctx.lineTo(xOf(d.geometry[last * d.stride]), yOf(d.geometry[last * d.stride + offset]));
  ctx.stroke();
  ctx.setLineDash([]);
}
