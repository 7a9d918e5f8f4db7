// Tests of www/dogfight/human.js, a person's maneuvers and score, on a fake clock:
// `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { HumanPlayer, REALTIME_MS } from '../../www/dogfight/human.js';
import { FakeClock } from './fakes.mjs';

function player(mode = 'turn') {
  const clock = new FakeClock();
  const h = new HumanPlayer({ clock });
  h.side = 1;
  h.mode = mode;
  const heard = [];
  for (const type of ['prompt', 'flew', 'chosen', 'score']) h.on(type, (d) => heard.push([type, d]));
  return { h, clock, heard };
}

test('turn by turn: the decision waits for the person, as a decision without a report', async () => {
  const { h, heard } = player('turn');
  assert.equal(h.input('left'), false, 'nothing waited for yet');
  const d = h.choose();
  assert.equal(h.waiting, true);
  assert.deepEqual(heard, [['prompt', { mode: 'turn' }]]);
  assert.equal(h.input('right'), true);
  assert.deepEqual(await d, { action: 'right', report: null, tactic: 'human', elapsedMs: 0, workers: 0 });
  assert.equal(h.waiting, false);
  assert.deepEqual(heard.at(-1), ['flew', { action: 'right' }]);
});

test('real time: no choice within the second is a hold, the last choice counts', async () => {
  const { h, clock, heard } = player('realtime');
  const first = h.choose();
  clock.advance(REALTIME_MS - 1);
  assert.equal(h.waiting, true, 'still waiting just before the second is up');
  clock.advance(1);
  assert.equal((await first).action, 'hold');
  const second = h.choose();
  h.input('left');
  h.input('right');
  assert.deepEqual(heard.filter(([t]) => t === 'chosen').slice(-2), [['chosen', { action: 'left' }], ['chosen', { action: 'right' }]]);
  assert.equal(h.waiting, true, 'in real time a key does not end the second');
  clock.advance(REALTIME_MS);
  assert.equal((await second).action, 'right');
  assert.equal(clock.pendingTimeouts, 0);
});

test('a maneuver given while idle starts the next decision (turn) or is its first choice (real time)', async () => {
  const turn = player('turn');
  turn.h.startWith('left');
  assert.equal((await turn.h.choose()).action, 'left', 'turn: decided at once');
  assert.equal(turn.heard.some(([t]) => t === 'prompt'), false, 'no prompt for a maneuver already given');
  const rt = player('realtime');
  rt.h.startWith('right');
  const d = rt.h.choose();
  rt.clock.advance(REALTIME_MS);
  assert.equal((await d).action, 'right');
});

test('cancel forgets the waited-for maneuver and its deadline', () => {
  const { h, clock } = player('realtime');
  h.startWith('left');
  h.cancel();
  let resolved = false;
  h.choose().then(() => { resolved = true; });
  h.cancel();
  assert.equal(h.waiting, false);
  assert.equal(clock.pendingTimeouts, 0, 'the deadline is gone');
  assert.equal(h.input('left'), false);
  return Promise.resolve().then(() => assert.equal(resolved, false, 'an abandoned decision never resolves'));
});

test('the score counts the games the person flew, from their side', () => {
  const { h, heard } = player();
  h.side = 2;
  h.record('win2');
  h.record('win1');
  h.record('draw');
  assert.deepEqual(h.score, { you: 1, ai: 1, draws: 1 });
  assert.deepEqual(heard.at(-1), ['score', { you: 1, ai: 1, draws: 1 }]);
  h.side = 0;
  h.record('win1');
  assert.deepEqual(h.score, { you: 1, ai: 1, draws: 1 }, 'a watched game does not count');
});
