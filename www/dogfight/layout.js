// @ts-check
/**
 * Which panels and controls of the playground's markup (markup.js) show: the
 * widget's `show` and `controls`. Kept apart from playground.js so that a widget can
 * lay out its loading view before the playground's modules have arrived.
 */

import { byId, partOf } from '../shared/dom.js';

/** The panels a widget may show (`data-part` in the markup). */
export const PANELS = Object.freeze(['arena', 'insight', 'study', 'setup', 'about']);

/**
 * What a widget shows: `controls` none (no toolbar), minimal (the toolbar without the
 * expert knobs) or full (everything, with human play); `arenaHeight` a CSS length, or
 * '' for the responsive default.
 * @typedef {{ controls: 'none' | 'minimal' | 'full', show: Set<string>, arenaHeight?: string }} Layout
 */

/**
 * Shows and hides the panels and controls of the playground markup in `c` (also the
 * loading view's, so that it takes the room the playground will).
 * @param {ParentNode} c
 * @param {Layout} layout
 */
export function applyLayout(c, { controls, show, arenaHeight = '' }) {
  for (const name of PANELS) {
    const el = partOf(c, name);
    if (el) el.hidden = !show.has(name);
  }
  const toolbar = partOf(c, 'toolbar');
  if (toolbar) toolbar.hidden = controls === 'none';
  const human = partOf(c, 'human');
  if (human) human.hidden = controls !== 'full';
  // The step mode belongs to the insight (a side's search, one iteration at a time);
  // the move list is the full widget's, as the chart is.
  const step = partOf(c, 'step');
  if (step) step.hidden = !show.has('insight');
  const moves = partOf(c, 'moves');
  if (moves) moves.hidden = controls !== 'full' || !show.has('arena');
  // The timeline is a control; the chart under it is for the full widget only.
  const timeline = partOf(c, 'timeline');
  if (timeline) timeline.hidden = controls === 'none';
  const chart = partOf(c, 'eval');
  if (chart) chart.hidden = controls !== 'full';
  for (const id of ['search-workers', 'fit']) {
    const el = byId(c, id);
    /** @type {HTMLElement} */ (el.closest('label') ?? el).hidden = controls !== 'full';
  }
  // The tabs beside the arena follow what is shown (views/tabs-view.js).
  c.querySelector('#panel-tabs')?.dispatchEvent(new Event('layoutchange'));
  const wrap = c.querySelector('.arena-wrap');
  if (wrap instanceof HTMLElement) {
    // CSSOM, not a style attribute, so a strict CSP (no inline styles) is fine.
    wrap.style.height = arenaHeight;
    wrap.style.aspectRatio = arenaHeight ? 'auto' : '';
  }
}

