// @ts-check
/**
 * The arena's painting: one frame (grid, win cones, ghost lines, trails with their time
 * stamps, range line, aircraft, start handles, the YOU mark, scale bar, axes and the
 * banner) drawn from a scene, the Arena's state at that moment. No state of its own:
 * the Arena builds a scene and calls `paintArena` once per animation frame.
 */

import { readTheme } from '../../canvas/canvas.js';
import {
  TAU, PLAYERS, aircraftAtFrame, bankTag, coneGeometry, frameCount, labelStep, niceStep,
  screenToWorld, stateAt, wingSpans, worldToScreen,
} from './geometry.js';
import { centre, placeAircraftLabels } from './labels.js';

/** @typedef {import('./geometry.js').Start} Start */
/** @typedef {import('./geometry.js').Gesture} Gesture */
/** @typedef {import('./geometry.js').View} View */
/** @typedef {import('./geometry.js').GhostMark} GhostMark */

/**
 * What a frame is drawn from: the Arena's fields, read at the start of the frame.
 * @typedef {{
 *   ctx: CanvasRenderingContext2D, canvas: HTMLCanvasElement, cssW: number, cssH: number, dpr: number,
 *   view: import('./geometry.js').View, frames: Float64Array, stride: number, layout: import('./geometry.js').FrameLayout, rules: any, inWinSet: ((index: number) => [boolean, boolean]) | null,
 *   time: number, duration: number, trail: number | null, ghosts: Float64Array[], ghostMarks: any[][],
 *   editable: boolean, highlight: string | null, you: number, speed: number,
 *   currentState: () => any, startState: () => any, placedGhostLabels: any[],
 * }} Scene
 */

export const FALLBACK = {
  blue: '#1f77b4',
  red: '#d62728',
  fg: '#222222',
  bg: '#ffffff',
  grid: '#e4e4e4',
};
/** Distance (CSS px) of the heading handle from the aircraft, and hit radii. */
export const HANDLE_PX = 34;
export const HANDLE_HIT = 10;
export const BODY_HIT = 15;
export const FONT = '12px system-ui, -apple-system, "Segoe UI", sans-serif';
/** The ghost tracks' time marks: smaller than the trail's, which they must not outshout. */
export const GHOST_FONT = '10px system-ui, -apple-system, "Segoe UI", sans-serif';
/** Cap on each side of the backing store: guards memory if the canvas is huge. */
export const MAX_BACKING = 8192;

/** Formats a length for a scale bar or label: "0.5 m", "20 m". */
export function formatMetres(m) {
  return `${Number(m.toPrecision(3))} m`;
}

function colours(scene) {
  return readTheme(scene.canvas, FALLBACK);
}

/**
 * Draws one frame of the arena from its scene (the Arena's state at this moment).
 * @param {Scene} scene
 */
export function paintArena(scene) {
  const ctx = scene.ctx;
  const w = scene.cssW;
  const h = scene.cssH;
  if (!ctx || w <= 0 || h <= 0) return;
  const col = colours(scene);
  const colour = [col.blue, col.red];
  ctx.setTransform(scene.dpr, 0, 0, scene.dpr, 0, 0);
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  ctx.fillStyle = col.bg;
  ctx.fillRect(0, 0, w, h);

  drawGrid(scene, col);
  const cur = scene.currentState();
  if (cur) {
    const [a1, a2] = cur.aircraft;
    const winning = scene.inWinSet?.(cur.index) ?? [false, false];
    if (scene.rules) for (let k = 0; k < 2; k++) drawCone(scene, cur.aircraft[k], scene.rules, colour[k], winning[k]);
    drawGhosts(scene, colour, col);
    const labels = frameLabels(scene, cur);
    drawTrails(scene, cur, colour, col, [...labels.obstacles]);
    drawRange(scene, a1, a2, col, centre(labels.range));
    const start = scene.startState();
    for (let k = 0; k < 2; k++) {
      drawAircraft(scene, cur.aircraft[k], colour[k], col, labels.tags[k]);
      if (scene.editable && start) drawHandle(scene, start[k], colour[k], col);
    }
    if (scene.you && labels.you) drawYou(scene, colour[scene.you - 1], col, centre(labels.you));
  } else {
    drawGhosts(scene, colour, col);
  }
  drawScaleBar(scene, col);
  drawAxes(scene, col);
  if (scene.highlight) drawBanner(scene, col);
}

/** Grid lines snapped to device pixels so they stay one pixel wide and crisp. */
function drawGrid(scene, col) {
  const ctx = scene.ctx;
  const v = scene.view;
  const step = niceStep(48 / v.scale);
  const [x0, y0] = screenToWorld(v, 0, 0);
  const [x1, y1] = screenToWorld(v, scene.cssW, scene.cssH);
  const dpr = scene.dpr;
  const snap = (s) => (Math.round(s * dpr) + 0.5) / dpr;
  const lines = (axisZero) => {
    ctx.beginPath();
    for (let i = Math.ceil(x0 / step); i <= Math.floor(x1 / step); i++) {
      if ((i === 0) !== axisZero) continue;
      const sx = snap(v.ox + i * step * v.scale);
      ctx.moveTo(sx, 0);
      ctx.lineTo(sx, scene.cssH);
    }
    for (let j = Math.ceil(y0 / step); j <= Math.floor(y1 / step); j++) {
      if ((j === 0) !== axisZero) continue;
      const sy = snap(v.oy + j * step * v.scale);
      ctx.moveTo(0, sy);
      ctx.lineTo(scene.cssW, sy);
    }
    ctx.stroke();
  };
  ctx.lineWidth = 1 / dpr;
  ctx.strokeStyle = col.grid;
  lines(false);
  // The axes through the origin, a little stronger.
  ctx.lineWidth = 2 / dpr;
  lines(true);
}

function drawCone(scene, ac, rules, colour, winning) {
  const ctx = scene.ctx;
  const c = coneGeometry(ac, rules);
  const [sx, sy] = worldToScreen(scene.view, c.x, c.y);
  const r0 = c.rMin * scene.view.scale;
  const r1 = c.rMax * scene.view.scale;
  ctx.beginPath();
  ctx.arc(sx, sy, r1, c.start, c.end);
  ctx.arc(sx, sy, r0, c.end, c.start, true);
  ctx.closePath();
  ctx.fillStyle = colour;
  ctx.globalAlpha = winning ? 0.38 : 0.1;
  ctx.fill();
  ctx.globalAlpha = winning ? 0.95 : 0.35;
  ctx.lineWidth = winning ? 2 : 1;
  ctx.strokeStyle = colour;
  ctx.stroke();
  ctx.globalAlpha = 1;
}

/**
 * Builds one aircraft's polyline through frames 0..lastIndex, then to `end` (the
 * interpolated point at time t) when given; with `begin` (the interpolated state at
 * a later first time, `index` its frame) it starts there instead. One path per
 * trail keeps it fast.
 * @param {Float64Array} frames
 * @param {1 | 2} player
 * @param {number} lastIndex
 * @param {{ x: number, y: number } | null} end
 * @param {ReturnType<typeof stateAt>} [begin]
 */
function tracePath(scene, frames, player, lastIndex, end, begin = null) {
  const ctx = scene.ctx;
  const v = scene.view;
  const o = scene.layout.aircraft[player - 1];
  ctx.beginPath();
  const first = begin ? begin.aircraft[player - 1] : { x: frames[o], y: frames[o + 1] };
  ctx.moveTo(v.ox + first.x * v.scale, v.oy + first.y * v.scale);
  const i0 = begin ? begin.index + 1 : 1;
  for (let i = i0, p = i0 * scene.stride + o; i <= lastIndex; i++, p += scene.stride) {
    ctx.lineTo(v.ox + frames[p] * v.scale, v.oy + frames[p + 1] * v.scale);
  }
  if (end) ctx.lineTo(v.ox + end.x * v.scale, v.oy + end.y * v.scale);
}

function drawGhosts(scene, colour, col) {
  if (!scene.ghosts.length) return;
  const ctx = scene.ctx;
  scene.placedGhostLabels = [];
  ctx.lineWidth = 1.5;
  ctx.setLineDash([5, 4]);
  ctx.globalAlpha = 0.55;
  for (const [i, g] of scene.ghosts.entries()) {
    drawGhostMarks(scene, g, scene.ghostMarks[i] ?? [], colour, col);
    const n = frameCount(g, scene.stride);
    for (const player of PLAYERS) {
      ctx.strokeStyle = colour[player - 1];
      tracePath(scene, g, player, n - 1, null);
      ctx.stroke();
      const e = aircraftAtFrame(g, n - 1, player, scene.layout);
      const [ex, ey] = worldToScreen(scene.view, e.x, e.y);
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.arc(ex, ey, 2.5, 0, TAU);
      ctx.stroke();
      ctx.setLineDash([5, 4]);
    }
  }
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
}

/**
 * A ghost's maneuver ends: a dot on each track and the step's label beside it,
 * skipped where it would cover another mark's label (ghosts of both sides' lines
 * often share their first steps). Marks past the ghost's end (a win came first) are
 * not drawn.
 * @param {Float64Array} g
 * @param {GhostMark[]} marks
 */
/**
 * A dot on both aircraft of state `s` and `label` beside each, in the box `boxAt`
 * gives, unless that box overlaps one already `placed` (the dot is kept then).
 * @param {any} s a state of `stateAt`
 * @param {string[]} colour the players' colours
 * @param {{ bg: string }} col the theme
 * @param {number[][]} placed label boxes drawn so far, [x0, y0, x1, y1]
 * @param {number} radius the dot's
 * @param {string} label
 * @param {(sx: number, sy: number, tw: number) => number[]} boxAt the label's box
 * @param {(box: number[], sx: number, sy: number) => number[]} textAt where its text starts
 */
function markAircraft(scene, s, colour, col, placed, radius, label, boxAt, textAt) {
  const ctx = scene.ctx;
  for (const player of PLAYERS) {
    const a = s.aircraft[player - 1];
    const [sx, sy] = worldToScreen(scene.view, a.x, a.y);
    ctx.fillStyle = colour[player - 1];
    ctx.beginPath();
    ctx.arc(sx, sy, radius, 0, TAU);
    ctx.fill();
    const box = boxAt(sx, sy, ctx.measureText(label).width);
    if (placed.some((p) => box[0] < p[2] && box[2] > p[0] && box[1] < p[3] && box[3] > p[1])) continue;
    placed.push(box);
    const [tx, ty] = textAt(box, sx, sy);
    haloText(ctx, label, tx, ty, colour[player - 1], col.bg);
  }
}

function drawGhostMarks(scene, g, marks, colour, col) {
  if (!marks.length) return;
  const ctx = scene.ctx;
  const end = g[(frameCount(g, scene.stride) - 1) * scene.stride];
  ctx.save();
  ctx.setLineDash([]);
  ctx.font = GHOST_FONT;
  ctx.textBaseline = 'middle';
  const placed = scene.placedGhostLabels;
  for (const m of marks) {
    if (!(m.time <= end + 1e-9)) break;
    const s = stateAt(g, m.time, scene.layout);
    if (!s) break;
    // Below-left of the dot, where the trail's own stamps (above-right) are not.
    markAircraft(scene, s, colour, col, placed, 2, m.label, (sx, sy, tw) => [sx - tw - 7, sy + 1, sx - 3, sy + 13], (box, sx, sy) => [box[0] + 2, sy + 7]);
  }
  ctx.restore();
}

/** The frame's labels beside the aircraft, placed by `placeAircraftLabels`. */
function frameLabels(scene, cur) {
  const ctx = scene.ctx;
  const pts = cur.aircraft.map((a) => worldToScreen(scene.view, a.x, a.y));
  ctx.font = FONT;
  const tagWidths = cur.aircraft.map((a) => {
    const tag = bankTag(a.bank);
    return tag ? ctx.measureText(tag).width : null;
  });
  const [a1, a2] = cur.aircraft;
  const rangeWidth = ctx.measureText(rangeText(a1, a2)).width;
  ctx.font = `700 ${FONT}`;
  const youWidth = ctx.measureText('YOU').width;
  return placeAircraftLabels(pts, cur.aircraft.map((a) => a.heading), tagWidths, rangeWidth, scene.you, youWidth);
}

/** The range label's text. */
function rangeText(a1, a2) {
  return `${Math.hypot(a2.x - a1.x, a2.y - a1.y).toFixed(2)} m`;
}

function drawTrails(scene, cur, colour, col, placed) {
  const ctx = scene.ctx;
  const frames = scene.frames;
  const start = scene.startState();
  if (!start) return;
  // At the start there is no trail yet, and the start may be being edited.
  const atStart = scene.time <= frames[0];
  const t = Math.min(scene.time, scene.duration);
  // "Last 10 s": the trail (and its labels) begin that long before the shown time.
  const from = scene.trail !== null && t - scene.trail > frames[0] ? t - scene.trail : frames[0];
  const begin = from > frames[0] ? stateAt(frames, from, scene.layout) : null;
  ctx.lineWidth = 1.6;
  ctx.lineJoin = 'round';
  for (const player of PLAYERS) {
    if (!atStart) {
      ctx.strokeStyle = colour[player - 1];
      tracePath(scene, frames, player, cur.index, cur.aircraft[player - 1], begin);
      ctx.stroke();
    }
    // Start marker: a hollow ring, as in the paper's Figure 4.
    const s = start[player - 1];
    const [sx, sy] = worldToScreen(scene.view, s.x, s.y);
    ctx.beginPath();
    ctx.arc(sx, sy, 4.5, 0, TAU);
    ctx.fillStyle = col.bg;
    ctx.fill();
    ctx.strokeStyle = colour[player - 1];
    ctx.stroke();
  }
  // Time stamps: the step grows with zoom-out so labels keep their distance, and
  // with the trail's length so a long game keeps about a dozen; labels that would
  // still overlap (tight turns) are skipped, their dots kept.
  const step = labelStep(t - from, scene.speed * scene.view.scale);
  if (!(t >= step)) return;
  ctx.font = FONT;
  ctx.textBaseline = 'middle';
  const max = Math.min(Math.floor(t / step + 1e-9), 2000);
  for (let k = Math.max(1, Math.ceil(from / step - 1e-9)); k <= max; k++) {
    const ts = k * step;
    const s = stateAt(frames, ts, scene.layout);
    if (!s) break;
    markAircraft(scene, s, colour, col, placed, 2.6, `${Number(ts.toPrecision(6))} s`, (sx, sy, tw) => [sx + 5, sy - 14, sx + 7 + tw, sy - 2], (_box, sx, sy) => [sx + 6, sy - 8]);
  }
}

function drawRange(scene, a1, a2, col, [lx, ly]) {
  const ctx = scene.ctx;
  const [x1, y1] = worldToScreen(scene.view, a1.x, a1.y);
  const [x2, y2] = worldToScreen(scene.view, a2.x, a2.y);
  ctx.strokeStyle = col.fg;
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 4]);
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x2, y2);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  ctx.font = FONT;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  haloText(ctx, rangeText(a1, a2), lx, ly, col.fg, col.bg);
  ctx.textAlign = 'start';
}

/**
 * The glyph points along the heading (canvas rotation = heading). Bank is shown by
 * foreshortening the lowered wing and stretching the raised one (exaggerated so
 * 23 deg is obvious at a glance), plus a small "R23°"/"L23°" tag behind the tail.
 */
function drawAircraft(scene, a, colour, col, tagBox) {
  const ctx = scene.ctx;
  const [sx, sy] = worldToScreen(scene.view, a.x, a.y);
  const [right, left] = wingSpans(a.bank);
  ctx.save();
  ctx.translate(sx, sy);
  ctx.rotate(a.heading);
  // Local frame: +x nose, +y right wing (east when heading north).
  ctx.beginPath();
  ctx.moveTo(13, 0);
  ctx.lineTo(9, -1.8);
  ctx.lineTo(3, -1.8);
  ctx.lineTo(-2, -1.8 - 10 * left);
  ctx.lineTo(-5.5, -1.8 - 10 * left);
  ctx.lineTo(-4, -1.6);
  ctx.lineTo(-8, -1.4);
  ctx.lineTo(-10.5, -1.4 - 4 * left);
  ctx.lineTo(-12.5, -1.4 - 4 * left);
  ctx.lineTo(-11, 0);
  ctx.lineTo(-12.5, 1.4 + 4 * right);
  ctx.lineTo(-10.5, 1.4 + 4 * right);
  ctx.lineTo(-8, 1.4);
  ctx.lineTo(-4, 1.6);
  ctx.lineTo(-5.5, 1.8 + 10 * right);
  ctx.lineTo(-2, 1.8 + 10 * right);
  ctx.lineTo(3, 1.8);
  ctx.lineTo(9, 1.8);
  ctx.closePath();
  // Outline in the background colour keeps the glyph readable over trails and cones.
  ctx.lineJoin = 'round';
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = col.bg;
  ctx.stroke();
  ctx.fillStyle = colour;
  ctx.fill();
  ctx.restore();
  const tag = bankTag(a.bank);
  if (tag && tagBox) {
    ctx.font = FONT;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'center';
    const [tx, ty] = centre(tagBox);
    haloText(ctx, tag, tx, ty, colour, col.bg);
    ctx.textAlign = 'start';
  }
}

/** "YOU" above the aircraft a person flies, so that they find it at a glance. */
function drawYou(scene, colour, col, [x, y]) {
  const ctx = scene.ctx;
  ctx.font = `700 ${FONT}`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'center';
  haloText(ctx, 'YOU', x, y, colour, col.bg);
  ctx.textAlign = 'start';
}

/**
 * Edit affordances: a dashed ring around the body ("drag me") and, on a solid stem
 * from the nose, a filled diamond for the heading (unlike the hollow start ring).
 */
function drawHandle(scene, a, colour, col) {
  const ctx = scene.ctx;
  const [sx, sy] = worldToScreen(scene.view, a.x, a.y);
  const c = Math.cos(a.heading);
  const s = Math.sin(a.heading);
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(sx + 14 * c, sy + 14 * s);
  ctx.lineTo(sx + (HANDLE_PX - 5) * c, sy + (HANDLE_PX - 5) * s);
  ctx.stroke();
  const hx = sx + HANDLE_PX * c;
  const hy = sy + HANDLE_PX * s;
  ctx.beginPath();
  ctx.moveTo(hx + 6.5 * c, hy + 6.5 * s);
  ctx.lineTo(hx - 6.5 * s, hy + 6.5 * c);
  ctx.lineTo(hx - 6.5 * c, hy - 6.5 * s);
  ctx.lineTo(hx + 6.5 * s, hy - 6.5 * c);
  ctx.closePath();
  ctx.lineWidth = 2;
  ctx.strokeStyle = col.bg;
  ctx.stroke();
  ctx.fillStyle = colour;
  ctx.fill();
  ctx.beginPath();
  ctx.setLineDash([3, 3]);
  ctx.lineWidth = 1;
  ctx.strokeStyle = colour;
  ctx.arc(sx, sy, BODY_HIT, 0, TAU);
  ctx.stroke();
  ctx.setLineDash([]);
}

function drawScaleBar(scene, col) {
  const ctx = scene.ctx;
  const len = niceStep(80 / scene.view.scale);
  const px = len * scene.view.scale;
  const x = 12;
  const y = scene.cssH - 14;
  ctx.strokeStyle = col.fg;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(x, y - 5);
  ctx.lineTo(x, y);
  ctx.lineTo(x + px, y);
  ctx.lineTo(x + px, y - 5);
  ctx.stroke();
  ctx.font = FONT;
  ctx.textBaseline = 'bottom';
  ctx.textAlign = 'center';
  haloText(ctx, formatMetres(len), x + px / 2, y - 3, col.fg, col.bg);
  ctx.textAlign = 'start';
}

/** Discreet frame legend in the bottom-right corner: x (north) right, y (east) down. */
function drawAxes(scene, col) {
  const ctx = scene.ctx;
  const ox = scene.cssW - 92;
  const oy = scene.cssH - 44;
  ctx.globalAlpha = 0.65;
  ctx.strokeStyle = col.fg;
  ctx.fillStyle = col.fg;
  ctx.lineWidth = 1.2;
  arrow(ctx, ox, oy, ox + 26, oy);
  arrow(ctx, ox, oy, ox, oy + 26);
  ctx.font = FONT;
  ctx.textBaseline = 'middle';
  ctx.fillText('x north', ox + 30, oy);
  ctx.fillText('y east', ox + 6, oy + 22);
  ctx.globalAlpha = 1;
}

function bannerWidth(scene) {
  scene.ctx.font = `bold ${FONT}`;
  return scene.ctx.measureText(scene.highlight ?? '').width + 28;
}

function drawBanner(scene, col) {
  const ctx = scene.ctx;
  const w = bannerWidth(scene);
  const x = (scene.cssW - w) / 2;
  ctx.fillStyle = col.fg;
  ctx.globalAlpha = 0.88;
  roundRect(ctx, x, 8, w, 28, 6);
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.fillStyle = col.bg;
  ctx.font = `bold ${FONT}`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(scene.highlight ?? '', scene.cssW / 2, 22);
  ctx.textAlign = 'start';
}

function haloText(ctx, text, x, y, fill, halo) {
  ctx.lineWidth = 3;
  ctx.lineJoin = 'round';
  ctx.strokeStyle = halo;
  ctx.strokeText(text, x, y);
  ctx.fillStyle = fill;
  ctx.fillText(text, x, y);
}

function roundRect(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}

function arrow(ctx, x0, y0, x1, y1) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - 6 * Math.cos(a - 0.45), y1 - 6 * Math.sin(a - 0.45));
  ctx.lineTo(x1 - 6 * Math.cos(a + 0.45), y1 - 6 * Math.sin(a + 0.45));
  ctx.closePath();
  ctx.fill();
}
