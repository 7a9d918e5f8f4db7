// Tests of www/dogfight/play-loop.js, the play loop, on a fake clock and a fake flight:
// `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { PlayLoop } from '../../www/dogfight/play-loop.js';
import { FakeClock, settle } from './fakes.mjs';

/** A flight of `maneuvers` one-second maneuvers; each cycle waits for `release()` when `held`. */
function flight({ maneuvers = 3, held = false } = {}) {
  const f = {
    flown: 0,
    cycles: 0,
    epochNow: 0,
    errors: [],
    fail: null,
    waiting: null,
    end: () => f.flown,
    over: () => f.flown >= maneuvers,
    epoch: () => f.epochNow,
    failed: (err) => f.errors.push(err),
    cycle() {
      f.cycles += 1;
      if (f.fail) return Promise.reject(f.fail);
      const fly = () => { f.flown += 1; return true; };
      if (!held) return Promise.resolve(fly());
      return new Promise((resolve) => { f.waiting = () => resolve(fly()); });
    },
  };
  return f;
}

/** Ticks the clock `n` times, letting the loop's promises run between frames. */
async function run(clock, n, ms = 100) {
  for (let i = 0; i < n; i++) {
    clock.tick(ms);
    await settle();
  }
}

test('the shown time runs at speed toward the flown end, then the animation stops', async () => {
  const clock = new FakeClock();
  const f = flight();
  f.flown = 2;
  const loop = new PlayLoop({ clock, flight: f });
  const times = [];
  loop.on('time', ({ t, atEnd }) => times.push([Number(t.toFixed(6)), atEnd]));
  loop.speed = 2;
  loop.animate();
  clock.tick(0); // the first frame only starts the clock
  clock.tick(250);
  assert.deepEqual(times, [[0.5, false]], '250 ms at 2x is 0.5 s');
  for (let i = 0; i < 10; i++) clock.tick(250);
  assert.equal(loop.shown, 2, 'stops at the flown end');
  assert.deepEqual(times.at(-1), [2, true]);
  assert.equal(clock.pendingFrames, 0, 'not playing and at the end: no more frames');
  assert.equal(f.cycles, 0, 'animating alone flies nothing');
});

test('speed 1000 or more shows the end at once', () => {
  const clock = new FakeClock();
  const f = flight();
  f.flown = 12000;
  const loop = new PlayLoop({ clock, flight: f });
  loop.speed = 1000;
  loop.animate();
  clock.tick(0);
  clock.tick(1);
  assert.equal(loop.shown, 12000);
});

test('playing flies one maneuver ahead of what is shown, then stops at the outcome', async () => {
  const clock = new FakeClock();
  const f = flight({ maneuvers: 3 });
  const loop = new PlayLoop({ clock, flight: f });
  const playing = [];
  loop.on('playing', ({ playing: p }) => playing.push(p));
  loop.setPlaying(true);
  await settle();
  assert.equal(f.cycles, 1, 'the first maneuver at once');
  assert.equal(f.flown, 1);
  await run(clock, 3, 100);
  assert.equal(f.cycles, 1, 'no second maneuver while the first is still being shown');
  await run(clock, 30, 100);
  assert.equal(f.flown, 3, 'all three maneuvers');
  assert.equal(f.cycles, 3, 'no cycle after the outcome');
  assert.equal(loop.shown, 3);
  assert.equal(loop.playing, false, 'stops by itself once the end is shown');
  assert.deepEqual(playing, [true, false]);
});

test('a new epoch (a reset) ends the old loop; pausing stops asking for maneuvers', async () => {
  const clock = new FakeClock();
  const f = flight({ maneuvers: 50, held: true });
  const loop = new PlayLoop({ clock, flight: f });
  loop.setPlaying(true);
  await settle();
  assert.equal(f.cycles, 1);
  f.epochNow += 1;
  f.waiting();
  await run(clock, 30);
  assert.equal(f.cycles, 1, 'the old epoch asks for nothing more');
  assert.equal(loop.playing, true, 'a reset alone does not pause');
  loop.setPlaying(false);
  loop.setPlaying(true);
  await settle();
  assert.equal(f.cycles, 2, 'playing again starts a loop of the new epoch');
  loop.setPlaying(false);
  f.waiting();
  await run(clock, 30);
  assert.equal(f.cycles, 2, 'paused: nothing more is asked for');
});

test('a failing cycle is reported and ends the loop', async () => {
  const clock = new FakeClock();
  const f = flight();
  f.fail = new Error('pool down');
  const loop = new PlayLoop({ clock, flight: f });
  loop.setPlaying(true);
  await settle();
  assert.deepEqual(f.errors.map((e) => e.message), ['pool down']);
  await run(clock, 5);
  assert.equal(f.cycles, 1, 'no retry');
});

test('destroy stops playing and animating', async () => {
  const clock = new FakeClock();
  const f = flight({ maneuvers: 5 });
  const loop = new PlayLoop({ clock, flight: f });
  loop.setPlaying(true);
  await settle();
  loop.destroy();
  const cycles = f.cycles;
  await run(clock, 30);
  assert.equal(f.cycles, cycles);
  assert.equal(loop.playing, false);
  loop.setPlaying(true);
  assert.equal(loop.playing, false, 'a destroyed loop does not play again');
});
