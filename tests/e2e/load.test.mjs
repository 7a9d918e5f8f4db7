/// End-to-end tests of loading and embedding: the playground's markup and a loading
/// message show while the wasm is still on its way (the wasm response held back 3 s),
/// Play stays off until the engine is up; an autoplaying widget plays only while it is
/// on screen; the course page and the playground do not jump while they load (layout shift); a
/// widget whose script and wasm come from another origin plays; "Open in the
/// playground" and the playground's "Copy embed code" carry the setup (the same game
/// in the widget and the playground); a dragged start is rounded in the link.
///
/// The widget's folder is `$E2E_WWW` when set (a copy of an older page, to see these
/// tests fail), else www/. Figures are printed on lines starting with `FIGURE:`.

import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import os from 'node:os';
import { mkdtemp, writeFile, rm } from 'node:fs/promises';
import { statSync } from 'node:fs';

import { useBrowser, figure, REPO, TIMEOUTS } from './harness.mjs';

const WWW = process.env.E2E_WWW ? path.resolve(process.env.E2E_WWW) : path.join(REPO, 'www');
const FIXTURES = path.join(REPO, 'tests', 'e2e', 'fixtures', 'load');
/// The fixtures at `/`, the page's folder at `/www/`.
const env = useBrowser({ root: FIXTURES, mounts: { '/www/': WWW } });

const DESK = { width: 1440, height: 900 };
const PHONE = { width: 390, height: 844 };
const WASM = '**/smcts_dogfight_bg.wasm';
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Pages built by a test (an embed code pasted into a blank page, a page using the
/// widget from another origin), written to a temporary folder that a server of their
/// own serves: a page on one loopback origin, the widget on another. (A page made up by
/// the browser's request routing would have no address, and Chromium would not let it
/// reach the loopback servers.)
let pagesDir = null;
let pagesServer = null;
async function servePage(name, html) {
  if (!pagesServer) {
    pagesDir = await mkdtemp(path.join(os.tmpdir(), 'load-pages-'));
    pagesServer = await env.serve({ root: pagesDir });
  }
  await writeFile(path.join(pagesDir, name), html);
  return `${pagesServer.url}${name}`;
}
after(async () => {
  if (pagesDir) await rm(pagesDir, { recursive: true, force: true });
});

/// A widget's state through its element: `{ maneuvers, playing, outcome }`.
function widgetState(s, selector = '#w') {
  return s.evaluate((sel) => {
    const w = document.querySelector(sel);
    const st = w?.shadowRoot?.querySelector('[data-testid="status"]');
    return { maneuvers: Number(st?.dataset.maneuvers ?? NaN), playing: !!w?.session?.isPlaying, outcome: st?.dataset.outcome ?? null };
  }, selector);
}

/// Waits for `selector`'s widget to be defined and up.
async function widgetReady(s, selector = '#w') {
  await s.waitFor((sel) => customElements.get('smcts-dogfight') !== undefined && document.querySelector(sel) !== null, selector, { what: `${selector} defined` });
  await s.evaluate((sel) => document.querySelector(sel).ready.then(() => true), selector, TIMEOUTS.ready, `${selector}.ready`);
}

/// Waits for every widget of the page to be defined and up (the element is defined
/// once its stylesheets are in: before that `ready` is not there yet).
function allWidgetsReady(s) {
  return s.evaluate(
    () => customElements.whenDefined('smcts-dogfight').then(() => Promise.all([...document.querySelectorAll('smcts-dogfight')].map((w) => w.ready))).then(() => true),
    undefined,
    TIMEOUTS.ready,
    'every widget ready',
  );
}

/// Waits until `selector`'s widget has flown at least `n` maneuvers.
function widgetManeuvers(s, n, selector = '#w', timeout = 20_000) {
  return s.waitFor(
    ([sel, n]) => Number(document.querySelector(sel)?.shadowRoot?.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= n,
    [selector, n],
    { timeout, what: `${selector} data-maneuvers >= ${n}`, polling: 50 },
  );
}

/// Plays a session (the page's `window.dogfight.session`, or a widget's `session`) to
/// its end at the fastest speed; resolves to what the game was.
async function playToEnd(s, which) {
  await s.evaluate((which) => {
    const session = which === 'page' ? window.dogfight.session : document.querySelector(which).session;
    session.speed = 16;
    if (!session.isPlaying) session.play();
  }, which);
  await s.waitFor(
    (which) => {
      const session = which === 'page' ? window.dogfight.session : document.querySelector(which).session;
      const st = session.status();
      return st && st.outcome !== 'ongoing' && st.shown >= st.time - 1e-9;
    },
    which,
    { timeout: 60_000, what: `${which}: the game ends`, polling: 100 },
  );
  return s.evaluate((which) => {
    const session = which === 'page' ? window.dogfight.session : document.querySelector(which).session;
    const st = session.status();
    const state = session.engagement.state();
    return { setup: session.setupString(), outcome: st.outcome, time: st.time, maneuvers: st.maneuvers, moves: session.moves, aircraft: state.aircraft };
  }, which);
}

test('1. loading: the markup and "Loading the engine" show while the wasm is held back; Play enables when it is up', { timeout: 120_000 }, async () => {
  for (const [name, viewport] of [['desk', DESK], ['phone', PHONE]]) {
    const s = await env.open(null, { viewport });
    // The wasm is held until the markup has been seen (not for a fixed time: on a loaded
    // machine the first paint can take longer than any fixed hold).
    let answered = false;
    let release = () => {};
    const held = new Promise((r) => { release = r; });
    await s.page.route(WASM, async (route) => {
      await Promise.race([held, sleep(30_000)]);
      answered = true;
      await route.continue();
    });
    await s.page.goto(new URL('www/index.html#seed=3', env.url).href, { waitUntil: 'commit', timeout: TIMEOUTS.navigation });
    const shownMs = await s.waitFor(
      () => {
        const play = document.querySelector('[data-testid="play"]');
        const status = document.querySelector('[data-testid="status"]');
        const arena = document.querySelector('[data-testid="arena"]');
        const shown = !!play && play.checkVisibility() && !!arena && arena.getBoundingClientRect().height > 100
          && /Loading the engine/.test(status?.textContent ?? '') && status.checkVisibility();
        // When, from the navigation's start (the page's clock).
        return shown && performance.now();
      },
      undefined,
      { timeout: 15_000, what: 'the markup, the arena and "Loading the engine" visible', polling: 20 },
    );
    figure(`load_markup_visible_ms (${name}, wasm held until then)`, shownMs, 'ms');
    assert.equal(answered, false, 'the markup showed before the wasm was answered');
    assert.equal(await s.byTestId('play').isDisabled(), true, 'Play is disabled while the engine loads');
    assert.equal(await s.byTestId('copy-embed').isDisabled(), true, 'so are the other controls');
    await s.screenshot(`loading-${name}`);
    release();
    await s.ready();
    assert.equal(answered, true);
    assert.equal(await s.byTestId('play').isDisabled(), false, 'Play is enabled once the engine is up');
    assert.doesNotMatch(await s.byTestId('status').textContent(), /Loading/);
    // The size the loading line gave: the wasm's bytes on the wire, compressed.
    const bytes = await s.evaluate(() => import(new URL('engine/runtime.js', location.href).href).then((m) => m.engineSize()));
    figure(`load_wasm_bytes_on_the_wire (${name})`, bytes, 'bytes');
    // Compressed: well under the file's own size (the wasm grows with the engine).
    const raw = statSync(path.join(WWW, 'pkg', 'smcts_dogfight_bg.wasm')).size;
    assert.ok(bytes > 100_000 && bytes < raw / 2, `the wasm came compressed: ${bytes} bytes (${raw} raw)`);
    await s.byTestId('play').click();
    await s.waitFor(() => Number(document.querySelector('[data-testid="status"]').dataset.maneuvers) >= 1, undefined, { what: 'a maneuver after Play' });
    s.assertClean();
    await s.close();
  }
  // The widget too: its markup (with Play off) before the engine.
  const s = await env.open(null, { viewport: DESK });
  let answered = false;
  let release = () => {};
  const held = new Promise((r) => { release = r; });
  await s.page.route(WASM, async (route) => {
    await Promise.race([held, sleep(30_000)]);
    answered = true;
    await route.continue();
  });
  await s.page.goto(new URL('www/course-example.html', env.url).href, { waitUntil: 'commit' });
  await s.waitFor(
    () => {
      const w = document.querySelector('smcts-dogfight');
      const st = w?.shadowRoot?.querySelector('[data-testid="status"]');
      const play = w?.shadowRoot?.querySelector('[data-testid="play"]');
      return !!play && play.disabled && /Loading the engine/.test(st?.textContent ?? '') && st.checkVisibility();
    },
    undefined,
    { timeout: 15_000, what: 'the first widget shows its markup and "Loading the engine"', polling: 20 },
  );
  assert.equal(answered, false, 'the widget showed before the wasm was answered');
  await s.screenshot('loading-widget-desk');
  release();
  await allWidgetsReady(s);
  assert.equal(await s.page.locator('smcts-dogfight >> nth=0 >> [data-testid="play"]').isDisabled(), false);
  s.assertClean();
});

test('2. an autoplaying widget below the fold plays only while on screen; a reader\'s pause wins', { timeout: 90_000 }, async () => {
  const s = await env.open('offscreen.html', { viewport: { width: 1280, height: 800 } });
  await widgetReady(s);
  await sleep(2000);
  const hidden = await widgetState(s);
  assert.equal(hidden.maneuvers, 0, `off screen, no maneuver flown (${JSON.stringify(hidden)})`);
  assert.equal(hidden.playing, false, 'off screen, not playing');

  await s.page.locator('#w').scrollIntoViewIfNeeded();
  await widgetManeuvers(s, 2);

  await s.evaluate(() => window.scrollTo(0, 0));
  await sleep(600); // the observer's callback, and a decision already on its way
  const left = await widgetState(s);
  assert.equal(left.playing, false, 'scrolled away: paused');
  await sleep(1500);
  const later = await widgetState(s);
  assert.equal(later.maneuvers, left.maneuvers, `scrolled away: no maneuver flown (${left.maneuvers} -> ${later.maneuvers})`);

  await s.page.locator('#w').scrollIntoViewIfNeeded();
  await widgetManeuvers(s, left.maneuvers + 1);
  assert.equal((await widgetState(s)).playing, true, 'back on screen: playing again');

  // The reader pauses it: scrolling away and back does not start it again.
  await s.page.locator('#w [data-testid="play"]').click();
  assert.equal((await widgetState(s)).playing, false);
  await s.evaluate(() => window.scrollTo(0, 0));
  await sleep(300);
  await s.page.locator('#w').scrollIntoViewIfNeeded();
  await sleep(800);
  assert.equal((await widgetState(s)).playing, false, 'paused by the reader: stays paused');
  s.assertClean();
});

test('3. the course page and the playground do not jump while they load (cumulative layout shift < 0.05)', { timeout: 150_000 }, async () => {
  const cases = [['course-example.html', 'desk', DESK], ['course-example.html', 'phone', PHONE], ['index.html', 'desk', DESK]];
  for (const [page, name, viewport] of cases) {
    const s = await env.open(null, { viewport });
    await s.context.addInitScript(() => {
      window.__shifts = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          if (e.hadRecentInput) continue;
          window.__shifts.push({
            value: e.value,
            t: Math.round(e.startTime),
            sources: (e.sources ?? []).map((x) => `${x.node?.nodeName ?? '?'}${x.node?.id ? `#${x.node.id}` : ''}.${x.node?.className ?? ''} ${JSON.stringify(x.previousRect)}->${JSON.stringify(x.currentRect)}`),
          });
        }
      }).observe({ type: 'layout-shift', buffered: true });
    });
    await s.goto(`www/${page}`);
    if (page === 'index.html') await s.ready();
    else await allWidgetsReady(s);
    await sleep(2000); // the first decisions fill what they fill
    const shifts = await s.evaluate(() => window.__shifts);
    const cls = shifts.reduce((a, e) => a + e.value, 0);
    figure(`load_layout_shift (${page}, ${name})`, cls);
    assert.ok(cls < 0.05, `${page} (${name}): cumulative layout shift ${cls.toFixed(3)}:\n  ${shifts.map((e) => `${e.value.toFixed(4)} at ${e.t} ms: ${e.sources.join('; ')}`).join('\n  ')}`);
    s.assertClean();
    await s.close();
  }
});

test('4. a widget whose script and wasm come from another origin plays', { timeout: 90_000 }, async () => {
  const other = { url: `${env.url}www/` };
  const s = await env.open(null, { viewport: DESK });
  const url = await servePage('cross-origin.html', `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>cross-origin widget</title><link rel="icon" href="data:,">
<script type="module" src="${other.url}widget.js"></script></head>
<body><smcts-dogfight id="w" case="II" seed="3" autoplay speed="4" controls="minimal" show="arena,insight"></smcts-dogfight></body></html>`);
  assert.notEqual(new URL(url).origin, new URL(other.url).origin, 'the page and the widget on two origins');
  await s.goto(url);
  await widgetReady(s);
  await widgetManeuvers(s, 2);
  const fromOther = s.requests.filter((u) => u.startsWith(other.url)).map((u) => new URL(u).pathname);
  assert.ok(fromOther.includes('/www/pkg/smcts_dogfight_bg.wasm'), `the wasm came from the other origin: ${fromOther.join(', ')}`);
  assert.ok(fromOther.includes('/www/engine/worker.js'), 'so did the workers\' module');
  const link = await s.page.locator('#w [data-testid="open-in-playground"]').getAttribute('href');
  assert.ok(link.startsWith(`${other.url}index.html#`), `the playground link is next to widget.js: ${link}`);
  s.assertClean();
});

test('5. "Open in the playground" opens the widget\'s setup', { timeout: 90_000 }, async () => {
  const s = await env.open('www/course-example.html', { viewport: DESK });
  await allWidgetsReady(s);
  const widgets = await s.evaluate(() => [...document.querySelectorAll('smcts-dogfight:not([mode="matrix"]):not([mode="goofspiel"])')].map((w) => ({
    setup: w.setup,
    full: JSON.parse(JSON.stringify(w.session.setup)),
    href: w.shadowRoot.querySelector('[data-testid="open-in-playground"]')?.getAttribute('href') ?? null,
    text: w.shadowRoot.querySelector('[data-testid="open-in-playground"]')?.textContent ?? '',
  })));
  assert.equal(widgets.length, 3);
  for (const w of widgets) {
    assert.equal(w.href, `${env.url}www/index.html#${w.setup}`, 'index.html next to widget.js, with the setup');
    assert.match(w.text, /Open in the playground/);
  }
  // One of them followed (the links differ only in their setup).
  {
    const w = widgets[1];
    const p = await env.open(null, { viewport: DESK });
    await p.goto(w.href);
    await p.ready();
    const page = await p.evaluate(() => ({ setup: window.dogfight.session.setupString(), full: window.dogfight.setup() }));
    assert.equal(page.setup, w.setup, 'the playground has the widget\'s setup');
    assert.deepEqual(page.full, w.full, 'all of it (tactics, aircraft, rules, seed)');
    p.assertClean();
    await p.close();
  }
  s.assertClean();
});

test('6. the embed code copied from the playground reproduces the same game in a blank page', { timeout: 150_000 }, async () => {
  const hash = 'case=II&seed=3&k=15';
  const s = await env.open(null, { viewport: DESK });
  await s.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(env.url).origin });
  await s.goto(`www/index.html#${hash}`);
  await s.ready();
  await s.byTestId('copy-embed').click();
  await s.waitFor(() => /copied/i.test(document.querySelector('[data-testid="share-note"]')?.textContent ?? ''), undefined, { what: 'the embed code copied' });
  const code = await s.evaluate(() => navigator.clipboard.readText());
  assert.equal(await s.byTestId('share-text').inputValue(), code, 'the box shows what was copied');
  assert.match(code, /^<script type="module" src="http:\/\/127\.0\.0\.1:\d+\/www\/widget\.js"><\/script>\n<smcts-dogfight setup="[^"]+"[^>]*><\/smcts-dogfight>$/);
  await s.byTestId('copy-link').click();
  await s.waitFor(() => /Link copied/.test(document.querySelector('[data-testid="share-note"]')?.textContent ?? ''), undefined, { what: 'the link copied' });
  const link = await s.evaluate(() => navigator.clipboard.readText());
  assert.equal(link, `${env.url}www/index.html#${await s.evaluate(() => window.dogfight.session.setupString())}`);
  // Where the clipboard is refused, the text waits selected in the box.
  await s.evaluate(() => { navigator.clipboard.writeText = () => Promise.reject(new DOMException('refused', 'NotAllowedError')); });
  await s.byTestId('copy-embed').click();
  await s.waitFor(() => /from the box/.test(document.querySelector('[data-testid="share-note"]')?.textContent ?? ''), undefined, { what: 'the fallback note' });
  const fallback = await s.evaluate(() => {
    const box = document.querySelector('[data-testid="share-text"]');
    return { visible: box.checkVisibility(), focused: document.activeElement === box, selected: box.value.slice(box.selectionStart, box.selectionEnd) };
  });
  assert.deepEqual(fallback, { visible: true, focused: true, selected: code }, 'the embed code shown, focused and selected');
  const game = await playToEnd(s, 'page');
  assert.ok(game.maneuvers >= 5, `a game of a few maneuvers at least: ${game.outcome} after ${game.maneuvers}`);
  await s.screenshot('embed-share-desk');
  s.assertClean();

  const b = await env.open(null, { viewport: DESK });
  const url = await servePage('embedded.html', `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>pasted</title><link rel="icon" href="data:,"></head><body>\n${code}\n</body></html>`);
  await b.goto(url);
  await b.waitFor(() => document.querySelector('smcts-dogfight') !== null && customElements.get('smcts-dogfight') !== undefined, undefined, { what: 'the pasted widget' });
  await b.evaluate(() => document.querySelector('smcts-dogfight').ready.then(() => true), undefined, TIMEOUTS.ready);
  const embedded = await playToEnd(b, 'smcts-dogfight');
  await b.screenshot('embed-desk');
  figure('load_embed_game', `${embedded.outcome} after ${embedded.maneuvers} maneuvers`);
  assert.equal(embedded.setup, game.setup, 'the same setup');
  assert.equal(embedded.outcome, game.outcome, 'the same outcome');
  assert.equal(embedded.maneuvers, game.maneuvers);
  assert.deepEqual(embedded.moves, game.moves, 'the same maneuvers, one by one');
  assert.deepEqual(embedded.aircraft, game.aircraft, 'the same final positions');
  b.assertClean();
});

test('7. a dragged start is rounded in the link (1 mm, 0.01°)', { timeout: 60_000 }, async () => {
  const s = await env.open('www/index.html#seed=3', { viewport: DESK });
  await s.ready();
  // Blue's body on the canvas: the densest patch of pixels of its exact colour (the
  // readout's legend square and the nose handle are that colour too, but smaller).
  const at = await s.evaluate(() => {
    const c = document.querySelector('[data-testid="arena"]');
    const { data, width, height } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    // The arena draws with the page's palette (the --blue custom property).
    const hex = getComputedStyle(c).getPropertyValue('--blue').trim().replace('#', '');
    const [br, bg, bb] = [0, 2, 4].map((k) => parseInt(hex.slice(k, k + 2), 16));
    const points = [];
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] === br && data[i + 1] === bg && data[i + 2] === bb) points.push([(i / 4) % width, Math.floor(i / 4 / width)]);
    }
    const near = (p, q, d) => Math.abs(p[0] - q[0]) <= d && Math.abs(p[1] - q[1]) <= d;
    const cell = Math.round(12 * (width / c.getBoundingClientRect().width));
    let best = null;
    let most = 0;
    for (const p of points) {
      const n = points.filter((q) => near(p, q, cell)).length;
      if (n > most) { most = n; best = p; }
    }
    if (!best) return null;
    const patch = points.filter((q) => near(best, q, cell));
    const r = c.getBoundingClientRect();
    const mean = (k) => patch.reduce((a, q) => a + q[k], 0) / patch.length;
    return { x: r.left + mean(0) * (r.width / width), y: r.top + mean(1) * (r.height / height), n: patch.length };
  });
  assert.ok(at, 'blue is drawn on the canvas');
  await s.page.mouse.move(at.x, at.y);
  await s.page.mouse.down();
  for (let i = 1; i <= 5; i++) await s.page.mouse.move(at.x + i * 7.37, at.y + i * 3.11);
  await s.page.mouse.up();
  const hash = await s.evaluate(() => location.hash);
  const s1 = new URLSearchParams(hash.slice(1)).get('s1');
  assert.ok(s1, `the drag set blue's start: ${hash}`);
  const [x, y, heading, bank] = s1.split(',');
  const decimals = (t) => (t.split('.')[1] ?? '').length;
  assert.ok(decimals(x) <= 3 && decimals(y) <= 3, `x, y to 1 mm: ${s1}`);
  assert.ok(decimals(heading) <= 2 && decimals(bank) <= 2, `heading, bank to 0.01°: ${s1}`);
  // The link gives the same start as the page shows.
  const shown = await s.evaluate(() => window.dogfight.state().aircraft[0]);
  assert.ok(Math.abs(shown.x - Number(x)) < 1e-9 && Math.abs(shown.y - Number(y)) < 1e-9, `${JSON.stringify(shown)} vs ${s1}`);
  s.assertClean();
});
