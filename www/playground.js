// One playground: the arena, the setup form, the insight panel, the study view and
// human play, inside a container element (the page's <main>, or a widget's shadow
// root). Every decision and every study game runs in the workers of a pool (pool.js);
// the main thread only steps the engagement (cheap physics), draws and merges the
// workers' root statistics. The page (app.js) and the widget (widget.js) are thin
// shells around this class.

import { Cancelled, mixSeed } from './pool.js';
import { Arena } from './arena.js';
import { decodeHash, encodeHash, toEngagementConfig, toStudyConfig, cloneSetup, describeSetup, DEFAULT_SETUP } from './setup.js';
import { renderControls } from './controls.js';
import { renderInsight } from './insight.js';
import { drawOutcomeBars } from './charts.js';
import { canvasToPNG } from './canvas.js';
import { downloadBlob } from './download.js';
import { playgroundFragment } from './markup.js';

const MANEUVERS = ['left', 'hold', 'right'];
const STRIDE = 9;
const CLAIMS = {
  I: 'The paper (Table 3, Fig. 2): similar win rates for both aircraft.',
  II: 'The paper: aircraft 2\'s wins mostly become draws; aircraft 1 wins slightly less than in Case I.',
  III: 'The paper: aircraft 1 wins about 70 %.',
  IV: 'The paper: aircraft 1 turns most of its losses into draws despite the slower roll.',
};
const HISTORY = 6; // studies kept side by side in the chart
/** Rows of the games table at a time: a study of 100,000 games as rows would be
 * 700,000 DOM nodes. */
const PAGE_ROWS = 100;
/** Least time between two redraws of the study's progress line, ms. */
const PROGRESS_MS = 100;
const count = (n) => n.toLocaleString('en');
let instances = 0;

/** Text of an outcome for the status line and the arena's banner. */
function outcomeText(outcome, time, kGame) {
  switch (outcome) {
    case 'win1': return `Blue wins at ${time.toFixed(2)} s`;
    case 'win2': return `Red wins at ${time.toFixed(2)} s`;
    case 'draw': return `Draw: no win in ${kGame} maneuvers`;
    default: return null;
  }
}

const pct = (x) => `${(100 * x).toFixed(1)} %`;

export class Playground {
  /**
   * @param {HTMLElement} container where the playground's markup goes
   * @param {object} o
   * @param {object} o.wasm the initialised wasm module
   * @param {import('./pool.js').Pool} o.pool the worker pool (may be shared)
   * @param {string} [o.setup] a setup string (the URL-hash syntax)
   * @param {(type: string, detail: object) => void} [o.emit] events: outcome, decision,
   *   studyprogress, studydone, setupchange, error
   * @param {EventTarget} [o.keyTarget] where keyboard shortcuts are heard
   * @param {boolean} [o.globalKeys] shortcuts without focus inside (the page: true)
   */
  constructor(container, { wasm, pool, setup = '', emit, keyTarget, globalKeys = false } = {}) {
    this.wasm = wasm;
    this.pool = pool;
    this.emit = emit ?? (() => {});
    this.uid = `pg${++instances}`;
    this.groups = { game: `${this.uid}:game`, study: `${this.uid}:study`, replay: `${this.uid}:replay` };
    this.container = container;
    this.globalKeys = globalKeys;
    this.keyTarget = keyTarget ?? container;
    this.abort = new AbortController();
    this.destroyed = false;
    this.timers = new Set();
    this.rafs = new Set();
    Object.assign(this, {
      setup: cloneSetup(DEFAULT_SETUP),
      hashErrors: [],
      engagement: null,
      config: null,
      frames: new Float64Array(0),
      moves: [],
      token: 0, // bumps on every reset: work for an older engagement is dropped
      playing: false,
      current: null, // the decision cycle in flight
      shownT: 0,
      speed: 1,
      lastDecision: [null, null],
      human: { side: 0, mode: 'turn', pending: null, choice: null, deadline: null, preset: null },
      score: { you: 0, ai: 0, draws: 0 },
      replayed: null,
      studyRunning: null,
      lastStudy: null,
      history: [],
      searchWorkers: undefined,
      animating: false,
    });

    container.append(playgroundFragment(container.ownerDocument));
    this.$ = (id) => container.querySelector(`#${id}`);
    this.arena = new Arena(this.$('arena'), { onStartChange: (p, s) => this.#onStartChange(p, s) });
    this.insight = renderInsight(this.$('insight'));
    this.#fillWorkers();
    const first = decodeHash(setup);
    this.controls = renderControls(this.$('controls'), first.setup, { onChange: (s) => this.setSetup(s) });
    this.applySetupString(setup);
    this.#wire();
  }

  // ------------------------------------------------------------ setup

  #showErrors(errors, title = 'Some of the setup could not be used (defaults kept for these):') {
    const box = this.$('hash-error');
    box.replaceChildren();
    if (!errors.length) {
      box.hidden = true;
      return;
    }
    const head = document.createElement('strong');
    head.textContent = title;
    const list = document.createElement('ul');
    for (const e of errors) {
      const li = document.createElement('li');
      li.textContent = e.message;
      li.dataset.key = e.key;
      list.append(li);
    }
    box.append(head, list);
    box.hidden = false;
  }

  /** The core's verdict on a whole setup, as everything that will use it asks: the
   * tactics, the engagement and a study of it. Its refusal (a message naming the
   * field), or null. */
  #coreRefusal(setup) {
    try {
      for (const p of ['p1', 'p2']) {
        try {
          this.wasm.checkTactic(setup[p]);
        } catch (e) {
          throw new Error(`${p}: ${e.message}`);
        }
      }
      new this.wasm.Engagement(toEngagementConfig(setup)).free();
      this.wasm.runGames(toStudyConfig(setup, 1), 0, 0); // validates, plays nothing
      return null;
    } catch (e) {
      return String(e?.message ?? e);
    }
  }

  /** Applies a setup string (URL-hash syntax); bad parts are reported and skipped,
   * those the page reads and those the core refuses alike. */
  applySetupString(text) {
    const { setup, errors } = decodeHash(text ?? '', { check: (s) => this.#coreRefusal(s) });
    this.hashErrors = errors;
    this.setup = setup;
    this.#showErrors(this.hashErrors);
    this.controls.update(this.setup);
    this.#setupChanged();
    this.newEngagement();
    return this.hashErrors;
  }

  /** The current setup as a setup string. */
  setupString() {
    return encodeHash(this.setup);
  }

  /** Replaces the setup (from the form or a caller); a reset follows. */
  setSetup(setup) {
    const why = this.#coreRefusal(setup);
    if (why !== null) {
      this.#showErrors([{ key: 'setup', value: '', message: why }], 'This setup cannot be used:');
      return false;
    }
    this.setup = setup;
    this.hashErrors = [];
    this.#showErrors([]);
    this.#setupChanged();
    this.newEngagement();
    return true;
  }

  #setupChanged() {
    this.$('setup-label').textContent = describeSetup(this.setup);
    // The study panel follows the setup: its case, or the custom setup itself.
    if (!this.studyRunning) this.$('study-case').value = this.setup.case ?? 'current';
    this.emit('setupchange', { setup: cloneSetup(this.setup), text: this.setupString() });
  }

  // ------------------------------------------------------------ the engagement

  /** A fresh engagement from the setup (the start drawn from the seed or given). */
  newEngagement() {
    this.token += 1;
    this.pool.cancel(this.groups.game);
    // A replay still on its way would take the arena back from the new engagement.
    this.pool.cancel(this.groups.replay);
    this.current = null;
    this.replayed = null;
    this.#load(this.setup);
    this.moves = [];
    this.shownT = 0;
    this.lastDecision = [null, null];
    this.insight.clear();
    this.#cancelHuman();
    const a = this.arena;
    a.setRules(this.setup.winSet);
    a.setGhosts([]);
    a.setHighlight(null);
    a.setEditable(true);
    a.fit();
    this.#status();
    this.#humanButtons();
  }

  #appendFrames(chunk) {
    const all = new Float64Array(this.frames.length + chunk.length);
    all.set(this.frames);
    all.set(chunk, this.frames.length);
    this.frames = all;
    this.arena.setFrames(all);
  }

  #status() {
    const el = this.$('status');
    if (this.replayed) {
      const r = this.replayed;
      el.dataset.outcome = r.outcome;
      el.dataset.maneuvers = String(r.maneuvers);
      el.textContent = `replay of study game ${r.index} · t = ${this.shownT.toFixed(1)} s · ${r.text}`;
      return;
    }
    const s = this.engagement.state();
    el.dataset.outcome = s.outcome;
    el.dataset.maneuvers = String(s.maneuvers);
    const shownAll = this.shownT >= s.time - 1e-9;
    const what = s.outcome === 'ongoing'
      ? (this.current ? 'deciding…' : 'ongoing')
      : (shownAll ? outcomeText(s.outcome, s.time, this.setup.kGame) : 'ongoing');
    el.textContent = `t = ${Math.min(this.shownT, s.time).toFixed(1)} s · ${s.maneuvers} maneuver${s.maneuvers === 1 ? '' : 's'} · ${what}`;
  }

  /** A decision request for `player` in the current position. */
  request(player) {
    return {
      config: this.config,
      moves: this.moves,
      player,
      tactic: this.setup[`p${player}`],
      seed: mixSeed(this.setup.seed, this.moves.length, player),
      workers: this.searchWorkers,
    };
  }

  /** A decision for `player` now, computed in the workers (does not step). */
  decide(player) {
    return this.pool.decide(this.request(player), { group: this.groups.game })
      .then((d) => ({ ...d, tactic: this.setup[`p${player}`] }));
  }

  /** One decision of both sides, then the step. Resolves false when nothing moved. */
  #cycle() {
    if (this.current) return this.current;
    if (this.replayed || this.engagement.outcome() !== 'ongoing') return Promise.resolve(false);
    const token = this.token;
    this.arena.setEditable(false);
    const run = (async () => {
      const choices = [1, 2].map((p) => (p === this.human.side ? this.#humanChoice() : this.decide(p)));
      let d1;
      let d2;
      try {
        [d1, d2] = await Promise.all(choices);
      } catch (err) {
        if (err instanceof Cancelled || token !== this.token) return false;
        throw err;
      }
      if (token !== this.token || this.destroyed) return false;
      const ghosts = [];
      for (const d of [d1, d2]) {
        const line = d.report?.principalLine;
        if (line && line.length) ghosts.push(this.engagement.preview(line));
      }
      this.engagement.step(d1.action, d2.action);
      this.moves = [...this.moves, [d1.action, d2.action]];
      this.#appendFrames(this.engagement.snapshot());
      this.arena.setGhosts(ghosts);
      this.lastDecision = [d1, d2];
      for (const [p, d] of [[1, d1], [2, d2]]) {
        this.insight.update(p, d);
        this.emit('decision', { player: p, action: d.action, report: d.report, elapsedMs: d.elapsedMs, workers: d.workers, maneuver: this.moves.length });
      }
      const outcome = this.engagement.outcome();
      if (outcome !== 'ongoing') this.#finish(outcome);
      return true;
    })();
    this.current = run;
    run.finally(() => {
      if (this.current === run) this.current = null;
      if (this.destroyed) return;
      this.#status();
      this.#humanButtons();
    }).catch(() => {});
    this.#status();
    return run;
  }

  #finish(outcome) {
    const s = this.engagement.state();
    this.emit('outcome', { outcome, time: s.time, maneuvers: s.maneuvers });
    const side = this.human.side;
    if (!side) return;
    if (outcome === 'draw') this.score.draws += 1;
    else if (outcome === `win${side}`) this.score.you += 1;
    else this.score.ai += 1;
    const el = this.$('score');
    el.dataset.you = String(this.score.you);
    el.dataset.ai = String(this.score.ai);
    el.dataset.draws = String(this.score.draws);
    el.textContent = `You ${this.score.you} – AI ${this.score.ai} – draws ${this.score.draws}`;
  }

  reportError(err) {
    if (this.destroyed) return;
    const box = this.$('hash-error');
    box.replaceChildren();
    const p = document.createElement('strong');
    p.textContent = `Error: ${err?.message ?? err}`;
    box.append(p);
    box.hidden = false;
    this.emit('error', { message: String(err?.message ?? err) });
  }

  async #playLoop() {
    const token = this.token;
    while (this.playing && token === this.token && !this.destroyed) {
      // Keep at most one maneuver decided ahead of what is shown.
      const end = this.arena.duration;
      const over = this.replayed || this.engagement.outcome() !== 'ongoing';
      if (this.shownT < end - 1e-9) {
        await this.#frame();
        continue;
      }
      if (over) break;
      try {
        await this.#cycle();
      } catch (err) {
        this.reportError(err);
        break;
      }
    }
    if (token === this.token && this.playing && !this.destroyed) {
      const done = this.replayed ? this.shownT >= this.arena.duration - 1e-9 : this.engagement.outcome() !== 'ongoing';
      if (done) this.#setPlaying(false);
    }
  }

  #frame() {
    return new Promise((resolve) => {
      const id = requestAnimationFrame(() => {
        this.rafs.delete(id);
        resolve();
      });
      this.rafs.add(id);
    });
  }

  #timeout(fn, ms) {
    const id = setTimeout(() => {
      this.timers.delete(id);
      fn();
    }, ms);
    this.timers.add(id);
    return id;
  }

  #setPlaying(on) {
    this.playing = on && !this.destroyed;
    const b = this.$('play');
    b.setAttribute('aria-pressed', String(this.playing));
    b.textContent = this.playing ? 'Pause' : 'Play';
    if (this.playing) {
      this.#animate();
      this.#playLoop();
    }
  }

  play() { this.#setPlaying(true); }

  pause() { this.#setPlaying(false); }

  get isPlaying() { return this.playing; }

  /** The animation clock: shown time runs at `speed` toward the flown time. */
  #animate() {
    if (this.animating || this.destroyed) return;
    this.animating = true;
    let last = null;
    const tick = (now) => {
      this.rafs.delete(this.rafId);
      if (this.destroyed) return;
      // The flown frames end at the engagement's time (or the replay's end).
      const end = this.arena.duration;
      if (last !== null && this.shownT < end) {
        this.shownT = this.speed >= 1000 ? end : Math.min(end, this.shownT + ((now - last) / 1000) * this.speed);
        this.arena.setTime(this.shownT);
        if (this.shownT >= end) {
          if (this.replayed) this.arena.setHighlight(this.replayed.text);
          else {
            const s = this.engagement.state();
            if (s.outcome !== 'ongoing') this.arena.setHighlight(outcomeText(s.outcome, s.time, this.setup.kGame));
          }
        }
        this.#status();
      }
      last = now;
      if (this.playing || this.shownT < end) {
        this.rafId = requestAnimationFrame(tick);
        this.rafs.add(this.rafId);
      } else this.animating = false;
    };
    this.rafId = requestAnimationFrame(tick);
    this.rafs.add(this.rafId);
  }

  /** One maneuver of both sides (decided in the workers), then its animation. */
  async step() {
    if (this.replayed) return false;
    try {
      const moved = await this.#cycle();
      if (moved) this.#animate();
      return moved;
    } catch (err) {
      this.reportError(err);
      return false;
    }
  }

  /** Back to the start of the setup: a running study stops too (a setup change keeps
   * it, since it plays its own saved setup). */
  reset() {
    this.#setPlaying(false);
    if (this.studyRunning) this.cancelStudy();
    this.newEngagement();
  }

  // ------------------------------------------------------------ human play

  #cancelHuman() {
    const h = this.human;
    clearTimeout(h.deadline);
    this.timers.delete(h.deadline);
    h.pending = null;
    h.choice = null;
    h.preset = null;
  }

  #humanChoice() {
    return new Promise((resolve) => {
      const h = this.human;
      const done = (action) => {
        if (h.pending?.resolve !== resolve) return;
        clearTimeout(h.deadline);
        this.timers.delete(h.deadline);
        h.pending = null;
        h.choice = null;
        this.#markChoice(null);
        this.$('human-hint').textContent = `You flew ${action}.`;
        resolve({ action, report: null, tactic: 'human', elapsedMs: 0, workers: 0 });
      };
      h.pending = { resolve, done };
      if (h.preset) {
        const a = h.preset;
        h.preset = null;
        done(a);
        return;
      }
      if (h.mode === 'realtime') {
        this.$('human-hint').textContent = 'Choose within the second (hold if you do not).';
        h.deadline = this.#timeout(() => done(h.choice ?? 'hold'), 1000);
      } else {
        this.$('human-hint').textContent = 'Your move: ← ↓ → or A S D (the AI decides without seeing yours).';
      }
      this.#humanButtons();
    });
  }

  #markChoice(action) {
    for (const m of MANEUVERS) this.$(`human-${m}`).classList.toggle('chosen', m === action);
  }

  /** The human's maneuver (from a key or a button). */
  humanInput(action) {
    const h = this.human;
    if (!h.side || this.replayed) return;
    if (h.pending) {
      if (h.mode === 'realtime') {
        h.choice = action;
        this.#markChoice(action);
      } else h.pending.done(action);
      return;
    }
    if (this.engagement.outcome() !== 'ongoing' || this.current) return;
    // Idle: the key itself starts the next maneuver (in real time it is the first
    // choice of that second).
    if (h.mode === 'turn') h.preset = action;
    else h.choice = action;
    this.step();
    if (h.mode === 'realtime') this.#setPlaying(true);
  }

  #humanButtons() {
    const on = this.human.side !== 0 && !this.replayed && this.engagement?.outcome() === 'ongoing';
    for (const m of MANEUVERS) this.$(`human-${m}`).disabled = !on;
  }

  #onKey(ev) {
    const path = ev.composedPath?.() ?? [ev.target];
    const t = path[0];
    if (!this.globalKeys && !path.includes(this.container)) return;
    if (t instanceof HTMLElement && (t.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA'].includes(t.tagName))) return;
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const map = { ArrowLeft: 'left', a: 'left', A: 'left', ArrowDown: 'hold', s: 'hold', S: 'hold', ArrowRight: 'right', d: 'right', D: 'right' };
    if (this.human.side && map[ev.key]) {
      ev.preventDefault();
      ev.stopPropagation();
      this.humanInput(map[ev.key]);
      return;
    }
    if (t instanceof HTMLElement && ['BUTTON', 'A', 'SUMMARY'].includes(t.tagName) && (ev.key === ' ' || ev.key === 'Enter')) return;
    if (ev.key === ' ') {
      ev.preventDefault();
      this.#setPlaying(!this.playing);
    } else if (ev.key === 'n') this.step();
    else if (ev.key === 'r') this.reset();
  }

  // ------------------------------------------------------------ study

  #studyConfig(gamesOverride, caseOverride) {
    const which = caseOverride ?? this.$('study-case').value;
    const games = gamesOverride ?? Number(this.$('study-games').value);
    const seed = Number(this.$('study-seed').value);
    if (!Number.isInteger(games) || games < 1 || games > 100000) throw new Error(`games = ${games} is not allowed: must be a whole number in [1, 100000]`);
    if (!Number.isSafeInteger(seed) || seed < 0) throw new Error(`seed = ${this.$('study-seed').value} is not allowed: must be a whole number >= 0`);
    if (which === 'current') return { ...toStudyConfig(this.setup, games), seed };
    return { case: which, games, seed, check: this.setup.check };
  }

  /** Runs a Monte Carlo study across the pool; resolves with `{ config, summary, results }`
   * (for "Cases I-IV", the last case's, after all four are in the chart). */
  async runStudy(games) {
    if (this.studyRunning) return this.studyRunning;
    if (this.$('study-case').value !== 'all') return this.#runStudy(games);
    // The paper's Figures 2-3: the four cases side by side, one after the other.
    const all = (async () => {
      this.history = [];
      let last = null;
      for (const c of ['I', 'II', 'III', 'IV']) {
        last = await this.#runStudy(games, c);
        if (!last || this.destroyed) return null;
        this.studyRunning = all;
      }
      return last;
    })();
    this.studyRunning = all;
    return all.finally(() => { if (this.studyRunning === all) this.studyRunning = null; });
  }

  async #runStudy(games, caseOverride) {
    const err = this.$('study-error');
    err.hidden = true;
    let config;
    try {
      config = this.#studyConfig(games, caseOverride);
      this.wasm.runGames(config, 0, 0); // validates the whole config here, plays nothing
    } catch (e) {
      err.textContent = e.message;
      err.hidden = false;
      return null;
    }
    const progress = this.$('study-progress');
    const eta = this.$('study-eta');
    progress.max = config.games;
    progress.value = 0;
    this.$('study-run').disabled = true;
    this.$('study-cancel').disabled = false;
    const t0 = performance.now();
    let shownAt = -Infinity;
    const run = (async () => {
      try {
        const results = await this.pool.study(config, {
          group: this.groups.study,
          onProgress: ({ done, games: total }) => {
            const now = performance.now();
            const el = (now - t0) / 1000;
            this.emit('studyprogress', { done, games: total, elapsedMs: el * 1000 });
            // The DOM at most every PROGRESS_MS (and at the end): a big study reports
            // thousands of times a second.
            if (now - shownAt < PROGRESS_MS && done < total) return;
            shownAt = now;
            progress.value = done;
            const left = done > 0 ? (el / done) * (total - done) : NaN;
            eta.textContent = `${caseOverride ? `Case ${caseOverride}: ` : ''}${done} / ${total} games · ${el.toFixed(1)} s${Number.isFinite(left) && done < total ? ` · about ${Math.ceil(left)} s left` : ''}`;
          },
        });
        const wall = (performance.now() - t0) / 1000;
        eta.textContent = `${config.games} games in ${wall.toFixed(2)} s on ${this.pool.size} workers`;
        return await this.showStudyResults({ config, results, wallSeconds: wall });
      } catch (e) {
        if (e instanceof Cancelled) {
          eta.textContent = 'cancelled';
          return null;
        }
        err.textContent = e.message;
        err.hidden = false;
        return null;
      } finally {
        if (!this.destroyed) {
          this.$('study-run').disabled = false;
          this.$('study-cancel').disabled = true;
        }
        this.studyRunning = null;
      }
    })();
    this.studyRunning = run;
    return run;
  }

  cancelStudy() {
    this.pool.cancel(this.groups.study);
  }

  /**
   * Shows a study's results (`results` of `config`, in index order, as `runGames`
   * returns them) in the study view, as at the end of a study: summary, chart and games
   * table; becomes `lastStudy`. Also the seam through which tests show big studies
   * without playing them.
   * @param {{ config: object, results: object[], wallSeconds?: number }} study
   */
  async showStudyResults({ config, results, wallSeconds = NaN }) {
    const summary = await this.pool.summarize(results, { group: this.groups.study });
    if (this.destroyed) return null;
    this.lastStudy = { config, summary, results, wallSeconds };
    this.#showStudy(this.lastStudy);
    this.emit('studydone', { config, summary, wallSeconds });
    return this.lastStudy;
  }

  #showStudy({ config, summary, results }) {
    const box = this.$('study-result');
    box.dataset.games = String(summary.games);
    box.dataset.wins1 = String(summary.wins1);
    box.dataset.wins2 = String(summary.wins2);
    box.dataset.draws = String(summary.draws);
    box.hidden = false;
    const label = config.case ? `Case ${config.case}` : `${config.p1} vs ${config.p2}`;
    this.history = [...this.history, { label, ...summary }].slice(-HISTORY);
    this.#drawChart();
    this.$('study-claim').textContent = config.case ? CLAIMS[config.case] : `Custom setup: ${config.p1} vs ${config.p2}.`;
    const rows = [
      ['Blue (1) wins', summary.wins1, summary.pW1, summary.ci.pW1, summary.meanWinTime1],
      ['Red (2) wins', summary.wins2, summary.pW2, summary.ci.pW2, summary.meanWinTime2],
      ['Draws', summary.draws, summary.pD, summary.ci.pD, null],
    ];
    const cellRow = (texts) => {
      const tr = document.createElement('tr');
      for (const text of texts) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      return tr;
    };
    this.$('study-summary').tBodies[0].replaceChildren(...rows.map(([name, n, p, ci, t]) => cellRow(
      [name, String(n), pct(p), `${pct(ci[0])} – ${pct(ci[1])}`, t == null ? '–' : `${t.toFixed(2)} s`],
    )));
    this.#showGamesPage(0);
  }

  /** Shows page `page` of the last study's games table (PAGE_ROWS rows). */
  #showGamesPage(page) {
    const results = this.lastStudy?.results ?? [];
    const pages = Math.max(1, Math.ceil(results.length / PAGE_ROWS));
    const p = Math.max(0, Math.min(pages - 1, Math.floor(page) || 0));
    this.gamesPage = p;
    const from = p * PAGE_ROWS;
    const to = Math.min(results.length, from + PAGE_ROWS);
    const rows = [];
    for (let k = from; k < to; k++) {
      const g = results[k];
      const outcome = { win1: 'blue wins', win2: 'red wins', draw: 'draw' }[g.outcome];
      const tr = document.createElement('tr');
      for (const text of [String(g.index), `draw ${g.draw}`, g.swapped ? 'yes' : 'no', outcome,
        g.winTime == null ? '–' : `${g.winTime.toFixed(2)} s`, String(g.maneuvers)]) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      tr.tabIndex = 0;
      tr.dataset.index = String(g.index);
      tr.setAttribute('data-testid', `study-replay-${g.index}`);
      tr.title = 'Replay this game in the arena';
      if (g.outcome !== 'draw') tr.cells[3].className = `outcome-${g.outcome === 'win1' ? 1 : 2}`;
      rows.push(tr);
    }
    this.$('study-games-table').tBodies[0].replaceChildren(...rows);
    this.$('study-pager').hidden = pages <= 1;
    this.$('study-page').textContent = results.length
      ? `games ${count(from + 1)}–${count(to)} of ${count(results.length)} (page ${count(p + 1)} of ${count(pages)})`
      : '';
    this.$('study-page-first').disabled = p === 0;
    this.$('study-page-prev').disabled = p === 0;
    this.$('study-page-next').disabled = p >= pages - 1;
    this.$('study-page-last').disabled = p >= pages - 1;
  }

  /** The games table's row for game `index`, or null. */
  #gameRow(index) {
    return this.$('study-games-table').tBodies[0].querySelector(`tr[data-index="${Number(index)}"]`);
  }

  /** Shows the page that holds game `index` and puts the focus on its row. */
  #goToGame(index) {
    const results = this.lastStudy?.results;
    if (!results?.length || !Number.isInteger(index)) return;
    // Results come in index order, one per game.
    const k = Math.max(0, Math.min(results.length - 1, index));
    this.#showGamesPage(Math.floor(k / PAGE_ROWS));
    this.#gameRow(results[k].index)?.focus();
  }

  /** Clicks and keys on the games table: one listener for every row of every page. */
  #onGamesTable(ev) {
    const tr = ev.target instanceof Element ? ev.target.closest('tr[data-index]') : null;
    if (!tr || !this.lastStudy) return;
    const index = Number(tr.dataset.index);
    if (ev.type === 'click') {
      this.replay(this.lastStudy.config, index);
      return;
    }
    const moves = { ArrowDown: 1, ArrowUp: -1, PageDown: PAGE_ROWS, PageUp: -PAGE_ROWS };
    if (ev.key === 'Enter' || ev.key === ' ') {
      ev.preventDefault();
      this.replay(this.lastStudy.config, index);
    } else if (Object.hasOwn(moves, ev.key)) {
      ev.preventDefault();
      this.#goToGame(index + moves[ev.key]);
    }
  }

  #drawChart() {
    if (!this.history.length) return;
    const last = this.history[this.history.length - 1];
    const title = this.history.length > 1 ? `The last ${this.history.length} studies (newest right)` : `${last.label}: ${last.games} games`;
    drawOutcomeBars(this.$('study-chart'), this.history, { title });
  }

  /** Replays game `index` of a study in the arena, exactly as the study played it. */
  async replay(config, index) {
    try {
      const r = await this.pool.replay(config, index, { group: this.groups.replay });
      if (this.destroyed) return;
      this.#setPlaying(false);
      this.token += 1;
      this.pool.cancel(this.groups.game);
      this.current = null;
      this.#cancelHuman();
      const outcome = r.outcome;
      const end = r.frames[r.frames.length - STRIDE];
      this.replayed = { index, outcome, maneuvers: r.maneuvers.length, text: outcomeText(outcome, r.winTime ?? end, config.kGame ?? this.setup.kGame) };
      this.frames = r.frames;
      const a = this.arena;
      a.setFrames(r.frames);
      a.setGhosts([]);
      a.setHighlight(null);
      a.setEditable(false);
      a.fit();
      this.shownT = 0;
      a.setTime(0);
      this.insight.clear();
      this.#status();
      this.#humanButtons();
      this.$('arena-section').scrollIntoView({ behavior: 'smooth', block: 'nearest' });
      this.#setPlaying(true);
    } catch (e) {
      // Cancelled by a reset or a new setup: nothing went wrong.
      if (!(e instanceof Cancelled)) this.reportError(e);
    }
  }

  #export(kind) {
    const s = this.lastStudy;
    if (!s) return;
    const name = s.config.case ? `case-${s.config.case}` : 'study';
    if (kind === 'json') {
      downloadBlob(new Blob([JSON.stringify({ config: s.config, summary: s.summary, results: s.results }, null, 2)], { type: 'application/json' }), `${name}-${s.config.games}.json`);
    } else if (kind === 'csv') {
      // The core writes the CSV: the same file as `dogfight study --csv`.
      downloadBlob(new Blob([this.wasm.studyCsv(s.results)], { type: 'text/csv' }), `${name}-${s.config.games}.csv`);
    } else {
      canvasToPNG(this.$('study-chart')).then((blob) => downloadBlob(blob, `${name}-${s.config.games}.png`));
    }
  }

  // ------------------------------------------------------------ wiring

  #fillWorkers() {
    const sw = this.$('search-workers');
    for (let n = this.pool.size; n >= 1; n--) {
      const o = document.createElement('option');
      o.value = String(n);
      o.textContent = n === this.pool.size ? `${n} (all)` : String(n);
      sw.append(o);
    }
  }

  #onStartChange(player, start) {
    if (this.moves.length || this.replayed) return;
    const s = cloneSetup(this.setup);
    const now = this.engagement.state().aircraft;
    const other = player === 1 ? 2 : 1;
    s[`start${player}`] = { x: start.x, y: start.y, heading: start.heading, bank: start.bank ?? 0 };
    if (!s[`start${other}`]) {
      const a = now[other - 1];
      s[`start${other}`] = { x: a.x, y: a.y, heading: a.heading, bank: a.bank };
    }
    s.case = null;
    this.setup = s;
    this.controls.update(s);
    this.#setupChanged();
    // Move the aircraft without a full reset, so that the drag stays live.
    this.#load(s);
    this.#status();
  }

  /** The engagement of `setup` at its start, shown in the arena at t = 0. */
  #load(setup) {
    this.engagement?.free();
    this.config = toEngagementConfig(setup);
    this.engagement = new this.wasm.Engagement(this.config);
    this.frames = this.engagement.snapshot();
    this.arena.setFrames(this.frames);
    this.arena.setTime(0);
  }

  #wire() {
    const on = (el, type, fn, opts) => el.addEventListener(type, fn, { ...opts, signal: this.abort.signal });
    const $ = this.$;
    on($('play'), 'click', () => this.#setPlaying(!this.playing));
    on($('step'), 'click', () => this.step());
    on($('reset'), 'click', () => this.reset());
    on($('fit'), 'click', () => this.arena.fit());
    on($('speed'), 'change', () => { this.speed = Number($('speed').value); });
    on($('search-workers'), 'change', () => { this.searchWorkers = Number($('search-workers').value); });
    on($('human-side'), 'change', () => {
      const v = $('human-side').value;
      this.human.side = v === 'none' ? 0 : Number(v);
      this.reset();
    });
    on($('human-mode'), 'change', () => {
      this.human.mode = $('human-mode').value;
      this.reset();
    });
    for (const m of MANEUVERS) on($(`human-${m}`), 'click', () => this.humanInput(m));
    on(this.keyTarget, 'keydown', (ev) => this.#onKey(ev), { capture: true });
    on($('study-run'), 'click', () => this.runStudy());
    on($('study-cancel'), 'click', () => this.cancelStudy());
    on($('export-json'), 'click', () => this.#export('json'));
    on($('export-csv'), 'click', () => this.#export('csv'));
    on($('export-png'), 'click', () => this.#export('png'));
    const table = $('study-games-table').tBodies[0];
    on(table, 'click', (ev) => this.#onGamesTable(ev));
    on(table, 'keydown', (ev) => this.#onGamesTable(ev));
    on($('study-page-first'), 'click', () => this.#showGamesPage(0));
    on($('study-page-prev'), 'click', () => this.#showGamesPage(this.gamesPage - 1));
    on($('study-page-next'), 'click', () => this.#showGamesPage(this.gamesPage + 1));
    on($('study-page-last'), 'click', () => this.#showGamesPage(Infinity));
    on($('study-goto'), 'change', () => this.#goToGame(Number($('study-goto').value)));
    // In-page links (#about) scroll instead of replacing the setup in the URL hash.
    on(this.container, 'click', (ev) => {
      const a = ev.target instanceof Element ? ev.target.closest('a[href^="#"]') : null;
      if (!a) return;
      const target = this.$(a.getAttribute('href').slice(1));
      if (target) {
        ev.preventDefault();
        target.scrollIntoView({ behavior: 'smooth', block: 'start' });
      }
    });
    this.resizer = new ResizeObserver(() => this.#drawChart());
    this.resizer.observe($('study-result'));
  }

  /** Stops everything this playground runs and frees what it holds. */
  destroy() {
    if (this.destroyed) return;
    this.destroyed = true;
    this.playing = false;
    this.token += 1;
    for (const g of Object.values(this.groups)) this.pool.cancel(g);
    for (const id of this.timers) clearTimeout(id);
    for (const id of this.rafs) cancelAnimationFrame(id);
    this.timers.clear();
    this.rafs.clear();
    this.abort.abort();
    this.resizer?.disconnect();
    this.arena.destroy();
    this.insight.destroy();
    this.controls.destroy();
    this.engagement?.free();
    this.engagement = null;
    this.container.replaceChildren();
  }
}

