// @ts-check
/**
 * Small, dependency-free canvas charts for the playground.
 *
 * Every draw function sizes the canvas backing store to its CSS box times
 * `devicePixelRatio` (crisp on high-DPI screens), reads its colours from CSS custom
 * properties on the canvas at each call (so a theme switch only needs a redraw), and
 * draws a "no data" state instead of throwing on empty or degenerate input. Call the
 * draw function again after the canvas is resized.
 *
 * Give each canvas a CSS width and height (e.g. `width: 100%; height: 220px`): the
 * backing store is derived from the CSS box, so a canvas sized only by its `width` /
 * `height` attributes is pinned to that size once (see `fitCanvas`).
 *
 * One module per chart (outcome-bars.js, heatmap.js, action-bars.js) on what they
 * share (canvas/chart-base.js); colours are canvas/colour.js, ticks canvas/ticks.js, the
 * canvas plumbing canvas/canvas.js, number formats shared/format.js. This module
 * re-exports them all, with the principal line's text, for the page and the tests.
 */

import { maneuverAbbrev } from '../maneuver-names.js';
import { DASH } from '../../shared/format.js';

export { maneuverAbbrev };
export * from '../../canvas/colour.js';
export * from '../../canvas/ticks.js';
export * from './outcome-bars.js';
export * from './heatmap.js';
export * from './action-bars.js';

const DEFAULT_ACTIONS = ['left', 'hold', 'right'];

/**
 * The principal line (joint actions `[a1, a2]` from the root down, as in
 * `SearchReport.principalLine`) as text, player 1's maneuver first: "L/H, H/R, R/R".
 * `names1` / `names2` are the players' action names (default left/hold/right); an
 * index without a name is "?". At most `max` steps are shown, then an ellipsis.
 * An empty or missing line is an en dash.
 * @param {Array<[number, number]> | null | undefined} line
 * @param {string[]} [names1]
 * @param {string[]} [names2]
 * @param {{max?: number}} [opts]
 * @returns {string}
 */
export function formatPrincipalLine(line, names1 = DEFAULT_ACTIONS, names2 = DEFAULT_ACTIONS, opts = {}) {
  if (!Array.isArray(line) || line.length === 0) return DASH;
  const m = opts.max;
  const max = m !== undefined && Number.isFinite(m) && m > 0 ? Math.floor(m) : Infinity;
  const name = (names, i) => (Array.isArray(names) && Number.isInteger(i) ? names[i] : undefined);
  const steps = line.slice(0, max).map((pair) => {
    const [a, b] = Array.isArray(pair) ? pair : [];
    return `${maneuverAbbrev(name(names1, a))}/${maneuverAbbrev(name(names2, b))}`;
  });
  return steps.join(', ') + (line.length > max ? ', \u2026' : '');
}
