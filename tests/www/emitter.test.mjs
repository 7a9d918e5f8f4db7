// Tests of www/shared/emitter.js and www/shared/clock.js's `tracked`: `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { Emitter } from '../../www/shared/emitter.js';
import { tracked } from '../../www/shared/clock.js';
import { FakeClock } from './fakes.mjs';

test('listeners hear their type in subscription order until they unsubscribe', () => {
  const e = new Emitter();
  const heard = [];
  const off = e.on('a', (d) => heard.push(['first', d]));
  e.on('a', (d) => heard.push(['second', d]));
  e.on('b', (d) => heard.push(['b', d]));
  e.emit('a', 1);
  off();
  e.emit('a', 2);
  e.emit('c', 3);
  assert.deepEqual(heard, [['first', 1], ['second', 1], ['second', 2]]);
  e.clearListeners();
  e.emit('a', 4);
  e.emit('b', 4);
  assert.equal(heard.length, 3);
});

test('a listener that throws does not stop the others; its error surfaces later', () => {
  const e = new Emitter();
  const heard = [];
  e.on('a', () => { throw new Error('view bug'); });
  e.on('a', (d) => heard.push(d));
  const later = [];
  const real = globalThis.queueMicrotask;
  globalThis.queueMicrotask = (fn) => later.push(fn);
  try {
    e.emit('a', 'x');
  } finally {
    globalThis.queueMicrotask = real;
  }
  assert.deepEqual(heard, ['x'], 'the second listener ran');
  assert.equal(later.length, 1);
  assert.throws(later[0], /view bug/, 'rethrown outside the emit');
});

test('tracked: cancelAll cancels every pending frame and timeout, and only those', () => {
  const base = new FakeClock();
  const c = tracked(base);
  const ran = [];
  c.frame(() => ran.push('frame'));
  c.timeout(() => ran.push('timeout'), 10);
  const done = c.timeout(() => ran.push('early'), 1);
  base.advance(1);
  assert.deepEqual(ran, ['early']);
  c.cancelTimeout(done); // already ran: harmless
  assert.equal(c.pending(), 2);
  c.cancelAll();
  assert.equal(c.pending(), 0);
  base.tick();
  base.advance(100);
  assert.deepEqual(ran, ['early']);
  assert.equal(base.pendingFrames + base.pendingTimeouts, 0);
});
