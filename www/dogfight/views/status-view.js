// @ts-check
/**
 * The status line: the shown time, the maneuvers flown and how the engagement stands
 * (or which study game is replayed), with the outcome and maneuver count also as
 * data-outcome / data-maneuvers for scripts and tests. The outcome (text, colour and
 * data-outcome) shows only once the animation has reached it. Not a live region:
 * it changes at every animation frame (announce-view.js speaks).
 */

import { outcomeText, shownOutcome } from '../outcome.js';

export { shownOutcome };

/**
 * What the status line says.
 * @param {import('../session.js').StatusInfo} s
 * @returns {string}
 */
export function statusText(s) {
  // The outcome waits until the animation has shown it happen.
  const reached = shownOutcome(s) !== 'ongoing';
  if (s.replay) return `replay of study game ${s.replay.index} · t = ${Math.min(s.shown, s.time).toFixed(1)} s · ${reached ? s.replay.text : 'ongoing'}`;
  const what = reached ? outcomeText(s.outcome, s.time, s.kGame) : (s.deciding ? 'deciding…' : 'ongoing');
  return `t = ${Math.min(s.shown, s.time).toFixed(1)} s · ${s.maneuvers} maneuver${s.maneuvers === 1 ? '' : 's'} · ${what}`;
}

/**
 * @param {HTMLElement} el
 * @param {import('../session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindStatus(el, session) {
  const render = () => {
    const s = session.status();
    if (!s) return;
    el.dataset.outcome = shownOutcome(s);
    el.dataset.maneuvers = String(s.maneuvers);
    el.textContent = statusText(s);
  };
  const off = session.on('change', render);
  return { destroy: off };
}
