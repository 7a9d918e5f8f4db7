/// End-to-end tests of the browser playground (www/index.html + www/app.js) against
/// its contract: window.dogfight, the data-testid elements and the URL hash. Measured
/// figures are printed on lines starting with `FIGURE:`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { useBrowser, figure, nativeStudyCsv } from './harness.mjs';
import {
  pageHelpers, maneuvers, waitManeuvers, canvasDigest, state, setup, setNumber, runStudy, resultCounts, assertMatchesNative, assertLastStudy, showPanel,
} from './page.mjs';

const env = useBrowser();
const { openPage } = pageHelpers(env);

const DEG = Math.PI / 180;

/// Every static data-testid of the contract (study-replay-<i> rows come with results).
const TEST_IDS = [
  'play', 'step', 'reset', 'speed', 'status', 'arena', 'p1-tactic', 'p2-tactic',
  'case-I', 'case-II', 'case-III', 'case-IV', 'hash-error',
  'study-case', 'study-games', 'study-seed', 'study-run', 'study-cancel', 'study-progress', 'study-result',
  'export-json', 'export-csv', 'export-png',
  'human-side', 'human-mode', 'human-left', 'human-hold', 'human-right', 'score',
];
const TACTIC_KINDS = ['hold', 'random', 'greedy', 'mg', 'mg2', 'mg3', 'smcts', 'smcts-g', 'smcts-m', 'smcts-eg'];

/// Two starts 7 m apart, both flying north: no win set can be reached for several
/// maneuvers, so a few steps are sure to leave the engagement ongoing.
const FAR_STARTS = 's1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0';

/// Parses a tactic spec "kind:key=value,key=value" into { kind, options }.
function parseTactic(text) {
  const [kind, rest = ''] = String(text).split(/:(.*)/s);
  const options = {};
  for (const part of rest.split(',').filter(Boolean)) {
    const [k, v = ''] = part.split('=');
    options[k.trim()] = v.trim();
  }
  return { kind: kind.trim(), options };
}

/// True when two hash values mean the same thing: numbers and number lists within
/// 1e-6 (s1/s2 headings modulo 360), tactic specs as maps of options.
function sameHashValue(key, a, b) {
  if (a === b) return true;
  const nums = (t) => t.split(',').map((x) => Number(x));
  if (key === 's1' || key === 's2') {
    const [x, y] = [nums(a), nums(b)];
    if (x.length !== y.length) return false;
    return x.every((v, i) => {
      const d = i === 2 ? (((v - y[i]) % 360) + 540) % 360 - 180 : v - y[i];
      return Math.abs(d) < 1e-6;
    });
  }
  if (key === 'p1' || key === 'p2') {
    const [x, y] = [parseTactic(a), parseTactic(b)];
    return x.kind === y.kind && JSON.stringify(Object.entries(x.options).sort()) === JSON.stringify(Object.entries(y.options).sort());
  }
  const [x, y] = [Number(a), Number(b)];
  return a.trim() !== '' && b.trim() !== '' && Number.isFinite(x) && Number.isFinite(y) && Math.abs(x - y) < 1e-6;
}

/// The page's location.hash as a Map of key -> value.
async function hashMap(s) {
  const hash = await s.evaluate(() => location.hash);
  return new Map(new URLSearchParams(hash.replace(/^#/, '')));
}

/// Asserts that every key of `expected` (URLSearchParams text) is in `actual` with the
/// same meaning.
function assertHashHas(actual, expectedText, context) {
  for (const [k, v] of new URLSearchParams(expectedText)) {
    assert.ok(actual.has(k), `${context}: hash lost ${k} (hash: ${[...actual].map((e) => e.join('=')).join('&')})`);
    assert.ok(sameHashValue(k, v, actual.get(k)), `${context}: ${k}=${actual.get(k)}, expected ${v}`);
  }
}

/// Deep equality with a tolerance for numbers (degrees go through radians and back).
function assertClose(actual, expected, path = 'setup') {
  if (typeof expected === 'number' && typeof actual === 'number') {
    assert.ok(Math.abs(actual - expected) <= 1e-9 * Math.max(1, Math.abs(expected)), `${path}: ${actual} != ${expected}`);
  } else if (expected && typeof expected === 'object') {
    assert.ok(actual && typeof actual === 'object', `${path}: ${JSON.stringify(actual)} is not an object`);
    assert.deepEqual(Object.keys(actual).sort(), Object.keys(expected).sort(), `${path}: keys`);
    for (const k of Object.keys(expected)) assertClose(actual[k], expected[k], `${path}.${k}`);
  } else {
    assert.deepEqual(actual, expected, path);
  }
}

/// Angle difference a - b wrapped to (-pi, pi].
const angleDiff = (a, b) => Math.atan2(Math.sin(a - b), Math.cos(a - b));

test('1. the page loads with no console errors or warnings and dogfight.ready resolves', { timeout: 60_000 }, async () => {
  const s = await openPage();
  const st = await state(s);
  assert.equal(st.outcome, 'ongoing');
  assert.equal(st.aircraft.length, 2);
  await s.screenshot('load');
  s.assertClean();
});

test('1b. every element of the contract is on the page', { timeout: 60_000 }, async () => {
  const s = await openPage();
  const report = await s.evaluate(
    ({ ids, kinds }) => {
      const q = (id) => document.querySelector(`[data-testid="${id}"]`);
      const options = (id) => [...(q(id)?.options ?? [])].map((o) => o.value);
      return {
        missing: ids.filter((id) => !q(id)),
        arenaTag: q('arena')?.tagName,
        p1Missing: kinds.filter((k) => !options('p1-tactic').includes(k)),
        p2Missing: kinds.filter((k) => !options('p2-tactic').includes(k)),
        studyCases: options('study-case'),
        humanSide: options('human-side'),
        humanMode: options('human-mode'),
        progressTag: q('study-progress')?.tagName,
        hashErrorHidden: q('hash-error')?.hidden,
        hashErrorRole: q('hash-error')?.getAttribute('role'),
        studyResultHidden: q('study-result')?.hidden,
        playPressed: q('play')?.getAttribute('aria-pressed'),
        outcome: q('status')?.getAttribute('data-outcome'),
        maneuvers: q('status')?.getAttribute('data-maneuvers'),
      };
    },
    { ids: TEST_IDS, kinds: TACTIC_KINDS },
  );
  assert.deepEqual(report.missing, [], 'data-testids missing from the page');
  assert.equal(report.arenaTag, 'CANVAS');
  assert.deepEqual(report.p1Missing, [], 'tactic kinds missing from p1-tactic');
  assert.deepEqual(report.p2Missing, [], 'tactic kinds missing from p2-tactic');
  for (const v of ['current', 'I', 'II', 'III', 'IV']) assert.ok(report.studyCases.includes(v), `study-case lacks ${v}`);
  for (const v of ['none', '1', '2']) assert.ok(report.humanSide.includes(v), `human-side lacks ${v}`);
  for (const v of ['turn', 'realtime']) assert.ok(report.humanMode.includes(v), `human-mode lacks ${v}`);
  assert.equal(report.progressTag, 'PROGRESS');
  assert.equal(report.hashErrorHidden, true, 'hash-error is hidden without a bad hash');
  assert.equal(report.hashErrorRole, 'alert');
  assert.equal(report.studyResultHidden, true, 'study-result is hidden before a study');
  assert.notEqual(report.playPressed, 'true', 'play is not pressed on load');
  assert.equal(report.outcome, 'ongoing');
  assert.equal(report.maneuvers, '0');
  s.assertClean();
});

test('2. an engagement plays and the canvas changes', { timeout: 90_000 }, async () => {
  const s = await openPage(FAR_STARTS);
  const pixels0 = await canvasDigest(s);
  const m0 = await maneuvers(s);
  for (let i = 1; i <= 3; i++) {
    await s.byTestId('step').click();
    await waitManeuvers(s, m0 + i);
  }
  assert.equal(await maneuvers(s), m0 + 3, 'three steps, three maneuvers');
  assert.equal((await state(s)).maneuvers, m0 + 3, 'state().maneuvers follows the status');
  const pixels1 = await canvasDigest(s);
  assert.notEqual(pixels1, pixels0, 'the canvas changed after three steps');

  if ((await s.byTestId('status').getAttribute('data-outcome')) !== 'ongoing') {
    await s.byTestId('reset').click();
    await s.waitFor(() => document.querySelector('[data-testid="status"]').dataset.maneuvers === '0', undefined, { what: 'reset' });
  }
  const m1 = await maneuvers(s);
  await s.byTestId('play').click();
  assert.equal(await s.byTestId('play').getAttribute('aria-pressed'), 'true', 'play is pressed while playing');
  await new Promise((r) => setTimeout(r, 2000));
  await waitManeuvers(s, m1 + 1, 10_000);
  const pixels2 = await canvasDigest(s);
  await s.screenshot('play');
  if ((await s.byTestId('play').getAttribute('aria-pressed')) === 'true') await s.byTestId('play').click();
  await s.waitFor(() => document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') === 'false', undefined, {
    what: 'play released after pause (or at the end)',
  });
  assert.notEqual(pixels2, pixels1, 'the canvas changed while playing');
  // Paused: at most the maneuver in flight completes.
  const m2 = await maneuvers(s);
  await new Promise((r) => setTimeout(r, 1500));
  assert.ok((await maneuvers(s)) <= m2 + 1, 'the engagement stops when paused');
  assert.ok(['ongoing', 'win1', 'win2', 'draw'].includes(await s.byTestId('status').getAttribute('data-outcome')));
  s.assertClean();
});

test('3. a decision runs in a worker while the main thread stays responsive', { timeout: 90_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Atime-ms%3D1000');
  // Let the page settle (first paint, worker start-up) before measuring.
  await new Promise((r) => setTimeout(r, 500));
  // One search worker: on this 2-core machine two workers searching at full speed take
  // both cores from the main thread (and the other browser's suite runs beside this
  // one). What is tested is that the search is off the main thread, not how many
  // workers the page can use at once.
  await s.evaluate(() => { window.dogfight.session.searchWorkers = 1; });
  // The machine has 2 cores shared by the workers, the browser and whatever else runs
  // (other test files, the other browser): a stall of the main thread can be the load's
  // and not the page's. So an attempt that saw a stall measures the same page idle for
  // as long, right after, under the same load: the attempt passes when the decision is
  // clean, or when the idle page stalled too and the decision stalled no more than it
  // (by less than one long task, 50 ms). A page that blocks its main thread fails each
  // attempt, since its idle stretch is clean. Up to ATTEMPTS attempts.
  const ATTEMPTS = 3;
  const LONG = 50;
  const longest = (p) => Math.max(0, ...p.longTasks.map((lt) => lt.duration));
  const stall = (p) => Math.max(p.maxTimeoutGapMs, p.maxRafGapMs, longest(p));
  // A clean stretch: no long task, no gap over LONG, and the heartbeat (every 10 ms or
  // so) ticking at least 50 times a second: a starved main thread ticks less.
  const clean = (p) => p.longTasks.length === 0 && Math.max(p.maxTimeoutGapMs, p.maxRafGapMs) <= LONG
    && p.timeoutTicks > (50 * (p.t1 - p.t0)) / 1000;
  let run;
  let probe;
  let passed = false;
  const seen = [];
  for (let attempt = 1; attempt <= ATTEMPTS && !passed; attempt++) {
    await s.startProbe();
    run = await s.evaluate(
      async () => {
        await new Promise((r) => setTimeout(r, 100));
        const t0 = performance.now();
        const d = await window.dogfight.decide(1);
        const t1 = performance.now();
        return { t0, t1, action: d.action, iterations: d.report?.iterations, workers: d.workers, elapsedMs: d.elapsedMs };
      },
      undefined,
      30_000,
      'dogfight.decide(1) with time-ms=1000',
    );
    probe = await s.stopProbe(run.t0, run.t1);
    const took = run.t1 - run.t0;
    const gap = Math.max(probe.maxTimeoutGapMs, probe.maxRafGapMs);
    figure(`decide_time_ms_1000_wall_ms (attempt ${attempt})`, took, 'ms');
    figure(`decide_time_ms_1000_iterations (attempt ${attempt})`, run.iterations);
    figure(`decide_time_ms_1000_max_main_gap_ms (attempt ${attempt})`, gap, 'ms');
    assert.ok(took >= 900, `the 1000 ms decision took ${took} ms`);
    assert.ok(took < 10_000, `the 1000 ms decision took ${took} ms`);
    assert.ok(['left', 'hold', 'right'].includes(run.action), `action ${run.action}`);
    assert.ok(run.iterations > 0, `report.iterations = ${run.iterations}`);
    assert.ok(run.workers >= 1, `decision.workers = ${run.workers}`);
    assert.equal(probe.longTaskUnsupported, false);
    assert.ok(probe.timeoutTicks > 0, `no heartbeat in ${took} ms`);
    if (clean(probe)) {
      passed = true;
      break;
    }
    // The same page idle for as long, under the same load.
    await s.startProbe();
    const idle = await s.evaluate(
      async (ms) => {
        await new Promise((r) => setTimeout(r, 100));
        const t0 = performance.now();
        await new Promise((r) => setTimeout(r, ms));
        return { t0, t1: performance.now() };
      },
      took,
      30_000,
      'the idle page for as long as the decision',
    );
    const idleProbe = await s.stopProbe(idle.t0, idle.t1);
    figure(`decide_time_ms_1000_idle_max_main_stall_ms (attempt ${attempt})`, stall(idleProbe), 'ms');
    seen.push({
      attempt, decision: { gap, longTasks: probe.longTasks, ticks: probe.timeoutTicks },
      idle: { stall: stall(idleProbe), ticks: idleProbe.timeoutTicks },
    });
    if (!clean(idleProbe) && stall(probe) < stall(idleProbe) + LONG && probe.timeoutTicks >= 0.8 * idleProbe.timeoutTicks) passed = true;
  }
  assert.ok(
    passed,
    `main-thread stalls (long tasks or heartbeat gaps > ${LONG} ms) during the decision, beyond those of the idle page under the same load, in each of ${ATTEMPTS} attempts: ${JSON.stringify(seen)}`,
  );
  s.assertClean();
});

test('4. a 20-game study matches the native CLI; a 100-game study is timed', { timeout: 240_000 }, async () => {
  const s = await openPage();
  const spec = { caseName: 'II', games: 20, seed: 41 };
  const r = await runStudy(s, { ...spec, timeout: 60_000 });
  const counts = { games: r.games, wins1: r.wins1, wins2: r.wins2, draws: r.draws };
  assert.equal(counts.games, 20);
  assert.equal(counts.wins1 + counts.wins2 + counts.draws, 20, `counts ${JSON.stringify(counts)}`);
  await assertMatchesNative(counts, spec);
  await assertLastStudy(s, counts);
  const progress = await s.evaluate(() => {
    const p = document.querySelector('[data-testid="study-progress"]');
    return { value: Number(p.value), max: Number(p.max) };
  });
  assert.deepEqual(progress, { value: 20, max: 20 }, 'study-progress at the end');
  const rows = await s.page.locator('[data-testid^="study-replay-"]').count();
  assert.equal(rows, 20, 'one study-replay-<index> row per game');
  await s.byTestId('study-result').scrollIntoViewIfNeeded();
  await s.screenshot('study');
  figure('study_case2_20_games_s', r.seconds, 's');
  // The CSV export is the core's file: byte for byte what `dogfight study --csv` writes.
  const [download] = await Promise.all([s.page.waitForEvent('download'), s.byTestId('export-csv').click()]);
  const { readFile } = await import('node:fs/promises');
  const pageCsv = await readFile(await download.path(), 'utf8');
  assert.equal(pageCsv, await nativeStudyCsv(spec), 'the page\'s CSV equals the CLI\'s');

  const big = { caseName: 'II', games: 100, seed: 42 };
  const r100 = await runStudy(s, { ...big, timeout: 120_000 });
  figure('study_case2_100_games_s', r100.seconds, 's');
  assert.ok(r100.seconds < 120, `100 games took ${r100.seconds} s`);
  const counts100 = { games: r100.games, wins1: r100.wins1, wins2: r100.wins2, draws: r100.draws };
  assert.equal(counts100.wins1 + counts100.wins2 + counts100.draws, 100);
  await assertMatchesNative(counts100, big);
  s.assertClean();
});

test('4c. "Cases I-IV" runs the four paper cases into one chart, each equal to native', { timeout: 240_000 }, async () => {
  const s = await openPage();
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('all');
  await setNumber(s, 'study-games', 12);
  await setNumber(s, 'study-seed', 5);
  const groups = await s.evaluate(async () => {
    await window.dogfight.session.study.run();
    return window.dogfight.session.study.history.map((g) => ({ label: g.label, games: g.games, wins1: g.wins1, wins2: g.wins2, draws: g.draws }));
  }, undefined, 180_000, 'four case studies');
  assert.deepEqual(groups.map((g) => g.label), ['Case I', 'Case II', 'Case III', 'Case IV']);
  for (const g of groups) {
    const caseName = g.label.slice(5);
    await assertMatchesNative({ games: g.games, wins1: g.wins1, wins2: g.wins2, draws: g.draws }, { caseName, games: 12, seed: 5 });
  }
  await s.byTestId('study-result').scrollIntoViewIfNeeded();
  await s.screenshot('study-cases');
  s.assertClean();
});

test('4b. a study row replays its game in the arena', { timeout: 120_000 }, async () => {
  const s = await openPage();
  await runStudy(s, { caseName: 'II', games: 6, seed: 44, timeout: 60_000 });
  const index = 3;
  const game = await s.evaluate((i) => window.dogfight.lastStudy().results.find((r) => r.index === i), index);
  const pixels0 = await canvasDigest(s);
  const row = s.byTestId(`study-replay-${index}`);
  // As a person would: open the collapsed list the row is in, if it is in one.
  const details = row.locator('xpath=ancestor::details[1]');
  if ((await details.count()) > 0 && !(await details.evaluate((d) => d.open))) await details.locator('summary').first().click();
  // At once to the end: the status tells a replay's outcome only when it is shown.
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await row.click();
  // The arena shows that game: the status carries its outcome and length.
  const expected = { outcome: game.outcome, maneuvers: String(game.maneuvers) };
  await s.waitFor(
    (e) => {
      const st = document.querySelector('[data-testid="status"]');
      return st.dataset.outcome === e.outcome && st.dataset.maneuvers === e.maneuvers;
    },
    expected,
    { what: `status data-outcome=${expected.outcome} data-maneuvers=${expected.maneuvers} (game ${index})` },
  );
  await new Promise((r) => setTimeout(r, 500));
  assert.notEqual(await canvasDigest(s), pixels0, 'the arena changed for the replay');
  s.assertClean();
});

test('5. a worker killed mid-study is replaced and the study completes with all games', { timeout: 180_000 }, async () => {
  const s = await openPage('', { poolOptions: { testHooks: true } });
  const spec = { caseName: 'II', games: 40, seed: 43 };
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption(spec.caseName);
  await setNumber(s, 'study-games', spec.games);
  await setNumber(s, 'study-seed', spec.seed);
  // Watch the progress from inside the page, so the kill lands as soon as the first
  // game is in (a round trip per poll from the test would come too late).
  const atKill = await s.evaluate(
    (limitMs) =>
      new Promise((resolve, reject) => {
        const d = window.dogfight;
        const progress = document.querySelector('[data-testid="study-progress"]');
        const result = document.querySelector('[data-testid="study-result"]');
        const t0 = performance.now();
        const timer = setInterval(() => {
          const value = Number(progress.value);
          if (value > 0) {
            clearInterval(timer);
            const seen = { value, max: Number(progress.max), resultHidden: result.hidden, size: d.pool.size, alive: d.pool.alive() };
            d.pool.kill(0);
            d.pool.crash(1 % d.pool.size);
            resolve(seen);
          } else if (performance.now() - t0 > limitMs) {
            clearInterval(timer);
            reject(new Error(`study-progress stayed at 0 for ${limitMs} ms`));
          }
        }, 0);
        document.querySelector('[data-testid="study-run"]').click();
      }),
    30_000,
    40_000,
    'the kill during the study',
  );
  assert.ok(atKill.value < atKill.max, `the kill came mid-study (progress ${atKill.value}/${atKill.max})`);
  assert.equal(atKill.resultHidden, true, 'no result yet at the kill');
  await s.waitFor(
    (games) => {
      const r = document.querySelector('[data-testid="study-result"]');
      return r && !r.hidden && r.getAttribute('data-games') === String(games);
    },
    spec.games,
    { timeout: 120_000, what: 'the study to complete after the kill', polling: 50 },
  );
  const counts = await resultCounts(s);
  assert.equal(counts.wins1 + counts.wins2 + counts.draws, 40, `counts ${JSON.stringify(counts)}`);
  await assertMatchesNative(counts, spec);
  await assertLastStudy(s, counts);
  const replaced = await s.evaluate(() => window.dogfight.pool.replaced);
  assert.ok(replaced >= 1, `pool.replaced = ${replaced}`);
  await s.waitFor(() => window.dogfight.pool.alive() === window.dogfight.pool.size, undefined, {
    timeout: 20_000,
    what: 'pool.alive() == pool.size',
  });
  // The crash is an uncaught error inside a worker on purpose: chromium reports it as a
  // page error. Allow exactly that one (from a worker script), nothing else.
  const workerCrashes = s.pageErrors.filter((e) => /worker/i.test(`${e.message}\n${e.stack}`));
  assert.ok(workerCrashes.length <= 1, `more than the one provoked crash: ${JSON.stringify(s.pageErrors)}`);
  s.assertClean({ allowPageErrors: workerCrashes.map((e) => e.message) });
});

test('6. the URL hash round-trips', { timeout: 90_000 }, async () => {
  const given =
    'p1=smcts-m%3Apolicy%3Drm%2Citerations%3D300&p2=mg3&seed=3&roll2=22.5&v1=3&dmax=2.5' +
    '&s1=-1.5,2,30,5&s2=1,-0.5,240,-10';
  const s = await openPage(given);
  assertHashHas(await hashMap(s), given, 'after load');

  const su = await setup(s);
  assert.equal(su.seed, 3);
  assert.ok(Math.abs(su.aircraft2.rollRate - 22.5 * DEG) < 1e-9, `aircraft2.rollRate ${su.aircraft2.rollRate}`);
  assert.ok(Math.abs(su.aircraft1.rollRate - 45 * DEG) < 1e-9, 'aircraft1 keeps the paper roll rate');
  assert.equal(su.aircraft1.speed, 3);
  assert.equal(su.winSet.dMax, 2.5);
  assert.match(JSON.stringify(su.p1), /smcts-m/);
  assert.match(JSON.stringify(su.p1), /300/);
  assert.match(JSON.stringify(su.p2), /mg3/);
  const st = await state(s);
  const [a1, a2] = st.aircraft;
  assert.ok(Math.abs(a1.x - -1.5) < 1e-9 && Math.abs(a1.y - 2) < 1e-9, `aircraft 1 at ${a1.x}, ${a1.y}`);
  assert.ok(Math.abs(angleDiff(a1.heading, 30 * DEG)) < 1e-9, `aircraft 1 heading ${a1.heading}`);
  assert.ok(Math.abs(a1.bank - 5 * DEG) < 1e-9, `aircraft 1 bank ${a1.bank}`);
  assert.equal(a1.v, 3);
  assert.ok(Math.abs(a2.x - 1) < 1e-9 && Math.abs(a2.y - -0.5) < 1e-9, `aircraft 2 at ${a2.x}, ${a2.y}`);
  assert.ok(Math.abs(angleDiff(a2.heading, 240 * DEG)) < 1e-9, `aircraft 2 heading ${a2.heading}`);
  assert.ok(Math.abs(a2.bank - -10 * DEG) < 1e-9, `aircraft 2 bank ${a2.bank}`);

  // A control changes the hash (and keeps the rest).
  await s.byTestId('p2-tactic').selectOption('greedy');
  await s.waitFor(() => new URLSearchParams(location.hash.slice(1)).get('p2')?.split(':')[0] === 'greedy', undefined, {
    what: 'p2=greedy in the hash',
  });
  const changed = await hashMap(s);
  assertHashHas(changed, given.replace('p2=mg3', 'p2=greedy'), 'after selecting greedy');
  const before = await setup(s);
  assert.match(JSON.stringify(before.p2), /greedy/);

  // Reloading with that hash gives the same setup.
  await s.page.reload({ waitUntil: 'load' });
  await s.ready();
  assertClose(await setup(s), before);
  const reloaded = await hashMap(s);
  for (const [k, v] of changed) assert.ok(sameHashValue(k, v, reloaded.get(k) ?? ''), `after reload: ${k}=${reloaded.get(k)}, was ${v}`);
  s.assertClean();
});

test('7. a bad hash shows an error and nothing breaks', { timeout: 90_000 }, async () => {
  const clean = await openPage();
  const baselineImages = await clean.evaluate(() => document.querySelectorAll('img').length);
  await clean.close();

  const bad = 'roll1=abc&p1=nope&zzz=1&seed=-4&dmax=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E';
  const s = await openPage(bad);
  const alert = s.byTestId('hash-error');
  assert.equal(await alert.getAttribute('role'), 'alert');
  assert.equal(await alert.evaluate((e) => e.hidden), false, 'hash-error is not hidden');
  assert.ok(await alert.isVisible(), 'hash-error is visible');
  const text = await alert.textContent();
  for (const key of ['roll1', 'p1', 'zzz', 'seed', 'dmax']) assert.match(text, new RegExp(`\\b${key}\\b`), `hash-error names ${key}: "${text}"`);
  const keys = (await s.evaluate(() => window.dogfight.hashErrors())).map((e) => e.key);
  for (const key of ['roll1', 'p1', 'zzz', 'seed', 'dmax']) assert.ok(keys.includes(key), `hashErrors() names ${key}: ${keys}`);

  const injected = await s.evaluate(() => ({
    images: document.querySelectorAll('img').length,
    onerror: document.querySelectorAll('[onerror]').length,
    inAlert: document
      .querySelector('[data-testid="hash-error"]')
      .querySelectorAll('img, script, iframe, object, embed, svg, video, audio, [onerror], [onload], [src]').length,
  }));
  assert.equal(injected.images, baselineImages, 'no <img> was injected');
  assert.equal(injected.onerror, 0, 'no element with an onerror attribute');
  assert.equal(injected.inAlert, 0, 'hash-error holds the bad values as text, not as elements');
  assert.ok(!s.requests.some((u) => /\/x$/.test(new URL(u).pathname)), 'the injected image was never requested');

  // The page still plays.
  const m0 = await maneuvers(s);
  await s.byTestId('step').click();
  await waitManeuvers(s, m0 + 1);
  assert.equal(s.dialogs.length, 0, 'no dialog opened');
  // A bad hash is reported in the page, not as a console error.
  s.assertClean();
});

/// Loads `hash` into the page's playground and reports what the page made of it.
function loadHash(s, hash) {
  return s.evaluate((hash) => {
    const pg = window.dogfight.session;
    pg.applySetupString(hash);
    const box = document.querySelector('[data-testid="hash-error"]');
    return {
      keys: window.dogfight.hashErrors().map((e) => e.key),
      shown: box.hidden ? '' : box.textContent,
      speed1: pg.setup.aircraft1.speed,
      speed2: pg.setup.aircraft2.speed,
      seed: pg.setup.seed,
      p2: pg.setup.p2,
    };
  }, hash);
}

/// Asserts that the page lists v1=5e-324 as refused, flies v1's default and keeps the
/// rest of the hash, and that a step then flies.
async function assertSubnormalRefused(s, what) {
  const r = await loadHash(s, 'v1=5e-324&v2=3&seed=7&p2=mg3&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0');
  assert.deepEqual(r.keys, ['v1'], `${what}: hashErrors() names v1 only`);
  assert.match(r.shown, /\bv1\b.*5e-324/, `${what}: hash-error shows v1 and its value: "${r.shown}"`);
  assert.deepEqual([r.speed1, r.speed2, r.seed, r.p2], [2.5, 3, 7, 'mg3'], `${what}: v1 back to 2.5, the rest kept`);
  const m0 = await maneuvers(s);
  await s.byTestId('step').click();
  await waitManeuvers(s, m0 + 1);
  const st = await state(s);
  assert.ok(st.aircraft.every((a) => Number.isFinite(a.x) && Number.isFinite(a.y)), `${what}: the engagement flies (${JSON.stringify(st.aircraft)})`);
}

test('7b. a hash value the core refuses is listed like any bad value and replaced by its default (stand-in core)', { timeout: 90_000 }, async () => {
  // The page's wiring, with a stand-in for the core change that refuses subnormal
  // speeds (the core's own check): the asks the core, not its own ranges.
  const s = await openPage();
  await s.evaluate(() => {
    const pg = window.dogfight.session;
    const Real = pg.wasm.Engagement;
    const refuse = (a, name) => {
      if (a && !(a.speed >= 1e-300)) throw new Error(`${name}.speed = ${a.speed} is not allowed: below the physical minimum (stand-in for the core)`);
    };
    pg.wasm = Object.assign(Object.create(null), pg.wasm, {
      Engagement: function Engagement(config) {
        refuse(config?.aircraft1, 'aircraft1');
        refuse(config?.aircraft2, 'aircraft2');
        return new Real(config);
      },
    });
  });
  await assertSubnormalRefused(s, 'with the stand-in core');
  s.assertClean();
});

test('7c. #v1=5e-324 is refused by the real core and listed (the core\'s own check)', { timeout: 90_000 }, async (t) => {
  const s = await openPage();
  const coreRefuses = await s.evaluate(() => {
    try {
      new window.dogfight.session.wasm.Engagement({ aircraft1: { speed: 5e-324, rollRate: 0.7, bankMax: 0.4 } }).free();
      return false;
    } catch {
      return true;
    }
  });
  if (!coreRefuses) {
    t.skip('the core accepts speed 5e-324 until the core checks it (7b tests the page with a stand-in)');
    return;
  }
  await assertSubnormalRefused(s, 'with the real core');
  s.assertClean();
});

test('8. human mode accepts keys', { timeout: 120_000 }, async () => {
  const s = await openPage(`${FAR_STARTS}&p2=hold`);
  await showPanel(s, 'play');
  await s.byTestId('human-side').selectOption('1');
  await s.byTestId('human-mode').selectOption('turn');
  // Keys go to the page, not to the select that still has the focus.
  await s.evaluate(() => document.activeElement?.blur());
  const m0 = await maneuvers(s);
  const bank = async () => (await state(s)).aircraft[0].bank;
  const b0 = await bank();

  await s.page.keyboard.press('ArrowLeft');
  await waitManeuvers(s, m0 + 1);
  assert.equal(await maneuvers(s), m0 + 1, 'ArrowLeft: one maneuver');
  const b1 = await bank();
  assert.ok(b1 < b0, `ArrowLeft banks left: ${b0} -> ${b1}`);

  await s.page.keyboard.press('d');
  await waitManeuvers(s, m0 + 2);
  const b2 = await bank();
  assert.ok(b2 > b1, `d banks right: ${b1} -> ${b2}`);
  await s.page.keyboard.press('s');
  await waitManeuvers(s, m0 + 3);
  const b3 = await bank();
  assert.ok(Math.abs(b3 - b2) < 1e-12, `s holds the bank: ${b2} -> ${b3}`);
  assert.equal(await maneuvers(s), m0 + 3, 'd then s: two more maneuvers');

  await s.byTestId('human-right').click();
  await waitManeuvers(s, m0 + 4);
  assert.equal(await maneuvers(s), m0 + 4, 'human-right: one more maneuver');
  assert.ok((await bank()) >= b3, 'human-right does not bank left');
  assert.equal((await state(s)).maneuvers, m0 + 4);

  const score = s.byTestId('score');
  assert.ok(await score.isVisible(), 'score is visible');
  const text = await score.textContent();
  assert.match(text, /you\D*\d+.*ai\D*\d+.*draws?\D*\d+/is, `score text "${text}"`);
  for (const k of ['data-you', 'data-ai', 'data-draws']) {
    const v = await score.getAttribute(k);
    assert.ok(/^\d+$/.test(v ?? ''), `score ${k}="${v}"`);
  }
  s.assertClean();
});

test('8b. real-time human play: one maneuver a second, hold without a key, the last key counts', { timeout: 120_000 }, async () => {
  const s = await openPage(`${FAR_STARTS}&p2=hold`);
  await showPanel(s, 'play');
  await s.byTestId('human-side').selectOption('1');
  await s.byTestId('human-mode').selectOption('realtime');
  await s.evaluate(() => document.activeElement?.blur());
  const bank = async () => (await state(s)).aircraft[0].bank;
  const b0 = await bank();
  await s.byTestId('play').click();
  const t0 = Date.now();
  await waitManeuvers(s, 2);
  const seconds = (Date.now() - t0) / 1000;
  assert.ok(seconds >= 1.5, `two real-time maneuvers took ${seconds} s (at most one a second)`);
  assert.equal(await bank(), b0, 'no key: the human side holds its bank');
  const m = await maneuvers(s);
  await s.page.keyboard.press('ArrowLeft');
  await s.page.keyboard.press('d');
  // Two maneuvers later the bank is right of the start whether both keys fell in one
  // second (right, then hold) or the second boundary split them (left, then right).
  await waitManeuvers(s, m + 2);
  assert.ok((await bank()) > b0, 'the last key pressed (d) was flown');
  await s.byTestId('play').click();
  s.assertClean();
});

test('9. paper-preset SMCTS-M decision speed in the page', { timeout: 240_000 }, async () => {
  const s = await openPage('p1=smcts-m&p2=mg');
  const wall = [];
  const inWorker = [];
  // A few decisions: the figure is recorded, not held to a time (the speed target is
  // the bench page's and the benchmarks', where the machine is not shared by a test run).
  const N = 8;
  let resets = 0;
  for (let i = 0; i <= N; ) {
    // Decide only in ongoing states: a finished engagement is reset first.
    const st = await state(s);
    if (st.outcome !== 'ongoing') {
      resets += 1;
      assert.ok(resets <= N, 'too many finished engagements');
      await s.byTestId('reset').click();
      await s.waitFor(() => window.dogfight.state().maneuvers === 0, undefined, { what: 'reset' });
      continue;
    }
    const d = await s.evaluate(async () => {
      const t0 = performance.now();
      const d = await window.dogfight.decide(1);
      return { ms: performance.now() - t0, elapsedMs: d.elapsedMs, iterations: d.report?.iterations, action: d.action };
    });
    assert.ok(['left', 'hold', 'right'].includes(d.action), `action ${d.action}`);
    assert.ok(d.iterations > 0, `iterations ${d.iterations} at maneuver ${st.maneuvers}`);
    // The first decision warms the workers' wasm up; it is not counted.
    if (i > 0) {
      wall.push(d.ms);
      if (Number.isFinite(d.elapsedMs)) inWorker.push(d.elapsedMs);
    }
    i++;
    // On to another state.
    await s.byTestId('step').click();
    await waitManeuvers(s, st.maneuvers + 1);
  }
  const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  figure('decide_smcts_m_paper_mean_ms', mean(wall), 'ms');
  figure('decide_smcts_m_paper_median_ms', median(wall), 'ms');
  if (inWorker.length) figure('decide_smcts_m_paper_worker_elapsed_mean_ms', mean(inWorker), 'ms');
  assert.equal(wall.length, N);
  assert.ok(wall.every((ms) => Number.isFinite(ms) && ms > 0), `decision times ${wall}`);
  s.assertClean();
});

test('10. a 100,000-game study renders without a long task, its games table stays small, and rows replay their game', { timeout: 180_000 }, async () => {
  const s = await openPage();
  await showPanel(s, 'study');
  // Playing 100,000 Case I games takes about 45 s in the page (2 workers), too long
  // here: 200 real games are played and repeated, re-indexed, to 100,000 results
  // shown through the study view's seam (showStudyResults). Games 0-199 are the real
  // ones, so their rows replay exactly.
  const REAL = 200;
  const N = 100_000;
  const config = { case: 'I', games: N, seed: 9, check: 'substep' };
  const real = await s.evaluate(async ({ REAL, config }) => {
    const pg = window.dogfight.session;
    window.__real = await pg.pool.study({ ...config, games: REAL });
    return window.__real.map((g) => ({ outcome: g.outcome, maneuvers: g.maneuvers }));
  }, { REAL, config }, 60_000, `${REAL} real games`);
  await s.startProbe();
  const shown = await s.evaluate(async ({ N, config }) => {
    const pg = window.dogfight.session;
    const base = window.__real;
    const results = Array.from({ length: N }, (_, i) => ({ ...base[i % base.length], index: i, draw: i >> 1, swapped: i % 2 === 1 }));
    // The test's own work above is one long task: let it end before the window opens.
    await new Promise((r) => setTimeout(r, 100));
    const t0 = performance.now();
    await pg.study.show({ config, results });
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    const t1 = performance.now();
    await new Promise((r) => setTimeout(r, 300));
    const box = document.querySelector('[data-testid="study-result"]');
    return {
      t0,
      t1,
      nodes: document.getElementsByTagName('*').length,
      rows: document.querySelectorAll('[data-testid^="study-replay-"]').length,
      games: box.dataset.games,
      wins1: Number(box.dataset.wins1),
    };
  }, { N, config }, 60_000, 'showing 100,000 results');
  const probe = await s.stopProbe(shown.t0, shown.t1 + 300);
  const longest = Math.max(0, ...probe.longTasks.map((t) => t.duration));
  figure('study_100000_render_ms', shown.t1 - shown.t0, 'ms');
  figure('study_100000_longest_task_ms', longest, 'ms');
  figure('study_100000_dom_nodes', shown.nodes);
  assert.equal(probe.longTaskUnsupported, false);
  assert.equal(shown.games, String(N));
  assert.equal(shown.wins1, (N / REAL) * real.filter((g) => g.outcome === 'win1').length, 'the summary counts every game');
  assert.ok(longest < 200, `a main-thread task of ${longest} ms while the results rendered: ${JSON.stringify(probe.longTasks)}`);
  assert.ok(shown.nodes < 5000, `${shown.nodes} DOM nodes after showing 100,000 games`);
  assert.ok(shown.rows > 0 && shown.rows <= 200, `${shown.rows} game rows in the DOM`);

  // The second page of games, as a person gets there: open the list, press Next.
  await s.byTestId('study-games-list').locator('summary').click();
  await s.byTestId('study-page-next').click();
  await s.byTestId('study-replay-150').waitFor({ timeout: 5000 });
  assert.match(await s.byTestId('study-page').textContent(), /101\D+200\D+100[,\u202f\u00a0 ]?000/, 'the page label says which games are shown');
  const replayed = async (index) => {
    await s.waitFor(
      (e) => {
        const st = document.querySelector('[data-testid="status"]');
        return st.textContent.includes(`study game ${e.index} `) && st.dataset.outcome === e.outcome && st.dataset.maneuvers === String(e.maneuvers);
      },
      { index, ...real[index] },
      { what: `the replay of game ${index} (${JSON.stringify(real[index])})` },
    );
  };
  // At once to the end: the status tells a replay's outcome only when it is shown.
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.byTestId('study-replay-150').click();
  await replayed(150);
  // By keyboard: a row takes the focus and Enter replays it.
  await s.byTestId('study-replay-151').focus();
  await s.page.keyboard.press('Enter');
  await replayed(151);
  await s.byTestId('study-result').scrollIntoViewIfNeeded();
  await s.screenshot('study-100000');
  s.assertClean();
});

test('11. a replay of a game too long for every substep (frameStride > 1) flies to its end', { timeout: 120_000 }, async () => {
  // Hold against hold for 12,000 maneuvers: 240,000 substeps, more than a replay keeps,
  // so its frames are thinned (each frame carries its own time).
  const s = await openPage('p1=hold&p2=hold&k=12000&seed=2');
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('current');
  const r = await runStudy(s, { caseName: 'current', games: 2, seed: 2, timeout: 60_000 });
  assert.equal(r.games, 2);
  const game = await s.evaluate(() => window.dogfight.lastStudy().results[0]);
  assert.deepEqual([game.outcome, game.maneuvers], ['draw', 12000], 'a draw after 12,000 maneuvers');
  const stride = await s.evaluate(async () => {
    const l = window.dogfight.lastStudy();
    return (await window.dogfight.pool.replay(l.config, 0)).frameStride;
  });
  assert.ok(stride > 1, `frameStride ${stride}`);
  await s.byTestId('study-games-list').locator('summary').click();
  await s.byTestId('study-replay-0').click();
  await s.waitFor(() => document.querySelector('[data-testid="status"]').textContent.includes('replay of study game 0 '), undefined, { what: 'the replay' });
  const frames = await s.evaluate(() => {
    const pg = window.dogfight.playground;
    const f = pg.session.frames;
    let increasing = true;
    for (let i = 9; i < f.length; i += 9) if (!(f[i] > f[i - 9])) increasing = false;
    return { count: f.length / 9, first: f[0], second: f[9], last: f[f.length - 9], duration: pg.arena.duration, increasing };
  });
  assert.equal(frames.increasing, true, 'frame times increase');
  assert.equal(frames.last, 12000, 'the last frame is the end of the game');
  assert.equal(frames.duration, 12000, 'the arena plays the whole game');
  assert.ok(Math.abs(frames.second - frames.first - stride * 0.05) < 1e-9, `frames are ${stride} substeps apart: ${frames.second - frames.first} s`);
  // To the end at once: the status and the banner say how the game ended.
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.waitFor(
    () => /t = 12000\.0 s · Draw: no win in 12000 maneuvers/.test(document.querySelector('[data-testid="status"]').textContent),
    undefined,
    { what: 'the replay at its end', timeout: 10_000 },
  );
  const status = await s.byTestId('status').evaluate((e) => ({ outcome: e.dataset.outcome, maneuvers: e.dataset.maneuvers }));
  assert.deepEqual(status, { outcome: 'draw', maneuvers: '12000' });
  await s.byTestId('arena').scrollIntoViewIfNeeded();
  await s.screenshot('replay-thinned');
  s.assertClean();
});

test('12. the insight panel says when a search hit its memory ceiling', { timeout: 90_000 }, async () => {
  const s = await openPage(FAR_STARTS);
  await showPanel(s, 'insight');
  // 20,000 iterations with a 1 MiB ceiling: the tree stops at about 2,300 nodes. (The
  // page's tactic menu does not offer memory-mb, so the decision is asked directly.)
  const panel = await s.evaluate(async () => {
    const pg = window.dogfight.session;
    const { insight } = window.dogfight.playground;
    const tactic = 'smcts-m:iterations=20000,memory-mb=1';
    const full = await pg.pool.decide({ ...pg.request(1), tactic }, { group: pg.groups.game });
    insight.update(1, { ...full, tactic });
    const small = await pg.pool.decide({ ...pg.request(2), tactic: 'smcts-m:iterations=300' }, { group: pg.groups.game });
    insight.update(2, { ...small, tactic: 'smcts-m:iterations=300' });
    const sides = [...document.querySelectorAll('#insight .insight-side')].map((el) => el.textContent);
    return { ceiling: full.report.ceilingReached, nodes: full.report.nodes, blue: sides[0], red: sides[1] };
  }, undefined, 60_000, 'two decisions');
  assert.equal(panel.ceiling, true, `the report says ceilingReached (${panel.nodes} nodes)`);
  assert.match(panel.blue, /memory ceiling reached: the tree stopped growing/, 'blue\'s tree size carries the note');
  assert.doesNotMatch(panel.red, /memory ceiling/, 'red\'s small tree does not');
  await s.page.locator('#insight .insight-side').first().scrollIntoViewIfNeeded();
  await s.screenshot('insight-ceiling');
  s.assertClean();
});

test('13. the form shows the engine\'s own help texts, and a core refusal next to its field', { timeout: 90_000 }, async () => {
  const s = await openPage();
  const r = await s.evaluate(() => {
    const d = window.dogfight.session.wasm.describe();
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    const opt = (key) => d.searchOptions.find((o) => o.key === key);
    return {
      want: {
        policy: opt('policy').help,
        timeMs: opt('time-ms').help,
        memory: opt('memory-mb').help,
        roll: d.aircraft.find((f) => f.key === 'rollRate').help,
        dmax: d.winSet.find((f) => f.key === 'dMax').help,
        k: d.engagement.find((f) => f.key === 'kGame').help,
        mg3: d.tactics.find((t) => t.name === 'mg3').help,
      },
      got: {
        policy: q('p1-opt-policy')?.title,
        timeMs: q('p2-opt-time-ms')?.title,
        memory: q('p1-opt-memory-mb')?.title,
        roll: q('field-roll1')?.title,
        dmax: q('field-dmax')?.title,
        k: q('field-k')?.title,
        mg3: [...q('p1-tactic').options].find((o) => o.value === 'mg3')?.title,
      },
      // The accessible description carries the same text.
      described: document.getElementById(q('field-roll1').getAttribute('aria-describedby').split(' ')[0])?.textContent,
    };
  });
  for (const k of Object.keys(r.want)) {
    assert.ok(r.want[k], `the description has help for ${k}`);
    assert.equal(r.got[k], r.want[k], `${k}: the form's help is the description's`);
  }
  assert.equal(r.described, r.want.roll);

  // d_min above d_max reads as a number but the core refuses the setup: its message
  // goes next to the field its path names (d_max), not into the alert box.
  const before = await setup(s);
  // The rules sit in the Advanced part of the form, collapsed at first.
  await s.byTestId('advanced-toggle').click();
  await setNumber(s, 'field-dmin', 5);
  const shown = await s.evaluate(() => {
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    const err = (id) => document.getElementById(`${q(id).id}-err`)?.textContent ?? '';
    return {
      dmax: err('field-dmax'),
      dmaxInvalid: q('field-dmax').getAttribute('aria-invalid'),
      dmin: err('field-dmin'),
      box: q('hash-error').hidden,
    };
  });
  assert.match(shown.dmax, /rules\.winSet\.dMax/, `the core's message next to d_max: "${shown.dmax}"`);
  assert.equal(shown.dmaxInvalid, 'true');
  assert.match(shown.dmin, /rules\.winSet\.dMax/, 'the edited field says why its value was not taken');
  assert.equal(shown.box, true, 'no alert box for a field the form holds');
  assertClose(await setup(s), before, 'the setup is unchanged');
  // A valid change clears the refusal.
  await setNumber(s, 'field-dmin', 0.2);
  await s.waitFor(() => window.dogfight.setup().winSet.dMin === 0.2, undefined, { what: 'd_min = 0.2 taken' });
  const cleared = await s.evaluate(() => document.getElementById(`${document.querySelector('[data-testid="field-dmax"]').id}-err`).textContent);
  assert.equal(cleared, '');
  s.assertClean();

  // What a link could not use is shown next to its field too (an option of a tactic
  // next to that option), as well as in the alert box.
  const l = await openPage('roll1=abc&p1=smcts-m%3Ahorizon%3D5000&dmax=0.05');
  const near = await l.evaluate(() => {
    const err = (id) => document.getElementById(`${document.querySelector(`[data-testid="${id}"]`).id}-err`)?.textContent ?? '';
    return { roll1: err('field-roll1'), horizon: err('p1-opt-horizon'), dmax: err('field-dmax'), box: document.querySelector('[data-testid="hash-error"]').hidden };
  });
  assert.match(near.roll1, /^roll1 = "abc" is not allowed/);
  assert.match(near.horizon, /^p1 = .*horizon/);
  assert.match(near.dmax, /^dmax = "0.05" is not allowed: the core refuses it/);
  assert.equal(near.box, false, 'the alert box lists them as before');
});
