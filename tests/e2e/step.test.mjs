/// End-to-end tests of the step mode ("one iteration at a time"):
/// under the searching side's card, each click of "Step one iteration" runs one traced
/// iteration of the core's search in a worker and shows its four phases in order, and
/// the root gains exactly one visit per click; the playout is drawn as a ghost track and
/// the backup lists the marginals it changed. Also in a widget of the course page.
/// Screenshots go to tests/artifacts/ (step-desk, step-phone, step-course).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';
import { pageHelpers, showPanel } from './page.mjs';

const env = useBrowser({ viewport: { width: 1440, height: 900 } });
const { openPage } = pageHelpers(env);
const PHONE = { width: 390, height: 844 };
const PHASES = ['selection', 'expansion', 'playout', 'backup'];

const HASH = `p1=${encodeURIComponent('smcts-m:iterations=2000')}&p2=hold&seed=3`;
const PANEL = '[data-testid="step-mode"][data-player="1"]';
const AXE = path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js');

/// axe-core's violations inside the open step panel, showing phase `phase`.
async function axeOnPanel(s, phase) {
  await s.page.locator(`${PANEL} .step-phase-tab[data-phase="${phase}"]`).click();
  return s.evaluate(async (sel) => (await window.axe.run(document.querySelector(sel))).violations.map((v) => ({
    id: v.id, nodes: v.nodes.slice(0, 3).map((n) => `${n.target.join(' >> ')}: ${n.failureSummary?.split('\n')[1]?.trim() ?? ''}`),
  })), PANEL, 30_000);
}

/// Records, in order, every value the panel's data-iteration, data-root-visits and its
/// phase's data-phase take (a MutationObserver with the old values: a value set and
/// replaced within one task is recorded too). `root` is where the panel is: the
/// document or a widget's shadow root (found by `host`).
async function watch(s, host = null) {
  await s.evaluate(([panel, host]) => {
    const root = host ? document.querySelector(host).shadowRoot : document;
    const el = root.querySelector(panel);
    const phase = el.querySelector('[data-testid="iteration-phase"]');
    const records = [];
    const obs = new MutationObserver((list) => records.push(...list));
    obs.observe(el, { attributes: true, attributeOldValue: true, attributeFilter: ['data-iteration', 'data-root-visits'] });
    obs.observe(phase, { attributes: true, attributeOldValue: true, attributeFilter: ['data-phase'] });
    // Each record's new value is the old value of the next record of its attribute (or
    // the value now).
    window.__steps = () => {
      records.push(...obs.takeRecords());
      return records.map((r, i) => {
        const next = records.slice(i + 1).find((q) => q.target === r.target && q.attributeName === r.attributeName);
        return [r.attributeName, next ? next.oldValue : r.target.getAttribute(r.attributeName)];
      });
    };
  }, [PANEL, host]);
}

/// The recorded values, grouped per iteration: `[{ iteration, rootVisits, phases }]`.
async function iterations(s) {
  const events = await s.evaluate(() => window.__steps());
  const out = [];
  for (const [attr, value] of events) {
    if (attr === 'data-iteration') out.push({ iteration: Number(value), rootVisits: NaN, phases: [] });
    else if (attr === 'data-root-visits') { if (out.length) out.at(-1).rootVisits = Number(value); }
    else if (out.length) out.at(-1).phases.push(value);
  }
  return out;
}

/// Asserts `n` iterations, numbered 1..n, each through the four phases in order, the
/// root one visit more each time.
function assertIterations(seen, n) {
  assert.equal(seen.length, n, `${n} iterations: ${JSON.stringify(seen)}`);
  seen.forEach((it, k) => {
    assert.equal(it.iteration, k + 1, 'numbered one by one');
    assert.deepEqual(it.phases, PHASES, `iteration ${it.iteration} showed the four phases in order`);
  });
  const deltas = seen.slice(1).map((it, k) => it.rootVisits - seen[k].rootVisits);
  assert.deepEqual(deltas, Array(n - 1).fill(1), `the root's visits rise by exactly one per iteration: ${seen.map((it) => it.rootVisits)}`);
  assert.ok(seen.every((it) => Number.isInteger(it.rootVisits) && it.rootVisits >= 1));
}

test('four clicks of "step one iteration": four iterations, each through selection, expansion, playout and backup; the root one visit more each', async () => {
  const s = await openPage(HASH);
  await showPanel(s, 'step');
  await s.waitFor((sel) => document.querySelector(sel)?.open && !document.querySelector(sel).hidden, PANEL, { what: 'the step panel open' });
  await watch(s);
  const step = s.page.locator(`${PANEL} [data-testid="iteration-step"]`);
  assert.equal(await step.textContent(), 'Step one iteration');
  // Each click once the previous iteration is in: the later ones land while its phases
  // are still playing.
  for (let k = 1; k <= 4; k++) {
    await step.click();
    await s.waitFor(([sel, k]) => Number(document.querySelector(sel).dataset.iteration) === k, [PANEL, k], { what: `iteration ${k}` });
  }
  await s.waitFor((sel) => document.querySelector(`${sel} [data-testid="iteration-phase"]`).dataset.phase === 'backup', PANEL, { what: 'the last backup' });
  const seen = await iterations(s);
  assertIterations(seen, 4);
  figure('step mode: root visits after four clicks', seen.at(-1).rootVisits);

  const shown = await s.evaluate((sel) => {
    const p = document.querySelector(sel);
    const q = (id) => p.querySelector(`[data-testid="${id}"]`);
    return {
      phaseText: q('iteration-phase').textContent,
      rows: [...p.querySelectorAll('[data-testid="iteration-backup"] tbody tr')].map((tr) => [...tr.children].map((c) => c.textContent)),
      ghosts: document.querySelector('[data-testid="arena"]').dataset.ghosts,
      ghost: Number(p.dataset.ghost),
      treeNodes: Number(q('step-tree').dataset.nodes),
      marked: Number(q('step-tree').dataset.marked),
      pressed: [...p.querySelectorAll('.step-phase-tab[aria-pressed="true"]')].map((b) => b.dataset.phase),
    };
  }, PANEL);
  assert.equal(shown.phaseText, 'Phase 4 of 4: backup');
  assert.deepEqual(shown.pressed, ['backup']);
  // The backup: each node of the path, both aircraft's marginal of their maneuver, before -> after.
  assert.ok(shown.rows.length >= 2 && shown.rows.length % 2 === 0, JSON.stringify(shown.rows));
  assert.ok(shown.rows.some((r) => /^Blue: (left|hold|right)$/.test(r[1])) && shown.rows.some((r) => /^Red: (left|hold|right)$/.test(r[1])), JSON.stringify(shown.rows));
  for (const [, , visits, mean] of shown.rows) {
    const [before, after] = visits.split(' \u2192 ').map(Number);
    assert.equal(after, before + 1, `a marginal's visits rose by one: ${visits}`);
    assert.match(mean, /^\d\.\d{3} \u2192 \d\.\d{3} \([+\u2212]\d\.\d{3}\)$/);
  }
  assert.match(shown.rows.at(-1)[0], /^the root \(visits \d+ \u2192 \d+\)$/, 'the root is backed up last');
  // The playout flown in the arena as one ghost track, the path outlined on the tree.
  assert.equal(shown.ghosts, '1', 'one ghost track drawn in the arena');
  assert.ok(shown.ghost >= 1, `the ghost's line has ${shown.ghost} maneuvers`);
  assert.equal(shown.treeNodes, 4, 'one node added per iteration');
  assert.ok(shown.marked >= 2, `the path's cells outlined: ${shown.marked}`);

  // Back to the selection: each level's choices and why; then the playout's table.
  await s.page.locator(`${PANEL} .step-phase-tab[data-phase="selection"]`).click();
  const sel = await s.evaluate((p) => ({
    phase: document.querySelector(`${p} [data-testid="iteration-phase"]`).dataset.phase,
    items: [...document.querySelectorAll(`${p} [data-testid="iteration-selection"] > li`)].map((li) => li.textContent),
  }), PANEL);
  assert.equal(sel.phase, 'selection');
  assert.ok(sel.items.length >= 1, JSON.stringify(sel));
  assert.match(sel.items[0], /^At the root \(depth 0, 3 visits before\):/);
  assert.match(sel.items.join(' '), /Blue (chose )?(left|hold|right)/);
  await s.page.locator(`${PANEL} .step-phase-tab[data-phase="playout"]`).click();
  const playout = await s.evaluate((p) => ({
    rows: document.querySelectorAll(`${p} [data-testid="iteration-playout"] tbody tr`).length,
    text: document.querySelector(`${p} [data-testid="iteration-body"]`).textContent,
  }), PANEL);
  assert.ok(playout.rows >= 2, `the playout's states: ${playout.rows}`);
  assert.match(playout.text, /K_sim = \d+: \d+ maneuvers flown/);
  assert.match(playout.text, /Normalised values backed up: blue \d\.\d{3}, red \d\.\d{3}/);
  // Said politely to screen readers.
  await s.waitFor(() => /^Iteration \d+, (selection|expansion|playout|backup)/.test(document.querySelector('[data-testid="announcer"]').textContent), undefined, { what: 'a phase announced' });

  // A few more iterations for a tree worth a look, then the screenshots.
  for (let k = 5; k <= 14; k++) await step.click();
  await s.waitFor((p) => Number(document.querySelector(p).dataset.iteration) === 14, PANEL, { what: 'iteration 14' });
  await s.page.locator(`${PANEL} .step-phase-tab[data-phase="playout"]`).click();
  const tree = s.page.locator(`${PANEL} [data-testid="step-tree"]`);
  await tree.scrollIntoViewIfNeeded();
  await s.screenshot('step-desk');
  await s.byTestId('arena').scrollIntoViewIfNeeded();
  await s.screenshot('step-desk-arena');
  await s.page.setViewportSize(PHONE);
  await tree.scrollIntoViewIfNeeded();
  await s.screenshot('step-phone');
  await s.page.locator(`${PANEL} [data-testid="iteration-body"]`).scrollIntoViewIfNeeded();
  await s.screenshot('step-phone-body');
  const width = await s.evaluate(() => ({ scroll: document.documentElement.scrollWidth, inner: window.innerWidth }));
  assert.ok(width.scroll <= width.inner, `no horizontal scroll at 390 px: ${width.scroll} > ${width.inner}`);
  // Every phase's content passes axe-core, at phone width and on the desk.
  await s.page.evaluate(readFileSync(AXE, 'utf8'));
  for (const vp of [PHONE, { width: 1440, height: 900 }]) {
    await s.page.setViewportSize(vp);
    for (const phase of PHASES) assert.deepEqual(await axeOnPanel(s, phase), [], `axe on the ${phase} at ${vp.width} px`);
  }

  // Reset steps: a fresh search, counted from one again.
  await s.page.locator(`${PANEL} [data-testid="iteration-reset"]`).click();
  assert.equal(await s.page.locator(PANEL).getAttribute('data-iteration'), '0');
  await step.click();
  await s.waitFor((p) => document.querySelector(p).dataset.iteration === '1' && document.querySelector(p).dataset.rootVisits === String(1), PANEL, { what: 'the first iteration of a fresh search' });
  s.assertClean();
});

test('a maneuver flown starts stepping again from the new position; a side that does not search has no step panel', async () => {
  const s = await openPage(HASH);
  assert.equal(await s.page.locator('[data-testid="step-mode"][data-player="2"]').isHidden(), true, 'hold does not search');
  await showPanel(s, 'step');
  const step = s.page.locator(`${PANEL} [data-testid="iteration-step"]`);
  await step.click();
  await step.click();
  await s.waitFor((p) => document.querySelector(p).dataset.iteration === '2', PANEL, { what: 'two iterations' });
  await s.byTestId('step').click();
  await s.waitFor(() => Number(document.querySelector('[data-testid="status"]').dataset.maneuvers) >= 1, undefined, { timeout: 30_000, what: 'one maneuver flown' });
  await s.waitFor((p) => document.querySelector(p).dataset.iteration === '0', PANEL, { what: 'the step search dropped' });
  await step.click();
  await s.waitFor((p) => document.querySelector(p).dataset.iteration === '1', PANEL, { what: 'a fresh search at the new position' });
  s.assertClean();
});

test('reduced motion: the four phases show at once, in order', async () => {
  const s = await openPage(HASH);
  await s.page.emulateMedia({ reducedMotion: 'reduce' });
  await showPanel(s, 'step');
  await watch(s);
  await s.page.locator(`${PANEL} [data-testid="iteration-step"]`).click();
  await s.waitFor((p) => document.querySelector(`${p} [data-testid="iteration-phase"]`).dataset.phase === 'backup', PANEL, { what: 'the backup' });
  assertIterations(await iterations(s), 1);
  s.assertClean();
});

test('the course page\'s step-mode widget: the same four phases inside a widget', { timeout: 120_000 }, async () => {
  const s = await env.open('course-example.html', { viewport: { width: 1100, height: 900 } });
  const host = 'smcts-dogfight[p1="smcts-m:iterations=2000"]';
  await s.waitFor((h) => !!document.querySelector(h)?.shadowRoot?.querySelector('[data-testid="step-mode"][data-player="1"]:not([hidden])'), host, { timeout: 30_000, what: 'the widget\'s step panel' });
  const w = s.page.locator(host);
  // The widget's Step tab holds the step panels, open.
  await w.locator('[data-panel-tab="step"]').click();
  await watch(s, host);
  const step = w.locator(`${PANEL} [data-testid="iteration-step"]`);
  for (let k = 1; k <= 4; k++) {
    await step.click();
    await s.waitFor(([h, p, k]) => Number(document.querySelector(h).shadowRoot.querySelector(p).dataset.iteration) === k, [host, PANEL, k], { what: `widget iteration ${k}` });
  }
  await s.waitFor(([h, p]) => document.querySelector(h).shadowRoot.querySelector(`${p} [data-testid="iteration-phase"]`).dataset.phase === 'backup', [host, PANEL], { what: 'the widget\'s last backup' });
  assertIterations(await iterations(s), 4);
  await w.locator(`${PANEL} [data-testid="step-tree"]`).scrollIntoViewIfNeeded();
  await s.screenshot('step-course');
  s.assertClean();
});
