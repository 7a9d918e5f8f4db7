/// End-to-end test of the page's memory: one ceiling for all the search trees of a
/// page, shared by its pool of workers (the core's `poolLimits`), whatever a tactic's
/// own `memory-mb` asks and however many workers the machine has; and the memory given
/// back on Reset (wasm memory never shrinks: the workers that grew are replaced). The
/// playground plays both sides with an endless search (10^10 iterations each, 1024 MiB
/// each) on a pool of 4 workers (the page is told of 4 cores). Measured: the workers'
/// wasm memory (`memory.buffer.byteLength`, as they report it to the pool) and the
/// resident memory of this browser's processes, before, at the peak and after Reset.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see this test fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

import { useBrowser, figure } from './harness.mjs';

const env = useBrowser();

const MiB = 2 ** 20;
const WORKERS = 4;
const SEARCH = 'smcts-m:iterations=10000000000,memory-mb=1024';

/// Resident memory of the browser this test started (every process below this one),
/// MiB.
function browserRssMiB() {
  const rows = execFileSync('ps', ['-e', '-o', 'pid=,ppid=,rss='], { encoding: 'utf8' })
    .split('\n').map((l) => l.trim().split(/\s+/).map(Number)).filter((r) => r.length === 3);
  const mine = new Set([process.pid]);
  // Descendants: parents come before children often but not always, so repeat.
  for (let grew = true; grew;) {
    grew = false;
    for (const [pid, ppid] of rows) {
      if (mine.has(ppid) && !mine.has(pid)) {
        mine.add(pid);
        grew = true;
      }
    }
  }
  return rows.filter(([pid]) => pid !== process.pid && mine.has(pid)).reduce((a, [, , rss]) => a + rss, 0) / 1024;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

test('the page\'s search trees share one memory ceiling across its workers, and Reset gives the memory back', { timeout: 300_000 }, async () => {
  const s = await env.open(null);
  await s.context.addInitScript((n) => Object.defineProperty(navigator, 'hardwareConcurrency', { get: () => n }), WORKERS);
  await s.goto(`#p1=${SEARCH}&p2=${SEARCH}`);
  await s.ready();
  const pool = () => s.evaluate(() => {
    const p = window.dogfight.pool;
    return { ...p.memory(), limits: p.limits ?? null, size: p.size, alive: p.alive(), recycled: p.recycled ?? 0, replaced: p.replaced };
  });
  const start = await pool();
  assert.equal(start.size, WORKERS);
  assert.deepEqual(await s.evaluate(() => window.dogfight.hashErrors()), [], 'the page takes the endless searches');
  const fresh = Math.max(...start.workers);
  const rss0 = browserRssMiB();
  figure('memory_page_rss_start', rss0.toFixed(0), 'MiB');
  figure('memory_workers_wasm_start', (start.bytes / MiB).toFixed(0), 'MiB');

  const limits = start.limits;
  assert.ok(limits, 'the pool has the core\'s limits');
  const ceiling = limits.pageMemoryMb * MiB;
  const slack = WORKERS * 32 * MiB;
  const trees = (/** @type {number} */ bytes) => bytes - WORKERS * fresh;

  await s.byTestId('play').click();
  // Sampled until the trees stand still (2 s without growth: the page of the breach
  // this test is for grew by gigabytes without pause), pass the ceiling, or 20 s.
  let peak = { bytes: 0, rss: 0 };
  let still = 0;
  const t0 = Date.now();
  while (Date.now() - t0 < 20_000) {
    await sleep(500);
    const p = await pool();
    still = p.bytes <= peak.bytes ? still + 1 : 0;
    peak = { bytes: Math.max(peak.bytes, p.bytes), rss: Math.max(peak.rss, browserRssMiB()) };
    if (trees(peak.bytes) > ceiling + slack || (trees(peak.bytes) > 0 && still >= 4)) break;
  }
  figure('memory_workers_wasm_peak', (peak.bytes / MiB).toFixed(0), 'MiB');
  figure('memory_page_rss_peak', peak.rss.toFixed(0), 'MiB');
  figure('memory_sampled_ms', Date.now() - t0, 'ms');
  // Both sides search on every worker: each worker holds two trees of its share. What
  // the workers hold beyond their fresh instances stays within the page's ceiling (with
  // room for each instance's working memory besides the trees).
  assert.ok(trees(peak.bytes) <= ceiling + slack, `the workers' trees hold ${(trees(peak.bytes) / MiB).toFixed(0)} MiB, more than the page's ${limits.pageMemoryMb} MiB`);
  assert.ok(peak.bytes > WORKERS * fresh, 'the searches did grow (or this test proves nothing)');

  await s.byTestId('reset').click();
  const t1 = Date.now();
  let after = await pool();
  while (Date.now() - t1 < 30_000) {
    after = await pool();
    if (after.alive === WORKERS && after.bytes <= WORKERS * (fresh + limits.keepMemoryMb * MiB)) break;
    await sleep(250);
  }
  figure('memory_workers_wasm_after_reset', (after.bytes / MiB).toFixed(0), 'MiB');
  figure('memory_reset_ms', Date.now() - t1, 'ms');
  await sleep(1000);
  figure('memory_page_rss_after_reset', browserRssMiB().toFixed(0), 'MiB');
  assert.equal(after.alive, WORKERS, 'every worker is up again');
  assert.ok(after.bytes <= WORKERS * (fresh + limits.keepMemoryMb * MiB), `after Reset the workers hold ${(after.bytes / MiB).toFixed(0)} MiB (fresh: ${(WORKERS * fresh / MiB).toFixed(0)} MiB)`);
  s.assertClean();
});
