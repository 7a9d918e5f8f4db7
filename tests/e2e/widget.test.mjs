/// End-to-end tests of the `<smcts-dogfight>` widget (www/widget.js) against what
/// docs/embedding.md promises: the course example with five widgets sharing one wasm
/// and one worker pool, live attributes, the JS API and its events, clean removal (no
/// worker, timer or animation frame left behind), a strict CSP, sandboxed iframes, a
/// sub-folder install and the packed npm package. Fixture pages are in
/// tests/e2e/fixtures/widget/ (no inline scripts or styles). Measured figures are
/// printed on lines starting with `FIGURE:`.
///
/// The widget's folder is `$E2E_WWW` when set (a broken copy, to see these tests
/// fail), else www/.

import { test, describe, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { mkdtemp, rm, copyFile, writeFile, readdir } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';

import { useBrowser, figure, digest, run, REPO, TIMEOUTS, BROWSER } from './harness.mjs';

/// The widget's folder under test, and the fixture pages.
const WWW = process.env.E2E_WWW ? path.resolve(process.env.E2E_WWW) : path.join(REPO, 'www');
const FIXTURES = path.join(REPO, 'tests', 'e2e', 'fixtures', 'widget');

/// The main server: the fixtures at `/`, the widget's folder at `/www/` (so that
/// `/www/course-example.html` is the course page itself) and again, deeper, at
/// `/static/deep/smcts/` for the sub-folder test.
const env = useBrowser({ root: FIXTURES, mounts: { '/www/': WWW, '/static/deep/smcts/': WWW } });

/// The strict policy of docs/embedding.md ("Security"), as a course site would send it.
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; worker-src 'self'; img-src 'self' data:";

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Instruments a page before any of its scripts run (an init script, so it is in place
/// in every frame, before the widget's modules): counts workers (constructed minus
/// terminated, and the peak), pending setTimeout / setInterval / requestAnimationFrame
/// callbacks (each with the stack that scheduled it, to tell the widget's from the
/// test's own), `decision` events (time of the first one per widget) and CSP violation
/// events. Everything is in `window.__e2e`.
function instrument() {
  if (window.__e2e) return;
  const e2e = {
    workersCreated: 0,
    workersTerminated: 0,
    workersLive: 0,
    workersPeak: 0,
    workerUrls: [],
    timeouts: new Map(),
    intervals: new Map(),
    frames: new Map(),
    decisions: [],
    violations: [],
  };
  window.__e2e = e2e;
  // The scheduling code's location: the top frames of a stack, without this wrapper.
  const where = () => (new Error().stack ?? '').split('\n').slice(2, 6).join('\n');

  const NativeWorker = window.Worker;
  if (typeof NativeWorker === 'function') {
    class CountedWorker extends NativeWorker {
      constructor(url, options) {
        super(url, options);
        e2e.workersCreated += 1;
        e2e.workersLive += 1;
        e2e.workersPeak = Math.max(e2e.workersPeak, e2e.workersLive);
        e2e.workerUrls.push(String(url));
        this.__e2eLive = true;
      }
      terminate() {
        if (this.__e2eLive) {
          this.__e2eLive = false;
          e2e.workersTerminated += 1;
          e2e.workersLive -= 1;
        }
        return super.terminate();
      }
    }
    window.Worker = CountedWorker;
  }

  const nativeSetTimeout = window.setTimeout;
  const nativeClearTimeout = window.clearTimeout;
  const nativeSetInterval = window.setInterval;
  const nativeClearInterval = window.clearInterval;
  const nativeRaf = window.requestAnimationFrame;
  const nativeCancelRaf = window.cancelAnimationFrame;
  window.setTimeout = function setTimeout(fn, ms, ...args) {
    if (typeof fn !== 'function') return nativeSetTimeout.call(window, fn, ms, ...args);
    const stack = where();
    const id = nativeSetTimeout.call(window, function (...a) {
      e2e.timeouts.delete(id);
      return fn.apply(this, a);
    }, ms, ...args);
    e2e.timeouts.set(id, stack);
    return id;
  };
  window.setInterval = function setInterval(fn, ms, ...args) {
    const id = nativeSetInterval.call(window, fn, ms, ...args);
    if (typeof fn === 'function') e2e.intervals.set(id, where());
    return id;
  };
  // Timeout and interval ids share one list in browsers: either clear function ends either.
  const clear = (id) => {
    e2e.timeouts.delete(id);
    e2e.intervals.delete(id);
  };
  window.clearTimeout = function clearTimeout(id) {
    clear(id);
    return nativeClearTimeout.call(window, id);
  };
  window.clearInterval = function clearInterval(id) {
    clear(id);
    return nativeClearInterval.call(window, id);
  };
  window.requestAnimationFrame = function requestAnimationFrame(fn) {
    const stack = where();
    const id = nativeRaf.call(window, (t) => {
      e2e.frames.delete(id);
      return fn(t);
    });
    e2e.frames.set(id, stack);
    return id;
  };
  window.cancelAnimationFrame = function cancelAnimationFrame(id) {
    e2e.frames.delete(id);
    return nativeCancelRaf.call(window, id);
  };

  /// Pending callbacks scheduled by code whose URL contains `marker` (the widget's folder).
  e2e.pending = (marker) => {
    const mine = (m) => [...m.values()].filter((stack) => stack.includes(marker));
    const t = mine(e2e.timeouts);
    const i = mine(e2e.intervals);
    const f = mine(e2e.frames);
    return { timeouts: t.length, intervals: i.length, frames: f.length, stacks: [...t, ...i, ...f].slice(0, 3) };
  };

  // Events bubble out of the widget and are composed: the document hears them all.
  document.addEventListener('decision', (ev) => {
    const all = [...document.querySelectorAll('smcts-dogfight')];
    e2e.decisions.push({ t: performance.now(), widget: all.indexOf(ev.target), id: ev.target?.id ?? '' });
  });
  document.addEventListener('securitypolicyviolation', (ev) => {
    e2e.violations.push({ directive: ev.violatedDirective, blocked: ev.blockedURI, source: ev.sourceFile, line: ev.lineNumber });
  });
}

/// A fresh context with the instrumentation, navigated to `url` (relative to the main
/// server, or absolute); `hook(session)` runs before the navigation (to listen for
/// workers from the start).
async function openInstrumented(url, { hook, viewport } = {}) {
  const s = await env.open(null, viewport ? { viewport } : undefined);
  await s.context.addInitScript(instrument);
  s.workers = [];
  s.page.on('worker', (w) => s.workers.push(w.url()));
  await hook?.(s);
  await s.goto(url);
  return s;
}

/// Waits for `element.ready` of every widget matching `selector` (at least one).
async function widgetsReady(s, selector = 'smcts-dogfight', ms = TIMEOUTS.ready) {
  await s.waitFor((sel) => document.querySelector(sel) !== null && customElements.get('smcts-dogfight') !== undefined, selector, {
    timeout: ms,
    what: `${selector} defined`,
  });
  return s.evaluate(
    (sel) => Promise.all([...document.querySelectorAll(sel)].map((w) => w.ready)).then(() => document.querySelectorAll(sel).length),
    selector,
    ms,
    `${selector}.ready`,
  );
}

/// The status element of a widget's shadow root: `{ maneuvers, outcome }`.
function status(s, selector = '#w') {
  return s.evaluate((sel) => {
    const st = document.querySelector(sel)?.shadowRoot?.querySelector('[data-testid="status"]');
    return st ? { maneuvers: Number(st.dataset.maneuvers), outcome: st.dataset.outcome } : null;
  }, selector);
}

/// Waits until a widget's status data-maneuvers is at least `n`.
function waitManeuvers(s, n, { selector = '#w', timeout = 20_000 } = {}) {
  return s.waitFor(
    ([sel, n]) => Number(document.querySelector(sel)?.shadowRoot?.querySelector('[data-testid="status"]')?.dataset.maneuvers) >= n,
    [selector, n],
    { timeout, what: `${selector}: status data-maneuvers >= ${n}`, polling: 50 },
  );
}

/// A digest of a widget's arena canvas pixels.
async function canvasDigest(s, selector = '#w') {
  const url = await s.evaluate((sel) => document.querySelector(sel).shadowRoot.querySelector('[data-testid="arena"]').toDataURL('image/png'), selector);
  return digest(url);
}

/// Asserts that a widget animates once scrolled into view: its canvas pixels change over ~2 s and its status
/// data-maneuvers grows (within `timeout`). Returns the maneuvers seen at the end.
async function assertAnimates(s, selector = '#w', { timeout = 20_000 } = {}) {
  // An autoplaying widget plays only while on screen.
  await s.page.locator(selector).scrollIntoViewIfNeeded();
  const before = await status(s, selector);
  assert.ok(before, `${selector} has a status element in its shadow root`);
  assert.equal(before.outcome, 'ongoing', `${selector} is still ongoing when the check starts (${JSON.stringify(before)})`);
  const pixels0 = await canvasDigest(s, selector);
  await sleep(2000);
  await waitManeuvers(s, before.maneuvers + 1, { selector, timeout });
  const pixels1 = await canvasDigest(s, selector);
  assert.notEqual(pixels1, pixels0, `${selector}: the arena canvas changed while playing`);
  return (await status(s, selector)).maneuvers;
}

/// The instrumentation's counters (workers, pending callbacks of code under `marker`).
function counters(s, marker = '/www/', frame = null) {
  const target = frame ?? s.page;
  const fn = (m) => {
    const e = window.__e2e;
    return {
      created: e.workersCreated,
      terminated: e.workersTerminated,
      live: e.workersLive,
      peak: e.workersPeak,
      hardwareConcurrency: navigator.hardwareConcurrency,
      ...e.pending(m),
      violations: e.violations,
      decisions: e.decisions,
    };
  };
  return frame ? frame.evaluate(fn, marker) : s.evaluate(fn, marker);
}

/// The number of requests (page and workers) whose path ends with `suffix`.
const requestsEndingWith = (s, suffix) => s.requests.filter((u) => new URL(u).pathname.endsWith(suffix)).length;

// ---------------------------------------------------------------------------------

test('1. the course example: five widgets, one wasm fetch, one pool', { timeout: 150_000 }, async () => {
  const s = await openInstrumented('www/course-example.html', { viewport: { width: 1100, height: 900 } });
  const n = await widgetsReady(s);
  assert.equal(n, 5, 'five widgets on the course page');

  // The course page's widgets have no ids: give each one, to address it.
  const ids = await s.evaluate(() =>
    [...document.querySelectorAll('smcts-dogfight')].map((w, i) => {
      w.id ||= `w${i}`;
      return { id: w.id, mode: w.getAttribute('mode') ?? 'dogfight', autoplay: w.hasAttribute('autoplay') };
    }),
  );
  assert.deepEqual(ids.map((w) => w.mode), ['dogfight', 'dogfight', 'dogfight', 'matrix', 'goofspiel'], 'three dogfight widgets (the third for the step mode), then the matrix one and the Goofspiel one');

  // Both autoplaying dogfight widgets animate (at the same time: check them one after
  // the other while both keep playing).
  for (const { id } of ids.filter((w) => w.autoplay)) {
    const m = await assertAnimates(s, `#${id}`);
    assert.ok(m >= 1, `#${id} flew ${m} maneuvers`);
  }

  // Time to the first decision of each dogfight widget (from the navigation start).
  const firsts = await s.evaluate(() => {
    const first = new Map();
    for (const d of window.__e2e.decisions) if (!first.has(d.widget)) first.set(d.widget, d.t);
    return [...first.entries()];
  });
  assert.equal(firsts.length, 2, `decision events from both dogfight widgets: ${JSON.stringify(firsts)}`);
  for (const [widget, t] of firsts) figure(`widget_course_first_decision_ms (widget ${widget})`, t, 'ms');

  // The matrix widget: Run converges (regret matching on rock-paper-scissors).
  const matrix = `#${ids[3].id}`;
  await s.page.locator(`${matrix} [data-testid="matrix-run"]`).click();
  await s.waitFor(
    (sel) => document.querySelector(sel).shadowRoot.querySelector('[data-testid="matrix-result"]')?.dataset.state === 'done',
    matrix,
    { timeout: 90_000, what: 'matrix-result data-state="done"', polling: 100 },
  );
  const result = await s.evaluate((sel) => {
    const r = document.querySelector(sel).shadowRoot.querySelector('[data-testid="matrix-result"]');
    return { exploitability: Number(r.dataset.exploitability), text: r.textContent };
  }, matrix);
  figure('widget_course_matrix_rm_rps_exploitability', result.exploitability);
  assert.ok(Number.isFinite(result.exploitability), `data-exploitability is a number: ${result.exploitability}`);
  assert.ok(result.exploitability < 0.05, `exploitability ${result.exploitability} (${result.text})`);

  // One wasm download for the whole page, one pool of hardwareConcurrency workers.
  const wasmRequests = requestsEndingWith(s, '/smcts_dogfight_bg.wasm');
  const c = await counters(s);
  figure('widget_course_wasm_requests', wasmRequests);
  figure('widget_course_workers_created', c.created);
  figure('widget_course_hardware_concurrency', c.hardwareConcurrency);
  assert.equal(wasmRequests, 1, `requests for smcts_dogfight_bg.wasm: ${s.requests.filter((u) => u.includes('.wasm')).join(', ')}`);
  assert.equal(c.created, c.hardwareConcurrency, `workers constructed (${c.created}) vs navigator.hardwareConcurrency`);
  // The browser's own count of started workers: Firefox's BiDi does not report them.
  if (BROWSER === 'chromium') assert.equal(s.workers.length, c.hardwareConcurrency, `workers the browser started: ${s.workers.join(', ')}`);
  assert.equal(c.live, c.hardwareConcurrency, 'all of them are still alive (none died and was replaced)');

  await s.screenshot('course-example', { fullPage: true });
  s.assertClean();
});

test('2. attributes apply live; the JS API and the events', { timeout: 180_000 }, async () => {
  const s = await openInstrumented('one.html');
  await widgetsReady(s, '#w');
  const pg = (fn, arg) => s.evaluate(fn, arg);

  // seed: a new start, and the same seed gives the same start again.
  const start = () => pg(() => document.getElementById('w').session.engagement.state().aircraft);
  const a1 = await start();
  await pg(() => document.getElementById('w').setAttribute('seed', '2'));
  const a2 = await start();
  assert.notDeepEqual(a2, a1, 'seed=2 draws another start than seed=1');
  assert.equal(await pg(() => document.getElementById('w').session.setup.seed), 2);
  assert.match(await pg(() => document.getElementById('w').setup), /(^|&)seed=2(&|$)/, 'the setup string has seed=2');
  await pg(() => document.getElementById('w').setAttribute('seed', '1'));
  assert.deepEqual(await start(), a1, 'back to seed=1: the first start again');

  // case IV: aircraft 1 rolls at half the paper's rate.
  await pg(() => document.getElementById('w').setAttribute('case', 'IV'));
  const su = await pg(() => document.getElementById('w').session.setup);
  assert.equal(su.case, 'IV');
  assert.ok(Math.abs(su.aircraft1.rollRate - (22.5 * Math.PI) / 180) < 1e-9, `case IV aircraft1.rollRate ${su.aircraft1.rollRate}`);
  assert.ok(Math.abs(su.aircraft2.rollRate - (45 * Math.PI) / 180) < 1e-9, `case IV aircraft2.rollRate ${su.aircraft2.rollRate}`);

  // p2: a tactic by name.
  await pg(() => document.getElementById('w').setAttribute('p2', 'greedy'));
  assert.match(String(await pg(() => document.getElementById('w').session.setup.p2)), /^greedy\b/);
  assert.match(await pg(() => document.getElementById('w').setup), /(^|&)p2=greedy/);

  // controls: which parts are visible in the shadow root.
  const parts = () =>
    pg(() => {
      const root = document.getElementById('w').shadowRoot;
      // A panel is there when it shows, or when its tab does (the panels beside the
      // arena share one tabbed box: Play holds the human part).
      const tabOf = { setup: 'setup', insight: 'insight', study: 'study', human: 'play' };
      const shown = (name) => {
        const el = root.querySelector(`[data-part="${name}"]`);
        const tab = tabOf[name] && root.querySelector(`[data-panel-tab="${tabOf[name]}"]`);
        return (!!el && el.checkVisibility()) || (!!tab && tab.checkVisibility());
      };
      const play = root.querySelector('[data-testid="play"]');
      return {
        toolbar: shown('toolbar'),
        setup: shown('setup'),
        human: shown('human'),
        arena: shown('arena'),
        insight: shown('insight'),
        study: shown('study'),
        about: shown('about'),
        play: !!play && play.checkVisibility(),
        searchWorkers: root.querySelector('[data-testid="search-workers"]').checkVisibility(),
      };
    });
  const defaults = await parts();
  assert.deepEqual(
    defaults,
    { toolbar: true, setup: false, human: false, arena: true, insight: false, study: false, about: false, play: true, searchWorkers: false },
    'the defaults: controls="minimal", show="arena"',
  );
  await pg(() => document.getElementById('w').setAttribute('controls', 'none'));
  const none = await parts();
  assert.equal(none.toolbar, false, 'controls="none" hides the toolbar');
  assert.equal(none.play, false, 'controls="none" hides the play button');
  assert.equal(none.setup, false, 'controls="none" hides the setup panel');
  assert.equal(none.arena, true, 'controls="none" keeps the arena');
  await pg(() => document.getElementById('w').setAttribute('controls', 'minimal'));
  const minimal = await parts();
  assert.deepEqual([minimal.toolbar, minimal.play, minimal.setup, minimal.human, minimal.searchWorkers], [true, true, false, false, false], 'controls="minimal"');
  await pg(() => document.getElementById('w').setAttribute('controls', 'full'));
  const full = await parts();
  assert.deepEqual([full.toolbar, full.play, full.setup, full.human, full.searchWorkers], [true, true, true, true, true], 'controls="full"');
  await pg(() => document.getElementById('w').setAttribute('controls', 'minimal'));

  // show: the panels named are visible, the others not.
  await pg(() => document.getElementById('w').setAttribute('show', 'arena,insight,study'));
  const shown = await parts();
  assert.deepEqual(
    { arena: shown.arena, insight: shown.insight, study: shown.study, setup: shown.setup, about: shown.about },
    { arena: true, insight: true, study: true, setup: false, about: false },
    'show="arena,insight,study"',
  );

  // speed.
  await pg(() => document.getElementById('w').setAttribute('speed', '4'));
  const speed = await pg(() => {
    const w = document.getElementById('w');
    return { speed: w.session.speed, select: w.shadowRoot.querySelector('[data-testid="speed"]').value };
  });
  assert.deepEqual(speed, { speed: 4, select: '4' }, 'speed="4"');

  // width: the host's rendered width.
  await pg(() => document.getElementById('w').setAttribute('width', '500'));
  await s.waitFor(() => Math.abs(document.getElementById('w').getBoundingClientRect().width - 500) < 0.5, undefined, { what: 'host width 500 px' });
  const widths = await pg(() => {
    const w = document.getElementById('w');
    return { host: w.getBoundingClientRect().width, canvas: w.shadowRoot.querySelector('[data-testid="arena"]').getBoundingClientRect().width };
  });
  assert.ok(Math.abs(widths.host - 500) < 0.5, `host width ${widths.host}`);
  assert.ok(widths.canvas > 100 && widths.canvas <= 500.5, `the arena fits the 500 px host: ${widths.canvas}`);

  // autoplay: added, it plays; removed, it pauses.
  await pg(() => document.getElementById('w').reset());
  await pg(() => document.getElementById('w').setAttribute('autoplay', ''));
  assert.equal(await pg(() => document.getElementById('w').session.isPlaying), true, 'autoplay added: playing');
  assert.equal(await s.page.locator('#w [data-testid="play"]').getAttribute('aria-pressed'), 'true');
  await waitManeuvers(s, 1);
  await pg(() => document.getElementById('w').removeAttribute('autoplay'));
  assert.equal(await pg(() => document.getElementById('w').session.isPlaying), false, 'autoplay removed: paused');
  const paused = (await status(s)).maneuvers;
  await sleep(1500);
  assert.ok((await status(s)).maneuvers <= paused + 1, 'paused: at most the maneuver in flight completes');

  // A bad tactic: named in the widget's error line, the default used, nothing breaks.
  await pg(() => document.getElementById('w').setAttribute('p1', 'nope'));
  const err = await pg(() => {
    const box = document.getElementById('w').shadowRoot.querySelector('[data-testid="hash-error"]');
    return { hidden: box.hidden, visible: box.checkVisibility(), text: box.textContent, role: box.getAttribute('role') };
  });
  assert.equal(err.hidden, false, 'hash-error is shown for p1="nope"');
  assert.equal(err.visible, true, 'hash-error is visible');
  assert.match(err.text, /\bp1\b/, `hash-error names p1: "${err.text}"`);
  assert.match(err.text, /nope/, `hash-error quotes the bad value: "${err.text}"`);
  assert.match(String(await pg(() => document.getElementById('w').session.setup.p1)), /^smcts-m\b/, 'the default tactic is used instead');
  await pg(() => document.getElementById('w').reset());
  await s.page.locator('#w [data-testid="step"]').click();
  await waitManeuvers(s, 1);

  // Attribute text is never markup: an HTML payload stays text.
  await pg(() => document.getElementById('w').setAttribute('p1', '<img src=x onerror=alert(1)>'));
  const injected = await pg(() => {
    const root = document.getElementById('w').shadowRoot;
    return {
      images: root.querySelectorAll('img').length + document.querySelectorAll('img').length,
      handlers: root.querySelectorAll('[onerror]').length,
      shown: root.querySelector('[data-testid="hash-error"]').textContent,
    };
  });
  assert.equal(injected.images, 0, 'no <img> from attribute text');
  assert.equal(injected.handlers, 0, 'no onerror attribute from attribute text');
  assert.match(injected.shown, /<img src=x/, 'the payload is shown as text');
  assert.ok(!s.requests.some((u) => new URL(u).pathname === '/x'), 'the payload image was never requested');
  assert.equal(s.dialogs.length, 0, 'no dialog');

  // setup: the playground's hash string (without case/p1/p2/seed attributes, which
  // would override it).
  await pg(() => {
    const w = document.getElementById('w');
    for (const k of ['case', 'p1', 'p2', 'seed']) w.removeAttribute(k);
    w.setAttribute('setup', 'p1=mg3&seed=9');
  });
  const fromSetup = await pg(() => {
    const w = document.getElementById('w');
    return {
      p1: String(w.session.setup.p1),
      seed: w.session.setup.seed,
      text: w.setup,
      errorHidden: w.shadowRoot.querySelector('[data-testid="hash-error"]').hidden,
      start: w.session.engagement.state().aircraft,
    };
  });
  assert.match(fromSetup.p1, /^mg3\b/, `setup p1=mg3: ${fromSetup.p1}`);
  assert.equal(fromSetup.seed, 9);
  assert.match(fromSetup.text, /(^|&)p1=mg3/);
  assert.equal(fromSetup.errorHidden, true, 'a good setup clears the error line');
  await pg(() => document.getElementById('w').setAttribute('seed', '9'));
  assert.deepEqual(await start(), fromSetup.start, 'setup seed=9 and attribute seed=9 give the same start');

  // The JS API: play(), pause(), reset().
  await pg(() => document.getElementById('w').play());
  assert.equal(await pg(() => document.getElementById('w').session.isPlaying), true, 'play()');
  await waitManeuvers(s, 1);
  await pg(() => document.getElementById('w').pause());
  assert.equal(await pg(() => document.getElementById('w').session.isPlaying), false, 'pause()');
  await pg(() => document.getElementById('w').reset());
  assert.equal((await status(s)).maneuvers, 0, 'reset(): back to maneuver 0');
  assert.equal(await pg(() => document.getElementById('w').session.engagement.state().maneuvers), 0);

  // Events: decision and outcome (k=3: the game ends within three maneuvers), on the
  // element and, bubbling and composed, on the document.
  await pg(() => {
    const w = document.getElementById('w');
    window.heard = [];
    for (const type of ['decision', 'outcome', 'studyprogress']) {
      for (const [where, target] of [['element', w], ['document', document]]) {
        target.addEventListener(type, (e) => {
          window.heard.push({ type, where, bubbles: e.bubbles, composed: e.composed, target: e.target === w, detail: JSON.parse(JSON.stringify(e.detail ?? null)) });
        });
      }
    }
    w.removeAttribute('seed');
    w.setAttribute('setup', 'p1=mg&p2=mg&k=3&seed=4');
    w.play();
  });
  await s.waitFor(() => window.heard.some((h) => h.type === 'outcome' && h.where === 'document'), undefined, {
    timeout: 30_000,
    what: 'an outcome event on the document',
    polling: 50,
  });
  const heard = await pg(() => window.heard);
  const of = (type, where) => heard.filter((h) => h.type === type && h.where === where);
  const outcome = of('outcome', 'element');
  assert.equal(outcome.length, 1, `one outcome event on the element: ${JSON.stringify(outcome)}`);
  assert.equal(of('outcome', 'document').length, 1, 'and one on the document');
  const o = outcome[0];
  assert.ok(['win1', 'win2', 'draw'].includes(o.detail.outcome), `outcome ${o.detail.outcome}`);
  assert.ok(o.detail.maneuvers >= 1 && o.detail.maneuvers <= 3, `k=3: the game ends within 3 maneuvers (${o.detail.maneuvers})`);
  if (o.detail.outcome === 'draw') assert.equal(o.detail.maneuvers, 3, 'a draw comes at K_game');
  assert.ok(typeof o.detail.time === 'number' && o.detail.time > 0, `outcome time ${o.detail.time}`);
  const decisions = of('decision', 'element');
  assert.equal(decisions.length, 2 * o.detail.maneuvers, `two decision events per maneuver: ${decisions.length}`);
  assert.equal(of('decision', 'document').length, decisions.length, 'every decision event reaches the document');
  for (const d of decisions) {
    assert.ok([1, 2].includes(d.detail.player), `decision player ${d.detail.player}`);
    assert.ok(['left', 'hold', 'right'].includes(d.detail.action), `decision action ${d.detail.action}`);
  }
  assert.deepEqual([...new Set(decisions.map((d) => d.detail.player))].sort(), [1, 2], 'both players decide');
  for (const h of heard) {
    assert.equal(h.bubbles, true, `${h.type} bubbles`);
    assert.equal(h.composed, true, `${h.type} is composed`);
    assert.equal(h.target, true, `${h.type}: event.target is the widget`);
  }

  // runStudy(10): a summary whose counts sum to 10, with studyprogress events.
  const study = await s.evaluate(
    async () => {
      const r = await document.getElementById('w').runStudy(10);
      return r && { summary: r.summary, results: r.results.length, games: r.config.games };
    },
    undefined,
    90_000,
    'runStudy(10)',
  );
  assert.ok(study, 'runStudy(10) resolved with a study');
  const { summary } = study;
  assert.equal(summary.games, 10);
  assert.equal(summary.wins1 + summary.wins2 + summary.draws, 10, `counts ${JSON.stringify(summary)}`);
  assert.equal(study.results, 10, 'one result per game');
  const progress = (await pg(() => window.heard)).filter((h) => h.type === 'studyprogress');
  const onElement = progress.filter((h) => h.where === 'element');
  assert.ok(onElement.length >= 1, 'studyprogress events on the element');
  assert.equal(progress.filter((h) => h.where === 'document').length, onElement.length, 'every studyprogress reaches the document');
  assert.deepEqual(
    { done: onElement.at(-1).detail.done, games: onElement.at(-1).detail.games },
    { done: 10, games: 10 },
    'the last studyprogress says 10 / 10',
  );
  for (let i = 1; i < onElement.length; i++) assert.ok(onElement[i].detail.done >= onElement[i - 1].detail.done, 'progress only grows');
  s.assertClean();
});

test('2b. hostile width and height: positive CSS lengths up to a maximum, anything else the default', { timeout: 90_000 }, async () => {
  const s = await openInstrumented('one.html');
  await widgetsReady(s, '#w');
  /// attribute value -> the CSS length the widget uses ('' = the default, responsive).
  const cases = [
    ['500', '500px'],
    ['300px', '300px'],
    [' 40em ', '40em'],
    ['.5em', '0.5em'],
    ['50%', '50%'],
    ['99999999999999px', '4000px'],
    ['1'.repeat(400), '4000px'],
    ['100000rem', '250rem'],
    ['150%', '100%'],
    ['120vw', '100vw'],
    ['0', ''],
    ['0px', ''],
    ['-5px', ''],
    ['1e309px', ''],
    ['NaN', ''],
    ['Infinity', ''],
    ['calc(100% + 1px)', ''],
    ['10px; color: red', ''],
    ['12.5.5px', ''],
    ['auto', ''],
    ['', ''],
  ];
  const seen = await s.evaluate((cases) => {
    const w = document.getElementById('w');
    const wrap = w.shadowRoot.querySelector('.arena-wrap');
    return cases.map(([value]) => {
      w.setAttribute('width', value);
      w.setAttribute('height', value);
      const host = w.getBoundingClientRect();
      const arena = wrap.getBoundingClientRect();
      return { value, width: w.style.width, height: wrap.style.height, hostWidth: host.width, arenaHeight: arena.height };
    });
  }, cases);
  const wrong = [];
  for (const [k, [value, expected]] of cases.entries()) {
    const got = seen[k];
    const v = JSON.stringify(value.length > 30 ? `${value.slice(0, 30)}…` : value);
    if (got.width !== expected) wrong.push(`width=${v}: style ${JSON.stringify(got.width)}, expected ${JSON.stringify(expected)}`);
    if (got.height !== expected) wrong.push(`height=${v}: style ${JSON.stringify(got.height)}, expected ${JSON.stringify(expected)}`);
    if (!(got.hostWidth <= 4000)) wrong.push(`width=${v}: the host is ${got.hostWidth} px wide`);
    if (!(got.arenaHeight > 0 && got.arenaHeight <= 4000)) wrong.push(`height=${v}: the arena is ${got.arenaHeight} px high`);
  }
  assert.deepEqual(wrong, [], `hostile sizes:\n  ${wrong.join('\n  ')}`);
  s.assertClean();
});

test('3. lifecycle: 20 add/remove cycles leave no worker, timer or frame behind', { timeout: 240_000 }, async () => {
  const s = await openInstrumented('blank.html');
  await s.waitFor(() => customElements.get('smcts-dogfight') !== undefined, undefined, { timeout: TIMEOUTS.ready, what: 'the element defined' });
  const hwc = await s.evaluate(() => navigator.hardwareConcurrency);

  /// Creates a widget with autoplay in #host and resolves, once it has made a
  /// decision, with the time that took and the live worker count then.
  const addAndDecide = (attrs) =>
    s.evaluate(
      (attrs) =>
        new Promise((resolve, reject) => {
          const w = document.createElement('smcts-dogfight');
          for (const [k, v] of Object.entries(attrs)) w.setAttribute(k, v);
          const t0 = performance.now();
          const timer = setTimeout(() => reject(new Error(`no decision within 20 s (${JSON.stringify(attrs)})`)), 20_000);
          w.addEventListener('decision', () => {
            clearTimeout(timer);
            resolve({ ms: performance.now() - t0, live: window.__e2e.workersLive });
          }, { once: true });
          document.getElementById('host').append(w);
        }),
      attrs,
      30_000,
      'a widget to make its first decision',
    );
  const removeAll = () => s.evaluate(() => document.getElementById('host').replaceChildren());
  /// Waits (bounded) until no worker lives and no callback of the widget's is pending.
  const settle = async (what) => {
    try {
      await s.waitFor(
        () => {
          const p = window.__e2e.pending('/www/');
          return window.__e2e.workersLive === 0 && p.timeouts + p.intervals + p.frames === 0;
        },
        undefined,
        { timeout: 3000, what, polling: 100 },
      );
    } catch {
      // The assertions below say what is left.
    }
    return counters(s);
  };

  const times = [];
  for (let i = 0; i < 20; i++) {
    const r = await addAndDecide({ id: `cycle${i}`, case: i % 2 ? 'I' : 'II', seed: String(i + 1), autoplay: '', speed: '4' });
    times.push(r.ms);
    assert.ok(r.live >= 1 && r.live <= hwc, `cycle ${i}: ${r.live} live workers while the widget plays (hardwareConcurrency ${hwc})`);
    await removeAll();
  }
  const afterCycles = await settle('no workers and no pending callbacks after 20 cycles');
  figure('widget_lifecycle_first_decision_mean_ms', times.reduce((a, b) => a + b, 0) / times.length, 'ms');
  figure('widget_lifecycle_first_decision_max_ms', Math.max(...times), 'ms');
  figure('widget_lifecycle_workers_created_20_cycles', afterCycles.created);
  figure('widget_lifecycle_workers_peak', afterCycles.peak);
  assert.ok(afterCycles.peak <= hwc, `at most hardwareConcurrency (${hwc}) workers at once: peak ${afterCycles.peak}`);
  assert.equal(afterCycles.live, 0, `live workers after the last widget went: ${afterCycles.live} (created ${afterCycles.created}, terminated ${afterCycles.terminated})`);
  assert.deepEqual(
    { timeouts: afterCycles.timeouts, intervals: afterCycles.intervals, frames: afterCycles.frames },
    { timeouts: 0, intervals: 0, frames: 0 },
    `the widget's pending callbacks after removal, scheduled at:\n${afterCycles.stacks.join('\n---\n')}`,
  );
  assert.ok(afterCycles.created >= 20, `a pool per cycle: ${afterCycles.created} workers created in 20 cycles`);

  // Remove and re-add the same element: it works again.
  await addAndDecide({ id: 'again', case: 'I', seed: '3', autoplay: '', speed: '4' });
  await s.evaluate(() => {
    window.again = document.getElementById('again');
    window.again.remove();
  });
  const removed = await settle('no workers and no pending callbacks after removing the element');
  assert.equal(removed.live, 0, 'no live worker once the element is removed');
  assert.equal(removed.timeouts + removed.intervals + removed.frames, 0, `pending callbacks after removal:\n${removed.stacks.join('\n---\n')}`);
  const readded = await s.evaluate(
    () =>
      new Promise((resolve, reject) => {
        const w = window.again;
        const timer = setTimeout(() => reject(new Error('the re-added widget made no decision within 20 s')), 20_000);
        w.addEventListener('decision', () => {
          clearTimeout(timer);
          resolve({ live: window.__e2e.workersLive });
        }, { once: true });
        document.getElementById('host').append(w);
      }),
    undefined,
    30_000,
    'the re-added widget to decide',
  );
  assert.ok(readded.live >= 1 && readded.live <= hwc, `the re-added widget has its workers: ${readded.live}`);
  await waitManeuvers(s, 1, { selector: '#again' });
  await removeAll();
  const afterReadd = await settle('nothing left after the re-added widget went');
  assert.equal(afterReadd.live, 0, 'no live worker after the re-added element is removed');
  assert.equal(afterReadd.timeouts + afterReadd.intervals + afterReadd.frames, 0, `pending callbacks:\n${afterReadd.stacks.join('\n---\n')}`);

  // Two widgets at once share the pool; removing one leaves the other playing.
  const far = 's1=-2.5,-2.5,0,0&s2=2.5,2.5,0,0';
  // Small enough for both to be on screen (an autoplaying widget plays only there).
  await addAndDecide({ id: 'a', setup: `p1=mg&p2=mg&${far}`, autoplay: '', speed: '4', width: '300' });
  await addAndDecide({ id: 'b', setup: `p1=mg&p2=mg&${far}`, autoplay: '', speed: '4', width: '300' });
  const both = await counters(s);
  assert.equal(both.live, hwc, `two widgets, one pool: ${both.live} live workers`);
  await s.evaluate(() => document.getElementById('a').remove());
  await sleep(200);
  const one = await counters(s);
  assert.equal(one.live, hwc, 'the pool lives on while a widget uses it');
  const mb = (await status(s, '#b')).maneuvers;
  await waitManeuvers(s, mb + 2, { selector: '#b' });
  assert.equal(await s.evaluate(() => document.getElementById('b').session.isPlaying), true, 'the other widget still plays');
  await removeAll();
  const last = await settle('nothing left after both widgets went');
  assert.equal(last.live, 0, 'no live worker after both widgets went');
  assert.equal(last.timeouts + last.intervals + last.frames, 0, `pending callbacks:\n${last.stacks.join('\n---\n')}`);
  assert.ok(last.peak <= hwc, `peak ${last.peak} workers`);
  s.assertClean();
});

test('4. under a strict Content-Security-Policy', { timeout: 120_000 }, async () => {
  const server = await env.serve({ root: FIXTURES, mounts: { '/www/': WWW }, headers: { 'Content-Security-Policy': CSP } });
  let documentCsp = null;
  const s = await openInstrumented(`${server.url}csp.html`, {
    hook: (s) => s.page.on('response', (r) => {
      if (new URL(r.url()).pathname === '/csp.html') documentCsp = r.headers()['content-security-policy'] ?? null;
    }),
  });
  assert.equal(documentCsp, CSP, 'the page came with the policy');
  await widgetsReady(s, '#w');
  await assertAnimates(s, '#w');
  // Every panel under the policy: the study's chart and tables too.
  const study = await s.evaluate(
    async () => {
      const r = await document.getElementById('w').runStudy(4);
      return r && r.summary.wins1 + r.summary.wins2 + r.summary.draws;
    },
    undefined,
    60_000,
    'runStudy(4) under the CSP',
  );
  assert.equal(study, 4, 'a study runs under the policy');
  const c = await counters(s);
  assert.deepEqual(c.violations, [], 'securitypolicyviolation events');
  const cspMessages = s.consoleProblems.filter((m) => /content security policy/i.test(m.text));
  assert.deepEqual(cspMessages, [], 'console messages about the Content Security Policy');
  s.assertClean();

  // The watch is live: an inline style attribute (which the policy forbids) is seen.
  await s.evaluate(() => document.body.setAttribute('style', 'outline: 1px solid red'));
  await s.waitFor(() => window.__e2e.violations.length > 0, undefined, { timeout: 5000, what: 'the provoked violation to be reported' });
  const provoked = (await counters(s)).violations;
  assert.equal(provoked.length, 1, `the provoked violation: ${JSON.stringify(provoked)}`);
  assert.match(provoked[0].directive, /^style-src/);
});

test('5. inside sandboxed iframes (opaque origin with CORS, and allow-same-origin)', { timeout: 150_000 }, async () => {
  // An opaque origin loads module scripts and workers in CORS mode: the files need CORS.
  const server = await env.serve({ root: FIXTURES, mounts: { '/www/': WWW }, headers: { 'Access-Control-Allow-Origin': '*' } });
  for (const [page, opaque] of [['frame-opaque.html', true], ['frame-same.html', false]]) {
    const s = await openInstrumented(`${server.url}${page}`);
    const sandbox = await s.evaluate(() => document.getElementById('frame').getAttribute('sandbox'));
    const waited = await s
      .waitFor(
        () => window.frameMessages.some((m) => m.decided && m.maneuver >= 2) || window.frameMessages.some((m) => m.error),
        undefined,
        { timeout: 40_000, what: `decisions posted from the frame (sandbox="${sandbox}")`, polling: 100 },
      )
      .catch((e) => e);
    const messages = await s.evaluate(() => window.frameMessages);
    if (waited instanceof Error) {
      throw new Error(`${waited.message}\n  the frame posted: ${JSON.stringify(messages)}\n  problems: ${s.problems().join('\n    ')}`);
    }
    const errors = messages.filter((m) => m.error);
    assert.deepEqual(errors, [], `errors inside the frame (sandbox="${sandbox}")`);
    const origins = [...new Set(messages.map((m) => m.origin))];
    assert.deepEqual(origins, [opaque ? 'null' : new URL(server.url).origin], `the frame's origin (sandbox="${sandbox}")`);
    assert.ok(messages.some((m) => m.decided && m.player === 1) && messages.some((m) => m.decided && m.player === 2), 'both players decided');

    // The frame, read through the browser: the widget's status moves on.
    const frame = s.page.frames().find((f) => f !== s.page.mainFrame() && f.url().endsWith('/frame-child.html'));
    assert.ok(frame, 'the frame is there');
    const m = Number(await s.page.frameLocator('#frame').locator('#w [data-testid="status"]').getAttribute('data-maneuvers'));
    assert.ok(m >= 1, `status data-maneuvers in the frame: ${m}`);
    const c = await counters(s, '/www/', frame);
    figure(`widget_iframe_workers (sandbox="${sandbox}")`, c.created);
    assert.equal(c.created, c.hardwareConcurrency, `workers in the frame (sandbox="${sandbox}")`);
    assert.equal(c.live, c.hardwareConcurrency, 'none of them died');
    // Chromium warns about the fixture's own sandbox="allow-scripts allow-same-origin"
    // (the combination can escape the sandbox): a remark on the test page, not the widget.
    s.assertClean({ allowConsole: opaque ? [] : [/allow-scripts and allow-same-origin for its sandbox attribute can escape its sandboxing/] });
    await s.close();
  }
});

test('6. from a sub-folder: the widget finds its files relative to widget.js', { timeout: 90_000 }, async () => {
  const s = await openInstrumented('course/lesson/index.html');
  await widgetsReady(s, '#w');
  await assertAnimates(s, '#w');
  const paths = s.requests.filter((u) => u.startsWith('http')).map((u) => new URL(u).pathname);
  const outside = paths.filter((p) => !p.startsWith('/course/lesson/') && !p.startsWith('/static/deep/smcts/'));
  assert.deepEqual(outside, [], 'everything came from the page\'s folder or the widget\'s');
  assert.ok(paths.includes('/static/deep/smcts/pkg/smcts_dogfight_bg.wasm'), `the wasm from the widget's folder: ${paths.filter((p) => p.endsWith('.wasm'))}`);
  assert.equal(requestsEndingWith(s, '/smcts_dogfight_bg.wasm'), 1, 'one wasm request');
  if (BROWSER === 'chromium') assert.ok(s.workers.length >= 1, 'workers started');
  assert.ok((await counters(s)).created >= 1, 'workers constructed');
  for (const w of s.workers) {
    // A worker started from a blob (the opaque-origin fallback) has no path of its own.
    if (w.startsWith('blob:')) continue;
    assert.ok(new URL(w).pathname.startsWith('/static/deep/smcts/'), `worker script ${w}`);
  }
  s.assertClean();
});

describe('7. from the packed npm package', () => {
  let project = null;
  let server = null;
  let tarball = null;

  /// Why pkg/ must be rebuilt, or null when it is up to date: pkg/www/ misses one of
  /// the files build-npm.sh copies from www/, or holds an older copy, or the web wasm
  /// is older than www/pkg's.
  function stalePackage() {
    const src = path.join(REPO, 'www');
    const dst = path.join(REPO, 'pkg', 'www');
    const copied = readdirSync(src, { recursive: true }).map(String)
      .filter((f) => !f.startsWith('pkg') && (/\.(js|css)$/.test(f) || f === 'index.html' || f === 'course-example.html'));
    for (const f of copied) {
      const to = path.join(dst, f);
      if (!existsSync(to)) return `pkg/www/${f} is missing`;
      if (statSync(to).mtimeMs < statSync(path.join(src, f)).mtimeMs) return `pkg/www/${f} is older than www/${f}`;
    }
    const wasm = path.join(dst, 'pkg', 'smcts_dogfight_bg.wasm');
    if (!existsSync(wasm)) return 'pkg/www/pkg/smcts_dogfight_bg.wasm is missing';
    const built = path.join(src, 'pkg', 'smcts_dogfight_bg.wasm');
    if (existsSync(built) && statSync(wasm).mtimeMs < statSync(built).mtimeMs) return 'pkg/www/pkg wasm is older than www/pkg';
    return null;
  }

  before(async () => {
    const why = stalePackage();
    if (why) {
      process.stdout.write(`# rebuilding the npm package (${why})\n`);
      await run('bash', ['scripts/build-npm.sh'], { timeout: 600_000 });
      const still = stalePackage();
      if (still) throw new Error(`scripts/build-npm.sh left pkg/ stale: ${still}`);
    }
    project = await mkdtemp(path.join(os.tmpdir(), 'smcts-widget-npm-'));
    await writeFile(path.join(project, 'package.json'), `${JSON.stringify({ name: 'widget-e2e-consumer', private: true }, null, 2)}\n`);
    await run('npm', ['pack', '--silent', '--pack-destination', project], { cwd: path.join(REPO, 'pkg'), timeout: 120_000 });
    tarball = (await readdir(project)).find((f) => /^smcts-dogfight-.*\.tgz$/.test(f));
    if (!tarball) throw new Error(`npm pack made no smcts-dogfight-*.tgz in ${project}`);
    await run('npm', ['install', '--no-audit', '--no-fund', '--offline', `./${tarball}`], { cwd: project, timeout: 120_000 });
    await copyFile(path.join(FIXTURES, 'npm-page.html'), path.join(project, 'index.html'));
    server = await env.serve({ root: project });
  }, { timeout: 900_000 });

  after(async () => {
    if (project) await rm(project, { recursive: true, force: true });
  });

  test('7a. a page loading node_modules/smcts-dogfight/www/widget.js plays', { timeout: 90_000 }, async () => {
    const installed = path.join(project, 'node_modules', 'smcts-dogfight', 'www');
    for (const f of ['widget.js', 'engine/runtime.js', 'engine/worker.js', 'engine/pool.js', 'pkg/smcts_dogfight.js', 'pkg/smcts_dogfight_bg.wasm']) {
      assert.ok(existsSync(path.join(installed, f)), `the installed package has www/${f}`);
    }
    const s = await openInstrumented(`${server.url}index.html`);
    await widgetsReady(s, '#w');
    await assertAnimates(s, '#w');
    assert.equal(requestsEndingWith(s, '/node_modules/smcts-dogfight/www/pkg/smcts_dogfight_bg.wasm'), 1, 'the wasm from the package');
    figure('widget_npm_tarball', tarball);
    s.assertClean();
  });

  test('7b. the packaged course example plays', { timeout: 150_000 }, async () => {
    const s = await openInstrumented(`${server.url}node_modules/smcts-dogfight/www/course-example.html`);
    assert.equal(await widgetsReady(s), 5, 'five widgets');
    const ids = await s.evaluate(() =>
      [...document.querySelectorAll('smcts-dogfight')].map((w, i) => {
        w.id ||= `w${i}`;
        return { id: w.id, mode: w.getAttribute('mode') ?? 'dogfight', autoplay: w.hasAttribute('autoplay') };
      }),
    );
    for (const { id } of ids.filter((w) => w.autoplay)) await assertAnimates(s, `#${id}`);
    const matrix = ids.find((w) => w.mode === 'matrix');
    assert.ok(matrix, 'the matrix widget');
    assert.equal(await s.page.locator(`#${matrix.id} [data-testid="matrix-run"]`).count(), 1, 'the matrix widget started (its Run button is there)');
    assert.equal(requestsEndingWith(s, '/smcts_dogfight_bg.wasm'), 1, 'one wasm request');
    s.assertClean();
  });
});
