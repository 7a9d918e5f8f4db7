// @ts-check
/**
 * The status line: the shown time, the maneuvers flown and how the engagement stands
 * (or which study game is replayed), with the outcome and maneuver count also as
 * data-outcome / data-maneuvers for scripts and tests.
 */

import { outcomeText } from './session.js';

/** How close the shown time must be to the flown time to show the outcome (s). */
const AT_END = 1e-9;

/**
 * What the status line says.
 * @param {import('./session.js').StatusInfo} s
 * @returns {string}
 */
export function statusText(s) {
  if (s.replay) return `replay of study game ${s.replay.index} · t = ${s.shown.toFixed(1)} s · ${s.replay.text}`;
  // The outcome waits until the animation has shown it happen.
  const shownAll = s.shown >= s.time - AT_END;
  const what = s.outcome === 'ongoing'
    ? (s.deciding ? 'deciding…' : 'ongoing')
    : (shownAll ? outcomeText(s.outcome, s.time, s.kGame) : 'ongoing');
  return `t = ${Math.min(s.shown, s.time).toFixed(1)} s · ${s.maneuvers} maneuver${s.maneuvers === 1 ? '' : 's'} · ${what}`;
}

/**
 * @param {HTMLElement} el
 * @param {import('./session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindStatus(el, session) {
  const render = () => {
    const s = session.status();
    if (!s) return;
    el.dataset.outcome = s.outcome;
    el.dataset.maneuvers = String(s.maneuvers);
    el.textContent = statusText(s);
  };
  const off = session.on('change', render);
  return { destroy: off };
}
