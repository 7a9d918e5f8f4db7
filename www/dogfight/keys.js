// @ts-check
/**
 * The playground's keyboard shortcuts: space play / pause (on the timeline too), n
 * step, r reset; when a person flies, ← ↓ → or A S D (the arena handles its own keys:
 * 0 fit, arrows pan).
 */

const FLY = /** @type {Record<string, import('../pkg/smcts_dogfight.js').Maneuver>} */ ({
  ArrowLeft: 'left', a: 'left', A: 'left',
  ArrowDown: 'hold', s: 'hold', S: 'hold',
  ArrowRight: 'right', d: 'right', D: 'right',
});

/**
 * Listens on `target` (capturing, so that the flying keys win over scrolling).
 * @param {object} o
 * @param {EventTarget} o.target where keys are heard (the page: window)
 * @param {Node} o.container the playground: without `globalKeys`, only keys from inside it count
 * @param {boolean} o.globalKeys
 * @param {import('./session.js').Session} o.session
 * @param {AbortSignal} o.signal
 */
export function bindKeys({ target, container, globalKeys, session, signal }) {
  target.addEventListener('keydown', (e) => {
    const ev = /** @type {KeyboardEvent} */ (e);
    const path = ev.composedPath?.() ?? [ev.target];
    const t = path[0];
    if (!globalKeys && !path.includes(container)) return;
    // A playground out of sight (the page's other tab is shown) hears no shortcut.
    if (container instanceof Element && container.closest('[hidden]')) return;
    // Typing in a field is not a shortcut. A slider (the timeline) keeps its arrow and
    // page keys, but does nothing with space: there it plays and pauses as anywhere.
    const slider = t instanceof HTMLInputElement && t.type === 'range';
    if (slider && ev.key !== ' ') return;
    if (t instanceof HTMLElement && !slider && (t.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA'].includes(t.tagName))) return;
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (session.human.side && Object.hasOwn(FLY, ev.key)) {
      ev.preventDefault();
      ev.stopPropagation();
      session.humanInput(FLY[ev.key]);
      return;
    }
    // A focused button or link already acts on space and Enter, and so does an element
    // that says it handles them itself (a row of the move list).
    if (t instanceof HTMLElement && (['BUTTON', 'A', 'SUMMARY'].includes(t.tagName) || 'ownKeys' in t.dataset) && (ev.key === ' ' || ev.key === 'Enter')) return;
    if (ev.key === ' ') {
      ev.preventDefault();
      session.toggle();
    } else if (ev.key === 'n') session.step();
    else if (ev.key === 'r') session.reset();
  }, { capture: true, signal });
}
