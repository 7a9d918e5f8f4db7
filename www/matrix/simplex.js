// @ts-check
/**
 * A mixed strategy drawn on the probability simplex: a triangle for 3 actions (each
 * corner is a pure action, the centre the uniform mix), a segment for 2. A policy's
 * strategy path (its checkpoints from the core's `matrixSearch(...).path`) is drawn
 * as a line from a hollow start to a filled end, and the exact Nash point as a cross,
 * so that converging (the line ends on the cross) and cycling (it circles it) show.
 *
 * Pure geometry is exported for the tests; the draw reads the theme colours like the
 * other charts (canvas.js).
 */

import { readTheme, fitCanvas } from '../canvas/canvas.js';

/** The simplex can be drawn for these numbers of actions. */
export const SIMPLEX_ACTIONS = Object.freeze([2, 3]);

/**
 * The corners of the simplex of `k` actions (2 or 3) in the box `{ x0, y0, x1, y1 }`:
 * for 3, action 0 bottom left, 1 bottom right, 2 at the top of an equilateral
 * triangle centred in the box; for 2, the ends of a horizontal segment along its
 * bottom. `null` for any other `k`.
 * @param {number} k
 * @param {{ x0: number, y0: number, x1: number, y1: number }} box
 * @returns {{ x: number, y: number }[] | null}
 */
export function simplexCorners(k, box) {
  const w = box.x1 - box.x0;
  const h = box.y1 - box.y0;
  const cx = (box.x0 + box.x1) / 2;
  if (k === 2) {
    // At the bottom: the height above it is the path's time axis (see drawSimplex).
    return [{ x: box.x0, y: box.y1 }, { x: box.x1, y: box.y1 }];
  }
  if (k !== 3) return null;
  const side = Math.min(w, (2 * h) / Math.sqrt(3));
  const th = (side * Math.sqrt(3)) / 2;
  const bottom = box.y0 + (h + th) / 2;
  return [
    { x: cx - side / 2, y: bottom },
    { x: cx + side / 2, y: bottom },
    { x: cx, y: bottom - th },
  ];
}

/**
 * The point of the mixed strategy `p` on the simplex with `corners`: the barycentric
 * mix of the corners (renormalised, so a sum off by float error still lands inside);
 * `null` for a strategy of the wrong length or without a positive finite sum.
 * @param {number[] | null | undefined} p
 * @param {{ x: number, y: number }[]} corners
 * @returns {{ x: number, y: number } | null}
 */
export function simplexPoint(p, corners) {
  if (!Array.isArray(p) || p.length !== corners.length) return null;
  const total = p.reduce((a, b) => a + b, 0);
  if (!(Number.isFinite(total) && total > 0) || p.some((v) => !(v >= 0))) return null;
  let x = 0;
  let y = 0;
  p.forEach((v, i) => {
    x += (v / total) * corners[i].x;
    y += (v / total) * corners[i].y;
  });
  return { x, y };
}

/**
 * The largest difference in probability between two mixed strategies (`Infinity`
 * when they cannot be compared): how far a path's end is from the Nash point.
 * @param {number[] | null | undefined} a
 * @param {number[] | null | undefined} b
 * @returns {number}
 */
export function strategyGap(a, b) {
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length || a.length === 0) return Infinity;
  return Math.max(...a.map((v, i) => Math.abs(v - b[i])));
}

const PAD = Object.freeze({ side: 14, top: 36, bottom: 18 });

/**
 * Draws one simplex on `canvas`: its corners labelled with `names`, the path of
 * strategies (`path`, oldest first) in `color`, the Nash point as a cross. For 2
 * actions the path runs down from the top (first checkpoint) to the segment (last),
 * with the Nash probability as a dashed vertical line. Returns
 * `null` when the canvas is not laid out, else what was drawn (pixel points), for the
 * tests: `{ corners, path, nash }` (`corners` null when `k` is not 2 or 3).
 * @param {HTMLCanvasElement} canvas
 * @param {{ k: number, names?: string[], path?: number[][], nash?: number[] | null, color?: string, title?: string }} opts
 * @returns {{ corners: {x: number, y: number}[] | null, path: {x: number, y: number}[], nash: {x: number, y: number} | null } | null}
 */
export function drawSimplex(canvas, opts) {
  const fit = fitCanvas(canvas, { laidOut: true });
  if (!fit) return null;
  const { ctx, width, height } = fit;
  const theme = readTheme(canvas);
  const color = opts.color ?? theme.accent;
  ctx.clearRect(0, 0, width, height);
  ctx.fillStyle = theme.bg;
  ctx.fillRect(0, 0, width, height);
  const font = (px, weight = '') => {
    ctx.font = `${weight} ${px}px system-ui, sans-serif`.trim();
  };
  if (opts.title) {
    font(12, '600');
    ctx.fillStyle = theme.fg;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillText(opts.title, 6, 4);
  }
  const box = { x0: PAD.side, y0: PAD.top, x1: width - PAD.side, y1: height - PAD.bottom };
  const corners = simplexCorners(opts.k, box);
  if (!corners) {
    font(12);
    ctx.fillStyle = theme.muted;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(`${opts.k} actions: no simplex to draw`, width / 2, height / 2);
    return { corners: null, path: [], nash: null };
  }
  // The simplex itself.
  ctx.strokeStyle = theme.muted;
  ctx.lineWidth = 1;
  ctx.beginPath();
  corners.forEach((c, i) => (i ? ctx.lineTo(c.x, c.y) : ctx.moveTo(c.x, c.y)));
  if (corners.length === 3) ctx.closePath();
  ctx.stroke();
  font(11);
  ctx.fillStyle = theme.muted;
  corners.forEach((c, i) => {
    const name = opts.names?.[i] ?? String(i + 1);
    const top = corners.length === 3 && i === 2;
    ctx.textAlign = corners.length === 2 ? (i === 0 ? 'left' : 'right') : i === 0 ? 'left' : i === 1 ? 'right' : 'center';
    ctx.textBaseline = top ? 'bottom' : 'top';
    ctx.fillText(name, c.x, top ? c.y - 3 : c.y + 4);
  });

  // The path, then the Nash cross over it, so the target stays visible.
  let path = (opts.path ?? []).map((p) => simplexPoint(p, corners)).filter((p) => p !== null);
  if (corners.length === 2 && path.length > 1) {
    // On a segment a path would retrace itself: spread it upwards in checkpoint order,
    // so it comes down from the first iteration (top) to the last (on the segment).
    const n = path.length - 1;
    path = path.map((p, i) => ({ x: p.x, y: box.y0 + (i / n) * (box.y1 - box.y0) }));
  }
  if (path.length) {
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.5;
    ctx.lineJoin = 'round';
    ctx.beginPath();
    path.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
    ctx.stroke();
    const start = path[0];
    ctx.beginPath();
    ctx.arc(start.x, start.y, 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = theme.bg;
    ctx.fill();
    ctx.stroke();
    const end = path[path.length - 1];
    ctx.beginPath();
    ctx.arc(end.x, end.y, 4, 0, 2 * Math.PI);
    ctx.fillStyle = color;
    ctx.fill();
  }
  const nash = simplexPoint(opts.nash ?? null, corners);
  if (nash && corners.length === 2) {
    ctx.strokeStyle = theme.muted;
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(nash.x, box.y0);
    ctx.lineTo(nash.x, box.y1);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (nash) {
    ctx.strokeStyle = theme.fg;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(nash.x - 5, nash.y - 5);
    ctx.lineTo(nash.x + 5, nash.y + 5);
    ctx.moveTo(nash.x + 5, nash.y - 5);
    ctx.lineTo(nash.x - 5, nash.y + 5);
    ctx.stroke();
  }
  return { corners, path, nash };
}
