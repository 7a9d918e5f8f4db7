// Tests of www/matrix/matrix-view.js: the pure helpers, the draw functions on a stub 2D
// context, the panel on a minimal fake DOM (no browser, no npm dependencies) and, when
// the wasm web build is present in www/pkg, the presets and RM's convergence through
// the real engine. Run with `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import {
  LOG_FLOOR,
  MATRIX_ITERATIONS,
  policyChoices,
  presetTable,
  actionColor,
  clampLog,
  convergenceSchedule,
  describeConvergence,
  describeStrategy,
  drawConvergence,
  drawStrategy,
  exploitabilityDomain,
  formatExploitability,
  formatIterations,
  formatLogTick,
  formatPayoff,
  formatResult,
  formatStrategy,
  iterationDomain,
  legendLayout,
  logFraction,
  logTicks,
  normalizePoints,
  policyLabel,
  renderMatrixView,
} from '../../www/matrix/matrix-view.js';
import { readTheme } from '../../www/canvas/canvas.js';
import { nodeWasm, NEEDS_WASM } from './fakes.mjs';

const near = (a, b, eps = 1e-9) => Math.abs(a - b) <= eps;

// The core's policy words, as its describe() gives them (description.json is that JSON).
const POLICIES = JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8')).policies;

// A few games in the shape of the core's matrixPresets() (the real list is checked
// against the views in the wasm test at the end).
const PRESETS = [
  { key: 'rps', label: 'Rock-paper-scissors', rows: ['rock', 'paper', 'scissors'], cols: ['rock', 'paper', 'scissors'], matrix: [[0, -1, 1], [1, 0, -1], [-1, 1, 0]], note: 'uniform' },
  { key: 'biased-rps', label: 'Biased', rows: ['rock', 'paper', 'scissors'], cols: ['rock', 'paper', 'scissors'], matrix: [[0, -0.25, 0.5], [0.25, 0, -0.05], [-0.5, 0.05, 0]], note: 'biased' },
  { key: 'matching-pennies', label: 'Matching pennies', rows: ['heads', 'tails'], cols: ['heads', 'tails'], matrix: [[1, -1], [-1, 1]], note: 'pennies' },
  { key: 'saddle', label: 'Saddle', rows: ['A', 'B', 'C'], cols: ['X', 'Y', 'Z'], matrix: [[4, 2, 3], [1, 0, -1], [5, 1, 2]], note: 'pure' },
];
const KNOWN = presetTable(PRESETS);

// The core's check of a game (the Node build of the wasm; asked only when a test shows
// a game of its own, so the panel tests that show presets run without it).
const wasm = nodeWasm();
const checkMatrix = (m) => /** @type {NonNullable<typeof wasm>} */ (wasm).checkMatrix(m);

// ----------------------------------------------------------------------------------
// Schedule and scales

test('convergenceSchedule: 1-2-5 log spacing up to and including the maximum', () => {
  assert.deepEqual(convergenceSchedule(100000), [
    10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000,
  ]);
  assert.deepEqual(convergenceSchedule(1000), [10, 20, 50, 100, 200, 500, 1000]);
  // A maximum off the 1-2-5 grid is appended after the last grid value below it.
  assert.deepEqual(convergenceSchedule(3000), [10, 20, 50, 100, 200, 500, 1000, 2000, 3000]);
  assert.deepEqual(convergenceSchedule(10), [10]);
  assert.deepEqual(convergenceSchedule(7), [7]);
  assert.deepEqual(convergenceSchedule(1), [1]);
  assert.deepEqual(convergenceSchedule(250.9), [10, 20, 50, 100, 200, 250]);
  assert.deepEqual(convergenceSchedule(100, { start: 1 }), [1, 2, 5, 10, 20, 50, 100]);
  for (const max of [1, 9, 10, 11, 999, 1000, 1001, 123456, 1e6]) {
    const s = convergenceSchedule(max);
    assert.equal(s[s.length - 1], Math.floor(max), `ends at max for ${max}`);
    for (let i = 0; i < s.length; i++) {
      assert.ok(Number.isInteger(s[i]), `integer ${s[i]}`);
      if (i > 0) assert.ok(s[i] > s[i - 1], `strictly increasing at ${i} for ${max}`);
    }
  }
  for (const bad of [0, -5, NaN, Infinity, '1000', null, undefined]) {
    assert.throws(() => convergenceSchedule(bad), RangeError, String(bad));
  }
});

test('clampLog: floor for zero and float noise, NaN for non-numbers', () => {
  assert.equal(clampLog(0), LOG_FLOOR);
  assert.equal(clampLog(-1e-17), LOG_FLOOR);
  assert.equal(clampLog(1e-9), LOG_FLOOR);
  assert.equal(clampLog(0.25), 0.25);
  assert.equal(clampLog(0, 1e-3), 1e-3);
  assert.ok(Number.isNaN(clampLog(NaN)));
  assert.ok(Number.isNaN(clampLog(Infinity)));
  assert.ok(Number.isNaN(clampLog(null)));
  assert.ok(Number.isNaN(clampLog('0.1')));
});

test('logTicks: decade domain and ticks, single values, degenerate input', () => {
  assert.deepEqual(logTicks(10, 100000), { lo: 10, hi: 100000, ticks: [10, 100, 1000, 10000, 100000] });
  // Widened to whole decades.
  assert.deepEqual(logTicks(0.0147, 0.92), { lo: 0.01, hi: 1, ticks: [0.01, 0.1, 1] });
  // Exact decades stay exact (no 0.0010000000000000002).
  const t = logTicks(0.001, 1);
  assert.deepEqual(t.ticks, [0.001, 0.01, 0.1, 1]);
  // A single value: a two-decade domain around it.
  assert.deepEqual(logTicks(1000, 1000), { lo: 100, hi: 10000, ticks: [100, 1000, 10000] });
  const one = logTicks(0.05, 0.05);
  assert.ok(one.lo < 0.05 && one.hi > 0.05);
  // Reversed arguments are accepted.
  assert.deepEqual(logTicks(100, 10), logTicks(10, 100));
  // Many decades thin out to at most maxTicks labels.
  const wide = logTicks(1e-6, 1e6, 5);
  assert.ok(wide.ticks.length <= 5, `${wide.ticks.length} ticks`);
  assert.equal(wide.ticks[0], 1e-6);
  assert.ok(wide.hi >= 1e6);
  for (const bad of [[0, 1], [-1, 10], [NaN, 1], [1, Infinity]]) assert.equal(logTicks(...bad), null);
});

test('logFraction: 0 at lo, 1 at hi, halfway in log terms', () => {
  assert.equal(logFraction(10, 10, 1000), 0);
  assert.equal(logFraction(1000, 10, 1000), 1);
  assert.ok(near(logFraction(100, 10, 1000), 0.5));
  assert.ok(Number.isNaN(logFraction(0, 10, 1000)));
  assert.ok(Number.isNaN(logFraction(10, 10, 10)));
});

test('domains: schedule widens the x range, clamped exploitability sets the y range', () => {
  const pts = normalizePoints([{ iterations: 10, exploitability: 0.5 }, { iterations: 100, exploitability: 0 }]);
  assert.deepEqual(iterationDomain(pts, [10, 100, 1000, 10000]).ticks, [10, 100, 1000, 10000]);
  assert.deepEqual(iterationDomain(pts).ticks, [10, 100]);
  assert.equal(iterationDomain([], []), null);
  const yd = exploitabilityDomain(pts);
  assert.equal(yd.lo, LOG_FLOOR, 'zero is drawn at the floor');
  assert.equal(yd.hi, 1);
  assert.equal(exploitabilityDomain(normalizePoints([{ iterations: 5, exploitability: NaN }])), null);
});

// ----------------------------------------------------------------------------------
// Formatting

test('formatting helpers', () => {
  assert.equal(formatIterations(10), '10');
  assert.equal(formatIterations(500), '500');
  assert.equal(formatIterations(1000), '1k');
  assert.equal(formatIterations(20000), '20k');
  assert.equal(formatIterations(100000), '100k');
  assert.equal(formatIterations(2500000), '2.5M');
  assert.equal(formatIterations(NaN), '\u2013');

  assert.equal(formatLogTick(1), '1');
  assert.equal(formatLogTick(0.01), '0.01');
  assert.equal(formatLogTick(0.001), '0.001');
  assert.equal(formatLogTick(1e-4), '1e-4');
  assert.equal(formatLogTick(1e-6), '1e-6');
  assert.equal(formatLogTick(1e4), '1e4');
  assert.equal(formatLogTick(0.03), '0.03');
  assert.equal(formatLogTick(0), '\u2013');

  assert.equal(formatExploitability(0.014712), '0.0147');
  assert.equal(formatExploitability(0.92), '0.92');
  assert.equal(formatExploitability(1.5), '1.5');
  assert.equal(formatExploitability(0.0000123456), '1.23e-5');
  assert.equal(formatExploitability(0), '0');
  assert.equal(formatExploitability(-1e-17), '0');
  assert.equal(formatExploitability(NaN), '\u2013');
  assert.equal(formatExploitability(undefined), '\u2013');

  assert.equal(formatStrategy([0.5, 0.25, 0.25], ['a', 'b', 'c']), 'a 50.0% \u00b7 b 25.0% \u00b7 c 25.0%');
  assert.equal(formatStrategy([1, 0]), '1 100.0% \u00b7 2 0.0%');
  assert.equal(formatStrategy(null), '\u2013');

  assert.equal(formatPayoff(-1), '\u22121');
  assert.equal(formatPayoff(0.5), '0.5');
  assert.equal(formatPayoff(1 / 3), '0.333');
  assert.equal(formatPayoff(-0), '0');
  assert.equal(formatPayoff(NaN), '\u2013');

  assert.equal(policyLabel('rm', POLICIES), 'RM+');
  assert.equal(policyLabel('ucb1-tuned', POLICIES), 'UCB1-Tuned');
  assert.equal(policyLabel('other', POLICIES), 'other');
  assert.equal(policyLabel('rm'), 'rm', 'no words of its own');
});

test('formatResult and the text alternatives use the last (largest budget) point', () => {
  const points = [
    { iterations: 1000, exploitability: 0.2, row: [0.5, 0.5], col: [0.9, 0.1], value: 0.2, nashRow: [0.4, 0.6], nashCol: [0.4, 0.6] },
    { iterations: 10, exploitability: 0.9, row: [1, 0], col: [1, 0], value: 0.2, nashRow: [0.4, 0.6], nashCol: [0.4, 0.6] },
  ];
  const s = formatResult(points, { rows: ['H', 'T'], cols: ['h', 't'], policy: 'exp3', policies: POLICIES });
  assert.match(s, /^EXP3-VR, 1k iterations: /);
  assert.match(s, /row player H 50\.0% · T 50\.0% \(Nash H 40\.0% · T 60\.0%\)/);
  assert.match(s, /column player h 90\.0% · t 10\.0% \(Nash h 40\.0% · t 60\.0%\)/);
  assert.match(s, /exploitability 0\.2;/);
  assert.match(s, /game value 0\.2$/);
  assert.match(formatResult(points, { running: true }), /^Running… 1k iterations/);
  assert.equal(formatResult([], { running: true }), 'Running…');
  assert.match(formatResult([]), /Press Run/);
  assert.match(describeConvergence(points), /0\.9 after 10, 0\.2 after 1k iterations/);
  assert.match(describeConvergence(points.slice(0, 1)), /^Exploitability 0\.2 after 1k iterations\.$/);
  assert.match(describeStrategy(points, ['H', 'T']), /H 50\.0% · T 50\.0%; Nash H 40\.0% · T 60\.0%/);
  assert.match(describeConvergence([]), /no data/);
});

test('normalizePoints: drops bad points, sorts, fills missing fields', () => {
  const pts = normalizePoints([
    { iterations: 100, exploitability: 0.1, row: [1, 0] },
    null,
    { iterations: 0, exploitability: 1 },
    { iterations: NaN },
    { iterations: 10 },
    'x',
  ]);
  assert.deepEqual(pts.map((p) => p.iterations), [10, 100]);
  assert.ok(Number.isNaN(pts[0].exploitability));
  assert.equal(pts[0].row, null);
  assert.deepEqual(pts[1].row, [1, 0]);
  assert.ok(Number.isNaN(pts[1].value));
  assert.deepEqual(normalizePoints(undefined), []);
});

test('checkMatrix: the core copies a good matrix and names the problem in a bad one', { skip: NEEDS_WASM }, () => {
  const m = [[1, 2], [3, 4]];
  const c = checkMatrix(m);
  assert.deepEqual(c, m);
  assert.notEqual(c, m);
  assert.notEqual(c[0], m[0]);
  const refused = (matrix, path, rule) => assert.throws(() => checkMatrix(matrix), (e) => {
    assert.ok(wasm?.isDogfightError(e), `a DogfightError: ${e}`);
    assert.equal(e.path, path);
    assert.match(e.rule, rule);
    assert.ok(e.message.includes(e.rule), e.message);
    return true;
  });
  refused([], 'matrix', /needs at least 1 row and 1 column/);
  refused([[]], 'matrix', /needs at least 1 row and 1 column/);
  refused([[1, 2], [3]], 'matrix', /row 1 has 1 entries, row 0 has 2/);
  refused(Array.from({ length: 10 }, () => [0]), 'matrix', /10 rows: 1 to 9 are allowed/);
  refused([Array(10).fill(0)], 'matrix', /10 columns: 1 to 9 are allowed/);
  refused([[1, NaN]], 'matrix[0][1]', /must be a finite number, not null \(a NaN or an Infinity arrives as null\)/);
  refused([[1, 'a']], 'matrix[0][1]', /expected f64/);
  refused('x', 'matrix', /expected a sequence/);
});

test('presetTable: the core\'s list by key, refused when missing; the policies and budgets are as specified', () => {
  assert.deepEqual(Object.keys(KNOWN), ['rps', 'biased-rps', 'matching-pennies', 'saddle']);
  assert.equal(KNOWN.rps, PRESETS[0]);
  assert.throws(() => presetTable(undefined), /matrixPresets/);
  assert.throws(() => presetTable([]), /matrixPresets/);
  // The core's policies, regret matching (the default) first.
  assert.deepEqual(policyChoices(POLICIES).map((p) => p.value), ['rm', 'ucb1', 'thompson', 'ucb1-tuned', 'exp3']);
  assert.throws(() => policyChoices(undefined), /describe\(\)\.policies/);
  assert.deepEqual([...MATRIX_ITERATIONS], [1000, 10000, 100000]);
});

test('legendLayout: on the title line when it fits, wrapped rows when not', () => {
  const wide = legendLayout([50, 50], 150, 50, 700, 24);
  assert.equal(wide.top, 24, 'no extra rows');
  assert.ok(wide.positions.every((p) => p.y === wide.positions[0].y));
  assert.ok(wide.positions[0].x > 150, 'right of the title');
  // The last entry ends at the right edge.
  assert.ok(near(wide.positions[1].x + 20 + 50, 700));

  const narrow = legendLayout([60, 60, 60, 60, 60], 250, 50, 300, 24);
  const rows = new Set(narrow.positions.map((p) => p.y));
  assert.ok(rows.size >= 2, 'wrapped');
  assert.equal(narrow.top, 24 + 15 * rows.size);
  for (const p of narrow.positions) assert.ok(p.x >= 50 && p.y > 11, 'inside, under the title');
  assert.deepEqual(legendLayout([], 0, 0, 100, 24), { positions: [], top: 24 });
});

test('actionColor: the palette of the fallback theme without a DOM', () => {
  const c = readTheme(null);
  for (const k of ['fg', 'bg', 'muted', 'grid', 'accent', 'blue', 'red']) assert.match(c[k], /^#[0-9a-f]{6}$/, k);
  assert.equal(actionColor(c, 0), c.blue);
  assert.equal(actionColor(c, 1), c.red);
  assert.equal(actionColor(c, 2), c.accent);
  assert.equal(actionColor(c, 5), c.blue, 'the palette repeats');
});

// ----------------------------------------------------------------------------------
// Drawing on a stub canvas

function stubCanvas({ clientWidth = 600, clientHeight = 230 } = {}) {
  const calls = [];
  const props = {};
  const target = { measureText: (s) => ({ width: String(s).length * 6 }) };
  const ctx = new Proxy(target, {
    get(t, k) {
      if (k in t) return t[k];
      if (k in props) return props[k];
      return (...args) => { calls.push([k, ...args]); };
    },
    set(t, k, v) {
      props[k] = v;
      calls.push([`set:${String(k)}`, v]);
      return true;
    },
  });
  return { clientWidth, clientHeight, width: 300, height: 150, calls, getContext: () => ctx };
}

const texts = (canvas) => canvas.calls.filter((c) => c[0] === 'fillText').map((c) => c[1]);

test('drawConvergence: markers on a decreasing log-log curve, hi-DPI backing store', () => {
  const prev = globalThis.devicePixelRatio;
  globalThis.devicePixelRatio = 2;
  try {
    const canvas = stubCanvas();
    const pts = [10, 100, 1000, 10000].map((n, i) => ({ iterations: n, exploitability: 0.5 / 10 ** i }));
    const out = drawConvergence(canvas, pts);
    assert.equal(canvas.width, 1200);
    assert.equal(canvas.height, 460);
    assert.equal(out.markers.length, 4);
    // Larger budget: further right; smaller exploitability: lower (larger y).
    for (let i = 1; i < 4; i++) {
      assert.ok(out.markers[i].x > out.markers[i - 1].x);
      assert.ok(out.markers[i].y > out.markers[i - 1].y);
    }
    // Equal decade steps are equal pixel steps on both log axes.
    const dx = out.markers.map((m, i) => (i ? m.x - out.markers[i - 1].x : 0)).slice(1);
    const dy = out.markers.map((m, i) => (i ? m.y - out.markers[i - 1].y : 0)).slice(1);
    assert.ok(dx.every((d) => near(d, dx[0], 1e-6)) && dy.every((d) => near(d, dy[0], 1e-6)));
    const labels = texts(canvas);
    for (const l of ['10', '100', '1k', '10k', '0.001', '0.01', '0.1', '1', 'exploitability']) {
      assert.ok(labels.includes(l), `label ${l} in ${labels.join('|')}`);
    }
    assert.ok(canvas.calls.some((c) => c[0] === 'setLineDash' && c[1].length === 2), 'dotted 1/sqrt(n) guide');
  } finally {
    globalThis.devicePixelRatio = prev;
  }
});

test('drawConvergence: 1 point, zero and NaN exploitability, empty, hidden canvas', () => {
  const one = stubCanvas();
  const r1 = drawConvergence(one, [{ iterations: 100000, exploitability: 0.0147 }]);
  assert.equal(r1.markers.length, 1);
  assert.ok(Number.isFinite(r1.markers[0].x) && Number.isFinite(r1.markers[0].y));
  assert.ok(!texts(one).includes('\u221d 1/\u221an'), 'no rate guide for a single point');

  const z = stubCanvas();
  const r2 = drawConvergence(z, [
    { iterations: 10, exploitability: 0.3 },
    { iterations: 100, exploitability: NaN },
    { iterations: 1000, exploitability: 0 },
  ]);
  assert.equal(r2.markers.length, 2, 'NaN leaves a gap');
  assert.equal(r2.markers[1].clamped, true, 'zero is drawn hollow at the floor');
  assert.equal(r2.domain.y.lo, LOG_FLOOR);
  const bottom = 230 - 32;
  assert.ok(near(r2.markers[1].y, bottom, 1e-6), 'floor at the bottom of the plot');
  for (const c of z.calls) {
    for (const a of c.slice(1)) if (typeof a === 'number') assert.ok(Number.isFinite(a), `finite ${c[0]}`);
  }

  const empty = stubCanvas();
  assert.deepEqual(drawConvergence(empty, []), { markers: [], domain: null });
  assert.ok(texts(empty).some((t) => /Press Run/.test(t)));
  const nan = stubCanvas();
  assert.deepEqual(drawConvergence(nan, [{ iterations: 10, exploitability: NaN }]), { markers: [], domain: null });
  assert.equal(drawConvergence(stubCanvas({ clientWidth: 0, clientHeight: 0 }), []), null);
  assert.equal(drawConvergence(null, []), null);
});

test('drawStrategy: one line per action, dashed Nash lines at nashRow', () => {
  const canvas = stubCanvas({ clientHeight: 170 });
  const nash = [0.25, 0.5, 0.25];
  const pts = [
    { iterations: 10, row: [1, 0, 0], nashRow: nash },
    { iterations: 100, row: [0.4, 0.4, 0.2], nashRow: nash },
    { iterations: 1000, row: [0.26, 0.49, 0.25], nashRow: nash },
  ];
  const out = drawStrategy(canvas, pts, { rows: ['rock', 'paper', 'scissors'] });
  assert.equal(out.lines.length, 3);
  assert.ok(out.lines.every((l) => l.length === 3));
  // Probability 1 is above probability 0; the Nash line of 0.5 is above those of 0.25.
  assert.ok(out.lines[0][0].y < out.lines[1][0].y);
  assert.ok(out.nash[1] < out.nash[0] && near(out.nash[0], out.nash[2]));
  // The last point sits almost on its Nash line.
  assert.ok(Math.abs(out.lines[1][2].y - out.nash[1]) < 3);
  assert.ok(canvas.calls.some((c) => c[0] === 'setLineDash' && c[1].length === 2 && c[1][0] === 6), 'dashed Nash');
  for (const n of ['rock', 'paper', 'scissors', '0%', '50%', '100%']) assert.ok(texts(canvas).includes(n), n);

  const single = drawStrategy(stubCanvas(), [{ iterations: 5, row: [0.5, 0.5], nashRow: null }]);
  assert.equal(single.lines.length, 2);
  assert.equal(single.lines[0].length, 1);
  assert.ok(single.nash.every(Number.isNaN), 'no Nash known: no lines');
  assert.deepEqual(drawStrategy(stubCanvas(), []), { lines: [], nash: [] });
});

// ----------------------------------------------------------------------------------
// The panel on a minimal fake DOM

class FakeElement {
  constructor(doc, tag) {
    this.ownerDocument = doc;
    this.tagName = tag.toUpperCase();
    this.children = [];
    this.parentNode = null;
    this.attrs = new Map();
    this.listeners = new Map();
    this.text = '';
    this.className = '';
    this.disabled = false;
    this.value = '';
    if (tag === 'canvas') {
      const stub = stubCanvas();
      Object.assign(this, { clientWidth: 500, clientHeight: 200, width: 300, height: 150, calls: stub.calls });
      this.getContext = stub.getContext;
    }
  }
  get textContent() {
    return this.children.length ? this.children.map((c) => c.textContent).join('') : this.text;
  }
  set textContent(v) {
    for (const c of this.children) c.parentNode = null;
    this.children = [];
    this.text = String(v);
  }
  append(...nodes) {
    for (const n of nodes) this.appendChild(n);
  }
  appendChild(n) {
    if (!(n instanceof FakeElement)) throw new TypeError('only elements in this fake');
    n.remove();
    n.parentNode = this;
    this.children.push(n);
    this.text = '';
    return n;
  }
  replaceChildren(...nodes) {
    for (const c of this.children) c.parentNode = null;
    this.children = [];
    this.append(...nodes);
  }
  remove() {
    if (this.parentNode) {
      this.parentNode.children = this.parentNode.children.filter((c) => c !== this);
      this.parentNode = null;
    }
  }
  setAttribute(k, v) {
    if (k === 'style' || k.startsWith('on')) throw new Error(`CSP: no ${k} attribute`);
    this.attrs.set(k, String(v));
  }
  getAttribute(k) {
    return this.attrs.has(k) ? this.attrs.get(k) : null;
  }
  removeAttribute(k) {
    this.attrs.delete(k);
  }
  toggleAttribute(k, force) {
    const on = force ?? !this.attrs.has(k);
    if (on) this.attrs.set(k, '');
    else this.attrs.delete(k);
    return on;
  }
  addEventListener(type, fn) {
    if (!this.listeners.has(type)) this.listeners.set(type, new Set());
    this.listeners.get(type).add(fn);
  }
  removeEventListener(type, fn) {
    this.listeners.get(type)?.delete(fn);
  }
  fire(type) {
    for (const fn of this.listeners.get(type) ?? []) fn({ type, target: this });
  }
  *walk() {
    yield this;
    for (const c of this.children) yield* c.walk();
  }
  find(testId) {
    for (const e of this.walk()) if (e.getAttribute('data-testid') === testId) return e;
    return null;
  }
  findAll(tag) {
    return [...this.walk()].filter((e) => e.tagName === tag.toUpperCase());
  }
}

function fakeDocument() {
  const doc = { createElement: (tag) => new FakeElement(doc, tag) };
  return doc;
}

function mount(opts) {
  const doc = fakeDocument();
  const container = doc.createElement('div');
  const runs = [];
  const view = renderMatrixView(container, { presets: PRESETS, policies: POLICIES, checkMatrix, onRun: (r) => { runs.push(r); }, ...opts });
  return { container, view, runs };
}

test('renderMatrixView: controls, payoff table and charts are built', () => {
  const { container, view } = mount();
  const game = container.find('matrix-game');
  const policy = container.find('matrix-policy');
  const iters = container.find('matrix-iterations');
  assert.equal(game.value, 'rps');
  assert.equal(policy.value, 'rm', 'rm is the default policy');
  assert.equal(iters.value, '100000', '1e5 is the default budget');
  assert.deepEqual(game.children.map((o) => o.getAttribute('value')), Object.keys(KNOWN));
  assert.deepEqual(policy.children.map((o) => o.getAttribute('value')), policyChoices(POLICIES).map((p) => p.value));
  assert.deepEqual(iters.children.map((o) => o.getAttribute('value')), ['1000', '10000', '100000']);
  assert.equal(container.find('matrix-run').tagName, 'BUTTON');
  assert.equal(container.find('matrix-chart').tagName, 'CANVAS');
  assert.equal(container.find('matrix-strategy').tagName, 'CANVAS');
  // Each select has a label pointing at it.
  const labels = container.findAll('label');
  for (const s of [game, policy, iters]) assert.ok(labels.some((l) => l.getAttribute('for') === s.getAttribute('id')));

  const table = container.find('matrix-table');
  const bodyRows = table.findAll('tbody')[0].children;
  assert.equal(bodyRows.length, 3);
  assert.deepEqual(bodyRows.map((r) => r.children[0].textContent), ['rock', 'paper', 'scissors']);
  assert.deepEqual(bodyRows[0].children.slice(1, 4).map((c) => c.textContent), ['0', '\u22121', '1']);
  const headers = table.findAll('thead')[0].children[1].children.map((c) => c.textContent);
  assert.deepEqual(headers.slice(1, 4), ['rock', 'paper', 'scissors']);
  const result = container.find('matrix-result');
  assert.equal(result.getAttribute('data-state'), 'idle');
  assert.equal(result.getAttribute('data-exploitability'), null);
  view.destroy();
});

test('renderMatrixView: Run calls onRun with the game, policy, budget and schedule', () => {
  const { container, view, runs } = mount();
  container.find('matrix-policy').value = 'exp3';
  container.find('matrix-iterations').value = '1000';
  container.find('matrix-run').fire('click');
  assert.equal(runs.length, 1);
  const r = runs[0];
  assert.deepEqual(r.matrix, [[0, -1, 1], [1, 0, -1], [-1, 1, 0]]);
  assert.equal(r.policy, 'exp3');
  assert.equal(r.iterations, 1000);
  assert.deepEqual(r.schedule, convergenceSchedule(1000));
  assert.equal(r.presetKey, 'rps');
  // A copy: the integrator may not alter the frozen preset through it.
  r.matrix[0][0] = 99;
  assert.equal(KNOWN.rps.matrix[0][0], 0);
  assert.equal(container.find('matrix-result').getAttribute('data-state'), 'running');

  // Busy disables everything; a click while busy does not run.
  view.setBusy(true);
  assert.ok(['matrix-game', 'matrix-policy', 'matrix-iterations', 'matrix-run'].every((id) => container.find(id).disabled));
  container.find('matrix-run').fire('click');
  assert.equal(runs.length, 1);
  view.setBusy(false);
  assert.equal(container.find('matrix-run').disabled, false);

  // Picking another game rebuilds the table and runs on it.
  container.find('matrix-game').value = 'matching-pennies';
  container.find('matrix-game').fire('change');
  assert.equal(container.find('matrix-table').findAll('tbody')[0].children.length, 2);
  container.find('matrix-run').fire('click');
  assert.equal(runs[1].presetKey, 'matching-pennies');
  assert.deepEqual(runs[1].matrix, [[1, -1], [-1, 1]]);
  view.destroy();
});

test('renderMatrixView: progress and result fill the Nash cells, the charts and data-exploitability', () => {
  const { container, view } = mount({ preset: 'biased-rps' });
  const nash = [0.25, 0.5, 0.25];
  const mk = (iterations, exploitability, row) => ({ iterations, exploitability, row, col: row, value: 0, nashRow: nash, nashCol: nash });
  const chart = container.find('matrix-chart');
  chart.calls.length = 0;
  view.showProgress([mk(10, 0.6, [0.2, 0.3, 0.5])]);
  const result = container.find('matrix-result');
  assert.equal(result.getAttribute('data-state'), 'running');
  assert.equal(result.getAttribute('data-exploitability'), '0.6');
  assert.match(result.textContent, /^Running… RM\+, 10 iterations/);
  assert.ok(chart.calls.some((c) => c[0] === 'arc'), 'the point is drawn');
  assert.match(chart.getAttribute('aria-label'), /0\.6 after 10 iterations/);

  view.showResult([mk(10, 0.6, [0.2, 0.3, 0.5]), mk(100000, 0.0082, [0.249, 0.502, 0.249])]);
  assert.equal(result.getAttribute('data-state'), 'done');
  assert.equal(Number(result.getAttribute('data-exploitability')), 0.0082);
  assert.match(result.textContent, /row player rock 24\.9% · paper 50\.2% · scissors 24\.9% \(Nash rock 25\.0% · paper 50\.0% · scissors 25\.0%\)/);
  assert.match(result.textContent, /exploitability 0\.0082/);
  const table = container.find('matrix-table');
  const nashCol = table.findAll('tbody')[0].children.map((r) => r.children[r.children.length - 1].textContent);
  assert.deepEqual(nashCol, ['25.0%', '50.0%', '25.0%']);
  const foot = table.findAll('tfoot')[0].children[0].children.slice(1, 4).map((c) => c.textContent);
  assert.deepEqual(foot, ['25.0%', '50.0%', '25.0%']);

  // A new game clears the run.
  view.showGame('rps');
  assert.equal(result.getAttribute('data-exploitability'), null);
  assert.equal(result.getAttribute('data-state'), 'idle');
  view.destroy();
});

test('renderMatrixView: custom games, bad presets, onRun errors, destroy', { skip: NEEDS_WASM }, async () => {
  const { container, view, runs } = mount();
  view.showGame({ label: 'Two by one', matrix: [[1], [-1]] });
  const game = container.find('matrix-game');
  assert.equal(game.value, 'custom');
  assert.equal(game.children[game.children.length - 1].textContent, 'Two by one');
  container.find('matrix-run').fire('click');
  assert.equal(runs[0].presetKey, 'custom');
  assert.deepEqual(runs[0].matrix, [[1], [-1]]);
  view.showGame(KNOWN.saddle);
  assert.equal(game.value, 'saddle', 'a preset object is recognised');
  assert.ok(!game.children.some((o) => o.getAttribute('value') === 'custom'), 'the custom entry goes');
  assert.throws(() => view.showGame('nope'), RangeError);
  // A game of its own is the core's to check, refused in the core's words.
  assert.throws(() => view.showGame({ matrix: [[1, 2], [3]] }), (e) => wasm?.isDogfightError(e) && e.path === 'matrix' && /row 1 has 1 entries/.test(e.message));
  assert.equal(game.value, 'saddle', 'a refused game leaves the shown one');
  // The panel has no check of its own: what its core takes, it shows.
  const lax = mount({ checkMatrix: (m) => m });
  lax.view.showGame({ label: 'Ten', matrix: Array.from({ length: 10 }, () => [0]) });
  assert.equal(lax.container.find('matrix-game').value, 'custom');
  lax.view.destroy();
  assert.throws(() => mount({ checkMatrix: undefined }), /checkMatrix: expected the core's checkMatrix/);
  assert.throws(() => view.showGame({ matrix: [[1, 2]], rows: ['a', 'b'] }), /preset\.rows/);

  const doc = fakeDocument();
  const box = doc.createElement('div');
  let rejectRun;
  const v2 = renderMatrixView(box, { presets: PRESETS, policies: POLICIES, checkMatrix, onRun: () => new Promise((_, rej) => { rejectRun = rej; }) });
  box.find('matrix-run').fire('click');
  rejectRun(new Error('worker died'));
  await new Promise((r) => setTimeout(r, 0));
  assert.equal(box.find('matrix-result').getAttribute('data-state'), 'error');
  assert.match(box.find('matrix-result').textContent, /worker died/);

  const v3box = doc.createElement('div');
  const v3 = renderMatrixView(v3box, { presets: PRESETS, policies: POLICIES, checkMatrix, onRun: () => { throw new Error('sync boom'); } });
  v3box.find('matrix-run').fire('click');
  assert.match(v3box.find('matrix-result').textContent, /sync boom/);

  view.destroy();
  assert.equal(container.children.length, 0, 'destroy removes the panel');
  view.showResult([{ iterations: 10, exploitability: 1 }]); // a no-op, no throw
  view.destroy();
  v2.destroy();
  v3.destroy();
  assert.throws(() => renderMatrixView(null, {}), TypeError);
});

test('renderMatrixView: ResizeObserver and matchMedia are connected and released', () => {
  const observed = [];
  let disconnected = 0;
  const media = { added: 0, removed: 0, addEventListener() { this.added++; }, removeEventListener() { this.removed++; } };
  const saved = { RO: globalThis.ResizeObserver, mm: globalThis.matchMedia };
  globalThis.ResizeObserver = class {
    constructor(cb) { this.cb = cb; }
    observe(el) { observed.push(el); }
    disconnect() { disconnected++; }
  };
  globalThis.matchMedia = () => media;
  try {
    const { container, view } = mount();
    assert.deepEqual(observed.map((e) => e.getAttribute('data-testid')).sort(), ['matrix-chart', 'matrix-strategy']);
    assert.equal(media.added, 1);
    view.destroy();
    assert.equal(disconnected, 1);
    assert.equal(media.removed, 1);
    assert.equal(container.children.length, 0);
  } finally {
    globalThis.ResizeObserver = saved.RO;
    globalThis.matchMedia = saved.mm;
  }
});

// ----------------------------------------------------------------------------------
// Through the real engine (only when the web build is in www/pkg; it is gitignored)

const pkgDir = fileURLToPath(new URL('../../www/pkg/', import.meta.url));
const hasPkg = existsSync(`${pkgDir}smcts_dogfight.js`) && existsSync(`${pkgDir}smcts_dogfight_bg.wasm`);

test('wasm: every preset is accepted and RM converges on rock-paper-scissors', { skip: hasPkg ? false : 'www/pkg not built' }, async () => {
  const mod = await import('../../www/pkg/smcts_dogfight.js');
  await mod.default({ module_or_path: readFileSync(`${pkgDir}smcts_dogfight_bg.wasm`) });
  const core = mod.matrixPresets();
  const MATRIX_PRESETS = presetTable(core);
  for (const key of ['rps', 'biased-rps', 'matching-pennies', 'prisoners-dilemma', 'dominated']) assert.ok(MATRIX_PRESETS[key], key);
  for (const [key, p] of Object.entries(MATRIX_PRESETS)) {
    assert.deepEqual(mod.checkMatrix(p.matrix), p.matrix, key);
    assert.ok(p.label && p.note, `${key} labelled, with a note`);
    const sol = mod.solveMatrixGame(p.matrix);
    assert.equal(sol.row.length, p.rows.length, key);
    assert.equal(sol.col.length, p.cols.length, key);
  }
  // The Nash strategies the notes quote.
  assert.ok(mod.solveMatrixGame(MATRIX_PRESETS['biased-rps'].matrix).row.every((x, i) => near(x, [1 / 16, 10 / 16, 5 / 16][i], 1e-6)));
  assert.ok(near(mod.solveMatrixGame(MATRIX_PRESETS['asymmetric-pennies'].matrix).value, 0.2, 1e-9));
  assert.ok(near(mod.solveMatrixGame(MATRIX_PRESETS.saddle.matrix).value, 2, 1e-9));

  const points = convergenceSchedule(100000).map((n) =>
    mod.matrixSearch(MATRIX_PRESETS.rps.matrix, { policy: 'rm', iterations: n, final: 'mixed', seed: 1 }));
  const pts = normalizePoints(points);
  assert.equal(pts.length, 13);
  assert.equal(pts[pts.length - 1].iterations, 100000);
  const first = pts[0].exploitability;
  const last = pts[pts.length - 1].exploitability;
  assert.ok(last < 0.03, `RM on RPS at 1e5: exploitability ${last}`);
  assert.ok(last < first / 10, `falls by more than 10x (${first} -> ${last})`);
  assert.ok(pts[pts.length - 1].row.every((x) => Math.abs(x - 1 / 3) < 0.03), 'close to uniform');
  // And the view draws the real points.
  const out = drawConvergence(stubCanvas(), points, { schedule: convergenceSchedule(100000) });
  assert.equal(out.markers.length, 13);
  // Every core game is one the view shows.
  const doc = fakeDocument();
  const box = doc.createElement('div');
  const view = renderMatrixView(box, { presets: core, policies: POLICIES, checkMatrix: mod.checkMatrix });
  for (const p of core) view.showGame(p.key);
  assert.deepEqual(box.find('matrix-game').children.map((o) => o.getAttribute('value')), core.map((p) => p.key));
  view.destroy();
});

// ----------------------------------------------------------------------------------
// The hands-on lab: the simplex and the editable game (www/matrix/simplex.js, www/matrix/matrix-lab.js)

const { simplexCorners, simplexPoint, strategyGap, drawSimplex } = await import('../../www/matrix/simplex.js');
const { renderMatrixLab, LAB_POLICIES, LAB_ITERATIONS, cellValue } = await import('../../www/matrix/matrix-lab.js');

test('simplex: corners are pure actions, the uniform mix is the centroid, 2 actions a segment', () => {
  const box = { x0: 0, y0: 0, x1: 200, y1: 200 };
  const c = simplexCorners(3, box);
  assert.equal(c.length, 3);
  assert.ok(near(c[1].x - c[0].x, Math.hypot(c[2].x - c[0].x, c[2].y - c[0].y), 1e-9), 'equilateral');
  assert.deepEqual(simplexPoint([0, 1, 0], c), c[1]);
  const mid = simplexPoint([1, 1, 1].map((x) => x / 3), c);
  assert.ok(near(mid.x, (c[0].x + c[1].x + c[2].x) / 3) && near(mid.y, (c[0].y + c[1].y + c[2].y) / 3));
  const seg = simplexCorners(2, box);
  assert.deepEqual(simplexPoint([0.25, 0.75], seg), { x: 150, y: 200 });
  assert.equal(simplexCorners(5, box), null);
  assert.equal(simplexPoint([1, 0], c), null, 'wrong length');
  assert.equal(simplexPoint([0, 0, 0], c), null, 'no mass');
  assert.equal(simplexPoint([NaN, 1, 0], c), null);
  assert.ok(near(strategyGap([0.3, 0.4, 0.3], [1 / 3, 1 / 3, 1 / 3]), 0.4 - 1 / 3));
  assert.equal(strategyGap([1], [0.5, 0.5]), Infinity);
});

test('drawSimplex: the path from start to end, the Nash cross, a message for other sizes', () => {
  const canvas = stubCanvas({ clientWidth: 220, clientHeight: 200 });
  const out = drawSimplex(canvas, { k: 3, names: ['rock', 'paper', 'scissors'], path: [[1, 0, 0], [0.5, 0.25, 0.25], [1 / 3, 1 / 3, 1 / 3]], nash: [1 / 3, 1 / 3, 1 / 3] });
  assert.equal(out.path.length, 3);
  assert.deepEqual(out.path[0], out.corners[0], 'starts at rock');
  assert.ok(near(out.path[2].x, out.nash.x) && near(out.path[2].y, out.nash.y), 'ends on the Nash point');
  assert.deepEqual(texts(canvas).filter((t) => ['rock', 'paper', 'scissors'].includes(t)), ['rock', 'paper', 'scissors']);
  const two = drawSimplex(stubCanvas({ clientWidth: 220, clientHeight: 200 }), { k: 2, path: [[1, 0], [0.4, 0.6], [0.5, 0.5]], nash: [0.5, 0.5] });
  assert.ok(two.path[0].y < two.path[1].y && two.path[1].y < two.path[2].y, 'two actions: the path comes down in time');
  assert.ok(near(two.path[2].y, two.corners[0].y) && near(two.path[2].x, two.nash.x), 'and ends on the segment at the Nash point');
  const five = stubCanvas();
  assert.equal(drawSimplex(five, { k: 5 }).corners, null);
  assert.ok(texts(five).some((t) => /5 actions/.test(t)));
  assert.equal(drawSimplex(stubCanvas({ clientWidth: 0, clientHeight: 0 }), { k: 3 }), null, 'not laid out');
});

test('cellValue: numbers (a typed minus sign too), NaN for an empty field or text, for the core to refuse', () => {
  assert.equal(cellValue(' -0.5 '), -0.5);
  assert.equal(cellValue('\u22122'), -2);
  assert.ok(Number.isNaN(cellValue('')));
  assert.ok(Number.isNaN(cellValue('-')));
  assert.equal(cellValue('1e400'), Infinity);
});

/** The lab with the core's checks and notes (the Node build) and searches that answer at once. */
function mountLab(opts = {}) {
  const core = /** @type {NonNullable<typeof wasm>} */ (wasm);
  const doc = fakeDocument();
  const box = doc.createElement('div');
  const solved = [];
  const runs = [];
  const states = [];
  const solve = (m) => {
    solved.push(m.map((r) => [...r]));
    return core.solveMatrixGame(m);
  };
  const runPath = async (req) => {
    runs.push(req);
    const k = req.matrix.length;
    const u = Array.from({ length: k }, () => 1 / k);
    return { path: [{ iterations: 1, row: u.map((_, i) => (i === 0 ? 1 : 0)), col: u, exploitability: 1 }, { iterations: req.iterations, row: u, col: u, exploitability: 0.01 }] };
  };
  const lab = renderMatrixLab(box, {
    presets: PRESETS, policies: POLICIES, solve, runPath, seed: 5,
    check: (m) => core.checkMatrix(m), note: (m) => core.matrixNote(m), limits: core.describe().matrix,
    onChange: (st) => states.push(st), ...opts,
  });
  const cells = () => [...box.walk()].filter((e) => e.getAttribute('data-testid') === 'payoff-cell');
  const cell = (i, j) => cells().find((c) => c.getAttribute('data-row') === String(i) && c.getAttribute('data-col') === String(j));
  const type = (i, j, text) => {
    const c = cell(i, j);
    c.value = text;
    c.fire('input');
  };
  return { box, lab, solved, runs, states, cells, cell, type };
}

const settle = (ms = 0) => new Promise((r) => setTimeout(r, ms));

test('renderMatrixLab: core presets, editable cells re-solve, one search per policy drawn on its simplex', { skip: NEEDS_WASM }, async () => {
  const { box, lab, solved, runs, cells, type } = mountLab();
  await settle(10);
  assert.deepEqual(box.find('matrix-preset').children.map((o) => o.getAttribute('value')), PRESETS.map((p) => p.key));
  assert.equal(cells().length, 9);
  assert.deepEqual(cells().map((c) => Number(c.value)), PRESETS[0].matrix.flat());
  assert.deepEqual(runs.map((r) => r.policy), LAB_POLICIES.map((p) => p.value));
  assert.deepEqual(LAB_POLICIES.map((p) => p.value), ['ucb1', 'rm', 'exp3']);
  assert.ok(runs.every((r) => r.iterations === LAB_ITERATIONS && r.seed === 5), 'the budget and the seed given');
  const simplexes = [...box.walk()].filter((e) => e.getAttribute('data-testid') === 'simplex');
  assert.deepEqual(simplexes.map((s) => s.getAttribute('data-policy')), ['ucb1', 'rm', 'exp3']);
  assert.deepEqual(JSON.parse(simplexes[1].getAttribute('data-end')), [1 / 3, 1 / 3, 1 / 3]);
  assert.equal(box.find('matrix-lab').getAttribute('data-state'), 'done');
  assert.equal(box.find('matrix-lab-note').textContent, 'uniform', 'the preset\'s own note while unedited');

  // An edit re-solves at once (the cell's matrix), searches again after a pause.
  type(0, 2, '3');
  assert.deepEqual(solved[solved.length - 1], [[0, -1, 3], [1, 0, -1], [-1, 1, 0]]);
  const exact = /** @type {any} */ (wasm).solveMatrixGame([[0, -1, 3], [1, 0, -1], [-1, 1, 0]]);
  assert.equal(box.find('matrix-nash').getAttribute('data-value'), String(exact.value));
  // The note is the core's of the edited matrix, the picker says "edited".
  assert.equal(box.find('matrix-lab-note').textContent, `Edited from Rock-paper-scissors. ${/** @type {any} */ (wasm).matrixNote([[0, -1, 3], [1, 0, -1], [-1, 1, 0]]).text}`);
  assert.match(box.find('matrix-lab-note').textContent, /Not symmetric, value 0\.133/);
  assert.equal(box.find('matrix-preset').value, 'edited');
  await settle(350);
  assert.equal(runs.length, 6);
  assert.deepEqual(runs[5].matrix, [[0, -1, 3], [1, 0, -1], [-1, 1, 0]]);
  // Edited back: the preset again.
  type(0, 2, '1');
  assert.equal(box.find('matrix-lab-note').textContent, 'uniform');
  assert.equal(box.find('matrix-preset').value, 'rps');

  // Another preset: its own size.
  box.find('matrix-preset').value = 'matching-pennies';
  box.find('matrix-preset').fire('change');
  assert.equal(cells().length, 4);
  assert.equal(box.find('matrix-lab-note').textContent, 'pennies');
  lab.destroy();
  assert.equal(box.children.length, 0);
});

test('renderMatrixLab: an emptied or bad cell is marked, named and not used; fixed, it is', { skip: NEEDS_WASM }, async () => {
  const { box, lab, solved, runs, states, cell, type } = mountLab();
  await settle(10);
  const before = { solved: solved.length, runs: runs.length };
  type(1, 2, '');
  assert.equal(cell(1, 2).getAttribute('aria-invalid'), 'true');
  assert.equal(cell(0, 0).getAttribute('aria-invalid'), null);
  const err = box.find('matrix-cell-error');
  assert.equal(err.getAttribute('hidden'), null);
  assert.match(err.textContent, /Row 2 \(paper\), column 3 \(scissors\): empty is not used: must be a finite number/);
  assert.equal(solved.length, before.solved, 'not solved');
  assert.equal(states.at(-1).matrix, null, 'the lab holds no matrix');
  assert.match(states.at(-1).invalid, /Row 2/);
  type(0, 0, 'abc');
  assert.equal(cell(0, 0).getAttribute('aria-invalid'), 'true', 'each refused cell is marked');
  assert.match(err.textContent, /Row 1 \(rock\), column 1 \(rock\): \u201cabc\u201d is not used/);
  await settle(350);
  assert.equal(runs.length, before.runs, 'not searched');
  assert.equal(box.find('matrix-lab').getAttribute('data-state'), 'invalid');
  type(1, 2, '-1');
  type(0, 0, '0');
  assert.equal(cell(1, 2).getAttribute('aria-invalid'), null);
  assert.equal(err.getAttribute('hidden'), '');
  assert.deepEqual(states.at(-1).matrix, PRESETS[0].matrix);
  await settle(350);
  assert.equal(runs.length, before.runs + 3);
  lab.destroy();
});

test('renderMatrixLab: rows and columns added and removed within the core\'s bounds', { skip: NEEDS_WASM }, async () => {
  const limits = /** @type {any} */ (wasm).describe().matrix;
  const { box, lab, cells, states, cell } = mountLab({ preset: 'matching-pennies' });
  await settle(10);
  const button = (id) => box.find(id);
  assert.equal(button('matrix-remove-row').disabled, true, `at ${limits.minActions} rows`);
  assert.equal(button('matrix-remove-col').disabled, true);
  button('matrix-add-row').fire('click');
  button('matrix-add-col').fire('click');
  assert.equal(cells().length, 9);
  assert.equal(cell(2, 2).value, '0', 'a new cell is 0');
  assert.deepEqual(states.at(-1).rows, ['heads', 'tails', 'row 3']);
  assert.deepEqual(states.at(-1).cols, ['heads', 'tails', 'column 3']);
  assert.equal(states.at(-1).edited, true);
  assert.match(box.find('matrix-lab-note').textContent, /^Edited from Matching pennies\. /);
  for (let k = 3; k < limits.maxActions + 2; k++) {
    button('matrix-add-row').fire('click');
    button('matrix-add-col').fire('click');
  }
  assert.equal(states.at(-1).matrix.length, limits.maxActions, 'no more rows than the core\'s limit');
  assert.equal(states.at(-1).matrix[0].length, limits.maxActions);
  assert.equal(button('matrix-add-row').disabled, true);
  assert.equal(button('matrix-add-col').disabled, true);
  for (let k = 0; k < limits.maxActions; k++) {
    button('matrix-remove-row').fire('click');
    button('matrix-remove-col').fire('click');
  }
  assert.equal(cells().length, limits.minActions ** 2);
  assert.deepEqual(states.at(-1).matrix, [[1, -1], [-1, 1]], 'back to the pennies');
  assert.equal(states.at(-1).edited, false);
  lab.destroy();
});

test('the lab and the panel: every chart has a text alternative from the start, also while its search runs', async () => {
  const doc = fakeDocument();
  const labelled = (box) => [...box.walk()].filter((e) => e.tagName?.toLowerCase?.() === 'canvas' || e.getAttribute?.('role') === 'img')
    .filter((e) => e.getAttribute('role') === 'img')
    .map((e) => [e.getAttribute('data-testid'), e.getAttribute('data-policy'), e.getAttribute('aria-label')]);
  // Searches that never end: what a reader meets while they run.
  const never = () => new Promise(() => {});
  const box = doc.createElement('div');
  const lab = renderMatrixLab(box, {
    presets: PRESETS, policies: POLICIES, solve: () => ({ value: 0, row: [1, 0, 0], col: [1, 0, 0] }), runPath: never, seed: 1,
    check: (m) => m, note: () => ({ text: '' }), limits: { minActions: 2, maxActions: 9 },
  });
  await new Promise((r) => setTimeout(r, 0));
  const charts = labelled(box);
  assert.equal(charts.length, 3);
  for (const [id, policy, label] of charts) assert.ok(label && label.length > 10, `${id} ${policy}: aria-label ${JSON.stringify(label)}`);
  lab.destroy();
  const panelBox = doc.createElement('div');
  const panel = renderMatrixView(panelBox, { presets: PRESETS, policies: POLICIES, checkMatrix, onRun: never });
  await new Promise((r) => setTimeout(r, 0));
  const panelCharts = labelled(panelBox);
  assert.equal(panelCharts.length, 2);
  for (const [id, , label] of panelCharts) assert.ok(label && label.length > 10, `${id}: aria-label ${JSON.stringify(label)}`);
  panel.destroy();
});
