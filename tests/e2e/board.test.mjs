/// End-to-end tests of the analysis board: at 1280x800 the arena and whatever explains
/// it are in view together (the outcome card after a game, the step phase while its
/// playout flies, the maneuver buttons while a person flies, a replayed study game);
/// the move list has a row per maneuver and seeks by click and by keyboard; the
/// evaluation on top of the chart says who leads; at 390x844 nothing overflows
/// sideways and the tap targets are large. Screenshots of each tab at both sizes go to
/// tests/artifacts/board-<tab>-<desk|phone>.png.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';
import { pageHelpers, showPanel, runStudy } from './page.mjs';

const DESK = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };
const env = useBrowser({ viewport: DESK });
const { openPage } = pageHelpers(env);

/// Whether each element (by test id) is wholly inside the viewport, with its box.
function inView(s, ids) {
  return s.evaluate((ids) => ids.map((id) => {
    const el = document.querySelector(`[data-testid="${id}"]`);
    if (!el || !el.checkVisibility()) return { id, inView: false, why: 'not shown' };
    const r = el.getBoundingClientRect();
    const ok = r.width > 2 && r.height > 2 && r.top >= -0.5 && r.left >= -0.5 && r.bottom <= innerHeight + 0.5 && r.right <= innerWidth + 0.5;
    return { id, inView: ok, box: [r.left, r.top, r.right, r.bottom].map(Math.round), viewport: [innerWidth, innerHeight] };
  }), ids);
}

function assertInView(boxes, what) {
  for (const b of boxes) assert.ok(b.inView, `${what}: ${b.id} wholly in view: ${JSON.stringify(b)}`);
}

/// Plays the engagement to its end at once.
async function playToEnd(s) {
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.byTestId('play').click();
  await s.waitFor(() => {
    const st = document.querySelector('[data-testid="status"]');
    return st.dataset.outcome !== 'ongoing' && !document.querySelector('[data-testid="outcome-card"]').hidden;
  }, undefined, { timeout: 60_000, what: 'the game over and its outcome card shown' });
}

test('1280x800: the pair fitted on load; after a game the arena and the outcome card in view; the move list and the evaluation; each tab', { timeout: 120_000 }, async () => {
  const s = await openPage('case=I&seed=3&k=12');
  // On load: the whole pair in view, drawn inside the canvas away from its edges.
  assertInView(await inView(s, ['arena']), 'on load');
  const pos = await s.evaluate(() => window.dogfight.playground.arena.screenPositions());
  assert.equal(pos.length, 2);
  for (const [x, y, w, h] of pos) assert.ok(x > 10 && y > 10 && x < w - 10 && y < h - 10, `aircraft at ${x},${y} in ${w}x${h}`);

  await playToEnd(s);
  assert.equal(await s.evaluate(() => scrollY), 0, 'nothing scrolled');
  assertInView(await inView(s, ['arena', 'outcome-card']), 'after the game');

  // The move list: a row per maneuver with time and both maneuvers.
  const rows = await s.evaluate(() => ({
    maneuvers: Number(document.querySelector('[data-testid="status"]').dataset.maneuvers),
    rows: Number(document.querySelector('[data-testid="move-list"]').dataset.rows),
    record: window.dogfight.session.record.rows.map((r) => [r.k, r.end, r.maneuvers.join('/')]),
    moves: window.dogfight.session.moves.map((m) => m.join('/')),
    drawn: [...document.querySelectorAll('[data-testid="move-row"]')].map((r) => [Number(r.dataset.k), Number(r.dataset.time), r.textContent]),
  }));
  assert.equal(rows.rows, rows.maneuvers, 'one row per maneuver');
  assert.deepEqual(rows.record.map((r) => r[2]), rows.moves, 'the rows are the maneuvers flown');
  for (const [k, t, text] of rows.drawn) {
    const r = rows.record[k - 1];
    assert.equal(t, r[1], `row ${k}'s data-time is its end`);
    assert.match(text, new RegExp(`^${k}\\.`), 'numbered');
    for (const m of r[2].split('/')) assert.ok(text.includes(m), `row ${k} names ${m}: ${text}`);
  }

  // The evaluation: the start and every maneuver, who leads, in the core's words.
  const seen = await s.evaluate(() => {
    const c = document.querySelector('[data-testid="eval-chart"]');
    return {
      evaluations: Number(c.dataset.evaluations),
      leader: c.dataset.leader,
      label: c.getAttribute('aria-label'),
      values: window.dogfight.session.record.evaluations.map((e) => e.value),
      legend: document.querySelector('#eval-legend').textContent,
      described: window.dogfight.session.model.description.evaluation.label,
    };
  });
  assert.equal(seen.evaluations, rows.maneuvers + 1, 'the start and every maneuver');
  assert.ok(seen.values.every((v) => v >= 0 && v <= 1), 'in [0, 1]');
  assert.ok(seen.legend.includes(seen.described), 'labelled with what it is, in the core\'s words');
  const last = seen.values.at(-1);
  assert.equal(seen.leader, last > 0.501 ? '1' : last < 0.499 ? '2' : '0', `who leads at the end (${last})`);
  assert.match(seen.label, /^Evaluation for blue at \d+ s: [\d.]+, (blue leads|red leads|even)\./);

  // A click seeks the timeline to the row's time, and marks it.
  const row = s.page.locator('[data-testid="move-row"][data-k="3"]');
  await row.click();
  const t3 = Number(await row.getAttribute('data-time'));
  await s.waitFor((t) => Math.abs(Number(document.querySelector('[data-testid="timeline"]').value) - t) < 1e-6, t3, { what: 'the timeline at row 3' });
  await s.waitFor(() => document.querySelector('[data-testid="move-row"][aria-current="true"]')?.dataset.k === '3', undefined, { what: 'row 3 marked' });
  // The keyboard: ArrowDown moves to row 4, Enter seeks there.
  await s.page.locator('[data-testid="move-row"][data-k="3"]').focus();
  await s.page.keyboard.press('ArrowDown');
  assert.equal(await s.evaluate(() => document.activeElement?.dataset.k), '4', 'ArrowDown goes to the next row');
  await s.page.keyboard.press('Enter');
  const t4 = Number(await s.page.locator('[data-testid="move-row"][data-k="4"]').getAttribute('data-time'));
  await s.waitFor((t) => Math.abs(Number(document.querySelector('[data-testid="timeline"]').value) - t) < 1e-6, t4, { what: 'the timeline at row 4' });
  await s.waitFor(() => document.querySelector('[data-testid="move-row"][aria-current="true"]')?.dataset.k === '4', undefined, { what: 'row 4 marked' });

  // Each tab beside the finished game.
  for (const tab of ['setup', 'insight', 'step', 'study', 'play']) {
    await showPanel(s, tab);
    await s.page.waitForTimeout(150);
    assert.equal(await s.evaluate(() => document.querySelector('#side').dataset.tab), tab);
    // MG against MG: nothing searches, and the Step tab says so.
    if (tab === 'step') assert.ok(await s.evaluate(() => document.querySelector('[data-testid="step-none"]').checkVisibility()), 'the Step tab says neither side searches');
    await s.screenshot(`board-${tab}-desk-after`);
  }
  s.assertClean();
});
test('1280x800: the step phase and its ghost track are in view together in the Step tab', async () => {
  const s = await openPage(`p1=${encodeURIComponent('smcts-m:iterations=2000')}&p2=hold&seed=3`);
  await showPanel(s, 'step');
  assert.equal(await s.evaluate(() => document.querySelector('[data-testid="step-none"]').checkVisibility()), false, 'blue searches: no "neither searches"');
  const panel = '[data-testid="step-mode"][data-player="1"]';
  await s.page.locator(`${panel} [data-testid="iteration-step"]`).click();
  await s.waitFor((p) => document.querySelector(`${p} [data-testid="iteration-phase"]`)?.dataset.phase === 'backup', panel, { what: 'an iteration shown to its backup' });
  await s.page.locator(`${panel} .step-phase-tab[data-phase="playout"]`).click();
  await s.waitFor((p) => document.querySelector(`${p} [data-testid="iteration-phase"]`).dataset.phase === 'playout', panel, { what: 'the playout phase' });
  const boxes = await s.evaluate((p) => {
    const phase = document.querySelector(`${p} [data-testid="iteration-phase"]`).getBoundingClientRect();
    const arena = document.querySelector('[data-testid="arena"]').getBoundingClientRect();
    return { phase: [phase.top, phase.bottom], arena: [arena.top, arena.bottom], innerHeight, ghosts: Number(document.querySelector('[data-testid="arena"]').dataset.ghosts) };
  }, panel);
  assert.ok(boxes.phase[0] >= 0 && boxes.phase[1] <= boxes.innerHeight, `the phase text in view: ${JSON.stringify(boxes)}`);
  assert.ok(boxes.arena[0] >= 0 && boxes.arena[1] <= boxes.innerHeight, `the arena in view: ${JSON.stringify(boxes)}`);
  await s.screenshot('board-step-desk');
  s.assertClean();
});

test('1280x800: while a person flies, the arena and the three maneuver buttons are in view', async () => {
  const s = await openPage('case=I&seed=3');
  await showPanel(s, 'play');
  await s.byTestId('human-side').selectOption('1');
  await s.byTestId('play').click();
  await s.waitFor(() => !document.querySelector('[data-testid="human-left"]').disabled, undefined, { what: 'asked for a maneuver' });
  assert.equal(await s.evaluate(() => document.querySelector('#side').dataset.tab), 'play', 'the Play tab shows');
  assertInView(await inView(s, ['arena', 'human-left', 'human-hold', 'human-right', 'human-prompt']), 'while flying');
  await s.screenshot('board-play-desk');
  s.assertClean();
});

test('1280x800: a replayed study game is wholly in view beside the study', { timeout: 180_000 }, async () => {
  const s = await openPage('case=I&seed=3');
  await showPanel(s, 'study');
  await runStudy(s, { caseName: 'I', games: 4, seed: 5, timeout: 90_000 });
  await s.page.locator('[data-testid="study-games-list"] summary').first().click();
  await s.byTestId('study-replay-1').click();
  await s.waitFor(() => window.dogfight.session.replayed !== null, undefined, { what: 'the replay on' });
  await s.page.waitForTimeout(400);
  assertInView(await inView(s, ['arena']), 'the replay');
  await s.screenshot('board-study-desk');
  s.assertClean();
});

test('390x844: no sideways overflow, large tap targets on every tab, the arena on top', { timeout: 180_000 }, async () => {
  const s = await env.open('#case=I&seed=3&k=12', { viewport: PHONE });
  await s.ready();
  await playToEnd(s);
  const counts = [];
  for (const tab of ['setup', 'insight', 'step', 'study', 'play']) {
    await showPanel(s, tab);
    await s.page.waitForTimeout(150);
    const m = await s.evaluate(() => {
      const visible = (el) => el.checkVisibility({ visibilityProperty: true }) && el.getBoundingClientRect().width > 1;
      const targets = [...document.querySelectorAll('button, a[href], select, summary, [role="tab"]')].filter(visible);
      const small = targets.filter((el) => { const r = el.getBoundingClientRect(); return r.width < 44 - 0.5 || r.height < 44 - 0.5; });
      const wide = [...document.querySelectorAll('table, canvas, pre, .panel')].filter(visible).filter((el) => el.getBoundingClientRect().right > innerWidth + 0.5 && !el.closest('.table-scroll'));
      const arena = document.querySelector('[data-testid="arena"]').getBoundingClientRect();
      return {
        overflow: document.documentElement.scrollWidth - innerWidth,
        targets: targets.length,
        small: small.map((el) => `${el.tagName.toLowerCase()}${el.dataset.testid ? `[${el.dataset.testid}]` : ''} ${el.textContent.trim().slice(0, 20)} ${Math.round(el.getBoundingClientRect().width)}x${Math.round(el.getBoundingClientRect().height)}`),
        wide: wide.map((el) => `${el.tagName.toLowerCase()}#${el.id}`),
        arenaShare: arena.height / innerHeight,
      };
    });
    counts.push(`${tab}: ${m.targets - m.small.length}/${m.targets}`);
    // The tab's panel just under the arena, which stays on top, for the screenshot.
    await s.evaluate((tab) => {
      const top = document.querySelector('.board-top').getBoundingClientRect().bottom;
      const panel = document.querySelector(`[data-tab-panel="${tab}"]`).getBoundingClientRect().top;
      scrollBy(0, panel - top - 48);
    }, tab);
    assert.ok(m.overflow <= 0, `${tab}: the page is ${m.overflow} px wider than the phone`);
    assert.deepEqual(m.wide, [], `${tab}: nothing wider than the screen`);
    assert.ok((m.targets - m.small.length) / m.targets >= 0.9, `${tab}: ${m.small.length} of ${m.targets} targets under 44x44: ${m.small.join('; ')}`);
    assert.ok(m.arenaShare >= 0.4, `${tab}: the arena is ${(m.arenaShare * 100).toFixed(0)}% of the screen's height`);
    await s.screenshot(`board-${tab}-phone`);
  }
  figure('board: phone tap targets of 44x44 or more', counts.join('; '));
  s.assertClean();
});

test('axe-core: no violations on any tab at either size, after a game and after a four-case study', { timeout: 300_000 }, async () => {
  const AXE = path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js');
  assert.ok(existsSync(AXE), `${AXE} is missing: scripts/e2e.sh installs axe-core`);
  const source = readFileSync(AXE, 'utf8');
  const s = await openPage('case=I&seed=3&k=12');
  // A script in the page, not a tag: a page's CSP cannot block it.
  await s.evaluate((src) => { (0, eval)(src); }, source);
  const sweep = async (when) => {
    const found = [];
    for (const vp of [DESK, PHONE]) {
      await s.page.setViewportSize(vp);
      for (const tab of ['setup', 'insight', 'step', 'study', 'play']) {
        await showPanel(s, tab);
        await s.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        const v = await s.evaluate(async () => (await window.axe.run(document)).violations.map((x) => ({
          id: x.id, nodes: x.nodes.slice(0, 3).map((n) => `${n.target.join(' >> ')}: ${n.failureSummary?.split('\n')[1]?.trim() ?? ''}`),
        })));
        found.push(`${when} ${vp.width} ${tab}: ${v.length}`);
        assert.deepEqual(v, [], `axe ${when}, ${vp.width}x${vp.height}, the ${tab} tab`);
      }
    }
    return found;
  };
  await playToEnd(s);
  const counts = await sweep('after a game');
  await s.page.setViewportSize(DESK);
  await showPanel(s, 'study');
  await runStudy(s, { caseName: 'all', games: 4, seed: 2, timeout: 120_000 });
  counts.push(...await sweep('after a four-case study'));
  figure('board: axe-core violations', counts.join('; '));
  s.assertClean();
});
