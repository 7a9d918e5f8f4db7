/// End-to-end tests of how the playground explains itself and fits every screen and
/// every person: the arena's legend, visible help texts
/// (compared with the wasm's own description, not with copies), the Advanced toggle,
/// the first-visit hint, no sideways overflow on phones, the one-column order, touch,
/// typed starts, reduced motion, axe-core and keyboard-only use. Screenshots go to
/// tests/artifacts/look-*.png (desk, phone, phone-full, tablet, focus-desk),
/// advanced-open-desk.png and course-phone.png.
///
/// The page under test is `$E2E_WWW` when set (an old copy, to see these tests fail).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';

import { useBrowser, figure, REPO, TIMEOUTS, chromiumOnly } from './harness.mjs';
import { pageHelpers, waitManeuvers } from './page.mjs';

const env = useBrowser({ viewport: { width: 1440, height: 900 } });
const { openPage } = pageHelpers(env);

const DESK = { width: 1440, height: 900 };
const PHONE = { width: 390, height: 844 };
const SMALL_PHONE = { width: 360, height: 740 };
const TABLET = { width: 820, height: 1180 };

/// axe-core as installed by scripts/e2e.sh next to playwright-core.
const AXE = path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'axe-core', 'axe.min.js');

/// A fresh context with its own options (touch, reduced motion), at `target`.
async function openWith(target, options) {
  const context = await env.browser.newContext({ serviceWorkers: 'block', ...options });
  context.setDefaultTimeout(TIMEOUTS.action);
  await context.route((u) => !env.isOurs(u.href) && !u.protocol.startsWith('data') && !u.protocol.startsWith('blob'), (r) => r.abort('blockedbyclient'));
  const page = await context.newPage();
  await page.goto(new URL(target, env.url).href, { waitUntil: 'load', timeout: TIMEOUTS.navigation });
  return { context, page };
}

/// Waits for the playground page's dogfight.ready.
const pageReady = (page) => page.waitForFunction(() => window.dogfight && window.dogfight.ready.then(() => true), undefined, { timeout: TIMEOUTS.ready });

/// Waits until every dogfight widget of the course page is up.
const widgetsReady = (page) => page.waitForFunction(
  () => Promise.all([...document.querySelectorAll('smcts-dogfight')].map((w) => w.ready)).then(() => true),
  undefined,
  { timeout: TIMEOUTS.ready },
);

/// Whether an element is shown: rendered, not clipped to a pixel, not hidden.
function shown(el) {
  if (!el || !el.checkVisibility({ visibilityProperty: true })) return false;
  const r = el.getBoundingClientRect();
  return r.width > 2 && r.height > 2;
}

async function overflow(page) {
  return page.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, innerWidth }));
}

test('the legend explains the arena glyphs, and Play is the primary button', async () => {
  const s = await openPage('');
  // Folded under the chart until opened: the board keeps its room for the arena.
  await s.page.locator('.legends summary').click();
  const items = await s.evaluate(() => [...document.querySelectorAll('[data-testid="arena-legend"] li')].map((li) => ({
    key: li.dataset.legend,
    text: li.textContent.trim(),
    svg: Boolean(li.querySelector('svg')),
    visible: li.checkVisibility() && li.getBoundingClientRect().width > 20,
  })));
  const keys = items.map((i) => i.key);
  for (const k of ['start', 'drag', 'nose', 'cone', 'ghost', 'stamp']) assert.ok(keys.includes(k), `legend item ${k} in ${JSON.stringify(keys)}`);
  for (const i of items) {
    assert.ok(i.visible && i.svg && i.text.length > 8, `legend item ${i.key} is drawn and worded: ${JSON.stringify(i)}`);
  }
  // Play stands out: filled with the accent colour, unlike Step and Reset.
  const look = await s.evaluate(() => {
    const bg = (id) => getComputedStyle(document.querySelector(`[data-testid="${id}"]`)).backgroundColor;
    return { play: bg('play'), step: bg('step'), reset: bg('reset') };
  });
  assert.notEqual(look.play, look.step, `Play looks like Step: ${JSON.stringify(look)}`);
  await s.byTestId('first-hint-dismiss').click().catch(() => {});
  await s.screenshot('look-desk');
  s.assertClean();
});

test('every setup field shows its help text from the description, and Advanced is collapsed until opened', async () => {
  const s = await openPage('');
  // Collapsed: the beginner's controls show, the search options and the rules do not.
  const before = await s.evaluate((shownSrc) => {
    const isShown = new Function(`return (${shownSrc})`)();
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    return {
      toggle: q('advanced-toggle')?.getAttribute('aria-expanded') ?? null,
      dmax: isShown(q('field-dmax')),
      k: isShown(q('field-k')),
      searchOptions: isShown(q('p1-opt-policy')?.closest('details')?.querySelector('summary')),
      basics: ['case-I', 'case-II', 'p1-tactic', 'p2-tactic', 'field-seed', 'new-seed'].map((id) => [id, isShown(q(id))]),
    };
  }, shown.toString());
  assert.equal(before.toggle, 'false', 'an Advanced toggle, collapsed');
  assert.deepEqual([before.dmax, before.k, before.searchOptions], [false, false, false], `rules and search options hidden: ${JSON.stringify(before)}`);
  for (const [id, v] of before.basics) assert.ok(v, `${id} stays visible`);

  await s.byTestId('advanced-toggle').click();
  // Open every search options box too, so that every field is on screen.
  await s.evaluate(() => { for (const d of document.querySelectorAll('#controls details')) d.open = true; });
  const seen = await s.evaluate((shownSrc) => {
    const isShown = new Function(`return (${shownSrc})`)();
    const model = window.dogfight.session.model;
    const d = model.description;
    /** The texts shown inside the row of a control. */
    const helpOf = (el) => {
      const row = el?.closest('.sc-field');
      return row ? [...row.querySelectorAll('*')].filter((x) => x.children.length === 0 && isShown(x)).map((x) => x.textContent.trim()) : [];
    };
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    const want = [];
    for (const f of model.form.fields) {
      if (!f.help || ['tactic', 'case', 'start'].includes(f.type)) continue;
      want.push({ id: `field-${f.key}`, help: f.help });
    }
    for (const o of model.form.options) {
      if (!o.help) continue;
      want.push({ id: `p1-opt-${o.key}`, help: o.help, optional: true });
    }
    for (const part of d.start) {
      if (part.key === 'bank') continue;
      for (const p of [1, 2]) want.push({ id: `start${p}-${part.key}`, help: part.help });
    }
    return {
      toggle: q('advanced-toggle').getAttribute('aria-expanded'),
      dmax: isShown(q('field-dmax')),
      rows: want.map((w) => {
        const el = q(w.id);
        return { ...w, exists: Boolean(el), rowShown: isShown(el?.closest('.sc-field')), texts: helpOf(el) };
      }),
    };
  }, shown.toString());
  assert.equal(seen.toggle, 'true');
  assert.ok(seen.dmax, 'the rules show once Advanced is open');
  let checked = 0;
  for (const r of seen.rows) {
    // Search options that do not apply to the chosen tactic are hidden on purpose.
    if (r.optional && !r.rowShown) continue;
    assert.ok(r.exists, `${r.id} exists`);
    assert.ok(r.texts.includes(r.help), `${r.id} shows its help "${r.help}"; shown: ${JSON.stringify(r.texts)}`);
    checked += 1;
  }
  assert.ok(checked >= 20, `help checked on ${checked} fields`);
  figure('look: fields with visible help', checked);
  await s.byTestId('first-hint-dismiss').click().catch(() => {});
  await s.screenshot('advanced-open-desk', { fullPage: true });
  s.assertClean();
});

test('the first-visit hint shows once and is remembered when dismissed', async () => {
  const s = await openPage('');
  const hint = s.byTestId('first-hint');
  await hint.waitFor({ state: 'visible' });
  assert.match(await hint.textContent(), /press play/i);
  assert.match(await hint.textContent(), /behind/i);
  await s.byTestId('first-hint-dismiss').click();
  assert.equal(await hint.count(), 0, 'gone once dismissed');
  await s.page.reload({ waitUntil: 'load' });
  await s.ready();
  assert.equal(await s.byTestId('first-hint').count(), 0, 'not shown again after a reload');
  s.assertClean();
});

test('phones and tablets: no sideways overflow, one column: the arena on top, the tabs under it', async () => {
  const figures = [];
  for (const [name, vp] of [['phone', PHONE], ['small-phone', SMALL_PHONE], ['tablet', TABLET]]) {
    const { context, page } = await openWith('', { viewport: vp });
    try {
      await pageReady(page);
      const o = await overflow(page);
      figures.push(`${name} ${o.scrollWidth}/${o.innerWidth}`);
      assert.ok(o.scrollWidth <= o.innerWidth, `playground at ${vp.width}x${vp.height}: scrollWidth ${o.scrollWidth} > ${o.innerWidth}`);
      // The study's setup select and tables stay inside their panel.
      const inside = await page.evaluate(() => {
        const panel = document.querySelector('[data-part="study"]').getBoundingClientRect();
        return ['#study-case', '#study-summary', '#study-games-table'].map((sel) => {
          const r = document.querySelector(sel).getBoundingClientRect();
          return [sel, r.width === 0 || r.right <= panel.right + 0.5];
        });
      });
      for (const [sel, ok] of inside) assert.ok(ok, `${sel} fits the study panel at ${vp.width}`);
      if (name === 'small-phone') {
        // With a study's result and its games list open, the page still does not scroll
        // sideways: the tables fit, or scroll inside their own boxes.
        await page.locator('[data-panel-tab="study"]').click();
        await page.locator('[data-testid="study-case"]').selectOption('I');
        await page.locator('[data-testid="study-games"]').fill('2');
        await page.locator('[data-testid="study-games"]').dispatchEvent('change');
        await page.locator('[data-testid="study-run"]').click();
        await page.waitForFunction(() => document.querySelector('[data-testid="study-result"]')?.getAttribute('data-games') === '2', undefined, { timeout: 30_000 });
        await page.evaluate(() => { document.querySelector('[data-testid="study-games-list"]').open = true; });
        const o2 = await overflow(page);
        figures.push(`${name} with a study ${o2.scrollWidth}/${o2.innerWidth}`);
        assert.ok(o2.scrollWidth <= o2.innerWidth, `with a study result at ${vp.width}: scrollWidth ${o2.scrollWidth} > ${o2.innerWidth}`);
        const boxes = await page.evaluate(() => ['#study-summary', '#study-games-table'].map((sel) => {
          const t = document.querySelector(sel);
          const box = t.parentElement.closest('#study-result, .games-list');
          return [sel, t.getBoundingClientRect().width > 0, box.getBoundingClientRect().right <= innerWidth + 0.5];
        }));
        for (const [sel, visible, ok] of boxes) assert.ok(visible && ok, `${sel} sits in a box inside the screen`);
      }
      if (vp.width < 1024) {
        // One column: the arena first, then the tabs of the panels, the shown panel under them.
        const tops = await page.evaluate(() => {
          // Measured from the top of the page: the arena sticks there once it scrolls.
          scrollTo(0, 0);
          const top = (sel) => document.querySelector(sel).getBoundingClientRect();
          const shown = document.querySelector('[data-tab-panel]:not([hidden])');
          return { arena: top('[data-testid="arena"]').top, tabs: top('#panel-tabs').top, panel: shown.getBoundingClientRect().top, arenaRight: top('[data-testid="arena"]').right, tabsLeft: top('#panel-tabs').left };
        });
        assert.ok(tops.arena < tops.tabs && tops.tabs < tops.panel, `one-column order at ${vp.width}: ${JSON.stringify(tops)}`);
      }
      const shot = (file, o = {}) => page.screenshot({ path: path.join(REPO, 'tests', 'artifacts', `${file}.png`), ...o });
      // The phone as a first visit shows it (hint, arena, legend), then the whole page.
      if (name === 'phone') await shot('look-phone');
      await page.locator('[data-testid="first-hint-dismiss"]').click().catch(() => {});
      if (name === 'phone') await shot('look-phone-full', { fullPage: true });
      if (name === 'tablet') await shot('look-tablet');
    } finally {
      await context.close();
    }
  }
  for (const vp of [PHONE, SMALL_PHONE]) {
    const { context, page } = await openWith('course-example.html', { viewport: vp });
    try {
      await widgetsReady(page);
      const o = await overflow(page);
      figures.push(`course ${vp.width}: ${o.scrollWidth}/${o.innerWidth}`);
      assert.ok(o.scrollWidth <= o.innerWidth, `course page at ${vp.width}x${vp.height}: scrollWidth ${o.scrollWidth} > ${o.innerWidth}`);
      if (vp === PHONE) await page.screenshot({ path: path.join(REPO, 'tests', 'artifacts', 'course-phone.png'), fullPage: true });
    } finally {
      await context.close();
    }
  }
  figure('look: scrollWidth/innerWidth', figures.join('; '));
});

test('touch: a start drags with a finger, and the human-play buttons take taps', chromiumOnly('touch input through CDP'), async () => {
  const { context, page } = await openWith('#case=I&seed=5', { viewport: PHONE, hasTouch: true, isMobile: true });
  try {
    await pageReady(page);
    const canvas = page.locator('[data-testid="arena"]');
    await canvas.scrollIntoViewIfNeeded();
    // Where a press would grab an aircraft: the arena's own hover feedback (cursor
    // "move" over a body), probed with synthetic mouse moves inside the page.
    const grab = await page.evaluate(() => {
      const c = document.querySelector('[data-testid="arena"]');
      const r = c.getBoundingClientRect();
      const hits = [];
      for (let y = 2; y < r.height; y += 3) {
        for (let x = 2; x < r.width; x += 3) {
          c.dispatchEvent(new PointerEvent('pointermove', { clientX: r.left + x, clientY: r.top + y, pointerType: 'mouse', bubbles: true }));
          if (c.style.cursor === 'move') hits.push([r.left + x, r.top + y]);
        }
      }
      if (!hits.length) return null;
      const [x0, y0] = hits[0];
      const near = hits.filter(([x, y]) => Math.hypot(x - x0, y - y0) < 32);
      return [near.reduce((a, p) => a + p[0], 0) / near.length, near.reduce((a, p) => a + p[1], 0) / near.length];
    });
    assert.ok(grab, 'an aircraft body to grab in the arena');
    const before = await page.evaluate(() => window.dogfight.state().aircraft.map((a) => [a.x, a.y]));
    const cdp = await context.newCDPSession(page);
    const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
    await touch('touchStart', grab[0], grab[1]);
    for (let i = 1; i <= 8; i++) await touch('touchMove', grab[0] + 6 * i, grab[1] + 4 * i);
    await touch('touchEnd');
    await page.waitForFunction(() => /(^|&)s1=/.test(location.hash.slice(1)), undefined, { timeout: 5000 });
    const after = await page.evaluate(() => window.dogfight.state().aircraft.map((a) => [a.x, a.y]));
    const moved = after.map((p, k) => Math.hypot(p[0] - before[k][0], p[1] - before[k][1]));
    assert.ok(Math.max(...moved) > 0.2, `a start moved by the finger: ${JSON.stringify({ before, after })}`);
    assert.ok(Math.min(...moved) < 1e-9, 'the other start stayed where it was');
    figure('look: touch drag moved a start by', Math.max(...moved), 'm');

    // Human play by taps: fly blue, turn by turn, from the drawn start again (the
    // dragged one may already be a win).
    await page.evaluate(() => { location.hash = '#case=I&seed=5'; });
    await page.waitForFunction(() => !/(^|&)s1=/.test(location.hash.slice(1)) && window.dogfight.session.engagement.outcome() === 'ongoing', undefined, { timeout: 5000 });
    await page.locator('[data-panel-tab="play"]').tap();
    await page.locator('[data-testid="human-side"]').selectOption('1');
    const left = page.locator('[data-testid="human-left"]');
    await left.scrollIntoViewIfNeeded();
    await page.waitForFunction(() => !document.querySelector('[data-testid="human-left"]').disabled, undefined, { timeout: 10_000 }).catch(async (e) => {
      throw new Error(`${e.message}: ${JSON.stringify(await page.evaluate(() => ({ side: window.dogfight.session.human.side, can: window.dogfight.session.canFly, out: window.dogfight.session.engagement.outcome(), sel: document.querySelector('[data-testid="human-side"]').value, replayed: Boolean(window.dogfight.session.replayed) })))}`);
    });
    await left.tap();
    await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.maneuvers) >= 1, undefined, { timeout: 15_000 });
  } finally {
    await context.close();
  }
});

test('typed starts change the setup and the link; a refused one is shown next to its field', async () => {
  const s = await openPage('case=I&seed=5');
  await s.byTestId('first-hint-dismiss').click().catch(() => {});
  // The drawn starts are shown, rounded to 1 mm and 0.01 deg.
  const shownStart = await s.evaluate(() => ['x', 'y', 'heading'].map((k) => document.querySelector(`[data-testid="start1-${k}"]`)?.value ?? null));
  assert.ok(shownStart.every((v) => v !== null && v !== ''), `typed start fields show the drawn start: ${shownStart}`);
  assert.ok(shownStart[0].replace(/^-?\d*\.?/, '').length <= 3 && shownStart[2].replace(/^-?\d*\.?/, '').length <= 2, `rounded: ${shownStart}`);
  const red = await s.evaluate(() => window.dogfight.state().aircraft[1]);

  await s.byTestId('start1-x').fill('1.25');
  await s.byTestId('start1-x').dispatchEvent('change');
  await s.byTestId('start1-heading').fill('90');
  await s.byTestId('start1-heading').dispatchEvent('change');
  const got = await s.evaluate(() => ({ setup: window.dogfight.setup(), hash: location.hash, state: window.dogfight.state().aircraft }));
  assert.equal(got.setup.start1.x, 1.25);
  assert.ok(Math.abs(got.setup.start1.heading - Math.PI / 2) < 1e-12, `heading 90 deg: ${got.setup.start1.heading}`);
  assert.match(got.hash, /s1=1\.25(%2C|,)/, `the link carries the typed start: ${got.hash}`);
  assert.equal(got.state[0].x, 1.25, 'the engagement starts there');
  assert.ok(Math.abs(got.state[1].x - red.x) < 1e-6 && Math.abs(got.state[1].y - red.y) < 1e-6, 'red keeps its drawn start');

  // The core refuses a start outside its range: the message sits by the field, the setup stays.
  await s.byTestId('start2-y').fill('1e9');
  await s.byTestId('start2-y').dispatchEvent('change');
  const refused = await s.evaluate(() => {
    const el = document.querySelector('[data-testid="start2-y"]');
    return { invalid: el.getAttribute('aria-invalid'), message: document.getElementById(`${el.id}-err`)?.textContent ?? '', y: window.dogfight.setup().start2.y };
  });
  assert.equal(refused.invalid, 'true', `refused: ${JSON.stringify(refused)}`);
  assert.ok(refused.message.length > 5, 'with a message');
  assert.notEqual(refused.y, 1e9);
  s.assertClean();
});

test('reduced motion: Play shows whole maneuvers only (no animation), on the page and in the widgets', async () => {
  const { context, page } = await openWith('#case=I&seed=7', { viewport: DESK, reducedMotion: 'reduce' });
  try {
    await pageReady(page);
    const got = await page.evaluate(() => new Promise((resolve) => {
      const session = window.dogfight.session;
      const times = [];
      session.on('time', ({ t }) => times.push(t));
      const t0 = performance.now();
      const off = session.on('playing', ({ playing }) => {
        if (!playing) { off(); resolve({ times, speed: session.speed, wall: performance.now() - t0, end: times[times.length - 1] }); }
      });
      document.querySelector('[data-testid="play"]').click();
      setTimeout(() => resolve({ times, speed: session.speed, wall: performance.now() - t0, timedOut: true }), 30_000);
    }));
    assert.ok(!got.timedOut, `the game ended: ${JSON.stringify({ ...got, times: got.times.length })}`);
    const between = got.times.filter((t) => t > 0 && Math.abs(t - Math.round(t)) > 1e-9);
    assert.deepEqual(between, [], `only whole maneuvers shown (no interpolation); speed ${got.speed}`);
    assert.ok(got.wall / 1000 < got.end / 2, `jumped: ${got.wall.toFixed(0)} ms wall for ${got.end} s of game`);
    figure('look: reduced motion, wall time for the game', got.wall, `ms (${got.end} s of game)`);
  } finally {
    await context.close();
  }
  const course = await openWith('course-example.html', { viewport: DESK, reducedMotion: 'reduce' });
  try {
    await widgetsReady(course.page);
    const speeds = await course.page.evaluate(() => [...document.querySelectorAll('smcts-dogfight:not([mode])')].map((w) => w.session.speed));
    assert.ok(speeds.length >= 2 && speeds.every((v) => v >= 1000), `autoplay widgets do not animate: speeds ${speeds}`);
  } finally {
    await course.context.close();
  }
});

test('axe-core finds no violations on the playground and the course page, desktop and phone', async () => {
  assert.ok(existsSync(AXE), `${AXE} is missing: scripts/e2e.sh installs axe-core`);
  const axe = readFileSync(AXE, 'utf8');
  const counts = [];
  for (const target of ['', 'course-example.html']) {
    const { context, page } = await openWith(target, { viewport: DESK });
    try {
      if (target) await widgetsReady(page);
      else await pageReady(page);
      // Evaluated over CDP, not as a script tag, so a page's CSP cannot block it.
      await page.evaluate(axe);
      // Desktop, then the same page at phone width (one load for both).
      for (const vp of [DESK, PHONE]) {
        await page.setViewportSize(vp);
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        const violations = await page.evaluate(async () => (await window.axe.run(document)).violations.map((v) => ({
          id: v.id, impact: v.impact, nodes: v.nodes.slice(0, 4).map((n) => `${n.target.join(' >> ')}: ${n.failureSummary?.split('\n')[1]?.trim() ?? ''}`),
        })));
        counts.push(`${target || 'playground'} ${vp.width}: ${violations.length}`);
        assert.deepEqual(violations, [], `axe on ${target || 'the playground'} at ${vp.width}x${vp.height}`);
      }
    } finally {
      await context.close();
    }
  }
  figure('look: axe-core violations', counts.join('; '));
});

test('keyboard only: Tab to Play and Enter starts a game; the arrows to the Study tab, Tab to the study and Enter runs it', async () => {
  const s = await openPage('case=I&seed=3');
  const page = s.page;
  /** Presses Tab until the element with `testid` has focus (at most `max` times). */
  const tabTo = async (testid, max = 150) => {
    for (let i = 0; i < max; i++) {
      await page.keyboard.press('Tab');
      if (await s.evaluate((id) => document.activeElement?.getAttribute('data-testid') === id, testid)) return i + 1;
    }
    throw new Error(`Tab never reached ${testid}`);
  };
  const toPlay = await tabTo('play');
  const focusRing = await s.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
  assert.notEqual(focusRing, 'none', 'Play shows a focus ring');
  await s.screenshot('look-focus-desk');
  await page.keyboard.press('Enter');
  await waitManeuvers(s, 1);
  assert.equal(await s.byTestId('play').getAttribute('aria-pressed'), 'true', 'playing');
  await page.keyboard.press('Enter'); // pause again, still on Play
  // The study: its tab, then Case I, 4 games, all from the keyboard. The tabs are one
  // Tab stop; the arrows move between them and show each.
  await tabTo('panel-tab-setup');
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  assert.equal(await s.evaluate(() => document.activeElement?.dataset.panelTab), 'study', 'the arrows reach the Study tab');
  assert.equal(await s.evaluate(() => document.querySelector('#side').dataset.tab), 'study', 'and show it');
  await tabTo('study-case', 10);
  await s.evaluate(() => document.activeElement.matches(':focus-visible')).then((v) => assert.ok(v, 'the study select shows focus'));
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowUp');
  assert.equal(await s.byTestId('study-case').inputValue(), 'current', 'the first choice');
  await page.keyboard.press('ArrowDown');
  assert.equal(await s.byTestId('study-case').inputValue(), 'I');
  await tabTo('study-games', 3);
  await page.keyboard.press('Control+A');
  await page.keyboard.type('4');
  await tabTo('study-run', 10);
  await page.keyboard.press('Enter');
  await s.waitFor(() => {
    const r = document.querySelector('[data-testid="study-result"]');
    return r && !r.hidden && r.getAttribute('data-games') === '4';
  }, undefined, { timeout: 60_000, what: 'the study result of 4 games' });
  figure('look: Tab presses from the page top to Play', toPlay);
  s.assertClean();
});
