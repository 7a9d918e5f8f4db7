// @ts-check
/**
 * An opened node of the tree view: both players' marginal tables as the selection
 * policy sees them (visits, mean, the policy's score and its terms) and the node's
 * joint-value matrix with its Nash strategies, from the core's `Search.nodeDetail` of
 * the search that made the snapshot.
 *
 * ```js
 * import { createNodeDetail } from './tree-detail.js';
 * const panel = createNodeDetail(document);
 * parent.append(panel.element);
 * panel.show({ title: 'L/R, H/H', terms: [blueTerms, redTerms], matrix, visits, nash });
 * ```
 */

import { drawHeatmap } from '../charts/charts.js';
import { DASH, formatInteger, formatValue } from '../../shared/format.js';
import { jointLabel } from './tree-layout.js';

/** The columns a marginal table may have, in order, with their headings (UI words:
 * the terms are the core's, see its `ActionTerms`). */
export const TERM_COLUMNS = Object.freeze(/** @type {Array<readonly [string, string]>} */ ([
  ['visits', 'n'],
  ['mean', 'mean q'],
  ['score', 'score'],
  ['exploration', 'exploration bonus'],
  ['variance', 'variance V'],
  ['alpha', 'Beta \u03b1'],
  ['beta', 'Beta \u03b2'],
  ['weight', 'EXP3 S'],
  ['regret', 'regret'],
  ['probability', 'p now'],
  ['average', 'average strategy'],
]));

const ACTIONS = ['left', 'hold', 'right'];

/**
 * The columns of a marginal table: those every policy has (visits, mean, score) and
 * those this policy fills for at least one action.
 * @param {Array<Record<string, unknown>>} terms
 * @returns {Array<readonly [string, string]>}
 */
export function termColumns(terms) {
  return TERM_COLUMNS.filter(([k]) => k === 'visits' || k === 'mean' || k === 'score'
    || terms.some((t) => typeof t?.[k] === 'number'));
}

/**
 * One cell of a marginal table as text: visits as an integer, other terms with three
 * decimals, a missing one (an untried action's infinite UCB index) as "untried" for the
 * score and a dash otherwise.
 * @param {string} key
 * @param {unknown} v
 * @returns {string}
 */
export function termText(key, v) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return key === 'score' ? 'untried' : DASH;
  return key === 'visits' ? formatInteger(v) : formatValue(v, 3);
}

function el(doc, tag, cls, text) {
  const e = doc.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * A marginal table: one row per maneuver, one column per term.
 * @param {Document} doc
 * @param {string} caption
 * @param {Array<Record<string, unknown>>} terms
 * @param {string[]} [actions]
 */
function marginalTable(doc, caption, terms, actions = ACTIONS) {
  const table = el(doc, 'table', 'node-detail-table');
  table.dataset.testid = 'node-marginals';
  table.setAttribute('data-testid', 'node-marginals');
  table.append(el(doc, 'caption', '', caption));
  const cols = termColumns(terms);
  const head = el(doc, 'tr');
  head.append(el(doc, 'th', '', 'maneuver'), ...cols.map(([, h]) => el(doc, 'th', '', h)));
  const thead = el(doc, 'thead');
  thead.append(head);
  const tbody = el(doc, 'tbody');
  terms.forEach((t, i) => {
    const tr = el(doc, 'tr');
    const th = el(doc, 'th', '', actions[i] ?? String(i));
    th.scope = 'row';
    tr.append(th, ...cols.map(([k]) => el(doc, 'td', '', termText(k, t?.[k]))));
    tbody.append(tr);
  });
  table.append(thead, tbody);
  return table;
}

/**
 * What an opened node shows.
 * @typedef {object} NodeShown
 * @property {string} title the node's line, e.g. "L/R, H/H" ("root" for the root)
 * @property {[Array<Record<string, unknown>>, Array<Record<string, unknown>>]} terms
 *   blue's and red's marginals, one entry per maneuver
 * @property {number[][] | null} matrix player 1's mean value of each joint child
 * @property {number[][] | null} [visits] visits of each joint child
 * @property {{ row?: number[], col?: number[], value?: number } | null} [nash]
 * @property {string} [policy] the selection policy's name
 */

/**
 * The panel of an opened node (hidden until `show`), with `show(node)`, `showError`,
 * `hide()` and `redraw()`.
 * @param {Document} doc
 */
export function createNodeDetail(doc) {
  const element = el(doc, 'section', 'node-detail');
  element.setAttribute('data-testid', 'node-detail');
  element.hidden = true;
  const heading = el(doc, 'h4', 'node-detail-heading', '');
  const tables = el(doc, 'div', 'node-detail-tables');
  const fig = el(doc, 'figure', 'node-detail-figure');
  const canvas = /** @type {HTMLCanvasElement} */ (el(doc, 'canvas', 'node-detail-matrix'));
  canvas.setAttribute('data-testid', 'node-matrix');
  fig.append(canvas, el(doc, 'figcaption', 'insight-caption',
    'This node\u2019s joint children: blue\u2019s mean value of each pair of maneuvers (rows blue, columns red, '
    + 'n visits), with the Nash strategies of that matrix on its edges.'));
  const note = el(doc, 'p', 'node-detail-note', '');
  element.append(heading, note, tables, fig);
  /** @type {NodeShown | null} */
  let shown = null;

  const draw = () => {
    if (!shown?.matrix) return;
    drawHeatmap(canvas, shown.matrix, {
      rowLabels: ACTIONS,
      colLabels: ACTIONS,
      rowTitle: 'Blue (player 1)',
      colTitle: 'Red (player 2)',
      rowStrategy: shown.nash?.row ?? null,
      colStrategy: shown.nash?.col ?? null,
      visits: shown.visits ?? undefined,
      value: shown.nash?.value ?? null,
    });
  };

  return {
    element,
    canvas,
    /** @param {NodeShown} node */
    show(node) {
      shown = node;
      element.hidden = false;
      heading.textContent = `Node ${node.title}`;
      note.textContent = node.policy ? `Selection policy: ${node.policy}. Each player picks from its own marginals (the rows below), not from the joint matrix.` : '';
      tables.replaceChildren(
        marginalTable(doc, 'Blue\u2019s marginals', node.terms[0] ?? []),
        marginalTable(doc, 'Red\u2019s marginals', node.terms[1] ?? []),
      );
      fig.hidden = !node.matrix;
      draw();
    },
    /** @param {string} message */
    showError(message) {
      shown = null;
      element.hidden = false;
      heading.textContent = 'This node cannot be opened';
      note.textContent = message;
      tables.replaceChildren();
      fig.hidden = true;
    },
    hide() {
      shown = null;
      element.hidden = true;
    },
    redraw: draw,
  };
}

/**
 * A node's line as a title: "root", or its joint actions "L/R, H/H".
 * @param {Array<[number, number]>} line
 * @returns {string}
 */
export function lineTitle(line) {
  if (!line.length) return 'root';
  return line.map(([a, b]) => jointLabel(a, b)).join(', ');
}
