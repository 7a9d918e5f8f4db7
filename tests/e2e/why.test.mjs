/// End-to-end tests of the arena's words: the readout in
/// words from the core, the outcome card with the winner's three conditions (or a
/// draw's closest approaches), no outcome before the animation reaches it (live games
/// and replays), a live region that speaks once per decision and a text alternative
/// of the arena. Screenshots go to tests/artifacts/ (outcome-card-*, readout-*).

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { useBrowser, figure } from './harness.mjs';
import { pageHelpers, state, runStudy, showPanel } from './page.mjs';

const env = useBrowser({ viewport: { width: 1440, height: 900 } });
const { openPage } = pageHelpers(env);
const PHONE = { width: 390, height: 844 };
const DEG = 180 / Math.PI;

/// Records, in the page, every change of the status line, the outcome card and the
/// live regions with the shown time at that moment (no sampling: nothing slips by).
function record(s) {
  return s.evaluate(() => {
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    const r = { records: [], live: 0 };
    const session = window.dogfight.session;
    const snap = (what) => r.records.push({
      what,
      shown: session.shownTime,
      outcome: q('status').dataset.outcome,
      text: q('status').textContent,
      card: q('outcome-card') ? !q('outcome-card').hidden : false,
    });
    new MutationObserver(() => snap('status')).observe(q('status'), { attributes: true, childList: true, characterData: true, subtree: true });
    if (q('outcome-card')) new MutationObserver(() => snap('card')).observe(q('outcome-card'), { attributes: true, childList: true, subtree: true });
    // Every change inside any live region of the page (aria-live, or a role that
    // implies it).
    new MutationObserver((list) => {
      for (const m of list) {
        const el = m.target.nodeType === 1 ? m.target : m.target.parentElement;
        if (el?.closest('[aria-live]:not([aria-live="off"]), [role="status"], [role="log"], [role="alert"]')) r.live += 1;
      }
    }).observe(document.body, { childList: true, characterData: true, subtree: true });
    window.__why = r;
  });
}

/// The records made so far and the flown end of the game (the last frame's time).
const records = (s) => s.evaluate(() => {
  const f = window.dogfight.session.frames;
  return { ...window.__why, end: f[f.length - 9] };
});

/// Asserts that no record before the end time tells the outcome.
function assertNoSpoiler(r, end, what) {
  const early = r.records.filter((x) => x.shown < end - 1e-9);
  assert.ok(early.length > 0, `${what}: records before the end (${r.records.length} in all)`);
  for (const x of early) {
    assert.equal(x.outcome, 'ongoing', `${what}: data-outcome at t = ${x.shown} s of ${end} s: ${JSON.stringify(x)}`);
    assert.doesNotMatch(x.text, /wins|Draw/, `${what}: the status at t = ${x.shown} s of ${end} s`);
    assert.equal(x.card, false, `${what}: the outcome card at t = ${x.shown} s of ${end} s`);
  }
}

/// The card's conditions as data: `{ key, value, min, max, holds, text }`.
const cardConditions = (s, selector = '[data-testid="outcome-card"] ul.conditions li') =>
  s.evaluate((sel) => [...document.querySelectorAll(sel)].map((li) => ({
    key: li.dataset.key,
    value: Number(li.dataset.value),
    min: li.dataset.min === undefined ? null : Number(li.dataset.min),
    max: Number(li.dataset.max),
    holds: li.dataset.holds === 'true',
    text: li.textContent,
  })), selector);

test('the readout says bearing, angle-off and range in words with units, from the core', async () => {
  const s = await openPage('p1=mg&p2=mg&seed=3');
  const readout = s.byTestId('readout');
  const text = await readout.textContent();
  for (const word of ['bearing ψ', 'angle-off φ', 'range d', 'Blue', 'Red', '°', ' m', 't = 0.00 s']) {
    assert.ok(text.includes(word), `the readout says "${word}": ${text}`);
  }
  // The numbers are the core's state at the shown time (the start).
  const st = await state(s);
  const blue = await s.evaluate(() => document.querySelector('[data-testid="readout"] [data-player="1"]').textContent);
  assert.ok(blue.includes(`bearing ψ ${(st.relative[0].bearing * DEG).toFixed(1)}°`), `${blue} vs ${JSON.stringify(st.relative[0])}`);
  assert.ok(blue.includes(`range d ${st.relative[0].range.toFixed(2)} m`), blue);
  // It follows the shown time.
  await s.byTestId('step').click();
  await s.waitFor(() => document.querySelector('[data-testid="readout"] .readout-time').textContent === 't = 1.00 s', undefined, { what: 'the readout at 1 s' });
  await s.screenshot('readout-desk');
  s.assertClean();
});

test('on a phone the readout sits below the arena, never over it', async () => {
  const s = await env.open('#p1=mg&p2=mg&seed=3', { viewport: PHONE });
  await s.ready();
  const box = await s.evaluate(() => {
    const r = (sel) => document.querySelector(sel).getBoundingClientRect();
    const a = r('.arena-wrap');
    const b = r('[data-testid="readout"]');
    return { arenaBottom: a.bottom, top: b.top, left: b.left, right: b.right, width: innerWidth };
  });
  assert.ok(box.top >= box.arenaBottom, `readout top ${box.top} below the arena's bottom ${box.arenaBottom}`);
  assert.ok(box.left >= 0 && box.right <= box.width, `within the screen: ${JSON.stringify(box)}`);
  await s.byTestId('readout').scrollIntoViewIfNeeded();
  await s.screenshot('readout-phone');
  s.assertClean();
});

test('a won game: no outcome before the animation reaches the win, then the card with the core\'s values', { timeout: 90_000 }, async () => {
  // MG against greedy from seed 9: blue wins at 14.60 s.
  const s = await openPage('p1=mg&p2=greedy&seed=9');
  await record(s);
  await s.evaluate(() => { window.dogfight.session.speed = 4; });
  await s.byTestId('play').click();
  await s.waitFor(() => window.dogfight.state().outcome !== 'ongoing' && !window.dogfight.session.isPlaying, undefined, { what: 'the end of the game', timeout: 60_000 });
  const st = await state(s);
  assert.match(st.outcome, /^win[12]$/, `a win: ${JSON.stringify(st)}`);
  const r = await records(s);
  assert.equal(r.end, st.time);
  assertNoSpoiler(r, st.time, 'live game');
  await s.waitFor(() => !document.querySelector('[data-testid="outcome-card"]')?.hidden, undefined, { what: 'the outcome card' });
  figure('why: win time of the no-spoiler game', st.time, 's');
  // The card: the winner's three conditions, their values the core's end state.
  const w = st.outcome === 'win1' ? 0 : 1;
  const rel = st.relative[w];
  const c = await cardConditions(s);
  assert.deepEqual(c.map((x) => x.key), ['range', 'bearing', 'angleOff']);
  assert.ok(c.every((x) => x.holds), JSON.stringify(c));
  assert.equal(c[0].value, rel.range, 'range d at the end');
  assert.ok(Math.abs(c[1].value - rel.bearing * DEG) < 1e-9, `bearing ${c[1].value} vs ${rel.bearing * DEG}`);
  assert.ok(Math.abs(c[2].value - rel.angleOff * DEG) < 1e-9, `angle-off ${c[2].value} vs ${rel.angleOff * DEG}`);
  const setup = await s.evaluate(() => window.dogfight.setup().winSet);
  assert.equal(c[0].max, setup.dMax);
  assert.equal(c[0].min, setup.dMin);
  assert.ok(Math.abs(c[1].max - setup.bearingMax * DEG) < 1e-9);
  assert.match(c[0].text, new RegExp(`0\\.1 m < range d ${rel.range.toFixed(2)} m < 3 m`));
  assert.match(c[1].text, new RegExp(`bearing ψ ${(rel.bearing * DEG).toFixed(1)}° < 30°`));
  assert.match(c[2].text, new RegExp(`angle-off φ ${(rel.angleOff * DEG).toFixed(1)}° < 60°`));
  const card = await s.byTestId('outcome-card').textContent();
  assert.match(card, new RegExp(`${w === 0 ? 'Blue' : 'Red'} wins at ${st.time.toFixed(2)} s`));
  // The status says it too, now, in the winner's colour.
  assert.equal(await s.byTestId('status').getAttribute('data-outcome'), st.outcome);
  // The arena's text alternative follows the game and ends with the outcome (it is
  // rewritten at most once a second).
  await s.waitFor(() => /wins/.test(document.getElementById('arena-desc').textContent), undefined, { what: 'the arena description at the end', timeout: 3000 });
  const desc = await s.evaluate(() => {
    const canvas = document.querySelector('[data-testid="arena"]');
    return document.getElementById(canvas.getAttribute('aria-describedby')).textContent;
  });
  assert.match(desc, /blue at x -?\d+\.\d m, y -?\d+\.\d m, heading -?\d+°; red at .*range \d+\.\d m\. (Blue|Red) wins/, desc);
  await s.byTestId('outcome-card').scrollIntoViewIfNeeded();
  await s.screenshot('outcome-card-desk');
  s.assertClean();
});

test('a draw: no win in K_game maneuvers and each aircraft\'s closest approach (phone)', { timeout: 60_000 }, async () => {
  const s = await env.open('#p1=hold&p2=hold&k=4&seed=2', { viewport: PHONE });
  await s.ready();
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.byTestId('play').click();
  await s.waitFor(() => !document.querySelector('[data-testid="outcome-card"]').hidden, undefined, { what: 'the outcome card', timeout: 30_000 });
  const card = await s.byTestId('outcome-card').textContent();
  assert.match(card, /Draw: no win in K_game = 4 maneuvers/);
  const closest = await s.evaluate(() => [...document.querySelectorAll('[data-testid="outcome-card"] .closest')].map((b) => ({ player: b.dataset.player, held: Number(b.dataset.held), items: b.querySelectorAll('li').length })));
  assert.deepEqual(closest.map((c) => [c.player, c.items]), [['1', 3], ['2', 3]]);
  assert.ok(closest.every((c) => c.held < 3), JSON.stringify(closest));
  // The card fits the phone's width (the page's own overflow is the phone layout's).
  const fit = await s.evaluate(() => {
    const c = document.querySelector('[data-testid="outcome-card"]');
    const b = c.getBoundingClientRect();
    return { left: b.left, right: b.right, inner: c.scrollWidth - c.clientWidth, width: innerWidth };
  });
  assert.ok(fit.left >= 0 && fit.right <= fit.width && fit.inner <= 0, `the card fits: ${JSON.stringify(fit)}`);
  await s.byTestId('outcome-card').scrollIntoViewIfNeeded();
  await s.screenshot('outcome-card-phone');
  s.assertClean();
});

test('a replayed study game shows its outcome only at its end', { timeout: 90_000 }, async () => {
  const s = await openPage('p1=mg&p2=mg&seed=3');
  await runStudy(s, { caseName: 'current', games: 8, seed: 3, timeout: 60_000 });
  // The longest win of the study: the most time before its outcome.
  const game = await s.evaluate(() => window.dogfight.lastStudy().results.filter((g) => g.outcome !== 'draw').sort((a, b) => b.winTime - a.winTime)[0]);
  assert.ok(game && game.winTime > 0.5, `a win to replay: ${JSON.stringify(game)}`);
  await record(s);
  await s.evaluate((i) => window.dogfight.session.replay(window.dogfight.lastStudy().config, i), game.index);
  await s.waitFor(() => document.querySelector('[data-testid="status"]').textContent.startsWith('replay of study game'), undefined, { what: 'the replay' });
  await new Promise((r) => setTimeout(r, 300));
  const early = await records(s);
  assertNoSpoiler(early, game.winTime, 'replay');
  // To the end at once: now the outcome shows, with its card.
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.waitFor((o) => document.querySelector('[data-testid="status"]').dataset.outcome === o, game.outcome, { what: 'the replay at its end' });
  const c = await cardConditions(s);
  assert.ok(c.length === 3 && c.every((x) => x.holds), JSON.stringify(c));
  s.assertClean();
});

test('the live region speaks once per decision: at most 10 changes in 3 s of play', { timeout: 60_000 }, async () => {
  const s = await openPage('p1=mg&p2=mg&seed=2&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0');
  await record(s);
  await s.byTestId('play').click();
  await new Promise((r) => setTimeout(r, 3000));
  await s.byTestId('play').click();
  const r = await records(s);
  figure('why: live-region changes in 3 s of play', r.live);
  assert.ok(r.live <= 10, `${r.live} live-region changes in 3 s`);
  // The status line is no live region any more (it changes at every frame).
  assert.equal(await s.byTestId('status').getAttribute('aria-live'), null);
  assert.equal(await s.byTestId('status').getAttribute('role'), null);
  const said = await s.byTestId('announcer').textContent();
  assert.match(said, /^Maneuver \d+: blue (left|hold|right), red (left|hold|right)$/, said);
  s.assertClean();
});

test('a human game: its decisions are spoken and its card shows at the end', { timeout: 60_000 }, async () => {
  const s = await openPage('p2=hold&k=2&s1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0');
  await showPanel(s, 'play');
  await s.byTestId('human-side').selectOption('1');
  await s.byTestId('human-mode').selectOption('turn');
  await s.evaluate(() => document.activeElement?.blur());
  await s.page.keyboard.press('d');
  await s.waitFor(() => /^Maneuver 1: blue right, red hold$/.test(document.querySelector('[data-testid="announcer"]').textContent), undefined, { what: 'the first decision spoken' });
  await s.page.keyboard.press('a');
  await s.waitFor(() => !document.querySelector('[data-testid="outcome-card"]').hidden, undefined, { what: 'the outcome card', timeout: 20_000 });
  assert.match(await s.byTestId('outcome-card').textContent(), /Draw: no win in K_game = 2 maneuvers/);
  await s.waitFor(() => /^Draw: no win in K_game = 2 maneuvers$/.test(document.querySelector('[data-testid="announcer"]').textContent), undefined, { what: 'the outcome spoken', timeout: 3000 });
  s.assertClean();
});
