/// The widget in Firefox ESR (firefox.mjs): on the page's own origin, and hot-linked from
/// another origin, where Firefox creates the module worker and refuses it afterwards
/// with an error event (Chromium refuses at once), so the pool must start its workers
/// again from blobs. Both play maneuvers with live workers and log no problem.

import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import os from 'node:os';
import { mkdtemp, writeFile, rm } from 'node:fs/promises';

import { REPO, TIMEOUTS, figure } from './harness.mjs';
import { useFirefox } from './firefox.mjs';
import { startServer } from '../../scripts/serve.mjs';

const WWW = process.env.E2E_WWW ? path.resolve(process.env.E2E_WWW) : path.join(REPO, 'www');
const ff = useFirefox();

/// The widget's folder on one loopback origin, test pages on another (another port).
let widgetServer = null;
let pagesServer = null;
let pagesDir = null;
async function servers() {
  if (!widgetServer) {
    widgetServer = await startServer({ root: WWW });
    pagesDir = await mkdtemp(path.join(os.tmpdir(), 'firefox-pages-'));
    pagesServer = await startServer({ root: pagesDir });
  }
  return { widget: widgetServer.url, pages: pagesServer.url };
}
after(async () => {
  await widgetServer?.close();
  await pagesServer?.close();
  if (pagesDir) await rm(pagesDir, { recursive: true, force: true });
});

const widgetPage = (src) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>widget in Firefox</title><link rel="icon" href="data:,">
<script type="module" src="${src}"></script></head>
<body><smcts-dogfight id="w" case="II" seed="3" autoplay speed="4" controls="minimal" show="arena,insight"></smcts-dogfight></body></html>`;

/// Waits for the widget to be up and to have flown `n` maneuvers; returns the ms to ready.
async function playsManeuvers(s, n) {
  const t0 = Date.now();
  await s.waitFor(() => customElements.get('smcts-dogfight') !== undefined && document.querySelector('#w') !== null, undefined, { what: '#w defined' });
  await s.evaluate(() => document.querySelector('#w').ready.then(() => true), undefined, TIMEOUTS.ready, '#w.ready');
  const readyMs = Date.now() - t0;
  await s.waitFor(
    (n) => Number(document.querySelector('#w')?.shadowRoot?.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= n,
    n,
    { timeout: 30_000, what: `#w data-maneuvers >= ${n}` },
  );
  return readyMs;
}

/// The page's worker pool (the runtime module the widget loaded, from `base`): live
/// workers, replacements, and whether it had to start them from blobs.
const poolState = (s, base) => s.evaluate((url) => import(url).then(({ poolState }) => {
  const { pool } = poolState();
  return pool && { alive: pool.alive(), size: pool.size, replaced: pool.replaced, broken: pool.broken ?? null, blob: pool.blobWorkers === true };
}), `${base}runtime.js`);

test('the widget plays in Firefox from its own origin', { timeout: 90_000 }, async () => {
  const { widget } = await servers();
  const s = await ff.open(`${widget}course-example.html`);
  await s.waitFor(() => customElements.get('smcts-dogfight') !== undefined, undefined, { what: 'defined' });
  await s.evaluate(() => customElements.whenDefined('smcts-dogfight').then(() => Promise.all([...document.querySelectorAll('smcts-dogfight')].map((w) => w.ready))).then(() => true), undefined, TIMEOUTS.ready, 'every widget ready');
  const pool = await poolState(s, widget);
  assert.equal(pool.blob, false, 'same origin: module workers');
  assert.equal(pool.alive, pool.size);
  s.assertClean();
});

test('a widget hot-linked from another origin starts its workers in Firefox and plays', { timeout: 90_000 }, async () => {
  const { widget, pages } = await servers();
  assert.notEqual(new URL(widget).origin, new URL(pages).origin, 'two origins');
  await writeFile(path.join(pagesDir, 'cross-origin.html'), widgetPage(`${widget}widget.js`));
  const s = await ff.open(`${pages}cross-origin.html`);
  const readyMs = await playsManeuvers(s, 2);
  figure('firefox_cross_origin_widget_ready', readyMs, 'ms');
  const pool = await poolState(s, widget);
  assert.ok(pool, 'the widget holds the page\'s pool');
  assert.equal(pool.broken, null, 'the pool is not broken');
  assert.equal(pool.alive, pool.size, `every worker alive: ${JSON.stringify(pool)}`);
  assert.equal(pool.replaced, 0, `no worker died: ${JSON.stringify(pool)}`);
  const fromWidget = s.requests.filter((u) => u.startsWith(widget)).map((u) => new URL(u).pathname);
  assert.ok(fromWidget.includes('/worker.js'), `the workers' module came from the widget's origin: ${fromWidget.join(', ')}`);
  assert.equal(pool.blob, true, 'the workers were started from blobs');
  // Not even a refused module worker is logged: the pool knew before trying.
  s.assertClean();
  await s.screenshot('firefox-cross-origin-widget');
});
