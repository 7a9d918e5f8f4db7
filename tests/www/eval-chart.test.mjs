// Tests of www/dogfight/charts/eval-chart.js (the evaluation chart: layout, time under a click, text
// alternative, drawing on a recording canvas) and www/dogfight/views/eval-chart-view.js's time axis.
// `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { evalLayout, timeAtX, firstInWinSet, describeEval, drawEvalChart, GEOMETRY, evaluationScale, leaderAt, evaluationAt } from '../../www/dogfight/charts/eval-chart.js';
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

test('the layout stacks the evaluation, range and angles panels on one time axis', () => {
  const L = evalLayout(600, 230);
  assert.ok(L.value.y + L.value.h < L.range.y, 'the evaluation on top');
  assert.ok(L.range.y + L.range.h < L.angles.y, 'range above angles');
  assert.ok(L.bottom <= 230);
  assert.equal(L.range.x, L.angles.x, 'one time axis');
  assert.equal(L.range.w, L.value.w);
});

test('the evaluation scale: 0.5 in the middle, monotone, small leads drawn visibly apart', () => {
  assert.equal(evaluationScale(0.5), 0.5);
  assert.equal(evaluationScale(0), 0);
  assert.equal(evaluationScale(1), 1);
  assert.ok(Math.abs(evaluationScale(0.45) + evaluationScale(0.55) - 1) < 1e-12, 'symmetric');
  let prev = -1;
  for (let v = 0; v <= 1.0001; v += 0.01) {
    assert.ok(evaluationScale(v) > prev, `monotone at ${v}`);
    prev = evaluationScale(v);
  }
  assert.ok(evaluationScale(0.55) - 0.5 > 0.15, 'a lead of 0.05 moves the line by 15% of the panel or more (0.5% on a straight scale)');
});

test('who leads, and the evaluation at a time', () => {
  assert.deepEqual(leaderAt(0.56), { leader: 1, text: 'blue leads' });
  assert.deepEqual(leaderAt(0.44), { leader: 2, text: 'red leads' });
  assert.equal(leaderAt(0.5004).leader, 0);
  const ev = [{ t: 0, value: 0.5 }, { t: 1, value: 0.52 }, { t: 2, value: 0.47 }];
  assert.equal(evaluationAt(ev, 0.5), ev[0]);
  assert.equal(evaluationAt(ev, 1), ev[1]);
  assert.equal(evaluationAt(ev, 9), ev[2]);
  assert.equal(evaluationAt([], 1), null);
});

test('a click position gives a time, clamped to the axis', () => {
  const L = evalLayout(600, 230);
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
  const d = { geometry: geometry(10, 6), stride: STRIDE, count: 10, duration: 10, winSet: PAPER, values: [{ t: 2, value: 0.61, player: 1 }], evaluations: [{ t: 0, value: 0.5 }, { t: 3, value: 0.561 }], cursor: 4 };
  const text = describeEval(d);
  assert.match(text, /^Evaluation for blue at 3 s: 0\.561, blue leads\./);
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
  assert.ok(t.includes('evaluation for blue'), 'the evaluation panel, titled, before any evaluation');
  assert.ok(t.some((x) => /^\d+ s$/.test(x)), 'time axis labels');
  const cx = L.left + 0.4 * (L.right - L.left);
  assert.ok(calls.some((c) => c[0] === 'moveTo' && Math.abs(c[1] - cx) < 1e-9 && c[2] === L.value.y), 'the cursor at 4 s, through every panel');
  const again = stubCanvas({ clientWidth: 600, clientHeight: 230 });
  drawEvalChart(/** @type {any} */ (again.canvas), { ...d, evaluations: [{ t: 0, value: 0.5 }, { t: 3, value: 0.43 }, { t: 5, value: 0.62 }] });
  assert.ok(again.texts().includes('evaluation 0.430: red leads'), again.texts().join(' | '));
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
