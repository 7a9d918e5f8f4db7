/// End-to-end test harness: headless Debian chromium driven by playwright-core, the
/// static server of scripts/serve.mjs, and per-test problem collection.
///
/// Use from a node:test file:
///
///     const env = useBrowser();                 // registers before/after hooks
///     test('x', async () => {
///       const s = await env.open('#seed=3');     // fresh context + page at www/#seed=3
///       await s.ready();                         // window.dogfight.ready, bounded
///       ...
///       s.assertClean();                         // no console errors/warnings, page
///     });                                        // errors or failed requests
///
/// Every wait is bounded: playwright's own timeouts are set on every context, and
/// `page.evaluate` (which has no timeout of its own) goes through `Session.evaluate`.

import { before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { execFile } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { startServer } from '../../scripts/serve.mjs';
import { launchFirefox } from './firefox.mjs';

/// The repository root.
export const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
/// Where screenshots go (gitignored).
export const ARTIFACTS = path.join(REPO, 'tests', 'artifacts');
/// The browser of this run: `E2E_BROWSER=firefox` runs the same files in Debian's
/// Firefox ESR (firefox.mjs), else Debian's chromium.
export const BROWSER = process.env.E2E_BROWSER === 'firefox' ? 'firefox' : 'chromium';
/// Test options that skip a test outside Chromium, saying why: `test(name,
/// { ...chromiumOnly('CDP'), timeout }, fn)`.
export function chromiumOnly(why) {
  return BROWSER === 'chromium' ? {} : { skip: `Chromium only: ${why}` };
}
/// Debian's chromium; never a downloaded browser.
export const CHROMIUM = '/usr/bin/chromium';
/// Chromium flags: headless, no sandbox (root in a container), no GPU, and nothing
/// that would reach the network on its own (QUIC, component updates, sync...).
export const CHROMIUM_ARGS = Object.freeze([
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
]);
/// Default bounds (ms) of every kind of wait.
export const TIMEOUTS = Object.freeze({ launch: 30_000, navigation: 30_000, action: 15_000, ready: 30_000, evaluate: 15_000 });

/// Loads playwright-core: from `target/e2e-tools` (where scripts/e2e.sh installs the
/// pinned version), else from `$PLAYWRIGHT_CORE` (a directory), else a normal import.
export async function loadPlaywright() {
  const candidates = [
    process.env.PLAYWRIGHT_CORE,
    path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'playwright-core'),
  ].filter(Boolean);
  for (const dir of candidates) {
    const entry = path.join(dir, 'index.mjs');
    if (existsSync(entry)) return (await import(pathToFileURL(entry).href)).default;
  }
  try {
    return (await import('playwright-core')).default;
  } catch {
    throw new Error('playwright-core not found: run scripts/e2e.sh (installs it into target/e2e-tools)');
  }
}

/// Launches the run's browser: headless chromium with the flags above, or Firefox ESR.
export async function launchBrowser() {
  if (BROWSER === 'firefox') return launchFirefox(REPO, { timeout: TIMEOUTS.launch });
  if (!existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install -y chromium (scripts/e2e.sh does)`);
  const pw = await loadPlaywright();
  return pw.chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS], timeout: TIMEOUTS.launch });
}

/// `promise`, or a rejection naming `what` after `ms` milliseconds.
export function withTimeout(promise, ms, what = 'operation') {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`timed out after ${ms} ms: ${what}`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/// Prints a measured figure on a line of its own, `FIGURE: name = value unit`, for
/// the integrator to pick from the test output.
export function figure(name, value, unit = '') {
  const shown = typeof value === 'number' ? Number(value.toPrecision(4)) : value;
  const line = `FIGURE: ${name} = ${shown}${unit ? ` ${unit}` : ''}`;
  // stdout of a node:test file is passed through to the runner's output.
  process.stdout.write(`${line}\n`);
  return line;
}

/// Runs a program with a time bound; resolves to its stdout, rejects with its stderr.
export function run(file, args, { timeout = 120_000, cwd = REPO } = {}) {
  return new Promise((resolve, reject) => {
    execFile(file, args, { cwd, timeout, maxBuffer: 64 << 20 }, (err, stdout, stderr) => {
      if (err) reject(new Error(`${file} ${args.join(' ')} failed: ${err.message}\n${stderr}`));
      else resolve(stdout);
    });
  });
}

/// The native CLI's study summary (`dogfight study ... --json`), parsed.
/// The native CLI's per-game CSV of the same study (`dogfight study --csv`).
export async function nativeStudyCsv({ caseName = 'II', games, seed }) {
  const bin = path.join(REPO, 'target', 'release', 'dogfight');
  const { mkdtemp, readFile, rm } = await import('node:fs/promises');
  const { tmpdir } = await import('node:os');
  const dir = await mkdtemp(path.join(tmpdir(), 'dogfight-csv-'));
  const file = path.join(dir, 'games.csv');
  await run(bin, ['study', '--case', caseName, '--games', String(games), '--seed', String(seed), '--csv', file]);
  const text = await readFile(file, 'utf8');
  await rm(dir, { recursive: true, force: true });
  return text;
}

export async function nativeStudy({ caseName = 'II', games, seed }) {
  const bin = path.join(REPO, 'target', 'release', 'dogfight');
  if (!existsSync(bin)) throw new Error(`${bin} is missing: cargo build --release --bin dogfight`);
  const out = await run(bin, ['study', '--case', caseName, '--games', String(games), '--seed', String(seed), '--json']);
  return JSON.parse(out);
}

/// One page in its own browser context, with everything that went wrong in it.
export class Session {
  constructor(context, page, baseUrl) {
    /// The playwright BrowserContext and Page.
    this.context = context;
    this.page = page;
    this.baseUrl = baseUrl;
    /// Console messages of type error or warning (page and its workers).
    this.consoleProblems = [];
    /// Uncaught exceptions and unhandled rejections (page and its workers).
    this.pageErrors = [];
    /// Requests that failed at the network level or got a status >= 400.
    this.failedRequests = [];
    /// Every request URL, in order (to check that nothing unexpected was fetched).
    this.requests = [];
    /// Dialogs (alert/confirm/prompt) that were opened; each is dismissed at once.
    this.dialogs = [];
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') {
        const loc = m.location();
        this.consoleProblems.push({ type: m.type(), text: m.text(), url: loc?.url ?? '', line: loc?.lineNumber });
      }
    });
    page.on('pageerror', (e) => this.pageErrors.push({ message: e.message, stack: e.stack ?? '' }));
    page.on('requestfailed', (r) => {
      this.failedRequests.push({ url: r.url(), error: r.failure()?.errorText ?? 'failed' });
    });
    page.on('request', (r) => this.requests.push(r.url()));
    page.on('response', (r) => {
      if (r.status() >= 400) this.failedRequests.push({ url: r.url(), error: `HTTP ${r.status()}` });
    });
    page.on('dialog', (d) => {
      this.dialogs.push({ type: d.type(), message: d.message() });
      d.dismiss().catch(() => {});
    });
  }

  /// Everything collected so far, as one list of strings.
  problems({ allowConsole = [], allowPageErrors = [] } = {}) {
    const matches = (patterns, text) => patterns.some((p) => (p instanceof RegExp ? p.test(text) : text.includes(p)));
    return [
      ...this.consoleProblems
        .filter((c) => !matches(allowConsole, c.text))
        .map((c) => `console ${c.type}: ${c.text}${c.url ? ` (${c.url}:${c.line})` : ''}`),
      ...this.pageErrors
        .filter((e) => !matches(allowPageErrors, e.message))
        .map((e) => `uncaught: ${e.message}${e.stack ? `\n    ${e.stack.split('\n').slice(1, 3).join('\n    ')}` : ''}`),
      ...this.failedRequests.map((r) => `request failed: ${r.url} (${r.error})`),
      ...this.dialogs.map((d) => `dialog ${d.type}: ${d.message}`),
    ];
  }

  /// Fails the test when there were console errors or warnings, uncaught errors,
  /// failed requests or dialogs; `allowConsole` / `allowPageErrors` are strings or
  /// RegExps of messages that a test provokes on purpose.
  assertClean(options = {}) {
    const list = this.problems(options);
    assert.deepEqual(list, [], `the page had problems:\n  ${list.join('\n  ')}`);
  }

  /// Navigates to `target` (a path relative to the server root, or `#hash`, or a
  /// query) and waits for the load event, bounded.
  async goto(target = '') {
    const url = new URL(target, this.baseUrl).href;
    await this.page.goto(url, { waitUntil: 'load', timeout: TIMEOUTS.navigation });
    return url;
  }

  /// `page.evaluate(fn, arg)` with a time bound (the page-side work is not stopped
  /// by the bound, but the test no longer waits for it).
  evaluate(fn, arg, ms = TIMEOUTS.evaluate, what = 'page.evaluate') {
    return withTimeout(this.page.evaluate(fn, arg), ms, what);
  }

  /// Waits until `fn(arg)` is truthy in the page (polled on animation frames), bounded.
  async waitFor(fn, arg, { timeout = TIMEOUTS.action, what = 'condition', polling = 'raf' } = {}) {
    try {
      const handle = await this.page.waitForFunction(fn, arg, { timeout, polling });
      return await handle.jsonValue();
    } catch (e) {
      throw new Error(`waiting for ${what}: ${e.message.split('\n')[0]}`);
    }
  }

  /// Waits for `window.dogfight` to exist and its `ready` promise to resolve.
  async ready(ms = TIMEOUTS.ready) {
    const t0 = Date.now();
    await this.waitFor(() => typeof window.dogfight === 'object' && window.dogfight !== null && 'ready' in window.dogfight, undefined, {
      timeout: ms,
      what: 'window.dogfight',
    });
    const left = Math.max(1000, ms - (Date.now() - t0));
    await this.evaluate(() => Promise.resolve(window.dogfight.ready).then(() => true), undefined, left, 'dogfight.ready');
  }

  /// The locator of `[data-testid="id"]`.
  byTestId(id) {
    return this.page.locator(`[data-testid="${id}"]`);
  }

  /// Saves a screenshot of the page (the viewport, or the whole page with
  /// `{ fullPage: true }`) to tests/artifacts/<name>.png; returns the path.
  async screenshot(name, { fullPage = false } = {}) {
    await mkdir(ARTIFACTS, { recursive: true });
    const file = path.join(ARTIFACTS, `${name}${BROWSER === 'chromium' ? '' : `-${BROWSER}`}.png`);
    await this.page.screenshot({ path: file, fullPage, timeout: TIMEOUTS.action });
    return file;
  }

  /// Starts a main-thread responsiveness probe in the page: a `longtask`
  /// PerformanceObserver (buffered) and two heartbeats, a chained setTimeout (~4 ms)
  /// and requestAnimationFrame, each recording its tick times.
  async startProbe() {
    await this.evaluate(() => {
      const probe = { longTasks: [], timeoutTicks: [], rafTicks: [], running: true, observer: null };
      try {
        probe.observer = new PerformanceObserver((list) => {
          for (const e of list.getEntries()) probe.longTasks.push({ start: e.startTime, duration: e.duration });
        });
        probe.observer.observe({ type: 'longtask', buffered: true });
      } catch {
        probe.longTaskUnsupported = true;
      }
      const tick = () => {
        if (!probe.running) return;
        probe.timeoutTicks.push(performance.now());
        setTimeout(tick, 0);
      };
      const frame = (t) => {
        if (!probe.running) return;
        probe.rafTicks.push(t);
        requestAnimationFrame(frame);
      };
      tick();
      requestAnimationFrame(frame);
      window.__e2eProbe = probe;
    });
  }

  /// Stops the probe and returns, for the window [t0, t1] (performance.now() times in
  /// the page): the longest setTimeout and animation-frame gaps, the long tasks that
  /// overlap the window, and whether long tasks are observable at all.
  async stopProbe(t0, t1) {
    return this.evaluate(
      ([t0, t1]) => {
        const probe = window.__e2eProbe;
        probe.running = false;
        probe.observer?.takeRecords().forEach((e) => probe.longTasks.push({ start: e.startTime, duration: e.duration }));
        probe.observer?.disconnect();
        const maxGap = (ticks) => {
          const inside = ticks.filter((t) => t >= t0 && t <= t1);
          const points = [t0, ...inside, t1];
          let gap = 0;
          for (let i = 1; i < points.length; i++) gap = Math.max(gap, points[i] - points[i - 1]);
          return { gap, ticks: inside.length };
        };
        const timeout = maxGap(probe.timeoutTicks);
        const raf = maxGap(probe.rafTicks);
        return {
          t0,
          t1,
          maxTimeoutGapMs: timeout.gap,
          timeoutTicks: timeout.ticks,
          maxRafGapMs: raf.gap,
          rafTicks: raf.ticks,
          longTasks: probe.longTasks.filter((lt) => lt.start < t1 && lt.start + lt.duration > t0),
          longTaskUnsupported: !!probe.longTaskUnsupported,
        };
      },
      [t0, t1],
    );
  }

  /// Closes the context (and so the page and its workers).
  async close() {
    await withTimeout(this.context.close(), 10_000, 'context.close').catch(() => {});
  }
}

/// Registers before/after hooks that start the static server (for `root`, default
/// `$E2E_WWW` or else `www/`: a copy of the page can be tested, e.g. a broken one to see
/// the tests fail), plus `mounts` and `headers`, see scripts/serve.mjs) and launch chromium,
/// close every session after each test, and close browser and server at the end (also
/// when tests fail). Returns the environment: `{ url, browser, open(target, opts) }`.
export function useBrowser({ root = process.env.E2E_WWW || path.join(REPO, 'www'), mounts = {}, headers = {}, viewport = { width: 1280, height: 900 } } = {}) {
  const env = {
    url: null,
    browser: null,
    server: null,
    /// Servers started by `serve()` (closed with the main one).
    extraServers: [],
    sessions: new Set(),
    /// True for a URL of one of this environment's servers (the only ones reachable).
    isOurs(href) {
      return [env.url, ...env.extraServers.map((s) => s.url)].some((base) => base && href.startsWith(base));
    },
    /// Starts one more static server (same options as scripts/serve.mjs's
    /// startServer: `root`, `mounts`, `headers`), for tests that need other headers or
    /// another layout than the main server; its URL is reachable from every context
    /// and it is closed in the after hook. Resolves to `{ url, port, close() }`.
    async serve(options) {
      const server = await startServer(options);
      env.extraServers.push(server);
      return server;
    },
    /// A fresh context and page, navigated to `target` (see Session.goto) unless null.
    /// `poolOptions`: the worker pool options the page's runtime.js reads from
    /// `window.smctsDogfightPoolOptions` (test hooks, short watchdog timeouts), set
    /// before any of the page's scripts run.
    async open(target = '', { viewport: vp = viewport, poolOptions = null } = {}) {
      if (!env.browser) throw new Error('useBrowser: the browser did not start (see the before hook error)');
      const context = await env.browser.newContext({ viewport: vp, serviceWorkers: 'block' });
      context.setDefaultTimeout(TIMEOUTS.action);
      context.setDefaultNavigationTimeout(TIMEOUTS.navigation);
      // Only our own servers: any other request would be a bug (and there is no
      // network). Firefox is launched with everything that would reach out by itself
      // turned off, and intercepting its every request would slow each page.
      if (BROWSER === 'chromium') await context.route(
        (u) => !env.isOurs(u.href) && !u.protocol.startsWith('data') && !u.protocol.startsWith('blob'),
        (r) => r.abort('blockedbyclient'),
      );
      if (poolOptions) {
        await context.addInitScript((o) => { window.smctsDogfightPoolOptions = o; }, poolOptions);
      }
      const page = await context.newPage();
      const session = new Session(context, page, env.url);
      env.sessions.add(session);
      if (target !== null) await session.goto(target);
      return session;
    },
  };
  before(async () => {
    env.server = await startServer({ root, mounts, headers });
    env.url = env.server.url;
    env.browser = await launchBrowser();
  });
  afterEach(async () => {
    for (const s of env.sessions) await s.close();
    env.sessions.clear();
  });
  after(async () => {
    for (const s of env.sessions) await s.close();
    env.sessions.clear();
    if (env.browser) await withTimeout(env.browser.close(), 15_000, 'browser.close').catch(() => {});
    if (env.server) await env.server.close();
    for (const server of env.extraServers.splice(0)) await server.close();
  });
  return env;
}

/// A short hash of a string (canvas data URLs), for messages.
export async function digest(text) {
  const { createHash } = await import('node:crypto');
  return createHash('sha256').update(text).digest('hex').slice(0, 16);
}
