// @ts-check
/**
 * A Monte Carlo study of the setup, played across the worker pool: its choice (which
 * setup, how many games, which seed), its progress and cancel, its results and their
 * summary, the last few studies side by side (the paper's Figures 2-3), and its files
 * (JSON, and the CLI's own CSV written by the core).
 */

import { Cancelled } from '../engine/pool.js';
import { toStudyConfig } from './setup/configs.js';
import { Emitter } from '../shared/emitter.js';

/** Studies kept side by side in the chart. */
export const HISTORY = 6;
/** A study estimated to take longer than this (ms) waits for a person's yes. */
export const LONG_STUDY_MS = 60_000;

/**
 * How far a study has got, in games: the games finished and, for each game in play,
 * the share of `kGame` maneuvers it has flown. A game in play counts as if it will last
 * all `kGame` maneuvers, so that what is left is never underestimated; it is a whole
 * game once it ends.
 * @param {{ done: number, inPlay?: number }} p
 * @param {number} kGame
 */
export function gamesWorth({ done, inPlay = 0 }, kGame) {
  return done + (kGame > 0 ? inPlay / kGame : 0);
}

/**
 * A whole study's time, ms, from its first decisions: what `worth` games took in
 * `elapsedMs` across the pool, scaled to all `games`.
 * @param {{ worth: number, games: number, elapsedMs: number }} p
 */
export function estimateMs({ worth, games, elapsedMs }) {
  return worth > 0 ? (elapsedMs * games) / worth : NaN;
}

/**
 * A choice's text as the core reads it: a number where it is one (the core then
 * says which numbers it takes), else the text itself (refused, and quoted, by the core).
 * @param {string} text
 * @returns {any}
 */
function numberOrText(text) {
  const t = String(text).trim();
  const n = Number(t);
  return t !== '' && Number.isFinite(n) ? n : t;
}

/**
 * Which study: a paper case, `current` (the setup itself) or `all` (the four cases one
 * after the other); games and seed as the form holds them (text or numbers).
 * @typedef {{ which: string, games: string, seed: string }} StudyChoice
 */
/**
 * A finished study, with what the paper reports of its case beside it (the core's
 * comparison; null for a setup that is none of the paper's cases).
 * @typedef {{ config: import('../pkg/smcts_dogfight.js').StudyConfig, summary: import('../pkg/smcts_dogfight.js').Summary, results: import('../pkg/smcts_dogfight.js').GameResult[], wallSeconds: number, paper: import('../pkg/smcts_dogfight.js').PaperComparison | null }} Study
 */
/** One bar group of the chart (`caseName` the paper's case it plays, or null). @typedef {import('../pkg/smcts_dogfight.js').Summary & { label: string, caseName: string | null }} HistoryEntry */
/** A study that waits for a yes: its estimate, the pool it would run on and the game length the estimate counts every game at. @typedef {{ estimateMs: number, workers: number, kGame: number }} LongStudy */

/**
 * Events: `studychoice` (the choice changed), `studystart` `{ config, caseName }`,
 * `studyprogress` `{ done, games, worth, elapsedMs }` (at every report of the pool;
 * `worth`, see gamesWorth), `studyconfirm` (a LongStudy: the first decisions estimate
 * the study at more than LONG_STUDY_MS; its work is stopped until `confirm()` runs it
 * or `decline()` drops it),
 * `studyfinished` `{ games, wallSeconds, workers }` (all games played),
 * `studyresults` (a Study: the last study and `history` are updated), `studydone`
 * `{ config, summary, wallSeconds }`, `studyset` `{ cases }` (the four cases of "Cases
 * I-IV" are all in: `cases`), `studycancelled`, `studyfailed` `{ message }`
 * (the choice or the core refused it, or the pool failed), `studyidle` (the run is
 * over, whatever its end).
 */
export class StudyRunner extends Emitter {
  /** The games start at the core's default for a study (set in the constructor). @type {StudyChoice} */
  choice = { which: 'II', games: '', seed: '1' };
  /** The run in flight. @type {Promise<Study | null> | null} */
  running = null;
  /** @type {Study | null} */
  lastStudy = null;
  /** @type {HistoryEntry[]} */
  history = [];
  /** The studies of the last "Cases I-IV" run, in the description's order; empty
   * once a single study has run since. @type {Study[]} */
  cases = [];
  /** The study that waits for a yes, or null. @type {LongStudy | null} */
  waiting = null;
  /** The games override of the run that waits. @type {number | undefined} */
  #waitingGames;
  /** A yes was given: the run in flight is not stopped for its estimate. */
  #confirmed = false;
  /** The last Case I summary of each check mode: what Cases II and IV are set against. @type {Map<string, import('../pkg/smcts_dogfight.js').Summary>} */
  #caseI = new Map();
  #pool;
  #group;
  #clock;
  #wasm;
  #setup;
  #destroyed = false;

  /**
   * @param {object} o
   * @param {import('../engine/pool.js').Pool} o.pool
   * @param {string} o.group the pool group its work runs in (cancelled together)
   * @param {import('../shared/clock.js').Clock} o.clock
   * @param {() => typeof import('../pkg/smcts_dogfight.js')} o.wasm the core (asked at each use)
   * @param {() => import('./setup/setup.js').Setup} o.setup the setup that `current` plays
   */
  constructor({ pool, group, clock, wasm, setup }) {
    super();
    this.#pool = pool;
    this.#group = group;
    this.#clock = clock;
    this.#wasm = wasm;
    this.#setup = setup;
    const games = wasm().describe().study.find((f) => f.key === 'games')?.default;
    if (games !== undefined && games !== null) this.choice.games = String(games);
  }

  /**
   * Changes some of the choice.
   * @param {Partial<StudyChoice>} choice
   */
  setChoice(choice) {
    let changed = false;
    for (const k of /** @type {const} */ (['which', 'games', 'seed'])) {
      if (choice[k] === undefined || this.choice[k] === String(choice[k])) continue;
      this.choice[k] = String(choice[k]);
      changed = true;
    }
    // A yes is for the study that was asked about, not another.
    if (changed) this.decline();
    this.emit('studychoice', { ...this.choice });
  }

  /**
   * The choice follows the setup (its case, or the setup itself) unless a study runs.
   * @param {import('./setup/setup.js').Setup} setup
   */
  follow(setup) {
    if (this.running) return;
    // A new setup is another study than the one asked about.
    this.decline();
    this.setChoice({ which: setup.case ?? 'current' });
  }

  /**
   * Plays the chosen study (`games` overrides the choice's); resolves with the Study,
   * or null when it was refused, failed or cancelled (or waits for a yes: `waiting`).
   * For "Cases I-IV", the last case's, after all four are in `history`. `ask: false`
   * runs a long study without asking (a script's call, not a person's click).
   * @param {number} [games]
   * @param {{ ask?: boolean }} [o]
   * @returns {Promise<Study | null>}
   */
  run(games, { ask = true } = {}) {
    if (this.running) return this.running;
    this.waiting = null;
    if (!ask) return this.#unasked(() => this.run(games));
    if (this.choice.which !== 'all') {
      this.cases = [];
      return this.#runOne(games);
    }
    /** @type {Promise<Study | null>} */
    let all;
    const cases = async () => {
      this.history = [];
      this.cases = [];
      /** @type {Study | null} */
      let last = null;
      for (const c of this.#wasm().describe().cases.map((x) => x.name)) {
        last = await this.#runOne(games, c);
        if (!last || this.#destroyed) return null;
        this.cases = [...this.cases, last];
        this.running = all;
      }
      this.emit('studyset', { cases: this.cases });
      return last;
    };
    all = cases();
    this.running = all;
    return all.finally(() => { if (this.running === all) this.running = null; });
  }

  /** Stops the running study (it resolves null). */
  cancel() {
    this.#pool.cancel(this.#group);
  }

  /** Runs the study that waits for a yes, all of it (resolves as `run`). */
  confirm() {
    if (!this.waiting || this.running) return this.running ?? Promise.resolve(null);
    const games = this.#waitingGames;
    return this.#unasked(() => this.run(games));
  }

  /** `start()`'s run, not stopped for its estimate. @param {() => Promise<Study | null>} start */
  #unasked(start) {
    this.#confirmed = true;
    const run = start();
    const off = () => { this.#confirmed = false; };
    run.then(off, off);
    return run;
  }

  /** Drops the study that waits for a yes. */
  decline() {
    if (!this.waiting) return;
    this.waiting = null;
    this.emit('studyidle');
  }

  /**
   * @param {number} [gamesOverride]
   * @param {string} [caseName]
   * @returns {import('../pkg/smcts_dogfight.js').StudyConfig}
   */
  #config(gamesOverride, caseName) {
    const which = caseName ?? this.choice.which;
    // The core judges games and seed (and names the one at fault); text that is not a
    // number goes as text, so that its refusal quotes what was typed.
    const games = gamesOverride ?? numberOrText(this.choice.games);
    const seed = numberOrText(this.choice.seed);
    const setup = this.#setup();
    if (which === 'current') return { ...toStudyConfig(setup, games), seed };
    return { case: /** @type {'I' | 'II' | 'III' | 'IV'} */ (which), games, seed, check: setup.check };
  }

  /**
   * @param {number} [games]
   * @param {string} [caseName]
   * @returns {Promise<Study | null>}
   */
  async #runOne(games, caseName) {
    let config;
    try {
      config = this.#config(games, caseName);
      this.#wasm().checkStudy(config); // the core's verdict on the whole config; plays nothing
    } catch (e) {
      this.emit('studyfailed', { message: e.message });
      return null;
    }
    this.emit('studystart', { config, caseName: caseName ?? null });
    const t0 = this.#clock.now();
    const kGame = Number(config.kGame ?? this.#wasm().describe().presets.kGame);
    // The estimate: the study's own first maneuvers, timed once every worker busy with
    // it has told some progress (or twice the time of the first such report has
    // passed), scaled to all its games as if each lasted kGame maneuvers.
    /** @type {number | null} */
    let firstMs = null;
    let judged = this.#confirmed;
    /** @type {LongStudy | null} */
    let long = null;
    const run = (async () => {
      try {
        const results = await this.#pool.study(config, {
          group: this.#group,
          onProgress: ({ done, games: total, inPlay = 0, reporting = 0, busy = 1 }) => {
            const elapsedMs = this.#clock.now() - t0;
            const worth = gamesWorth({ done, inPlay }, kGame);
            this.emit('studyprogress', { done, games: total, worth, elapsedMs });
            if (judged || !(worth > 0) || done >= total) return;
            firstMs ??= elapsedMs;
            if (reporting < busy && elapsedMs < 2 * firstMs) return;
            judged = true;
            const ms = estimateMs({ worth, games: total, elapsedMs });
            if (ms > LONG_STUDY_MS) {
              long = { estimateMs: ms, workers: this.#pool.size, kGame };
              this.#pool.cancel(this.#group);
            }
          },
        });
        const wallSeconds = (this.#clock.now() - t0) / 1000;
        this.emit('studyfinished', { games: config.games, wallSeconds, workers: this.#pool.size });
        return await this.show({ config, results, wallSeconds });
      } catch (e) {
        if (e instanceof Cancelled && long) {
          this.waiting = long;
          this.#waitingGames = games;
          this.emit('studyconfirm', long);
          return null;
        }
        if (e instanceof Cancelled) {
          this.emit('studycancelled');
          return null;
        }
        this.emit('studyfailed', { message: e.message });
        return null;
      } finally {
        // A study that waits for a yes is not over yet.
        if (!this.#destroyed && !this.waiting) this.emit('studyidle');
        this.running = null;
      }
    })();
    this.running = run;
    return run;
  }

  /**
   * Makes `results` of `config` (in index order, as `runGames` returns them) the last
   * study, summarised in the workers, as at the end of a run. Also the seam through
   * which tests show big studies without playing them.
   * @param {{ config: import('../pkg/smcts_dogfight.js').StudyConfig, results: import('../pkg/smcts_dogfight.js').GameResult[], wallSeconds?: number }} study
   * @returns {Promise<Study | null>}
   */
  async show({ config, results, wallSeconds = NaN }) {
    const summary = await this.#pool.summarize(results, { group: this.#group });
    if (this.#destroyed) return null;
    const paper = this.#paper(config, summary);
    this.lastStudy = { config, summary, results, wallSeconds, paper };
    const label = config.case ? `Case ${config.case}` : `${config.p1} vs ${config.p2}`;
    this.history = [...this.history, { label, caseName: config.case ?? null, ...summary }].slice(-HISTORY);
    this.emit('studyresults', this.lastStudy);
    this.emit('studydone', { config, summary, wallSeconds });
    return this.lastStudy;
  }

  /**
   * The core's comparison of a study with what the paper reports of its case, set
   * against the last Case I of the same check mode (this run's, in "Cases I-IV").
   * @param {import('../pkg/smcts_dogfight.js').StudyConfig} config
   * @param {import('../pkg/smcts_dogfight.js').Summary} summary
   */
  #paper(config, summary) {
    const check = String(config.check);
    const paper = this.#wasm().comparePaper(config, summary, this.#caseI.get(check) ?? null);
    if (paper?.case === 'I') this.#caseI.set(check, summary);
    return paper;
  }

  /** The stem of the last study's file names ("case-II-100"), or null. */
  fileStem() {
    const s = this.lastStudy;
    if (!s) return null;
    return `${s.config.case ? `case-${s.config.case}` : 'study'}-${s.config.games}`;
  }

  /**
   * The last study as a file: `json` (config, summary, results) or `csv` (the core's:
   * the same file as `dogfight study --csv`); null before any study.
   * @param {'json' | 'csv'} kind
   * @returns {{ name: string, type: string, text: string } | null}
   */
  file(kind) {
    const s = this.lastStudy;
    if (!s) return null;
    if (kind === 'json') {
      return { name: `${this.fileStem()}.json`, type: 'application/json', text: JSON.stringify({ config: s.config, summary: s.summary, results: s.results }, null, 2) };
    }
    return { name: `${this.fileStem()}.csv`, type: 'text/csv', text: this.#wasm().studyCsv(s.results) };
  }

  destroy() {
    this.#destroyed = true;
    this.cancel();
    this.clearListeners();
  }
}
