// Tests of the pure helpers of www/dogfight/charts/charts.js and www/dogfight/insight/insight.js (the canvas plumbing
// is tested in canvas.test.mjs, the number formats in format.test.mjs), and of the draw
// functions on a stub 2D context (no DOM): `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import {
  colorToCss,
  contrastRatio,
  describeActions,
  describeHeatmap,
  describeOutcomes,
  divergingColor,
  drawActionBars,
  drawHeatmap,
  drawOutcomeBars,
  formatPrincipalLine,
  luminance,
  maneuverAbbrev,
  mixColor,
  niceTicks,
  parseColor,
  textColorOn,
} from '../../www/dogfight/charts/charts.js';
import { FALLBACK_THEME } from '../../www/canvas/canvas.js';
import { formatCount } from '../../www/shared/format.js';
import {
  formatTactic,
  iterationsPerSecond,
  maneuverText,
  noReportNote,
  statsRows,
} from '../../www/dogfight/insight/insight.js';
import { stubCanvas } from './fakes.mjs';

const names = ['left', 'hold', 'right'];

function fakeReport() {
  return {
    iterations: 5000,
    nodes: 4321,
    maxDepth: 7,
    policy: 'ucb1',
    finalMove: 'max',
    players: [
      { actions: names, visits: [1480, 2210, 1310], mean: [0.531, 0.574, 0.512], probabilities: [0, 1, 0] },
      { actions: names, visits: [1890, 1620, 1490], mean: [0.452, 0.431, 0.418], probabilities: [1, 0, 0] },
    ],
    rootMatrix: [[0.55, 0.49, 0.56], [0.61, 0.52, 0.6], [0.47, 0.58, 0.51]],
    rootVisits: [[560, 470, 450], [790, 760, 660], [540, 390, 380]],
    nash: { value: 0.547, row: [0, 0.75, 0.25], col: [0.31, 0.69, 0] },
    principalLine: [[1, 0], [1, 1], [2, 0]],
    settled: [true, false],
    stats: {},
  };
}

function group(label, w1, w2, games) {
  const d = games - w1 - w2;
  return {
    label,
    games,
    pW1: w1 / games,
    pW2: w2 / games,
    pD: d / games,
    ci: { pW1: [w1 / games - 0.05, w1 / games + 0.05], pW2: [0, 0.1], pD: [d / games - 0.1, d / games + 0.08] },
  };
}

// ----------------------------------------------------------------------------
// Colours

test('parseColor reads hex and rgb forms and refuses the rest', () => {
  assert.deepEqual(parseColor('#fff'), { r: 255, g: 255, b: 255, a: 1 });
  assert.deepEqual(parseColor('#1f6feb'), { r: 0x1f, g: 0x6f, b: 0xeb, a: 1 });
  assert.deepEqual(parseColor('  #00000080 '), { r: 0, g: 0, b: 0, a: 128 / 255 });
  assert.deepEqual(parseColor('rgb(10, 20, 30)'), { r: 10, g: 20, b: 30, a: 1 });
  assert.deepEqual(parseColor('rgba(10,20,30,0.5)'), { r: 10, g: 20, b: 30, a: 0.5 });
  assert.deepEqual(parseColor('rgb(10 20 30 / 50%)'), { r: 10, g: 20, b: 30, a: 0.5 });
  assert.equal(parseColor('rebeccapurple'), null);
  assert.equal(parseColor('oklch(0.7 0.1 200)'), null);
  assert.equal(parseColor('#12345'), null);
  assert.equal(parseColor('rgb(1, 2)'), null);
  assert.equal(parseColor(undefined), null);
});

test('mixColor interpolates and clamps t; colorToCss rounds', () => {
  const a = { r: 0, g: 0, b: 0 };
  const b = { r: 200, g: 100, b: 50 };
  assert.deepEqual(mixColor(a, b, 0.5), { r: 100, g: 50, b: 25, a: 1 });
  assert.deepEqual(mixColor(a, b, 2), { r: 200, g: 100, b: 50, a: 1 });
  assert.deepEqual(mixColor(a, b, -1), { r: 0, g: 0, b: 0, a: 1 });
  assert.equal(colorToCss({ r: 1.4, g: 2.6, b: 3 }), 'rgb(1, 3, 3)');
  assert.equal(colorToCss({ r: 1, g: 2, b: 3, a: 0.25 }), 'rgba(1, 2, 3, 0.25)');
});

test('luminance and contrast follow WCAG', () => {
  assert.equal(luminance({ r: 0, g: 0, b: 0 }), 0);
  assert.ok(Math.abs(luminance({ r: 255, g: 255, b: 255 }) - 1) < 1e-12);
  assert.ok(Math.abs(contrastRatio({ r: 0, g: 0, b: 0 }, { r: 255, g: 255, b: 255 }) - 21) < 1e-9);
  const dark = { fg: '#e6edf3', bg: '#0d1117' };
  assert.equal(textColorOn('#0d1117', dark), '#e6edf3');
  assert.equal(textColorOn('#f0f0f0', dark), '#0d1117');
  assert.equal(textColorOn('#ffffff', FALLBACK_THEME), FALLBACK_THEME.fg);
});

function dist(css, hex) {
  const a = parseColor(css);
  const b = parseColor(hex);
  return Math.hypot(a.r - b.r, a.g - b.g, a.b - b.b);
}

test('divergingColor: neutral at 0.5, red below, blue above, monotone, clamped', () => {
  const t = FALLBACK_THEME;
  const mid = divergingColor(0.5, t);
  const neutral = colorToCss(mixColor(parseColor(t.bg), parseColor(t.fg), 0.07));
  assert.equal(mid, neutral);
  assert.equal(divergingColor(NaN, t), neutral);
  assert.equal(divergingColor(null, t), neutral);
  assert.ok(dist(divergingColor(1, t), t.blue) < dist(divergingColor(1, t), t.red));
  assert.ok(dist(divergingColor(0, t), t.red) < dist(divergingColor(0, t), t.blue));
  assert.equal(divergingColor(1.7, t), divergingColor(1, t));
  assert.equal(divergingColor(-3, t), divergingColor(0, t));
  // Monotone: moving away from 0.5 always gets closer to the end colour.
  let prevBlue = Infinity;
  let prevRed = Infinity;
  for (let k = 1; k <= 10; k++) {
    const up = dist(divergingColor(0.5 + k * 0.05, t), t.blue);
    const down = dist(divergingColor(0.5 - k * 0.05, t), t.red);
    assert.ok(up < prevBlue, `blue side not monotone at ${k}`);
    assert.ok(down < prevRed, `red side not monotone at ${k}`);
    prevBlue = up;
    prevRed = down;
  }
  // Even a small advantage (0.55) is visibly tinted.
  assert.ok(dist(divergingColor(0.55, t), mid) > 40);
  // A dark theme's neutral is dark.
  const dark = { ...t, fg: '#e6edf3', bg: '#0d1117' };
  assert.ok(luminance(parseColor(divergingColor(0.5, dark))) < 0.05);
  // An unparseable theme colour falls back instead of producing NaN.
  assert.match(divergingColor(0.9, { ...t, blue: 'oklch(0.6 0.2 250)' }), /^rgb\(\d+, \d+, \d+\)$/);
});

// ----------------------------------------------------------------------------
// Numbers and labels

test('niceTicks: known cases', () => {
  assert.deepEqual(niceTicks(0, 100, 5), [0, 20, 40, 60, 80, 100]);
  assert.deepEqual(niceTicks(0, 1, 4), [0, 0.25, 0.5, 0.75, 1]);
  assert.deepEqual(niceTicks(0, 100, 2), [0, 50, 100]);
  assert.deepEqual(niceTicks(0.3, 7.2, 5), [2, 4, 6]);
  // One interval asked, but no multiple of 2 would fit twice: a finer step.
  assert.deepEqual(niceTicks(34.66, 35.77, 1), [35, 35.5]);
  assert.deepEqual(niceTicks(100, 0, 5), [0, 20, 40, 60, 80, 100]);
  assert.deepEqual(niceTicks(3, 3), [3]);
  assert.deepEqual(niceTicks(NaN, 1), []);
  assert.deepEqual(niceTicks(0, Infinity), []);
});

test('niceTicks: properties over many ranges', () => {
  let seed = 12345;
  const rand = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  for (let i = 0; i < 500; i++) {
    const a = (rand() - 0.5) * 10 ** Math.floor(rand() * 8 - 3);
    const b = a + rand() * 10 ** Math.floor(rand() * 8 - 3) + 1e-6;
    const count = 1 + Math.floor(rand() * 10);
    const ticks = niceTicks(a, b, count);
    assert.ok(ticks.length >= 2, `fewer than two ticks for ${a}..${b}: ${ticks}`);
    const step = ticks.length > 1 ? ticks[1] - ticks[0] : 0;
    for (let j = 0; j < ticks.length; j++) {
      const eps = Math.abs(b - a) * 1e-9 + 1e-12;
      assert.ok(ticks[j] >= a - eps && ticks[j] <= b + eps, `tick ${ticks[j]} outside ${a}..${b}`);
      if (j > 0) assert.ok(Math.abs(ticks[j] - ticks[j - 1] - step) <= Math.abs(step) * 1e-6, 'uneven ticks');
    }
    // About count intervals at most (+1 for the ends; up to 5 ticks when a finer step
    // was needed for two ticks).
    assert.ok(ticks.length <= Math.max(count + 2, 5), `${ticks.length} ticks for count ${count}`);
    if (step > 0) {
      // The step is measured from rounded ticks: compare with a relative tolerance.
      const mantissa = step / 10 ** Math.floor(Math.log10(step));
      assert.ok([1, 2, 2.5, 5, 10].some((f) => Math.abs(mantissa / f - 1) < 1e-6), `step ${step} not nice`);
    }
  }
});

test('maneuverAbbrev and formatPrincipalLine', () => {
  assert.equal(maneuverAbbrev('left'), 'L');
  assert.equal(maneuverAbbrev('hold'), 'H');
  assert.equal(maneuverAbbrev('Right'), 'R');
  assert.equal(maneuverAbbrev('row 0'), 'R');
  assert.equal(maneuverAbbrev(''), '?');
  assert.equal(maneuverAbbrev(undefined), '?');
  assert.equal(formatPrincipalLine([[0, 1], [1, 2], [2, 2]]), 'L/H, H/R, R/R');
  assert.equal(formatPrincipalLine([[0, 1]], ['hold', 'left', 'right'], names), 'H/H');
  assert.equal(formatPrincipalLine([[0, 7]]), 'L/?');
  assert.equal(formatPrincipalLine([[0, 0], [1, 1], [2, 2]], names, names, { max: 2 }), 'L/L, H/H, \u2026');
  assert.equal(formatPrincipalLine([]), '\u2013');
  assert.equal(formatPrincipalLine(null), '\u2013');
  assert.equal(formatPrincipalLine([null]), '?/?');
});

test('describe* give the data as text', () => {
  const s = describeOutcomes([group('Case II', 54, 5, 100)]);
  assert.match(s, /Case II, 100 games: Blue wins 54% \(95% 49%\u201359%\), Red wins 5%/);
  assert.match(describeOutcomes([]), /no data/);
  assert.match(describeOutcomes([{ label: 'X', games: 0 }]), /no data/);
  const h = describeHeatmap([[0.25, 0.75]], { rowLabels: ['a'], colLabels: ['b', 'c'], rowStrategy: [1], colStrategy: [0.5, 0.5] });
  assert.match(h, /a: b 0\.25, c 0\.75/);
  assert.match(h, /Row Nash strategy: a 100%/);
  assert.match(h, /Column Nash strategy: b 50%, c 50%/);
  assert.match(describeHeatmap([]), /no data/);
  const a = describeActions(2, fakeReport().players[1], { chosen: 'left' });
  assert.match(a, /^Aircraft 2 \(red\): left 100%, 1,890 visits, mean 0\.452 \(chosen\); hold 0%/);
  assert.match(describeActions(1, { actions: ['left'], visits: [0], mean: [NaN], probabilities: [1] }), /mean none/);
});

// ----------------------------------------------------------------------------
// Drawing on a stub context

test('drawOutcomeBars draws bars, value labels, legend and paper markers', () => {
  const { canvas, calls, texts, attrs } = stubCanvas({ clientWidth: 800, clientHeight: 300 });
  const g = [group('Case I', 12, 12, 100), { ...group('Case II', 54, 5, 100), paper: { pW1: 0.54, pW2: 0.05, pD: 0.41 } }];
  drawOutcomeBars(canvas, g, { title: 'Outcomes' });
  const t = texts();
  for (const s of ['Outcomes', 'Blue wins', 'Red wins', 'Draw', 'Paper', 'Case I', 'Case II', 'n = 100', '54%', '5%', '41%', '76%', '0%', '100%']) {
    assert.ok(t.includes(s), `missing label ${s}: ${t.join(' | ')}`);
  }
  assert.ok(!t.some((s) => /no data/i.test(s)));
  // Three bars per group plus one paper marker per paper value (fillRect calls).
  assert.ok(calls.filter((c) => c[0] === 'fillRect').length >= 1 + 4 + 6 + 3);
  assert.match(attrs['aria-label'], /^Outcomes\. Case I, 100 games/);
  assert.equal(attrs.role, 'img');
});

test('drawOutcomeBars: the bar heights are proportional to the shares', () => {
  const { canvas, calls } = stubCanvas({ clientWidth: 600, clientHeight: 300 });
  drawOutcomeBars(canvas, [group('A', 20, 30, 100)], { showValues: false });
  // Bars are the fillRect calls with the outcome colours, in order blue, red, draw.
  const fills = [];
  let style = null;
  for (const c of calls) {
    if (c[0] === 'set:fillStyle') style = c[1];
    if (c[0] === 'fillRect' && [FALLBACK_THEME.blue, FALLBACK_THEME.red, FALLBACK_THEME.draw].includes(style) && c[4] > 20) {
      fills.push({ style, h: c[4] });
    }
  }
  const bars = fills.slice(-3);
  assert.deepEqual(bars.map((b) => b.style), [FALLBACK_THEME.blue, FALLBACK_THEME.red, FALLBACK_THEME.draw]);
  assert.ok(Math.abs(bars[1].h / bars[0].h - 1.5) < 1e-9);
  assert.ok(Math.abs(bars[2].h / bars[0].h - 2.5) < 1e-9);
});

test('drawOutcomeBars: empty and degenerate data draw "no data" without throwing', () => {
  for (const data of [[], null, undefined, [{ label: 'x', games: 0, pW1: NaN, pW2: NaN, pD: NaN, ci: {} }], [{}], [null]]) {
    const { canvas, texts } = stubCanvas();
    drawOutcomeBars(canvas, data);
    assert.ok(texts().some((s) => /no data/i.test(s)), `no "no data" for ${JSON.stringify(data)}`);
  }
  // One empty group among real ones: that group says so, the others are drawn.
  const { canvas, texts } = stubCanvas({ clientWidth: 800, clientHeight: 300 });
  drawOutcomeBars(canvas, [group('A', 10, 10, 100), { label: 'B', games: 0 }]);
  assert.ok(texts().includes('No data'));
  assert.ok(texts().includes('80%'));
  // A tiny canvas does not throw either.
  drawOutcomeBars(stubCanvas({ clientWidth: 30, clientHeight: 20 }).canvas, [group('A', 1, 1, 2)]);
});

test('drawHeatmap prints values, visits and both Nash strategies', () => {
  const r = fakeReport();
  const { canvas, texts, calls } = stubCanvas({ clientWidth: 480, clientHeight: 260 });
  drawHeatmap(canvas, r.rootMatrix, {
    rowLabels: names, colLabels: names, rowTitle: 'Blue', colTitle: 'Red',
    rowStrategy: r.nash.row, colStrategy: r.nash.col, visits: r.rootVisits, value: r.nash.value,
  });
  const t = texts();
  for (const s of ['0.55', '0.61', '0.47', 'n 790', 'Blue', 'Red', 'Nash', '75%', '25%', '31%', '69%', 'left', 'right']) {
    assert.ok(t.includes(s), `missing ${s}: ${t.join(' | ')}`);
  }
  assert.ok(t.some((s) => s.includes('0.547')), 'Nash value in the title');
  // Each cell is filled with its diverging colour.
  const styles = calls.filter((c) => c[0] === 'set:fillStyle').map((c) => c[1]);
  assert.ok(styles.includes(divergingColor(0.61, FALLBACK_THEME)));
  assert.ok(styles.includes(divergingColor(0.47, FALLBACK_THEME)));
});

test('drawHeatmap: null Nash, NaN cells, ragged and empty matrices', () => {
  let s = stubCanvas({ clientWidth: 480, clientHeight: 260 });
  drawHeatmap(s.canvas, [[NaN, 0.5, null], [0.5, 0.5]], { rowStrategy: null, colStrategy: null });
  assert.ok(s.texts().includes('\u2013'), 'dash for non-finite cells');
  assert.equal(s.texts().filter((x) => x === 'n/a').length, 2);
  s = stubCanvas();
  drawHeatmap(s.canvas, [[0.5]], { rowStrategy: [1, 0], colStrategy: [0.5] }); // wrong length: n/a
  assert.equal(s.texts().filter((x) => x === 'n/a').length, 1);
  for (const m of [[], null, [[]], 'x', [null]]) {
    const e = stubCanvas();
    drawHeatmap(e.canvas, m, {});
    assert.ok(e.texts().some((x) => /no data/i.test(x)), `no "no data" for ${JSON.stringify(m)}`);
  }
  drawHeatmap(stubCanvas({ clientWidth: 20, clientHeight: 20 }).canvas, [[0.1, 0.2, 0.3]], {});
});

test('drawActionBars shows probability, visits and mean; marks the chosen maneuver', () => {
  const r = fakeReport();
  const { canvas, texts, calls } = stubCanvas({ clientWidth: 420, clientHeight: 120 });
  drawActionBars(canvas, 1, r.players[0], { chosen: 'hold' });
  const t = texts();
  for (const s of ['left', 'hold', 'right', '100%', '0%', 'n 2.21k  q 0.574', 'n 1.48k  q 0.531']) {
    assert.ok(t.includes(s), `missing ${s}: ${t.join(' | ')}`);
  }
  // The chosen row is outlined in the accent colour, and its label is bold.
  const outlines = calls.filter((c) => c[0] === 'strokeRect');
  assert.equal(outlines.length, 1, 'exactly one outlined row');
  const holdLabel = calls.find((c) => c[0] === 'fillText' && c[1] === 'hold');
  const [, , oy, , oh] = outlines[0];
  assert.ok(Math.abs(oy + oh / 2 - holdLabel[3]) < 1e-9, 'the outline is around the chosen row');
  const idx = calls.indexOf(outlines[0]);
  const strokeStyle = calls.slice(0, idx).filter((c) => c[0] === 'set:strokeStyle').pop()[1];
  assert.equal(strokeStyle, FALLBACK_THEME.accent);
  const fontBefore = (label) => {
    const i = calls.findIndex((c) => c[0] === 'fillText' && c[1] === label);
    return calls.slice(0, i).filter((c) => c[0] === 'set:font').pop()[1];
  };
  assert.match(fontBefore('hold'), /^700 /);
  assert.match(fontBefore('left'), /^normal /);
  // Player 2's bars use red.
  const red = stubCanvas({ clientWidth: 420, clientHeight: 120 });
  drawActionBars(red.canvas, 2, r.players[1], { chosen: 0 });
  assert.ok(red.calls.some((c) => c[0] === 'set:fillStyle' && c[1] === FALLBACK_THEME.red));
  assert.ok(!red.calls.some((c) => c[0] === 'set:fillStyle' && c[1] === FALLBACK_THEME.blue));
});

test('drawActionBars: unvisited (NaN / null means) and missing reports', () => {
  const s = stubCanvas({ clientWidth: 420, clientHeight: 120 });
  drawActionBars(s.canvas, 1, { actions: names, visits: [0, 0, 5], mean: [NaN, null, 0.5], probabilities: [NaN, 0.5, 0.5] });
  const t = s.texts();
  assert.ok(t.includes('n 0  q \u2013'));
  assert.ok(t.includes('n 5  q 0.500'));
  assert.ok(t.includes('\u2013'), 'dash for a NaN probability');
  for (const r of [null, undefined, {}, { actions: [] }]) {
    const e = stubCanvas();
    drawActionBars(e.canvas, 1, r);
    assert.ok(e.texts().some((x) => /no data/i.test(x)));
  }
  drawActionBars(stubCanvas({ clientWidth: 50, clientHeight: 10 }).canvas, 2, fakeReport().players[1]);
});

// ----------------------------------------------------------------------------
// insight.js helpers

test('insight: tactic and maneuver text', () => {
  assert.equal(formatTactic('smcts-m:policy=rm'), 'smcts-m:policy=rm');
  assert.equal(formatTactic({ kind: 'smcts-m', policy: 'rm', iterations: 500 }), 'smcts-m (policy=rm, iterations=500)');
  assert.equal(formatTactic({ kind: 'mg' }), 'mg');
  assert.equal(formatTactic(null), '\u2013');
  // The note follows the core's parsed form, not the spelling of the name: a search
  // tactic whatever it is called, a non-search one even if its name looks like one.
  assert.match(noReportNote({ kind: 'mg', search: false }), /^MG: one-step matrix game/);
  assert.match(noReportNote({ kind: 'greedy', search: false }), /^Greedy/);
  assert.match(noReportNote({ kind: 'smcts', search: true }), /No search report/);
  assert.match(noReportNote({ kind: 'deep-search', search: true }), /No search report/);
  assert.match(noReportNote({ kind: 'smcts-lookalike', search: false }), /does not search/);
  assert.match(noReportNote(undefined), /does not search/);
  assert.equal(maneuverText('hold'), 'Hold (keep the current bank)');
  assert.equal(maneuverText('sideways'), 'sideways');
  assert.equal(maneuverText(undefined), '\u2013');
});

test('insight: iterations per second and the statistics table', () => {
  assert.equal(iterationsPerSecond(5000, 500), 10000);
  assert.ok(Number.isNaN(iterationsPerSecond(5000, 0)));
  assert.ok(Number.isNaN(iterationsPerSecond(undefined, 10)));
  const rows = Object.fromEntries(statsRows(fakeReport(), { elapsedMs: 412, workers: 4, player: 1 }));
  assert.equal(rows.Iterations, '5,000');
  assert.equal(rows['Nodes (tree size)'], '4,321');
  assert.equal(rows['Max depth'], '7');
  assert.equal(rows['Search time'], '412 ms');
  assert.equal(rows['Iterations/s'], formatCount(5000 / 0.412));
  assert.equal(rows['Workers merged'], '4');
  assert.equal(rows['Selection policy'], 'ucb1');
  assert.equal(rows['Final move'], 'max');
  assert.ok(!('Robust-max settled' in rows));
  const rm = { ...fakeReport(), finalMove: 'robust-max' };
  assert.equal(Object.fromEntries(statsRows(rm, { player: 2 }))['Robust-max settled'], 'no (most visited taken)');
  assert.equal(Object.fromEntries(statsRows(rm, { player: 1 }))['Robust-max settled'], 'yes');
  const none = Object.fromEntries(statsRows(null));
  assert.equal(none.Iterations, '\u2013');
  assert.equal(none['Workers merged'], '1');
});
