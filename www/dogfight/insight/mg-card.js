// @ts-check
/**
 * The insight card of an MG (or MG-k) decision: the 3 x 3 payoff matrix it solved
 * (`data-testid="mg-matrix"`, rows the decider's maneuvers, columns the other's), its
 * maxmin mixed strategy and the maneuver sampled from it. The numbers are the core's
 * (`Engagement.mgReasoning`, carried by the worker with the decision as `mg`).
 */

import { formatPercent, formatValue, DASH } from '../../shared/format.js';

/** The maneuvers in the core's matrix order. */
const MANEUVERS = Object.freeze(['left', 'hold', 'right']);

/**
 * @typedef {{ matrix: number[][], strategy: number[], value: number | null }} MgReasoning
 */

/**
 * Fills `box` with the card of `decision` (hides it when the decision has no MG
 * reasoning): a caption, the matrix with a maxmin column and the sampled maneuver.
 * @param {HTMLElement} box
 * @param {{ action?: string, mg?: MgReasoning | null, parsed?: { kind?: string } } | null} decision
 * @param {{ me: string, other: string }} names  the decider's and the other side's colour
 */
export function fillMgCard(box, decision, { me, other }) {
  const mg = decision?.mg;
  if (!mg || !Array.isArray(mg.matrix) || mg.matrix.length !== 3) {
    box.hidden = true;
    box.replaceChildren();
    return;
  }
  const doc = box.ownerDocument;
  const el = (tag, text, cls) => {
    const e = doc.createElement(tag);
    if (text != null) e.textContent = text;
    if (cls) e.className = cls;
    return e;
  };
  const table = el('table', null, 'mg-matrix');
  table.setAttribute('data-testid', 'mg-matrix');
  table.append(el('caption', `The matrix game solved: ${me}'s payoff of each joint maneuver (MG: the shaped reward one maneuver ahead; MG-k: the value of the game that follows it), rows ${me}'s maneuvers, columns ${other}'s`));
  const head = el('tr');
  head.append(el('th', `${me} \\ ${other}`));
  for (const m of MANEUVERS) head.append(el('th', m));
  head.append(el('th', 'maxmin mix'));
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  const best = Math.max(...mg.strategy);
  mg.matrix.forEach((row, i) => {
    const tr = el('tr');
    const th = el('th', MANEUVERS[i]);
    th.setAttribute('scope', 'row');
    tr.append(th);
    for (const v of row) tr.append(el('td', formatValue(v, 3)));
    const mix = el('td', formatPercent(mg.strategy[i], 0), mg.strategy[i] === best ? 'mg-mix mg-mix--top' : 'mg-mix');
    tr.append(mix);
    if (MANEUVERS[i] === decision?.action) tr.className = 'mg-sampled';
    tbody.append(tr);
  });
  table.append(thead, tbody);
  const line = el('p', null, 'mg-line');
  line.setAttribute('data-testid', 'mg-sampled');
  const value = typeof mg.value === 'number' ? formatValue(mg.value, 3) : DASH;
  line.textContent = `Maxmin strategy ${MANEUVERS.map((m, i) => `${m} ${formatPercent(mg.strategy[i], 0)}`).join(', ')} (value ${value}); sampled: ${decision?.action ?? DASH}.`;
  box.replaceChildren(table, line);
  box.hidden = false;
}
