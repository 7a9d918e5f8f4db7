#!/usr/bin/env node
/// Loading times of the playground or the course page on a throttled link (headless
/// chromium, as the e2e tests use it): when the markup shows (status line and arena
/// visible), when the arena is first drawn and when Play is enabled, each from the
/// navigation's start, and the bytes transferred. The figures of docs/performance.md
/// ("Loading") come from here.
///
///   node scripts/measure-load.mjs [--root www] [--page index.html] [--runs 2]
///     [--kbit 1600] [--latency 150] [--serve scripts/serve.mjs]
///
/// `--serve` is the server module to use (its `startServer`), so that an older
/// checkout's server and page can be measured the same way.

import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchBrowser } from '../tests/e2e/harness.mjs';

const opts = { root: 'www', page: 'index.html', runs: 2, kbit: 1600, latency: 150, serve: 'scripts/serve.mjs' };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i += 2) {
  const key = argv[i].replace(/^--/, '');
  if (!(key in opts) || argv[i + 1] === undefined) throw new Error(`unknown or incomplete argument: ${argv[i]}`);
  opts[key] = typeof opts[key] === 'number' ? Number(argv[i + 1]) : argv[i + 1];
}

const { startServer } = await import(pathToFileURL(path.resolve(opts.serve)).href);
const server = await startServer({ root: path.resolve(opts.root) });
const browser = await launchBrowser();
try {
  for (let run = 0; run < opts.runs; run++) {
    const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
    const bytesPerSecond = (opts.kbit * 1000) / 8;
    await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: opts.latency, downloadThroughput: bytesPerSecond, uploadThroughput: bytesPerSecond });
    await page.addInitScript(() => {
      const t = { markup: null, drawn: null, ready: null };
      window.__load = t;
      // The page's playground, or the first widget's.
      const root = () => document.querySelector('smcts-dogfight')?.shadowRoot ?? document;
      const poll = () => {
        const r = root();
        const now = performance.now();
        const status = r.querySelector('[data-testid="status"]');
        const arena = r.querySelector('[data-testid="arena"]');
        if (!t.markup && status?.checkVisibility() && arena && arena.getBoundingClientRect().height > 50) t.markup = now;
        if (!t.drawn && arena && arena.width > 10) {
          // Drawn: some pixel that is not the blank background.
          const d = arena.getContext('2d').getImageData(0, 0, arena.width, arena.height).data;
          for (let i = 0; i < d.length; i += 4 * 97) {
            if (d[i + 3] && (d[i] < 200 || d[i + 1] < 200)) {
              t.drawn = now;
              break;
            }
          }
        }
        const play = r.querySelector('[data-testid="play"]');
        if (!t.ready && t.drawn && play && !play.disabled) t.ready = now;
        if (!t.ready) setTimeout(poll, 20);
      };
      poll();
    });
    await page.goto(new URL(opts.page, server.url).href, { waitUntil: 'commit' });
    await page.waitForFunction(() => window.__load?.ready, undefined, { timeout: 120_000, polling: 100 });
    const r = await page.evaluate(() => ({
      ...window.__load,
      fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? null,
      bytes: performance.getEntriesByType('resource').reduce((a, e) => a + e.transferSize, 0) + performance.getEntriesByType('navigation')[0].transferSize,
    }));
    const ms = (v) => (v === null ? '-' : `${Math.round(v)} ms`);
    console.log(`${opts.page} run ${run + 1}: first paint ${ms(r.fcp)}, markup ${ms(r.markup)}, arena drawn ${ms(r.drawn)}, Play enabled ${ms(r.ready)}, ${Math.round(r.bytes / 1000)} kB transferred`);
    await context.close();
  }
} finally {
  await browser.close();
  await server.close();
}
