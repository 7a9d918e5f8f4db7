/// End-to-end tests of the playground's matrix mode, hands on: the
/// matrix tab opens it on the page, its presets are the core's (`matrixPresets()`),
/// editing a payoff cell changes the exact Nash point, and regret matching's path on
/// the simplex ends at rock-paper-scissors' centre. Screenshots go to
/// tests/artifacts/matrix-desk.png and matrix-phone.png.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see these tests fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';
import { pageHelpers } from './page.mjs';

const env = useBrowser({ viewport: { width: 1440, height: 900 } });
const { openPage } = pageHelpers(env);

const labDone = (s) => s.waitFor(() => document.querySelector('[data-testid="matrix-lab"]')?.dataset.state === 'done', undefined, { timeout: 60_000, what: 'the lab\u2019s searches done' });

/// Opens the page, clicks the matrix tab and waits until the three searches are done.
async function openLab() {
  const s = await openPage();
  const t0 = Date.now();
  await s.byTestId('matrix-tab').click();
  await labDone(s);
  figure('matrix_lab_open_and_three_searches_ms', Date.now() - t0, 'ms');
  return s;
}

const nashRow = (s) => s.evaluate(() => JSON.parse(document.querySelector('[data-testid="matrix-nash"]').dataset.row));

test('the matrix tab opens the lab: core presets, editable payoffs re-solve the Nash point, RM ends at RPS\u2019s centre', { timeout: 120_000 }, async () => {
  const s = await openLab();
  assert.equal(await s.page.locator('#playground').isVisible(), false, 'the dogfight makes way');
  assert.equal(await s.byTestId('matrix-lab').isVisible(), true, 'the lab is shown');

  // The presets are the core's, in its order, with its labels.
  const { core, shown } = await s.evaluate(async () => {
    const wasm = await import('./pkg/smcts_dogfight.js');
    return {
      core: wasm.matrixPresets().map((p) => [p.key, p.label]),
      shown: [...document.querySelectorAll('[data-testid="matrix-preset"] option')].map((o) => [o.value, o.textContent]),
    };
  });
  assert.deepEqual(shown, core);
  for (const key of ['rps', 'biased-rps', 'matching-pennies', 'prisoners-dilemma', 'dominated']) {
    assert.ok(core.some(([k]) => k === key), key);
  }

  // RPS: nine cells, Nash at the centre, RM's path ends within 0.05 of it.
  assert.equal(await s.page.locator('[data-testid="payoff-cell"]').count(), 9);
  const centre = await nashRow(s);
  assert.ok(centre.every((p) => Math.abs(p - 1 / 3) < 1e-6), `Nash ${centre}`);
  assert.equal(await s.page.locator('[data-testid="simplex"]').count(), 3, 'UCB1, RM and EXP3 side by side');
  const end = await s.evaluate(() => JSON.parse(document.querySelector('[data-testid="simplex"][data-policy="rm"]').dataset.end));
  const gap = Math.max(...end.map((p) => Math.abs(p - 1 / 3)));
  figure('matrix_rm_rps_path_end_gap', gap);
  assert.ok(gap < 0.05, `RM ends at ${end}`);
  await s.screenshot('matrix-desk');

  // Rock beating scissors pays 3 instead of 1: the Nash point moves.
  const cell = s.page.locator('[data-testid="payoff-cell"][data-row="0"][data-col="2"]');
  await cell.fill('3');
  await s.waitFor(() => document.querySelector('[data-testid="matrix-nash"]').dataset.row !== JSON.stringify([1 / 3, 1 / 3, 1 / 3]), undefined, { what: 'the Nash point moved' });
  const moved = await nashRow(s);
  assert.ok(Math.max(...moved.map((p, i) => Math.abs(p - centre[i]))) > 0.05, `Nash ${moved}`);
  // The core's solution of the edited game, not a copy of the solver.
  const exact = await s.evaluate(async () => (await import('./pkg/smcts_dogfight.js')).solveMatrixGame([[0, -1, 3], [1, 0, -1], [-1, 1, 0]]).row);
  assert.deepEqual(moved, exact);

  // A preset from the core replaces the matrix, its size included.
  await s.page.selectOption('[data-testid="matrix-preset"]', 'matching-pennies');
  assert.equal(await s.page.locator('[data-testid="payoff-cell"]').count(), 4);
  // The lab may still read "done" of the previous matrix for a moment: wait for the
  // new matrix's own ending, two actions.
  await s.waitFor(() => document.querySelector('[data-testid="matrix-lab"]')?.dataset.state === 'done'
    && JSON.parse(document.querySelector('[data-testid="simplex"][data-policy="rm"]')?.dataset.end ?? '[]').length === 2, undefined, { timeout: 60_000, what: 'the pennies searched' });
  const pennies = await s.evaluate(() => JSON.parse(document.querySelector('[data-testid="simplex"][data-policy="rm"]').dataset.end));
  assert.equal(pennies.length, 2, 'two actions: a segment');
  await s.screenshot('matrix-pennies-desk');
  s.assertClean();
  await s.close();
});

test('the lab on a phone, opened by the link ?tab=matrix', { timeout: 120_000 }, async () => {
  const s = await env.open('?tab=matrix', { viewport: { width: 390, height: 844 } });
  await s.ready();
  await labDone(s);
  assert.equal(await s.byTestId('matrix-tab').getAttribute('aria-selected'), 'true');
  const { scrollWidth, innerWidth } = await s.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, innerWidth }));
  assert.ok(scrollWidth <= innerWidth, `no sideways scroll (${scrollWidth} > ${innerWidth})`);
  await s.screenshot('matrix-phone', { fullPage: true });
  // axe-core (installed by scripts/e2e.sh next to playwright-core) on the lab's tab.
  await s.page.evaluate(readFileSync(path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js'), 'utf8'));
  const violations = await s.evaluate(async () => (await window.axe.run(document)).violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target).join(' ')}`));
  assert.deepEqual(violations, [], 'axe on the matrix tab');
  s.assertClean();
  await s.close();
});

/// The 3 x 3 numbers of red's MG card, or null when there is none.
const mgCard = (s) => s.evaluate(() => {
  const t = document.querySelector('#insight .insight-side--red [data-testid="mg-matrix"]');
  if (!t || t.closest('[hidden]')) return null;
  return {
    cells: [...t.querySelectorAll('tbody tr')].map((r) => [...r.querySelectorAll('td:not(.mg-mix)')].map((c) => Number(c.textContent))),
    mix: [...t.querySelectorAll('td.mg-mix')].map((c) => c.textContent),
    sampled: document.querySelector('#insight .insight-side--red [data-testid="mg-sampled"]')?.textContent,
    chosen: document.querySelector('#insight .insight-side--red .insight-chosen-value')?.textContent,
  };
});

test('MG\u2019s card shows the 3 x 3 matrix it solved, its maxmin mix and the sampled maneuver', { timeout: 90_000 }, async () => {
  const s = await openPage('p1=mg2&p2=mg&seed=3');
  await s.byTestId('step').click();
  await s.waitFor(() => document.querySelector('[data-testid="status"]')?.dataset.maneuvers === '1', undefined, { timeout: 30_000, what: 'one maneuver' });
  const card = await mgCard(s);
  assert.ok(card, 'red (MG) has a matrix card');
  assert.equal(card.cells.length, 3);
  assert.ok(card.cells.every((r) => r.length === 3 && r.every(Number.isFinite)), JSON.stringify(card.cells));
  assert.equal(card.mix.length, 3);
  const chosen = await s.evaluate(() => window.dogfight.lastDecision(2).action);
  assert.match(card.sampled, new RegExp(`sampled: ${chosen}`));
  // MG-2 (blue) shows its root matrix too.
  assert.equal(await s.evaluate(() => document.querySelectorAll('#insight .insight-side--blue [data-testid="mg-matrix"] tbody tr').length), 3);
  await s.page.locator('#insight').scrollIntoViewIfNeeded();
  await s.screenshot('matrix-mg-card-desk');
  await s.page.setViewportSize({ width: 390, height: 844 });
  await s.page.locator('#insight .insight-side--red [data-testid="mg-matrix"]').scrollIntoViewIfNeeded();
  await s.screenshot('matrix-mg-card-phone');
  s.assertClean();
  await s.close();
});

test('the widget\u2019s matrix mode has the lab too: three simplexes under the convergence curve', { timeout: 90_000 }, async () => {
  const s = await env.open('course-example.html#matrix');
  const sel = 'smcts-dogfight[mode="matrix"]';
  await s.waitFor((sel) => document.querySelector(sel)?.shadowRoot?.querySelector('[data-testid="matrix-lab"]')?.dataset.state === 'done', sel, { timeout: 60_000, what: 'the widget\u2019s lab done', polling: 100 });
  const info = await s.evaluate((sel) => {
    const root = document.querySelector(sel).shadowRoot;
    return {
      simplexes: [...root.querySelectorAll('[data-testid="simplex"]')].map((c) => c.dataset.policy),
      cells: root.querySelectorAll('[data-testid="payoff-cell"]').length,
      run: root.querySelectorAll('[data-testid="matrix-run"]').length,
    };
  }, sel);
  assert.deepEqual(info, { simplexes: ['ucb1', 'rm', 'exp3'], cells: 9, run: 1 });
  await s.page.locator(sel).locator('[data-testid="matrix-lab"]').scrollIntoViewIfNeeded();
  await s.screenshot('matrix-widget-desk');
  s.assertClean();
  await s.close();
});
