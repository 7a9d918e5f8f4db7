// @ts-check
/**
 * What a screen reader hears and reads: a polite live region written once per
 * decision ("Maneuver 3: blue right, red left") and once at the outcome, when the
 * animation reaches it (never at every animation frame, as the status line changes),
 * and the arena canvas's text alternative (aria-describedby): where the aircraft are,
 * the range and, once shown, the outcome, rewritten at most once per second of shown
 * time and of wall time.
 */

import { frameIndexAt, aircraftAtFrame } from '../arena/arena.js';
import { NAMES, explanationShown, geometryAt, geometryOf, layoutOf, outcomeSummary, rulesShown } from '../explain.js';

/** Least wall time between two writes of the live region or the description, ms. */
const MIN_GAP_MS = 1000;

/**
 * A writer of an element's text that writes at most once per `MIN_GAP_MS`: a text
 * that comes sooner waits, and a later one replaces it.
 * @param {HTMLElement} el
 * @param {import('../../shared/clock.js').Clock} clock
 */
function throttled(el, clock) {
  let last = -Infinity;
  /** @type {string | null} */
  let pending = null;
  /** @type {number | undefined} */
  let timer;
  const flush = () => {
    timer = undefined;
    if (pending === null) return;
    el.textContent = pending;
    pending = null;
    last = clock.now();
  };
  return {
    /** @param {string} text */
    write(text) {
      if (text === el.textContent && pending === null) return;
      pending = text;
      const wait = last + MIN_GAP_MS - clock.now();
      if (wait <= 0) flush();
      else if (timer === undefined) timer = clock.timeout(flush, wait);
    },
    /** Drops what waits (a new game). */
    drop() {
      pending = null;
      clock.cancelTimeout(timer);
      timer = undefined;
    },
  };
}

/**
 * The arena's description at one frame.
 * @param {Float64Array} frames
 * @param {import('../arena/geometry.js').FrameLayout} layout the frames' layout (the core's)
 * @param {number} index
 * @param {NonNullable<ReturnType<typeof geometryAt>>} g
 * @param {string | null} outcome the outcome in words, once shown
 * @returns {string}
 */
export function arenaDescription(frames, layout, index, g, outcome) {
  const at = (/** @type {1 | 2} */ p) => {
    const a = aircraftAtFrame(frames, index, p, layout);
    const heading = ((a.heading * 180) / Math.PI).toFixed(0);
    return `${NAMES[p - 1].toLowerCase()} at x ${a.x.toFixed(1)} m, y ${a.y.toFixed(1)} m, heading ${heading}°`;
  };
  const text = `At t = ${g.t.toFixed(0)} s: ${at(1)}; ${at(2)}; range ${g.range.toFixed(1)} m.`;
  return outcome ? `${text} ${outcome}.` : text;
}

/**
 * @param {{ live: HTMLElement, description: HTMLElement }} els the live region and the
 *   canvas's description
 * @param {import('../session.js').Session} session
 * @returns {{ say(text: string): void, destroy(): void }}
 */
export function bindAnnouncer({ live, description }, session) {
  const speak = throttled(live, session.clock);
  const describe = throttled(description, session.clock);
  /** The explanation already announced. @type {object | null} */
  let announced = null;
  let describedSecond = NaN;
  /** @type {string | null} */
  let describedOutcome = null;
  const onDecision = ({ player, maneuver }) => {
    if (player !== 2) return;
    const [d1, d2] = session.lastDecision;
    if (d1 && d2) speak.write(`Maneuver ${maneuver}: blue ${d1.action}, red ${d2.action}`);
  };
  /** @param {number} t */
  const onTime = (t) => {
    let e = null;
    try {
      e = explanationShown(session);
    } catch (err) {
      session.reportError(err);
    }
    const outcome = e ? outcomeSummary(e) : null;
    if (e && e !== announced) {
      announced = e;
      speak.write(outcome ?? '');
    }
    const second = Math.floor(t);
    if (second === describedSecond && outcome === describedOutcome) return;
    const frames = session.frames;
    if (!frames.length) return;
    let g;
    try {
      const geometry = geometryOf(session.wasm, frames, rulesShown(session).winSet);
      const index = Math.max(0, frameIndexAt(frames, t, session.stride));
      g = geometryAt(geometry, index, layoutOf(session.wasm).geometry);
      if (!g) return;
      describedSecond = second;
      describedOutcome = outcome;
      describe.write(arenaDescription(frames, layoutOf(session.wasm).frames, index, g, outcome));
    } catch (err) {
      session.reportError(err);
    }
  };
  const offs = [
    session.on('decision', onDecision),
    session.on('time', ({ t }) => onTime(t)),
    session.on('cleared', () => {
      speak.drop();
      announced = null;
      describedSecond = NaN;
    }),
  ];
  return {
    /** Says `text` politely (the step mode's phases), throttled like the rest.
     * @param {string} text */
    say(text) { speak.write(text); },
    destroy() {
      for (const off of offs) off();
      speak.drop();
      describe.drop();
    },
  };
}
