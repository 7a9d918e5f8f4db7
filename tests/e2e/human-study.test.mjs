/// End-to-end tests of human play as a game (the YOU mark, the prompt, the move
/// buttons in view with the arena, the end text, the search's advice after each move)
/// and of the four-cases study view (one row per case, the paper's findings next to
/// the bars, the games list labelled with its case, focus on the result, rows
/// replayed by keyboard). Screenshots: human-desk/phone, study-cases-desk/phone.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { useBrowser, figure } from './harness.mjs';
import { pageHelpers, maneuvers, waitManeuvers, state, setNumber, runFourCases, showPanel } from './page.mjs';

const env = useBrowser();
const { openPage } = pageHelpers(env);

const DESK = { width: 1440, height: 900 };
const PHONE = { width: 390, height: 844 };
/// Far apart, both flying north, a three-maneuver game: it cannot be won in time, so
/// it ends (a draw) after three moves of the person.
const SHORT_GAME = 's1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0&p2=mg&k=3&seed=3';
const END_TEXT = { win1: 'You win', win2: 'The AI got behind you', draw: 'Draw' };

/// Records every text the page draws on a canvas (the arena draws its labels so).
async function recordCanvasText(s) {
  await s.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.__drawn = [];
    const fill = CanvasRenderingContext2D.prototype.fillText;
    CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
      if (this.canvas?.dataset?.testid === 'arena') w.__drawn.push(String(text));
      return fill.call(this, text, ...rest);
    };
  });
}

/// The texts drawn on the arena since the last call (after two animation frames).
async function drawnTexts(s) {
  return s.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const w = /** @type {any} */ (window);
    const list = w.__drawn.splice(0);
    // A redraw on demand: the arena may already be idle.
    w.dogfight.playground.arena.resize();
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return [...list, ...w.__drawn.splice(0)];
  });
}

test('human play: YOU, the prompt, the buttons in view with the arena, advice after each move, the end text', { timeout: 120_000 }, async () => {
  const s = await openPage(SHORT_GAME);
  await s.page.setViewportSize(DESK);
  await recordCanvasText(s);
  assert.ok(!(await drawnTexts(s)).includes('YOU'), 'no YOU while nobody flies');
  await showPanel(s, 'play');

  await s.byTestId('human-side').selectOption('1');
  await s.evaluate(() => document.activeElement?.blur());
  assert.ok((await drawnTexts(s)).includes('YOU'), 'the arena marks your aircraft with YOU');

  const prompt = s.byTestId('human-prompt');
  await prompt.waitFor({ state: 'visible', timeout: 5000 });
  assert.equal((await prompt.textContent()).trim(), 'Your move: left, hold or right?');

  // The buttons are in view with the arena, beside it in the Play tab.
  const view = await s.evaluate(() => ({ w: innerWidth, h: innerHeight }));
  const arena = await s.byTestId('arena').boundingBox();
  const boxes = await Promise.all(['human-left', 'human-hold', 'human-right'].map((id) => s.byTestId(id).boundingBox()));
  for (const b of [arena, ...boxes]) {
    assert.ok(b.y >= 0 && b.y + b.height <= view.h && b.x >= 0 && b.x + b.width <= view.w, `${JSON.stringify(b)} in the ${view.w}x${view.h} view`);
  }

  const outcomeShown = () => s.evaluate(() => {
    const st = window.dogfight.state();
    return st.outcome;
  });
  const moves = ['left', 'right', 'hold'];
  for (let k = 0; k < moves.length; k++) {
    const m0 = await maneuvers(s);
    const t0 = Date.now();
    await s.byTestId(`human-${moves[k]}`).click();
    await waitManeuvers(s, m0 + 1);
    const advice = s.byTestId('human-advice');
    await s.waitFor(
      (n) => document.querySelector('[data-testid="human-advice"]')?.dataset.maneuver === String(n),
      m0 + 1,
      { timeout: 20_000, what: `advice for maneuver ${m0 + 1}` },
    );
    if (k === 0) figure('human_move_to_advice_ms', Date.now() - t0, 'ms');
    const a = await advice.evaluate((el) => ({ ...el.dataset, text: el.textContent, visible: el.checkVisibility() }));
    assert.ok(a.visible, 'the advice is visible');
    assert.equal(a.yours, moves[k], 'the advice is about the maneuver you flew');
    assert.ok(['left', 'hold', 'right'].includes(a.choice), `the search's choice ${a.choice}`);
    assert.equal(a.tactic, 'smcts-m', 'against MG the advice comes from the paper\'s SMCTS-M');
    assert.ok(Number.isFinite(Number(a.value)) && Number.isFinite(Number(a.best)), `values ${a.value} / ${a.best}`);
    assert.ok(Number(a.value) <= Number(a.best) + 1e-12, 'your maneuver is valued at most as the best');
    assert.match(a.text, /SMCTS-M/, 'the advice says which search');
    assert.ok(a.text.includes(a.choice), 'the advice names its choice');
    assert.ok(a.text.includes(Number(a.value).toFixed(2)), `the advice shows the value of your ${a.yours}: ${a.text}`);
    if (k === 0) {
      await s.screenshot('human-desk');
      await s.page.setViewportSize(PHONE);
      await s.byTestId('human-advice').scrollIntoViewIfNeeded();
      await s.screenshot('human-phone');
      await s.page.setViewportSize(DESK);
    }
  }
  const outcome = await outcomeShown();
  assert.notEqual(outcome, 'ongoing', 'the short game is over');
  const result = s.byTestId('human-result');
  await result.waitFor({ state: 'visible', timeout: 10_000 });
  const end = (await result.textContent()).trim();
  assert.ok(end.startsWith(END_TEXT[outcome]), `the end text for ${outcome}: "${end}"`);
  for (const [o, t] of Object.entries(END_TEXT)) if (o !== outcome) assert.ok(!end.startsWith(t), `not "${t}" for ${outcome}`);
  assert.ok(!(await prompt.isVisible()), 'no prompt once the game is over');
  await s.screenshot('human-end-desk');
  await s.byTestId('reset').click();
  assert.ok(!(await result.isVisible()), 'a reset clears the end text');
  s.assertClean();
});

test('the advice gives way to the next decision, and a reset cancels it', { timeout: 90_000 }, async () => {
  // A search that takes long: the advice uses the opponent's tactic (a search).
  const s = await openPage('s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0&p2=smcts-m:time-ms=1500&seed=3');
  await showPanel(s, 'play');
  await s.byTestId('human-side').selectOption('1');
  await s.evaluate(() => document.activeElement?.blur());
  const thinking = (n) => s.waitFor(
    (n) => {
      const el = document.querySelector('[data-testid="human-advice"]');
      return el?.dataset.state === 'thinking' && el.dataset.maneuver === String(n);
    },
    n,
    { timeout: 20_000, what: `the advice on maneuver ${n} running` },
  );
  await s.byTestId('human-left').click();
  await waitManeuvers(s, 1, 20_000);
  await thinking(1);
  const advice = s.byTestId('human-advice');
  assert.match(await advice.textContent(), /SMCTS-M/, 'the advice names the search it asks');
  assert.equal(await advice.getAttribute('data-tactic'), 'smcts-m:time-ms=1500', 'the opponent\'s own search');
  // The next move: its decision has every worker, the advice on move 1 gives way.
  await s.byTestId('human-hold').click();
  const during = await s.evaluate(() => new Promise((resolve) => {
    const seen = [];
    const t0 = performance.now();
    const look = () => {
      // Until the step: the advice on move 2 may start right after it.
      if (window.dogfight.state().maneuvers >= 2 || performance.now() - t0 > 15_000) {
        resolve(seen);
        return;
      }
      seen.push(window.dogfight.pool.slots.map((sl) => (sl.task && !sl.task.cancelled ? sl.task.group : '')).join(','));
      setTimeout(look, 20);
    };
    look();
  }), undefined, 20_000, 'watching the pool');
  assert.ok(during.length > 0 && during.every((g) => !g.includes(':advice')), `no advice ran beside the decision: ${[...new Set(during)].join(' | ')}`);
  assert.equal(await advice.getAttribute('data-state') === 'thinking' && await advice.getAttribute('data-maneuver') === '1', false, 'the advice on move 1 is no longer running');
  await thinking(2);
  await s.byTestId('reset').click();
  const after = await s.evaluate(() => ({ hidden: !document.querySelector('[data-testid="human-advice"]').checkVisibility(), maneuvers: window.dogfight.state().maneuvers }));
  assert.deepEqual(after, { hidden: true, maneuvers: 0 }, 'a reset clears the advice');
  // Nothing of the cancelled advice comes back later.
  await new Promise((r) => setTimeout(r, 2000));
  assert.ok(!(await advice.isVisible()), 'the cancelled advice stays away');
  s.assertClean();
});

test('four cases: one row per case, the paper\'s findings, the games list labelled, focus, keyboard replay', { timeout: 180_000 }, async () => {
  const s = await openPage();
  await s.page.setViewportSize(DESK);
  await runFourCases(s, { games: 2, seed: 5, timeout: 150_000 });
  const view = await s.evaluate(() => {
    const t = document.querySelector('[data-testid="study-cases"]');
    const head = [...t.querySelectorAll('thead th')].map((th) => th.textContent.trim());
    const rows = [...t.tBodies[0].querySelectorAll('tr[data-case]')].map((r) => [...r.cells].map((c) => c.textContent.trim()));
    const cases = window.dogfight.session.wasm.describe().cases;
    const findings = cases.map((c) => document.querySelector(`[data-testid="study-finding-${c.name}"]`)?.textContent ?? null);
    const visible = cases.map((c) => document.querySelector(`[data-testid="study-finding-${c.name}"]`)?.checkVisibility() ?? false);
    return { head, rows, names: cases.map((c) => c.name), wanted: cases.map((c) => c.finding), findings, visible, tableVisible: t.checkVisibility(), active: document.activeElement?.dataset.testid ?? document.activeElement?.tagName };
  });
  assert.ok(view.tableVisible, 'the cases table is visible');
  assert.equal(view.head[0], 'Case', 'the first column is the case');
  assert.deepEqual(view.rows.map((r) => r[0]), view.names, 'one row per case, in order');
  assert.deepEqual(view.findings, view.wanted, 'each case\'s finding is the description\'s');
  assert.deepEqual(view.visible, [true, true, true, true], 'the findings are visible');
  assert.equal(view.active, 'study-result-title', 'focus goes to the result');

  // The games list says whose games it shows, and shows another case's on request.
  const list = s.byTestId('study-games-list');
  await list.locator('summary').click();
  const caption = () => s.evaluate(() => document.querySelector('#study-games-table caption').textContent);
  assert.match(await caption(), /Case IV/, 'the games list is labelled with its case');
  await s.byTestId('study-games-case').selectOption('II');
  assert.match(await caption(), /Case II\b/, 'the games list follows the chosen case');
  const gameII = await s.evaluate(() => window.dogfight.session.study.cases.find((c) => c.config.case === 'II').results[1]);
  await s.byTestId('study-result').scrollIntoViewIfNeeded();
  await s.screenshot('study-cases-desk');
  await s.page.setViewportSize(PHONE);
  await s.byTestId('study-result-title').evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await s.screenshot('study-cases-phone');
  // The new parts fit the phone (a wide table scrolls inside its own box).
  const sticking = await s.evaluate(() => ['#study-cases-box', '#study-findings', '.games-list', '#study-result-title']
    .filter((q) => document.querySelector(q).getBoundingClientRect().right > window.innerWidth + 0.5));
  assert.deepEqual(sticking, [], `wider than the phone: ${sticking}`);
  await s.page.setViewportSize(DESK);

  // By keyboard only: from the list's case choice, Tab reaches a row's replay button.
  await s.byTestId('study-games-case').focus();
  await s.page.keyboard.press('Tab');
  const focused = await s.evaluate(() => {
    const el = document.activeElement;
    const cs = getComputedStyle(el);
    return { tag: el.tagName, testid: el.dataset.testid, outline: cs.outlineStyle, width: parseFloat(cs.outlineWidth) };
  });
  assert.deepEqual([focused.tag, focused.testid], ['BUTTON', 'study-replay-0'], 'a row is a button');
  assert.ok(focused.outline !== 'none' && focused.width >= 2, `a visible focus ring (${focused.outline} ${focused.width}px)`);
  await s.page.keyboard.press('ArrowDown');
  assert.equal(await s.evaluate(() => document.activeElement.dataset.testid), 'study-replay-1', 'ArrowDown goes to the next row');
  // The status tells a replay's outcome only when it is shown: run it to its end at once.
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.page.keyboard.press('Space');
  await s.waitFor(
    (g) => {
      const st = document.querySelector('[data-testid="status"]');
      return st.textContent.includes(`study game ${g.index} `) && st.dataset.outcome === g.outcome && st.dataset.maneuvers === String(g.maneuvers);
    },
    gameII,
    { timeout: 20_000, what: `the replay of Case II's game 1 (${JSON.stringify(gameII)})` },
  );
  assert.equal((await state(s)).maneuvers, 0, 'a replay does not touch the engagement');
  s.assertClean();
});

test('a single study puts the focus on its result; the playground links to the course page and its matrix mode', { timeout: 90_000 }, async () => {
  const s = await openPage();
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('I');
  await setNumber(s, 'study-games', 2);
  await s.byTestId('study-run').click();
  await s.waitFor(() => document.activeElement?.dataset.testid === 'study-result-title', undefined, { timeout: 60_000, what: 'focus on the result' });
  const title = await s.byTestId('study-result-title').evaluate((el) => ({ text: el.textContent, tabindex: el.getAttribute('tabindex') }));
  assert.match(title.text, /Case I\b/);
  assert.equal(title.tabindex, '-1');
  assert.ok(!(await s.byTestId('study-cases').isVisible()), 'no cases table for one study');
  assert.ok(!(await s.byTestId('study-games-case').isVisible()), 'no case choice for one study');

  const links = await s.evaluate(() => [...document.querySelectorAll('a[href]')].map((a) => ({ href: a.getAttribute('href'), text: a.textContent, testid: a.dataset.testid })));
  const course = links.find((l) => l.testid === 'link-course');
  const matrix = links.find((l) => l.testid === 'link-matrix');
  assert.equal(course?.href, 'course-example.html');
  assert.equal(matrix?.href, 'course-example.html#matrix');
  // The anchor is the course page's matrix-mode widget.
  const lesson = await env.open('course-example.html#matrix');
  const target = await lesson.evaluate(() => {
    const h = document.getElementById('matrix');
    let el = h?.nextElementSibling;
    while (el && el.tagName !== 'SMCTS-DOGFIGHT' && el.tagName !== 'H2') el = el.nextElementSibling;
    return { heading: h?.tagName ?? null, widget: el?.getAttribute('mode') ?? null };
  });
  assert.deepEqual(target, { heading: 'H2', widget: 'matrix' }, 'course-example.html#matrix is the matrix mode');
  s.assertClean();
});
