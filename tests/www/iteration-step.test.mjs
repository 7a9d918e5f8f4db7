// Tests of the step mode's DOM-free part (www/dogfight/tree/iteration-step.js): the phases' order and
// timing per click, queued clicks, reset and errors, on a clock the test drives; the
// trace-to-text helpers on traces of the core's shape; and, when the Node build of the
// wasm is there, the same on the core's own traced iterations: `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import {
  PHASES, PHASE_MS, StepMode, backupRows, expansionText, namesOf, nodeName, pathOf, phaseAnnouncement,
  playoutRows, playoutSummary, scoreMeaning, selectionLines,
} from '../../www/dogfight/tree/iteration-step.js';
import { readFileSync } from 'node:fs';

import { Cancelled } from '../../www/engine/pool.js';
import { FakeClock, NEEDS_WASM, nodeWasm, settle } from './fakes.mjs';

const NAMES = [['left', 'hold', 'right'], ['left', 'hold', 'right']];
// The core's words for each policy, as its describe() gives them.
const POLICIES = JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8')).policies;

/** A trace of the core's shape: a two-level path whose last step expanded a node. */
function fakeTrace(iteration = 1) {
  return {
    iteration,
    selection: [
      { depth: 0, visits: 9, actions: [2, 0], untried: false, scores: [[0.71, 0.8, 0.83], [null, 0.5, 0.6]], probabilities: [1, 0.5] },
      { depth: 1, visits: 1, actions: [1, 1], untried: true, scores: [[], []], probabilities: [1, 1] },
    ],
    expansion: { actions: [1, 1], depth: 2, terminal: false },
    unexpanded: null,
    playout: { actions: [[0, 1], [2, 2]], rewards: [[0.1, -0.1], [0.2, -0.2], [0.4, -0.4]], horizon: 10, terminalAt: null, discounted: [0.5, -0.5], value: [0.6, 0.4] },
    backup: [
      { depth: 1, visits: 2, players: [{ action: 1, visitsBefore: 0, meanBefore: 0, visitsAfter: 1, meanAfter: 0.6 }, { action: 1, visitsBefore: 0, meanBefore: 0, visitsAfter: 1, meanAfter: 0.4 }] },
      { depth: 0, visits: 10, players: [{ action: 2, visitsBefore: 3, meanBefore: 0.5, visitsAfter: 4, meanAfter: 0.525 }, { action: 0, visitsBefore: 3, meanBefore: 0.5, visitsAfter: 4, meanAfter: 0.475 }] },
    ],
    line: [[2, 0], [1, 1], [0, 1], [2, 2]],
  };
}

/** A step source answering each request with the next iteration (or as `answer` says),
 * recording the `done` it was asked with; `hold` keeps the answers until `release()`. */
function fakeSource({ hold = false, answer } = {}) {
  const s = {
    asked: [],
    ended: 0,
    held: [],
    stepIteration(player, done) {
      s.asked.push({ player, done });
      const work = () => (answer ? answer(done) : { trace: fakeTrace(done + 1), tree: { rootVisits: done + 1, treeNodes: done + 1, nodes: [] }, report: { policy: 'ucb1' } });
      if (!hold) return Promise.resolve().then(work);
      return new Promise((resolve, reject) => s.held.push({ resolve: () => resolve(work()), reject }));
    },
    stepEnd() { s.ended += 1; },
    release() { for (const h of s.held.splice(0)) h.resolve(); },
  };
  return s;
}

/** Every phase the mode shows, with its iteration. */
function record(mode) {
  const seen = [];
  mode.on('phase', ({ phase, iteration }) => seen.push(`${iteration}:${phase}`));
  return seen;
}

test('the phases are Algorithm 1\'s, in its order', () => {
  assert.deepEqual([...PHASES], ['selection', 'expansion', 'playout', 'backup']);
});

test('one click: one iteration, its four phases one after the other, PHASE_MS apart', async () => {
  const clock = new FakeClock();
  const source = fakeSource();
  const mode = new StepMode({ player: 1, source, clock });
  const seen = record(mode);
  mode.click();
  await settle();
  assert.deepEqual(source.asked, [{ player: 1, done: 0 }]);
  assert.deepEqual(seen, ['1:selection']);
  assert.equal(mode.playing, true);
  clock.advance(PHASE_MS - 1);
  assert.deepEqual(seen, ['1:selection'], 'not before its time');
  clock.advance(1);
  assert.deepEqual(seen, ['1:selection', '1:expansion']);
  clock.advance(2 * PHASE_MS);
  assert.deepEqual(seen, ['1:selection', '1:expansion', '1:playout', '1:backup']);
  assert.equal(mode.playing, false);
  clock.advance(10 * PHASE_MS);
  assert.equal(seen.length, 4, 'nothing after the backup');
  assert.equal(mode.iteration, 1);
});

test('a click while the phases play shows the rest at once, in order, then runs the next iteration', async () => {
  const clock = new FakeClock();
  const source = fakeSource();
  const mode = new StepMode({ player: 2, source, clock });
  const seen = record(mode);
  mode.click();
  await settle();
  clock.advance(PHASE_MS); // at the expansion
  mode.click();
  assert.deepEqual(seen, ['1:selection', '1:expansion', '1:playout', '1:backup'], 'the first iteration finished at once');
  await settle();
  assert.deepEqual(seen.slice(4), ['2:selection']);
  assert.deepEqual(source.asked.map((a) => a.done), [0, 1], 'each request from the count seen so far');
});

test('clicks while an iteration is on its way are queued: one iteration each, every one through all four phases', async () => {
  const clock = new FakeClock();
  const source = fakeSource({ hold: true });
  const mode = new StepMode({ player: 1, source, clock });
  const seen = record(mode);
  for (let k = 0; k < 4; k++) mode.click();
  assert.equal(source.asked.length, 1, 'one request at a time');
  assert.equal(mode.pending, 3);
  for (let k = 0; k < 4; k++) {
    source.release();
    await settle();
  }
  clock.advance(3 * PHASE_MS);
  assert.deepEqual(source.asked.map((a) => a.done), [0, 1, 2, 3]);
  const expected = [1, 2, 3, 4].flatMap((i) => PHASES.map((p) => `${i}:${p}`));
  assert.deepEqual(seen, expected);
  assert.equal(mode.iteration, 4);
});

test('reduced motion: the four phases at once, ending on the backup', async () => {
  const clock = new FakeClock();
  const mode = new StepMode({ player: 1, source: fakeSource(), clock, reduced: () => true });
  const seen = record(mode);
  mode.click();
  await settle();
  assert.deepEqual(seen, PHASES.map((p) => `1:${p}`));
  assert.equal(mode.playing, false);
  assert.equal(clock.pendingTimeouts, 0);
});

test('show(phase) goes back to a phase and stops the sequence there', async () => {
  const clock = new FakeClock();
  const mode = new StepMode({ player: 1, source: fakeSource(), clock });
  const seen = record(mode);
  mode.show('playout');
  assert.deepEqual(seen, [], 'nothing to show before an iteration');
  mode.click();
  await settle();
  mode.show('selection');
  clock.advance(10 * PHASE_MS);
  assert.deepEqual(seen, ['1:selection', '1:selection']);
  mode.show('backup');
  mode.show('expansion');
  assert.equal(mode.phase, 'expansion');
});

test('reset drops the search: a late answer is ignored, the worker is told, counting starts at 0', async () => {
  const clock = new FakeClock();
  const source = fakeSource({ hold: true });
  const mode = new StepMode({ player: 1, source, clock });
  const seen = record(mode);
  let resets = 0;
  mode.on('reset', () => { resets += 1; });
  mode.click();
  mode.reset();
  source.release();
  await settle();
  assert.deepEqual(seen, [], 'the answer of the old search is not shown');
  assert.equal(source.ended, 1);
  assert.equal(resets, 1);
  assert.equal(mode.iteration, 0);
  source.hold = false;
  const s2 = fakeSource();
  mode.source = s2;
  mode.click();
  await settle();
  assert.deepEqual(s2.asked, [{ player: 1, done: 0 }]);
  // A reset of a mode that never stepped has nothing to free.
  const idle = new StepMode({ player: 1, source: fakeSource(), clock });
  idle.reset();
  assert.equal(idle.source.ended, 0);
});

test('a failed iteration is reported and drops the queued clicks; a cancelled one is silent', async () => {
  const clock = new FakeClock();
  const errors = [];
  const failing = new StepMode({ player: 1, source: { stepIteration: () => Promise.reject(new Error('the root is a terminal state')), stepEnd() {} }, clock });
  failing.on('error', ({ message }) => errors.push(message));
  failing.click();
  failing.click();
  await settle();
  assert.deepEqual(errors, ['the root is a terminal state']);
  assert.equal(failing.pending, 0);
  assert.equal(failing.busy, false);
  const cancelled = new StepMode({ player: 1, source: { stepIteration: () => Promise.reject(new Cancelled()), stepEnd() {} }, clock });
  cancelled.on('error', ({ message }) => errors.push(message));
  cancelled.click();
  await settle();
  assert.equal(errors.length, 1);
});

test('selection: each level\'s node, visits and both choices with the scores and the rule', () => {
  const lines = selectionLines(fakeTrace(), { names: NAMES, policy: 'ucb1', policies: POLICIES });
  assert.equal(lines.length, 2);
  assert.equal(lines[0].node, 'the root');
  assert.equal(lines[0].visits, '9');
  assert.match(lines[0].choices[0], /^Blue chose right: the highest index; UCB index .*left 0\.710, hold 0\.800, right 0\.830$/);
  assert.match(lines[0].choices[1], /^Red chose left: the highest index \(chance of this choice: 0\.500\);/);
  assert.match(lines[0].choices[1], /left \u221e \(untried, goes first\)/);
  assert.equal(lines[1].node, 'R/L');
  assert.equal(lines[1].untried, true);
  assert.deepEqual(lines[1].choices, ['Blue hold', 'Red hold']);
  assert.equal(scoreMeaning('rm', POLICIES).random, true);
  assert.equal(scoreMeaning('rm').rule, 'the policy\u2019s choice', 'no words of its own');
  assert.match(selectionLines(fakeTrace(), { names: NAMES, policy: 'exp3', policies: POLICIES })[0].choices[0], /drawn at random with these probabilities; probability: /);
});

test('expansion: the new node, the budget, or a terminal path', () => {
  const t = fakeTrace();
  assert.match(expansionText(t, NAMES), /^New node H\/H at depth 2: blue hold, red hold\. The playout starts from it\.$/);
  assert.match(expansionText({ ...t, expansion: { ...t.expansion, terminal: true } }, NAMES), /terminal state/);
  assert.match(expansionText({ ...t, expansion: null, unexpanded: [0, 2] }, NAMES), /M_tree .* L\/R without a node/);
  assert.match(expansionText({ ...t, expansion: null, unexpanded: null }, NAMES), /ended at a terminal state/);
});

test('playout: a row per state with gamma^k and the maneuver flown next; the sums in words', () => {
  const rows = playoutRows(fakeTrace(), NAMES, 0.8);
  assert.deepEqual(rows.map((r) => r.k), ['0', '1', '2']);
  assert.deepEqual(rows.map((r) => r.weight), ['1.000', '0.800', '0.640']);
  assert.deepEqual(rows.map((r) => r.flown), ['L/H', 'R/R', '\u2013']);
  assert.equal(rows[2].red, '-0.400');
  assert.equal(playoutRows(fakeTrace(), NAMES)[1].weight, '\u2013', 'no gamma, no weight');
  const text = playoutSummary(fakeTrace());
  assert.match(text, /K_sim = 10: 2 maneuvers flown/);
  assert.match(text, /blue 0\.500, red -0\.500/);
  assert.match(text, /values backed up: blue 0\.600, red 0\.400/);
  const t = fakeTrace();
  t.playout.terminalAt = 2;
  assert.match(playoutSummary(t), /terminal state was reached at k = 2/);
});

test('backup: each node of the path, deepest first, with each player\'s marginal before and after', () => {
  const rows = backupRows(fakeTrace(), NAMES);
  assert.deepEqual(rows.map((r) => r.node), ['R/L', 'the root']);
  assert.equal(rows[1].visits, '9 \u2192 10');
  assert.deepEqual(rows[1].players[0], { colour: 'Blue', maneuver: 'right', visits: '3 \u2192 4', mean: '0.500 \u2192 0.525 (+0.025)' });
  assert.equal(rows[1].players[1].mean, '0.500 \u2192 0.475 (\u22120.025)');
});

test('paths, names and announcements', () => {
  assert.deepEqual(pathOf(fakeTrace()), [[2, 0], [1, 1]]);
  assert.equal(nodeName([], NAMES), 'the root');
  assert.deepEqual(namesOf(null), NAMES);
  assert.deepEqual(namesOf({ players: [{ actions: ['a', 'b'] }, { actions: [] }] }), [['a', 'b'], NAMES[1]]);
  const t = fakeTrace(7);
  assert.equal(phaseAnnouncement('selection', t, { names: NAMES }), 'Iteration 7, selection: path R/L, H/H.');
  assert.equal(phaseAnnouncement('expansion', t, { names: NAMES }), 'Iteration 7, expansion: new node at depth 2.');
  assert.equal(phaseAnnouncement('playout', t, { names: NAMES }), 'Iteration 7, playout: 2 maneuvers flown, value 0.600 for blue.');
  assert.equal(phaseAnnouncement('backup', t, { names: NAMES, rootVisits: 10 }), 'Iteration 7, backup: 2 nodes updated; the root has 10 visits.');
});

test('on the core\'s own traced iterations: four clicks, four iterations, the root one visit more each', { skip: NEEDS_WASM }, async () => {
  const wasm = nodeWasm();
  const e = new wasm.Engagement({ seed: 3 });
  const search = new wasm.Search(e, 1, 'smcts-m:iterations=2000', 11);
  const source = {
    stepIteration: async (player, done) => {
      assert.equal(done, Number(search.report().iterations), 'asked from the count the search is at');
      return { trace: search.iterateTraced(), tree: search.treeSnapshot(), report: search.report() };
    },
    stepEnd() {},
  };
  const clock = new FakeClock();
  const mode = new StepMode({ player: 1, source, clock });
  const seen = record(mode);
  const visits = [];
  mode.on('iteration', ({ tree }) => visits.push(tree.rootVisits));
  for (let k = 0; k < 4; k++) {
    mode.click();
    await settle();
    await settle();
  }
  clock.advance(3 * PHASE_MS);
  assert.deepEqual(seen, [1, 2, 3, 4].flatMap((i) => PHASES.map((p) => `${i}:${p}`)));
  assert.deepEqual(visits.slice(1).map((v, k) => v - visits[k]), [1, 1, 1], `root visits ${visits}`);
  // The helpers read the core's fields: every level and node has its words.
  const t = mode.trace;
  const lines = selectionLines(t, { names: namesOf(mode.report), policy: mode.report.policy, policies: POLICIES });
  assert.equal(lines.length, t.selection.length);
  const rows = backupRows(t, namesOf(mode.report));
  assert.ok(rows.length >= 1 && rows.at(-1).node === 'the root', JSON.stringify(rows));
  for (const r of rows) for (const p of r.players) assert.match(p.mean, /^\d\.\d{3} \u2192 \d\.\d{3} \([+\u2212]\d\.\d{3}\)$/);
  assert.equal(playoutRows(t, namesOf(mode.report)).length, t.playout.rewards.length);
  assert.doesNotMatch(playoutSummary(t) + expansionText(t, namesOf(mode.report)), /undefined|NaN/);
  search.free();
  e.free();
});
