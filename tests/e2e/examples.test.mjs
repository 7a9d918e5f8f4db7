/// The single-module demos of examples/ (outside the deployable www/), served as
/// scripts/playground.sh serves them: www/ at /, examples/ at /examples/ and www/
/// again at /www/, where their `../www/` imports land. Each loads cleanly and shows
/// what it demonstrates.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';

import { useBrowser, REPO } from './harness.mjs';

const env = useBrowser({
  mounts: { '/examples/': path.join(REPO, 'examples'), '/www/': path.join(REPO, 'www') },
});

/// Opens `examples/<file>`, waits for `ready` in the page, screenshots it and checks it is clean.
async function demo(file, ready, what) {
  const s = await env.open(`examples/${file}`);
  await s.waitFor(ready, undefined, { what, timeout: 20_000 });
  assert.ok(s.requests.some((u) => u.includes('/www/')), `${file} imports from ../www/`);
  await s.screenshot(`example-${path.basename(file.split('?')[0], '.html')}`);
  s.assertClean();
  return s;
}

test('examples/arena-demo.html draws a synthetic engagement with the arena module', { timeout: 60_000 }, async () => {
  const s = await demo('arena-demo.html', () => window.demo?.frameCount() > 1, 'the demo track');
  assert.ok(await s.evaluate(() => window.demo.arena.duration) > 0);
});

test('examples/charts-demo.html draws the charts and the insight panel', { timeout: 60_000 }, async () => {
  const s = await demo('charts-demo.html', () => document.querySelectorAll('canvas[aria-label]').length > 2, 'labelled charts');
  assert.equal(await s.evaluate(() => document.getElementById('errors')?.textContent ?? ''), '', 'the demo caught no error');
  assert.match(await s.evaluate(() => document.querySelector('canvas[aria-label]').getAttribute('aria-label')), /Case I/);
});

test('examples/controls-demo.html builds the setup form', { timeout: 60_000 }, async () => {
  const s = await demo('controls-demo.html', () => !!window.controlsDemo, 'the form');
  assert.equal(await s.page.locator('[data-testid="p1-tactic"]').count(), 1);
});

test('examples/matrix-demo.html runs the engine on rock-paper-scissors with the wasm from ../www/pkg/', { timeout: 90_000 }, async () => {
  const s = await demo('matrix-demo.html?run=1&iterations=1000', () => document.body.dataset.done === '1000', 'the matrix run');
  assert.ok(s.requests.some((u) => u.endsWith('/www/pkg/smcts_dogfight_bg.wasm')), 'the wasm from www/pkg');
});
