// @ts-check
/**
 * The outcome card: who won and why, once the animation has reached the end (live
 * games, human games and study replays alike). For a win, the winner's three win
 * conditions with their measured values against their limits; for a draw, that no win
 * came in K_game maneuvers and each aircraft's closest approach to one. Every number
 * and name is the core's (`explainOutcome`).
 */

import { NAMES, conditionText, explanationShown } from '../explain.js';

/**
 * Renders an explanation into `el` (replacing what was there).
 * @param {HTMLElement} el
 * @param {import('../../pkg/smcts_dogfight.js').Explanation} e
 */
export function renderOutcomeCard(el, e) {
  const doc = el.ownerDocument;
  /**
   * @param {string} tag
   * @param {string} [text]
   * @param {string} [cls]
   */
  const make = (tag, text, cls) => {
    const x = doc.createElement(tag);
    if (text !== undefined) x.textContent = text;
    if (cls) x.className = cls;
    return x;
  };
  /** @param {import('../../pkg/smcts_dogfight.js').Condition[]} conditions */
  const list = (conditions) => {
    const ul = make('ul', undefined, 'conditions');
    for (const c of conditions) {
      const li = make('li', undefined, c.holds ? 'holds' : 'fails');
      li.dataset.key = c.key;
      li.dataset.value = String(c.value);
      li.dataset.max = String(c.max);
      if (c.min !== null && c.min !== undefined) li.dataset.min = String(c.min);
      li.dataset.holds = String(c.holds);
      li.append(make('span', c.holds ? '✓' : '✗', 'mark'), ` ${conditionText(c)}`);
      ul.append(li);
    }
    return ul;
  };
  const parts = [];
  el.dataset.outcome = e.outcome;
  if (e.winner) {
    const name = NAMES[e.winner - 1];
    const other = NAMES[2 - e.winner].toLowerCase();
    parts.push(make('h3', `${name} wins at ${e.time.toFixed(2)} s (maneuver ${e.maneuver})`, `title p${e.winner}`));
    parts.push(make('p', `${name} got behind ${other}: all three win conditions held.`));
    const ul = list(e.conditions);
    ul.dataset.player = String(e.winner);
    parts.push(ul);
  } else {
    parts.push(make('h3', `Draw: no win in K_game = ${e.kGame} maneuvers`, 'title'));
    parts.push(make('p', 'The closest each aircraft came to a win (most conditions held, then the smallest shortfall):'));
    for (const a of e.closest) {
      const box = make('div', undefined, `closest p${a.player}`);
      box.dataset.player = String(a.player);
      box.dataset.held = String(a.held);
      box.append(make('p', `${NAMES[a.player - 1]}, at ${a.time.toFixed(2)} s (maneuver ${a.maneuver}): ${a.held} of 3 conditions`));
      box.append(list(a.conditions));
      parts.push(box);
    }
  }
  el.replaceChildren(...parts);
}

/**
 * @param {HTMLElement} el the card (`data-testid="outcome-card"`), hidden until an
 *   outcome is shown
 * @param {import('../session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindOutcomeCard(el, session) {
  /** @type {import('../../pkg/smcts_dogfight.js').Explanation | null} */
  let shown = null;
  const render = () => {
    let e = null;
    try {
      e = explanationShown(session);
    } catch (err) {
      session.reportError(err);
    }
    if (e === shown) return;
    shown = e;
    el.hidden = e === null;
    if (e) renderOutcomeCard(el, e);
    else {
      el.replaceChildren();
      delete el.dataset.outcome;
    }
  };
  const off = session.on('change', render);
  render();
  return { destroy: off };
}
