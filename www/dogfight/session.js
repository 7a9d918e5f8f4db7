// @ts-check
/**
 * One playground's engagement, without a DOM: the setup (from a setup string, the
 * form or a drag of a start), the engagement it gives, the decision cycle (both
 * sides' decisions asked for at once, from the pool's workers or a person, then one
 * step), the outcome, the play loop, replays of study games and the study runner.
 * Views subscribe to its events and read its state; the page (app.js) and the widget
 * (widget.js) drive it through its methods. Every decision and every study game runs
 * in the pool's workers: the session only steps the engagement (cheap physics).
 *
 * Events (each with one detail object):
 * - `setupchange` `{ setup, text }`; `setuperrors` `{ errors, title }` (parts of a setup
 *   that could not be used, `errors` empty once they are gone); `error` `{ message }`;
 * - for the arena: `frames` `{ frames }`, `time` `{ t }` (the shown time, animated or
 *   sought), `rules` `{ winSet }`, `ghosts`
 *   `{ ghosts, labels? }` (the principal lines flown ahead; labels[i] the core's spelled-out
 *   steps of ghost i, for its time marks), `highlight` `{ text }` (the banner,
 *   null for none), `editable` `{ editable }` (starts may be dragged), `fit`;
 * - `decision` `{ player, action, report, elapsedMs, workers, maneuver }` (the full
 *   decision is `lastDecision[player - 1]`), `searchprogress` ({ player, iterations,
 *   elapsedMs, workers, tree? }: a search still running; tree a snapshot of its top),
 *   `cleared` (no decision shown any more),
 *   `outcome` `{ outcome, time, maneuvers }`, `change` (`status()`, `canFly` and the
 *   like may read differently), `playing` `{ playing }`, `speed` `{ speed }`,
 *   `replaystart` `{ index }`, `moves` `{ added }` (the move list `record` grew by one
 *   row, or, -1, was replaced);
 * - the human player's (`prompt`, `flew`, `chosen`, `score`, see human.js) and the study
 *   runner's (`study*`, see study-runner.js), passed on.
 */

import { Cancelled, mixSeed } from '../engine/pool.js';
import { setupModelOf } from './setup/setup.js';
import { MoveRecord } from './moves.js';
import { toEngagementConfig, cloneSetup } from './setup/configs.js';
import { Emitter } from '../shared/emitter.js';
import { browserClock, tracked } from '../shared/clock.js';
import { PlayLoop } from './play-loop.js';
import { HumanPlayer } from './human.js';
import { StudyRunner } from './study-runner.js';
import { outcomeText } from './outcome.js';
import { Trees } from './trees.js';
import { coreRefusal } from './setup/verdict.js';

export { outcomeText };

let instances = 0;

/** @typedef {import('../pkg/smcts_dogfight.js').Maneuver} Maneuver */
/**
 * A decision as the session keeps it: the pool's (or a person's) with its tactic and,
 * from the pool, the tactic's parsed form.
 * @typedef {{ action: Maneuver, report: import('../pkg/smcts_dogfight.js').SearchReport | null, tactic: string, parsed?: import('../pkg/smcts_dogfight.js').ParsedTactic, elapsedMs: number, workers: number, tree?: import('./tree/tree-layout.js').TreeSnapshot, config?: unknown, moves?: Array<[Maneuver, Maneuver]>, spelled?: import('../pkg/smcts_dogfight.js').SpelledLine }} Decision
 */
/** A study game shown in the arena, with the study it is from. @typedef {{ index: number, outcome: 'win1' | 'win2' | 'draw', maneuvers: number, text: string, config: import('../pkg/smcts_dogfight.js').StudyConfig }} Replayed */
/**
 * What the status line says, as data.
 * @typedef {object} StatusInfo
 * @property {string} outcome `ongoing`, `win1`, `win2` or `draw`
 * @property {number} maneuvers flown so far
 * @property {number} shown the shown time (s)
 * @property {number} time the flown time (s)
 * @property {boolean} deciding a decision is being asked for
 * @property {number} kGame maneuvers before a draw
 * @property {Replayed | null} replay the study game shown, if any
 */

export class Session extends Emitter {
  /** @type {import('./setup/setup.js').Setup} */
  setup;
  /** The parts of the last setup string that could not be used. @type {Array<{ key: string, value: string, message: string }>} */
  hashErrors = [];
  /** @type {InstanceType<typeof import('../pkg/smcts_dogfight.js').Engagement> | null} */
  engagement = null;
  /** @type {import('../pkg/smcts_dogfight.js').EngagementConfig | null} */
  config = null;
  /** The flown trajectory (`stride` numbers a frame), or the replayed game's. @type {Float64Array<ArrayBufferLike>} */
  frames = new Float64Array(0);
  /** @type {Array<[Maneuver, Maneuver]>} */
  moves = [];
  /** The move list and the evaluations: the core's, of every maneuver flown or replayed. */
  record = new MoveRecord();
  /** The last decision of each side. @type {[Decision | null, Decision | null]} */
  lastDecision = [null, null];
  /** @type {Replayed | null} */
  replayed = null;
  /** Workers per search (undefined: all of the pool's). @type {number | undefined} */
  searchWorkers = undefined;
  destroyed = false;
  /** Bumps at every new engagement: work for an older one is dropped. */
  #token = 0;
  /** The decision cycle in flight. @type {Promise<boolean> | null} */
  #current = null;
  /** A seek is being shown (not the animation). */
  #seeking = false;

  /**
   * @param {object} o
   * @param {typeof import('../pkg/smcts_dogfight.js')} o.wasm the initialised core
   * @param {import('../engine/pool.js').Pool} o.pool the worker pool (may be shared)
   * @param {import('../shared/clock.js').Clock} [o.clock] what the play loop and the human's
   *   deadline run on (tests give their own)
   */
  constructor({ wasm, pool, clock = browserClock }) {
    super();
    /** The core: replaceable (tests stand in for a core change). */
    this.wasm = wasm;
    /** The setup, its hash and its form as the core describes them. */
    this.model = setupModelOf(wasm);
    /** Numbers per frame of a trajectory: the core's `snapshotStride`. */
    this.stride = this.model.description.snapshotStride;
    this.setup = cloneSetup(this.model.defaultSetup);
    this.pool = pool;
    const uid = `pg${++instances}`;
    this.groups = { game: `${uid}:game`, study: `${uid}:study`, replay: `${uid}:replay`, step: `${uid}:step` };
    this.clock = tracked(clock);
    this.human = new HumanPlayer({ clock: this.clock });
    /** What the tree views ask: a decided tree's nodes and lines, the step mode's search. */
    this.trees = new Trees(this);
    this.study = new StudyRunner({ pool, group: this.groups.study, clock: this.clock, wasm: () => this.wasm, setup: () => this.setup });
    this.loop = new PlayLoop({
      clock: this.clock,
      flight: {
        end: () => this.#end(),
        over: () => this.replayed !== null || this.#outcome() !== 'ongoing',
        cycle: () => this.#cycle(),
        epoch: () => this.#token,
        failed: (err) => this.reportError(err),
      },
    });
    this.loop.on('time', ({ t, atEnd }) => this.#shown(t, atEnd));
    this.loop.on('playing', (d) => this.emit('playing', d));
    for (const type of ['prompt', 'flew', 'chosen', 'score']) this.human.on(type, (d) => this.emit(type, d));
    this.human.on('prompt', () => this.emit('change'));
    for (const type of ['studychoice', 'studystart', 'studyprogress', 'studyconfirm', 'studyfinished', 'studyresults', 'studydone', 'studyset', 'studycancelled', 'studyfailed', 'studyidle']) {
      this.study.on(type, (d) => this.emit(type, d));
    }
  }

  // ------------------------------------------------------------ setup

  /**
   * The core's verdict on a setup, placed on the form: the field (hash key) its path
   * names and, for a tactic, the option; `key` is "setup" when no field holds it.
   * @param {import('./setup/setup.js').Setup} setup
   * @returns {{ key: string, option: string | null, value: string, message: string } | null}
   */
  verdict(setup) {
    const why = coreRefusal(this.wasm, setup);
    if (why === null) return null;
    const at = this.model.fieldOfPath(why.path);
    return { key: at?.key ?? 'setup', option: at?.option ?? null, value: '', message: why.message };
  }

  /**
   * Applies a setup string (URL-hash syntax); bad parts are reported and skipped,
   * those the page reads and those the core refuses alike. Returns what was skipped.
   * @param {string | null | undefined} text
   */
  applySetupString(text) {
    const { setup, errors } = this.model.decodeHash(text ?? '', { check: (s) => coreRefusal(this.wasm, s) });
    this.hashErrors = errors;
    this.setup = setup;
    this.emit('setuperrors', { errors: this.hashErrors, title: null });
    this.#setupChanged();
    this.newEngagement();
    return this.hashErrors;
  }

  /** The current setup as a setup string. */
  setupString() {
    return this.model.encodeHash(this.setup);
  }

  /**
   * Replaces the setup (from the form or a caller); a reset follows. False, with the
   * core's refusal as a `setuperrors` event, when the core refuses it.
   * @param {import('./setup/setup.js').Setup} setup
   */
  setSetup(setup) {
    const why = this.verdict(setup);
    if (why !== null) {
      this.emit('setuperrors', { errors: [why], title: 'This setup cannot be used:' });
      return false;
    }
    this.setup = setup;
    this.hashErrors = [];
    this.emit('setuperrors', { errors: [], title: null });
    this.#setupChanged();
    this.newEngagement();
    return true;
  }

  /**
   * Moves aircraft `player`'s start (a drag in the arena) while the engagement is at
   * its start; the other aircraft keeps where it is. No reset, so the drag stays live.
   * @param {1 | 2} player
   * @param {{ x: number, y: number, heading: number, bank?: number }} start
   */
  setStart(player, start) {
    if (this.moves.length || this.replayed || !this.engagement) return;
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
    this.#setupChanged();
    this.#load(s);
    this.emit('change');
  }

  #setupChanged() {
    // The study choice follows the setup: its case, or the custom setup itself.
    this.study.follow(this.setup);
    this.emit('setupchange', { setup: cloneSetup(this.setup), text: this.setupString() });
  }

  // ------------------------------------------------------------ the engagement

  /** A fresh engagement from the setup (the start drawn from the seed or given). */
  newEngagement() {
    this.#token += 1;
    this.pool.cancel(this.groups.game);
    this.pool.cancel(this.groups.step);
    // A replay still on its way would take the arena back from the new engagement.
    this.pool.cancel(this.groups.replay);
    // The old engagement's searches are of no further use: their memory goes back.
    this.#reclaim();
    this.#current = null;
    this.replayed = null;
    this.#load(this.setup);
    this.moves = [];
    this.loop.rewind();
    this.lastDecision = [null, null];
    this.emit('cleared');
    this.human.cancel();
    this.emit('rules', { winSet: this.setup.winSet });
    this.emit('ghosts', { ghosts: [] });
    this.emit('highlight', { text: null });
    this.emit('editable', { editable: true });
    this.emit('fit');
    this.emit('change');
  }

  /**
   * The engagement of `setup` at its start, shown at t = 0.
   * @param {import('./setup/setup.js').Setup} setup
   */
  #load(setup) {
    this.engagement?.free();
    this.config = toEngagementConfig(setup);
    this.engagement = new this.wasm.Engagement(this.config);
    this.frames = this.engagement.snapshot();
    this.emit('frames', { frames: this.frames });
    this.record.reset([], this.engagement.evaluation());
    this.emit('moves', { added: -1 });
    this.emit('time', { t: 0 });
  }

  /** @param {Float64Array} chunk */
  #appendFrames(chunk) {
    const all = new Float64Array(this.frames.length + chunk.length);
    all.set(this.frames);
    all.set(chunk, this.frames.length);
    this.frames = all;
    this.emit('frames', { frames: all });
  }

  /** The time of the last frame: the engagement's time, or the replay's end. */
  #end() {
    return this.frames.length >= this.stride ? this.frames[this.frames.length - this.stride] : 0;
  }

  #outcome() {
    return this.engagement?.outcome() ?? 'ongoing';
  }

  /**
   * @param {number} t
   * @param {boolean} atEnd
   */
  #shown(t, atEnd) {
    this.emit('time', { t });
    // Scrubbed back from the outcome: the banner waits until it is shown again.
    if (!atEnd && this.#seeking) this.emit('highlight', { text: null });
    if (atEnd) {
      if (this.replayed) this.emit('highlight', { text: this.replayed.text });
      else if (this.engagement) {
        const s = this.engagement.state();
        if (s.outcome !== 'ongoing') this.emit('highlight', { text: outcomeText(s.outcome, s.time, this.setup.kGame) });
      }
    }
    this.emit('change');
  }

  /**
   * What the status line says, as data.
   * @returns {StatusInfo | null} null before the first setup
   */
  status() {
    const shown = this.loop.shown;
    if (this.replayed) {
      return { outcome: this.replayed.outcome, maneuvers: this.replayed.maneuvers, shown, time: this.#end(), deciding: false, kGame: this.setup.kGame, replay: this.replayed };
    }
    if (!this.engagement) return null;
    const s = this.engagement.state();
    return { outcome: s.outcome, maneuvers: s.maneuvers, shown, time: s.time, deciding: this.#current !== null, kGame: this.setup.kGame, replay: null };
  }

  /** True when the person may give a maneuver now (buttons and keys). */
  get canFly() {
    return this.human.side !== 0 && !this.replayed && this.engagement?.outcome() === 'ongoing';
  }

  /**
   * A decision request for `player` in the current position.
   * @param {1 | 2} player
   */
  request(player) {
    return {
      owner: this.groups.game,
      config: this.config,
      moves: this.moves,
      player,
      tactic: this.setup[`p${player}`],
      seed: mixSeed(this.setup.seed, this.moves.length, player),
      workers: this.searchWorkers,
    };
  }

  /**
   * A decision for `player` now, computed in the workers (does not step).
   * @param {1 | 2} player
   * @returns {Promise<Decision>}
   */
  decide(player) {
    // Progress carries the workers' merged tree snapshot: the tree view grows with it.
    const onProgress = (/** @type {object} */ p) => { if (!this.destroyed) this.emit('searchprogress', { player, ...p }); };
    const req = this.request(player);
    return this.pool.decide(req, { group: this.groups.game, onProgress })
      .then((d) => ({ ...d, tactic: this.setup[`p${player}`], config: req.config, moves: req.moves }));
  }

  /**
   * One decision of both sides, then the step. Resolves false when nothing moved.
   * @returns {Promise<boolean>}
   */
  #cycle() {
    if (this.#current) return this.#current;
    const engagement = this.engagement;
    if (this.replayed || !engagement || engagement.outcome() !== 'ongoing') return Promise.resolve(false);
    const token = this.#token;
    this.emit('editable', { editable: false });
    const run = (async () => {
      const choices = /** @type {const} */ ([1, 2]).map((p) => (p === this.human.side ? this.human.choose() : this.decide(p)));
      let d1;
      let d2;
      try {
        [d1, d2] = await Promise.all(choices);
      } catch (err) {
        if (err instanceof Cancelled || token !== this.#token) return false;
        throw err;
      }
      if (token !== this.#token || this.destroyed) return false;
      const ghosts = [];
      const labels = [];
      for (const d of [d1, d2]) {
        const line = d.report?.principalLine;
        if (!line || !line.length) continue;
        ghosts.push(engagement.preview(line));
        // The line spelled out by the core ("1 s: blue right, red left; ..."), for the
        // insight panel and the ghost track's time marks.
        const spelled = engagement.spellLine(line);
        /** @type {Decision} */ (d).spelled = spelled;
        labels.push(spelled.steps);
      }
      engagement.step(d1.action, d2.action);
      this.moves = [...this.moves, [d1.action, d2.action]];
      const row = engagement.lastMove();
      if (row) this.record.add(row);
      this.emit('moves', { added: 1 });
      this.#appendFrames(engagement.snapshot());
      this.emit('ghosts', { ghosts, labels });
      this.lastDecision = [d1, d2];
      for (const [p, d] of /** @type {const} */ ([[1, d1], [2, d2]])) {
        this.emit('decision', { player: p, action: d.action, report: d.report, elapsedMs: d.elapsedMs, workers: d.workers, maneuver: this.moves.length });
      }
      const outcome = engagement.outcome();
      if (outcome !== 'ongoing') this.#finish(outcome);
      return true;
    })();
    this.#current = run;
    run.finally(() => {
      if (this.#current === run) this.#current = null;
      if (this.destroyed) return;
      this.emit('change');
    }).catch(() => {});
    this.emit('change');
    return run;
  }

  /** @param {'win1' | 'win2' | 'draw'} outcome */
  #finish(outcome) {
    const s = /** @type {NonNullable<Session['engagement']>} */ (this.engagement).state();
    this.emit('outcome', { outcome, time: s.time, maneuvers: s.maneuvers });
    this.human.record(outcome);
  }

  /**
   * Tells the views (and the page) that something failed.
   * @param {unknown} err
   */
  reportError(err) {
    if (this.destroyed) return;
    this.emit('error', { message: String(/** @type {any} */ (err)?.message ?? err) });
  }

  // ------------------------------------------------------------ play

  /** Plays: maneuvers are decided one ahead of what is shown, until the outcome. */
  play() { this.loop.setPlaying(true); }

  pause() { this.loop.setPlaying(false); }

  toggle() { this.loop.setPlaying(!this.loop.playing); }

  get isPlaying() { return this.loop.playing; }

  /** Shown seconds per wall second (1000 or more: at once). */
  get speed() { return this.loop.speed; }

  set speed(v) {
    this.loop.speed = v;
    this.emit('speed', { speed: v });
  }

  /** The shown time (s). */
  get shownTime() { return this.loop.shown; }

  /** The time of the last frame flown (or replayed), s: how far `seek` goes. */
  get flownTime() { return this.#end(); }

  /**
   * Shows the engagement at time `t` (s, clamped to what has been flown) and pauses
   * there, as scrubbing a recorded game does; `play()` goes on from the shown time.
   * Emits `time` (the shown time), so every view follows.
   * @param {number} t
   */
  seek(t) {
    this.#seeking = true;
    try {
      this.loop.seek(t);
    } finally {
      this.#seeking = false;
    }
  }

  /**
   * Seconds of one maneuver (one decision period): the aircraft's time step times
   * its substeps, from the engagement's config or else the core's defaults.
   */
  get maneuverSeconds() {
    const fields = this.model.description.aircraft;
    const param = (/** @type {'dt' | 'substeps'} */ key) => {
      const given = /** @type {Record<string, number | undefined>} */ (this.config?.aircraft1 ?? {})[key];
      return given ?? Number(fields.find((f) => f.key === key)?.default);
    };
    return param('dt') * param('substeps');
  }

  /** One maneuver of both sides (decided in the workers), then its animation. */
  async step() {
    if (this.replayed) return false;
    try {
      const moved = await this.#cycle();
      if (moved) this.loop.animate();
      return moved;
    } catch (err) {
      this.reportError(err);
      return false;
    }
  }

  /** Back to the start of the setup: a running study stops too (a setup change keeps
   * it, since it plays its own saved setup). */
  reset() {
    this.pause();
    if (this.study.running) this.study.cancel();
    this.newEngagement();
  }

  // ------------------------------------------------------------ human play

  /**
   * Who flies: aircraft 1 or 2, or 0 for nobody; a reset follows.
   * @param {0 | 1 | 2} side
   */
  setHumanSide(side) {
    this.human.side = side;
    this.reset();
  }

  /**
   * Turn by turn, or real time (one maneuver a second); a reset follows.
   * @param {'turn' | 'realtime'} mode
   */
  setHumanMode(mode) {
    this.human.mode = mode;
    this.reset();
  }

  /**
   * The person's maneuver (from a key or a button). While idle it starts the next
   * maneuver (in real time it is the first choice of that second).
   * @param {Maneuver} action
   */
  humanInput(action) {
    const h = this.human;
    if (!h.side || this.replayed) return;
    if (h.input(action)) return;
    if (this.#outcome() !== 'ongoing' || this.#current) return;
    h.startWith(action);
    this.step();
    if (h.mode === 'realtime') this.play();
  }

  // ------------------------------------------------------------ replays

  /**
   * Replays game `index` of a study in the arena, exactly as the study played it.
   * @param {import('../pkg/smcts_dogfight.js').StudyConfig} config
   * @param {number} index
   */
  async replay(config, index) {
    try {
      const r = await this.pool.replay(config, index, { group: this.groups.replay });
      if (this.destroyed) return;
      this.pause();
      this.#token += 1;
      this.pool.cancel(this.groups.game);
      this.pool.cancel(this.groups.step);
      this.#current = null;
      this.human.cancel();
      const end = r.frames[r.frames.length - this.stride];
      this.replayed = { index, outcome: r.outcome, maneuvers: r.maneuvers.length, text: /** @type {string} */ (outcomeText(r.outcome, r.winTime ?? end, config.kGame ?? this.setup.kGame)), config };
      this.frames = r.frames;
      this.emit('frames', { frames: r.frames });
      this.record.reset(r.moves, r.startEvaluation);
      this.emit('moves', { added: -1 });
      // The study's win set, which may not be the setup's.
      this.emit('rules', { winSet: config.winSet ? { ...this.setup.winSet, ...config.winSet } : this.setup.winSet });
      this.emit('ghosts', { ghosts: [] });
      this.emit('highlight', { text: null });
      this.emit('editable', { editable: false });
      this.emit('fit');
      this.loop.rewind();
      this.emit('time', { t: 0 });
      this.emit('cleared');
      this.emit('change');
      this.emit('replaystart', { index });
      this.play();
    } catch (e) {
      // Cancelled by a reset or a new setup: nothing went wrong.
      if (!(e instanceof Cancelled)) this.reportError(e);
    }
  }

  /** Frees this session's searches in the workers (decisions' trees, step searches);
   * a worker that grew large is then replaced, which gives its memory back. */
  #reclaim() {
    this.pool.reclaim([this.groups.game, this.groups.step]).catch(() => {});
  }

  /** Stops everything this session runs and frees what it holds. */
  destroy() {
    if (this.destroyed) return;
    this.destroyed = true;
    this.loop.destroy();
    this.#token += 1;
    for (const g of Object.values(this.groups)) this.pool.cancel(g);
    this.#reclaim();
    this.clock.cancelAll();
    this.study.destroy();
    this.human.clearListeners();
    this.engagement?.free();
    this.engagement = null;
    this.clearListeners();
  }
}
