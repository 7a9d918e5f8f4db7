// Tests of www/dogfight/study-runner.js, a Monte Carlo study across the pool, on a fake core
// and a fake pool (no wasm needed, but for the core's own refusals): `node --test
// tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { StudyRunner, HISTORY, gamesWorth, estimateMs } from '../../www/dogfight/study-runner.js';
import { Cancelled } from '../../www/engine/pool.js';
import { readFileSync } from 'node:fs';

import { createSetupModel } from '../../www/dogfight/setup/setup.js';
import { cloneSetup, toStudyConfig } from '../../www/dogfight/setup/configs.js';
import { FakeClock, FakePool, nodeWasm, NEEDS_WASM } from './fakes.mjs';

// The engine's description is the JSON the wasm's describe() returns; these tests need
// only its cases, so they read the file and no tactic is ever parsed.
const DESCRIPTION = JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8'));
const model = createSetupModel(DESCRIPTION, { parseTactic: () => { throw new Error('no tactics here'); } });
const { presetSetup } = model;
const DEFAULT_SETUP = model.defaultSetup;

const OUTCOMES = ['win1', 'win2', 'draw'];

/** A core that plays nothing: game i ends as OUTCOMES[i % 3]; it refuses seed 13. */
const fakeCore = {
  checkStudy(config) {
    if (config.seed === 13) throw new Error('seed: 13 is refused (fake core)');
    return config.games;
  },
  runGames(config, from, to) {
    if (config.seed === 13) throw new Error('seed: 13 is refused (fake core)');
    return Array.from({ length: to - from }, (_, k) => ({ index: from + k, draw: (from + k) >> 1, swapped: (from + k) % 2 === 1, outcome: OUTCOMES[(from + k) % 3], winTime: 1, maneuvers: 2 }));
  },
  summarize(results) {
    const n = (o) => results.filter((r) => r.outcome === o).length;
    return { games: results.length, wins1: n('win1'), wins2: n('win2'), draws: n('draw'), pW1: 0, pW2: 0, pD: 0, ci: { pW1: [0, 0], pW2: [0, 0], pD: [0, 0] } };
  },
  studyCsv: (results) => `csv of ${results.length}`,
  describe: () => DESCRIPTION,
  // The paper's comparison is the core's: here only who asked with what.
  comparePaper: (config, summary, caseI) => (config.case ? { case: config.case, caseI, verdict: 'agrees' } : null),
};

function runner({ setup = cloneSetup(DEFAULT_SETUP) } = {}) {
  const clock = new FakeClock();
  const pool = new FakePool(fakeCore);
  const r = new StudyRunner({ pool, group: 'g:study', clock, wasm: () => fakeCore, setup: () => setup });
  const heard = [];
  for (const type of ['studychoice', 'studystart', 'studyprogress', 'studyfinished', 'studyresults', 'studydone', 'studycancelled', 'studyfailed', 'studyidle']) {
    r.on(type, (d) => heard.push([type, d]));
  }
  return { r, pool, clock, heard, setup };
}

test('a study of a paper case: its config, its events in order, the last study and history', async () => {
  const { r, pool, heard } = runner();
  r.setChoice({ which: 'II', games: '6', seed: 3 });
  const study = await r.run();
  assert.deepEqual(pool.calls.map((c) => [c.type, c.group]), [['study', 'g:study']]);
  assert.deepEqual(pool.calls[0].config, { case: 'II', games: 6, seed: 3, check: DEFAULT_SETUP.check });
  assert.deepEqual(heard.map(([t]) => t), ['studychoice', 'studystart', 'studyprogress', 'studyfinished', 'studyresults', 'studydone', 'studyidle']);
  assert.deepEqual(heard[1][1].caseName, null);
  assert.deepEqual(heard[2][1], { done: 6, games: 6, worth: 6, elapsedMs: 0 });
  assert.deepEqual(heard[3][1], { games: 6, wallSeconds: 0, workers: 2 });
  assert.equal(study.summary.games, 6);
  assert.equal(r.lastStudy, study);
  assert.deepEqual(r.history.map((h) => [h.label, h.games]), [['Case II', 6]]);
  assert.equal(r.running, null);
});

test('"the current setup" studies the setup itself, with the chosen seed', async () => {
  const { r, pool, setup } = runner({ setup: presetSetup('III', 8) });
  r.setChoice({ which: 'current', games: 4, seed: 21 });
  await r.run();
  assert.deepEqual(pool.calls[0].config, { ...toStudyConfig(setup, 4), seed: 21 });
  assert.equal(r.history[0].label, `${pool.calls[0].config.p1} vs ${pool.calls[0].config.p2}`);
});

test('a refused choice plays nothing: the core judges games and seed, and its message is shown', { skip: NEEDS_WASM }, async () => {
  const real = nodeWasm();
  const asked = [];
  // The fake core, but its verdict on a config (checkStudy) is the real core's.
  const core = {
    ...fakeCore,
    checkStudy(config) {
      asked.push(config);
      return real.checkStudy(config);
    },
  };
  const clock = new FakeClock();
  const pool = new FakePool(core);
  const r = new StudyRunner({ pool, group: 'g:study', clock, wasm: () => core, setup: () => cloneSetup(DEFAULT_SETUP) });
  const failed = [];
  r.on('studyfailed', ({ message }) => failed.push(message));
  for (const [games, seed] of [['0', '1'], ['5', '-1'], ['abc', '1'], ['5', '9007199254740992']]) {
    r.setChoice({ which: 'I', games, seed });
    assert.equal(await r.run(), null, `games ${games}, seed ${seed}`);
  }
  assert.equal(pool.calls.length, 0, 'nothing played');
  // Each choice went to the core as given (numbers as numbers, other text as text).
  assert.deepEqual(asked.map((c) => [c.games, c.seed]), [[0, 1], [5, -1], ['abc', 1], [5, 9007199254740992]]);
  assert.match(failed[0], /^games = 0 is not allowed: /);
  assert.match(failed[1], /^seed = -1 is not allowed: /);
  assert.match(failed[2], /^games: .*"abc"/);
  assert.match(failed[3], /^seed = 9007199254740992 is not allowed: /);
  // Whatever the core takes, the runner takes: more games than the page once allowed.
  const big = DESCRIPTION.study.find((f) => f.key === 'games').range.max;
  r.setChoice({ which: 'I', games: String(big), seed: '1' });
  pool.hold = true;
  const run = r.run();
  assert.equal(failed.length, 4, `no refusal of games = ${big}: ${failed[4]}`);
  r.cancel();
  await run;
});

test('a refusal of the core (a fake one here) is the study\'s failure', async () => {
  const { r, pool, heard } = runner();
  r.setChoice({ seed: '13' });
  assert.equal(await r.run(), null);
  assert.deepEqual(heard.filter(([t]) => t === 'studyfailed').map(([, d]) => d.message), ['seed: 13 is refused (fake core)']);
  assert.equal(pool.calls.length, 0);
  assert.equal(heard.some(([t]) => t === 'studystart'), false);
});

test('cancel: the run resolves null, says so and is idle again; a second run waits for none', async () => {
  const { r, pool, heard } = runner();
  pool.hold = true;
  const run = r.run(3);
  assert.equal(r.run(3), r.running, 'a run while one runs is that run');
  r.cancel();
  assert.equal(await run, null);
  assert.deepEqual(heard.slice(-2).map(([t]) => t), ['studycancelled', 'studyidle']);
  assert.equal(r.running, null);
  assert.equal(r.lastStudy, null);
  pool.hold = false;
  assert.equal((await r.run(3)).summary.games, 3, '`games` overrides the choice');
});

test('"Cases I-IV" plays the four cases into one history, the choice kept while it runs', async () => {
  const { r, pool } = runner();
  r.setChoice({ which: 'all', games: 6 });
  const run = r.run();
  r.follow(presetSetup('I'));
  assert.equal(r.choice.which, 'all', 'the choice does not follow the setup during a study');
  const last = await run;
  assert.deepEqual(pool.calls.map((c) => c.config.case), ['I', 'II', 'III', 'IV']);
  assert.deepEqual(r.history.map((h) => h.label), ['Case I', 'Case II', 'Case III', 'Case IV']);
  assert.equal(last.config.case, 'IV');
  assert.equal(r.running, null);
  r.follow(presetSetup('I'));
  assert.equal(r.choice.which, 'I', 'idle, it follows the setup\'s case');
  r.follow({ ...presetSetup('I'), case: null });
  assert.equal(r.choice.which, 'current');
});

test('"Cases I-IV" keeps each case\'s study, says when all four are in; a single study drops them', async () => {
  const { r } = runner();
  const sets = [];
  r.on('studyset', (d) => sets.push(d.cases.map((c) => c.config.case)));
  r.setChoice({ which: 'all', games: 4 });
  await r.run();
  assert.deepEqual(r.cases.map((c) => [c.config.case, c.results.length]), [['I', 4], ['II', 4], ['III', 4], ['IV', 4]]);
  assert.deepEqual(sets, [['I', 'II', 'III', 'IV']], 'one studyset, after the last case');
  assert.deepEqual(r.history.map((h) => h.caseName), ['I', 'II', 'III', 'IV'], 'each bar group knows its case');
  r.setChoice({ which: 'current', games: 2 });
  await r.run();
  assert.deepEqual(r.cases, [], 'a single study is not one of the four cases');
  assert.equal(r.history.at(-1).caseName, null);
  assert.equal(sets.length, 1);
});

test('history keeps the last studies; files are the last study\'s', async () => {
  const { r } = runner();
  assert.equal(r.file('json'), null);
  for (let i = 1; i <= HISTORY + 2; i++) await r.run(i);
  assert.equal(r.history.length, HISTORY);
  assert.deepEqual(r.history.map((h) => h.games), Array.from({ length: HISTORY }, (_, i) => i + 3));
  const json = r.file('json');
  assert.equal(json.name, `case-II-${HISTORY + 2}.json`);
  assert.deepEqual(Object.keys(JSON.parse(json.text)), ['config', 'summary', 'results']);
  assert.deepEqual(r.file('csv'), { name: `case-II-${HISTORY + 2}.csv`, type: 'text/csv', text: `csv of ${HISTORY + 2}` });
});

test('a study starts at the core\'s default number of games', () => {
  const { r } = runner();
  assert.equal(r.choice.games, String(DESCRIPTION.study.find((f) => f.key === 'games').default));
  const core = { ...fakeCore, describe: () => ({ ...DESCRIPTION, study: DESCRIPTION.study.map((f) => (f.key === 'games' ? { ...f, default: 40 } : f)) }) };
  const other = new StudyRunner({ pool: new FakePool(core), group: 'g', clock: new FakeClock(), wasm: () => core, setup: () => cloneSetup(DEFAULT_SETUP) });
  assert.equal(other.choice.games, '40');
});

test('a game in play counts as its share of kGame, and the estimate scales what was done to all games', () => {
  assert.equal(gamesWorth({ done: 3, inPlay: 35 }, 70), 3.5);
  assert.equal(gamesWorth({ done: 3 }, 70), 3);
  assert.equal(estimateMs({ worth: 0.5, games: 10, elapsedMs: 1000 }), 20_000);
  assert.ok(Number.isNaN(estimateMs({ worth: 0, games: 10, elapsedMs: 1000 })));
});

/** A pool whose studies report one slow maneuver of each of its two workers after 1 s
 * (the clock moved on), then finish unless cancelled. */
class SlowPool extends FakePool {
  constructor(core, clock) {
    super(core);
    this.clock = clock;
  }

  study(config, { group, onProgress } = {}) {
    this.calls.push({ type: 'study', config, group });
    return new Promise((resolve, reject) => {
      let stopped = false;
      this.stop = () => { stopped = true; reject(new Cancelled()); };
      setImmediate(() => {
        this.clock.t += 1000;
        // One worker's report first: the estimate waits for the other's.
        onProgress?.({ done: 0, games: config.games, inPlay: 1, reporting: 1, busy: 2 });
        if (stopped) return;
        onProgress?.({ done: 0, games: config.games, inPlay: 2, reporting: 2, busy: 2 });
        if (stopped) return;
        resolve(this.wasm.runGames(config, 0, config.games));
      });
    });
  }

  cancel(group) {
    super.cancel(group);
    this.stop?.();
  }
}

test('a study the first maneuvers estimate at over a minute stops and waits for a yes; confirm runs it, decline drops it', async () => {
  const clock = new FakeClock();
  const pool = new SlowPool(fakeCore, clock);
  const r = new StudyRunner({ pool, group: 'g:study', clock, wasm: () => fakeCore, setup: () => cloneSetup(DEFAULT_SETUP) });
  const heard = [];
  for (const type of ['studystart', 'studyprogress', 'studyconfirm', 'studycancelled', 'studyresults', 'studyidle']) r.on(type, (d) => heard.push([type, d]));
  r.setChoice({ which: 'II', games: '100', seed: 3 });
  assert.equal(await r.run(), null, 'nothing played to the end');
  const types = heard.map(([t]) => t);
  assert.deepEqual(types, ['studystart', 'studyprogress', 'studyprogress', 'studyconfirm'], 'asked, neither cancelled nor idle');
  // Two maneuvers of 70 in 1 s on two workers: 100 games of 70 maneuvers, 35 s each.
  const kGame = DESCRIPTION.presets.kGame;
  const want = (1000 * 100 * kGame) / 2;
  assert.deepEqual(heard[3][1], { estimateMs: want, workers: 2, kGame });
  assert.deepEqual(r.waiting, { estimateMs: want, workers: 2, kGame });
  assert.ok(pool.cancelled.includes('g:study'), 'its work was stopped while it waits');
  assert.ok(heard[1][1].worth > 0 && heard[1][1].done === 0, 'progress before the first game ends');

  heard.length = 0;
  const study = await r.confirm();
  assert.equal(study?.summary.games, 100, 'a yes runs the whole study');
  assert.deepEqual(heard.map(([t]) => t).filter((t) => t !== 'studyprogress'), ['studystart', 'studyresults', 'studyidle']);
  assert.equal(r.waiting, null);

  // Asked again, then declined: idle, nothing waits.
  heard.length = 0;
  await r.run();
  assert.ok(r.waiting);
  r.decline();
  assert.equal(r.waiting, null);
  assert.equal(heard.at(-1)[0], 'studyidle');
  // Another choice drops a question too.
  await r.run();
  assert.ok(r.waiting);
  r.setChoice({ games: '50' });
  assert.equal(r.waiting, null, 'a yes is for the study asked about');
  await r.run();
  assert.ok(r.waiting);
  // The same case, another setup (say, its seed): the question goes too.
  r.follow(presetSetup('II', 9));
  assert.equal(r.waiting, null, 'a new setup drops the question');
  // A short study is not asked about.
  heard.length = 0;
  r.setChoice({ games: '1' });
  assert.equal((await r.run())?.summary.games, 1);
  assert.ok(!heard.some(([t]) => t === 'studyconfirm'));
});

test('the paper\'s comparison of each case is the core\'s, Cases II and IV set against the run\'s Case I', async () => {
  const { r } = runner();
  r.setChoice({ which: 'all', games: 4 });
  await r.run();
  const byCase = Object.fromEntries(r.cases.map((c) => [c.config.case, c.paper]));
  assert.equal(byCase.I.caseI, null, 'Case I is set against nothing');
  for (const c of ['II', 'III', 'IV']) assert.equal(byCase[c].caseI, r.cases[0].summary, `Case ${c} gets the run's Case I`);
  r.setChoice({ which: 'current', games: 2 });
  const custom = await r.run();
  assert.equal(custom.paper, null, 'a custom setup has no comparison');
});

test('a script\'s run (ask: false) plays a long study without asking', async () => {
  const clock = new FakeClock();
  const pool = new SlowPool(fakeCore, clock);
  const r = new StudyRunner({ pool, group: 'g:study', clock, wasm: () => fakeCore, setup: () => cloneSetup(DEFAULT_SETUP) });
  const asked = [];
  r.on('studyconfirm', (d) => asked.push(d));
  r.setChoice({ which: 'II', games: '100', seed: 3 });
  assert.equal((await r.run(undefined, { ask: false }))?.summary.games, 100);
  assert.deepEqual(asked, []);
  assert.equal(await r.run(), null, 'a click is asked again');
  assert.equal(asked.length, 1);
});
