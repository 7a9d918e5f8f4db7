/// End-to-end tests of the playground's timeline (the slider under the arena that
/// scrubs a running, finished or replayed game) and of the evaluation chart under it
/// (range, bearing and angle-off over time, the win set's limits, a search's root
/// value). Screenshots go to tests/artifacts/timeline-*.png and eval-chart-*.png.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { useBrowser, ARTIFACTS } from './harness.mjs';
import { pageHelpers, canvasDigest, runStudy } from './page.mjs';

const env = useBrowser();
const { openPage } = pageHelpers(env);

const DESK = { width: 1440, height: 900 };
const PHONE = { width: 390, height: 844 };
/// MG against MG for 8 maneuvers from a seed: over in a second at full speed.
const SHORT = 'p1=mg&p2=mg&seed=3&k=8';
/// A long game, SMCTS-M with a small budget against MG (the chart gets root values):
/// with one worker per search, blue wins at about 63 s.
const LONG = 'p1=smcts-m:iterations=200&p2=mg&seed=21';

/// Opens the page at `hash` in `viewport`, one worker per search (a game that does not
/// depend on the machine's core count).
async function openAt(hash, viewport) {
  const s = await env.open(`#${hash}`, { viewport });
  await s.ready();
  await s.evaluate(() => { window.dogfight.session.searchWorkers = 1; });
  return s;
}

/// What the page shows: the shown time, the aircraft there (dogfight.shown()), the
/// slider's value and range, the status line and whether Play is pressed.
function shown(s) {
  return s.evaluate(() => {
    const sl = document.querySelector('[data-testid="timeline"]');
    const at = window.dogfight.shown();
    return {
      t: at?.t ?? null,
      aircraft: at?.aircraft ?? null,
      value: sl ? Number(sl.value) : null,
      max: sl ? Number(sl.max) : null,
      status: document.querySelector('[data-testid="status"]').textContent,
      playing: document.querySelector('[data-testid="play"]').getAttribute('aria-pressed') === 'true',
    };
  });
}

/// One maneuver in seconds, as the core describes its aircraft (time step x substeps).
function maneuverSeconds(s) {
  return s.evaluate(() => {
    const f = window.dogfight.session.model.description.aircraft;
    const d = (k) => f.find((x) => x.key === k).default;
    return d('dt') * d('substeps');
  });
}

/// Plays the page's game to its end at once (speed 1000 jumps to the flown end).
async function playToEnd(s, timeout = 60_000) {
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.byTestId('play').click();
  await s.waitFor(
    () => {
      const st = document.querySelector('[data-testid="status"]');
      const sess = window.dogfight.session;
      return st.dataset.outcome !== 'ongoing' && sess.shownTime >= sess.flownTime && !sess.isPlaying;
    },
    undefined,
    { timeout, what: 'the game over and shown to its end' },
  );
}

/// Sets the slider as a drag does (its value, then input and change events).
async function drag(s, t) {
  await s.byTestId('timeline').fill(String(t));
}

const moved = (a, b) => a.some((p, k) => Math.hypot(p.x - b[k].x, p.y - b[k].y) > 1e-3);

test('the timeline scrubs a finished game: shown time, status, aircraft and pixels follow; arrows step one maneuver', { timeout: 90_000 }, async () => {
  const s = await env.open(`#${SHORT}`, { viewport: DESK });
  await s.ready();
  const sl = s.byTestId('timeline');
  assert.equal(await sl.evaluate((e) => e.tagName === 'INPUT' && e.type === 'range'), true, 'an <input type="range">');
  assert.ok(await sl.evaluate((e) => e.labels.length > 0 || e.hasAttribute('aria-label')), 'the slider is labelled');
  await playToEnd(s);
  const end = await shown(s);
  assert.ok(end.max > 3, `the slider reaches the end of the game (max ${end.max})`);
  assert.ok(Math.abs(end.value - end.max) < 1e-9, 'at the end the slider is at its end');
  const pixelsEnd = await canvasDigest(s);

  await drag(s, 3);
  const at3 = await shown(s);
  assert.equal(at3.t, 3, 'the shown time is where the slider was dragged');
  assert.match(at3.status, /t = 3\.0 s/, `the status line shows the shown time: ${at3.status}`);
  assert.doesNotMatch(at3.status, /wins at|Draw:/, 'the outcome is not shown before its time');
  assert.ok(moved(at3.aircraft, end.aircraft), 'the aircraft are where they were at 3 s, not at the end');
  await s.page.waitForTimeout(100);
  assert.notEqual(await canvasDigest(s), pixelsEnd, 'the arena is drawn at 3 s');
  await s.screenshot('timeline-desk');

  // Arrow keys step one maneuver, as the core's aircraft define it.
  const m = await maneuverSeconds(s);
  await sl.focus();
  await s.page.keyboard.press('ArrowRight');
  assert.ok(Math.abs((await shown(s)).t - (3 + m)) < 1e-9, `ArrowRight: one maneuver (${m} s) on`);
  await s.page.keyboard.press('ArrowLeft');
  await s.page.keyboard.press('ArrowLeft');
  const back = await shown(s);
  assert.ok(Math.abs(back.t - (3 - m)) < 1e-9, `ArrowLeft twice: two maneuvers back (${back.t})`);
  assert.ok(Math.abs(back.value - back.t) < 1e-9, 'the slider follows the keys');
  await s.page.keyboard.press('End');
  const again = await shown(s);
  assert.ok(Math.abs(again.t - end.t) < 1e-9, 'End: the end of the game again');
  assert.doesNotMatch(again.status, /ongoing/, `at the end the outcome shows again: ${again.status}`);
  s.assertClean();
});

test('scrubbing back while playing pauses; Play goes on from the shown time', { timeout: 90_000 }, async () => {
  const s = await openPage('p1=mg&p2=mg&seed=3');
  await s.evaluate(() => { window.dogfight.session.speed = 4; });
  await s.byTestId('play').click();
  await s.waitFor(() => window.dogfight.session.shownTime > 2.5, undefined, { what: 'shown time past 2.5 s' });
  await drag(s, 1);
  const paused = await shown(s);
  assert.equal(paused.playing, false, 'scrubbing paused the game');
  assert.equal(paused.t, 1);
  await s.page.waitForTimeout(400);
  assert.equal((await shown(s)).t, 1, 'paused: the shown time stays where it was scrubbed to');
  await s.byTestId('play').click();
  await s.waitFor(() => window.dogfight.session.shownTime > 1.2, undefined, { what: 'play moves on' });
  const resumed = await shown(s);
  assert.ok(resumed.t < 2.5, `Play goes on from the shown time, not from the live edge (t = ${resumed.t})`);
  await s.byTestId('play').click();
  s.assertClean();
});

test('the timeline scrubs a study replay', { timeout: 120_000 }, async () => {
  const s = await openPage();
  await runStudy(s, { caseName: 'I', games: 2, seed: 7, timeout: 60_000 });
  const details = s.byTestId('study-games-list');
  if (!(await details.evaluate((d) => d.open))) await details.locator('summary').first().click();
  await s.byTestId('study-replay-0').click();
  await s.waitFor(() => /replay of study game 0/.test(document.querySelector('[data-testid="status"]').textContent), undefined, { what: 'the replay' });
  await s.waitFor(() => window.dogfight.session.shownTime > 0.5, undefined, { what: 'the replay playing' });
  const before = await shown(s);
  const flown = await s.evaluate(() => window.dogfight.session.flownTime);
  assert.ok(Math.abs(before.max - flown) < 1e-9, `the slider spans the replayed game (${before.max} vs ${flown})`);
  const mid = Math.round(flown / 2);
  await drag(s, mid);
  const at = await shown(s);
  assert.equal(at.t, mid);
  assert.equal(at.playing, false, 'scrubbing paused the replay');
  assert.match(at.status, new RegExp(`replay of study game 0 · t = ${mid}\\.0 s`), at.status);
  assert.ok(moved(at.aircraft, before.aircraft), 'the aircraft moved to the scrubbed time');
  s.assertClean();
});

test('the timeline on a phone', { timeout: 60_000 }, async () => {
  const s = await env.open(`#${SHORT}`, { viewport: PHONE });
  await s.ready();
  await playToEnd(s);
  await drag(s, 4);
  await s.byTestId('timeline').scrollIntoViewIfNeeded();
  await s.screenshot('timeline-phone');
  const box = await s.byTestId('timeline').boundingBox();
  assert.ok(box && box.x >= 0 && box.x + box.width <= PHONE.width, 'the slider fits the phone');
  s.assertClean();
});

/// The chart's data attributes and text alternative.
function chart(s) {
  return s.evaluate(() => {
    const c = document.querySelector('[data-testid="eval-chart"]');
    return c && {
      tag: c.tagName,
      role: c.getAttribute('role'),
      label: c.getAttribute('aria-label') ?? '',
      points: Number(c.dataset.points),
      values: Number(c.dataset.values),
      limits: c.dataset.limits,
      box: c.getBoundingClientRect().toJSON(),
      legend: document.querySelector('#eval-legend')?.textContent ?? '',
    };
  });
}

test('the evaluation chart: the win set limits, series that grow while playing, root values, a click seeks', { timeout: 120_000 }, async () => {
  const s = await openAt(LONG, DESK);
  const c0 = await chart(s);
  assert.ok(c0, 'the chart is on the page');
  assert.equal(c0.tag, 'CANVAS');
  assert.equal(c0.role, 'img');
  assert.equal(c0.limits, '3,30,60', 'the limits drawn are the setup\'s win set (m, deg)');
  assert.match(c0.label, /range under 3\.00 m, bearing under 30°, angle-off under 60°/, 'a text alternative');
  assert.match(c0.legend, /bearing ψ/);
  assert.match(c0.legend, /angle-off φ/);
  await s.evaluate(() => { window.dogfight.session.speed = 4; });
  await s.byTestId('play').click();
  await s.waitFor(() => window.dogfight.session.shownTime > 1.5, undefined, { what: 'shown time past 1.5 s' });
  const c1 = await chart(s);
  await s.waitFor((n) => Number(document.querySelector('[data-testid="eval-chart"]').dataset.points) > n + 20, c1.points, { what: 'more points' });
  const c2 = await chart(s);
  assert.ok(c2.points > c1.points && c1.points > c0.points, `the series grow while playing (${c0.points}, ${c1.points}, ${c2.points})`);
  assert.ok(c2.values > 0, 'the search\'s root values are drawn');
  // A click at a quarter of the chart's width seeks (the time axis is the whole width
  // less its margins, so only roughly a quarter of it).
  const axisEndBefore = await s.evaluate(() => window.dogfight.session.flownTime);
  await s.byTestId('eval-chart').click({ position: { x: c2.box.width * 0.3, y: c2.box.height / 2 } });
  const at = await shown(s);
  assert.equal(at.playing, false, 'a click on the chart pauses');
  assert.ok(at.t > 0 && at.t < axisEndBefore + 10, `the click seeks (t = ${at.t})`);
  assert.ok(Math.abs(at.value - at.t) < 1e-9, 'the slider follows');
  s.assertClean();
});

for (const [name, viewport] of [['desk', DESK], ['phone', PHONE]]) {
  test(`the evaluation chart of a finished long game (${name})`, { timeout: 120_000 }, async () => {
    const s = await openAt(LONG, viewport);
    await playToEnd(s, 90_000);
    const c = await chart(s);
    const flown = await s.evaluate(() => window.dogfight.session.flownTime);
    assert.ok(flown > 20, `a long game (${flown} s)`);
    assert.ok(c.points > 20 * 20 && c.values > 20, `the whole game is charted (${c.points} points, ${c.values} values)`);
    assert.ok(c.box.x >= 0 && c.box.x + c.box.width <= viewport.width, 'the chart fits the width');
    await drag(s, Math.round(flown * 0.6));
    await s.byTestId('eval-chart').scrollIntoViewIfNeeded();
    await s.page.waitForTimeout(100);
    await s.screenshot(`eval-chart-${name}`);
    // The chart with its legend alone, at full size.
    await s.page.locator('figure.eval').screenshot({ path: `${ARTIFACTS}/eval-chart-figure-${name}.png` });
    // The trail choice: the last 10 s only draws less of the trails.
    const all = await canvasDigest(s);
    await s.byTestId('trail').selectOption('10');
    await s.page.waitForTimeout(100);
    assert.notEqual(await canvasDigest(s), all, 'the arena is drawn with shorter trails');
    await s.byTestId('arena').scrollIntoViewIfNeeded();
    await s.screenshot(`timeline-trail-${name}`);
    s.assertClean();
  });
}

test('the chart of a won game marks the win set only once it is shown', { timeout: 120_000 }, async () => {
  // MG against MG from seed 10: red wins at about 64 s (MG does not search: the game
  // is the same on every machine).
  const s = await openAt('p1=mg&p2=mg&seed=10', DESK);
  await playToEnd(s, 90_000);
  const end = await chart(s);
  const outcome = await s.evaluate(() => window.dogfight.state());
  assert.equal(outcome.outcome, 'win2', 'red wins');
  assert.match(end.label, /Red had the other in its win set at \d+\.\d\d s/, end.label);
  await s.page.locator('figure.eval').screenshot({ path: `${ARTIFACTS}/eval-chart-win-desk.png` });
  // A new game of the same setup, shown only to 30 s: nothing of the win yet.
  await s.byTestId('reset').click();
  await s.evaluate(() => { window.dogfight.session.speed = 1000; });
  await s.byTestId('play').click();
  await s.waitFor(() => window.dogfight.session.flownTime > 31, undefined, { timeout: 60_000, what: 'flown past 31 s' });
  await drag(s, 30);
  const early = await chart(s);
  assert.doesNotMatch(early.label, /win set at/, `not yet shown: ${early.label}`);
  assert.ok(early.points < end.points, 'fewer points drawn');
  s.assertClean();
});
