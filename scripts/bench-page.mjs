#!/usr/bin/env node
/// What the tree view and the search's progress cost the search and the page:
/// one long timed search of the playground (headless chromium, as the e2e tests use it)
/// with the insight panel and its tree view shown, then hidden, alternating, several
/// times. For each run it prints the search's iterations/s (the decision's report) and
/// the page's longest main-thread tasks during the search (`longtask` entries). A
/// benchmark, run by hand, never by the test script; the figures of docs/performance.md
/// ("Tree view and progress") come from here.
///
///   node scripts/bench-page.mjs [--runs 3] [--tactic smcts:time-ms=5000] [--workers 1]
///     [--trace /tmp/trace.json]
///
/// `--workers`: root-parallel workers of the decision (the session's searchWorkers);
/// `--trace`: also records a Chrome trace of every run with the view shown (the first in
/// the file named, run k in NAME-k.json) and prints what ran in its tasks over 50 ms.

import { writeFile } from 'node:fs/promises';
import path from 'node:path';

import { launchBrowser } from '../tests/e2e/harness.mjs';
import { startServer } from './serve.mjs';

const opts = { runs: 3, tactic: 'smcts:time-ms=5000', workers: 1, trace: '' };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) {
  const key = argv[i].replace(/^--/, '');
  if (!(key in opts) || argv[i + 1] === undefined) throw new Error(`unknown or incomplete argument: ${argv[i]}`);
  opts[key] = typeof opts[key] === 'number' ? Number(argv[i + 1]) : argv[i + 1];
}

const LONG_MS = 50;

/** One decision of blue's search with the insight panel shown or hidden. */
async function oneRun(browser, base, shown, trace) {
  const context = await browser.newContext({ viewport: { width: 1440, height: 1000 }, serviceWorkers: 'block' });
  const page = await context.newPage();
  try {
    const hash = `p1=${encodeURIComponent(opts.tactic)}&p2=hold&seed=3`;
    await page.goto(new URL(`index.html#${hash}`, base).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.dogfight && 'ready' in window.dogfight, undefined, { timeout: 30_000 });
    await page.evaluate(() => window.dogfight.ready);
    await page.evaluate(([workers, show]) => {
      const s = window.dogfight.session;
      s.searchWorkers = workers;
      const panel = document.querySelector('.insight-panel');
      // Hidden: the panel takes no layout, so its canvases draw nothing (the views
      // still receive every snapshot, as a collapsed panel does).
      panel.hidden = !show;
      if (show) panel.scrollIntoView({ block: 'start' });
      const probe = { long: [] };
      window.__bench = probe;
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) probe.long.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask', buffered: false });
    }, [opts.workers, shown]);
    const cdp = trace ? await context.newCDPSession(page) : null;
    const events = [];
    if (cdp) {
      cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
      await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,v8.execute', transferMode: 'ReportEvents' });
    }
    // Playwright's own script is injected into the page on its first locator and first
    // waitForFunction (a 20-50 ms task of the page's main thread): done before the
    // run, so that the run's long tasks are the page's.
    await page.locator('[data-testid="step"]').waitFor();
    await page.waitForFunction(() => true);
    const t0 = await page.evaluate(() => performance.now());
    await page.locator('[data-testid="step"]').click();
    await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= 1, undefined, { timeout: 120_000, polling: 200 });
    // The decision's last frames (its final tree drawn) belong to the run.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    if (cdp) {
      const done = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
      await cdp.send('Tracing.end');
      await done;
    }
    const r = await page.evaluate((from) => {
      const d = window.dogfight.session.lastDecision[0];
      const tree = document.querySelector('[data-testid="tree-view"][data-player="1"]');
      return {
        iterations: d.report.iterations,
        nodes: d.report.nodes,
        elapsedMs: d.elapsedMs,
        shownNodes: Number(tree?.dataset.nodes ?? 0),
        long: window.__bench.long.filter((x) => x.start >= from).map((x) => x.duration).sort((a, b) => b - a),
      };
    }, t0);
    return { ...r, events };
  } finally {
    await context.close();
  }
}

/** The tasks over LONG_MS of a trace and the script functions that took most of each. */
function longTasks(events) {
  // The page's main thread only (the workers' threads run long slices by design).
  const main = new Set(events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  const tasks = events.filter((e) => e.ph === 'X' && e.name === 'RunTask' && e.dur > LONG_MS * 1000 && main.has(`${e.pid}:${e.tid}`));
  return tasks.map((t) => {
    const inside = events.filter((e) => e.ph === 'X' && e.pid === t.pid && e.tid === t.tid && e.ts >= t.ts && e.ts + (e.dur ?? 0) <= t.ts + t.dur && e !== t);
    const byName = new Map();
    for (const e of inside) {
      const fn = e.args?.data?.functionName || e.args?.data?.url?.split('/').pop() || e.name;
      const key = `${e.name}${fn && fn !== e.name ? ` ${fn}` : ''}`;
      byName.set(key, Math.max(byName.get(key) ?? 0, e.dur / 1000));
    }
    const top = [...byName].sort((a, b) => b[1] - a[1]).slice(0, 6).map(([k, ms]) => `${k} ${ms.toFixed(1)} ms`);
    return { ms: t.dur / 1000, top };
  });
}

const server = await startServer({ root: path.resolve('www') });
const browser = await launchBrowser();
try {
  const rows = [];
  for (let run = 0; run < opts.runs; run++) {
    // Alternating which goes first, so that a drift of the machine hits both alike.
    const order = run % 2 === 0 ? [true, false] : [false, true];
    for (const shown of order) {
      const trace = Boolean(opts.trace) && shown;
      const r = await oneRun(browser, server.url, shown, trace);
      const rate = r.iterations / (r.elapsedMs / 1000);
      rows.push({ shown, rate, ...r });
      console.log(`run ${run + 1} ${shown ? 'shown ' : 'hidden'}: ${Math.round(rate).toLocaleString('en')} iterations/s `
        + `(${r.iterations.toLocaleString('en')} in ${Math.round(r.elapsedMs)} ms, tree ${r.nodes.toLocaleString('en')} nodes, `
        + `view ${r.shownNodes.toLocaleString('en')}), longest tasks ${r.long.slice(0, 5).map((x) => Math.round(x)).join(', ') || 'none'} ms`);
      if (trace) {
        await writeFile(run === 0 ? opts.trace : opts.trace.replace(/(\.json)?$/, `-${run + 1}.json`), JSON.stringify({ traceEvents: r.events }));
        for (const t of longTasks(r.events)) console.log(`  task ${t.ms.toFixed(1)} ms: ${t.top.join('; ')}`);
      }
    }
  }
  const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  const on = rows.filter((r) => r.shown);
  const off = rows.filter((r) => !r.shown);
  const longest = (rs) => Math.max(0, ...rs.flatMap((r) => r.long));
  console.log(`\n| ${opts.tactic}, ${opts.workers} worker(s) | iterations/s (mean of ${on.length}) | longest main-thread task |`);
  console.log('|---|---|---|');
  console.log(`| view shown | ${Math.round(mean(on.map((r) => r.rate))).toLocaleString('en')} | ${Math.round(longest(on))} ms |`);
  console.log(`| view hidden | ${Math.round(mean(off.map((r) => r.rate))).toLocaleString('en')} | ${Math.round(longest(off))} ms |`);
  console.log(`| shown / hidden | ${(100 * mean(on.map((r) => r.rate)) / mean(off.map((r) => r.rate))).toFixed(1)} % | |`);
} finally {
  await browser.close();
  await server.close();
}
