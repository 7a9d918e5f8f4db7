// @ts-check
/**
 * A person flying one aircraft against the AI: their maneuver as a decision of the
 * engagement cycle, either turn by turn (the cycle waits for them) or in real time
 * (one maneuver a second; no choice in time is a hold), and the score of their games.
 * Both sides commit at the same time: the AI's decision is asked for without the
 * person's, as in the paper's simultaneous-move game.
 */

import { Emitter } from '../shared/emitter.js';

/** A person's maneuver, as the session records a decision. @typedef {{ action: import('../pkg/smcts_dogfight.js').Maneuver, report: null, tactic: 'human', elapsedMs: 0, workers: 0 }} HumanDecision */

/** How long a real-time maneuver waits for the person (ms). */
export const REALTIME_MS = 1000;

/**
 * Events: `prompt` `{ mode }` when a maneuver is asked for, `flew` `{ action }` when it
 * is given, `chosen` `{ action | null }` when the real-time choice changes, `score`
 * `{ you, ai, draws }` after each game the person flew.
 */
export class HumanPlayer extends Emitter {
  /** The aircraft flown: 1, 2, or 0 for nobody. @type {0 | 1 | 2} */
  side = 0;
  /** @type {'turn' | 'realtime'} */
  mode = 'turn';
  score = { you: 0, ai: 0, draws: 0 };
  /** @type {{ done: (action: import('../pkg/smcts_dogfight.js').Maneuver) => void } | null} */
  #pending = null;
  /** The real-time choice so far. @type {import('../pkg/smcts_dogfight.js').Maneuver | null} */
  #choice = null;
  /** A maneuver given while idle, for the next decision. @type {import('../pkg/smcts_dogfight.js').Maneuver | null} */
  #preset = null;
  /** @type {number | undefined} */
  #deadline;
  #clock;

  /** @param {{ clock: import('../shared/clock.js').Clock }} o */
  constructor({ clock }) {
    super();
    this.#clock = clock;
  }

  /** True while a maneuver is being waited for. */
  get waiting() {
    return this.#pending !== null;
  }

  /**
   * The person's maneuver for the next decision.
   * @returns {Promise<HumanDecision>}
   */
  choose() {
    return new Promise((resolve) => {
      /** @param {import('../pkg/smcts_dogfight.js').Maneuver} action */
      const done = (action) => {
        if (this.#pending !== pending) return;
        this.#clock.cancelTimeout(this.#deadline);
        this.#pending = null;
        this.#choice = null;
        this.emit('chosen', { action: null });
        this.emit('flew', { action });
        resolve({ action, report: null, tactic: 'human', elapsedMs: 0, workers: 0 });
      };
      const pending = { done };
      this.#pending = pending;
      if (this.#preset) {
        const a = this.#preset;
        this.#preset = null;
        done(a);
        return;
      }
      if (this.mode === 'realtime') {
        this.#deadline = this.#clock.timeout(() => done(this.#choice ?? 'hold'), REALTIME_MS);
      }
      this.emit('prompt', { mode: this.mode });
    });
  }

  /**
   * A maneuver from a key or a button while one is waited for: in turn mode it is the
   * decision, in real time the choice so far. False when none is waited for.
   * @param {import('../pkg/smcts_dogfight.js').Maneuver} action
   * @returns {boolean}
   */
  input(action) {
    if (!this.#pending) return false;
    if (this.mode === 'realtime') {
      this.#choice = action;
      this.emit('chosen', { action });
    } else this.#pending.done(action);
    return true;
  }

  /**
   * A maneuver given while idle: the first choice of the decision it starts.
   * @param {import('../pkg/smcts_dogfight.js').Maneuver} action
   */
  startWith(action) {
    if (this.mode === 'turn') this.#preset = action;
    else this.#choice = action;
  }

  /** Forgets a waited-for maneuver (its engagement is gone) and any early choice. */
  cancel() {
    this.#clock.cancelTimeout(this.#deadline);
    this.#pending = null;
    this.#choice = null;
    this.#preset = null;
  }

  /**
   * Counts a finished game for the score (games nobody flew do not count).
   * @param {'win1' | 'win2' | 'draw'} outcome
   */
  record(outcome) {
    const side = this.side;
    if (!side) return;
    if (outcome === 'draw') this.score.draws += 1;
    else if (outcome === `win${side}`) this.score.you += 1;
    else this.score.ai += 1;
    this.emit('score', { ...this.score });
  }
}
