// @ts-check
/**
 * The canvas arena of the playground: draws an engagement (trails, win cones,
 * aircraft, range) and handles zoom, pan and editing of the initial state. The
 * geometry in numbers and words is the readout's (readout-view.js), from the core; which
 * aircraft is in its win set comes from the core too (`setInWinSet`).
 *
 * The arena is five modules: geometry.js (pure math, no DOM, what the node tests
 * exercise, re-exported here), paint.js (one frame drawn from a scene), labels.js
 * (where the labels beside the aircraft go, clear of each other), input.js
 * (pointer, pinch, wheel and key editing) and this one, `class Arena`, which holds
 * the state, sizes the canvas and wires events; it touches the DOM only when it is
 * constructed (so importing this module in node is safe).
 *
 * Frame of the world: x north, y east, heading clockwise from north, velocity
 * direction (cos h, sin h). On the canvas world x goes right and world y goes down
 * with no flip, so a heading is also the canvas rotation angle and a right turn
 * (positive bank) looks like a right turn.
 */

import { pixelRatio } from '../../canvas/canvas.js';
import {
  aircraftAtFrame, coneBounds, worldToScreen, coneGeometry, extendBounds, fitView, frameCount, frameLayout, stateAt, trackBounds,
} from './geometry.js';
import { MAX_BACKING, paintArena } from './paint.js';
import { onKey, onPointerDown, onPointerMove, onPointerUp, onWheel } from './input.js';

export * from './geometry.js';

/** @typedef {import('./geometry.js').Start} Start */
/** @typedef {import('./geometry.js').Gesture} Gesture */
/** @typedef {import('./geometry.js').View} View */
/** @typedef {import('./geometry.js').GhostMark} GhostMark */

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

  /** Numbers a frame of the tracks drawn (the layout's). */
  get stride() {
    return this.layout.stride;
  }

  /**
   * @param {HTMLCanvasElement} canvas the canvas to draw on (sized by CSS)
   * @param {{layout: import('./geometry.js').FrameLayout, onStartChange?: (player: 1|2, start: {x:number,y:number,heading:number,bank:number}) => void}} options
   *   `layout` the frames of the tracks it is given (the core's, `frameLayout(describe())`)
   */
  constructor(canvas, options) {
    /** The frames of the tracks drawn, checked as the core's. */
    this.layout = frameLayout({ snapshotStride: options?.layout?.stride, frameAircraft: options?.layout?.aircraft });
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
    const host = this.#host();
    on(canvas, 'pointerdown', (e) => onPointerDown(host, e));
    on(canvas, 'pointermove', (e) => onPointerMove(host, e));
    on(canvas, 'pointerup', (e) => onPointerUp(host, e));
    on(canvas, 'pointercancel', (e) => onPointerUp(host, e));
    on(canvas, 'wheel', (e) => onWheel(host, e), { passive: false });
    on(canvas, 'dblclick', (e) => { e.preventDefault(); this.fit(); });
    on(canvas, 'keydown', (e) => onKey(host, e));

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
   * changing the array. Throws a RangeError when the length is not a multiple of the
   * stride.
   * @param {Float64Array|ArrayLike<number>} frames a track (`stride` numbers a frame)
   */
  setFrames(frames) {
    const f = frames instanceof Float64Array ? frames : Float64Array.from(frames ?? []);
    if (f.length % this.stride !== 0) {
      throw new RangeError(`arena.setFrames: length ${f.length} is not a multiple of ${this.stride}`);
    }
    this.#frames = f;
    this.#speed = estimateSpeed(f, this.layout);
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
    const n = frameCount(this.#frames, this.stride);
    return n ? this.#frames[(n - 1) * this.stride] : 0;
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
    const kept = all.map((g, i) => ({ g, m: Array.isArray(marks) ? marks[i] ?? [] : [] })).filter(({ g }) => frameCount(g, this.stride) > 0);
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
  /**
   * Where both aircraft of the shown time are drawn, CSS px, with the canvas' size:
   * `[[x, y, width, height], ...]` (for tests and scripts: is the pair in the picture?).
   * @returns {Array<[number, number, number, number]>}
   */
  screenPositions() {
    const s = this.#currentState();
    return (s?.aircraft ?? []).map((a) => {
      const [x, y] = worldToScreen(this.#view, a.x, a.y);
      return /** @type {[number, number, number, number]} */ ([x, y, this.#cssW, this.#cssH]);
    });
  }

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
    trackBounds(this.#frames, this.layout, b);
    for (const g of this.#ghosts) trackBounds(g, this.layout, b);
    const n = frameCount(this.#frames, this.stride);
    if (n > 0) {
      const states = [this.#startState(), this.#currentState()?.aircraft, [aircraftAtFrame(this.#frames, n - 1, 1, this.layout), aircraftAtFrame(this.#frames, n - 1, 2, this.layout)]];
      for (const pair of states) {
        if (!pair) continue;
        for (const a of pair) {
          extendBounds(b, a.x, a.y);
          if (this.#rules) mergeBounds(b, coneBounds(coneGeometry(a, this.#rules)));
        }
      }
      // At the start, where each aircraft heads in its first seconds is in view too:
      // the first maneuvers do not fly out of the picture.
      if (n === 1) {
        for (const a of this.#startState() ?? []) {
          const ahead = FIRST_SECONDS * this.#speed;
          extendBounds(b, a.x + ahead * Math.cos(a.heading), a.y + ahead * Math.sin(a.heading));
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
    if (frameCount(this.#frames, this.stride) === 0) return null;
    return [this.#override[0] ?? aircraftAtFrame(this.#frames, 0, 1, this.layout), this.#override[1] ?? aircraftAtFrame(this.#frames, 0, 2, this.layout)];
  }

  /**
   * The state shown at the current time; edits replace the aircraft while the shown
   * time is still the start.
   */
  #currentState() {
    const s = stateAt(this.#frames, this.#time, this.layout);
    if (!s) return null;
    if (this.#time <= this.#frames[0]) {
      s.aircraft = [this.#override[0] ?? s.aircraft[0], this.#override[1] ?? s.aircraft[1]];
    }
    return s;
  }

  #isEditing() {
    return this.#gesture?.kind === 'move' || this.#gesture?.kind === 'heading';
  }

  /**
   * The arena's state as input.js reads and changes it: accessors over the private
   * fields, so the handlers live in their own module and the fields stay private.
   */
  #host() {
    const self = this;
    return {
      get autoFit() { return self.#autoFit; },
      set autoFit(v) { self.#autoFit = v; },
      get canvas() { return self.#canvas; },
      get cssH() { return self.#cssH; },
      get cssW() { return self.#cssW; },
      get editable() { return self.#editable; },
      get gesture() { return self.#gesture; },
      set gesture(v) { self.#gesture = v; },
      get override() { return self.#override; },
      get pendingStart() { return self.#pendingStart; },
      set pendingStart(v) { self.#pendingStart = v; },
      get pointers() { return self.#pointers; },
      get view() { return self.#view; },
      set view(v) { self.#view = v; },
      emit: (player, start) => self.#emit(player, start),
      isEditing: () => self.#isEditing(),
      requestDraw: () => self.#requestDraw(),
      startState: () => self.#startState(),
      fit: () => self.fit(),
    };
  }

  #render() {
    const ctx = this.#ctx;
    if (!ctx) return;
    paintArena({
      ctx,
      canvas: this.#canvas,
      cssW: this.#cssW,
      cssH: this.#cssH,
      dpr: this.#dpr,
      view: this.#view,
      frames: this.#frames,
      stride: this.stride,
      layout: this.layout,
      rules: this.#rules,
      inWinSet: this.#inWinSet,
      time: this.#time,
      trail: this.#trail,
      ghosts: this.#ghosts,
      ghostMarks: this.#ghostMarks,
      editable: this.#editable,
      highlight: this.#highlight,
      you: this.#you,
      speed: this.#speed,
      duration: this.duration,
      currentState: () => this.#currentState(),
      startState: () => this.#startState(),
      placedGhostLabels: [],
    });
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
/** Seconds of straight flight from the start kept in view by a fit at the start. */
const FIRST_SECONDS = 2;

function estimateSpeed(frames, layout) {
  const stride = layout.stride;
  const n = frameCount(frames, stride);
  if (n < 2) return 2.5;
  const dur = frames[(n - 1) * stride] - frames[0];
  if (!(dur > 0)) return 2.5;
  let best = 0;
  for (const o of layout.aircraft) {
    let len = 0;
    for (let i = 1, p = stride + o; i < n; i++, p += stride) {
      len += Math.hypot(frames[p] - frames[p - stride], frames[p + 1] - frames[p + 1 - stride]);
    }
    best = Math.max(best, len / dur);
  }
  return best > 0 ? best : 2.5;
}
