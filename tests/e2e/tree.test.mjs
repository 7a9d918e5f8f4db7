/// End-to-end tests of the search tree view: the searching side's
/// tree under its card in the insight panel, deeper than the root's joint actions at a
/// 2,000-iteration budget, and growing while a timed search runs. Screenshots go to
/// tests/artifacts/ (tree-desk, tree-phone).

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { useBrowser, figure } from './harness.mjs';
import { pageHelpers, showPanel } from './page.mjs';

const env = useBrowser({ viewport: { width: 1440, height: 900 } });
const { openPage } = pageHelpers(env);
const PHONE = { width: 390, height: 844 };

/// The paper's M_tree = 9 caps the tree at the root's joint actions; any budget set
/// replaces that cap.
const BIG = 'smcts-m:iterations=2000';
const TIMED = 'smcts-m:time-ms=1500';
const hash = (p1) => `p1=${encodeURIComponent(p1)}&p2=hold&seed=3`;

const BLUE_TREE = '[data-testid="tree-view"][data-player="1"]';

/// The blue tree view's data-nodes / data-depth / data-live and whether it shows.
const treeState = (s) => s.evaluate((sel) => {
  const el = document.querySelector(sel);
  return el && { nodes: Number(el.dataset.nodes), depth: Number(el.dataset.depth), live: el.dataset.live, hidden: el.hidden || el.closest('[hidden]') !== null, text: el.textContent };
}, BLUE_TREE);

/// One maneuver of both sides, waited for (the decision is in when data-maneuvers is 1).
async function stepOnce(s) {
  await s.byTestId('step').click();
  await s.waitFor(() => Number(document.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= 1, undefined, { timeout: 30_000, what: 'one maneuver flown' });
}

test('a 2,000-iteration search shows a tree of more than 9 nodes and depth >= 2', async () => {
  const s = await openPage(hash(BIG));
  await showPanel(s, 'insight');
  await stepOnce(s);
  await s.waitFor((sel) => Number(document.querySelector(sel)?.dataset.nodes) > 0, BLUE_TREE, { what: 'the blue tree view filled' });
  const t = await treeState(s);
  assert.ok(t, 'a tree view for blue');
  assert.equal(t.hidden, false, 'it shows');
  assert.ok(t.nodes > 9, `more nodes than the root's joint actions: ${t.nodes}`);
  assert.ok(t.depth >= 2, `depth ${t.depth}`);
  assert.match(t.text, /Depth \d+/);
  assert.match(t.text, /iterations\/s/);
  // Red holds: no search, no tree.
  const red = await s.evaluate(() => document.querySelector('[data-testid="tree-view"][data-player="2"]')?.hidden);
  assert.equal(red, true, 'no tree for a side that does not search');
  await s.evaluate((sel) => document.querySelector(sel).scrollIntoView({ block: 'center' }), BLUE_TREE);
  await s.screenshot('tree-desk');
  await s.page.setViewportSize(PHONE);
  await s.evaluate((sel) => document.querySelector(sel).scrollIntoView({ block: 'center' }), BLUE_TREE);
  await s.screenshot('tree-phone');
  s.assertClean();
});

test('the tree grows while a timed search runs: data-nodes rises between progress updates', async () => {
  const s = await openPage(hash(TIMED));
  await showPanel(s, 'insight');
  // Every value data-nodes takes while the search is live, with the time it took it.
  await s.evaluate((sel) => {
    const seen = [];
    window.__tree = seen;
    new MutationObserver(() => {
      const el = document.querySelector(sel);
      if (el) seen.push({ nodes: Number(el.dataset.nodes), live: el.dataset.live, text: el.querySelector('.tree-view-stats')?.textContent, t: performance.now() });
    }).observe(document.querySelector('[data-testid="insight-panel"], #insight') ?? document.body, { attributes: true, subtree: true, attributeFilter: ['data-nodes', 'data-live'] });
  }, BLUE_TREE);
  await s.startProbe();
  const t0 = await s.evaluate(() => performance.now());
  await stepOnce(s);
  const t1 = await s.evaluate(() => performance.now());
  const probe = await s.stopProbe(t0, t1);
  const seen = await s.evaluate(() => window.__tree);
  const live = seen.filter((x) => x.live === 'true').map((x) => x.nodes);
  assert.ok(live.length >= 2, `at least two live snapshots: ${JSON.stringify(seen.map((x) => [x.nodes, x.live]))}`);
  assert.ok(live.some((n, k) => k > 0 && n > live[k - 1]), `the node count grows: ${live.join(', ')}`);
  const last = seen.filter((x) => x.live === 'false').pop();
  assert.ok(last && last.nodes >= live[live.length - 1], 'the final tree is at least the last live one');
  const longest = Math.max(0, ...probe.longTasks.map((x) => x.duration));
  figure('tree view: longest main-thread task during a 1.5 s search', longest.toFixed(0), 'ms');
  figure('tree view: live snapshots shown during a 1.5 s search', live.length);
  figure('tree view: stats at the end', JSON.stringify(last.text));
  s.assertClean();
});

test('clicking a node of the tree shows its two marginal tables and its matrix, and flies its line', async () => {
  const s = await openPage(hash(BIG));
  await showPanel(s, 'insight');
  await stepOnce(s);
  await s.waitFor((sel) => document.querySelector(sel)?.dataset.live === 'false' && Number(document.querySelector(sel).dataset.nodes) > 9, BLUE_TREE, { what: 'the final blue tree' });
  await s.evaluate(() => {
    window.__ghosts = [];
    window.dogfight.session.on('ghosts', (g) => window.__ghosts.push(g.ghosts.length));
  });
  const canvas = s.page.locator(`${BLUE_TREE} canvas`);
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  // The first cell of the second row: the root's most visited joint child.
  const rows = Number(await s.evaluate((sel) => document.querySelector(sel).dataset.depth, BLUE_TREE));
  const rowH = box.height / Math.min(12, rows + 1);
  await canvas.click({ position: { x: 4, y: rowH * 1.5 } });
  const detail = `${BLUE_TREE} ~ [data-testid="node-detail"]`;
  await s.waitFor((sel) => { const d = document.querySelector(sel); return d && !d.hidden && d.querySelectorAll('[data-testid="node-marginals"]').length === 2; }, detail, { what: 'the node detail' });
  const shown = await s.evaluate((sel) => {
    const d = document.querySelector(sel);
    return {
      heading: d.querySelector('h4').textContent,
      tables: [...d.querySelectorAll('[data-testid="node-marginals"]')].map((t) => t.querySelectorAll('tbody tr').length),
      head: d.querySelector('[data-testid="node-marginals"] thead').textContent,
      matrix: !d.querySelector('[data-testid="node-matrix"]').closest('figure').hidden,
      matrixLabel: d.querySelector('[data-testid="node-matrix"]').getAttribute('aria-label'),
    };
  }, detail);
  assert.match(shown.heading, /Node [LHR]\/[LHR]/);
  assert.deepEqual(shown.tables, [3, 3], 'three maneuvers in each player\'s marginals');
  assert.match(shown.head, /mean q/);
  assert.match(shown.head, /exploration bonus/, 'UCB1\'s terms');
  assert.equal(shown.matrix, true, 'the joint matrix shows');
  assert.ok(shown.matrixLabel && shown.matrixLabel.length > 0, 'the matrix is drawn with a description');
  const ghosts = await s.evaluate(() => window.__ghosts);
  assert.deepEqual(ghosts, [1], 'the node\'s line flown as one ghost track');
  await s.page.locator(detail).scrollIntoViewIfNeeded();
  await s.screenshot('tree-node-desk');
  await s.page.setViewportSize(PHONE);
  await s.page.locator(detail).scrollIntoViewIfNeeded();
  await s.screenshot('tree-node-phone');
  s.assertClean();
});

test('"bigger search" sets a 2,000-iteration budget next to the paper\'s', async () => {
  const s = await openPage('p1=smcts-m&p2=hold&seed=3');
  await s.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  // The button and its note are the core's preset, the note visible beside the button.
  const shown = await s.evaluate(() => {
    const preset = window.dogfight.session.wasm.describe().presets.biggerSearch;
    const button = document.querySelector('[data-testid="p1-bigger-search"]');
    const note = document.querySelector('[data-testid="p1-bigger-search-note"]');
    return { preset, label: button.textContent, note: note.textContent, visible: note.checkVisibility() && button.checkVisibility() };
  });
  assert.equal(shown.visible, true, 'the M_tree note shows next to the button');
  assert.match(shown.note, /M_tree = 9/);
  assert.match(shown.label, /^Bigger search: 2,000 iterations$/);
  assert.deepEqual([shown.label, shown.note], [shown.preset.label, shown.preset.note], 'the core\'s words');
  await s.byTestId('p1-bigger-search').click();
  await s.waitFor(() => window.dogfight.setup().p1 !== 'smcts-m', undefined, { what: 'the tactic changed' });
  assert.equal((await s.evaluate(() => window.dogfight.setup())).p1, 'smcts-m:iterations=2000');
  s.assertClean();
});

test('the principal line is spelled out by the core after a search decision, as long as the report\'s line', async () => {
  const s = await openPage(hash(BIG));
  await showPanel(s, 'insight');
  await stepOnce(s);
  await s.waitFor(() => document.querySelector('[data-testid="insight-line-1"]')?.textContent.includes(' s: '), undefined, { what: 'the spelled-out line' });
  const got = await s.evaluate(() => {
    const el = document.querySelector('[data-testid="insight-line-1"]');
    const d = window.dogfight.session.lastDecision[0];
    return { text: el.textContent, steps: Number(el.dataset.steps), line: d.report.principalLine.length, short: el.nextElementSibling?.textContent ?? '' };
  });
  const parts = got.text.split('; ');
  assert.ok(got.line >= 2, `a line deeper than the root: ${got.line}`);
  assert.equal(parts.length, got.line, `one step per joint maneuver of the report's line: ${got.text}`);
  assert.equal(got.steps, got.line);
  parts.forEach((p, k) => assert.match(p, new RegExp(`^${k + 1} s: blue (left|hold|right), red (left|hold|right)$`), p));
  assert.match(got.short, /^ \([LHR]\/[LHR](, [LHR]\/[LHR])*/, 'the short form beside it');
  // The ghost track of that line, its maneuver ends marked "+1 s", "+2 s", ...
  await s.evaluate(() => document.querySelector('[data-testid="arena"]').scrollIntoView({ block: 'center' }));
  await s.screenshot('tree-ghost-marks');
  s.assertClean();
});

test('two workers in parallel: the merged tree, its counts, and a node merged from both', async () => {
  const s = await openPage(hash(BIG));
  await showPanel(s, 'insight');
  const size = await s.evaluate(() => window.dogfight.session.pool.size);
  assert.ok(size >= 2, `the pool has ${size} workers`);
  await s.evaluate(() => { window.dogfight.session.searchWorkers = 2; });
  await stepOnce(s);
  await s.waitFor((sel) => document.querySelector(sel)?.dataset.live === 'false' && Number(document.querySelector(sel).dataset.nodes) > 9, BLUE_TREE, { what: 'the final merged tree' });
  const t = await treeState(s);
  const d = await s.evaluate(() => {
    const x = window.dogfight.session.lastDecision[0];
    return { workers: x.workers, nodes: x.report.nodes, iterations: x.report.iterations, rootVisits: x.tree.rootVisits, shown: x.tree.nodes.length, depth: x.tree.maxDepth, treeNodes: x.tree.treeNodes };
  });
  assert.equal(d.workers, 2);
  assert.match(t.text, /2 workers searched in parallel: merged tree/);
  assert.equal(d.rootVisits, 4000, 'both workers\' 2,000 iterations at the merged root');
  assert.equal(t.nodes, d.treeNodes, 'data-nodes: the merged tree\'s');
  assert.equal(t.depth, d.depth);
  assert.ok(d.treeNodes > 2000 && d.treeNodes <= 4000, `both trees' nodes: ${d.treeNodes}`);
  assert.ok(d.shown <= 2000);
  // Open the root's most visited child: both workers expanded it.
  const canvas = s.page.locator(`${BLUE_TREE} canvas`);
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const rowH = box.height / Math.min(12, t.depth + 1);
  await canvas.click({ position: { x: 4, y: rowH * 1.5 } });
  const detail = `${BLUE_TREE} ~ [data-testid="node-detail"]`;
  await s.waitFor((sel) => { const el = document.querySelector(sel); return el && !el.hidden && el.querySelector('h4')?.textContent.includes('workers merged'); }, detail, { what: 'the merged node detail' });
  const heading = await s.evaluate((sel) => document.querySelector(sel).querySelector('h4').textContent, detail);
  assert.match(heading, /^Node [LHR]\/[LHR] \(2 workers merged\)$/);
  // The spelled-out line, the merged tree and the merged node, in one view.
  await s.page.setViewportSize({ width: 1440, height: 1300 });
  await s.evaluate(() => document.querySelector('[data-testid="insight-line-1"]').scrollIntoView({ block: 'start' }));
  await s.screenshot('tree-merged');
  s.assertClean();
});
