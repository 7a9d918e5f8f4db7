// Tests of www/dogfight/session.js, the playground without a DOM: the real core (the Node build
// of the wasm), a fake pool and a fake clock. `node --test tests/www/` (the wasm tests
// skip until `bash scripts/build-npm.sh` has built pkg/node).

import test from 'node:test';
import assert from 'node:assert/strict';

import { Session, outcomeText } from '../../www/dogfight/session.js';
import { statusText, shownOutcome } from '../../www/dogfight/views/status-view.js';
import { mixSeed } from '../../www/engine/pool.js';
import { toEngagementConfig } from '../../www/dogfight/setup/configs.js';
import { FakeClock, FakePool, nodeWasm, NEEDS_WASM, settle } from './fakes.mjs';

const wasm = nodeWasm();
const opts = { skip: NEEDS_WASM };
/** Hold against hold for three maneuvers: a draw at t = 3 s. */
const HOLDS = 'p1=hold&p2=hold&k=3&seed=2';
const EVENTS = ['setupchange', 'setuperrors', 'error', 'frames', 'time', 'rules', 'ghosts', 'highlight', 'editable', 'fit',
  'decision', 'cleared', 'outcome', 'change', 'playing', 'speed', 'replaystart', 'prompt', 'flew', 'score', 'studydone'];

function open(setup = HOLDS, poolOptions) {
  const clock = new FakeClock();
  const pool = new FakePool(wasm, poolOptions);
  const s = new Session({ wasm, pool, clock });
  const heard = [];
  for (const type of EVENTS) s.on(type, (d) => heard.push([type, d]));
  s.applySetupString(setup);
  const of = (type) => heard.filter(([t]) => t === type).map(([, d]) => d);
  return { s, pool, clock, heard, of };
}

/** Ticks the fake clock until `done()` or `n` frames, letting promises run between. */
async function until(clock, done, n = 500, ms = 100) {
  for (let i = 0; i < n && !done(); i++) {
    clock.tick(ms);
    await settle();
  }
  assert.ok(done(), 'the condition came true');
}

test('outcomeText says who won when, or that nobody did', () => {
  assert.equal(outcomeText('win1', 12.345, 70), 'Blue wins at 12.35 s');
  assert.equal(outcomeText('win2', 3, 70), 'Red wins at 3.00 s');
  assert.equal(outcomeText('draw', 70, 70), 'Draw: no win in 70 maneuvers');
  assert.equal(outcomeText('ongoing', 1, 70), null);
});

test('a setup string gives an engagement at its start; bad parts are listed and skipped', opts, () => {
  const { s, of } = open(`${HOLDS}&k=zero`);
  assert.deepEqual(s.hashErrors.map((e) => e.key), ['k']);
  assert.deepEqual(of('setuperrors').at(-1).errors.map((e) => e.key), ['k']);
  assert.equal(s.setup.p1, 'hold');
  assert.equal(s.setup.seed, 2);
  assert.match(of('setupchange').at(-1).text, /(^|&)p1=hold(&|$)/);
  assert.equal(s.engagement.state().maneuvers, 0);
  assert.equal(of('frames').at(-1).frames.length, 9, 'one frame: the start');
  assert.deepEqual(of('editable').at(-1), { editable: true });
  assert.deepEqual(of('rules').at(-1), { winSet: s.setup.winSet });
  assert.equal(statusText(s.status()), 't = 0.0 s · 0 maneuvers · ongoing');
  assert.deepEqual(s.applySetupString(HOLDS), [], 'a good string: nothing skipped');
  assert.deepEqual(of('setuperrors').at(-1).errors, []);
});

test('setSetup: a setup the core refuses is not used; one it accepts resets the engagement', opts, () => {
  const { s, of } = open();
  const before = s.engagement;
  assert.equal(s.setSetup({ ...s.setup, p1: 'no-such-tactic' }), false);
  assert.equal(of('setuperrors').at(-1).title, 'This setup cannot be used:');
  assert.match(of('setuperrors').at(-1).errors[0].message, /^p1: /);
  assert.equal(s.engagement, before, 'the engagement is kept');
  assert.equal(s.setSetup({ ...s.setup, seed: 5 }), true);
  assert.equal(s.setup.seed, 5);
  assert.notEqual(s.engagement, before);
  assert.deepEqual(of('setuperrors').at(-1).errors, []);
});

test('a step asks both sides at once through the pool, then flies exactly what the core flies', opts, async () => {
  const { s, pool, of } = open();
  assert.equal(await s.step(), true);
  const asks = pool.calls.filter((c) => c.type === 'decide');
  assert.deepEqual(asks.map((c) => [c.req.player, c.req.seed, c.group]), [
    [1, mixSeed(2, 0, 1), s.groups.game],
    [2, mixSeed(2, 0, 2), s.groups.game],
  ]);
  assert.deepEqual(s.moves, [['hold', 'hold']]);
  assert.deepEqual(of('decision').map((d) => [d.player, d.action, d.maneuver]), [[1, 'hold', 1], [2, 'hold', 1]]);
  assert.equal(s.lastDecision[0].tactic, 'hold');
  const direct = new wasm.Engagement(toEngagementConfig(s.setup));
  direct.step('hold', 'hold');
  assert.deepEqual(s.engagement.state(), direct.state(), 'the same state as the core stepped directly');
  assert.ok(s.frames.length > 9, 'the maneuver\'s frames follow the start');
  assert.equal(s.frames[s.frames.length - 9], 1, 'the last frame is at t = 1 s');
  direct.free();
});

test('the principal lines of the decisions become ghost tracks', opts, async () => {
  const report = { principalLine: [[0, 2], [1, 1]] };
  const { s, of } = open(HOLDS, { choose: () => ({ action: 'hold', report }) });
  await s.step();
  const ghosts = of('ghosts').at(-1).ghosts;
  assert.equal(ghosts.length, 2, 'one per side');
  assert.ok(ghosts.every((g) => g instanceof Float64Array && g.length > 9 && g.length % 9 === 0));
});

test('play flies to the outcome, shows it, says it and stops', opts, async () => {
  const { s, clock, of } = open();
  s.speed = 16;
  assert.deepEqual(of('speed').at(-1), { speed: 16 });
  s.play();
  assert.equal(s.isPlaying, true);
  await until(clock, () => !s.isPlaying);
  assert.deepEqual(of('outcome'), [{ outcome: 'draw', time: 3, maneuvers: 3 }]);
  assert.deepEqual(of('highlight').at(-1), { text: 'Draw: no win in 3 maneuvers' });
  assert.equal(statusText(s.status()), 't = 3.0 s · 3 maneuvers · Draw: no win in 3 maneuvers');
  assert.deepEqual(of('playing').map((p) => p.playing), [true, false]);
  assert.equal(await s.step(), false, 'nothing more to fly');
});

test('a reset drops the decisions in flight, even one answered after it', opts, async () => {
  const { s, pool, of } = open();
  pool.hold = true;
  const step = s.step();
  assert.equal(pool.held, 2);
  assert.equal(s.status().deciding, true);
  assert.match(statusText(s.status()), /deciding…$/);
  s.reset();
  assert.ok(pool.cancelled.includes(s.groups.game));
  assert.equal(await step, false);
  assert.deepEqual(s.moves, []);
  // A reply that races the cancel is dropped too.
  pool.cancel = () => {};
  const late = s.step();
  s.newEngagement();
  pool.release();
  assert.equal(await late, false);
  assert.deepEqual(s.moves, []);
  assert.equal(s.engagement.state().maneuvers, 0);
  assert.deepEqual(of('decision'), [], 'nothing decided for an engagement that is gone');
  assert.deepEqual(of('error'), [], 'and nothing went wrong');
});

test('a failing decision is reported, not thrown', opts, async () => {
  const { s, pool, of } = open();
  pool.decide = () => Promise.reject(new Error('worker lost'));
  assert.equal(await s.step(), false);
  assert.deepEqual(of('error'), [{ message: 'worker lost' }]);
});

test('a person flies blue: only red is asked, the key is the move, the game counts', opts, async () => {
  const { s, pool, clock, of } = open();
  s.setHumanSide(1);
  assert.equal(s.canFly, true);
  const step = s.step();
  await settle();
  assert.deepEqual(pool.calls.filter((c) => c.type === 'decide').map((c) => c.req.player), [2], 'the AI decides without the person');
  assert.deepEqual(of('prompt'), [{ mode: 'turn' }]);
  s.humanInput('left');
  assert.equal(await step, true);
  assert.deepEqual(s.moves, [['left', 'hold']]);
  assert.equal(s.lastDecision[0].tactic, 'human');
  // Idle, a key starts the next maneuver with itself as the move.
  s.humanInput('right');
  await until(clock, () => s.moves.length === 2, 20);
  assert.deepEqual(s.moves[1], ['right', 'hold']);
  s.humanInput('hold');
  await until(clock, () => s.moves.length === 3, 20);
  assert.deepEqual(of('score').at(-1), { you: 0, ai: 0, draws: 1 });
  assert.equal(s.canFly, false, 'no more maneuvers after the outcome');
});

test('dragging a start moves that aircraft at the start only; the setup is no longer a case', opts, async () => {
  const { s, of } = open('case=II&seed=4');
  assert.equal(s.setup.case, 'II');
  const other = s.engagement.state().aircraft[1];
  s.setStart(1, { x: -1.5, y: 0.5, heading: 0.25 });
  assert.equal(s.setup.case, null);
  assert.deepEqual(s.setup.start1, { x: -1.5, y: 0.5, heading: 0.25, bank: 0 });
  const [a1, a2] = s.engagement.state().aircraft;
  assert.deepEqual([a1.x, a1.y, a1.heading], [-1.5, 0.5, 0.25]);
  assert.deepEqual([a2.x, a2.y, a2.heading], [other.x, other.y, other.heading], 'the other aircraft stays');
  assert.equal(of('setupchange').at(-1).setup.case, null);
  await s.step();
  s.setStart(1, { x: 3, y: 3, heading: 0 });
  assert.equal(s.setup.start1.x, -1.5, 'after a maneuver the start is fixed');
});

test('a study game replays in the arena exactly as the study played it, to its end', opts, async () => {
  const { s, clock, of } = open();
  s.study.setChoice({ which: 'current', games: 2, seed: 7 });
  const study = await s.study.run();
  assert.equal(of('studydone').length, 1);
  await s.replay(study.config, 1);
  assert.deepEqual(s.replayed, { index: 1, outcome: 'draw', maneuvers: 3, text: 'Draw: no win in 3 maneuvers', config: study.config });
  assert.deepEqual([...s.frames], [...wasm.replayGame(study.config, 1).frames]);
  assert.deepEqual(of('replaystart'), [{ index: 1 }]);
  assert.deepEqual(of('editable').at(-1), { editable: false });
  assert.equal(s.isPlaying, true);
  assert.equal(await s.step(), false, 'a replay does not step');
  // No spoiler: the replay's outcome is known, but not shown before its end.
  assert.equal(shownOutcome(s.status()), 'ongoing');
  assert.match(statusText(s.status()), /^replay of study game 1 · t = 0\.0 s · ongoing$/);
  s.speed = 1000;
  await until(clock, () => !s.isPlaying);
  assert.deepEqual(of('highlight').at(-1), { text: 'Draw: no win in 3 maneuvers' });
  assert.equal(statusText(s.status()), 'replay of study game 1 · t = 3.0 s · Draw: no win in 3 maneuvers');
  assert.equal(shownOutcome(s.status()), 'draw');
  s.reset();
  assert.equal(s.replayed, null, 'a reset goes back to the setup');
});

test('destroy cancels the session\'s work, frees the engagement and goes quiet', opts, async () => {
  const { s, pool, clock, heard } = open();
  s.play();
  await settle();
  s.destroy();
  assert.equal(s.engagement, null);
  for (const g of Object.values(s.groups)) assert.ok(pool.cancelled.includes(g), g);
  const n = heard.length;
  for (let i = 0; i < 20; i++) {
    clock.tick(100);
    await settle();
  }
  assert.equal(heard.length, n, 'no event after destroy');
  assert.equal(clock.pendingFrames, 0);
});

test('a reset and destroy give the session\'s searches back to the workers, and its decisions and steps say whose they are', opts, async () => {
  const { s, pool } = open('p1=smcts-m&p2=hold&k=3&seed=2');
  const mine = [s.groups.game, s.groups.step];
  pool.reclaimed = [];
  assert.equal(s.request(1).owner, s.groups.game, 'decisions are the game group\'s');
  s.newEngagement();
  assert.deepEqual(pool.reclaimed, [mine], 'a reset reclaims');
  await s.trees.stepIteration(1, 0);
  assert.equal(pool.calls.at(-1).req.owner, s.groups.step, 'steps are the step group\'s');
  s.destroy();
  assert.deepEqual(pool.reclaimed, [mine, mine], 'destroy reclaims');
});

test('a search\'s progress is heard as searchprogress with its side; the decision keeps its position for opening a node', opts, async () => {
  const { s, pool } = open();
  const tree = { nodes: [{ parent: null, a1: 0, a2: 0, depth: 0, visits: 5, value: 0.5 }], treeNodes: 0, maxDepth: 0 };
  const nodeAsks = [];
  pool.decide = (req, { onProgress } = {}) => {
    onProgress?.({ iterations: 5, tree, elapsedMs: 2, workers: 1 });
    return Promise.resolve({ action: 'hold', report: null, elapsedMs: 2, workers: 1, tree });
  };
  pool.nodeDetail = (req) => { nodeAsks.push(req); return Promise.resolve({ path: req.path }); };
  const heard = [];
  s.on('searchprogress', (p) => heard.push(p));
  await s.step();
  assert.deepEqual(heard.map((p) => [p.player, p.iterations, p.tree === tree]), [[1, 5, true], [2, 5, true]]);
  assert.deepEqual(s.lastDecision[0].moves, [], 'decided at the start');
  const detail = await s.trees.nodeDetail(1, [[0, 2]]);
  assert.deepEqual(detail, { path: [[0, 2]] });
  assert.deepEqual(nodeAsks.map((r) => [r.player, r.moves.length, r.config === s.lastDecision[0].config]), [[1, 0, true]]);
});

test('the step mode: one traced iteration of the side\'s search at the current position, in the step group, from its first worker\'s seed', opts, async () => {
  const { s, pool } = open('p1=smcts-m%3Aiterations%3D2000&p2=hold&seed=3');
  assert.deepEqual(s.trees.stepState(1), { searches: true, why: null });
  assert.equal(s.trees.stepState(2).searches, false, 'hold does not search');
  const a = await s.trees.stepIteration(1, 0);
  const b = await s.trees.stepIteration(1, 1);
  assert.deepEqual([a.trace.iteration, b.trace.iteration], [1, 2]);
  assert.equal(b.tree.rootVisits - a.tree.rootVisits, 1);
  const asks = pool.calls.filter((c) => c.type === 'step');
  assert.deepEqual(asks.map((c) => c.group), [s.groups.step, s.groups.step]);
  assert.equal(asks[0].req.seed, mixSeed(s.request(1).seed, 0), 'the seed of the first worker of the next decision');
  assert.equal(asks[0].req.tactic, 'smcts-m:iterations=2000');
  // A search stepped from scratch again gives the same first iteration: the core's own.
  const again = await s.trees.stepIteration(1, 0);
  assert.deepEqual(again.trace, a.trace);
  // The playout's line is flown from the current position as the ghost track.
  const ghosts = [];
  s.on('ghosts', (g) => ghosts.push(g.ghosts.length));
  s.trees.showPlayout(a.trace.line);
  assert.deepEqual(ghosts, [1]);
  s.trees.stepEnd(1);
  assert.equal(pool.calls.at(-1).type, 'step-end');
  // A new engagement cancels the step group.
  s.reset();
  assert.ok(pool.cancelled.includes(s.groups.step));
});
