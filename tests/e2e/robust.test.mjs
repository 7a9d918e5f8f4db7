/// End-to-end tests of the playground's resilience (www/engine/pool.js, www/engine/worker.js): a wasm
/// trap, a worker that ends itself or is terminated from outside, a hang, work that
/// does not stop when cancelled. Faults are set off through the pool's test hooks
/// (`poolOptions.testHooks`), with short watchdog timeouts so that the tests stay
/// quick. Measured figures are printed on lines starting with `FIGURE:`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

import { useBrowser, figure, BROWSER } from './harness.mjs';
import { pageHelpers, waitManeuvers, setNumber, resultCounts, assertMatchesNative, assertLastStudy, showPanel } from './page.mjs';

const env = useBrowser();
const { openPage } = pageHelpers(env);

/// Pool timings for these tests: a worker silent for a second is dead (the default is
/// a few seconds), idle workers are pinged every 200 ms.
const FAST = { testHooks: true, watchdogMs: 1000, pingMs: 200, heartbeatMs: 100, cancelGraceMs: 300 };
/// The same with a watchdog too slow to matter: what frees the workers is the cancel.
const SLOW_WATCHDOG = { ...FAST, watchdogMs: 60_000 };

/// Resident memory of every process of the run's browser (Debian's chromium, or
/// Firefox ESR and its content processes), MiB.
function chromiumRssMiB() {
  const exe = BROWSER === 'firefox' ? '/usr/lib/firefox-esr/' : '/usr/lib/chromium/';
  const out = execFileSync('ps', ['-eo', 'rss=,args='], { encoding: 'utf8' });
  return out.split('\n').map((l) => l.trim().split(/\s+/)).filter(([, cmd]) => cmd?.startsWith(exe))
    .map(([rss]) => Number(rss)).filter(Number.isFinite).reduce((a, b) => a + b, 0) / 1024;
}

/// The decision's comparable part: action, iterations and the root statistics.
function essence(d) {
  return { action: d.action, iterations: d.report?.iterations, visits: d.report?.rootVisits, players: d.report?.players };
}

/// Installs, in the page, a flag on the pool's worker `i` that says whether it was
/// terminated (by the pool or anyone), and returns nothing; read it with
/// `window.__watched[i].terminated`.
function watchWorker(s, i) {
  return s.evaluate((i) => {
    const w = window.dogfight.pool.slots[i].worker;
    const terminate = w.terminate.bind(w);
    window.__watched ??= {};
    const watched = { worker: w, terminated: false };
    window.__watched[i] = watched;
    w.terminate = () => {
      watched.terminated = true;
      terminate();
    };
  }, i);
}

/// The footer's "n of m workers up, k replaced".
const poolInfo = (s) => s.evaluate(() => document.getElementById('pool-info').textContent);

/// Starts the study panel's study and, from inside the page as soon as the first game
/// is in, runs `fault` (a function body taking `pool`); resolves with the progress then.
function studyWithFault(s, fault) {
  return s.evaluate(
    (fault) =>
      new Promise((resolve, reject) => {
        const pool = window.dogfight.pool;
        const progress = document.querySelector('[data-testid="study-progress"]');
        const t0 = performance.now();
        const timer = setInterval(() => {
          if (Number(progress.value) > 0) {
            clearInterval(timer);
            const seen = { value: Number(progress.value), max: Number(progress.max) };
            new Function('pool', fault)(pool);
            resolve(seen);
          } else if (performance.now() - t0 > 30_000) {
            clearInterval(timer);
            reject(new Error('study-progress stayed at 0 for 30 s'));
          }
        }, 0);
        document.querySelector('[data-testid="study-run"]').click();
      }),
    fault,
    40_000,
    'the fault during the study',
  );
}

/// Waits for the study panel's result with `games` games.
function waitStudy(s, games, timeout = 60_000) {
  return s.waitFor(
    (games) => {
      const r = document.querySelector('[data-testid="study-result"]');
      return r && !r.hidden && r.getAttribute('data-games') === String(games);
    },
    games,
    { timeout, what: `the study of ${games} games to complete`, polling: 50 },
  );
}

test('R1. a worker whose wasm traps (out of memory) is terminated and replaced, and the decision is redone', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Aiterations%3D20000&p2=mg', { poolOptions: FAST });
  await watchWorker(s, 0);
  const rss0 = chromiumRssMiB();
  // The hook grows worker 0's memory to wasm32's 4 GiB limit; the decision's first
  // allocation then cannot be had, and the allocator's refusal traps.
  const trapped = await s.evaluate(async () => {
    const pool = window.dogfight.pool;
    pool.testHook(0, 'grow-memory');
    const d = await window.dogfight.decide(1);
    return { d: { action: d.action, report: d.report }, replaced: pool.replaced, why: pool.lastDeath?.why };
  }, undefined, 60_000, 'the decision on the trapping worker');
  assert.match(trapped.why ?? '', /trapped: .*unreachable/i, 'the worker was replaced for its trap');
  const rss1 = chromiumRssMiB();
  figure('trap_chromium_rss_before_mib', rss0, 'MiB');
  figure('trap_chromium_rss_after_mib', rss1, 'MiB');
  assert.ok(rss1 - rss0 < 1024, `growing the memory to 4 GiB committed it: RSS ${rss0} -> ${rss1} MiB`);
  assert.ok(trapped.replaced >= 1, `pool.replaced = ${trapped.replaced}`);
  assert.equal(await s.evaluate(() => window.__watched[0].terminated), true, 'the poisoned worker was terminated');
  assert.notEqual(await s.evaluate(() => window.dogfight.pool.slots[0].worker === window.__watched[0].worker), true, 'slot 0 has a new worker');
  // The same request on healthy workers gives the same decision.
  const again = await s.evaluate(async () => {
    const d = await window.dogfight.decide(1);
    return { action: d.action, report: d.report };
  }, undefined, 60_000, 'the decision again');
  assert.deepEqual(essence(trapped.d), essence(again), 'the redone decision equals an uninterrupted one');
  await s.waitFor(() => window.dogfight.pool.alive() === window.dogfight.pool.size, undefined, { what: 'every worker up' });
  s.assertClean();
});

test('R2. test hooks do nothing unless the pool was created for tests', { timeout: 60_000 }, async () => {
  const s = await openPage('p1=mg&p2=mg');
  const r = await s.evaluate(async () => {
    const pool = window.dogfight.pool;
    let refused = null;
    try {
      pool.testHook(0, 'close');
    } catch (e) {
      refused = e.message;
    }
    // Straight to the worker, past the pool: ignored too.
    for (const slot of pool.slots) slot.worker.postMessage({ type: 'test-hook', hook: 'close' });
    await new Promise((r) => setTimeout(r, 300));
    const d = await window.dogfight.decide(1);
    return { refused, action: d.action, replaced: pool.replaced };
  });
  assert.match(r.refused ?? '', /testHooks/);
  assert.ok(['left', 'hold', 'right'].includes(r.action));
  assert.equal(r.replaced, 0);
  s.assertClean();
});

/// A study interrupted by `fault` completes with every game, equal to the native CLI
/// (which equals an uninterrupted page study, test 4), and the footer shows the
/// replacement.
async function faultyStudy(fault, name) {
  const s = await openPage('', { poolOptions: FAST });
  const spec = { caseName: 'II', games: 40, seed: 45 };
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption(spec.caseName);
  await setNumber(s, 'study-games', spec.games);
  await setNumber(s, 'study-seed', spec.seed);
  await watchWorker(s, 0);
  const at = await studyWithFault(s, fault);
  assert.ok(at.value < at.max, `the fault came mid-study (${at.value}/${at.max})`);
  await waitStudy(s, spec.games, 30_000);
  const counts = await resultCounts(s);
  await assertMatchesNative(counts, spec);
  await assertLastStudy(s, counts);
  const { replaced, why } = await s.evaluate(() => ({ replaced: window.dogfight.pool.replaced, why: window.dogfight.pool.lastDeath?.why }));
  assert.ok(replaced >= 1, `${name}: pool.replaced = ${replaced}`);
  assert.match(why ?? '', /^silent for \d+ ms$/, `${name}: the watchdog found it`);
  await s.waitFor(() => window.dogfight.pool.alive() === window.dogfight.pool.size, undefined, { what: 'every worker up again' });
  const info = await poolInfo(s);
  assert.match(info, /^2 of 2 workers up, [1-9]\d* replaced$/, `the footer after ${name}: "${info}"`);
  return s;
}

test('R3. a worker that closes itself mid-study (no error event) is replaced and the study completes', { timeout: 120_000 }, async () => {
  const s = await faultyStudy('pool.testHook(0, "close");', 'self.close()');
  assert.equal(await s.evaluate(() => window.__watched[0].terminated), true, 'the closed worker was terminated');
  s.assertClean();
});

test('R4. a worker terminated from outside the pool mid-study is replaced and the study completes', { timeout: 120_000 }, async () => {
  const s = await faultyStudy('pool.slots[0].worker.terminate();', 'terminate()');
  s.assertClean();
});

test('R5. a worker that hangs mid-decision is terminated and replaced; the decision equals the uninterrupted one', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Aiterations%3D20000&p2=mg', { poolOptions: FAST });
  await watchWorker(s, 0);
  const hung = await s.evaluate(async () => {
    const pg = window.dogfight.session;
    const pool = pg.pool;
    let hooked = false;
    const d = await pool.decide(pg.request(1), {
      group: pg.groups.game,
      onProgress: () => {
        if (!hooked) {
          hooked = true;
          pool.testHook(0, 'hang');
        }
      },
    });
    return { hooked, d: { action: d.action, report: d.report }, replaced: pool.replaced, why: pool.lastDeath?.why };
  }, undefined, 60_000, 'the decision with a hang');
  assert.match(hung.why ?? '', /^silent for \d+ ms$/, 'the watchdog found the hang');
  assert.ok(hung.hooked, 'the hang came mid-decision');
  assert.ok(hung.replaced >= 1, `pool.replaced = ${hung.replaced}`);
  assert.equal(await s.evaluate(() => window.__watched[0].terminated), true, 'the hung worker was terminated');
  const again = await s.evaluate(async () => {
    const d = await window.dogfight.decide(1);
    return { action: d.action, report: d.report };
  }, undefined, 60_000, 'the decision again');
  assert.deepEqual(essence(hung.d), essence(again), 'the redone decision equals an uninterrupted one');
  s.assertClean();
});

test('R6. an idle worker terminated from outside is noticed: the footer tells, and a step still completes', { timeout: 60_000 }, async () => {
  const s = await openPage('p1=mg&p2=mg&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0', { poolOptions: FAST });
  await s.evaluate(() => window.dogfight.pool.slots[1].worker.terminate());
  await s.waitFor(() => window.dogfight.pool.replaced >= 1 && window.dogfight.pool.alive() === 2, undefined, {
    timeout: 10_000,
    what: 'the idle death noticed and the worker replaced',
  });
  assert.match(await poolInfo(s), /^2 of 2 workers up, 1 replaced$/);
  await s.byTestId('step').click();
  await waitManeuvers(s, 1, 10_000);
  s.assertClean();
});

/// Time (ms) from `act` (a function body run in the page) until `done` (a predicate
/// body) holds, measured in the page on animation frames.
function latency(s, act, done, limitMs = 10_000) {
  return s.evaluate(
    ([act, done, limitMs]) =>
      new Promise((resolve, reject) => {
        const isDone = new Function(done);
        const t0 = performance.now();
        new Function(act)();
        const poll = () => {
          const dt = performance.now() - t0;
          if (isDone()) resolve(dt);
          else if (dt > limitMs) reject(new Error(`not done ${limitMs} ms after: ${act}`));
          else requestAnimationFrame(poll);
        };
        poll();
      }),
    [act, done, limitMs],
    limitMs + 5000,
    `latency of ${act}`,
  );
}

const ALL_IDLE = 'const p = window.dogfight.pool; return p.slots.every((s) => !s.task) && p.alive() === p.size;';

test('R7. Cancel stops a study whose games cannot finish within a second; the next step completes', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Aiterations%3D1000000000&p2=mg&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0', { poolOptions: SLOW_WATCHDOG });
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('current');
  await setNumber(s, 'study-games', 4);
  await s.byTestId('study-run').click();
  await s.waitFor(() => window.dogfight.pool.slots.every((slot) => slot.task), undefined, { what: 'both workers busy with the study' });
  await new Promise((r) => setTimeout(r, 300));
  // The engagement gets a quick tactic; the study keeps its own setup.
  await showPanel(s, 'setup');
  await s.byTestId('p1-tactic').selectOption('mg');
  const cancelled = await latency(
    s,
    'document.querySelector(\'[data-testid="study-cancel"]\').click();',
    'return document.getElementById("study-eta").textContent === "cancelled" && !document.querySelector(\'[data-testid="study-run"]\').disabled;',
  );
  figure('cancel_study_latency_ms', cancelled, 'ms');
  assert.ok(cancelled < 1000, `the study was cancelled ${cancelled} ms after the click`);
  const idle = await latency(s, '', ALL_IDLE);
  figure('cancel_study_workers_free_ms', idle, 'ms');
  assert.ok(idle < 2000, `the workers were free ${idle} ms after the cancel`);
  await s.byTestId('step').click();
  await waitManeuvers(s, 1, 10_000);
  s.assertClean();
});

test('R8. Reset during a long decision whose worker does not listen frees the workers within a second', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Atime-ms%3D3600000&p2=mg&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0', { poolOptions: SLOW_WATCHDOG });
  await s.byTestId('step').click();
  await s.waitFor(() => window.dogfight.pool.slots.every((slot) => slot.task), undefined, { what: 'the decision running' });
  // Worker 0 stops listening (a search slice that does not return).
  await s.evaluate(() => window.dogfight.pool.testHook(0, 'hang'));
  await new Promise((r) => setTimeout(r, 200));
  const freed = await latency(s, 'document.querySelector(\'[data-testid="reset"]\').click();', ALL_IDLE);
  figure('reset_hung_decision_workers_free_ms', freed, 'ms');
  assert.ok(freed < 1500, `the workers were free ${freed} ms after Reset`);
  assert.doesNotMatch(await s.byTestId('status').textContent(), /deciding/);
  await showPanel(s, 'setup');
  await s.byTestId('p1-tactic').selectOption('mg');
  await s.byTestId('step').click();
  await waitManeuvers(s, 1, 10_000);
  s.assertClean();
});

test('R8b. Reset during a study whose games cannot finish stops the study within a second', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Aiterations%3D1000000000&p2=mg&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0', { poolOptions: SLOW_WATCHDOG });
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('current');
  await setNumber(s, 'study-games', 4);
  await s.byTestId('study-run').click();
  await s.waitFor(() => window.dogfight.pool.slots.every((slot) => slot.task), undefined, { what: 'both workers busy with the study' });
  await new Promise((r) => setTimeout(r, 300));
  const stopped = await latency(
    s,
    'document.querySelector(\'[data-testid="reset"]\').click();',
    'return document.getElementById("study-eta").textContent === "cancelled" && !document.querySelector(\'[data-testid="study-run"]\').disabled;',
  );
  figure('reset_study_latency_ms', stopped, 'ms');
  assert.ok(stopped < 1000, `the study stopped ${stopped} ms after Reset`);
  const idle = await latency(s, '', ALL_IDLE);
  assert.ok(idle < 2000, `the workers were free ${idle} ms after Reset`);
  s.assertClean();
});

test('R9. a setup change during a long decision stops it within a second; the next step completes', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Atime-ms%3D3600000&p2=mg&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0', { poolOptions: SLOW_WATCHDOG });
  await s.byTestId('step').click();
  await s.waitFor(() => window.dogfight.pool.slots.every((slot) => slot.task), undefined, { what: 'the decision running' });
  await new Promise((r) => setTimeout(r, 300));
  const freed = await latency(
    s,
    'const sel = document.querySelector(\'[data-testid="p1-tactic"]\'); sel.value = "mg"; sel.dispatchEvent(new Event("change", { bubbles: true }));',
    ALL_IDLE,
  );
  figure('setup_change_decision_workers_free_ms', freed, 'ms');
  assert.ok(freed < 1000, `the workers were free ${freed} ms after the setup change`);
  await s.byTestId('step').click();
  await waitManeuvers(s, 1, 10_000);
  s.assertClean();
});
