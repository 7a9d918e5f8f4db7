// Tests of www/dogfight/charts/eval-chart.js (the evaluation chart: layout, time under a click, text
// alternative, drawing on a recording canvas) and www/dogfight/views/eval-chart-view.js's time axis.
// `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { evalLayout, timeAtX, firstInWinSet, describeEval, drawEvalChart, GEOMETRY } from '../../www/dogfight/charts/eval-chart.js';
import { axisEnd } from '../../www/dogfight/views/eval-chart-view.js';
import { stubCanvas } from './fakes.mjs';

const DEG = Math.PI / 180;
const PAPER = { dMin: 0.1, dMax: 3, bearingMax: 30 * DEG, angleOffMax: 60 * DEG };
const STRIDE = 8;

/** `n` frames 0.5 s apart, closing in; blue in its win set from frame `win` on. */
function geometry(n, win = Infinity) {
  const g = new Float64Array(n * STRIDE);
  for (let i = 0; i < n; i++) {
    g.set([i * 0.5, 8 - i * 0.5, (90 - i * 8) * DEG, 120 * DEG, 150 * DEG, 100 * DEG, i >= win ? 1 : 0, 0], i * STRIDE);
  }
  return g;
}

test('the layout stacks range, angles and (with root values) value panels on one time axis', () => {
  const two = evalLayout(600, 230, false);
  assert.equal(two.value, null);
  assert.ok(two.range.y + two.range.h < two.angles.y, 'range above angles');
  assert.ok(two.bottom <= 230);
  const three = evalLayout(600, 230, true);
  assert.ok(three.value && three.angles.y + three.angles.h < three.value.y, 'value below angles');
  assert.equal(three.range.x, three.angles.x, 'one time axis');
  assert.equal(three.range.w, three.value.w);
});

test('a click position gives a time, clamped to the axis', () => {
  const L = evalLayout(600, 230, false);
  assert.equal(timeAtX(L, L.left, 70), 0);
  assert.equal(timeAtX(L, L.right, 70), 70);
  assert.ok(Math.abs(timeAtX(L, (L.left + L.right) / 2, 70) - 35) < 1e-9);
  assert.equal(timeAtX(L, -50, 70), 0);
  assert.equal(timeAtX(L, 5000, 70), 70);
});

test('firstInWinSet reads the core\'s flag of the frames drawn only', () => {
  const g = geometry(10, 6);
  assert.equal(firstInWinSet(g, STRIDE, 10, 1), 3);
  assert.equal(firstInWinSet(g, STRIDE, 5, 1), null, 'not yet shown');
  assert.equal(firstInWinSet(g, STRIDE, 10, 2), null);
  assert.equal(GEOMETRY.inWinSet[0], 6);
});

test('the text alternative says what is charted, the limits, and when a win set was entered', () => {
  const d = { geometry: geometry(10, 6), stride: STRIDE, count: 10, duration: 10, winSet: PAPER, values: [{ t: 2, value: 0.61, player: 1 }], cursor: 4 };
  const text = describeEval(d);
  assert.match(text, /from 0 to 4\.5 s/);
  assert.match(text, /range under 3\.00 m, bearing under 30°, angle-off under 60°/);
  assert.match(text, /Blue had the other in its win set at 3\.00 s/);
  assert.doesNotMatch(text, /Red had/);
  assert.match(text, /1 root values .* 0\.61 for blue/);
  assert.doesNotMatch(describeEval({ ...d, count: 4 }), /win set at/, 'nothing after the frames shown');
});

test('the chart draws the limits, the panels\' titles and a cursor', () => {
  const { canvas, texts, calls } = stubCanvas({ clientWidth: 600, clientHeight: 230 });
  const d = { geometry: geometry(20), stride: STRIDE, count: 20, duration: 10, winSet: PAPER, values: [], cursor: 4 };
  const L = drawEvalChart(/** @type {any} */ (canvas), d);
  assert.ok(L);
  const t = texts();
  for (const s of ['d < 3.00 m', 'ψ < 30°', 'φ < 60°', 'range d (m)']) assert.ok(t.includes(s), `${s} in ${t.join(' | ')}`);
  assert.ok(!t.includes('root value for blue'), 'no value panel without root values');
  assert.ok(t.some((x) => /^\d+ s$/.test(x)), 'time axis labels');
  const cx = L.left + 0.4 * (L.right - L.left);
  assert.ok(calls.some((c) => c[0] === 'moveTo' && Math.abs(c[1] - cx) < 1e-9 && c[2] === L.range.y), 'the cursor at 4 s');
  const again = stubCanvas({ clientWidth: 600, clientHeight: 230 });
  drawEvalChart(/** @type {any} */ (again.canvas), { ...d, values: [{ t: 0, value: 0.5, player: 1 }, { t: 1, value: 0.6, player: 2 }] });
  assert.ok(again.texts().includes('root value for blue'));
  const hidden = stubCanvas({ clientWidth: 0, clientHeight: 0 });
  assert.equal(drawEvalChart(/** @type {any} */ (hidden.canvas), d), null, 'no layout, no draw');
});

test('the time axis covers a finished game, and grows by ten maneuvers while it is on', () => {
  assert.equal(axisEnd(63.4, true, 1), 63.4);
  assert.equal(axisEnd(0, false, 1), 10);
  assert.equal(axisEnd(9.95, false, 1), 10);
  assert.equal(axisEnd(10, false, 1), 20, 'more is coming: room after the last maneuver');
  assert.equal(axisEnd(3, false, 0.5), 5);
  assert.equal(axisEnd(0, true, 1), 10, 'an empty game still has an axis');
});
