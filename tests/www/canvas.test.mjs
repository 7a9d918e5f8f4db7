// Tests of www/canvas/canvas.js, what every canvas of the page shares (backing store,
// theme colours), on stub canvases without a DOM: `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { FALLBACK_THEME, fitCanvas, pixelRatio, readTheme } from '../../www/canvas/canvas.js';
import { stubCanvas } from './fakes.mjs';


test('readTheme without a DOM is the fallback theme', () => {
  const th = readTheme(null);
  for (const k of Object.keys(FALLBACK_THEME)) assert.equal(th[k], FALLBACK_THEME[k]);
  assert.ok(th.font.length > 0);
});

test('readTheme reads the keys of the fallback it is given', () => {
  const arena = { blue: '#1f77b4', red: '#d62728' };
  const th = readTheme(null, arena);
  assert.deepEqual(Object.keys(th).sort(), ['blue', 'font', 'red']);
  assert.equal(th.blue, '#1f77b4');
  const old = globalThis.getComputedStyle;
  globalThis.getComputedStyle = () => ({ getPropertyValue: (k) => (k === '--red' ? ' #ff0000 ' : ''), fontFamily: 'serif' });
  try {
    const css = readTheme({}, arena);
    assert.deepEqual([css.blue, css.red, css.font], ['#1f77b4', '#ff0000', 'serif']);
  } finally {
    globalThis.getComputedStyle = old;
  }
});

test('pixelRatio: the device pixel ratio, capped, 1 when there is none', () => {
  const old = globalThis.devicePixelRatio;
  try {
    globalThis.devicePixelRatio = 3;
    assert.equal(pixelRatio(), 3);
    assert.equal(pixelRatio(2), 2);
    for (const bad of [undefined, 0, -1, NaN]) {
      globalThis.devicePixelRatio = bad;
      assert.equal(pixelRatio(), 1, String(bad));
    }
  } finally {
    globalThis.devicePixelRatio = old;
  }
});

test('fitCanvas sizes the backing store by devicePixelRatio and scales the context', () => {
  const old = globalThis.devicePixelRatio;
  globalThis.devicePixelRatio = 2;
  try {
    const { canvas, calls } = stubCanvas({ clientWidth: 400, clientHeight: 240 });
    const fit = fitCanvas(canvas);
    assert.equal(fit.width, 400);
    assert.equal(fit.height, 240);
    assert.equal(canvas.width, 800);
    assert.equal(canvas.height, 480);
    assert.deepEqual(calls.find((c) => c[0] === 'setTransform'), ['setTransform', 2, 0, 0, 2, 0, 0]);
    // Redrawing does not grow the canvas.
    fitCanvas(canvas);
    assert.equal(canvas.width, 800);
    // A resize follows the CSS box.
    canvas.clientWidth = 200;
    fitCanvas(canvas);
    assert.equal(canvas.width, 400);
    // Without layout, the last size is kept.
    canvas.clientWidth = 0;
    canvas.clientHeight = 0;
    assert.equal(fitCanvas(canvas).width, 200);
    // A canvas laid out at its attribute size (no CSS size) is pinned, not grown.
    const bare = stubCanvas({ clientWidth: 300, clientHeight: 150, width: 300, height: 150 }).canvas;
    fitCanvas(bare);
    assert.equal(bare.style.width, '300px');
    assert.equal(bare.width, 600);
  } finally {
    globalThis.devicePixelRatio = old;
  }
  assert.equal(fitCanvas({}), null);
  assert.equal(fitCanvas({ getContext: () => null, clientWidth: 10, clientHeight: 10, width: 1, height: 1 }), null);
});

test('fitCanvas with laidOut: null for a canvas without layout, fitted otherwise', () => {
  const { canvas } = stubCanvas({ clientWidth: 0, clientHeight: 0 });
  assert.equal(fitCanvas(canvas, { laidOut: true }), null);
  assert.equal(canvas.width, 300, 'the backing store is left alone');
  canvas.clientWidth = 120;
  canvas.clientHeight = 80;
  assert.equal(fitCanvas(canvas, { laidOut: true })?.width, 120);
});
