/// Helpers shared by the e2e tests of the playground page (www/index.html): opening
/// it, reading its status, running studies from its study panel and checking them
/// against the native CLI.

import assert from 'node:assert/strict';

import { nativeStudy, digest } from './harness.mjs';

/// The helpers bound to an environment of `useBrowser()`: `openPage(hash, { poolOptions })`
/// opens the page with `hash` (without '#') and waits for dogfight.ready; `poolOptions`
/// go to the page's worker pool (see harness.mjs, `open`).
export function pageHelpers(env) {
  return {
    async openPage(hash = '', { poolOptions } = {}) {
      const s = await env.open(hash ? `#${hash}` : '', { poolOptions });
      await s.ready();
      return s;
    },
  };
}

/// The status element's data-maneuvers as a number.
export async function maneuvers(s) {
  return Number(await s.byTestId('status').getAttribute('data-maneuvers'));
}

/// Waits until data-maneuvers is at least `n`.
export function waitManeuvers(s, n, timeout = 20_000) {
  return s.waitFor(
    (n) => Number(document.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= n,
    n,
    { timeout, what: `data-maneuvers >= ${n}` },
  );
}

/// A digest of the arena canvas's pixels.
export async function canvasDigest(s) {
  return digest(await s.evaluate(() => document.querySelector('[data-testid="arena"]').toDataURL('image/png')));
}

/// dogfight.state() / setup() from the page.
export const state = (s) => s.evaluate(() => window.dogfight.state());
export const setup = (s) => s.evaluate(() => window.dogfight.setup());

/// Sets a number input the way a person does (fill fires input; blur fires change).
export async function setNumber(s, id, value) {
  const input = s.byTestId(id);
  await input.fill(String(value));
  await input.dispatchEvent('change');
}

/// Runs a study from the study panel and waits for its result; returns the result's
/// data-* counts, the wall time from the click and dogfight.lastStudy().
export async function runStudy(s, { caseName, games, seed, timeout }) {
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption(caseName);
  await setNumber(s, 'study-games', games);
  await setNumber(s, 'study-seed', seed);
  const t0 = Date.now();
  await s.byTestId('study-run').click();
  await s.waitFor(
    (games) => {
      const r = document.querySelector('[data-testid="study-result"]');
      return r && !r.hidden && r.getAttribute('data-games') === String(games) && r.checkVisibility();
    },
    games,
    { timeout, what: `study-result visible with data-games=${games}`, polling: 50 },
  );
  const seconds = (Date.now() - t0) / 1000;
  return { seconds, ...(await resultCounts(s)) };
}

/// The counts of the study-result element.
export async function resultCounts(s) {
  return s.evaluate(() => {
    const r = document.querySelector('[data-testid="study-result"]');
    const n = (k) => Number(r.getAttribute(`data-${k}`));
    return { games: n('games'), wins1: n('wins1'), wins2: n('wins2'), draws: n('draws') };
  });
}

/// Asserts the page's counts equal the native CLI's for the same case, games and seed.
export async function assertMatchesNative(counts, { caseName, games, seed }) {
  const native = await nativeStudy({ caseName, games, seed });
  assert.deepEqual(
    counts,
    { games: native.games, wins1: native.wins1, wins2: native.wins2, draws: native.draws },
    `case ${caseName}, ${games} games, seed ${seed}: page vs native CLI`,
  );
}

/// Asserts that dogfight.lastStudy() holds exactly games 0..n-1 and the same counts.
export async function assertLastStudy(s, counts) {
  const last = await s.evaluate(() => {
    const l = window.dogfight.lastStudy();
    return l && { summary: l.summary, indices: l.results.map((r) => r.index) };
  });
  assert.ok(last, 'dogfight.lastStudy() is null after a study');
  const { games, wins1, wins2, draws } = last.summary;
  assert.deepEqual({ games, wins1, wins2, draws }, counts, 'lastStudy().summary vs study-result');
  assert.deepEqual(
    [...last.indices].sort((a, b) => a - b),
    Array.from({ length: counts.games }, (_, i) => i),
    'every game index once',
  );
}

/// Opens the playground's panel `name` (setup, insight, step, study or play) so that
/// its controls can be clicked: the panels share one tabbed box beside the arena, and a
/// hidden tab's controls cannot be. A no-op where the panel has no tab.
export async function showPanel(s, name) {
  await s.evaluate((name) => {
    const tab = document.querySelector(`[data-panel-tab="${name}"]`);
    if (tab instanceof HTMLElement && tab.getAttribute('aria-selected') !== 'true') tab.click();
  }, name);
}

/// Runs "Cases I-IV" from the study panel, `games` games a case from `seed`, and waits
/// until the four cases' rows are in and the run is over.
export async function runFourCases(s, { games, seed, timeout = 200_000 }) {
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('all');
  await setNumber(s, 'study-games', games);
  await setNumber(s, 'study-seed', seed);
  await s.byTestId('study-run').click();
  await s.waitFor(
    () => document.querySelectorAll('[data-testid="study-cases"] tbody tr[data-case]').length === 4 && window.dogfight.session.study.running === null,
    undefined,
    { timeout, what: 'four case rows' },
  );
}
