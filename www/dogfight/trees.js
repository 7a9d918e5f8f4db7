// @ts-check
/**
 * What the tree views ask of one session. Of a decided tree: a node's detail, merged
 * from the workers that still hold that search, and a line flown as the arena's ghost
 * track. Of the step mode: whether a side's tactic searches (and why it cannot be
 * stepped now), one more traced iteration of the search that side would run at the
 * current position, the end of that search in its worker, and a traced playout as the
 * ghost track. `StepMode` (tree/iteration-step.js) takes it as its `source`.
 */

import { mixSeed } from '../engine/pool.js';

/**
 * What the tree views' source reads of its session (structural, so that this module need not
 * import the session: the session imports it).
 * @typedef {object} StepHost
 * @property {import('./setup/setup.js').Setup} setup
 * @property {typeof import('../pkg/smcts_dogfight.js')} wasm
 * @property {{ side: 0 | 1 | 2 }} human
 * @property {unknown} replayed the study game shown, if any
 * @property {InstanceType<typeof import('../pkg/smcts_dogfight.js').Engagement> | null} engagement
 * @property {(player: 1 | 2) => { config: unknown, moves: unknown, tactic: string, seed: number }} request
 * @property {[any, any]} lastDecision each side's last decision (its tree, position and workers)
 * @property {import('../engine/pool.js').Pool} pool
 * @property {{ game: string, step: string }} groups
 * @property {(type: string, detail?: unknown) => void} emit
 */

export class Trees {
  /** @type {StepHost} */
  #host;
  /** Whether a tactic searches, by tactic string. @type {Map<string, boolean>} */
  #searches = new Map();

  /** @param {StepHost} host */
  constructor(host) {
    this.#host = host;
  }

  /**
   * The detail of node `path` (joint actions from the root) of the tree shown for
   * `player`'s last decision, merged from the workers that still hold that search;
   * null when the decision had no tree.
   * @param {1 | 2} player
   * @param {Array<[number, number]>} path
   * @returns {Promise<unknown>}
   */
  nodeDetail(player, path) {
    const s = this.#host;
    const d = s.lastDecision[player - 1];
    if (!d?.tree) return Promise.resolve(null);
    return s.pool.nodeDetail({ owner: s.groups.game, config: d.config, moves: d.moves, player, path, workers: d.workers, tactic: d.tactic }, { group: s.groups.game });
  }

  /**
   * Flies `line` (joint actions) from the position of `player`'s last decision as the
   * arena's ghost track.
   * @param {1 | 2} player
   * @param {Array<[number, number]>} line
   */
  showLine(player, line) {
    const s = this.#host;
    const d = s.lastDecision[player - 1];
    if (!d?.moves || !line.length) return;
    const e = new s.wasm.Engagement(/** @type {any} */ (d.config));
    try {
      for (const [a1, a2] of d.moves) e.step(a1, a2);
      s.emit('ghosts', { ghosts: [e.preview(line)], labels: [e.spellLine(line).steps] });
    } finally {
      e.free();
    }
  }

  /**
   * Whether `player`'s tactic searches (the step mode has a search to step) and, if
   * it cannot be stepped now, why (`why` null when it can): nobody flies it by hand, no
   * study game is replayed and the engagement is not over.
   * @param {1 | 2} player
   * @returns {{ searches: boolean, why: string | null }}
   */
  stepState(player) {
    const s = this.#host;
    const tactic = s.setup[`p${player}`];
    let searches = this.#searches.get(tactic);
    if (searches === undefined) {
      try {
        searches = s.wasm.parseTactic(tactic).search === true;
      } catch {
        searches = false;
      }
      // Read at every change (every animation frame while playing): asked once a tactic.
      if (this.#searches.size > 16) this.#searches.clear();
      this.#searches.set(tactic, searches);
    }
    if (!searches || s.human.side === player) return { searches: false, why: 'This side does not search.' };
    if (s.replayed) return { searches, why: 'A study game is replayed: reset to step a search.' };
    if (!s.engagement || s.engagement.outcome() !== 'ongoing') return { searches, why: 'The engagement is over: there is nothing left to search.' };
    return { searches, why: null };
  }

  /**
   * One more iteration of the search `player` would run at the current position (its
   * tactic, the seed of the first worker of its next decision), traced phase by phase
   * by the core (`Search.iterateTraced` in a worker); `done` is how many iterations of
   * it were seen so far (0: a fresh search). Resolves with `{ trace, tree, report }`.
   * @param {1 | 2} player
   * @param {number} done
   */
  stepIteration(player, done) {
    const s = this.#host;
    const r = s.request(player);
    const req = { owner: s.groups.step, config: r.config, moves: r.moves, player, tactic: r.tactic, seed: mixSeed(r.seed, 0), done };
    return s.pool.step(/** @type {any} */ (req), { group: s.groups.step });
  }

  /**
   * Frees `player`'s stepped search in its worker.
   * @param {1 | 2} player
   */
  stepEnd(player) {
    this.#host.pool.stepEnd(player, this.#host.groups.step);
  }

  /**
   * Flies `line` (a traced iteration's joint actions from the current position) as the
   * arena's ghost track.
   * @param {Array<[number, number]>} line
   */
  showPlayout(line) {
    const s = this.#host;
    if (!s.engagement || s.replayed) return;
    const e = s.engagement;
    s.emit('ghosts', line.length ? { ghosts: [e.preview(line)], labels: [e.spellLine(line).steps] } : { ghosts: [] });
  }
}
