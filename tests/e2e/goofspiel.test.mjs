/// End-to-end tests of the widget's Goofspiel mode on the course page: a student plays
/// all turns of Goofspiel(5) by clicking cards; after each turn the value shown is the
/// exact value of that position as the page's own wasm solves it (`GameMatch.value()`,
/// to 1e-9), the computer's card is one it still held, the points add up, and the
/// result and "New game" show at the end. Keyboard play, the 390 px phone and axe-core
/// too. On a page of its own: the core's reading of the attributes (too many cards
/// however spelled, a tactic the game mode has not, a budget too long for a turn, all
/// refused at the start without a stall), a long search that beats through a short
/// watchdog, and New game during a search. Screenshots go to
/// tests/artifacts/goofspiel-*.png.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see these tests fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO } from './harness.mjs';

const WWW = process.env.E2E_WWW ? path.resolve(process.env.E2E_WWW) : path.join(REPO, 'www');
/// The course page at the root; the widget fixtures (a blank page that loads
/// /www/widget.js) at /fixture/.
const env = useBrowser({ viewport: { width: 1280, height: 900 }, mounts: { '/www/': WWW, '/fixture/': path.join(REPO, 'tests', 'e2e', 'fixtures', 'widget') } });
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
  // The new match is dealt by a worker.
  await s.waitFor((w) => document.querySelector(w).shadowRoot.querySelector('[data-testid="goofspiel-value"]').dataset.turn === '0', W, { what: 'the new game dealt' });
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

/// A Goofspiel widget with `attrs` on a blank page (`poolOptions` for its pool):
/// resolves, once it shows either its hand or an error banner, with what it shows, and
/// the longest main-thread gap of the while (setTimeout ticks: a solve or search on the
/// page's thread would stall them).
async function lone(attrs, { poolOptions } = {}) {
  const s = await env.open('/fixture/blank.html', { poolOptions });
  const out = await s.evaluate(async (attrs) => {
    let last = performance.now();
    let gap = 0;
    let ticking = true;
    const tick = () => {
      const now = performance.now();
      gap = Math.max(gap, now - last);
      last = now;
      if (ticking) setTimeout(tick, 0);
    };
    tick();
    await customElements.whenDefined('smcts-dogfight');
    const w = document.createElement('smcts-dogfight');
    w.setAttribute('mode', 'goofspiel');
    for (const [k, v] of Object.entries(attrs)) w.setAttribute(k, v);
    document.getElementById('host').append(w);
    await w.ready;
    const deadline = Date.now() + 30_000;
    while (Date.now() < deadline) {
      const root = w.shadowRoot;
      const banner = root.querySelector('.banner.error');
      const cards = root.querySelectorAll('[data-testid="goofspiel-card"]').length;
      if (banner || cards) {
        ticking = false;
        return { banner: banner?.textContent ?? null, cards, status: root.querySelector('[data-testid="goofspiel-status"]')?.textContent ?? null, gap };
      }
      await new Promise((r) => setTimeout(r, 20));
    }
    ticking = false;
    return null;
  }, attrs, 60_000, 'the lone widget');
  assert.ok(out, `the widget with ${JSON.stringify(attrs)} showed neither a hand nor an error`);
  return { s, ...out };
}

test('the core reads the attributes: too many cards however spelled, a tactic the game mode has not, a budget too long for a turn, all refused at the start', { timeout: 240_000 }, async () => {
  for (const [attrs, path, rule] of [
    [{ cards: '+8' }, 'cards', /at most 5 cards/],
    [{ cards: '+16' }, 'cards', /at most 5 cards/],
    [{ p2: 'mg' }, 'p2', /search tactic/],
    [{ p2: 'smcts:policy=rm,iterations=8000000' }, 'p2.iterations', /at most 1000000 iterations/],
  ]) {
    const t0 = Date.now();
    const w = await lone(attrs);
    figure(`goofspiel_refusal_${path}_${attrs.cards ?? 'p2'}_main_thread_gap_ms`, w.gap.toFixed(0), 'ms');
    assert.ok(w.banner, `${JSON.stringify(attrs)}: refused at the start, not at a later turn (shows ${w.cards} cards: ${w.status})`);
    assert.match(w.banner, new RegExp(path.replace('.', '\\.')), `the banner names ${path}: ${w.banner}`);
    assert.match(w.banner, rule);
    assert.equal(w.cards, 0, 'no game starts');
    // A bound that catches a solve on the page's thread (seconds for Goofspiel(8)).
    assert.ok(w.gap < 1000, `the page's thread was never stalled for long: ${w.gap.toFixed(0)} ms`);
    figure('goofspiel_refusal_ms', Date.now() - t0, 'ms');
    w.s.assertClean();
    await w.s.close();
  }
});

test('a long search beats through a short watchdog, and New game during a search cancels it at once', { timeout: 240_000 }, async () => {
  // A watchdog of a second; the search takes three in one wasm call (a time budget
  // within the widget's most): only its heartbeats keep its worker alive.
  const poolOptions = { watchdogMs: 1000, pingMs: 200, heartbeatMs: 100, cancelGraceMs: 300 };
  const { s } = await lone({ p2: 'smcts:policy=rm,time-ms=3000' }, { poolOptions });
  const W1 = 'smcts-dogfight[mode="goofspiel"]';
  const q = (id) => s.evaluate(([w, id]) => document.querySelector(w).shadowRoot.querySelector(`[data-testid="${id}"]`)?.textContent ?? null, [W1, id]);
  const replaced = () => s.evaluate(() => window.__pool.replaced);
  // The shared pool, from the page's runtime module.
  await s.evaluate(async () => {
    const rt = await import('/www/engine/runtime.js');
    window.__pool = rt.poolState().pool;
  });
  const turn = async () => {
    const t0 = Date.now();
    await s.page.locator(W1).locator('[data-testid="goofspiel-card"][data-card="5"]').click();
    await s.waitFor((w) => document.querySelector(w).shadowRoot.querySelector('[data-testid="goofspiel-value"]').dataset.turn === '1', W1, { timeout: 180_000, what: 'the long turn' });
    return Date.now() - t0;
  };
  const ms = await turn();
  figure('goofspiel_long_turn_ms', ms, 'ms');
  assert.ok(ms > 2 * poolOptions.watchdogMs, `the search outlasted the watchdog (${ms} ms), or this test proves nothing`);
  assert.equal(await replaced(), 0, 'no worker was taken for a hung one');
  // Now New game while the computer searches: the hand is dealt again at once and the
  // search is cancelled (its worker, deep in one wasm call, replaced after the grace).
  await s.page.locator(W1).locator('[data-testid="goofspiel-card"]').first().click();
  await s.waitFor((w) => /searching/.test(document.querySelector(w).shadowRoot.querySelector('[data-testid="goofspiel-status"]').textContent), W1, { what: 'the search under way' });
  const t0 = Date.now();
  await s.page.locator(W1).getByTestId('goofspiel-new').click();
  await s.waitFor((w) => {
    const root = document.querySelector(w).shadowRoot;
    return root.querySelector('[data-testid="goofspiel-value"]').dataset.turn === '0' && root.querySelectorAll('[data-testid="goofspiel-card"]').length === 5;
  }, W1, { timeout: 20_000, what: 'the new game' });
  figure('goofspiel_new_game_during_search_ms', Date.now() - t0, 'ms');
  assert.match(await q('goofspiel-status'), /Your move/);
  assert.deepEqual(await q('goofspiel-last'), '', 'nothing of the cancelled turn is shown');
  s.assertClean();
});
