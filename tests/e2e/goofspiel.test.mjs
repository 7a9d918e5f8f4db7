/// End-to-end tests of the widget's Goofspiel mode (issue 15, part 7) on the course
/// page: a student plays all turns of Goofspiel(5) by clicking cards; after each turn
/// the value shown is the exact value of that position as the page's own wasm solves
/// it (`GameMatch.value()`, to 1e-9), the computer's card is one it still held, the
/// points add up, and the result and "New game" show at the end. Keyboard play, the
/// 390 px phone and axe-core too. Screenshots go to tests/artifacts/goofspiel-*.png.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see these tests fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';

const env = useBrowser({ viewport: { width: 1280, height: 900 } });
const AXE = path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js');
const W = 'smcts-dogfight[mode="goofspiel"]';

/// Opens the course page at `viewport` and waits for the Goofspiel widget's hand.
async function openGame(viewport) {
  const s = await env.open('course-example.html', { viewport });
  await s.waitFor((w) => customElements.get('smcts-dogfight') !== undefined && document.querySelector(w) !== null, W, { what: 'the widget defined' });
  await s.evaluate((w) => document.querySelector(w).ready, W, 60_000, 'the widget ready');
  const widget = s.page.locator(W);
  await widget.scrollIntoViewIfNeeded();
  await widget.getByTestId('goofspiel-card').first().waitFor({ timeout: 30_000 });
  return { s, widget };
}

/// What the widget shows: the value (its full-precision data attribute and text), the
/// points, the hand, the computer's cards and the last turn.
const shown = (s) => s.evaluate((w) => {
  const root = document.querySelector(w).shadowRoot;
  const q = (id) => root.querySelector(`[data-testid="${id}"]`);
  return {
    value: q('goofspiel-value').dataset.value,
    valueText: q('goofspiel-value').textContent,
    turn: Number(q('goofspiel-value').dataset.turn),
    points: [Number(q('goofspiel-score').dataset.p1), Number(q('goofspiel-score').dataset.p2)],
    hand: [...root.querySelectorAll('[data-testid="goofspiel-card"]')].map((b) => Number(b.dataset.card)),
    theirs: q('goofspiel-computer-hand').textContent,
    last: [...q('goofspiel-last').querySelectorAll('li')].map((li) => li.textContent),
    nash: [...q('goofspiel-nash').querySelectorAll('li')].map((li) => Number(li.dataset.p)),
    result: q('goofspiel-result').textContent,
    newGame: !q('goofspiel-new').hidden,
  };
}, W);

/// The exact value of the position after `plays` (cards of both players, in order),
/// computed in the page by its wasm, independently of the widget.
const exactValue = (s, plays) => s.evaluate(async (p) => {
  const wasm = await import('./pkg/smcts_dogfight.js');
  const m = new wasm.GameMatch('goofspiel:cards=5,returns=pd');
  for (const [c1, c2] of p) {
    const st = m.state();
    const index = (k, c) => st.actions[k].find((a) => a.name === `card ${c}`).index;
    m.play(index(0, c1), index(1, c2));
  }
  const v = m.value();
  m.free();
  return v;
}, plays);

/// The computer's cards parsed from "The computer's cards left: 1, 2, 4".
const theirCards = (text) => (text.match(/\d+/g) ?? []).map(Number);

test('a whole Goofspiel(5) match by clicking cards: the exact value after each turn, legal computer cards, the result', { timeout: 180_000 }, async () => {
  const { s, widget } = await openGame({ width: 1280, height: 900 });
  let v = await shown(s);
  assert.deepEqual(v.hand, [1, 2, 3, 4, 5]);
  assert.equal(Number(v.value), await exactValue(s, []), 'the value of the start');
  await s.screenshot('goofspiel-desk-start');
  // What the page's thread spends on a match's exact solution (once per match), and on
  // the per-turn calls: a figure, not a timed assertion.
  const cost = await s.evaluate(async () => {
    const wasm = await import('./pkg/smcts_dogfight.js');
    const t0 = performance.now();
    const m = new wasm.GameMatch('goofspiel:cards=5,returns=pd');
    m.value();
    const t1 = performance.now();
    m.state();
    m.solution();
    m.play(0, 0);
    m.value();
    const t2 = performance.now();
    m.free();
    return { solve: t1 - t0, turn: t2 - t1 };
  });
  figure('goofspiel_page_solve_ms', cost.solve.toFixed(2), 'ms');
  figure('goofspiel_page_turn_calls_ms', cost.turn.toFixed(3), 'ms');
  const plays = [];
  // Play the middle card each turn (the last card goes by itself).
  while (v.hand.length > 1) {
    const mine = v.hand[Math.floor(v.hand.length / 2)];
    const before = { theirs: theirCards(v.theirs), turn: v.turn };
    const t0 = Date.now();
    await widget.locator(`[data-testid="goofspiel-card"][data-card="${mine}"]`).click();
    await s.waitFor(([w, turn]) => Number(document.querySelector(w).shadowRoot.querySelector('[data-testid="goofspiel-value"]').dataset.turn) > turn, [W, before.turn], { timeout: 30_000, what: 'the turn played' });
    figure('goofspiel_turn_ms', Date.now() - t0, 'ms');
    v = await shown(s);
    // The last turn: "Point card P: you A, computer B: ..." (two lines when the forced last cards follow).
    const tricks = v.last.map((line) => line.match(/Point card (\d+): you (\d+), computer (\d+)/).slice(1).map(Number));
    assert.ok(tricks.length >= 1, `the last turn is shown: ${v.last}`);
    assert.equal(tricks[0][1], mine, 'my card is the one played');
    for (const [, a, b] of tricks) {
      assert.ok(before.theirs.includes(b), `the computer's ${b} is one it held (${before.theirs})`);
      before.theirs.splice(before.theirs.indexOf(b), 1);
      plays.push([a, b]);
    }
    assert.deepEqual(theirCards(v.theirs), before.theirs, 'the computer\u2019s cards left');
    const value = Number(v.value);
    assert.ok(Number.isFinite(value), `the value is a number: ${v.value}`);
    const exact = await exactValue(s, plays.slice(0, plays.length - (tricks.length - 1)));
    assert.ok(Math.abs(value - exact) < 1e-9, `value ${value} = exact ${exact}`);
    assert.ok(v.valueText.length > 20, 'the value is explained in words');
    assert.ok(Math.abs(v.nash.reduce((a, b) => a + b, 0) - 1) < 1e-9, `Nash bars sum to 1: ${v.nash}`);
  }
  // Over: all five point cards fell, the points add up, the result and New game show.
  assert.equal(plays.length, 5);
  const won = [0, 0];
  plays.forEach(([a, b], i) => {
    if (a !== b) won[a > b ? 0 : 1] += 5 - i;
  });
  assert.deepEqual(v.points, won, 'the points are the tricks won');
  assert.equal(Number(v.value), v.points[0] - v.points[1], 'the final value is the point difference');
  assert.match(v.result, /(You win|The computer wins|A draw), \d+ to \d+\./);
  assert.ok(v.newGame, 'a New game button');
  await s.screenshot('goofspiel-desk-end');
  await widget.getByTestId('goofspiel-new').click();
  const again = await shown(s);
  assert.deepEqual(again.hand, [1, 2, 3, 4, 5], 'a new game deals the cards again');
  assert.deepEqual(again.points, [0, 0]);
  s.assertClean();
});

test('keyboard only, a 390 px phone without sideways scrolling, and axe-core clean', { timeout: 180_000 }, async () => {
  const { s, widget } = await openGame({ width: 390, height: 844 });
  // Keyboard: focus the first card, Enter plays it; focus moves to the next hand.
  await widget.locator('[data-testid="goofspiel-card"]').first().focus();
  await s.page.keyboard.press('Enter');
  await s.waitFor((w) => document.querySelector(w).shadowRoot.querySelector('[data-testid="goofspiel-value"]').dataset.turn === '1', W, { timeout: 30_000, what: 'the keyboard turn' });
  const focused = await s.evaluate((w) => document.querySelector(w).shadowRoot.activeElement?.dataset.testid ?? null, W);
  assert.equal(focused, 'goofspiel-card', 'focus stays on a card');
  const wide = await s.evaluate((w) => ({ page: document.documentElement.scrollWidth, view: innerWidth, box: document.querySelector(w).getBoundingClientRect().right }), W);
  assert.ok(wide.page <= wide.view, `no sideways scroll at 390 px: ${JSON.stringify(wide)}`);
  assert.ok(wide.box <= wide.view, 'the widget fits');
  await widget.screenshot({ path: path.join(REPO, 'tests', 'artifacts', 'goofspiel-phone.png') });
  await s.screenshot('goofspiel-phone-page');
  assert.ok(existsSync(AXE), `${AXE} is missing: scripts/e2e.sh installs axe-core`);
  await s.page.evaluate(readFileSync(AXE, 'utf8'));
  const violations = await s.page.evaluate(async (w) => (await window.axe.run(document.querySelector(w))).violations.map((v) => ({
    id: v.id, nodes: v.nodes.slice(0, 4).map((n) => `${n.target.join(' >> ')}: ${n.failureSummary?.split('\n')[1]?.trim() ?? ''}`),
  })), W);
  figure('goofspiel_axe_violations', violations.length);
  assert.deepEqual(violations, [], 'axe on the Goofspiel widget');
  s.assertClean();
});

test('a bad seed is refused by the core and named in the widget, not replaced by another', { timeout: 120_000 }, async () => {
  const { s } = await openGame({ width: 1280, height: 900 });
  const banner = await s.evaluate(async () => {
    const w = document.createElement('smcts-dogfight');
    w.setAttribute('mode', 'goofspiel');
    w.setAttribute('seed', '2.5');
    document.body.append(w);
    await w.ready;
    const root = w.shadowRoot;
    const deadline = Date.now() + 20_000;
    while (Date.now() < deadline) {
      const b = root.querySelector('.banner.error');
      if (b) return { text: b.textContent, cards: root.querySelectorAll('[data-testid="goofspiel-card"]').length };
      await new Promise((r) => setTimeout(r, 50));
    }
    return null;
  });
  assert.ok(banner, 'an error banner shows');
  assert.match(banner.text, /seed/);
  assert.match(banner.text, /integer/);
  assert.equal(banner.cards, 0, 'no game starts with another seed');
});
