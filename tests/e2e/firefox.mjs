/// Firefox ESR for the end-to-end tests: Debian's `/usr/bin/firefox-esr` driven by
/// puppeteer-core over WebDriver BiDi (never a downloaded browser).
///
/// The e2e files are written against Playwright's page API (harness.mjs). Playwright
/// drives stock Firefox only through a BiDi client newer than Firefox 140 ESR speaks,
/// so here puppeteer's page is wrapped in the part of Playwright's API the files use
/// (`FirefoxBrowser` -> `newContext()` -> `newPage()`): locators with Playwright's
/// selectors (CSS that pierces open shadow roots, `>>` chains, `nth=`, `xpath=`),
/// keyboard and mouse, routes, init scripts and the page events the harness collects.
/// A test that needs what only Chromium has (CDP, downloads, clipboard permissions)
/// says so with `chromiumOnly` from harness.mjs.

import { existsSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

/// Debian's Firefox ESR.
export const FIREFOX = '/usr/bin/firefox-esr';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Loads puppeteer-core from `<repo>/target/e2e-tools` (scripts/e2e.sh installs the
/// pinned version there), else a normal import.
export async function loadPuppeteer(repo) {
  const entry = path.join(repo, 'target', 'e2e-tools', 'node_modules', 'puppeteer-core', 'lib', 'esm', 'puppeteer', 'puppeteer-core.js');
  if (existsSync(entry)) return (await import(pathToFileURL(entry).href)).default;
  try {
    return (await import('puppeteer-core')).default;
  } catch {
    throw new Error('puppeteer-core not found: run scripts/e2e.sh (installs it into target/e2e-tools)');
  }
}

/// Launches headless Firefox ESR (a fresh profile; nothing that reaches the network by
/// itself) and wraps it as a Playwright-like browser.
export async function launchFirefox(repo, { timeout = 30_000 } = {}) {
  if (!existsSync(FIREFOX)) throw new Error(`${FIREFOX} is missing: apt-get install -y firefox-esr (scripts/e2e.sh does)`);
  const puppeteer = await loadPuppeteer(repo);
  const browser = await puppeteer.launch({
    browser: 'firefox',
    protocol: 'webDriverBiDi',
    executablePath: FIREFOX,
    headless: true,
    timeout,
    extraPrefsFirefox: {
      'app.update.enabled': false,
      'browser.safebrowsing.malware.enabled': false,
      'browser.safebrowsing.phishing.enabled': false,
      'browser.shell.checkDefaultBrowser': false,
      'datareporting.policy.dataSubmissionEnabled': false,
      'toolkit.telemetry.enabled': false,
      'network.captive-portal-service.enabled': false,
      'network.connectivity-service.enabled': false,
      // No prompt ever blocks a page: not before unload, not to read the clipboard
      // (Chromium's tests grant that permission; Firefox has this testing pref).
      'dom.disable_beforeunload': true,
      'dom.events.testing.asyncClipboard': true,
    },
  });
  return new FirefoxBrowser(browser);
}

/// A Playwright-like browser over puppeteer's.
class FirefoxBrowser {
  constructor(browser) {
    this.inner = browser;
  }

  async newContext({ viewport = { width: 1280, height: 720 }, reducedMotion } = {}) {
    const context = new FirefoxContext(await this.inner.createBrowserContext(), viewport);
    if (reducedMotion) await context.addInitScript(emulateMedia, { reducedMotion });
    return context;
  }

  close() {
    return this.inner.close();
  }
}

/// A Playwright-like browser context: its pages share init scripts, routes and
/// default timeouts.
class FirefoxContext {
  constructor(context, viewport) {
    this.inner = context;
    this.viewport = viewport;
    this.initScripts = [];
    this.routes = [];
    this.timeouts = { action: 30_000, navigation: 30_000 };
    this.pages = [];
  }

  setDefaultTimeout(ms) {
    this.timeouts.action = ms;
    for (const p of this.pages) p.inner.setDefaultTimeout(ms);
  }

  setDefaultNavigationTimeout(ms) {
    this.timeouts.navigation = ms;
    for (const p of this.pages) p.inner.setDefaultNavigationTimeout(ms);
  }

  /// `fn(arg)` before any script of every later page (and document) runs.
  async addInitScript(fn, arg) {
    this.initScripts.push([fn, arg]);
    for (const p of this.pages) await p.inner.evaluateOnNewDocument(fn, arg);
  }

  /// `handler(route)` for every request whose URL `matcher` (a function of a URL, or a
  /// glob such as `**/x.wasm`) matches.
  async route(matcher, handler) {
    this.routes.push({ matches: urlMatcher(matcher), handler });
    for (const p of this.pages) await p.intercept();
  }

  async newPage() {
    const inner = await this.inner.newPage();
    inner.setDefaultTimeout(this.timeouts.action);
    inner.setDefaultNavigationTimeout(this.timeouts.navigation);
    await inner.setViewport(this.viewport);
    for (const [fn, arg] of this.initScripts) await inner.evaluateOnNewDocument(fn, arg);
    const page = new FirefoxPage(inner, this);
    this.pages.push(page);
    if (this.routes.length) await page.intercept();
    return page;
  }

  /// The clipboard is open to every page (see the prefs above); other permissions are
  /// not emulated.
  async grantPermissions(permissions) {
    const other = permissions.filter((p) => !p.startsWith('clipboard-'));
    if (other.length) throw new Error(`grantPermissions(${other.join(', ')}): Chromium only in these tests`);
  }

  newCDPSession() {
    throw new Error('newCDPSession: Chromium only');
  }

  close() {
    return this.inner.close();
  }
}

/// `matcher` as a predicate of a URL: a function of a URL object, or a glob where `**`
/// is any text and `*` any text without a slash.
function urlMatcher(matcher) {
  if (typeof matcher === 'function') return (href) => matcher(new URL(href));
  if (matcher instanceof RegExp) return (href) => matcher.test(href);
  const re = new RegExp(`^${String(matcher).split('**').map((p) => p.split('*').map((q) => q.replace(/[.+?^${}()|[\]\\]/g, '\\$&')).join('[^/]*')).join('.*')}$`);
  return (href) => re.test(href);
}

/// A Playwright-like route over one intercepted puppeteer request.
class FirefoxRoute {
  constructor(request) {
    this.inner = request;
  }

  request() {
    return { url: () => this.inner.url(), method: () => this.inner.method() };
  }

  continue() {
    return this.inner.continue();
  }

  abort() {
    return this.inner.abort('blockedbyclient');
  }

  fulfill({ status = 200, body = '', contentType, headers = {} } = {}) {
    return this.inner.respond({ status, body, contentType, headers });
  }
}

/// A Playwright-like page.
class FirefoxPage {
  constructor(page, context) {
    this.inner = page;
    this.ctx = context;
    this.ownRoutes = [];
    this.intercepting = false;
    this.keyboard = new FirefoxKeyboard(page.keyboard);
    this.mouse = {
      move: (x, y, o) => page.mouse.move(x, y, o),
      down: (o) => page.mouse.down(o),
      up: (o) => page.mouse.up(o),
      click: (x, y, o) => page.mouse.click(x, y, o),
      wheel: (deltaX, deltaY) => page.mouse.wheel({ deltaX, deltaY }),
    };
  }

  /// Turns request interception on (once) and sends each request through the routes
  /// of the page, then of its context; unrouted requests go on.
  async intercept() {
    if (this.intercepting) return;
    this.intercepting = true;
    await this.inner.setRequestInterception(true);
    this.inner.on('request', (request) => {
      if (request.isInterceptResolutionHandled?.()) return;
      const href = request.url();
      const route = [...this.ownRoutes, ...this.ctx.routes].find((r) => r.matches(href));
      if (!route) {
        request.continue().catch(() => {});
        return;
      }
      Promise.resolve(route.handler(new FirefoxRoute(request))).catch(() => {});
    });
  }

  async route(matcher, handler) {
    this.ownRoutes.push({ matches: urlMatcher(matcher), handler });
    await this.intercept();
  }

  /// Playwright's page events with Playwright's shapes (`console` messages of type
  /// `warning`, not puppeteer's `warn`).
  on(event, fn) {
    if (event === 'console') {
      this.inner.on('console', (m) => fn({
        type: () => (m.type() === 'warn' ? 'warning' : m.type()),
        text: () => m.text(),
        location: () => {
          const l = m.location?.() ?? {};
          return { url: l.url ?? '', lineNumber: l.lineNumber };
        },
      }));
    } else if (event === 'worker') {
      this.inner.on('workercreated', (w) => fn({ url: () => w.url() }));
    } else if (event === 'pageerror') {
      this.inner.on('pageerror', (e) => fn(e instanceof Error ? e : new Error(String(e?.message ?? e))));
    } else {
      this.inner.on(event, fn);
    }
    return this;
  }

  /// `waitUntil: 'commit'` (Playwright's: the response has started, nothing of the page
  /// need have loaded) has no puppeteer twin: the navigation goes on unawaited and this
  /// resolves once the page's URL is the new one.
  async goto(url, { waitUntil = 'load', timeout = this.ctx.timeouts.navigation } = {}) {
    if (waitUntil !== 'commit') return this.inner.goto(url, { waitUntil, timeout });
    let failed = null;
    this.inner.goto(url, { waitUntil: 'load', timeout }).catch((e) => { failed = e; });
    const t0 = Date.now();
    while (this.inner.url() !== url) {
      if (failed) throw failed;
      if (Date.now() - t0 > timeout) throw new Error(`goto(${url}): not committed within ${timeout} ms`);
      await sleep(10);
    }
    return null;
  }

  reload({ waitUntil = 'load', timeout } = {}) {
    return this.inner.reload({ waitUntil, timeout });
  }

  url() {
    return this.inner.url();
  }

  evaluate(fn, arg) {
    return this.inner.evaluate(fn, arg);
  }

  /// Polls `fn(arg)` from here rather than with puppeteer's in-page waiter, which builds
  /// its predicate with `new Function` and so fails under a page's strict CSP.
  async waitForFunction(fn, arg, { timeout = this.ctx.timeouts.action, polling = 'raf' } = {}) {
    const every = polling === 'raf' ? 16 : Number(polling) || 100;
    const t0 = Date.now();
    for (;;) {
      let value;
      try {
        value = await this.inner.evaluate(fn, arg);
      } catch (e) {
        // A navigation in between destroys the context: try again in the new one.
        if (!/context|navigat|destroyed|discarded/i.test(String(e?.message))) throw e;
      }
      if (value) return { jsonValue: async () => value, dispose: async () => {} };
      if (Date.now() - t0 > timeout) throw new Error(`Timeout ${timeout}ms exceeded`);
      await sleep(every);
    }
  }

  waitForTimeout(ms) {
    return sleep(ms);
  }

  setViewportSize({ width, height }) {
    return this.inner.setViewport({ width, height });
  }

  viewportSize() {
    return this.inner.viewport();
  }

  /// Media features for the page's scripts (puppeteer emulates them through CDP only):
  /// `matchMedia` answers as asked, now and in every later document of the page.
  /// Stylesheets' @media rules are not affected.
  async emulateMedia(features = {}) {
    await this.inner.evaluateOnNewDocument(emulateMedia, features);
    await this.inner.evaluate(emulateMedia, features);
  }

  screenshot({ path: file, fullPage = false } = {}) {
    return this.inner.screenshot({ path: file, fullPage });
  }

  locator(selector) {
    return new FirefoxLocator(() => this.inner.mainFrame(), [selector]);
  }

  getByTestId(id) {
    return this.locator(`[data-testid="${id}"]`);
  }

  selectOption(selector, value, opts) {
    return this.locator(selector).selectOption(value, opts);
  }

  click(selector, opts) {
    return this.locator(selector).click(opts);
  }

  mainFrame() {
    return this.inner.mainFrame();
  }

  frames() {
    return this.inner.frames();
  }

  /// The locators inside the iframe `selector` finds.
  frameLocator(selector) {
    const outer = this.locator(selector);
    return {
      locator: (sel) => new FirefoxLocator(async () => {
        const handle = await outer.handle();
        const frame = await handle.contentFrame();
        if (!frame) throw new Error(`frameLocator(${selector}): not an iframe with a document`);
        return frame;
      }, [sel]),
    };
  }

  /// `download` only: puppeteer's BiDi has no download events, so the page's next
  /// `<a download>` click is caught in the page (the file is not saved by Firefox) and
  /// its contents read from the link's URL; `path()` writes them to a temporary file.
  async waitForEvent(event, { timeout = this.ctx.timeouts.action } = {}) {
    if (event !== 'download') throw new Error(`waitForEvent(${event}): not emulated for Firefox`);
    await this.inner.evaluate(() => {
      window.__e2eDownloads = [];
      if (HTMLAnchorElement.prototype.__e2eClick) return;
      const click = HTMLAnchorElement.prototype.click;
      HTMLAnchorElement.prototype.__e2eClick = click;
      HTMLAnchorElement.prototype.click = function () {
        if (!this.hasAttribute('download')) return click.call(this);
        const name = this.download;
        fetch(this.href).then((r) => r.arrayBuffer()).then((b) => {
          window.__e2eDownloads.push({ name, bytes: Array.from(new Uint8Array(b)) });
        });
        return undefined;
      };
    });
    const t0 = Date.now();
    for (;;) {
      const got = await this.inner.evaluate(() => window.__e2eDownloads.shift() ?? null);
      if (got) {
        return {
          suggestedFilename: () => got.name,
          path: async () => {
            const { mkdtemp, writeFile } = await import('node:fs/promises');
            const os = await import('node:os');
            const dir = await mkdtemp(path.join(os.tmpdir(), 'e2e-download-'));
            const file = path.join(dir, got.name || 'download');
            await writeFile(file, Buffer.from(got.bytes));
            return file;
          },
        };
      }
      if (Date.now() - t0 > timeout) throw new Error(`waitForEvent(download): none within ${timeout} ms`);
      await sleep(50);
    }
  }

  close() {
    return this.inner.close();
  }
}

/// In the page: `matchMedia('(prefers-reduced-motion: reduce)')` and
/// `(prefers-color-scheme: ...)` answer as `features` say.
function emulateMedia(features) {
  const wanted = {
    'prefers-reduced-motion': features.reducedMotion,
    'prefers-color-scheme': features.colorScheme,
  };
  const native = window.__e2eNativeMatchMedia ?? window.matchMedia.bind(window);
  window.__e2eNativeMatchMedia = native;
  window.matchMedia = (query) => {
    const m = /^\s*\(\s*(prefers-reduced-motion|prefers-color-scheme)\s*:\s*([a-z-]+)\s*\)\s*$/.exec(query);
    if (!m || wanted[m[1]] === undefined) return native(query);
    const list = native(query);
    return Object.create(list, { matches: { value: wanted[m[1]] === m[2] }, media: { value: query } });
  };
}

/// Playwright's `press('Shift+Tab')` combinations over puppeteer's keyboard.
class FirefoxKeyboard {
  constructor(keyboard) {
    this.inner = keyboard;
  }

  async press(combo, options) {
    const keys = combo === '+' ? ['+'] : combo.split('+');
    const key = keys.pop();
    const mods = keys.map((k) => (k === 'ControlOrMeta' ? 'Control' : k));
    for (const m of mods) await this.inner.down(m);
    // Playwright's name for the space bar; BiDi's is the character.
    await this.inner.press(key === 'Space' ? ' ' : key, options);
    for (const m of mods.reverse()) await this.inner.up(m);
  }

  type(text, options) {
    return this.inner.type(text, options);
  }

  down(key) {
    return this.inner.down(key);
  }

  up(key) {
    return this.inner.up(key);
  }

  insertText(text) {
    return this.inner.sendCharacter(text);
  }
}

/// Every element a Playwright selector chain finds from `root` (run in the page): CSS
/// whose descendant steps cross open shadow roots (as Playwright's CSS engine does),
/// `nth=i`, and `xpath=...` relative to each element found so far.
function findAll(chain, root) {
  const composedDescendants = (scope) => {
    const out = [];
    const walk = (node) => {
      for (const child of node.children ?? []) {
        out.push(child);
        if (child.shadowRoot) walk(child.shadowRoot);
        walk(child);
      }
    };
    if (scope.shadowRoot) walk(scope.shadowRoot);
    walk(scope);
    return out;
  };
  // Splits a CSS selector at its top-level descendant combinators (whitespace outside
  // brackets, parentheses and quotes, and not beside >, + or ~).
  const descendantSteps = (css) => {
    const parts = [];
    let cur = '';
    let depth = 0;
    let quote = null;
    for (let i = 0; i < css.length; i++) {
      const ch = css[i];
      if (quote) {
        cur += ch;
        if (ch === '\\') cur += css[++i] ?? '';
        else if (ch === quote) quote = null;
        continue;
      }
      if (ch === '"' || ch === "'") quote = ch;
      else if (ch === '[' || ch === '(') depth++;
      else if (ch === ']' || ch === ')') depth--;
      if (depth === 0 && /\s/.test(ch)) {
        const before = cur.trimEnd();
        let j = i;
        while (j < css.length && /\s/.test(css[j])) j++;
        const next = css[j];
        if (before === '' || /[>+~]$/.test(before) || next === '>' || next === '+' || next === '~') {
          cur = `${before} `;
          i = j - 1;
          continue;
        }
        parts.push(before);
        cur = '';
        i = j - 1;
        continue;
      }
      cur += ch;
    }
    if (cur.trim()) parts.push(cur.trim());
    return parts;
  };
  const unique = (els) => [...new Set(els)];
  let found = [root];
  let first = true;
  for (const raw of chain.flatMap((s) => s.split(/\s+>>\s+/))) {
    const step = raw.trim();
    if (step.startsWith('nth=')) {
      const n = Number(step.slice(4));
      const el = n < 0 ? found.at(n) : found[n];
      found = el ? [el] : [];
    } else if (step.startsWith('xpath=')) {
      const expr = step.slice(6);
      const out = [];
      for (const scope of found) {
        const r = document.evaluate(expr, scope, null, XPathResult.ORDERED_NODE_SNAPSHOT_TYPE, null);
        for (let i = 0; i < r.snapshotLength; i++) out.push(r.snapshotItem(i));
      }
      found = unique(out);
    } else {
      const css = step.startsWith('css=') ? step.slice(4) : step;
      for (const part of descendantSteps(css)) {
        const out = [];
        for (const scope of found) {
          const pool = first && scope === root ? [root.documentElement ?? root, ...composedDescendants(root)] : composedDescendants(scope);
          for (const el of pool) if (el.matches?.(part)) out.push(el);
        }
        found = unique(out);
        first = false;
      }
    }
    first = false;
  }
  return found.filter((el) => el !== root);
}

/// A Playwright-like locator: a selector chain resolved again at each use, waiting for
/// what an action needs (attached, visible, enabled) up to the page's default timeout.
class FirefoxLocator {
  constructor(frame, chain, timeout = 15_000) {
    this.frame = frame;
    this.chain = chain;
    this.timeout = timeout;
  }

  locator(selector) {
    return new FirefoxLocator(this.frame, [...this.chain, selector], this.timeout);
  }

  getByTestId(id) {
    return this.locator(`[data-testid="${id}"]`);
  }

  first() {
    return this.locator('nth=0');
  }

  last() {
    return this.locator('nth=-1');
  }

  nth(i) {
    return this.locator(`nth=${i}`);
  }

  async count() {
    const frame = await this.frame();
    return frame.evaluate(`(${findAll})(${JSON.stringify(this.chain)}, document).length`);
  }

  /// The first element found now, or null.
  async #now() {
    const frame = await this.frame();
    const h = await frame.evaluateHandle(`(${findAll})(${JSON.stringify(this.chain)}, document)[0] ?? null`);
    const el = h.asElement();
    if (!el) await h.dispose();
    return el;
  }

  /// The first element, waiting until one is attached (and `visible` / `enabled` when
  /// asked) or the time is up.
  async handle({ visible = false, enabled = false, timeout = this.timeout } = {}) {
    const t0 = Date.now();
    for (;;) {
      const el = await this.#now();
      if (el) {
        const ok = await el.evaluate((e, [wantVisible, wantEnabled]) => {
          const r = e.getBoundingClientRect();
          const style = getComputedStyle(e);
          const shown = r.width > 0 && r.height > 0 && style.visibility !== 'hidden';
          return (!wantVisible || shown) && (!wantEnabled || !e.disabled);
        }, [visible, enabled]);
        if (ok) return el;
        await el.dispose();
      }
      if (Date.now() - t0 > timeout) {
        throw new Error(`locator(${this.chain.join(' >> ')}): no ${visible ? 'visible ' : ''}${enabled ? 'enabled ' : ''}element within ${timeout} ms`);
      }
      await sleep(50);
    }
  }

  async #with(fn, opts) {
    const el = await this.handle(opts);
    try {
      return await fn(el);
    } finally {
      await el.dispose().catch(() => {});
    }
  }

  async click({ timeout, position, force = false } = {}) {
    return this.#with(async (el) => {
      await el.evaluate((e) => e.scrollIntoView({ block: 'center', inline: 'center' }));
      if (position) {
        const box = await el.boundingBox();
        const frame = await this.frame();
        await frame.page().mouse.click(box.x + position.x, box.y + position.y);
      } else {
        await el.click();
      }
    }, { visible: !force, enabled: !force, timeout });
  }

  focus(opts) {
    return this.#with((el) => el.focus(), opts);
  }

  scrollIntoViewIfNeeded(opts) {
    return this.#with((el) => el.evaluate((e) => {
      const r = e.getBoundingClientRect();
      if (r.top < 0 || r.left < 0 || r.bottom > innerHeight || r.right > innerWidth) e.scrollIntoView({ block: 'center', inline: 'center' });
    }), opts);
  }

  selectOption(value, opts) {
    return this.#with((el) => el.evaluate((e, v) => {
      const wanted = (Array.isArray(v) ? v : [v]).map((x) => (typeof x === 'object' && x !== null ? x : { value: String(x) }));
      const chosen = [];
      for (const o of e.options) {
        o.selected = wanted.some((w) => (w.value !== undefined && o.value === w.value) || (w.label !== undefined && o.label === w.label) || (w.index !== undefined && o.index === w.index));
        if (o.selected) chosen.push(o.value);
      }
      if (!chosen.length) {
        // Playwright also matches a plain string against the labels.
        for (const o of e.options) if (wanted.some((w) => o.label === w.value)) { o.selected = true; chosen.push(o.value); }
      }
      if (!chosen.length) throw new Error(`selectOption: no option ${JSON.stringify(v)}`);
      e.dispatchEvent(new Event('input', { bubbles: true }));
      e.dispatchEvent(new Event('change', { bubbles: true }));
      return chosen;
    }, value), { visible: true, enabled: true, ...opts });
  }

  fill(text, opts) {
    return this.#with((el) => el.evaluate((e, t) => {
      e.focus();
      if (e.isContentEditable) e.textContent = t;
      else e.value = t;
      e.dispatchEvent(new Event('input', { bubbles: true }));
    }, String(text)), { visible: true, enabled: true, ...opts });
  }

  dispatchEvent(type, init = {}, opts) {
    return this.#with((el) => el.evaluate((e, [t, i]) => {
      const mouse = /^(click|dblclick|mouse|contextmenu)/.test(t);
      const pointer = /^pointer/.test(t);
      const key = /^key/.test(t);
      const focus = /^(focus|blur)/.test(t);
      const o = { bubbles: true, cancelable: true, composed: true, ...i };
      const ev = pointer ? new PointerEvent(t, o) : mouse ? new MouseEvent(t, o) : key ? new KeyboardEvent(t, o) : focus ? new FocusEvent(t, o) : new Event(t, o);
      e.dispatchEvent(ev);
    }, [type, init]), opts);
  }

  getAttribute(name, opts) {
    return this.#with((el) => el.evaluate((e, n) => e.getAttribute(n), name), opts);
  }

  textContent(opts) {
    return this.#with((el) => el.evaluate((e) => e.textContent), opts);
  }

  innerText(opts) {
    return this.#with((el) => el.evaluate((e) => e.innerText), opts);
  }

  inputValue(opts) {
    return this.#with((el) => el.evaluate((e) => e.value), opts);
  }

  evaluate(fn, arg, opts) {
    return this.#with((el) => el.evaluate(fn, arg), opts);
  }

  boundingBox(opts) {
    return this.#with((el) => el.boundingBox(), opts);
  }

  screenshot({ path: file, ...opts } = {}) {
    return this.#with((el) => el.screenshot({ path: file }), opts);
  }

  async isVisible() {
    const el = await this.#now();
    if (!el) return false;
    try {
      return await el.evaluate((e) => {
        const r = e.getBoundingClientRect();
        return r.width > 0 && r.height > 0 && getComputedStyle(e).visibility !== 'hidden';
      });
    } finally {
      await el.dispose().catch(() => {});
    }
  }

  async isHidden() {
    return !(await this.isVisible());
  }

  isDisabled(opts) {
    return this.#with((el) => el.evaluate((e) => !!e.disabled), opts);
  }

  async waitFor({ state = 'visible', timeout = this.timeout } = {}) {
    const t0 = Date.now();
    for (;;) {
      const attached = (await this.count()) > 0;
      const visible = attached && (await this.isVisible());
      const done = { attached, detached: !attached, visible, hidden: !visible }[state];
      if (done) return;
      if (Date.now() - t0 > timeout) throw new Error(`locator(${this.chain.join(' >> ')}).waitFor(${state}): not within ${timeout} ms`);
      await sleep(50);
    }
  }
}
