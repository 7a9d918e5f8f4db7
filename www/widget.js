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
// matrix-game engine demo with `game` = rps | biased-rps | matching-pennies and
// `policy`).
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

import { loadWasm, acquirePool, releasePool } from './runtime.js';
import { Playground, PANELS } from './playground.js';

const STYLES = ['playground.css', 'controls.css', 'insight.css', 'matrix-view.css', 'why.css'].map((f) => new URL(f, import.meta.url).href);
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
  static observedAttributes = ['case', 'p1', 'p2', 'seed', 'setup', 'autoplay', 'controls', 'show', 'speed', 'width', 'height', 'mode', 'game', 'policy'];

  /** @type {Playground | null} */
  #pg = null;
  /** @type {import('./matrix-widget.js').MatrixWidget | null} */
  #matrix = null;
  /** @type {Promise<void> | null} */
  #starting = null;
  #generation = 0;
  /** @type {import('./pool.js').Pool | null} */
  #pool = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    for (const href of STYLES) {
      const link = document.createElement('link');
      link.rel = 'stylesheet';
      link.href = href;
      root.append(link);
    }
    this.body = document.createElement('div');
    this.body.className = 'widget playground';
    root.append(this.body);
  }

  connectedCallback() {
    const gen = ++this.#generation;
    this.#starting = this.#start(gen).catch((err) => this.#fail(err));
  }

  disconnectedCallback() {
    this.#generation += 1; // a start still loading will not go on
    this.#stop();
  }

  async #start(gen) {
    const { wasm } = await loadWasm();
    if (gen !== this.#generation) return;
    const pool = await acquirePool();
    if (gen !== this.#generation) {
      releasePool();
      return;
    }
    this.#pool = pool;
    if (this.getAttribute('mode') === 'matrix') {
      const { MatrixWidget } = await import('./matrix-widget.js');
      if (gen !== this.#generation) return;
      this.#matrix = new MatrixWidget(this.body, { wasm, pool, host: this });
      return;
    }
    const container = document.createElement('div');
    this.body.replaceChildren(container);
    this.#pg = new Playground(container, {
      wasm,
      pool,
      setup: setupFromAttributes((k) => this.getAttribute(k)),
      keyTarget: this,
      on: Object.fromEntries(EVENTS.map((type) => [type, (detail) => {
        this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
      }])),
    });
    this.#layout();
    this.#speed();
    if (this.hasAttribute('autoplay')) this.#pg.session.play();
  }

  #stop() {
    this.#pg?.destroy();
    this.#pg = null;
    this.#matrix?.destroy();
    this.#matrix = null;
    this.body.replaceChildren();
    if (this.#pool) {
      this.#pool = null;
      releasePool();
    }
  }

  #fail(err) {
    const p = document.createElement('p');
    p.className = 'banner error';
    p.setAttribute('role', 'alert');
    p.textContent = `smcts-dogfight could not start: ${err?.message ?? err}`;
    this.body.replaceChildren(p);
  }

  attributeChangedCallback(name, old, value) {
    if (old === value || !this.isConnected || !this.#starting) return;
    if (name === 'mode' || ((name === 'game' || name === 'policy') && this.#matrix)) {
      this.#restart();
      return;
    }
    if (!this.#pg) return;
    switch (name) {
      case 'case': case 'p1': case 'p2': case 'seed': case 'setup': {
        const session = this.#pg.session;
        const playing = session.isPlaying;
        session.applySetupString(setupFromAttributes((k) => this.getAttribute(k)));
        if (playing || this.hasAttribute('autoplay')) session.play();
        break;
      }
      case 'autoplay':
        if (value !== null) this.#pg.session.play();
        else this.#pg.session.pause();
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
    this.#pg.session.speed = Number.isFinite(v) && v > 0 ? Math.min(16, Math.max(0.25, v)) : 1;
  }

  /** Resolves when the widget is up (wasm loaded, workers started). */
  get ready() {
    return (this.#starting ?? Promise.resolve()).then(() => this.#pool?.ready);
  }

  /** Starts (or resumes) the engagement. */
  play() { this.#pg?.session.play(); }

  /** Pauses it. */
  pause() { this.#pg?.session.pause(); }

  /** Back to the start. */
  reset() { this.#pg?.session.reset(); }

  /** Runs a study of `n` games of the widget's setup (or its study panel's choice). */
  async runStudy(n) {
    await this.ready;
    return this.#pg ? this.#pg.session.study.run(n) : null;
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
