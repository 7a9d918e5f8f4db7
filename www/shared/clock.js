// @ts-check
/**
 * The time the session runs on: animation frames, timeouts and a monotonic now, behind
 * one interface so that tests drive the session with a clock of their own. `tracked`
 * remembers what is pending, so an owner going away cancels all of it at once.
 */

/**
 * @typedef {object} Clock
 * @property {() => number} now milliseconds, monotonic
 * @property {(fn: (now: number) => void) => number} frame calls `fn` before the next paint
 * @property {(id: number) => void} cancelFrame
 * @property {(fn: () => void, ms: number) => number} timeout calls `fn` after `ms`
 * @property {(id: number | undefined) => void} cancelTimeout
 */

/** The browser's clock (the globals are looked up at each call, so Node can import this). @type {Clock} */
export const browserClock = Object.freeze({
  now: () => performance.now(),
  frame: (fn) => requestAnimationFrame(fn),
  cancelFrame: (id) => cancelAnimationFrame(id),
  timeout: (fn, ms) => /** @type {number} */ (/** @type {unknown} */ (setTimeout(fn, ms))),
  cancelTimeout: (id) => clearTimeout(id),
});

/**
 * `clock` with its pending frames and timeouts remembered; `cancelAll()` cancels them.
 * @param {Clock} clock
 * @returns {Clock & { cancelAll(): void, pending(): number }}
 */
export function tracked(clock) {
  const frames = new Set();
  const timeouts = new Set();
  return {
    now: () => clock.now(),
    frame(fn) {
      const id = clock.frame((now) => {
        frames.delete(id);
        fn(now);
      });
      frames.add(id);
      return id;
    },
    cancelFrame(id) {
      frames.delete(id);
      clock.cancelFrame(id);
    },
    timeout(fn, ms) {
      const id = clock.timeout(() => {
        timeouts.delete(id);
        fn();
      }, ms);
      timeouts.add(id);
      return id;
    },
    cancelTimeout(id) {
      if (id === undefined) return;
      timeouts.delete(id);
      clock.cancelTimeout(id);
    },
    cancelAll() {
      for (const id of frames) clock.cancelFrame(id);
      for (const id of timeouts) clock.cancelTimeout(id);
      frames.clear();
      timeouts.clear();
    },
    pending: () => frames.size + timeouts.size,
  };
}
