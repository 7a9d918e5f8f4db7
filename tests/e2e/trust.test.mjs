/// End-to-end tests of small matters of trust in the playground: typed starts show
/// their whole value, labels of close aircraft stand apart, Space on the timeline
/// plays, the search tree by keyboard. Screenshots go to
/// tests/artifacts/trust-*.png.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, REPO } from './harness.mjs';
import { showPanel, waitManeuvers } from './page.mjs';

const env = useBrowser();

/// Room a number input's spin buttons may take beside its text (Firefox always shows them).
const SPIN = 18;

test('typed starts show their whole value, the longest a field allows too', { timeout: 90_000 }, async () => {
  // The longest values the fields take: metres to 1 mm within ±1e6 m, degrees to 0.01°
  // within ±1000 rad.
  const hash = '#s1=-999999.999,26.57,-57295.77,0&s2=-95.123,-1000.25,26.57,0';
  for (const width of [1440, 1280, 1024, 390]) {
    const s = await env.open(hash, { viewport: { width, height: 900 } });
    await s.ready();
    await showPanel(s, 'setup');
    const fields = await s.evaluate(() => {
      const ctx = /** @type {CanvasRenderingContext2D} */ (document.createElement('canvas').getContext('2d'));
      return [...document.querySelectorAll('[data-testid^="start1-"], [data-testid^="start2-"]')].map((el) => {
        const i = /** @type {HTMLInputElement} */ (el);
        const cs = getComputedStyle(i);
        ctx.font = cs.font;
        return {
          id: i.dataset.testid, value: i.value, text: ctx.measureText(i.value).width,
          room: i.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight),
          inside: i.closest('fieldset').getBoundingClientRect().right >= i.getBoundingClientRect().right,
        };
      });
    });
    assert.equal(fields.length, 6, 'north, east and heading of both starts');
    assert.deepEqual(fields.map((f) => f.value), ['-999999.999', '26.57', '-57295.77', '-95.123', '-1000.25', '26.57']);
    for (const f of fields) {
      assert.ok(f.room >= f.text + SPIN, `${width} px: ${f.id} "${f.value}" needs ${Math.ceil(f.text + SPIN)} px, has ${Math.floor(f.room)}`);
      assert.ok(f.inside, `${width} px: ${f.id} stays inside its fieldset`);
    }
    await s.byTestId('start1-x').scrollIntoViewIfNeeded();
    if (width === 1280) await s.screenshot('trust-start-fields');
    s.assertClean();
  }
});

test('labels of close aircraft in the arena stand apart (a screenshot to look at)', { timeout: 60_000 }, async () => {
  const s = await env.open('#s1=0,0,0,23&s2=0.25,0.2,10,23', { viewport: { width: 1280, height: 900 } });
  await s.ready();
  // At the fitted zoom of their cones the two are a few pixels apart.
  await s.screenshot('trust-close-labels');
  s.assertClean();
});

test('Space on the focused timeline plays and pauses', { timeout: 60_000 }, async () => {
  const s = await env.open('#p1=mg&p2=mg&seed=3&k=8', { viewport: { width: 1280, height: 900 } });
  await s.ready();
  await s.byTestId('step').click();
  await waitManeuvers(s, 1);
  const playing = () => s.evaluate(() => document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') === 'true');
  await s.byTestId('timeline').focus();
  assert.equal(await playing(), false, 'paused after a step');
  await s.page.keyboard.press(' ');
  await s.waitFor(() => document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') === 'true', undefined, { timeout: 5000, what: 'Space plays' });
  assert.equal(await s.evaluate(() => document.activeElement?.getAttribute('data-testid')), 'timeline', 'the slider keeps the focus');
  await s.page.keyboard.press(' ');
  await s.waitFor(() => document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') !== 'true', undefined, { timeout: 5000, what: 'Space pauses' });
  assert.equal(await playing(), false);
  s.assertClean();
});

test('the search tree by keyboard: Tab to it, arrows choose a node, Enter opens it, the choice is said', { timeout: 90_000 }, async () => {
  const s = await env.open(`#p1=${encodeURIComponent('smcts-m:iterations=2000')}&p2=hold&seed=3`, { viewport: { width: 1440, height: 900 } });
  await s.ready();
  await s.byTestId('step').click();
  await waitManeuvers(s, 1, 30_000);
  const tree = '[data-testid="tree-view"][data-player="1"]';
  await s.waitFor((sel) => document.querySelector(sel)?.dataset.live === 'false' && Number(document.querySelector(sel).dataset.nodes) > 9, tree, { what: 'the final blue tree' });
  await showPanel(s, 'insight');
  const canvas = s.page.locator(`${tree} canvas`);
  await canvas.scrollIntoViewIfNeeded();
  assert.equal(await canvas.evaluate((c) => c.tabIndex), 0, 'the tree is in the tab order');
  const said = () => s.evaluate((sel) => document.querySelector(`${sel} [data-testid="tree-selection"]`).textContent, tree);
  assert.equal(await s.evaluate((sel) => document.querySelector(`${sel} [data-testid="tree-selection"]`).getAttribute('aria-live'), tree), 'polite');
  await canvas.focus();
  await s.page.keyboard.press('ArrowDown');
  assert.match(await said(), /^Selected: root, depth 0, [\d,]+ visits/);
  await s.page.keyboard.press('ArrowDown');
  const child = await said();
  assert.match(child, /^Selected: [LHR]\/[LHR], depth 1, [\d,]+ visits, blue's mean value \d\.\d\d\. Enter opens it\.$/);
  await s.page.keyboard.press('ArrowRight');
  const sibling = await said();
  assert.match(sibling, /^Selected: [LHR]\/[LHR], depth 1/);
  assert.notEqual(sibling, child, 'right: the next sibling');
  const detail = `${tree} ~ [data-testid="node-detail"]`;
  assert.equal(await s.evaluate((sel) => document.querySelector(sel)?.hidden ?? true, detail), true, 'moving opens nothing');
  await s.page.keyboard.press('Enter');
  await s.waitFor((sel) => { const d = document.querySelector(sel); return d && !d.hidden && d.querySelectorAll('[data-testid="node-marginals"]').length === 2; }, detail, { what: 'the node detail' });
  const heading = await s.evaluate((sel) => document.querySelector(sel).querySelector('h4').textContent, detail);
  assert.ok(heading.startsWith(`Node ${sibling.match(/^Selected: ([LHR]\/[LHR])/)[1]}`), `Enter opens the node selected: ${heading}`);
  assert.match(await said(), /opened below/);
  assert.equal(await s.evaluate(() => document.activeElement?.tagName), 'CANVAS', 'the tree keeps the focus');
  await s.page.keyboard.press('ArrowUp');
  assert.match(await said(), /^Selected: root/);
  // axe-core (installed by scripts/e2e.sh) on the focusable tree and its live line.
  await s.page.evaluate(readFileSync(path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js'), 'utf8'));
  const violations = await s.evaluate(async (sel) => (await window.axe.run(document.querySelector(sel))).violations.map((v) => v.id), tree);
  assert.deepEqual(violations, [], 'axe on the tree view');
  await s.screenshot('trust-tree-keyboard');
  s.assertClean();
});
