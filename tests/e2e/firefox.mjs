/// Firefox ESR for the end-to-end tests: Debian's `/usr/bin/firefox-esr` driven by
/// puppeteer-core over WebDriver BiDi (never a downloaded browser), with the same
/// per-page problem collection as the Chromium harness (harness.mjs): console errors
/// and warnings, uncaught errors, failed requests and dialogs.
///
///     const ff = useFirefox();                   // registers before/after hooks
///     test('x', async () => {
///       const s = await ff.open(url);             // a fresh page in its own context
///       await s.waitFor(() => ..., undefined, { what: '...' });
///       s.assertClean();
///     });

import { before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdir } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { REPO, ARTIFACTS, TIMEOUTS, withTimeout } from './harness.mjs';

/// Debian's Firefox ESR.
export const FIREFOX = '/usr/bin/firefox-esr';

/// Loads puppeteer-core from `target/e2e-tools` (scripts/e2e.sh installs the pinned
/// version there), else a normal import.
export async function loadPuppeteer() {
  const entry = path.join(REPO, 'target', 'e2e-tools', 'node_modules', 'puppeteer-core', 'lib', 'esm', 'puppeteer', 'puppeteer-core.js');
  if (existsSync(entry)) return (await import(pathToFileURL(entry).href)).default;
  try {
    return (await import('puppeteer-core')).default;
  } catch {
    throw new Error('puppeteer-core not found: run scripts/e2e.sh (installs it into target/e2e-tools)');
  }
}

/// Launches headless Firefox ESR (a fresh profile each time; no network of its own).
export async function launchFirefox() {
  if (!existsSync(FIREFOX)) throw new Error(`${FIREFOX} is missing: apt-get install -y firefox-esr (scripts/e2e.sh does)`);
  const puppeteer = await loadPuppeteer();
  return puppeteer.launch({
    browser: 'firefox',
    protocol: 'webDriverBiDi',
    executablePath: FIREFOX,
    headless: true,
    timeout: TIMEOUTS.launch,
    // Nothing that reaches the network by itself: updates, telemetry, safe browsing.
    extraPrefsFirefox: {
      'app.update.enabled': false,
      'browser.safebrowsing.malware.enabled': false,
      'browser.safebrowsing.phishing.enabled': false,
      'datareporting.policy.dataSubmissionEnabled': false,
      'toolkit.telemetry.enabled': false,
      'network.captive-portal-service.enabled': false,
      'network.connectivity-service.enabled': false,
    },
  });
}

/// One Firefox page in its own browser context, with everything that went wrong in it.
export class FirefoxSession {
  constructor(context, page) {
    this.context = context;
    this.page = page;
    this.consoleProblems = [];
    this.pageErrors = [];
    this.failedRequests = [];
    this.requests = [];
    this.dialogs = [];
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warn' || m.type() === 'warning') this.consoleProblems.push({ type: m.type(), text: m.text() });
    });
    page.on('pageerror', (e) => this.pageErrors.push({ message: e?.message ?? String(e) }));
    page.on('requestfailed', (r) => this.failedRequests.push({ url: r.url(), error: r.failure()?.errorText ?? 'failed' }));
    page.on('request', (r) => this.requests.push(r.url()));
    page.on('response', (r) => {
      if (r.status() >= 400) this.failedRequests.push({ url: r.url(), error: `HTTP ${r.status()}` });
    });
    page.on('dialog', (d) => {
      this.dialogs.push({ type: d.type(), message: d.message() });
      d.dismiss().catch(() => {});
    });
  }

  /// Everything collected so far, as one list of strings (see harness.mjs's Session).
  problems({ allowConsole = [] } = {}) {
    const matches = (patterns, text) => patterns.some((p) => (p instanceof RegExp ? p.test(text) : text.includes(p)));
    return [
      ...this.consoleProblems.filter((c) => !matches(allowConsole, c.text)).map((c) => `console ${c.type}: ${c.text}`),
      ...this.pageErrors.map((e) => `uncaught: ${e.message}`),
      ...this.failedRequests.map((r) => `request failed: ${r.url} (${r.error})`),
      ...this.dialogs.map((d) => `dialog ${d.type}: ${d.message}`),
    ];
  }

  assertClean(options = {}) {
    const list = this.problems(options);
    assert.deepEqual(list, [], `the page had problems:\n  ${list.join('\n  ')}`);
  }

  async goto(url) {
    await this.page.goto(url, { waitUntil: 'load', timeout: TIMEOUTS.navigation });
    return url;
  }

  evaluate(fn, arg, ms = TIMEOUTS.evaluate, what = 'page.evaluate') {
    return withTimeout(this.page.evaluate(fn, arg), ms, what);
  }

  /// Waits until `fn(arg)` is truthy in the page (polled every `polling` ms), bounded.
  async waitFor(fn, arg, { timeout = TIMEOUTS.action, what = 'condition', polling = 50 } = {}) {
    try {
      const handle = await this.page.waitForFunction(fn, { timeout, polling }, arg);
      return await handle.jsonValue();
    } catch (e) {
      throw new Error(`waiting for ${what} (Firefox): ${String(e.message).split('\n')[0]}`);
    }
  }

  async screenshot(name) {
    await mkdir(ARTIFACTS, { recursive: true });
    const file = path.join(ARTIFACTS, `${name}.png`);
    await withTimeout(this.page.screenshot({ path: file }), TIMEOUTS.action, 'screenshot');
    return file;
  }

  async close() {
    await withTimeout(this.context.close(), 10_000, 'context.close').catch(() => {});
  }
}

/// Registers hooks that launch Firefox before the file's tests, close each test's
/// pages after it and the browser at the end. `open(url, { viewport })` gives a fresh
/// context and page.
export function useFirefox({ viewport = { width: 1280, height: 900 } } = {}) {
  const env = {
    browser: null,
    sessions: new Set(),
    async open(url = null, { viewport: vp = viewport } = {}) {
      if (!env.browser) throw new Error('useFirefox: Firefox did not start (see the before hook error)');
      const context = await env.browser.createBrowserContext();
      const page = await context.newPage();
      page.setDefaultTimeout(TIMEOUTS.action);
      page.setDefaultNavigationTimeout(TIMEOUTS.navigation);
      await page.setViewport(vp);
      const s = new FirefoxSession(context, page);
      env.sessions.add(s);
      if (url !== null) await s.goto(url);
      return s;
    },
  };
  before(async () => {
    env.browser = await launchFirefox();
  });
  afterEach(async () => {
    for (const s of env.sessions) await s.close();
    env.sessions.clear();
  });
  after(async () => {
    for (const s of env.sessions) await s.close();
    if (env.browser) await withTimeout(env.browser.close(), 15_000, 'firefox close').catch(() => {});
  });
  return env;
}
