/// End-to-end tests of the playground's matrix mode, hands on: the
/// matrix tab opens it on the page, its presets are the core's (`matrixPresets()`),
/// editing a payoff cell changes the exact Nash point, and regret matching's path on
/// the simplex ends at rock-paper-scissors' centre; the mode's state is in the address
/// (a reload and a copied link restore it), the game changes size within the core's
/// bounds, the note follows the payoffs, a refused cell is marked and not used, and the
/// matrix widget fits a phone and links to the same game in the playground.
/// Screenshots go to tests/artifacts/matrix-*.png.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see these tests fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';
import { pageHelpers, showPanel } from './page.mjs';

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
  await showPanel(s, 'insight');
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

// ---------------------------------------------------------------------------------
// The mode's state in the address, its size, its note, its refused cells

/// What the lab and the convergence panel show: the payoffs as typed, the pickers, the seed.
const shownState = (s) => s.evaluate(() => {
  const q = (id) => document.querySelector(`#matrix-mode [data-testid="${id}"]`);
  const cells = [...document.querySelectorAll('#matrix-mode [data-testid="payoff-cell"]')];
  const rows = 1 + Math.max(...cells.map((c) => Number(c.dataset.row)));
  return {
    cells: Array.from({ length: rows }, (_, i) => cells.filter((c) => c.dataset.row === String(i)).map((c) => c.value)),
    preset: q('matrix-preset').value,
    policy: q('matrix-policy').value,
    iterations: q('matrix-iterations').value,
    seed: q('matrix-seed').value,
    tab: document.querySelector('[data-testid="matrix-tab"]').getAttribute('aria-selected'),
  };
});

/// Waits until the lab and the convergence panel are both done (the panel runs by itself when the mode opens).
const allDone = (s) => s.waitFor(() => document.querySelector('#matrix-mode [data-testid="matrix-lab"]')?.dataset.state === 'done'
  && document.querySelector('#matrix-mode [data-testid="matrix-result"]')?.dataset.state === 'done', undefined, { timeout: 60_000, what: 'the lab and the convergence run done' });

const cellAt = (s, i, j) => s.page.locator(`#matrix-mode [data-testid="payoff-cell"][data-row="${i}"][data-col="${j}"]`);

test('the matrix mode\u2019s payoffs, policy, iterations and seed are in the address: a reload and a copied link restore them', { timeout: 180_000 }, async () => {
  const s = await openLab();
  await s.page.selectOption('#matrix-mode [data-testid="matrix-preset"]', 'biased-rps');
  await cellAt(s, 0, 2).fill('0.75');
  await s.page.selectOption('#matrix-mode [data-testid="matrix-policy"]', 'exp3');
  await s.page.selectOption('#matrix-mode [data-testid="matrix-iterations"]', '10000');
  await s.byTestId('matrix-seed').fill('7');
  await s.waitFor(() => location.hash.includes('seed=7') && location.hash.includes('0.75'), undefined, { what: 'the hash follows the edits' });
  const hash = await s.evaluate(() => location.hash);
  assert.ok(hash.startsWith('#matrix&game=biased-rps&m=0,-0.25,0.75;'), hash);
  assert.match(hash, /policy=exp3&iterations=10000&seed=7$/);
  const want = {
    cells: [['0', '-0.25', '0.75'], ['0.25', '0', '-0.05'], ['-0.5', '0.05', '0']],
    preset: 'edited', policy: 'exp3', iterations: '10000', seed: '7', tab: 'true',
  };
  assert.deepEqual(await shownState(s), want);

  // Reloaded: the tab and everything in it as it was, and the run is of that game.
  await s.page.reload({ waitUntil: 'load' });
  await s.ready();
  await allDone(s);
  assert.deepEqual(await shownState(s), want, 'restored by a reload');
  assert.equal(await s.page.locator('#playground').isVisible(), false);
  assert.match(await s.byTestId('matrix-result').textContent(), /^EXP3-VR, 10k iterations/);
  await s.screenshot('matrix-restored-desk', { fullPage: true });

  // Copy link: the same state in a fresh page.
  await s.byTestId('matrix-copy-link').click();
  await s.waitFor(() => document.querySelector('[data-testid="matrix-link-text"]')?.value, undefined, { what: 'the link shown' });
  const link = await s.byTestId('matrix-link-text').inputValue();
  assert.ok(link.endsWith(hash), `${link} ends with ${hash}`);
  const t = await env.open(link);
  await t.ready();
  await allDone(t);
  assert.deepEqual(await shownState(t), want, 'restored by the copied link');
  t.assertClean();
  await t.close();

  // The hidden dogfight hears none of its shortcuts (n steps, r resets) while the matrix tab is shown.
  await s.evaluate(() => document.activeElement instanceof HTMLElement && document.activeElement.blur());
  await s.page.keyboard.press('n');
  await s.page.waitForTimeout(300);
  assert.equal(await s.byTestId('status').getAttribute('data-maneuvers'), '0', 'no maneuver flown from the matrix tab');
  // The dogfight tab shows the dogfight's own hash; back on the matrix tab, the matrix's.
  await s.byTestId('dogfight-tab').click();
  await s.waitFor(() => !location.hash.startsWith('#matrix'), undefined, { what: 'the dogfight\u2019s hash' });
  assert.equal(await s.evaluate(() => window.dogfight.hashErrors().length), 0, 'the dogfight never read the matrix hash');
  await s.byTestId('matrix-tab').click();
  await s.waitFor((h) => location.hash === h, hash, { what: 'the matrix hash again' });
  assert.deepEqual(await shownState(s), want, 'the tab kept its state');
  s.assertClean();
  await s.close();
});

test('a link with refused parts lists them and opens on the defaults for those', { timeout: 120_000 }, async () => {
  const s = await env.open('#matrix&game=nope&m=1,2;3,4&policy=zzz&iterations=77&seed=-1');
  await s.ready();
  await allDone(s);
  const errors = await s.evaluate(() => [...document.querySelectorAll('[data-testid="matrix-hash-errors"] li')].map((l) => l.textContent));
  assert.equal(errors.length, 4, errors.join('\n'));
  assert.match(errors.join('\n'), /game = "nope" is not allowed/);
  assert.match(errors.join('\n'), /policy = "zzz" is not allowed/);
  assert.match(errors.join('\n'), /iterations = 77 is not allowed/);
  assert.match(errors.join('\n'), /seed/);
  const st = await shownState(s);
  assert.deepEqual(st.cells, [['1', '2'], ['3', '4']], 'the good part (the payoffs) is used');
  assert.equal(st.policy, 'rm');
  s.assertClean();
  await s.close();
});

test('rows and columns are added and removed, by mouse and keyboard, within the core\u2019s bounds', { timeout: 180_000 }, async () => {
  const s = await openLab();
  const limits = await s.evaluate(async () => (await import('./pkg/smcts_dogfight.js')).describe().matrix);
  assert.deepEqual([limits.minActions, limits.maxActions], [2, 9]);
  const count = () => s.page.locator('#matrix-mode [data-testid="payoff-cell"]').count();
  const button = (id) => s.page.locator(`#matrix-mode [data-testid="${id}"]`);
  for (const id of ['matrix-add-row', 'matrix-remove-row', 'matrix-add-col', 'matrix-remove-col']) {
    const box = await button(id).boundingBox();
    assert.ok(box && box.width >= 44 && box.height >= 44, `${id} is ${box?.width} x ${box?.height}`);
  }
  await button('matrix-add-row').click();
  // The keyboard: Enter on a focused button.
  await button('matrix-add-col').focus();
  await s.page.keyboard.press('Enter');
  assert.equal(await count(), 16, '4 x 4');
  await s.waitFor(() => document.querySelector('#matrix-mode [data-testid="matrix-nash"]').dataset.row && JSON.parse(document.querySelector('#matrix-mode [data-testid="matrix-nash"]').dataset.row).length === 4, undefined, { what: 'the 4 x 4 game solved' });
  assert.match(await s.byTestId('matrix-size').textContent(), /^4 \u00d7 4/);
  assert.match(location(await s.evaluate(() => location.hash)), /m=0,-1,1,0;1,0,-1,0;-1,1,0,0;0,0,0,0/);
  await s.screenshot('matrix-4x4-desk');
  for (let k = 0; k < 2; k++) {
    await button('matrix-remove-row').click();
    await button('matrix-remove-col').click();
  }
  assert.equal(await count(), limits.minActions ** 2, '2 x 2');
  assert.equal(await button('matrix-remove-row').isDisabled(), true, 'not below the core\'s minimum');
  assert.equal(await button('matrix-remove-col').isDisabled(), true);
  for (let k = limits.minActions; k < limits.maxActions; k++) {
    await button('matrix-add-row').click();
    await button('matrix-add-col').click();
  }
  assert.equal(await count(), limits.maxActions ** 2, '9 x 9');
  assert.equal(await button('matrix-add-row').isDisabled(), true, 'not above the solver\'s limit');
  assert.equal(await button('matrix-add-col').isDisabled(), true);
  // The 9 x 9 game is the core's to solve: it is.
  await s.waitFor(() => JSON.parse(document.querySelector('#matrix-mode [data-testid="matrix-nash"]').dataset.row ?? '[]').length === 9, undefined, { what: 'the 9 x 9 game solved' });
  s.assertClean();
  await s.close();
});

/// The hash without its '#', for matching.
function location(hash) {
  return hash.replace(/^#/, '');
}

test('the note is recomputed by the core after an edit: no stale preset text', { timeout: 120_000 }, async () => {
  const s = await openLab();
  const note = () => s.byTestId('matrix-lab-note').textContent();
  const preset = await s.evaluate(async () => (await import('./pkg/smcts_dogfight.js')).matrixPresets().find((p) => p.key === 'rps').note);
  assert.equal(await note(), preset);
  await cellAt(s, 0, 2).fill('3');
  await s.waitFor(() => document.querySelector('[data-testid="matrix-lab-note"]').dataset.edited === 'true', undefined, { what: 'the note says edited' });
  const core = await s.evaluate(async () => (await import('./pkg/smcts_dogfight.js')).matrixNote([[0, -1, 3], [1, 0, -1], [-1, 1, 0]]).text);
  assert.equal(await note(), `Edited from Rock-paper-scissors. ${core}`);
  assert.ok(!(await note()).includes('Symmetric, value 0'), 'not the preset\'s claim');
  assert.match(await note(), /Not symmetric, value 0\.133/);
  assert.equal(await s.page.locator('#matrix-mode [data-testid="matrix-preset"]').inputValue(), 'edited');
  assert.match(await s.page.locator('#matrix-mode [data-testid="matrix-preset"] option:checked').textContent(), /Edited game \(from Rock-paper-scissors\)/);
  // Another preset brings its own note back.
  await s.page.selectOption('#matrix-mode [data-testid="matrix-preset"]', 'saddle');
  const saddle = await s.evaluate(async () => (await import('./pkg/smcts_dogfight.js')).matrixPresets().find((p) => p.key === 'saddle').note);
  assert.equal(await note(), saddle);
  s.assertClean();
  await s.close();
});

test('an emptied or bad cell is marked, named and not used: Run waits until it is fixed', { timeout: 120_000 }, async () => {
  const s = await openLab();
  await allDone(s);
  const nashBefore = await nashRow(s);
  await cellAt(s, 1, 2).fill('');
  await s.waitFor(() => document.querySelector('#matrix-mode [data-testid="payoff-cell"][data-row="1"][data-col="2"]').getAttribute('aria-invalid') === 'true', undefined, { what: 'the cell marked' });
  const error = s.byTestId('matrix-cell-error');
  assert.equal(await error.isVisible(), true);
  assert.match(await error.textContent(), /Row 2 \(paper\), column 3 \(scissors\): empty is not used/);
  assert.equal(await cellAt(s, 1, 2).getAttribute('aria-describedby'), await error.getAttribute('id'));
  // Visibly marked: its border is not a good cell's.
  const style = (c) => s.evaluate((c) => getComputedStyle(document.querySelector(`#matrix-mode [data-testid="payoff-cell"][data-row="1"][data-col="${c}"]`)).borderTopColor, c);
  const good = await style('0');
  const bad = await style('2');
  assert.notEqual(bad, good, `marked ${bad} vs ${good}`);
  // Not used: no Nash point of a game with a hole, Run is off and says why.
  assert.equal(await s.byTestId('matrix-nash').getAttribute('data-error'), '1');
  assert.equal(await s.byTestId('matrix-nash').getAttribute('data-row'), null);
  assert.equal(await s.byTestId('matrix-run').isDisabled(), true);
  assert.match(await s.byTestId('matrix-result').textContent(), /Row 2 \(paper\), column 3 \(scissors\)/);
  await s.waitFor(() => document.querySelector('#matrix-mode [data-testid="matrix-lab"]').dataset.state === 'invalid', undefined, { what: 'the lab waits' });
  assert.equal(await s.page.locator('#matrix-mode [data-testid="simplex"][data-end]').count(), 0, 'no path of the last good game is left on the simplexes');
  await s.screenshot('matrix-invalid-desk');
  await cellAt(s, 1, 2).fill('-1');
  await s.waitFor(() => !document.querySelector('#matrix-mode [data-testid="payoff-cell"][data-row="1"][data-col="2"]').hasAttribute('aria-invalid'), undefined, { what: 'the mark gone' });
  assert.equal(await error.isVisible(), false);
  assert.deepEqual(await nashRow(s), nashBefore);
  assert.equal(await s.byTestId('matrix-run').isDisabled(), false);
  s.assertClean();
  await s.close();
});

test('the matrix widget on a phone: no sideways overflow, a finished run without Run, a link to the same game in the playground', { timeout: 180_000 }, async () => {
  const s = await env.open('course-example.html#matrix', { viewport: { width: 390, height: 844 } });
  const sel = 'smcts-dogfight[mode="matrix"]';
  await s.page.locator(sel).scrollIntoViewIfNeeded();
  // No Run pressed: the convergence run is there once the widget is on screen.
  await s.waitFor((sel) => {
    const root = document.querySelector(sel)?.shadowRoot;
    return root?.querySelector('[data-testid="matrix-result"]')?.dataset.state === 'done' && root.querySelector('[data-testid="matrix-lab"]')?.dataset.state === 'done';
  }, sel, { timeout: 60_000, what: 'the widget\u2019s run done by itself', polling: 100 });
  const fit = await s.evaluate((sel) => {
    const host = document.querySelector(sel);
    const width = document.documentElement.clientWidth;
    // Anything past the screen's edge must be inside a region that scrolls (and is focusable).
    const out = [...host.shadowRoot.querySelectorAll('*')].filter((e) => {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.right <= width + 0.5) return false;
      for (let a = e.parentElement; a; a = a.parentElement) {
        const cs = getComputedStyle(a);
        if ((cs.overflowX === 'auto' || cs.overflowX === 'scroll') && a.getAttribute('tabindex') === '0' && a.getBoundingClientRect().right <= width + 0.5) return false;
      }
      return true;
    }).map((e) => `${e.tagName.toLowerCase()}.${e.className} right ${Math.round(e.getBoundingClientRect().right)}`);
    // Rock-paper-scissors reflows: no region of it even scrolls (a clipped table would).
    const scrolling = [...host.shadowRoot.querySelectorAll('*')].filter((e) => e.scrollWidth > e.clientWidth + 1 && ['auto', 'scroll'].includes(getComputedStyle(e).overflowX))
      .map((e) => `${e.className} ${e.scrollWidth} > ${e.clientWidth}`);
    return { scrollWidth: document.documentElement.scrollWidth, width, out, scrolling, hostRight: host.getBoundingClientRect().right };
  }, sel);
  assert.deepEqual(fit.scrolling, [], 'nothing of the 3 x 3 game is cut off');
  assert.ok(fit.scrollWidth <= fit.width, `no sideways scroll (${fit.scrollWidth} > ${fit.width})`);
  assert.ok(fit.hostRight <= fit.width + 0.5, `the widget ends at ${fit.hostRight}`);
  assert.deepEqual(fit.out, [], 'nothing past the edge outside a scroll region');
  await s.page.locator(sel).locator('[data-testid="matrix-lab"]').scrollIntoViewIfNeeded();
  await s.screenshot('matrix-widget-phone');
  await s.page.locator(sel).locator('[data-testid="open-in-playground"]').scrollIntoViewIfNeeded();
  await s.screenshot('matrix-widget-phone-run');

  // Edit the widget's game, then follow its link: the playground's matrix tab with that game.
  await s.page.locator(sel).locator('[data-testid="payoff-cell"][data-row="0"][data-col="1"]').fill('-2');
  await s.page.locator(sel).locator('[data-testid="matrix-seed"]').fill('4');
  const widget = await s.evaluate((sel) => {
    const root = document.querySelector(sel).shadowRoot;
    return {
      href: root.querySelector('[data-testid="open-in-playground"]').href,
      cells: [...root.querySelectorAll('[data-testid="payoff-cell"]')].map((c) => c.value),
      policy: root.querySelector('[data-testid="matrix-policy"]').value,
      iterations: root.querySelector('[data-testid="matrix-iterations"]').value,
    };
  }, sel);
  const url = new URL(widget.href);
  assert.equal(url.pathname.replace(/.*\//, ''), 'index.html', widget.href);
  assert.ok(url.hash.startsWith('#matrix&game=rps&m=0,-2,1;'), widget.href);
  assert.match(url.hash, /policy=rm&iterations=100000&seed=4$/);
  const t = await env.open(widget.href, { viewport: { width: 390, height: 844 } });
  await t.ready();
  await allDone(t);
  const st = await shownState(t);
  assert.deepEqual({ cells: st.cells.flat(), policy: st.policy, iterations: st.iterations, seed: st.seed, tab: st.tab },
    { cells: widget.cells, policy: widget.policy, iterations: widget.iterations, seed: '4', tab: 'true' });
  t.assertClean();
  await t.close();
  s.assertClean();
  await s.close();
});
