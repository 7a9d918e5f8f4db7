// @ts-check
/**
 * The play loop: the shown time running toward the flown time at `speed`, and, while
 * playing, the next maneuver asked for as soon as the shown time has caught up, so
 * that at most one maneuver is decided ahead of what is shown. It knows nothing of
 * the engagement but what its `Flight` tells it, and runs on an injected clock.
 */

import { Emitter } from '../shared/emitter.js';

/** How close the shown time must be to the flown end to count as there (s). */
const AT_END = 1e-9;

/**
 * What the loop plays.
 * @typedef {object} Flight
 * @property {() => number} end the time of the last flown frame (s)
 * @property {() => boolean} over nothing more will be flown (an outcome, or a replay)
 * @property {() => Promise<unknown>} cycle flies one more maneuver
 * @property {() => number} epoch changes when the flight is replaced: a loop of an
 *   older epoch stops
 * @property {(err: unknown) => void} failed a cycle threw
 */

/**
 * Events: `time` `{ t, atEnd }` at each animation frame that moved the shown time,
 * `playing` `{ playing }` when play starts or stops.
 */
export class PlayLoop extends Emitter {
  /** The shown time (s). */
  shown = 0;
  /** Shown seconds per wall second; 1000 or more jumps to the end at once. */
  speed = 1;
  playing = false;
  #animating = false;
  /** Bumps at each seek: an animation of an older run stops. */
  #seeks = 0;
  #destroyed = false;
  #clock;
  #flight;

  /** @param {{ clock: import('../shared/clock.js').Clock, flight: Flight }} o */
  constructor({ clock, flight }) {
    super();
    this.#clock = clock;
    this.#flight = flight;
  }

  /** @param {boolean} on */
  setPlaying(on) {
    this.playing = on && !this.#destroyed;
    this.emit('playing', { playing: this.playing });
    if (this.playing) {
      this.animate();
      this.#run();
    }
  }

  /** Shows time 0 again (the animation picks up from there). */
  rewind() {
    this.shown = 0;
  }

  /**
   * Shows time `t` (clamped to the flown part) and stays there: play stops, and an
   * animation toward the end (after a step) stops too.
   * @param {number} t
   */
  seek(t) {
    const end = this.#flight.end();
    this.shown = Math.min(end, Math.max(0, Number.isFinite(t) ? t : 0));
    if (this.playing) this.setPlaying(false);
    this.#seeks += 1;
    this.#animating = false;
    this.emit('time', { t: this.shown, atEnd: this.shown >= end - AT_END });
  }

  /** Runs the shown time toward the flown end (until it is there, or while playing). */
  animate() {
    if (this.#animating || this.#destroyed) return;
    this.#animating = true;
    const seeks = this.#seeks;
    /** @type {number | null} */
    let last = null;
    /** @param {number} now */
    const tick = (now) => {
      if (this.#destroyed || seeks !== this.#seeks) return;
      const end = this.#flight.end();
      if (last !== null && this.shown < end) {
        this.shown = this.speed >= 1000 ? end : Math.min(end, this.shown + ((now - last) / 1000) * this.speed);
        this.emit('time', { t: this.shown, atEnd: this.shown >= end });
      }
      last = now;
      if (this.playing || this.shown < end) this.#clock.frame(tick);
      else this.#animating = false;
    };
    this.#clock.frame(tick);
  }

  async #run() {
    const f = this.#flight;
    const epoch = f.epoch();
    while (this.playing && epoch === f.epoch() && !this.#destroyed) {
      if (this.shown < f.end() - AT_END) {
        await this.#nextFrame();
        continue;
      }
      if (f.over()) break;
      try {
        await f.cycle();
      } catch (err) {
        f.failed(err);
        break;
      }
    }
    if (epoch === f.epoch() && this.playing && !this.#destroyed && f.over() && this.shown >= f.end() - AT_END) {
      this.setPlaying(false);
    }
  }

  /** @returns {Promise<void>} */
  #nextFrame() {
    return new Promise((resolve) => { this.#clock.frame(() => resolve()); });
  }

  /** Stops for good (pending frames are the clock owner's to cancel). */
  destroy() {
    this.#destroyed = true;
    this.playing = false;
    this.clearListeners();
  }
}
