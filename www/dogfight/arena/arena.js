// @ts-check
/**
 * The canvas arena of the playground: draws an engagement (trails, win cones,
 * aircraft, range) and handles zoom, pan and editing of the initial state. The
 * geometry in numbers and words is the readout's (readout-view.js), from the core; which
 * aircraft is in its win set comes from the core too (`setInWinSet`).
 *
 * The module is split in two halves:
 * - pure math helpers (exported, no DOM access) that the node tests exercise:
 *   world <-> screen transforms, zoom/fit, interpolation of the track and cone
 *   geometry;
 * - `class Arena`, which only draws and wires events, and touches the DOM only when
 *   it is constructed (so importing this module in node is safe).
 *
 * Frame of the world: x north, y east, heading clockwise from north, velocity
 * direction (cos h, sin h). On the canvas world x goes right and world y goes down
 * with no flip, so a heading is also the canvas rotation angle and a right turn
 * (positive bank) looks like a right turn.
 */

import { readTheme, pixelRatio } from '../../canvas/canvas.js';

/** Numbers per substep in a track: `t, x1, y1, heading1, bank1, x2, y2, heading2, bank2`. */
export const STRIDE = 9;

/**
 * Zoom limits, CSS pixels per metre: a 70 s game at 2.5 m/s spans < 200 m, and
 * zooming in past a few mm per pixel shows nothing useful.
 */
export const MIN_SCALE = 0.2;
/** See `MIN_SCALE`. */
export const MAX_SCALE = 20000;

const TAU = 2 * Math.PI;
const PLAYERS = /** @type {const} */ ([1, 2]);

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
 * Number of whole frames in a stride-9 track.
 * @param {ArrayLike<number>|null|undefined} frames
 * @returns {number}
 */
export function frameCount(frames) {
  return frames ? Math.floor(frames.length / STRIDE) : 0;
}

/**
 * Index of the last frame whose time is <= t, clamped to [0, n - 1]; -1 for an empty
 * track. Binary search: tracks hold thousands of frames and this runs every draw.
 * @param {ArrayLike<number>} frames stride-9 track, times non-decreasing
 * @param {number} t time, s
 * @returns {number}
 */
export function frameIndexAt(frames, t) {
  const n = frameCount(frames);
  if (n === 0) return -1;
  if (!(t >= frames[0])) return 0; // also catches NaN
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid * STRIDE] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * One aircraft of a frame.
 * @param {ArrayLike<number>} frames
 * @param {number} i frame index
 * @param {1|2} player
 * @returns {{x: number, y: number, heading: number, bank: number}}
 */
export function aircraftAtFrame(frames, i, player) {
  const o = i * STRIDE + (player === 1 ? 1 : 5);
  return { x: frames[o], y: frames[o + 1], heading: frames[o + 2], bank: frames[o + 3] };
}

/**
 * The state at time t: linear interpolation between the two surrounding substeps
 * (heading along the shorter arc), clamped to the first and last frames.
 * @param {ArrayLike<number>} frames stride-9 track
 * @param {number} t time, s
 * @returns {{t: number, index: number, aircraft: [{x:number,y:number,heading:number,bank:number}, {x:number,y:number,heading:number,bank:number}]} | null}
 *   `index` is the frame at or before t; null for an empty track.
 */
export function stateAt(frames, t) {
  const n = frameCount(frames);
  if (n === 0) return null;
  const i = frameIndexAt(frames, t);
  const ti = frames[i * STRIDE];
  if (i >= n - 1 || !(t > ti)) {
    return {
      t: ti,
      index: i,
      aircraft: [aircraftAtFrame(frames, i, 1), aircraftAtFrame(frames, i, 2)],
    };
  }
  const tj = frames[(i + 1) * STRIDE];
  const u = tj > ti ? (t - ti) / (tj - ti) : 0;
  const lerp = (player) => {
    const a = aircraftAtFrame(frames, i, player);
    const b = aircraftAtFrame(frames, i + 1, player);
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
 * @param {ArrayLike<number>} frames stride-9 track
 * @param {{minX:number,minY:number,maxX:number,maxY:number}|null} [into]
 * @returns {{minX:number,minY:number,maxX:number,maxY:number}|null}
 */
export function trackBounds(frames, into = null) {
  const n = frameCount(frames);
  if (n === 0) return into;
  const b = into ?? { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0, o = 0; i < n; i++, o += STRIDE) {
    extendBounds(b, frames[o + 1], frames[o + 2]);
    extendBounds(b, frames[o + 5], frames[o + 6]);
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

// ---------------------------------------------------------------------------------
// Drawing and interaction. Everything below needs a DOM.

const FALLBACK = {
  blue: '#1f77b4',
  red: '#d62728',
  fg: '#222222',
  bg: '#ffffff',
  grid: '#e4e4e4',
};
/** Distance (CSS px) of the heading handle from the aircraft, and hit radii. */
const HANDLE_PX = 34;
const HANDLE_HIT = 10;
const BODY_HIT = 15;
const FONT = '12px system-ui, -apple-system, "Segoe UI", sans-serif';
/** The ghost tracks' time marks: smaller than the trail's, which they must not outshout. */
const GHOST_FONT = '10px system-ui, -apple-system, "Segoe UI", sans-serif';
/** Cap on each side of the backing store: guards memory if the canvas is huge. */
const MAX_BACKING = 8192;

/** Formats a length for a scale bar or label: "0.5 m", "20 m". */
function formatMetres(m) {
  return `${Number(m.toPrecision(3))} m`;
}

/**
 * The arena widget. Construct it on a `<canvas>` sized by CSS (e.g. `width: 100%;
 * height: 100%; display: block`); it sets the backing store itself.
 */
export class Arena {
  /** @type {HTMLCanvasElement} */
  #canvas;
  /**
   * Null only for a canvas that already has another kind of context: then nothing is
   * drawn (`#render` checks), the rest still works.
   * @type {CanvasRenderingContext2D | null}
   */
  #ctx;
  /** @type {((player: 1 | 2, start: Start) => void) | null} */
  #onStartChange;
  /** The win set the cones show (m, rad): none until `setRules`. @type {{dMin: number, dMax: number, bearingMax: number, angleOffMax: number} | null} */
  #rules = null;
  /** Which aircraft are in their win set at a frame, as the core says. @type {((index: number) => [boolean, boolean]) | null} */
  #inWinSet = null;
  /** @type {Float64Array} */
  #frames = new Float64Array(0);
  #speed = 2.5;
  #time = 0;
  /** Seconds of trail drawn behind the aircraft; null: all of it. @type {number | null} */
  #trail = null;
  /** @type {Float64Array[]} */
  #ghosts = [];
  /** @type {GhostMark[][]} */
  #ghostMarks = [];
  #editable = false;
  /** @type {string | null} */
  #highlight = null;
  /** The aircraft a person flies (1 or 2), marked YOU; 0 for nobody. */
  #you = 0;
  /** @type {View} */
  #view = { scale: 40, ox: 0, oy: 0 };
  #cssW = 0;
  #cssH = 0;
  #dpr = 1;
  /**
   * While true (initially, and after fit()) setFrames and resizes refit the view;
   * the user zooming, panning or editing clears it, so their view is kept.
   */
  #autoFit = true;
  #raf = 0;
  #destroyed = false;
  #abort = new AbortController();
  /** @type {ResizeObserver | null} */
  #resizeObserver = null;
  /** Active pointers (id -> position, CSS px): one pans or drags, two pinch. */
  /** @type {Map<number, [number, number]>} */
  #pointers = new Map();
  /** @type {Gesture | null} */
  #gesture = null;
  /**
   * Start states being edited (index 0/1 for player 1/2), shown until the next
   * setFrames after the drag so the aircraft do not snap back while the caller
   * recomputes the track.
   */
  /** @type {[Start | null, Start | null]} */
  #override = [null, null];
  /** @type {{ player: 1 | 2, start: Start } | null} */
  #pendingStart = null;
  #savedStyle;

  /**
   * @param {HTMLCanvasElement} canvas the canvas to draw on (sized by CSS)
   * @param {{onStartChange?: (player: 1|2, start: {x:number,y:number,heading:number,bank:number}) => void}} [options]
   */
  constructor(canvas, options = {}) {
    this.#canvas = canvas;
    this.#ctx = canvas.getContext('2d');
    this.#onStartChange = options.onStartChange ?? null;
    this.#savedStyle = {
      touchAction: canvas.style.touchAction,
      cursor: canvas.style.cursor,
      hadTabIndex: canvas.hasAttribute('tabindex'),
    };
    // Keyboard needs focus; touch gestures must reach us instead of scrolling the page
    // (only over the canvas, so the page still scrolls elsewhere).
    if (!this.#savedStyle.hadTabIndex) canvas.tabIndex = 0;
    canvas.style.touchAction = 'none';
    canvas.style.cursor = 'grab';

    const signal = this.#abort.signal;
    const on = (target, type, fn, opts = {}) =>
      target.addEventListener(type, fn, { ...opts, signal });
    on(canvas, 'pointerdown', (e) => this.#onPointerDown(e));
    on(canvas, 'pointermove', (e) => this.#onPointerMove(e));
    on(canvas, 'pointerup', (e) => this.#onPointerUp(e));
    on(canvas, 'pointercancel', (e) => this.#onPointerUp(e));
    on(canvas, 'wheel', (e) => this.#onWheel(e), { passive: false });
    on(canvas, 'dblclick', (e) => { e.preventDefault(); this.fit(); });
    on(canvas, 'keydown', (e) => this.#onKey(e));

    if (typeof ResizeObserver === 'function') {
      const observer = new ResizeObserver(() => {
        // Drawing right here (before paint) avoids one stretched frame on resize;
        // the canvas is CSS-sized, so changing its backing store does not loop.
        if (this.#syncSize()) this.#renderNow();
      });
      observer.observe(canvas);
      this.#resizeObserver = observer;
    }
    this.#watchDpr();
    if (typeof matchMedia === 'function') {
      // Colours come from CSS custom properties; a theme switch must repaint.
      on(matchMedia('(prefers-color-scheme: dark)'), 'change', () => this.#requestDraw());
    }
    this.#requestDraw();
  }

  /**
   * Sets the win set used for the cones (m, rad); missing fields keep their value (no
   * cone is drawn until all four are known).
   * @param {{dMin?: number, dMax?: number, bearingMax?: number, angleOffMax?: number}} rules
   */
  setRules(rules) {
    const next = { dMin: NaN, dMax: NaN, bearingMax: NaN, angleOffMax: NaN, ...this.#rules };
    for (const k of /** @type {const} */ (['dMin', 'dMax', 'bearingMax', 'angleOffMax'])) {
      const v = rules?.[k];
      if (typeof v === 'number' && Number.isFinite(v)) next[k] = v;
    }
    this.#rules = Object.values(next).every(Number.isFinite) ? next : this.#rules;
    this.#requestDraw();
  }

  /**
   * Which aircraft are in their win set at a frame of the current frames (the core's
   * `frameGeometry`): a cone lights up there. Null: none lights.
   * @param {((index: number) => [boolean, boolean]) | null} inWinSet
   */
  setInWinSet(inWinSet) {
    this.#inWinSet = inWinSet;
    this.#requestDraw();
  }

  /**
   * Replaces the whole history. The arena keeps a reference: call it again after
   * changing the array. Throws a RangeError when the length is not a multiple of 9.
   * @param {Float64Array|ArrayLike<number>} frames stride-9 track (see `STRIDE`)
   */
  setFrames(frames) {
    const f = frames instanceof Float64Array ? frames : Float64Array.from(frames ?? []);
    if (f.length % STRIDE !== 0) {
      throw new RangeError(`arena.setFrames: length ${f.length} is not a multiple of ${STRIDE}`);
    }
    this.#frames = f;
    this.#speed = estimateSpeed(f);
    if (!this.#isEditing()) this.#override = [null, null];
    if (this.#autoFit && !this.#isEditing()) this.#fitNow();
    this.#requestDraw();
  }

  /**
   * Shows the state at time t (s), interpolated between substeps; trails are drawn up
   * to t. Cheap: call it from requestAnimationFrame, draws are coalesced.
   * @param {number} t
   */
  setTime(t) {
    const v = Number.isFinite(t) ? t : 0;
    if (v !== this.#time) {
      this.#time = v;
      this.#requestDraw();
    }
  }

  /**
   * How much trail is drawn: the last `seconds` before the shown time, or all of it
   * (null).
   * @param {number | null} seconds
   */
  setTrail(seconds) {
    const v = typeof seconds === 'number' && seconds > 0 ? seconds : null;
    if (v === this.#trail) return;
    this.#trail = v;
    this.#requestDraw();
  }

  /**
   * Time (s) of the last frame, 0 when there is none.
   * @returns {number}
   */
  get duration() {
    const n = frameCount(this.#frames);
    return n ? this.#frames[(n - 1) * STRIDE] : 0;
  }

  /**
   * Predicted tracks from the current state (stride 9, same layout), drawn dashed and
   * faint in each aircraft's colour; [] clears them. `marks[i]`: ghost i's maneuver
   * ends (the core's spelled-out line steps: game `time` and `label`, "+1 s"), drawn as
   * dots with their labels on both tracks.
   * @param {Array<Float64Array>} list
   * @param {GhostMark[][]} [marks]
   */
  setGhosts(list, marks = []) {
    const all = Array.isArray(list) ? list : [];
    const kept = all.map((g, i) => ({ g, m: Array.isArray(marks) ? marks[i] ?? [] : [] })).filter(({ g }) => frameCount(g) > 0);
    this.#ghosts = kept.map(({ g }) => g);
    this.#ghostMarks = kept.map(({ m }) => m);
    this.#requestDraw();
  }

  /**
   * Enables dragging the aircraft's start (body = position, nose handle = heading).
   * @param {boolean} editable
   */
  setEditable(editable) {
    const v = Boolean(editable);
    if (v === this.#editable) return;
    this.#editable = v;
    if (!v) {
      if (this.#isEditing()) this.#gesture = null;
      this.#override = [null, null];
      this.#pendingStart = null;
      this.#canvas.style.cursor = 'grab';
    }
    this.#requestDraw();
  }

  /**
   * A banner drawn at the top of the arena; null (or '') removes it.
   * @param {string|null} text
   */
  setHighlight(text) {
    const v = text ? String(text) : null;
    if (v === this.#highlight) return;
    this.#highlight = v;
    this.#requestDraw();
  }

  /**
   * Marks the aircraft a person flies with "YOU" (1 or 2; 0 for nobody).
   * @param {0 | 1 | 2} player
   */
  setYou(player) {
    const v = player === 1 || player === 2 ? player : 0;
    if (v === this.#you) return;
    this.#you = v;
    this.#requestDraw();
  }

  /**
   * Zooms and pans so that the whole track, ghosts and win cones are visible; later
   * setFrames and resizes keep fitting until the user zooms, pans or edits.
   */
  fit() {
    if (this.#destroyed) return;
    this.#autoFit = true;
    this.#syncSize();
    this.#fitNow();
    this.#requestDraw();
  }

  /**
   * Re-reads the canvas's CSS size and the device pixel ratio (also done
   * automatically through a ResizeObserver).
   */
  resize() {
    if (this.#destroyed) return;
    this.#syncSize();
    this.#requestDraw();
  }

  /**
   * Removes every listener, observer and animation frame the arena owns and restores
   * the canvas's style; the arena is inert afterwards.
   */
  destroy() {
    if (this.#destroyed) return;
    this.#destroyed = true;
    this.#abort.abort();
    this.#resizeObserver?.disconnect();
    this.#resizeObserver = null;
    if (this.#raf) cancelAnimationFrame(this.#raf);
    this.#raf = 0;
    for (const id of this.#pointers.keys()) {
      if (this.#canvas.hasPointerCapture?.(id)) this.#canvas.releasePointerCapture(id);
    }
    this.#pointers.clear();
    this.#gesture = null;
    this.#pendingStart = null;
    const s = this.#savedStyle;
    this.#canvas.style.touchAction = s.touchAction;
    this.#canvas.style.cursor = s.cursor;
    if (!s.hadTabIndex) this.#canvas.removeAttribute('tabindex');
  }

  /**
   * The current picture as a PNG (drawn now, at the device pixel ratio).
   * @returns {Promise<Blob>}
   */
  toPNG() {
    if (this.#destroyed) return Promise.reject(new Error('arena.toPNG: arena destroyed'));
    this.#syncSize();
    this.#render();
    return new Promise((resolve, reject) => {
      this.#canvas.toBlob(
        (b) => (b ? resolve(b) : reject(new Error('arena.toPNG: canvas is empty'))),
        'image/png',
      );
    });
  }

  // --- scheduling -------------------------------------------------------------

  #requestDraw() {
    if (this.#destroyed || this.#raf) return;
    this.#raf = requestAnimationFrame(() => {
      this.#raf = 0;
      this.#renderNow();
    });
  }

  /** Emits a pending (throttled) start change, then draws. */
  #renderNow() {
    if (this.#destroyed) return;
    if (this.#raf) {
      cancelAnimationFrame(this.#raf);
      this.#raf = 0;
    }
    const pending = this.#pendingStart;
    this.#pendingStart = null;
    try {
      if (pending) this.#emit(pending.player, pending.start);
    } finally {
      // Cheap when nothing changed; catches sizes the ResizeObserver has not yet
      // reported (e.g. the first frame).
      this.#syncSize();
      this.#render();
    }
  }

  #emit(player, start) {
    this.#onStartChange?.(player, { ...start });
  }

  /** Re-reads size and DPR; returns true when anything changed. */
  #syncSize() {
    const c = this.#canvas;
    const w = c.clientWidth;
    const h = c.clientHeight;
    const dpr = pixelRatio();
    if (w === this.#cssW && h === this.#cssH && dpr === this.#dpr) return false;
    const bw = Math.max(1, Math.min(MAX_BACKING, Math.round(w * dpr)));
    const bh = Math.max(1, Math.min(MAX_BACKING, Math.round(h * dpr)));
    if (c.width !== bw) c.width = bw;
    if (c.height !== bh) c.height = bh;
    const oldW = this.#cssW;
    const oldH = this.#cssH;
    this.#cssW = w;
    this.#cssH = h;
    this.#dpr = dpr;
    if (this.#autoFit || oldW === 0 || oldH === 0) {
      this.#fitNow();
    } else {
      // Keep the world point at the centre where it was.
      this.#view = { ...this.#view, ox: this.#view.ox + (w - oldW) / 2, oy: this.#view.oy + (h - oldH) / 2 };
    }
    return true;
  }

  /**
   * DPR changes (moving the window to another screen, browser zoom) do not always
   * resize the canvas in CSS pixels, so watch the resolution media query too.
   */
  #watchDpr() {
    if (typeof matchMedia !== 'function' || this.#destroyed) return;
    const mq = matchMedia(`(resolution: ${pixelRatio()}dppx)`);
    mq.addEventListener('change', () => {
      this.#watchDpr();
      this.resize();
    }, { once: true, signal: this.#abort.signal });
  }

  #fitNow() {
    if (this.#cssW <= 0 || this.#cssH <= 0) return;
    const b = this.#contentBounds();
    const top = this.#highlight ? 48 : 30;
    this.#view = fitView(b, this.#cssW, this.#cssH, { top, right: 30, bottom: 36, left: 30 });
  }

  /**
   * Track, ghosts, edited starts and the cones at the start, at the end and at the
   * shown time (the cones at every frame would leave the track small in a corner of
   * the view). Without frames: the paper's 5 m start square.
   */
  #contentBounds() {
    const b = emptyBounds();
    trackBounds(this.#frames, b);
    for (const g of this.#ghosts) trackBounds(g, b);
    const n = frameCount(this.#frames);
    if (n > 0) {
      const states = [this.#startState(), this.#currentState()?.aircraft, [aircraftAtFrame(this.#frames, n - 1, 1), aircraftAtFrame(this.#frames, n - 1, 2)]];
      for (const pair of states) {
        if (!pair) continue;
        for (const a of pair) {
          extendBounds(b, a.x, a.y);
          if (this.#rules) mergeBounds(b, coneBounds(coneGeometry(a, this.#rules)));
        }
      }
    }
    if (!(b.maxX >= b.minX && b.maxY >= b.minY)) return { minX: -2.5, minY: -2.5, maxX: 2.5, maxY: 2.5 };
    return b;
  }

  // --- state helpers ------------------------------------------------------------

  /**
   * The start (frame 0) with edits applied, or null with no frames.
   * @returns {[Start, Start] | null}
   */
  #startState() {
    if (frameCount(this.#frames) === 0) return null;
    return [this.#override[0] ?? aircraftAtFrame(this.#frames, 0, 1), this.#override[1] ?? aircraftAtFrame(this.#frames, 0, 2)];
  }

  /**
   * The state shown at the current time; edits replace the aircraft while the shown
   * time is still the start.
   */
  #currentState() {
    const s = stateAt(this.#frames, this.#time);
    if (!s) return null;
    if (this.#time <= this.#frames[0]) {
      s.aircraft = [this.#override[0] ?? s.aircraft[0], this.#override[1] ?? s.aircraft[1]];
    }
    return s;
  }

  #isEditing() {
    return this.#gesture?.kind === 'move' || this.#gesture?.kind === 'heading';
  }

  // --- input ----------------------------------------------------------------------

  /**
   * @param {PointerEvent | WheelEvent} e
   * @returns {[number, number]} CSS px in the canvas
   */
  #pos(e) {
    const r = this.#canvas.getBoundingClientRect();
    return [e.clientX - r.left - this.#canvas.clientLeft, e.clientY - r.top - this.#canvas.clientTop];
  }

  /**
   * Which edit handle is under a point: the nearest of both aircraft's nose handles
   * (within HANDLE_HIT) and bodies (within BODY_HIT).
   */
  /**
   * @param {number} sx
   * @param {number} sy
   * @returns {{ player: 1 | 2, part: 'heading' | 'body', d: number } | null}
   */
  #hit(sx, sy) {
    if (!this.#editable) return null;
    const start = this.#startState();
    if (!start) return null;
    /** @type {{ player: 1 | 2, part: 'heading' | 'body', d: number } | null} */
    let best = null;
    start.forEach((a, k) => {
      const player = /** @type {1 | 2} */ (k + 1);
      const [bx, by] = worldToScreen(this.#view, a.x, a.y);
      const hx = bx + HANDLE_PX * Math.cos(a.heading);
      const hy = by + HANDLE_PX * Math.sin(a.heading);
      const dh = Math.hypot(sx - hx, sy - hy);
      const db = Math.hypot(sx - bx, sy - by);
      // Handles win ties with bodies: they are smaller and harder to grab.
      if (dh < HANDLE_HIT && (!best || dh - 2 < best.d)) best = { player, part: 'heading', d: dh - 2 };
      if (db < BODY_HIT && (!best || db < best.d)) best = { player, part: 'body', d: db };
    });
    return best;
  }

  #onPointerDown(e) {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    const p = this.#pos(e);
    this.#pointers.set(e.pointerId, p);
    try {
      this.#canvas.setPointerCapture(e.pointerId);
    } catch {
      // The pointer may already be gone (or be synthetic): dragging still works while
      // it stays over the canvas.
    }
    this.#canvas.focus({ preventScroll: true });
    if (this.#pointers.size === 2) {
      if (this.#isEditing()) this.#finishEdit();
      this.#startPinch();
      return;
    }
    if (this.#pointers.size > 2) return;
    // No text selection or compatibility mouse events while dragging on the canvas;
    // focus (for the keyboard) is given explicitly above.
    e.preventDefault();
    const h = this.#hit(p[0], p[1]);
    const starts = this.#startState();
    if (h && starts) {
      const start = starts[h.player - 1];
      const [wx, wy] = screenToWorld(this.#view, p[0], p[1]);
      this.#autoFit = false;
      this.#gesture = {
        kind: h.part === 'body' ? 'move' : 'heading',
        id: e.pointerId,
        player: h.player,
        original: { ...start },
        offset: [start.x - wx, start.y - wy],
        moved: false,
      };
      this.#canvas.style.cursor = h.part === 'body' ? 'move' : 'crosshair';
    } else {
      this.#gesture = { kind: 'pan', id: e.pointerId, last: p };
      this.#canvas.style.cursor = 'grabbing';
    }
  }

  #startPinch() {
    const [a, b] = [...this.#pointers.entries()];
    this.#gesture = { kind: 'pinch', ids: [a[0], b[0]], last: [a[1], b[1]] };
  }

  #onPointerMove(e) {
    const g = this.#gesture;
    if (!this.#pointers.has(e.pointerId)) {
      // Hover: show what a press would do.
      if (!g && e.pointerType === 'mouse') {
        const [sx, sy] = this.#pos(e);
        const h = this.#hit(sx, sy);
        this.#canvas.style.cursor = h ? (h.part === 'body' ? 'move' : 'crosshair') : 'grab';
      }
      return;
    }
    const p = this.#pos(e);
    this.#pointers.set(e.pointerId, p);
    if (!g) return;
    if (g.kind === 'pan' && g.id === e.pointerId) {
      this.#autoFit = false;
      this.#view = { ...this.#view, ox: this.#view.ox + p[0] - g.last[0], oy: this.#view.oy + p[1] - g.last[1] };
      g.last = p;
      this.#requestDraw();
    } else if (g.kind === 'pinch') {
      const q = g.ids.map((id) => this.#pointers.get(id));
      if (!q[0] || !q[1]) return;
      const [o0, o1] = g.last;
      const d0 = Math.hypot(o1[0] - o0[0], o1[1] - o0[1]);
      const d1 = Math.hypot(q[1][0] - q[0][0], q[1][1] - q[0][1]);
      const m0 = [(o0[0] + o1[0]) / 2, (o0[1] + o1[1]) / 2];
      const m1 = [(q[0][0] + q[1][0]) / 2, (q[0][1] + q[1][1]) / 2];
      // Zoom about the old midpoint, then move it with the fingers.
      const z = zoomAt(this.#view, m0[0], m0[1], d0 > 0 && d1 > 0 ? d1 / d0 : 1);
      this.#view = { ...z, ox: z.ox + m1[0] - m0[0], oy: z.oy + m1[1] - m0[1] };
      g.last = [q[0], q[1]];
      this.#autoFit = false;
      this.#requestDraw();
    } else if ((g.kind === 'move' || g.kind === 'heading') && g.id === e.pointerId) {
      e.preventDefault();
      const starts = this.#startState();
      if (!starts) return;
      const cur = starts[g.player - 1];
      const [wx, wy] = screenToWorld(this.#view, p[0], p[1]);
      let next;
      if (g.kind === 'move') {
        next = { ...cur, x: wx + g.offset[0], y: wy + g.offset[1] };
      } else {
        const [bx, by] = worldToScreen(this.#view, cur.x, cur.y);
        // Too close to the centre the direction is noise.
        if (Math.hypot(p[0] - bx, p[1] - by) < 4) return;
        next = { ...cur, heading: wrapAngle(Math.atan2(wy - cur.y, wx - cur.x)) };
      }
      g.moved = true;
      this.#override[g.player - 1] = next;
      this.#pendingStart = { player: g.player, start: next };
      this.#requestDraw();
    }
  }

  #onPointerUp(e) {
    if (!this.#pointers.has(e.pointerId)) return;
    this.#pointers.delete(e.pointerId);
    if (this.#canvas.hasPointerCapture?.(e.pointerId)) this.#canvas.releasePointerCapture(e.pointerId);
    const g = this.#gesture;
    if (!g) return;
    if ((g.kind === 'move' || g.kind === 'heading') && g.id === e.pointerId) {
      this.#finishEdit();
    } else if (g.kind === 'pinch') {
      // One finger left: keep panning with it.
      const rest = [...this.#pointers.entries()][0];
      this.#gesture = rest ? { kind: 'pan', id: rest[0], last: rest[1] } : null;
    } else if (g.kind === 'pan' && g.id === e.pointerId) {
      this.#gesture = null;
    }
    if (!this.#gesture) this.#canvas.style.cursor = 'grab';
  }

  /** Ends an edit drag: the final start is reported now, not at the next frame. */
  #finishEdit() {
    const g = this.#gesture;
    this.#gesture = null;
    this.#pendingStart = null;
    if (g && (g.kind === 'move' || g.kind === 'heading') && g.moved) {
      const start = this.#override[g.player - 1];
      if (start) this.#emit(g.player, start);
    }
    this.#requestDraw();
  }

  #onWheel(e) {
    e.preventDefault();
    const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? this.#cssH : 1;
    // Trackpad pinch arrives as ctrl+wheel with small deltas: make it stronger.
    const k = e.ctrlKey ? 0.01 : 0.0015;
    const [sx, sy] = this.#pos(e);
    this.#view = zoomAt(this.#view, sx, sy, Math.exp(-e.deltaY * unit * k));
    this.#autoFit = false;
    this.#requestDraw();
  }

  #onKey(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const cx = this.#cssW / 2;
    const cy = this.#cssH / 2;
    const panX = Math.max(20, this.#cssW * 0.1);
    const panY = Math.max(20, this.#cssH * 0.1);
    const v = this.#view;
    switch (e.key) {
      case '+': case '=': this.#view = zoomAt(v, cx, cy, 1.25); break;
      case '-': case '_': this.#view = zoomAt(v, cx, cy, 1 / 1.25); break;
      case '0': e.preventDefault(); this.fit(); return;
      // An arrow moves the viewpoint that way: the picture moves the other way.
      case 'ArrowLeft': this.#view = { ...v, ox: v.ox + panX }; break;
      case 'ArrowRight': this.#view = { ...v, ox: v.ox - panX }; break;
      case 'ArrowUp': this.#view = { ...v, oy: v.oy + panY }; break;
      case 'ArrowDown': this.#view = { ...v, oy: v.oy - panY }; break;
      case 'Escape':
        const g = this.#gesture;
        if (g && (g.kind === 'move' || g.kind === 'heading')) {
          // Put the aircraft back where the drag started.
          this.#override[g.player - 1] = g.original;
          g.moved = true;
          this.#finishEdit();
          e.preventDefault();
        }
        return;
      default: return;
    }
    e.preventDefault();
    this.#autoFit = false;
    this.#requestDraw();
  }

  // --- drawing ----------------------------------------------------------------------

  #colours() {
    return readTheme(this.#canvas, FALLBACK);
  }

  /** The context of a draw: the draw methods run from #render, which has checked it. */
  get #context() {
    return /** @type {CanvasRenderingContext2D} */ (this.#ctx);
  }

  #render() {
    const ctx = this.#ctx;
    const w = this.#cssW;
    const h = this.#cssH;
    if (!ctx || w <= 0 || h <= 0) return;
    const col = this.#colours();
    const colour = [col.blue, col.red];
    ctx.setTransform(this.#dpr, 0, 0, this.#dpr, 0, 0);
    ctx.globalAlpha = 1;
    ctx.setLineDash([]);
    ctx.fillStyle = col.bg;
    ctx.fillRect(0, 0, w, h);

    this.#drawGrid(col);
    const cur = this.#currentState();
    if (cur) {
      const [a1, a2] = cur.aircraft;
      const winning = this.#inWinSet?.(cur.index) ?? [false, false];
      if (this.#rules) for (let k = 0; k < 2; k++) this.#drawCone(cur.aircraft[k], this.#rules, colour[k], winning[k]);
      this.#drawGhosts(colour, col);
      this.#drawTrails(cur, colour, col, this.#labelObstacles(cur));
      this.#drawRange(a1, a2, col);
      const start = this.#startState();
      for (let k = 0; k < 2; k++) {
        this.#drawAircraft(cur.aircraft[k], colour[k], col);
        if (this.#editable && start) this.#drawHandle(start[k], colour[k], col);
      }
      if (this.#you) this.#drawYou(cur.aircraft[this.#you - 1], colour[this.#you - 1], col);
    } else {
      this.#drawGhosts(colour, col);
    }
    this.#drawScaleBar(col);
    this.#drawAxes(col);
    if (this.#highlight) this.#drawBanner(col);
  }

  /** Grid lines snapped to device pixels so they stay one pixel wide and crisp. */
  #drawGrid(col) {
    const ctx = this.#context;
    const v = this.#view;
    const step = niceStep(48 / v.scale);
    const [x0, y0] = screenToWorld(v, 0, 0);
    const [x1, y1] = screenToWorld(v, this.#cssW, this.#cssH);
    const dpr = this.#dpr;
    const snap = (s) => (Math.round(s * dpr) + 0.5) / dpr;
    const lines = (axisZero) => {
      ctx.beginPath();
      for (let i = Math.ceil(x0 / step); i <= Math.floor(x1 / step); i++) {
        if ((i === 0) !== axisZero) continue;
        const sx = snap(v.ox + i * step * v.scale);
        ctx.moveTo(sx, 0);
        ctx.lineTo(sx, this.#cssH);
      }
      for (let j = Math.ceil(y0 / step); j <= Math.floor(y1 / step); j++) {
        if ((j === 0) !== axisZero) continue;
        const sy = snap(v.oy + j * step * v.scale);
        ctx.moveTo(0, sy);
        ctx.lineTo(this.#cssW, sy);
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

  #drawCone(ac, rules, colour, winning) {
    const ctx = this.#context;
    const c = coneGeometry(ac, rules);
    const [sx, sy] = worldToScreen(this.#view, c.x, c.y);
    const r0 = c.rMin * this.#view.scale;
    const r1 = c.rMax * this.#view.scale;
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
  #tracePath(frames, player, lastIndex, end, begin = null) {
    const ctx = this.#context;
    const v = this.#view;
    const o = player === 1 ? 1 : 5;
    ctx.beginPath();
    const first = begin ? begin.aircraft[player - 1] : { x: frames[o], y: frames[o + 1] };
    ctx.moveTo(v.ox + first.x * v.scale, v.oy + first.y * v.scale);
    const i0 = begin ? begin.index + 1 : 1;
    for (let i = i0, p = i0 * STRIDE + o; i <= lastIndex; i++, p += STRIDE) {
      ctx.lineTo(v.ox + frames[p] * v.scale, v.oy + frames[p + 1] * v.scale);
    }
    if (end) ctx.lineTo(v.ox + end.x * v.scale, v.oy + end.y * v.scale);
  }

  #drawGhosts(colour, col) {
    if (!this.#ghosts.length) return;
    const ctx = this.#context;
    this.#placedGhostLabels = [];
    ctx.lineWidth = 1.5;
    ctx.setLineDash([5, 4]);
    ctx.globalAlpha = 0.55;
    for (const [i, g] of this.#ghosts.entries()) {
      this.#drawGhostMarks(g, this.#ghostMarks[i] ?? [], colour, col);
      const n = frameCount(g);
      for (const player of PLAYERS) {
        ctx.strokeStyle = colour[player - 1];
        this.#tracePath(g, player, n - 1, null);
        ctx.stroke();
        const e = aircraftAtFrame(g, n - 1, player);
        const [ex, ey] = worldToScreen(this.#view, e.x, e.y);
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
  #markAircraft(s, colour, col, placed, radius, label, boxAt, textAt) {
    const ctx = this.#context;
    for (const player of PLAYERS) {
      const a = s.aircraft[player - 1];
      const [sx, sy] = worldToScreen(this.#view, a.x, a.y);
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

  #drawGhostMarks(g, marks, colour, col) {
    if (!marks.length) return;
    const ctx = this.#context;
    const end = g[(frameCount(g) - 1) * STRIDE];
    ctx.save();
    ctx.setLineDash([]);
    ctx.font = GHOST_FONT;
    ctx.textBaseline = 'middle';
    const placed = this.#placedGhostLabels;
    for (const m of marks) {
      if (!(m.time <= end + 1e-9)) break;
      const s = stateAt(g, m.time);
      if (!s) break;
      // Below-left of the dot, where the trail's own stamps (above-right) are not.
      this.#markAircraft(s, colour, col, placed, 2, m.label, (sx, sy, tw) => [sx - tw - 7, sy + 1, sx - 3, sy + 13], (box, sx, sy) => [box[0] + 2, sy + 7]);
    }
    ctx.restore();
  }

  /** Label boxes of the ghost marks drawn in this frame (reset by each draw). */
  #placedGhostLabels = [];

  /**
   * Screen boxes that time-stamp labels must not cover: the glyphs, their bank tags
   * and the range label (all drawn later, on top).
   */
  #labelObstacles(cur) {
    const ctx = this.#context;
    ctx.font = FONT;
    const boxes = [];
    const pts = cur.aircraft.map((a) => worldToScreen(this.#view, a.x, a.y));
    cur.aircraft.forEach((a, k) => {
      const [sx, sy] = pts[k];
      boxes.push([sx - 15, sy - 15, sx + 15, sy + 15]);
      const tag = bankTag(a.bank);
      if (tag) {
        const [tx, ty] = bankTagPos(sx, sy, a.heading);
        const w = ctx.measureText(tag).width / 2 + 2;
        boxes.push([tx - w, ty - 8, tx + w, ty + 8]);
      }
    });
    const [lx, ly] = rangeLabelPos(pts[0], pts[1]);
    boxes.push([lx - 26, ly - 8, lx + 26, ly + 8]);
    if (this.#you) {
      const [yx, yy] = youLabelPos(pts[this.#you - 1]);
      boxes.push([yx - 16, yy - 8, yx + 16, yy + 8]);
    }
    return boxes;
  }

  #drawTrails(cur, colour, col, placed) {
    const ctx = this.#context;
    const frames = this.#frames;
    const start = this.#startState();
    if (!start) return;
    // At the start there is no trail yet, and the start may be being edited.
    const atStart = this.#time <= frames[0];
    const t = Math.min(this.#time, this.duration);
    // "Last 10 s": the trail (and its labels) begin that long before the shown time.
    const from = this.#trail !== null && t - this.#trail > frames[0] ? t - this.#trail : frames[0];
    const begin = from > frames[0] ? stateAt(frames, from) : null;
    ctx.lineWidth = 1.6;
    ctx.lineJoin = 'round';
    for (const player of PLAYERS) {
      if (!atStart) {
        ctx.strokeStyle = colour[player - 1];
        this.#tracePath(frames, player, cur.index, cur.aircraft[player - 1], begin);
        ctx.stroke();
      }
      // Start marker: a hollow ring, as in the paper's Figure 4.
      const s = start[player - 1];
      const [sx, sy] = worldToScreen(this.#view, s.x, s.y);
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
    const step = labelStep(t - from, this.#speed * this.#view.scale);
    if (!(t >= step)) return;
    ctx.font = FONT;
    ctx.textBaseline = 'middle';
    const max = Math.min(Math.floor(t / step + 1e-9), 2000);
    for (let k = Math.max(1, Math.ceil(from / step - 1e-9)); k <= max; k++) {
      const ts = k * step;
      const s = stateAt(frames, ts);
      if (!s) break;
      this.#markAircraft(s, colour, col, placed, 2.6, `${Number(ts.toPrecision(6))} s`, (sx, sy, tw) => [sx + 5, sy - 14, sx + 7 + tw, sy - 2], (_box, sx, sy) => [sx + 6, sy - 8]);
    }
  }

  #drawRange(a1, a2, col) {
    const ctx = this.#context;
    const [x1, y1] = worldToScreen(this.#view, a1.x, a1.y);
    const [x2, y2] = worldToScreen(this.#view, a2.x, a2.y);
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
    const d = Math.hypot(a2.x - a1.x, a2.y - a1.y);
    const [lx, ly] = rangeLabelPos([x1, y1], [x2, y2]);
    ctx.font = FONT;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    haloText(ctx, `${d.toFixed(2)} m`, lx, ly, col.fg, col.bg);
    ctx.textAlign = 'start';
  }

  /**
   * The glyph points along the heading (canvas rotation = heading). Bank is shown by
   * foreshortening the lowered wing and stretching the raised one (exaggerated so
   * 23 deg is obvious at a glance), plus a small "R23°"/"L23°" tag behind the tail.
   */
  #drawAircraft(a, colour, col) {
    const ctx = this.#context;
    const [sx, sy] = worldToScreen(this.#view, a.x, a.y);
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
    if (tag) {
      ctx.font = FONT;
      ctx.textBaseline = 'middle';
      ctx.textAlign = 'center';
      const [tx, ty] = bankTagPos(sx, sy, a.heading);
      haloText(ctx, tag, tx, ty, colour, col.bg);
      ctx.textAlign = 'start';
    }
  }

  /** "YOU" above the aircraft a person flies, so that they find it at a glance. */
  #drawYou(a, colour, col) {
    const ctx = this.#context;
    const [x, y] = youLabelPos(worldToScreen(this.#view, a.x, a.y));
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
  #drawHandle(a, colour, col) {
    const ctx = this.#context;
    const [sx, sy] = worldToScreen(this.#view, a.x, a.y);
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


  #drawScaleBar(col) {
    const ctx = this.#context;
    const len = niceStep(80 / this.#view.scale);
    const px = len * this.#view.scale;
    const x = 12;
    const y = this.#cssH - 14;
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
  #drawAxes(col) {
    const ctx = this.#context;
    const ox = this.#cssW - 92;
    const oy = this.#cssH - 44;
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

  #bannerWidth() {
    this.#context.font = `bold ${FONT}`;
    return this.#context.measureText(this.#highlight ?? '').width + 28;
  }

  #drawBanner(col) {
    const ctx = this.#context;
    const w = this.#bannerWidth();
    const x = (this.#cssW - w) / 2;
    ctx.fillStyle = col.fg;
    ctx.globalAlpha = 0.88;
    roundRect(ctx, x, 8, w, 28, 6);
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.fillStyle = col.bg;
    ctx.font = `bold ${FONT}`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(this.#highlight ?? '', this.#cssW / 2, 22);
    ctx.textAlign = 'start';
  }
}

function mergeBounds(b, c) {
  extendBounds(b, c.minX, c.minY);
  return extendBounds(b, c.maxX, c.maxY);
}

function emptyBounds() {
  return { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
}

/**
 * Mean ground speed over the track (path length / duration), the larger of the two
 * aircraft; used to space the time stamps. 2.5 m/s (the paper's) without motion.
 */
function estimateSpeed(frames) {
  const n = frameCount(frames);
  if (n < 2) return 2.5;
  const dur = frames[(n - 1) * STRIDE] - frames[0];
  if (!(dur > 0)) return 2.5;
  let best = 0;
  for (const o of [1, 5]) {
    let len = 0;
    for (let i = 1, p = STRIDE + o; i < n; i++, p += STRIDE) {
      len += Math.hypot(frames[p] - frames[p - STRIDE], frames[p + 1] - frames[p + 1 - STRIDE]);
    }
    best = Math.max(best, len / dur);
  }
  return best > 0 ? best : 2.5;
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

/** Above the glyph (clear of its wings whatever the heading), or below it near the top
 * edge, where the outcome banner is drawn. */
function youLabelPos([sx, sy]) {
  return [sx, sy - 24 < 44 ? sy + 26 : sy - 24];
}

function bankTagPos(sx, sy, heading) {
  return [sx - 26 * Math.cos(heading), sy - 26 * Math.sin(heading)];
}

/**
 * Beside the range line's midpoint, off the line (perpendicular), so the label does
 * not sit on the dashes.
 */
function rangeLabelPos([x1, y1], [x2, y2]) {
  const len = Math.hypot(x2 - x1, y2 - y1) || 1;
  return [(x1 + x2) / 2 - ((y2 - y1) / len) * 12, (y1 + y2) / 2 + ((x2 - x1) / len) * 12];
}
