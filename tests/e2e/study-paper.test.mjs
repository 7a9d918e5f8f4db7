/// End-to-end tests of the study panel's paper comparison and its long studies: under
/// each case the paper's finding, the measured shares, a verdict and its reason linked
/// to a heading of docs/results.md (four cases, then one); on a phone the four cases
/// are cards, no wider than the panel, with touch-sized buttons; a study of slow
/// searches says its estimate and waits for a yes, and its progress moves from the
/// first maneuver. Screenshots: study-paper-desk/phone, study-long-confirm.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, REPO } from './harness.mjs';
import { pageHelpers, setNumber, showPanel, runFourCases } from './page.mjs';

const env = useBrowser();
const { openPage } = pageHelpers(env);

const DESK = { width: 1440, height: 900 };
const PHONE = { width: 390, height: 844 };

/// GitHub's anchor of a Markdown heading: lower case, spaces to hyphens, other
/// punctuation dropped.
const anchorOf = (heading) => heading.trim().toLowerCase().replace(/[^\p{L}\p{N} _-]/gu, '').replace(/ /g, '-');

/// Asserts that `href` (a link into the repository on GitHub) names a file of this
/// repository and a heading of it.
function assertLinkTarget(href, docsBase) {
  assert.ok(href.startsWith(docsBase), `${href} is under ${docsBase}`);
  const [file, anchor] = href.slice(docsBase.length).split('#');
  assert.ok(anchor, `${href} has an anchor`);
  const text = readFileSync(path.join(REPO, decodeURIComponent(file)), 'utf8');
  const anchors = text.split('\n').filter((l) => /^#{1,6} /.test(l)).map((l) => anchorOf(l.replace(/^#+ /, '')));
  assert.ok(anchors.includes(anchor), `${file} has no heading #${anchor} (it has ${anchors.join(', ')})`);
}

/// What the page shows under each case: verdict, reason, finding, link.
const verdicts = (s, names) => s.evaluate((names) => names.map((n) => {
  const v = document.querySelector(`[data-testid="study-verdict-${n}"]`);
  const a = document.querySelector(`[data-testid="study-verdict-link-${n}"]`);
  return v && {
    verdict: v.dataset.verdict,
    word: v.querySelector('.verdict-word')?.textContent ?? '',
    text: v.textContent,
    reason: document.querySelector(`[data-testid="study-verdict-reason-${n}"]`)?.textContent ?? '',
    href: a?.href ?? null,
    visible: v.checkVisibility(),
  };
}), names);

test('four cases, then one: each case\'s finding, measured shares, verdict and reason, linked to docs/results.md', { timeout: 240_000 }, async () => {
  const s = await openPage();
  await s.page.setViewportSize(DESK);
  await runFourCases(s, { games: 4, seed: 5 });
  const { names, docsBase, wanted } = await s.evaluate(() => {
    const d = window.dogfight.session.wasm.describe();
    const cases = window.dogfight.session.study.cases;
    return { names: d.cases.map((c) => c.name), docsBase: d.docsBase, wanted: cases.map((c) => c.paper) };
  });
  const shown = await verdicts(s, names);
  for (const [k, n] of names.entries()) {
    const v = shown[k];
    const w = wanted[k];
    assert.ok(v, `Case ${n} has a verdict under it`);
    assert.ok(v.visible, `Case ${n}'s verdict is visible`);
    assert.equal(v.verdict, w.verdict, `Case ${n}: the core's verdict`);
    assert.equal(v.word, w.verdict === 'agrees' ? 'Agrees with the paper' : 'Differs from the paper');
    assert.equal(v.reason.trim().startsWith(w.reason), true, `Case ${n}: the core's reason (${v.reason})`);
    for (const part of [w.finding, w.claim, w.measured]) assert.ok(v.text.includes(part), `Case ${n} shows "${part}"`);
    assert.match(v.text, /\d+\.\d% \(\d+\.\d–\d+\.\d%\)/, `Case ${n} shows a share with its interval`);
    assert.equal(v.href, new URL(w.doc, docsBase).href, `Case ${n}'s link`);
    assertLinkTarget(v.href, docsBase);
  }
  // Cases II and IV are set against this run's Case I.
  for (const k of [1, 3]) assert.match(wanted[k].measured, /Case I: blue/, `Case ${names[k]} names Case I's shares`);
  // Each verdict sits right under its case's row.
  const order = await s.evaluate(() => [...document.querySelectorAll('[data-testid="study-cases"] tbody tr')]
    .map((tr) => tr.dataset.case ?? tr.querySelector('[data-verdict]')?.dataset.testid.replace('study-verdict-', 'v')));
  assert.deepEqual(order, names.flatMap((n) => [n, `v${n}`]), 'row, verdict, row, verdict...');
  await s.byTestId('study-result').scrollIntoViewIfNeeded();
  await s.screenshot('study-paper-desk');

  // One case alone: its verdict under its summary, set against the Case I just run.
  await s.byTestId('study-case').selectOption('III');
  await s.byTestId('study-run').click();
  await s.waitFor(() => window.dogfight.session.study.running === null && window.dogfight.session.study.lastStudy?.config.case === 'III', undefined, { timeout: 60_000, what: 'the Case III study' });
  const [alone] = await verdicts(s, ['III']);
  const paper = await s.evaluate(() => window.dogfight.session.study.lastStudy.paper);
  assert.ok(alone?.visible, 'a single study shows its verdict');
  assert.ok(alone.text.includes(paper.finding) && alone.text.includes(paper.measured), alone.text);
  assert.ok(await s.byTestId('study-paper').isVisible());
  assertLinkTarget(alone.href, docsBase);
  s.assertClean();
});

test('on a phone the four cases are cards: nothing wider than the panel, every button a touch target', { timeout: 240_000 }, async () => {
  const s = await openPage();
  await s.page.setViewportSize(PHONE);
  await runFourCases(s, { games: 2, seed: 5 });
  await s.byTestId('study-result-title').evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await s.screenshot('study-paper-phone');
  const fit = await s.evaluate(() => {
    const panel = document.querySelector('.study-panel');
    const box = panel.getBoundingClientRect();
    const wide = [];
    for (const el of panel.querySelectorAll('*')) {
      const r = el.getBoundingClientRect();
      // What is hidden, or visually hidden (a 1 px clipped box for screen readers), is no width.
      if (!el.checkVisibility() || (r.width <= 1 && r.height <= 1)) continue;
      const name = `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : ''}`;
      if (r.right > box.right + 0.5 || r.left < box.left - 0.5) wide.push(`${name} (${Math.round(r.left)}-${Math.round(r.right)})`);
      if (el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).overflowX !== 'visible') wide.push(`${name} scrolls (${el.scrollWidth} in ${el.clientWidth})`);
    }
    const small = [...panel.querySelectorAll('button')].filter((b) => b.checkVisibility()).map((b) => ({ id: b.id || b.textContent, r: b.getBoundingClientRect() }))
      .filter(({ r }) => r.width < 44 - 0.5 || r.height < 44 - 0.5).map(({ id, r }) => `${id} ${Math.round(r.width)}x${Math.round(r.height)}`);
    const cards = [...document.querySelectorAll('[data-testid="study-cases"] tr[data-case]')].map((tr) => getComputedStyle(tr).display);
    return { scroll: panel.scrollWidth, client: panel.clientWidth, box: [box.left, box.right], wide, small, cards };
  });
  assert.ok(fit.scroll <= fit.client, `the panel scrolls sideways: ${fit.scroll} in ${fit.client}`);
  assert.deepEqual(fit.wide, [], `wider than the panel (${fit.box}): ${fit.wide.join(', ')}`);
  assert.deepEqual(fit.cards, ['block', 'block', 'block', 'block'], 'each case a card');
  assert.deepEqual(fit.small, [], 'buttons under 44 x 44 px');
  await s.byTestId('study-cases').evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await s.screenshot('study-paper-phone-cards');
  // The games list opened: its replay buttons are touch targets too.
  await s.byTestId('study-games-list').locator('summary').click();
  const replay = await s.byTestId('study-replay-0').boundingBox();
  assert.ok(replay.width >= 44 && replay.height >= 44, `a replay button is ${replay.width} x ${replay.height}`);
  s.assertClean();
});

test('a study of 1 s per move says its estimate and asks first; after a yes its progress moves before the first game ends', { timeout: 120_000 }, async () => {
  const s = await openPage('p1=smcts-m%3Atime-ms%3D1000&p2=mg');
  await s.page.setViewportSize(DESK);
  await showPanel(s, 'study');
  await s.byTestId('study-case').selectOption('current');
  await setNumber(s, 'study-games', 100);
  const busy = () => s.evaluate(() => {
    const g = window.dogfight.session.groups.study;
    return window.dogfight.pool.slots.filter((sl) => sl.task && !sl.task.cancelled && sl.task.group === g).length;
  });
  await s.byTestId('study-run').click();
  const confirm = s.byTestId('study-confirm');
  await confirm.waitFor({ state: 'visible', timeout: 30_000 });
  const asked = await s.evaluate(() => ({
    text: document.querySelector('[data-testid="study-confirm-text"]').textContent,
    estimateMs: Number(document.querySelector('[data-testid="study-confirm"]').dataset.estimateMs),
    workers: window.dogfight.pool.size,
    focus: document.activeElement?.dataset.testid,
    results: document.querySelector('[data-testid="study-result"]').hidden,
  }));
  assert.match(asked.text, new RegExp(`^This study will take about \\d+(\\.\\d)? (min|h) on this machine's ${asked.workers} workers\\.$`), asked.text);
  // 100 games of up to 70 maneuvers of at least 1 s each, shared by the workers.
  const least = (100 * 70 * 1000) / asked.workers;
  assert.ok(asked.estimateMs >= 0.8 * least && asked.estimateMs <= 3 * least, `estimate ${asked.estimateMs} ms, at least about ${least}`);
  assert.equal(asked.focus, 'study-confirm-run', 'the focus is on the question');
  assert.equal(await busy(), 0, 'nothing runs while the page asks');
  await s.screenshot('study-long-confirm');

  // Cancel: nothing runs, the panel is idle again.
  await s.byTestId('study-confirm-cancel').click();
  assert.ok(!(await confirm.isVisible()), 'the question goes');
  assert.equal(await s.evaluate(() => document.querySelector('[data-testid="study-run"]').disabled), false, 'Run is back');

  // Asked again, and a yes: the progress moves from the first maneuvers on.
  await s.byTestId('study-run').click();
  await confirm.waitFor({ state: 'visible', timeout: 30_000 });
  const t0 = Date.now();
  await s.byTestId('study-confirm-run').click();
  await s.waitFor(
    () => {
      const p = document.querySelector('[data-testid="study-progress"]');
      return p.value > 0 && p.dataset.done === '0' && /about .* left/.test(document.getElementById('study-eta').textContent);
    },
    undefined,
    { timeout: 30_000, what: 'progress and a time left before the first game ends' },
  );
  const moved = await s.evaluate(() => ({
    value: document.querySelector('[data-testid="study-progress"]').value,
    eta: document.getElementById('study-eta').textContent,
    confirm: document.querySelector('[data-testid="study-confirm"]').hidden,
  }));
  assert.ok(Date.now() - t0 < 60_000, 'well before a 70-maneuver game of 1 s decisions could end');
  assert.match(moved.eta, /^0 \/ 100 games · .* · about \d+(\.\d)? (min|h) left$/, moved.eta);
  assert.equal(moved.confirm, true, 'the question is gone while it runs');
  assert.ok(await busy() > 0, 'the study runs after the yes');
  await s.byTestId('study-cancel').click();
  await s.waitFor(() => document.getElementById('study-eta').textContent === 'cancelled', undefined, { timeout: 10_000, what: 'the cancel' });
  s.assertClean();
});
