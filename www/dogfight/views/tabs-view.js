// @ts-check
/**
 * The tabs of the panel beside the arena (Setup, Insight, Step, Study, Play): the
 * WAI-ARIA tabs pattern (one tab in the Tab order, arrows, Home and End move between
 * tabs and show them). A tab whose panel the layout hides (a widget's `show`) is
 * hidden with it; with one panel or none left, the tab row goes. The panel shown is
 * on the side's `data-tab` (tests and scripts read it there).
 *
 * Which tab shows follows what is being done where it can be seen: the first prompt
 * to fly a maneuver in a game shows Play (its buttons, prompt and advice), a replayed
 * study game keeps Study (the arena beside it plays the game).
 */

import { byId, listener } from '../../shared/dom.js';

/** The tabs in their order. */
export const TABS = Object.freeze(['setup', 'insight', 'step', 'study', 'play']);

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ show(name: string, o?: { focus?: boolean }): void, refresh(): void, destroy(): void }}
 */
export function bindTabs(root, session, { signal }) {
  const on = listener(signal);
  const side = byId(root, 'side');
  const list = byId(root, 'panel-tabs');
  /** @param {string} name */
  const tab = (name) => /** @type {HTMLElement} */ (list.querySelector(`[data-panel-tab="${name}"]`));
  /** @param {string} name */
  const panel = (name) => /** @type {HTMLElement} */ (side.querySelector(`[data-tab-panel="${name}"]`));
  /** A tab is offered when the layout shows what its panel holds. @param {string} name */
  const offered = (name) => {
    const inner = panel(name)?.querySelector('[data-part]');
    return inner instanceof HTMLElement && !inner.hidden;
  };
  let current = 'setup';

  /** @param {string} name @param {{ focus?: boolean }} [o] */
  const show = (name, { focus = false } = {}) => {
    if (!TABS.includes(name) || !offered(name)) return;
    current = name;
    for (const n of TABS) {
      const selected = n === name;
      const t = tab(n);
      t.setAttribute('aria-selected', String(selected));
      t.tabIndex = selected ? 0 : -1;
      panel(n).hidden = !selected;
    }
    side.dataset.tab = name;
    if (focus) tab(name).focus();
    // Canvases in the panel now shown are laid out again by their resize observers.
  };
  const refresh = () => {
    const names = TABS.filter(offered);
    for (const n of TABS) tab(n).hidden = !names.includes(n);
    list.hidden = names.length < 2;
    if (!names.includes(current) && names.length) show(names[0]);
    else if (!names.length) for (const n of TABS) panel(n).hidden = true;
    else show(current);
  };

  on(list, 'click', (/** @type {MouseEvent} */ e) => {
    const t = /** @type {Element} */ (e.target).closest('[data-panel-tab]');
    if (t instanceof HTMLElement && t.dataset.panelTab) show(t.dataset.panelTab);
  });
  on(list, 'layoutchange', refresh);
  on(list, 'keydown', (/** @type {KeyboardEvent} */ e) => {
    const names = TABS.filter(offered);
    const i = names.indexOf(current);
    const next = e.key === 'ArrowRight' ? i + 1 : e.key === 'ArrowLeft' ? i - 1 : e.key === 'Home' ? 0 : e.key === 'End' ? names.length - 1 : null;
    if (next === null || !names.length) return;
    e.preventDefault();
    e.stopPropagation();
    show(names[(next + names.length) % names.length], { focus: true });
  });
  // The first prompt of a game shows the buttons; later ones leave the tab chosen.
  let prompted = false;
  const offs = [
    session.human.on('prompt', () => {
      if (!prompted) show('play');
      prompted = true;
    }),
    session.on('cleared', () => { prompted = false; }),
  ];
  refresh();
  return {
    show,
    refresh,
    destroy() { for (const off of offs) off(); },
  };
}
