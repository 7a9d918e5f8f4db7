// @ts-check
// The widget's matrix mode (<smcts-dogfight mode="matrix" game="rps" policy="rm" seed="1">):
// the lab and the convergence panel (matrix-panel.js) on one game, run in the shared
// worker pool. The search runs by itself the first time the widget is on screen, so a
// reader meets a finished run, not two empty charts; `onHash` hears the state's matrix
// hash after every change (the widget's "Open in the playground" link carries it).

import { renderMatrixPanel, checkedState } from './matrix-panel.js';

export class MatrixWidget {
  /**
   * @param {HTMLElement} container
   * @param {{ wasm: typeof import('../pkg/smcts_dogfight.js'), pool: import('../engine/pool.js').Pool, host: HTMLElement, onHash?: (hash: string) => void }} o
   */
  constructor(container, { wasm, pool, host, onHash }) {
    const text = (/** @type {string} */ k) => {
      const v = host.getAttribute(k);
      return v === null ? undefined : v.trim();
    };
    const seedText = text('seed');
    /** @type {{ key: string, value: string, message: string }[]} */
    const unread = [];
    const seed = seedText === undefined ? undefined : /^\d{1,20}$/.test(seedText) ? Number(seedText) : NaN;
    const initial = checkedState(wasm, {
      game: text('game') || undefined,
      policy: text('policy')?.toLowerCase() || undefined,
      seed,
      errors: unread,
    });
    this.box = document.createElement('div');
    container.replaceChildren(this.box);
    /** @type {ReturnType<typeof renderMatrixPanel> | null} */
    this.panel = renderMatrixPanel(this.box, { wasm, pool, initial, onHash });
    onHash?.(this.panel.hash());
    // Run once on screen (at once where there is no IntersectionObserver).
    /** @type {IntersectionObserver | null} */
    this.observer = null;
    if (typeof IntersectionObserver === 'function') {
      this.observer = new IntersectionObserver((entries) => {
        if (!entries.some((e) => e.isIntersecting)) return;
        this.observer?.disconnect();
        this.observer = null;
        this.panel?.run();
      });
      this.observer.observe(host);
    } else this.panel.run();
  }

  destroy() {
    this.observer?.disconnect();
    this.observer = null;
    this.panel?.destroy();
    this.panel = null;
  }
}
