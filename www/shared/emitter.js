// @ts-check
/**
 * What the session and its managers tell their views: named events with one detail
 * each. Smaller than EventTarget (no event objects), and a listener that throws is
 * reported without stopping the others or the session that emitted.
 */

/** @typedef {(detail: any) => void} Listener */

export class Emitter {
  /** @type {Map<string, Set<Listener>>} */
  #listeners = new Map();

  /**
   * Calls `fn(detail)` on every `type` event until the returned function is called.
   * @param {string} type
   * @param {Listener} fn
   * @returns {() => void} unsubscribes
   */
  on(type, fn) {
    let set = this.#listeners.get(type);
    if (!set) this.#listeners.set(type, (set = new Set()));
    set.add(fn);
    return () => set.delete(fn);
  }

  /**
   * Tells every listener of `type`, in the order they subscribed.
   * @param {string} type
   * @param {any} [detail]
   */
  emit(type, detail) {
    const set = this.#listeners.get(type);
    if (!set) return;
    for (const fn of [...set]) {
      try {
        fn(detail);
      } catch (err) {
        // As EventTarget does: the error surfaces, the emitter carries on.
        queueMicrotask(() => { throw err; });
      }
    }
  }

  /** Forgets every listener (the emitter's owner is going away). */
  clearListeners() {
    this.#listeners.clear();
  }
}
