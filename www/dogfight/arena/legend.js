// @ts-check
/**
 * The arena's legend: what each glyph drawn by arena.js means (start marker, drag and
 * nose handles, win cone, ghost line, trail time stamps, range line), each with a
 * small drawing in the arena's own colours (CSS classes, no inline styles). Pure UI
 * wording: no rule of the game is stated here beyond what the glyph shows.
 */

/** One legend entry: a 28 x 20 SVG drawing and its words. */
const ITEMS = [
  ['start', '<circle class="lg-ring" cx="14" cy="10" r="4.5"/>', 'start marker'],
  ['drag', '<circle class="lg-dash" cx="14" cy="10" r="8"/><path class="lg-fill" d="M20 10 L16 8.6 L9 8.6 L9 11.4 L16 11.4 Z"/>', 'drag handle: moves a start'],
  ['nose', '<path class="lg-line" d="M2 10 H16"/><path class="lg-fill" d="M22 10 L18 14 L14 10 L18 6 Z"/>', 'nose handle: turns a start'],
  ['cone', '<path class="lg-cone" d="M3 17 L14 3 A14 14 0 0 1 25 17 Z"/>', 'win cone: the win set ahead'],
  ['ghost', '<path class="lg-ghost" d="M2 15 Q12 2 24 9"/><circle class="lg-end" cx="24" cy="9" r="2.5"/>', 'ghost line: the search’s plan'],
  ['stamp', '<path class="lg-line" d="M1 16 H27"/><circle class="lg-dot" cx="9" cy="16" r="2.6"/><text class="lg-text" x="12" y="10">5 s</text>', 'time stamp on the trail'],
  ['range', '<path class="lg-range" d="M2 14 L26 6"/>', 'range line: distance'],
];

const SVG_ATTRS = 'viewBox="0 0 28 20" width="28" height="20" aria-hidden="true" focusable="false"';

/** The legend's static markup (a list; no data in it). */
export const LEGEND_HTML = `<ul class="legend-list">${ITEMS.map(([key, svg, text]) => `<li data-legend="${key}"><svg ${SVG_ATTRS}>${svg}</svg><span>${text}</span></li>`).join('')}</ul>`;

/**
 * Fills the legend's box (`#arena-legend` in the playground's markup).
 * @param {ParentNode} root
 */
export function fillLegend(root) {
  const box = root.querySelector('#arena-legend');
  if (!box) return;
  const t = (box.ownerDocument ?? document).createElement('template');
  t.innerHTML = LEGEND_HTML;
  box.replaceChildren(t.content);
}
