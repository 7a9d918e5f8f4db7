// Tests of www/dogfight/arena/arena.js: the pure math helpers (transforms, interpolation, cones,
// steps; the relative geometry and the win test are the core's, tests/wasm_node.rs) and, with a minimal fake DOM, the Arena's lifecycle (draws
// coalesced on demand, no animation loop when idle, destroy removes everything).
// Run: node --test tests/www/
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import {
  MIN_SCALE, MAX_SCALE,
  wrapAngle, lerpAngle, frameCount, frameIndexAt, frameLayout, aircraftAtFrame, stateAt,
  coneGeometry, pointInCone, coneBounds, extendBounds,
  trackBounds, worldToScreen, screenToWorld, zoomAt, fitView, niceStep, timeStampStep,
  wingSpans, bankTag, Arena,
} from '../../www/dogfight/arena/arena.js';
import { placeLabels, placeAircraftLabels } from '../../www/dogfight/arena/labels.js';

// The core's frames: numbers a frame and where each aircraft begins (describe()'s
// snapshotStride and frameAircraft, as description.json holds them).
const LAYOUT = frameLayout(JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8')));
const STRIDE = LAYOUT.stride;
const DEG = Math.PI / 180;
/** A win set to draw cones with (the paper's, m and rad). */
const PAPER_RULES = Object.freeze({ dMin: 0.1, dMax: 3, bearingMax: 30 * DEG, angleOffMax: 60 * DEG });
const close = (a, b, eps = 1e-9, msg = '') =>
  assert.ok(Math.abs(a - b) <= eps, `${msg} expected ${b}, got ${a} (eps ${eps})`);

/// Deterministic generator so failures reproduce.
function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/// A track flown with the paper's dynamics: aircraft 1 rolls right, 2 rolls left.
function makeTrack(seconds, dt = 0.05) {
  const out = [];
  let a = { x: 0, y: 0, heading: 0, bank: 0 };
  let b = { x: 3, y: 2, heading: 3, bank: 0 };
  const step = (s, dir) => {
    const bank = Math.max(-23 * DEG, Math.min(23 * DEG, s.bank + dir * 45 * DEG * dt));
    const heading = wrapAngle(s.heading + (9.81 / 2.5) * Math.tan(bank) * dt);
    return { x: s.x + 2.5 * dt * Math.cos(heading), y: s.y + 2.5 * dt * Math.sin(heading), heading, bank };
  };
  const n = Math.round(seconds / dt);
  for (let k = 0; k <= n; k++) {
    out.push(k * dt, a.x, a.y, a.heading, a.bank, b.x, b.y, b.heading, b.bank);
    a = step(a, 1);
    b = step(b, -1);
  }
  return new Float64Array(out);
}

test('wrapAngle maps into (-pi, pi] and preserves the angle mod 2 pi', () => {
  close(wrapAngle(Math.PI), Math.PI);
  close(wrapAngle(-Math.PI), Math.PI);
  close(wrapAngle(3 * Math.PI / 2), -Math.PI / 2);
  close(wrapAngle(-7 * Math.PI / 2), Math.PI / 2, 1e-12);
  const r = rng(1);
  for (let i = 0; i < 1000; i++) {
    const a = (r() - 0.5) * 100;
    const w = wrapAngle(a);
    assert.ok(w > -Math.PI && w <= Math.PI, `wrap(${a}) = ${w}`);
    close(Math.cos(w), Math.cos(a), 1e-9);
    close(Math.sin(w), Math.sin(a), 1e-9);
  }
});

test('lerpAngle takes the short arc, also across +-pi', () => {
  close(lerpAngle(170 * DEG, -170 * DEG, 0.5), Math.PI, 1e-12);
  close(lerpAngle(-170 * DEG, 170 * DEG, 0.25), -175 * DEG, 1e-12);
  close(lerpAngle(10 * DEG, 30 * DEG, 0.5), 20 * DEG, 1e-12);
  close(lerpAngle(1, 2, 0), 1);
  close(lerpAngle(1, 2, 1), 2);
  // Never the long way: the change is at most pi * u.
  const r = rng(2);
  for (let i = 0; i < 500; i++) {
    const a = (r() - 0.5) * 2 * Math.PI;
    const b = (r() - 0.5) * 2 * Math.PI;
    const m = lerpAngle(a, b, 0.5);
    const d = Math.abs(wrapAngle(m - a));
    assert.ok(d <= Math.PI / 2 + 1e-12, `half-way from ${a} to ${b} moved ${d}`);
    close(Math.abs(wrapAngle(b - m)), d, 1e-9, 'midpoint equidistant');
  }
});

test('frameIndexAt finds the last frame at or before t, clamped', () => {
  const f = makeTrack(3);
  const n = frameCount(f, STRIDE);
  assert.equal(n, 61);
  assert.equal(frameIndexAt(f, -1, STRIDE), 0);
  assert.equal(frameIndexAt(f, NaN, STRIDE), 0);
  assert.equal(frameIndexAt(f, 0, STRIDE), 0);
  assert.equal(frameIndexAt(f, 0.049, STRIDE), 0);
  assert.equal(frameIndexAt(f, 0.05, STRIDE), 1);
  assert.equal(frameIndexAt(f, 1.5, STRIDE), 30);
  assert.equal(frameIndexAt(f, 99, STRIDE), n - 1);
  assert.equal(frameIndexAt(new Float64Array(0), 1, STRIDE), -1);
  // Agrees with a linear scan.
  for (let t = 0; t < 3.2; t += 0.0137) {
    let j = 0;
    for (let i = 0; i < n; i++) if (f[i * STRIDE] <= t) j = i;
    assert.equal(frameIndexAt(f, t, STRIDE), j, `t=${t}`);
  }
});

test('stateAt returns frames exactly and interpolates between them', () => {
  const f = makeTrack(2);
  assert.equal(stateAt(new Float64Array(0), 0, LAYOUT), null);
  const s0 = stateAt(f, 0, LAYOUT);
  assert.deepEqual(s0.aircraft[0], aircraftAtFrame(f, 0, 1, LAYOUT));
  assert.deepEqual(s0.aircraft[1], aircraftAtFrame(f, 0, 2, LAYOUT));
  const s10 = stateAt(f, f[10 * STRIDE], LAYOUT);
  assert.equal(s10.index, 10);
  assert.equal(s10.aircraft[1].x, f[10 * STRIDE + 5]);
  // Beyond the ends: clamped to the first/last frame.
  const last = frameCount(f, STRIDE) - 1;
  assert.deepEqual(stateAt(f, 50, LAYOUT).aircraft[0], aircraftAtFrame(f, last, 1, LAYOUT));
  assert.equal(stateAt(f, 50, LAYOUT).t, f[last * STRIDE]);
  assert.deepEqual(stateAt(f, -3, LAYOUT).aircraft[0], aircraftAtFrame(f, 0, 1, LAYOUT));
  // A quarter of the way between frames 7 and 8.
  const t = f[7 * STRIDE] + 0.25 * (f[8 * STRIDE] - f[7 * STRIDE]);
  const s = stateAt(f, t, LAYOUT);
  assert.equal(s.index, 7);
  close(s.t, t);
  for (const [k, off] of [[0, 1], [1, 5]]) {
    const a = f[7 * STRIDE + off];
    const b = f[8 * STRIDE + off];
    close(s.aircraft[k].x, a + 0.25 * (b - a), 1e-12, 'x');
    const ya = f[7 * STRIDE + off + 1];
    const yb = f[8 * STRIDE + off + 1];
    close(s.aircraft[k].y, ya + 0.25 * (yb - ya), 1e-12, 'y');
    const ba = f[7 * STRIDE + off + 3];
    const bb = f[8 * STRIDE + off + 3];
    close(s.aircraft[k].bank, ba + 0.25 * (bb - ba), 1e-12, 'bank');
  }
});

test('stateAt interpolates the heading on the circle', () => {
  // Heading goes from 179 deg to -179 deg in one substep: the midpoint is 180 deg.
  const f = new Float64Array([
    0, 0, 0, 179 * DEG, 0, 1, 1, -179 * DEG, 0,
    0.05, 0, 0, -179 * DEG, 0, 1, 1, 179 * DEG, 0,
  ]);
  const s = stateAt(f, 0.025, LAYOUT);
  close(Math.abs(s.aircraft[0].heading), Math.PI, 1e-12);
  close(Math.abs(s.aircraft[1].heading), Math.PI, 1e-12);
  close(Math.cos(stateAt(f, 0.0125, LAYOUT).aircraft[0].heading), Math.cos(179.5 * DEG), 1e-12);
});

test('the cone holds the positions within the range limits and the bearing limit', () => {
  const r = rng(5);
  let inside = 0;
  for (let i = 0; i < 3000; i++) {
    const own = { x: r() * 4 - 2, y: r() * 4 - 2, heading: r() * 7 - 3.5 };
    const other = { x: r() * 8 - 4, y: r() * 8 - 4, heading: 0 };
    const cone = coneGeometry(own, PAPER_RULES);
    const range = Math.hypot(other.x - own.x, other.y - own.y);
    const off = Math.abs(wrapAngle(Math.atan2(other.y - own.y, other.x - own.x) - own.heading));
    const want = range > 0.1 && range < 3 && off < 30 * DEG;
    assert.equal(pointInCone(cone, other.x, other.y), want);
    if (want) inside++;
  }
  assert.ok(inside > 50, `enough samples inside (${inside})`);
  const c = coneGeometry({ x: 1, y: 2, heading: 0.5 }, PAPER_RULES);
  close(c.start, 0.5 - Math.PI / 6);
  close(c.end, 0.5 + Math.PI / 6);
  assert.equal(c.rMin, 0.1);
  assert.equal(c.rMax, 3);
});

test('coneBounds contains the sector and is tight', () => {
  const r = rng(6);
  for (let i = 0; i < 200; i++) {
    const rules = { dMin: r() * 0.5, dMax: 1 + r() * 3, bearingMax: r() * Math.PI, angleOffMax: 1 };
    const cone = coneGeometry({ x: r() * 10 - 5, y: r() * 10 - 5, heading: r() * 20 - 10 }, rules);
    const b = coneBounds(cone);
    const sampled = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    for (let k = 0; k <= 400; k++) {
      const a = cone.start + ((cone.end - cone.start) * k) / 400;
      for (const rad of [cone.rMin, cone.rMax]) {
        const x = cone.x + rad * Math.cos(a);
        const y = cone.y + rad * Math.sin(a);
        assert.ok(x >= b.minX - 1e-9 && x <= b.maxX + 1e-9 && y >= b.minY - 1e-9 && y <= b.maxY + 1e-9);
        extendBounds(sampled, x, y);
      }
    }
    // Tight: the box is within sampling error of the true extent.
    const tol = cone.rMax * (1 - Math.cos(((cone.end - cone.start) / 400) * 1.01)) + 1e-9;
    close(b.minX, sampled.minX, tol, 'minX');
    close(b.maxX, sampled.maxX, tol, 'maxX');
    close(b.minY, sampled.minY, tol, 'minY');
    close(b.maxY, sampled.maxY, tol, 'maxY');
  }
});

test('trackBounds covers both aircraft and merges', () => {
  const f = makeTrack(4);
  const b = trackBounds(f, LAYOUT);
  for (let i = 0; i < frameCount(f, STRIDE); i++) {
    for (const p of [1, 2]) {
      const a = aircraftAtFrame(f, i, p, LAYOUT);
      assert.ok(a.x >= b.minX && a.x <= b.maxX && a.y >= b.minY && a.y <= b.maxY);
    }
  }
  assert.equal(b.minX, Math.min(...Array.from({ length: frameCount(f, STRIDE) }, (_, i) => Math.min(f[i * 9 + 1], f[i * 9 + 5]))));
  assert.equal(trackBounds(new Float64Array(0), LAYOUT), null);
  const m = trackBounds(new Float64Array([0, 100, 100, 0, 0, 100, 100, 0, 0]), LAYOUT, { ...b });
  assert.equal(m.maxX, 100);
  assert.equal(m.minX, b.minX);
});

test('world <-> screen: x right, y down, inverse of each other', () => {
  const v = { scale: 40, ox: 100, oy: 50 };
  assert.deepEqual(worldToScreen(v, 0, 0), [100, 50]);
  const [sx1, sy1] = worldToScreen(v, 1, 0); // 1 m north
  assert.ok(sx1 > 100 && sy1 === 50, 'north is to the right');
  const [sx2, sy2] = worldToScreen(v, 0, 1); // 1 m east
  assert.ok(sy2 > 50 && sx2 === 100, 'east is down');
  // A heading is the canvas angle: direction (cos h, sin h) maps to the same screen angle.
  const h = 2.1;
  const [hx, hy] = worldToScreen(v, Math.cos(h), Math.sin(h));
  close(Math.atan2(hy - 50, hx - 100), h, 1e-12);
  const r = rng(7);
  for (let i = 0; i < 200; i++) {
    const view = { scale: 0.5 + r() * 500, ox: r() * 1000 - 500, oy: r() * 1000 - 500 };
    const x = r() * 100 - 50;
    const y = r() * 100 - 50;
    const [a, b] = screenToWorld(view, ...worldToScreen(view, x, y));
    close(a, x, 1e-9);
    close(b, y, 1e-9);
  }
});

test('zoomAt keeps the anchor fixed and clamps the scale', () => {
  const v = { scale: 40, ox: 10, oy: -20 };
  const anchor = [123, 77];
  const w = screenToWorld(v, ...anchor);
  const z = zoomAt(v, ...anchor, 2);
  close(z.scale, 80);
  const s = worldToScreen(z, ...w);
  close(s[0], anchor[0], 1e-9);
  close(s[1], anchor[1], 1e-9);
  assert.equal(zoomAt(v, 0, 0, 1e9).scale, MAX_SCALE);
  assert.equal(zoomAt(v, 0, 0, 1e-9).scale, MIN_SCALE);
  // Zoom in then out returns the original view.
  const back = zoomAt(zoomAt(v, 5, 6, 1.25), 5, 6, 1 / 1.25);
  close(back.scale, v.scale, 1e-9);
  close(back.ox, v.ox, 1e-9);
  close(back.oy, v.oy, 1e-9);
});

test('fitView shows the box inside the margins, centred, as large as possible', () => {
  const b = { minX: -3, minY: 1, maxX: 5, maxY: 3 }; // 8 m wide (x), 2 m tall (y)
  const W = 800;
  const H = 600;
  const m = { top: 40, right: 20, bottom: 30, left: 20 };
  const v = fitView(b, W, H, m);
  const [x0, y0] = worldToScreen(v, b.minX, b.minY);
  const [x1, y1] = worldToScreen(v, b.maxX, b.maxY);
  assert.ok(x0 >= m.left - 1e-9 && x1 <= W - m.right + 1e-9);
  assert.ok(y0 >= m.top - 1e-9 && y1 <= H - m.bottom + 1e-9);
  // Width is the binding side here: it fills the free width exactly.
  close(x1 - x0, W - m.left - m.right, 1e-9);
  close((y0 + y1) / 2, m.top + (H - m.top - m.bottom) / 2, 1e-9);
  // A tall box binds on the height.
  const t = fitView({ minX: 0, minY: 0, maxX: 1, maxY: 10 }, W, H, 10);
  close(10 * t.scale, H - 20, 1e-9);
  // Degenerate box (a point) gives a finite, clamped scale centred on the point.
  const p = fitView({ minX: 2, minY: 2, maxX: 2, maxY: 2 }, W, H, 10);
  assert.ok(Number.isFinite(p.scale) && p.scale <= MAX_SCALE);
  const [px, py] = worldToScreen(p, 2, 2);
  close(px, W / 2, 1e-6);
  close(py, H / 2, 1e-6);
  // Margins bigger than the canvas still give a usable view.
  const tiny = fitView(b, 30, 30, 40);
  assert.ok(tiny.scale > 0 && Number.isFinite(tiny.ox));
});

test('niceStep and timeStampStep follow 1-2-5', () => {
  const cases = [[0.7, 1], [1, 1], [1.01, 2], [2, 2], [3, 5], [7, 10], [12, 20], [0.013, 0.02], [0.2, 0.2], [0.21, 0.5], [480, 500]];
  for (const [x, want] of cases) assert.equal(niceStep(x), want, `niceStep(${x})`);
  const r = rng(8);
  for (let i = 0; i < 500; i++) {
    const x = 10 ** (r() * 8 - 4);
    const s = niceStep(x);
    assert.ok(s >= x * (1 - 1e-12) && s < x * 2.5 + 1e-12, `niceStep(${x}) = ${s}`);
  }
  // 2.5 m/s at 40 px/m = 100 px/s: labels every second are far enough apart.
  assert.equal(timeStampStep(100), 1);
  assert.equal(timeStampStep(30), 2);
  assert.equal(timeStampStep(10), 5);
  assert.equal(timeStampStep(5), 10);
  assert.equal(timeStampStep(0), 1);
  for (const pps of [0.3, 1, 7, 20, 44, 300]) assert.ok(timeStampStep(pps) * pps >= 44 || timeStampStep(pps) === 1);
});

test('the glyph is visibly different at bank 0 and 23 deg', () => {
  assert.deepEqual(wingSpans(0), [1, 1]);
  const [r, l] = wingSpans(23 * DEG);
  assert.ok(r < 0.6 && l > 1.2, `right wing down: [${r}, ${l}]`);
  const [r2, l2] = wingSpans(-23 * DEG);
  close(r2, l, 1e-12);
  close(l2, r, 1e-12);
  assert.equal(bankTag(0), '');
  assert.equal(bankTag(0.2 * DEG), '');
  assert.equal(bankTag(23 * DEG), 'R23°');
  assert.equal(bankTag(-11.6 * DEG), 'L12°');
});

// ---------------------------------------------------------------------------------
// A minimal fake DOM, enough to construct an Arena and count what it owns.

function fakeDom() {
  const listeners = new Set();
  const target = (name) => ({
    name,
    addEventListener(type, fn, opts) {
      const rec = { name, type, fn };
      listeners.add(rec);
      opts?.signal?.addEventListener('abort', () => listeners.delete(rec));
    },
    removeEventListener(type, fn) {
      for (const r of listeners) if (r.type === type && r.fn === fn) listeners.delete(r);
    },
  });
  const calls = { fillRect: 0, arc: 0, lineTo: 0, stroke: 0, fillText: 0 };
  /** Every text drawn, in order; and where, with the alignment it was drawn with. */
  const texts = [];
  const placedTexts = [];
  const ctx = new Proxy({}, {
    get(obj, key) {
      if (key in obj) return obj[key];
      if (key === 'measureText') return (s) => ({ width: String(s).length * 7 });
      return (...args) => {
        if (key in calls) calls[key]++;
        if (key === 'fillText') {
          texts.push(String(args[0]));
          placedTexts.push({ text: String(args[0]), x: args[1], y: args[2], align: obj.textAlign ?? 'start' });
        }
      };
    },
    set(obj, key, v) { obj[key] = v; return true; },
  });
  const attrs = new Map();
  const canvas = Object.assign(target('canvas'), {
    clientWidth: 640, clientHeight: 480, clientLeft: 0, clientTop: 0, width: 300, height: 150,
    style: { touchAction: '', cursor: '' },
    getContext: () => ctx,
    hasAttribute: (k) => attrs.has(k),
    removeAttribute: (k) => attrs.delete(k),
    getBoundingClientRect: () => ({ left: 0, top: 0, width: 640, height: 480 }),
    setPointerCapture() {}, releasePointerCapture() {}, hasPointerCapture: () => false,
    focus() {},
    toBlob(cb) { cb({ type: 'image/png', size: 1 }); },
  });
  // (Object.assign would copy an accessor's value, not the accessor.)
  Object.defineProperty(canvas, 'tabIndex', {
    set(v) { attrs.set('tabindex', String(v)); },
    get() { return Number(attrs.get('tabindex') ?? -1); },
  });
  const frames = new Map();
  let nextId = 1;
  let observers = 0;
  const g = {
    devicePixelRatio: 2,
    requestAnimationFrame(fn) { const id = nextId++; frames.set(id, fn); return id; },
    cancelAnimationFrame(id) { frames.delete(id); },
    matchMedia: (q) => target(`mq:${q}`),
    getComputedStyle: () => ({ getPropertyValue: (k) => (k === '--blue' ? ' #0000ff ' : '') }),
    ResizeObserver: class {
      constructor(cb) { this.cb = cb; }
      observe() { observers++; }
      disconnect() { observers--; }
    },
  };
  const saved = {};
  for (const k of Object.keys(g)) { saved[k] = globalThis[k]; globalThis[k] = g[k]; }
  return {
    canvas, ctx, calls, texts, placedTexts, listeners, frames, attrs,
    observers: () => observers,
    runFrames() { const fs = [...frames.values()]; frames.clear(); for (const f of fs) f(performance.now()); return fs.length; },
    restore() { for (const k of Object.keys(g)) globalThis[k] = saved[k]; },
  };
}

test('a ghost track is marked at each maneuver end with the core\'s labels, up to its end', () => {
  const dom = fakeDom();
  try {
    const arena = new Arena(dom.canvas, { layout: LAYOUT });
    arena.setFrames(makeTrack(1));
    // A ghost of 3 s from t = 1 s; the third mark lies past its end (a win came first).
    const ghost = makeTrack(3).map((v, i) => (i % STRIDE === 0 ? v + 1 : v));
    const marks = [{ time: 2, label: '+1 s' }, { time: 4, label: '+3 s' }, { time: 7, label: '+6 s' }];
    arena.setGhosts([ghost], [marks]);
    dom.runFrames();
    const drawn = dom.texts.filter((t) => t.startsWith('+'));
    assert.ok(drawn.includes('+1 s') && drawn.includes('+3 s'), `marks drawn: ${drawn}`);
    assert.ok(!drawn.includes('+6 s'), 'no mark past the ghost\'s end');
    dom.texts.length = 0;
    arena.setGhosts([ghost]);
    dom.runFrames();
    assert.deepEqual(dom.texts.filter((t) => t.startsWith('+')), [], 'no marks given, none drawn');
    arena.destroy();
  } finally {
    dom.restore();
  }
});

test('Arena draws on demand, coalesces calls and owns nothing after destroy', () => {
  const dom = fakeDom();
  try {
    let changes = 0;
    const arena = new Arena(dom.canvas, { layout: LAYOUT, onStartChange: () => changes++ });
    assert.ok(dom.listeners.size >= 8, `listeners registered (${dom.listeners.size})`);
    assert.equal(dom.observers(), 1);
    assert.equal(dom.attrs.get('tabindex'), '0', 'focusable for the keyboard');
    assert.equal(dom.canvas.style.touchAction, 'none');
    const f = makeTrack(5);
    arena.setRules(PAPER_RULES);
    arena.setFrames(f);
    arena.setGhosts([makeTrack(1)]);
    for (let t = 0; t < 3; t += 0.1) arena.setTime(t);
    arena.setHighlight('Blue wins at 7.35 s');
    assert.equal(dom.frames.size, 1, 'many calls, one pending frame');
    close(arena.duration, f[(frameCount(f, STRIDE) - 1) * STRIDE]);
    assert.equal(dom.runFrames(), 1);
    assert.equal(dom.canvas.width, 1280, 'backing store = CSS size x DPR');
    assert.equal(dom.canvas.height, 960);
    assert.ok(dom.calls.fillRect > 0 && dom.calls.lineTo > 100 && dom.calls.fillText > 0, 'something was drawn');
    assert.equal(dom.frames.size, 0, 'no animation loop when nothing changes');
    dom.runFrames();
    assert.equal(dom.frames.size, 0);
    arena.setTime(2.9999999); // a change schedules exactly one frame again
    assert.equal(dom.frames.size, 1);
    assert.throws(() => arena.setFrames(new Float64Array(7 * 3)), RangeError, 'stride 7 is refused');
    assert.equal(changes, 0, 'no start change without a drag');
    arena.destroy();
    assert.equal(dom.listeners.size, 0, 'every listener removed');
    assert.equal(dom.observers(), 0, 'ResizeObserver disconnected');
    assert.equal(dom.frames.size, 0, 'pending frame cancelled');
    assert.equal(dom.attrs.has('tabindex'), false, 'tabindex it added is removed');
    assert.equal(dom.canvas.style.touchAction, '');
    arena.setTime(1);
    arena.fit();
    assert.equal(dom.frames.size, 0, 'inert after destroy');
  } finally {
    dom.restore();
  }
});

test('Arena editing: dragging the body moves the start and reports it', async () => {
  const dom = fakeDom();
  try {
    const seen = [];
    const arena = new Arena(dom.canvas, { layout: LAYOUT, onStartChange: (p, s) => seen.push([p, s]) });
    const f = new Float64Array([0, 0, 0, 0, 0.1, 2, 2, 1, 0]);
    arena.setFrames(f);
    arena.setEditable(true);
    dom.runFrames();
    // Where aircraft 1 is on screen, from the same fit the arena uses: find it by
    // probing the cursor hover feedback over a grid of points.
    const fire = (type, x, y, extra = {}) => {
      for (const l of [...dom.listeners]) {
        if (l.name === 'canvas' && l.type === type) {
          l.fn({ pointerId: 7, pointerType: 'mouse', button: 0, clientX: x, clientY: y, preventDefault() {}, ...extra });
        }
      }
    };
    let spot = null;
    for (let y = 0; y < 480 && !spot; y += 2) {
      for (let x = 0; x < 640 && !spot; x += 2) {
        fire('pointermove', x, y);
        if (dom.canvas.style.cursor === 'move') spot = [x, y];
      }
    }
    assert.ok(spot, 'the body of an aircraft is found by hover');
    fire('pointerdown', ...spot);
    fire('pointermove', spot[0] + 40, spot[1] + 20);
    assert.equal(seen.length, 0, 'throttled to the next animation frame');
    dom.runFrames();
    assert.equal(seen.length, 1, 'reported while dragging');
    fire('pointermove', spot[0] + 80, spot[1] + 20);
    fire('pointerup', spot[0] + 80, spot[1] + 20);
    assert.equal(seen.length, 2, 'reported on pointerup');
    const [player, start] = seen[1];
    assert.ok(player === 1 || player === 2);
    const orig = aircraftAtFrame(f, 0, player, LAYOUT);
    // Moved right and down on screen = north and east in the world; heading/bank kept.
    assert.ok(start.x > orig.x + 0.1, `moved north: ${start.x}`);
    assert.ok(start.y > orig.y + 0.01, `moved east: ${start.y}`);
    assert.equal(start.heading, orig.heading);
    assert.equal(start.bank, orig.bank);
    // Twice as far on screen, twice as far in the world (same view during the drag).
    const first = seen[0][1];
    close(start.x - orig.x, 2 * (first.x - orig.x), 1e-9);
    arena.destroy();
  } finally {
    dom.restore();
  }
});

test('the arena draws tracks of the stride it is given (the core\'s snapshotStride), and refuses to guess one', () => {
  assert.throws(() => new Arena(/** @type {any} */ ({}), /** @type {any} */ ({})), /snapshotStride/);
  assert.throws(() => new Arena(/** @type {any} */ ({}), /** @type {any} */ ({ layout: { stride: 4, aircraft: [1, 5] } })), /snapshotStride/);
  assert.throws(() => new Arena(/** @type {any} */ ({}), /** @type {any} */ ({ layout: { stride: 9 } })), /frameAircraft/);
  assert.throws(() => frameLayout(/** @type {any} */ ({ snapshotStride: 9, frameAircraft: [1, 6] })), /frameAircraft/);
  // A wider frame (a field the core might add at its end) moves nothing the arena reads.
  const wide = new Float64Array([0, 1, 2, 0.5, 0.1, 3, 4, 0.7, 0.2, 99, 1, 5, 6, 0.6, 0.1, 7, 8, 0.8, 0.2, 99]);
  const wider = frameLayout({ snapshotStride: 10, frameAircraft: LAYOUT.aircraft });
  assert.equal(frameCount(wide, 10), 2);
  assert.deepEqual(aircraftAtFrame(wide, 1, 2, wider), { x: 7, y: 8, heading: 0.8, bank: 0.2 });
  assert.equal(stateAt(wide, 0.5, wider).aircraft[0].x, 3);
  assert.deepEqual(trackBounds(wide, wider), { minX: 1, minY: 2, maxX: 7, maxY: 8 });
  // Where each aircraft is in a frame is the core's to say, not the arena's.
  const swapped = frameLayout({ snapshotStride: 10, frameAircraft: [5, 1] });
  assert.deepEqual(aircraftAtFrame(wide, 1, 1, swapped), { x: 7, y: 8, heading: 0.8, bank: 0.2 });
  assert.equal(stateAt(wide, 0.5, swapped).aircraft[1].x, 3);
  const moved = frameLayout({ snapshotStride: 10, frameAircraft: [2, 6] });
  assert.deepEqual(aircraftAtFrame(wide, 0, 2, moved), { x: 4, y: 0.7, heading: 0.2, bank: 99 });
  assert.deepEqual(trackBounds(wide, moved), { minX: 2, minY: 0.5, maxX: 8, maxY: 0.8 });
});

/** Do two boxes [x0, y0, x1, y1] share any area? */
const overlaps = (a, b) => a[0] < b[2] && a[2] > b[0] && a[1] < b[3] && a[3] > b[1];

test('placeLabels: each label takes its first free place, clear of obstacles and of the labels before it', () => {
  const wall = [[0, 0, 10, 10]];
  const [a, b, c] = placeLabels(wall, [
    { w: 4, h: 4, at: [[5, 5], [20, 5]] }, // its first place is on the wall
    { w: 4, h: 4, at: [[20, 5], [20, 15]] }, // its first place is taken by the label before
    { w: 4, h: 4, at: [[5, 5], [9, 9]] }, // no free place: the one that covers the least
  ]);
  assert.deepEqual(a, [18, 3, 22, 7]);
  assert.deepEqual(b, [18, 13, 22, 17]);
  assert.deepEqual(c, [7, 7, 11, 11], 'half off the wall');
});

test('labels beside close aircraft cover neither glyph nor each other; apart, they keep their usual places', () => {
  const labels = (pts, headings) => placeAircraftLabels(pts, headings, [26, 26], 40, 1, 24);
  for (const [pts, headings] of [
    [[[300, 200], [304, 202]], [0, 0]],
    [[[300, 200], [318, 200]], [0, Math.PI]],
    [[[300, 200], [300, 224]], [Math.PI / 2, -Math.PI / 2]],
    [[[300, 200], [310, 190]], [0.7, 2.5]],
  ]) {
    const l = labels(pts, headings);
    const boxes = [...l.tags, l.range, l.you];
    for (const [i, a] of boxes.entries()) {
      for (const b of boxes.slice(i + 1)) assert.ok(!overlaps(a, b), `${JSON.stringify(pts)}: ${a} and ${b}`);
      for (const [x, y] of pts) assert.ok(!overlaps(a, [x - 12, y - 12, x + 12, y + 12]), `${JSON.stringify(pts)}: ${a} on the glyph at ${x}, ${y}`);
    }
  }
  // Far apart: the bank tag behind the tail, the range label 12 px off the line's middle, YOU above.
  const far = labels([[100, 200], [500, 200]], [0, 0]);
  const mid = (b) => [(b[0] + b[2]) / 2, (b[1] + b[3]) / 2];
  assert.ok(mid(far.tags[0])[0] < 100 - 26 + 1e-9 && mid(far.tags[0])[1] === 200, `tag behind: ${mid(far.tags[0])}`);
  assert.deepEqual(mid(far.range), [300, 212]);
  assert.deepEqual(mid(/** @type {number[]} */ (far.you)), [100, 176]);
});

test('the arena draws the labels of close aircraft apart', () => {
  const dom = fakeDom();
  try {
    const arena = new Arena(dom.canvas, { layout: LAYOUT });
    // Both banked and heading north, 0.4 m apart at the start; the track spreads far
    // later, so that at 0 s the two are a few pixels apart.
    const bank = 23 * DEG;
    arena.setFrames(new Float64Array([0, 0, 0, 0, bank, 0.3, 0.2, 0, bank, 100, 200, 0, 0, bank, -200, 100, 0, bank]));
    arena.setYou(1);
    arena.setTime(0);
    dom.runFrames();
    const centred = dom.placedTexts.filter((t) => t.align === 'center' && /^(R23°|\d+\.\d\d m|YOU)$/.test(t.text));
    assert.deepEqual(centred.map((t) => t.text).sort(), ['0.36 m', 'R23°', 'R23°', 'YOU'], JSON.stringify(centred));
    const box = (t) => [t.x - (t.text.length * 7) / 2, t.y - 6, t.x + (t.text.length * 7) / 2, t.y + 6];
    for (const [i, a] of centred.entries()) {
      for (const b of centred.slice(i + 1)) assert.ok(!overlaps(box(a), box(b)), `${a.text} at ${a.x}, ${a.y} and ${b.text} at ${b.x}, ${b.y}`);
    }
    arena.destroy();
  } finally {
    dom.restore();
  }
});
