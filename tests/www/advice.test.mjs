// Tests of www/dogfight/advice.js, what a search would have flown in the person's place: the
// real core (the Node build of the wasm), a fake pool and a fake clock.

import test from 'node:test';
import assert from 'node:assert/strict';

import { Session } from '../../www/dogfight/session.js';
import { Advisor, adviceTactic } from '../../www/dogfight/advice.js';
import { FakeClock, FakePool, nodeWasm, NEEDS_WASM, settle } from './fakes.mjs';

const wasm = nodeWasm();
const opts = { skip: NEEDS_WASM };
/** Far apart, both north: nothing is won in a few maneuvers. */
const FAR = 's1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0&p2=mg&k=5&seed=4';

function open(setup = FAR) {
  const clock = new FakeClock();
  const pool = new FakePool(wasm);
  const s = new Session({ wasm, pool, clock });
  s.applySetupString(setup);
  s.setHumanSide(1);
  const advisor = new Advisor(s);
  const heard = [];
  advisor.on('advice', (a) => heard.push(a));
  advisor.on('adviceclear', () => heard.push(null));
  return { s, pool, clock, advisor, heard };
}

async function until(clock, done, n = 200) {
  for (let i = 0; i < n && !done(); i++) {
    clock.tick(100);
    await settle();
  }
  assert.ok(done(), 'the condition came true');
}

const adviceCalls = (pool) => pool.calls.filter((c) => c.group?.endsWith(':advice'));

test('the advising search: the opponent\'s when it searches, else the paper\'s SMCTS-M', opts, () => {
  const { s } = open();
  assert.deepEqual(adviceTactic(wasm, s.setup, 1), { tactic: 'smcts-m', label: 'SMCTS-M', opponents: false });
  const setup = { ...s.setup, p1: 'smcts-g:time-ms=50' };
  assert.deepEqual(adviceTactic(wasm, setup, 2), { tactic: 'smcts-g:time-ms=50', label: 'SMCTS-G', opponents: true });
});

test('after a move: the search from the same position, its choice and its values of yours and its best', opts, async () => {
  const { s, pool, clock, advisor } = open();
  s.humanInput('left');
  await until(clock, () => advisor.current?.state === 'done');
  const [call] = adviceCalls(pool);
  assert.deepEqual([call.req.player, call.req.tactic, call.req.moves], [1, 'smcts-m', []], 'asked for blue before its first step');
  const a = /** @type {import('../../www/dogfight/advice.js').Advice} */ (advisor.current);
  assert.equal(a.yours, 'left');
  assert.equal(a.maneuver, 1);
  assert.ok(['left', 'hold', 'right'].includes(/** @type {string} */ (a.choice)));
  // The values are the report's marginal means, as the same search gives them.
  const report = (await new FakePool(wasm).run(call.req)).report;
  const { actions, mean } = report.players[0];
  assert.equal(a.value, mean[actions.indexOf('left')]);
  assert.equal(a.best, Math.max(...mean.filter((_, k) => report.players[0].visits[k] > 0)));
  s.humanInput('right');
  await until(clock, () => advisor.current?.maneuver === 2 && advisor.current.state === 'done');
  assert.deepEqual(adviceCalls(pool)[1].req.moves, [s.moves[0]], 'the second advice starts after the first maneuver');
});

test('the next decision cancels advice still running; so does a reset', opts, async () => {
  const { s, pool, clock, advisor, heard } = open();
  pool.hold = true; // every answer waits for release()
  s.humanInput('left');
  await settle();
  pool.release(); // red's decision: the step
  await until(clock, () => s.moves.length === 1 && advisor.current?.state === 'thinking' && pool.held === 1);
  assert.equal(adviceCalls(pool).length, 1, 'asked once the step is over');
  const group = adviceCalls(pool)[0].group;
  s.humanInput('hold');
  await settle();
  assert.equal(advisor.current?.state, 'skipped', 'the game goes first');
  assert.ok(pool.cancelled.includes(group), 'the advice was cancelled in the pool');
  pool.release(); // red's second decision
  await until(clock, () => s.moves.length === 2 && advisor.current?.state === 'thinking' && advisor.current.maneuver === 2);
  const n = heard.length;
  s.reset();
  assert.equal(advisor.current, null);
  assert.equal(heard[n], null, 'the reset clears the advice');
  pool.release();
  await until(clock, () => true, 5);
  assert.equal(advisor.current, null, 'no late answer comes back');
  advisor.destroy();
  s.destroy();
});

test('the advice never calls two maneuvers with the same shown value better and worse', async () => {
  const { adviceText } = await import('../../www/dogfight/views/human-view.js');
  const base = { state: 'done', maneuver: 3, tactic: 'smcts-m', label: 'SMCTS-M', opponents: false };
  // Equal to the shown two decimals: as good as, not "0.00 below".
  const tie = adviceText({ ...base, yours: 'left', choice: 'right', value: 0.503, chosenValue: 0.5049, best: 0.5049, bestAction: 'right' });
  assert.doesNotMatch(tie, /0\.00 below|below/, tie);
  assert.match(tie, /would have flown right \(q = 0\.50, as good as your left\)/, tie);
  assert.match(tie, /your left: q = 0\.50, as good as its best \(right, q = 0\.50\)/, tie);
  // A gap is the gap between the values shown: 0.51 - 0.50, not 0.503 - 0.498.
  const gap = adviceText({ ...base, yours: 'hold', choice: 'right', value: 0.4984, chosenValue: 0.5051, best: 0.5051, bestAction: 'right' });
  assert.match(gap, /your hold: q = 0\.50, 0\.01 below its best \(right, q = 0\.51\)/, gap);
  assert.match(gap, /would have flown right \(q = 0\.51\)\./, gap);
  // Yours the best: said so, whatever the search's own choice.
  const own = adviceText({ ...base, yours: 'hold', choice: 'hold', value: 0.7, chosenValue: 0.7, best: 0.7, bestAction: 'hold' });
  assert.equal(own, "In your place SMCTS-M (the paper's search; your opponent does not search) would also have flown hold. Its marginal mean of your hold: q = 0.70, the best of the three.");
});
