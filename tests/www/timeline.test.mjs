// Tests of the timeline: www/dogfight/views/timeline-view.js (stepping by maneuvers), the seek of
// www/dogfight/play-loop.js and www/dogfight/session.js, and the arena's trail choice and thinned time
// labels (www/dogfight/arena/arena.js). `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { stepTime, timelineText } from '../../www/dogfight/views/timeline-view.js';
import { PlayLoop } from '../../www/dogfight/play-loop.js';
import { Session } from '../../www/dogfight/session.js';
import { statusText } from '../../www/dogfight/views/status-view.js';
import { Arena, frameLayout, labelStep } from '../../www/dogfight/arena/arena.js';
import { FakeClock, FakePool, nodeWasm, NEEDS_WASM, settle } from './fakes.mjs';

// The core's numbers a frame (describe().snapshotStride, as description.json holds it).
const LAYOUT = frameLayout(JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8')));
const STRIDE = LAYOUT.stride;

const wasm = nodeWasm();

test('stepTime goes to the next or previous maneuver boundary', () => {
  assert.equal(stepTime(3, 1, 1), 4);
  assert.equal(stepTime(3, -1, 1), 2);
  assert.equal(stepTime(3.4, 1, 1), 4, 'between two maneuvers: on to the next boundary');
  assert.equal(stepTime(3.4, -1, 1), 3, 'back to the boundary before');
  assert.equal(stepTime(2.9999999999, 1, 1), 4, 'a time a rounding off a boundary counts as on it');
  assert.equal(stepTime(0, -1, 1), -1, 'not clamped (the session clamps)');
  assert.equal(stepTime(1.5, 1, 0.5), 2);
  assert.equal(stepTime(3, 1, 0.1), 3.1, 'multiples stay exact');
  assert.equal(stepTime(12, -1, 1, 10), 2, 'ten at once (Page keys)');
  assert.equal(stepTime(5, 1, 0), 5, 'no period: no step');
});

test('timelineText says the shown time against the flown time', () => {
  assert.equal(timelineText(3, 63.4), '3.0 s of 63.4 s');
});

test('labelStep keeps about a dozen round labels on a long trail', () => {
  // Zoomed in far enough that 1 s steps would be 44 px apart or more.
  assert.equal(labelStep(8, 1000), 1, 'a short game: every second');
  const step = labelStep(70, 1000);
  assert.equal(step, 10, 'a 70 s game: every 10 s');
  assert.ok(70 / step <= 12);
  assert.equal(labelStep(10, 1000), 1, 'the last 10 s: every second');
  assert.equal(labelStep(70, 5), 10, 'zoomed out: the on-screen spacing rules when larger');
  assert.equal(labelStep(300, 1000), 50);
  assert.equal(labelStep(0, 1000), 1);
});

/** A flight of `n` one-second maneuvers, all flown. */
function flown(n) {
  return { end: () => n, over: () => true, cycle: () => Promise.resolve(false), epoch: () => 0, failed: () => {} };
}

test('PlayLoop.seek shows a time, clamped, pauses, and stops the animation toward the end', async () => {
  const clock = new FakeClock();
  const loop = new PlayLoop({ clock, flight: flown(5) });
  const times = [];
  loop.on('time', ({ t, atEnd }) => times.push([t, atEnd]));
  loop.speed = 1;
  loop.setPlaying(true);
  clock.tick(0);
  clock.tick(500);
  assert.equal(loop.shown, 0.5);
  loop.seek(3);
  assert.deepEqual(times.at(-1), [3, false]);
  assert.equal(loop.playing, false, 'a seek pauses');
  for (let i = 0; i < 5; i++) clock.tick(100);
  await settle();
  assert.equal(loop.shown, 3, 'the animation stopped at the seek');
  loop.seek(99);
  assert.deepEqual(times.at(-1), [5, true], 'clamped to the flown end');
  loop.seek(-1);
  assert.equal(loop.shown, 0);
  loop.seek(2);
  loop.animate(); // a step after a seek animates on from the shown time
  clock.tick(0);
  clock.tick(250);
  assert.equal(loop.shown, 2.25);
});

test('Session.seek shows a time of a finished game; play goes on from there', { skip: NEEDS_WASM }, async () => {
  const clock = new FakeClock();
  const s = new Session({ wasm, pool: new FakePool(wasm), clock });
  const heard = [];
  for (const type of ['time', 'highlight', 'playing']) s.on(type, (d) => heard.push([type, d]));
  s.applySetupString('p1=hold&p2=hold&k=3&seed=2');
  assert.equal(s.maneuverSeconds, 1, 'one maneuver is dt x substeps of the core: 0.05 s x 20');
  s.speed = 16;
  s.play();
  for (let i = 0; i < 200 && s.isPlaying; i++) {
    clock.tick(100);
    await settle();
  }
  assert.equal(s.flownTime, 3);
  assert.equal(s.shownTime, 3);
  heard.length = 0;
  s.seek(1.5);
  assert.deepEqual(heard.filter(([t]) => t === 'time').map(([, d]) => d), [{ t: 1.5 }], 'time: the shown time');
  assert.deepEqual(heard.filter(([t]) => t === 'highlight').at(-1)[1], { text: null }, 'the outcome banner goes');
  assert.equal(statusText(s.status()), 't = 1.5 s · 3 maneuvers · ongoing', 'the outcome waits until it is shown');
  s.seek(3);
  assert.deepEqual(heard.filter(([t]) => t === 'highlight').at(-1)[1], { text: 'Draw: no win in 3 maneuvers' }, 'at the end it is back');
  s.seek(1);
  s.speed = 1;
  s.play();
  clock.tick(0);
  clock.tick(500);
  await settle();
  assert.equal(s.shownTime, 1.5, 'play went on from the shown time');
  s.destroy();
});

test('Session.seek while playing a live game pauses it; the flown part is what it reaches', { skip: NEEDS_WASM }, async () => {
  const clock = new FakeClock();
  const s = new Session({ wasm, pool: new FakePool(wasm), clock });
  s.applySetupString('p1=hold&p2=hold&k=50&seed=2');
  s.speed = 4;
  s.play();
  for (let i = 0; i < 40 && s.shownTime < 2; i++) {
    clock.tick(100);
    await settle();
  }
  s.seek(0.5);
  assert.equal(s.isPlaying, false);
  const moves = s.moves.length;
  for (let i = 0; i < 20; i++) {
    clock.tick(100);
    await settle();
  }
  assert.equal(s.shownTime, 0.5);
  assert.equal(s.moves.length, moves, 'paused: no more maneuvers flown');
  s.seek(1e9);
  assert.equal(s.shownTime, s.flownTime, 'no further than flown');
  s.destroy();
});

/** A DOM just large enough for an Arena on a recording canvas. */
function fakeArenaDom() {
  const texts = [];
  let lineTos = 0;
  const ctx = new Proxy({}, {
    get(o, k) {
      if (k in o) return o[k];
      if (k === 'measureText') return (s) => ({ width: String(s).length * 7 });
      if (k === 'fillText') return (s) => texts.push(String(s));
      if (k === 'lineTo') return () => { lineTos++; };
      return () => {};
    },
    set(o, k, v) { o[k] = v; return true; },
  });
  const frames = [];
  const canvas = {
    clientWidth: 640, clientHeight: 480, width: 300, height: 150, style: {},
    getContext: () => ctx, addEventListener() {}, hasAttribute: () => true, removeAttribute() {},
  };
  const saved = globalThis.requestAnimationFrame;
  globalThis.requestAnimationFrame = (fn) => frames.push(fn);
  return {
    canvas,
    draw() { texts.length = 0; lineTos = 0; for (const f of frames.splice(0)) f(0); return { texts: [...texts], lineTos }; },
    restore() { globalThis.requestAnimationFrame = saved; },
  };
}

/**
 * `seconds` of both aircraft circling (3 m radius) while drifting, 20 frames a second:
 * a turning fight keeps to a small box, so the view is zoomed in and every second
 * would get a label.
 */
function circling(seconds) {
  const n = seconds * 20 + 1;
  const f = new Float64Array(n * STRIDE);
  const w = 2.5 / 3;
  for (let i = 0; i < n; i++) {
    const t = i / 20;
    const x = 3 * Math.sin(w * t) + 0.4 * t;
    const y = 3 - 3 * Math.cos(w * t);
    f.set([t, x, y, w * t, 0.4, x + 4, y + 2, w * t, 0.4], i * STRIDE);
  }
  return f;
}

test('the arena labels a 70 s trail about a dozen times, and draws only the last 10 s when asked', () => {
  const dom = fakeArenaDom();
  try {
    const arena = new Arena(/** @type {any} */ (dom.canvas), { layout: LAYOUT });
    arena.setFrames(circling(70));
    arena.setTime(70);
    const all = dom.draw();
    const labels = all.texts.filter((x) => /^\d+ s$/.test(x));
    assert.ok(labels.length >= 4 && labels.length <= 2 * 12, `about a dozen labels per trail (${labels.length}: ${labels.join(', ')})`);
    assert.ok(labels.every((x) => Number.parseInt(x, 10) % 5 === 0), `at round times: ${labels.join(', ')}`);
    arena.setTrail(10);
    const last = dom.draw();
    assert.ok(last.lineTos < all.lineTos / 3, `the last 10 s is a shorter trail (${last.lineTos} vs ${all.lineTos} segments)`);
    const lastLabels = last.texts.filter((x) => /^\d+ s$/.test(x)).map((x) => Number.parseInt(x, 10));
    assert.ok(lastLabels.length > 0 && lastLabels.every((x) => x >= 60), `labels only within the last 10 s: ${lastLabels.join(', ')}`);
    arena.setTrail(null);
    assert.equal(dom.draw().lineTos, all.lineTos, 'all of it again');
    arena.destroy();
  } finally {
    dom.restore();
  }
});
