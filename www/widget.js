// @ts-check
// <smcts-dogfight>: a live engagement for course pages, one script tag and one element.
//
//   <script type="module" src="https://…/www/widget.js"></script>
//   <smcts-dogfight case="II" seed="3" autoplay controls="minimal" show="arena,insight"></smcts-dogfight>
//
// Attributes (all optional, all live): `case` (I-IV), `p1` / `p2` (tactics, e.g.
// "smcts-m:policy=rm,iterations=500"), `seed`, `setup` (the playground's URL-hash
// string, e.g. "p1=mg3&p2=mg&seed=7&roll2=22.5"; `case`, `p1`, `p2`, `seed` override
// it), `autoplay`, `controls` (none | minimal | full), `show` (comma list of arena,
// insight, study, setup, about; default "arena"), `speed` (0.5-16), `width` / `height`
// (positive CSS lengths up to a few screens, see MAX_LENGTH; responsive by default), `mode` ("dogfight", or "matrix" for the
// matrix-game engine demo with `game` = a key of the core's matrixPresets(), `policy`
// and `seed`; its link opens the playground's matrix tab on the same game); or "goofspiel": the student plays Goofspiel against the search, with
// `cards` (default 5, at most 5), `returns` ("pd" points, default, or "wl") and `p2`
// (the computer's search tactic, a game search within a turn's budget; defaults and
// limits are the core's `goofspielWidget`) and `seed`).
// API: play(), pause(), reset(), runStudy(n) -> Promise<{ config, summary, results }>,
// `setup` (getter: the setup string), `session` (the playground's session.js, for
// scripts); events `outcome`, `decision`, `studyprogress`, `studydone`, `error`
// (CustomEvents with `detail`, bubbling out of the shadow root). The element is a thin
// shell: attributes become session calls and Playground.layout; it never reaches into
// the playground's markup.
//
// Everything lives in a shadow root; attribute text only ever reaches the page as
// parsed values or textContent, never as markup or code. The wasm and the worker
// pool are shared by every widget on the page (runtime.js).
//
// On a course page: the playground's markup shows at once, taking the room the live
// widget will (loading.js), so the page does not jump when the engine arrives; an
// `autoplay` widget plays only while it is on screen (an IntersectionObserver) and
// pauses when scrolled away, resuming when it comes back unless the reader paused it;
// "Open in the playground" links to index.html next to widget.js with the setup.

import { PANELS, applyLayout } from './dogfight/layout.js';
import { showLoading } from './dogfight/loading.js';
import { playgroundLink } from './shared/links.js';
import { nameLandmarks } from './dogfight/views/look-view.js';
import { reducedMotion, INSTANT_SPEED } from './shared/motion.js';

// The engine (runtime.js, the wasm's glue) and the playground's views are most of the
// widget's code: they are fetched alongside, not before, what the element needs to
// show its loading view.
const runtimeLoading = import('./engine/runtime.js');
/** The modes that are not a dogfight: no playground markup while they load. */
const NON_DOGFIGHT = new Set(['matrix', 'goofspiel']);
const viewsLoading = import('./dogfight/playground.js');
/** runtime.js, once loaded (a widget that holds the pool has it). */
/** @type {typeof import('./engine/runtime.js') | null} */
let runtime = null;

const STYLES = ['playground.css', 'board.css', 'controls.css', 'insight.css', 'tree-view.css', 'matrix-view.css', 'matrix-lab.css', 'goofspiel.css', 'timeline.css', 'look.css', 'play.css', 'embed.css', 'why.css'].map((f) => new URL(`styles/${f}`, import.meta.url).href);

/**
 * The widget's stylesheets, fetched once and adopted by every widget's shadow root. A
 * constructed sheet applies the moment it is adopted, so a widget shows nothing until
 * they are in and is then styled, at its final size, from its first frame (linked
 * sheets would arrive after the markup, and the widget would grow when they did). Null
 * where constructable sheets are missing or a stylesheet cannot be fetched: the shadow
 * roots then link them.
 * @returns {Promise<CSSStyleSheet[] | null>}
 */
async function loadSheets() {
  if (typeof CSSStyleSheet !== 'function' || typeof CSSStyleSheet.prototype.replace !== 'function' || !('adoptedStyleSheets' in ShadowRoot.prototype)) return null;
  try {
    return await Promise.all(STYLES.map(async (href) => {
      const res = await fetch(href);
      if (!res.ok) throw new Error(`${href}: HTTP ${res.status}`);
      const sheet = new CSSStyleSheet({ baseURL: href });
      await sheet.replace(await res.text());
      return sheet;
    }));
  } catch {
    return null;
  }
}
// Not awaited at the top level (bundlers targeting ES2020 refuse top-level await): the
// element is defined at once, and each widget waits for the sheets before it shows.
const sheetsLoading = loadSheets();
const CONTROLS = ['none', 'minimal', 'full'];
/** The session's events a page hears from the element. */
const EVENTS = ['outcome', 'decision', 'studyprogress', 'studydone', 'error'];
const CSS_LENGTH = /^(\d+(?:\.\d*)?|\.\d+)(px|em|rem|%|vw|vh|ch)?$/;
/** The largest length of each unit: a widget is at most a few screens big, whatever
 * an attribute says (about 4000 px: 250 em at 16 px). */
const MAX_LENGTH = { px: 4000, em: 250, rem: 250, ch: 500, '%': 100, vw: 100, vh: 100 };

/** A CSS length from an attribute (a bare number is pixels): positive, at most
 * MAX_LENGTH of its unit; '' (the responsive default) when absent, zero or bad. */
function cssLength(v) {
  const m = CSS_LENGTH.exec((v ?? '').trim());
  if (!m) return '';
  const unit = m[2] ?? 'px';
  const x = Math.min(Number(m[1]), MAX_LENGTH[unit]);
  return x > 0 ? `${x}${unit}` : '';
}

/** The setup string a widget's attributes describe (the URL-hash syntax). */
export function setupFromAttributes(get) {
  const params = new URLSearchParams((get('setup') ?? '').replace(/^#/, ''));
  if (get('case') !== null) {
    // A case fixes the tactics and aircraft; only explicit p1/p2 override them.
    for (const k of ['p1', 'p2', 'v1', 'roll1', 'bank1', 'v2', 'roll2', 'bank2']) params.delete(k);
    params.set('case', get('case').trim().toUpperCase());
  }
  for (const k of ['p1', 'p2', 'seed']) {
    const v = get(k);
    if (v !== null) params.set(k, v.trim());
  }
  return params.toString();
}

/** Which panels and controls to show, from the attributes (unknown words ignored). */
export function layoutFromAttributes(get) {
  const controls = CONTROLS.includes((get('controls') ?? '').trim()) ? get('controls').trim() : 'minimal';
  const words = (get('show') ?? 'arena').split(/[\s,]+/).map((w) => w.trim().toLowerCase()).filter(Boolean);
  const show = new Set(words.filter((w) => PANELS.includes(w)));
  if (!show.size) show.add('arena');
  if (controls === 'full') show.add('setup');
  return { controls, show };
}

export class SmctsDogfightElement extends HTMLElement {
  static observedAttributes = ['case', 'p1', 'p2', 'seed', 'setup', 'autoplay', 'controls', 'show', 'speed', 'width', 'height', 'mode', 'game', 'policy', 'cards', 'returns'];

  /** @type {import('./dogfight/playground.js').Playground | null} */
  #pg = null;
  /** The matrix or Goofspiel mode, when the widget is in one. */
  /** @type {import('./matrix/matrix-widget.js').MatrixWidget | import('./goofspiel/goofspiel-widget.js').GoofspielWidget | null} */
  #modeWidget = null;
  /** @type {Promise<void> | null} */
  #starting = null;
  #generation = 0;
  /** @type {import('./engine/pool.js').Pool | null} */
  #pool = null;
  /** @type {IntersectionObserver | null} */
  #observer = null;
  /** On screen (true until an observer says otherwise, where there is none). */
  #visible = true;
  /** Play when next on screen: autoplay not yet begun, or paused by scrolling away. */
  #playOnView = false;
  /** @type {HTMLAnchorElement} */
  #link;

  constructor() {
    super();
    this.#reserve();
    const root = this.attachShadow({ mode: 'open' });
    this.body = document.createElement('div');
    this.body.className = 'widget playground';
    root.append(this.body);
    const foot = document.createElement('p');
    foot.className = 'widget-foot';
    this.#link = document.createElement('a');
    this.#link.dataset.testid = 'open-in-playground';
    this.#link.target = '_blank';
    this.#link.rel = 'noopener';
    this.#link.textContent = 'Open in the playground';
    foot.append(this.#link);
    this.foot = foot;
  }

  /** The page's own inline values of what #reserve sets, restored by #unreserve. */
  /** @type {Record<string, string> | null} */
  #reserved = null;

  /** The room the page gave the element before it was defined (a `:not(:defined)`
   * rule, see docs/embedding.md), held until the widget shows its own styled markup.
   * Read while upgrading, when `:not(:defined)` still matches; held as the outer
   * height of a block (an unstyled custom element is inline, and its padding may have
   * been the room). */
  #reserve() {
    if (!this.isConnected) return;
    const height = this.getBoundingClientRect().height;
    if (!(height > 0)) return;
    const st = this.style;
    this.#reserved = { display: st.display, boxSizing: st.boxSizing, minHeight: st.minHeight };
    // CSSOM, not a style attribute, so a strict CSP (no inline styles) is fine.
    st.display = 'block';
    st.boxSizing = 'border-box';
    st.minHeight = `${height}px`;
  }

  /** The widget shows its own markup now: the page's room is no longer needed. */
  #unreserve() {
    if (!this.#reserved) return;
    Object.assign(this.style, this.#reserved);
    this.#reserved = null;
  }

  /** Adopts the stylesheets (or links them), once. */
  #styled = false;
  #style(/** @type {CSSStyleSheet[] | null} */ sheets) {
    if (this.#styled) return;
    this.#styled = true;
    const root = /** @type {ShadowRoot} */ (this.shadowRoot);
    if (sheets) {
      root.adoptedStyleSheets = sheets;
      return;
    }
    for (const href of STYLES) {
      const link = document.createElement('link');
      link.rel = 'stylesheet';
      link.href = href;
      root.prepend(link);
    }
  }

  connectedCallback() {
    // The wasm's download starts with the first widget on the page (not with the
    // script, which a site may put on every page), alongside its stylesheets.
    runtimeLoading.then((rt) => rt.loadWasm()).catch(() => {}); // #start reports a failure
    const gen = ++this.#generation;
    this.#observe();
    this.#starting = this.#start(gen).catch((err) => this.#fail(err));
  }

  disconnectedCallback() {
    this.#generation += 1; // a start still loading will not go on
    this.#observer?.disconnect();
    this.#observer = null;
    this.#stop();
  }

  /** Plays while on screen: pauses when the widget leaves the viewport, and plays
   * again when it comes back if it was playing then (or is to autoplay). */
  #observe() {
    if (this.#observer || typeof IntersectionObserver !== 'function') return;
    this.#visible = false;
    this.#observer = new IntersectionObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (!entry) return;
      this.#visible = entry.isIntersecting;
      const session = this.#pg?.session;
      if (!session) return;
      if (!this.#visible && session.isPlaying) {
        this.#playOnView = true;
        session.pause();
      } else if (this.#visible && this.#playOnView) {
        this.#playOnView = false;
        session.play();
      }
    });
    this.#observer.observe(this);
  }

  /** Plays now if on screen, else as soon as it is. */
  #play() {
    if (!this.#pg) return;
    if (this.#visible) this.#pg.session.play();
    else this.#playOnView = true;
  }

  /** The placeholder of a dogfight widget while the engine loads: the playground's
   * markup with the widget's layout (the same room as the live one). */
  #showLoading() {
    const container = document.createElement('div');
    const view = showLoading(container);
    this.body.replaceChildren(container, this.foot);
    this.#link.href = playgroundLink(setupFromAttributes((k) => this.getAttribute(k)), import.meta.url);
    applyLayout(container, { ...layoutFromAttributes((k) => this.getAttribute(k)), arenaHeight: cssLength(this.getAttribute('height')) });
    this.style.width = cssLength(this.getAttribute('width'));
    return view;
  }

  async #start(gen) {
    this.#style(await sheetsLoading);
    if (gen !== this.#generation) return;
    if (!NON_DOGFIGHT.has(this.getAttribute('mode') ?? '')) {
      const loading = this.#showLoading();
      runtimeLoading.then((rt) => rt.engineSize()).then((bytes) => loading.size(bytes), () => {});
      this.#unreserve();
    }
    const [rt, { Playground }] = await Promise.all([runtimeLoading, viewsLoading]);
    runtime = rt;
    if (gen !== this.#generation) return;
    const { wasm } = await rt.loadWasm();
    if (gen !== this.#generation) return;
    const pool = await rt.acquirePool();
    if (gen !== this.#generation) {
      rt.releasePool();
      return;
    }
    this.#pool = pool;
    if (this.getAttribute('mode') === 'matrix') {
      const { MatrixWidget } = await import('./matrix/matrix-widget.js');
      if (gen !== this.#generation) return;
      this.#modeWidget = new MatrixWidget(this.body, {
        wasm,
        pool,
        host: this,
        // The playground's matrix tab with this game, its policy, budget and seed.
        onHash: (hash) => { this.#link.href = playgroundLink(hash, import.meta.url); },
      });
      this.body.append(this.foot);
      this.#unreserve();
      return;
    }
    if (this.getAttribute('mode') === 'goofspiel') {
      const { GoofspielWidget } = await import('./goofspiel/goofspiel-widget.js');
      if (gen !== this.#generation) return;
      this.#modeWidget = new GoofspielWidget(this.body, { wasm, pool, host: this });
      this.#unreserve();
      return;
    }
    const container = document.createElement('div');
    this.body.replaceChildren(container, this.foot);
    this.#pg = new Playground(container, {
      wasm,
      pool,
      setup: setupFromAttributes((k) => this.getAttribute(k)),
      keyTarget: this,
      on: {
        ...Object.fromEntries(EVENTS.map((type) => [type, (detail) => {
          this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
        }])),
        setupchange: ({ text }) => { this.#link.href = playgroundLink(text, import.meta.url); },
      },
    });
    // Several widgets on a page: each one's landmarks carry its own label.
    nameLandmarks(container, this.getAttribute('aria-label') || this.#pg.session.model.describeSetup(this.#pg.session.setup));
    this.#layout();
    this.#speed();
    if (this.hasAttribute('autoplay')) this.#play();
  }

  #stop() {
    this.#pg?.destroy();
    this.#pg = null;
    this.#modeWidget?.destroy();
    this.#modeWidget = null;
    this.body.replaceChildren();
    if (this.#pool) {
      this.#pool = null;
      runtime?.releasePool();
    }
  }

  #fail(err) {
    this.#unreserve();
    const p = document.createElement('p');
    p.className = 'banner error';
    p.setAttribute('role', 'alert');
    p.textContent = `smcts-dogfight could not start: ${err?.message ?? err}`;
    this.body.replaceChildren(p);
  }

  attributeChangedCallback(name, old, value) {
    if (old === value || !this.isConnected || !this.#starting) return;
    if (name === 'mode' || (['game', 'policy', 'cards', 'returns', 'p2', 'seed'].includes(name) && this.#modeWidget)) {
      this.#restart();
      return;
    }
    if (!this.#pg) return;
    switch (name) {
      case 'case': case 'p1': case 'p2': case 'seed': case 'setup': {
        const session = this.#pg.session;
        const playing = session.isPlaying;
        session.applySetupString(setupFromAttributes((k) => this.getAttribute(k)));
        if (playing || this.hasAttribute('autoplay')) this.#play();
        break;
      }
      case 'autoplay':
        if (value !== null) this.#play();
        else {
          this.#playOnView = false;
          this.#pg.session.pause();
        }
        break;
      case 'speed':
        this.#speed();
        break;
      default:
        this.#layout();
    }
  }

  #restart() {
    this.#stop();
    const gen = ++this.#generation;
    this.#starting = this.#start(gen).catch((err) => this.#fail(err));
  }

  #layout() {
    if (!this.#pg) return;
    const { controls, show } = layoutFromAttributes((k) => this.getAttribute(k));
    this.#pg.layout({ controls, show, arenaHeight: cssLength(this.getAttribute('height')) });
    this.body.dataset.controls = controls;
    this.body.dataset.show = [...show].join(' ');
    // CSSOM, not a style attribute, so a strict CSP (no inline styles) is fine.
    this.style.width = cssLength(this.getAttribute('width'));
  }

  #speed() {
    if (!this.#pg) return;
    const v = Number(this.getAttribute('speed'));
    // Reduced motion: no animation, whatever the attribute asks (motion.js).
    this.#pg.session.speed = reducedMotion() ? INSTANT_SPEED : Number.isFinite(v) && v > 0 ? Math.min(16, Math.max(0.25, v)) : 1;
  }

  /** Resolves when the widget is up (wasm loaded, workers started). */
  get ready() {
    return (this.#starting ?? Promise.resolve()).then(() => this.#pool?.ready);
  }

  /** Starts (or resumes) the engagement. */
  play() { this.#pg?.session.play(); }

  /** Pauses it (and it stays paused when scrolled away and back). */
  pause() {
    this.#playOnView = false;
    this.#pg?.session.pause();
  }

  /** Back to the start. */
  reset() { this.#pg?.session.reset(); }

  /** Runs a study of `n` games of the widget's setup (or its study panel's choice); a
   * script's call runs a long study without the panel's question. */
  async runStudy(n) {
    await this.ready;
    return this.#pg ? this.#pg.session.study.run(n, { ask: false }) : null;
  }

  /** The current setup as a setup string (the playground's URL-hash syntax). */
  get setup() {
    return this.#pg?.session.setupString() ?? setupFromAttributes((k) => this.getAttribute(k));
  }

  /** The session inside (session.js: the engagement, studies, replays; for scripts and tests). */
  get session() {
    return this.#pg?.session ?? null;
  }

  /** The playground inside (its views; for scripts and tests). */
  get playground() {
    return this.#pg;
  }
}

if (!customElements.get('smcts-dogfight')) customElements.define('smcts-dogfight', SmctsDogfightElement);
