// @ts-check
/**
 * The arena's geometry, pure numbers and no DOM (the node tests exercise it): the
 * track's frames and their interpolation, win cones, bounds, world <-> screen
 * transforms, zoom and fit, and the steps of the scale bar and time labels.
 *
 * Frame of the world: x north, y east, heading clockwise from north, velocity
 * direction (cos h, sin h). On the canvas world x goes right and world y goes down
 * with no flip, so a heading is also the canvas rotation angle and a right turn
 * (positive bank) looks like a right turn.
 */

/**
 * A track is `stride` numbers a substep, each frame beginning with its time and holding
 * each aircraft's `x, y, heading, bank` from its offset in `aircraft`: the core's
 * layout (`describe()`'s `snapshotStride` and `frameAircraft`), passed in: the page
 * keeps no copy.
 * @typedef {{ stride: number, aircraft: readonly number[] }} FrameLayout
 */

/**
 * The frame layout of a core's description.
 * @param {{ snapshotStride: number, frameAircraft: readonly number[] }} description `describe()`
 * @returns {FrameLayout}
 */
export function frameLayout(description) {
  const { snapshotStride: stride, frameAircraft: aircraft } = description ?? {};
  const fits = Number.isInteger(stride) && Array.isArray(aircraft) && aircraft.length === 2
    && aircraft.every((o) => Number.isInteger(o) && o >= 1 && o + 4 <= stride);
  if (!fits) throw new RangeError(`frame layout: ${JSON.stringify({ stride, aircraft })} is not the core's (describe().snapshotStride and frameAircraft)`);
  return Object.freeze({ stride, aircraft: Object.freeze([...aircraft]) });
}

/**
 * Zoom limits, CSS pixels per metre: a 70 s game at 2.5 m/s spans < 200 m, and
 * zooming in past a few mm per pixel shows nothing useful.
 */
export const MIN_SCALE = 0.2;
/** See `MIN_SCALE`. */
export const MAX_SCALE = 20000;

export const TAU = 2 * Math.PI;
export const PLAYERS = /** @type {const} */ ([1, 2]);

/**
 * Wraps an angle to (-pi, pi] (the core's convention for headings).
 * @param {number} a angle, rad
 * @returns {number}
 */
export function wrapAngle(a) {
  if (a > -Math.PI && a <= Math.PI) return a;
  return a - TAU * Math.ceil((a - Math.PI) / TAU);
}

/**
 * Interpolates between two angles along the shorter arc (so a heading going from
 * 179 deg to -179 deg passes through 180 deg, not through 0).
 * @param {number} a angle at u = 0, rad
 * @param {number} b angle at u = 1, rad
 * @param {number} u fraction in [0, 1]
 * @returns {number} angle in (-pi, pi]
 */
export function lerpAngle(a, b, u) {
  return wrapAngle(a + wrapAngle(b - a) * u);
}

/**
 * Number of whole frames in a track.
 * @param {ArrayLike<number>|null|undefined} frames
 * @param {number} stride numbers a frame
 * @returns {number}
 */
export function frameCount(frames, stride) {
  return frames && stride > 0 ? Math.floor(frames.length / stride) : 0;
}

/**
 * Index of the last frame whose time is <= t, clamped to [0, n - 1]; -1 for an empty
 * track. Binary search: tracks hold thousands of frames and this runs every draw.
 * @param {ArrayLike<number>} frames a track, times non-decreasing
 * @param {number} t time, s
 * @param {number} stride numbers a frame
 * @returns {number}
 */
export function frameIndexAt(frames, t, stride) {
  const n = frameCount(frames, stride);
  if (n === 0) return -1;
  if (!(t >= frames[0])) return 0; // also catches NaN
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid * stride] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * One aircraft of a frame.
 * @param {ArrayLike<number>} frames
 * @param {number} i frame index
 * @param {1|2} player
 * @param {FrameLayout} layout
 * @returns {{x: number, y: number, heading: number, bank: number}}
 */
export function aircraftAtFrame(frames, i, player, layout) {
  const o = i * layout.stride + layout.aircraft[player - 1];
  return { x: frames[o], y: frames[o + 1], heading: frames[o + 2], bank: frames[o + 3] };
}

/**
 * The state at time t: linear interpolation between the two surrounding substeps
 * (heading along the shorter arc), clamped to the first and last frames.
 * @param {ArrayLike<number>} frames a track
 * @param {number} t time, s
 * @param {FrameLayout} layout
 * @returns {{t: number, index: number, aircraft: [{x:number,y:number,heading:number,bank:number}, {x:number,y:number,heading:number,bank:number}]} | null}
 *   `index` is the frame at or before t; null for an empty track.
 */
export function stateAt(frames, t, layout) {
  const stride = layout.stride;
  const n = frameCount(frames, stride);
  if (n === 0) return null;
  const i = frameIndexAt(frames, t, stride);
  const ti = frames[i * stride];
  if (i >= n - 1 || !(t > ti)) {
    return {
      t: ti,
      index: i,
      aircraft: [aircraftAtFrame(frames, i, 1, layout), aircraftAtFrame(frames, i, 2, layout)],
    };
  }
  const tj = frames[(i + 1) * stride];
  const u = tj > ti ? (t - ti) / (tj - ti) : 0;
  const lerp = (player) => {
    const a = aircraftAtFrame(frames, i, player, layout);
    const b = aircraftAtFrame(frames, i + 1, player, layout);
    return {
      x: a.x + (b.x - a.x) * u,
      y: a.y + (b.y - a.y) * u,
      heading: lerpAngle(a.heading, b.heading, u),
      bank: a.bank + (b.bank - a.bank) * u,
    };
  };
  return { t, index: i, aircraft: [lerp(1), lerp(2)] };
}

/**
 * The win cone of an aircraft: the annular sector in front of it between radii dMin
 * and dMax within +-bearingMax of its heading. `start`/`end` are canvas arc angles
 * (no flip between world and canvas, so they equal world headings).
 * @param {{x:number,y:number,heading:number}} ac
 * @param {{dMin:number,dMax:number,bearingMax:number}} rules
 * @returns {{x:number,y:number,rMin:number,rMax:number,heading:number,half:number,start:number,end:number}}
 */
export function coneGeometry(ac, rules) {
  const half = Math.min(Math.PI, Math.max(0, rules.bearingMax));
  return {
    x: ac.x,
    y: ac.y,
    rMin: Math.max(0, rules.dMin),
    rMax: Math.max(0, rules.dMax),
    heading: ac.heading,
    half,
    start: ac.heading - half,
    end: ac.heading + half,
  };
}

/**
 * Whether a world point lies strictly inside a cone (the position half of the win
 * test: rMin < d < rMax and off-nose angle < half).
 * @param {ReturnType<typeof coneGeometry>} cone
 * @param {number} px world x, m
 * @param {number} py world y, m
 * @returns {boolean}
 */
export function pointInCone(cone, px, py) {
  const dx = px - cone.x;
  const dy = py - cone.y;
  const d = Math.hypot(dx, dy);
  if (!(d > cone.rMin && d < cone.rMax)) return false;
  const c = (dx * Math.cos(cone.heading) + dy * Math.sin(cone.heading)) / d;
  return Math.acos(Math.min(1, Math.max(-1, c))) < cone.half;
}

/**
 * The axis-aligned bounding box of a cone: the arc end points at both radii plus the
 * outer arc's extreme points at the axis directions the sector spans.
 * @param {ReturnType<typeof coneGeometry>} cone
 * @returns {{minX:number,minY:number,maxX:number,maxY:number}}
 */
export function coneBounds(cone) {
  const b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  const add = (r, a) => extendBounds(b, cone.x + r * Math.cos(a), cone.y + r * Math.sin(a));
  for (const r of [cone.rMin, cone.rMax]) {
    add(r, cone.start);
    add(r, cone.end);
  }
  for (let k = 0; k < 4; k++) {
    const a = (k * Math.PI) / 2;
    if (Math.abs(wrapAngle(a - cone.heading)) <= cone.half) add(cone.rMax, a);
  }
  return b;
}

/**
 * Grows a bounding box (in place) to include a point; returns it.
 * @param {{minX:number,minY:number,maxX:number,maxY:number}} b
 * @param {number} x
 * @param {number} y
 */
export function extendBounds(b, x, y) {
  if (x < b.minX) b.minX = x;
  if (x > b.maxX) b.maxX = x;
  if (y < b.minY) b.minY = y;
  if (y > b.maxY) b.maxY = y;
  return b;
}

/**
 * Bounding box of both aircraft's positions over a track, merged into `into` when
 * given; null when both are empty.
 * @param {ArrayLike<number>} frames a track
 * @param {FrameLayout} layout
 * @param {{minX:number,minY:number,maxX:number,maxY:number}|null} [into]
 * @returns {{minX:number,minY:number,maxX:number,maxY:number}|null}
 */
export function trackBounds(frames, layout, into = null) {
  const { stride, aircraft: [a1, a2] } = layout;
  const n = frameCount(frames, stride);
  if (n === 0) return into;
  const b = into ?? { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0, o = 0; i < n; i++, o += stride) {
    extendBounds(b, frames[o + a1], frames[o + a1 + 1]);
    extendBounds(b, frames[o + a2], frames[o + a2 + 1]);
  }
  return b;
}

/** An aircraft's start as the arena edits it. @typedef {{ x: number, y: number, heading: number, bank: number }} Start */
/**
 * What a pointer is doing: moving a start or turning its heading, panning, pinching.
 * @typedef {{ kind: 'move' | 'heading', id: number, player: 1 | 2, original: Start, offset: [number, number], moved: boolean }
 *   | { kind: 'pan', id: number, last: [number, number] }
 *   | { kind: 'pinch', ids: [number, number], last: [[number, number], [number, number]] }} Gesture
 */
/**
 * A view maps world metres to CSS pixels: `sx = ox + x * scale`, `sy = oy + y * scale`
 * (world x right, world y down, no flip).
 * @typedef {{scale: number, ox: number, oy: number}} View
 */
/**
 * A maneuver's end on a ghost track: its game `time` (s) and `label` ("+1 s"), as the
 * core spells a line out (`Engagement.spellLine`'s steps).
 * @typedef {{ time: number, label: string }} GhostMark
 */

/**
 * World point to CSS pixels.
 * @param {View} view
 * @param {number} x world x (north), m
 * @param {number} y world y (east), m
 * @returns {[number, number]} [sx, sy]
 */
export function worldToScreen(view, x, y) {
  return [view.ox + x * view.scale, view.oy + y * view.scale];
}

/**
 * CSS pixels to world point (inverse of `worldToScreen`).
 * @param {View} view
 * @param {number} sx
 * @param {number} sy
 * @returns {[number, number]} [x, y] in metres
 */
export function screenToWorld(view, sx, sy) {
  return [(sx - view.ox) / view.scale, (sy - view.oy) / view.scale];
}

/**
 * Zooms by `factor` keeping the world point under (sx, sy) fixed on screen; the
 * scale is clamped to [minScale, maxScale].
 * @param {View} view
 * @param {number} sx anchor, CSS px
 * @param {number} sy anchor, CSS px
 * @param {number} factor > 1 zooms in
 * @param {number} [minScale]
 * @param {number} [maxScale]
 * @returns {View} a new view
 */
export function zoomAt(view, sx, sy, factor, minScale = MIN_SCALE, maxScale = MAX_SCALE) {
  const [wx, wy] = screenToWorld(view, sx, sy);
  const scale = Math.min(maxScale, Math.max(minScale, view.scale * factor));
  return { scale, ox: sx - wx * scale, oy: sy - wy * scale };
}

/**
 * The view that shows `bounds` as large as possible, centred in the free area of a
 * width x height canvas minus the margins.
 * @param {{minX:number,minY:number,maxX:number,maxY:number}} bounds world box, m
 * @param {number} width CSS px
 * @param {number} height CSS px
 * @param {number|{top:number,right:number,bottom:number,left:number}} [margin] CSS px
 * @returns {View}
 */
export function fitView(bounds, width, height, margin = 0) {
  const m = typeof margin === 'number'
    ? { top: margin, right: margin, bottom: margin, left: margin }
    : margin;
  // A degenerate box (one frame, no cones) still needs a finite scale.
  const bw = Math.max(bounds.maxX - bounds.minX, 1e-3);
  const bh = Math.max(bounds.maxY - bounds.minY, 1e-3);
  let availW = width - m.left - m.right;
  let availH = height - m.top - m.bottom;
  let left = m.left;
  let top = m.top;
  // Margins larger than a tiny canvas: fall back to 80% of the whole canvas.
  if (availW <= 1) { availW = width * 0.8; left = width * 0.1; }
  if (availH <= 1) { availH = height * 0.8; top = height * 0.1; }
  const scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, Math.min(availW / bw, availH / bh)));
  const cx = (bounds.minX + bounds.maxX) / 2;
  const cy = (bounds.minY + bounds.maxY) / 2;
  return { scale, ox: left + availW / 2 - cx * scale, oy: top + availH / 2 - cy * scale };
}

/**
 * The smallest 1-2-5 x 10^k value >= min (grid spacing, scale bar length).
 * @param {number} min > 0
 * @returns {number}
 */
export function niceStep(min) {
  if (!(min > 0) || !Number.isFinite(min)) return 1;
  const e = Math.floor(Math.log10(min));
  for (const m of [1, 2, 5, 10]) {
    // Build from the integer exponent so that 0.2 is 2/10, not 2*0.1000...02.
    const v = e >= 0 ? m * 10 ** e : m / 10 ** -e;
    if (v >= min * (1 - 1e-12)) return v;
  }
  return 10 ** (e + 1);
}

/**
 * Seconds between time stamps on the trails: the smallest of 1, 2, 5, 10, 20 s...
 * whose labels are at least `minPx` apart along a straight track.
 * @param {number} pxPerSecond aircraft speed (m/s) x view scale (px/m)
 * @param {number} [minPx]
 * @returns {number} seconds, >= 1
 */
export function timeStampStep(pxPerSecond, minPx = 44) {
  if (!(pxPerSecond > 0)) return 1;
  return Math.max(1, niceStep(minPx / pxPerSecond));
}

/**
 * Seconds between time labels on a trail covering `span` seconds: round (1-2-5 x 10^k
 * s), at least `timeStampStep` apart on screen, and at most about `maxLabels` of
 * them, so that a 70 s game is not labelled every second.
 * @param {number} span seconds of trail shown
 * @param {number} pxPerSecond aircraft speed (m/s) x view scale (px/m)
 * @param {number} [maxLabels]
 * @returns {number} seconds, >= 1
 */
export function labelStep(span, pxPerSecond, maxLabels = 12) {
  const apart = timeStampStep(pxPerSecond);
  if (!(span > 0) || !(maxLabels >= 1)) return apart;
  return Math.max(apart, niceStep(span / maxLabels));
}

/**
 * Relative lengths (1 = level) of the right and left wings of the glyph at a bank:
 * the lowered wing shrinks, the raised one grows.
 * @param {number} bank rad, positive = right wing down
 * @returns {[number, number]} [right, left]
 */
export function wingSpans(bank) {
  const s = Math.sin(bank);
  const down = 1.4;
  const up = 0.6;
  return [1 - down * Math.max(s, 0) + up * Math.max(-s, 0), 1 - down * Math.max(-s, 0) + up * Math.max(s, 0)];
}

/**
 * "R23°" / "L23°" for a bank, '' when level (under half a degree).
 * @param {number} bank rad
 * @returns {string}
 */
export function bankTag(bank) {
  const b = (bank * 180) / Math.PI;
  if (!(Math.abs(b) >= 0.5)) return '';
  return `${b > 0 ? 'R' : 'L'}${Math.abs(b).toFixed(0)}°`;
}
