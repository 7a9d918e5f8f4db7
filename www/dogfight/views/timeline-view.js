// @ts-check
/**
 * The timeline under the arena: a slider over the flown (or replayed) time that
 * scrubs the game, as the move list of a chess site does. Dragging it shows the arena
 * at that time and pauses; Play goes on from the time shown. Arrow keys step one
 * maneuver (the aircraft's decision period, from the core), Page keys ten, Home and
 * End go to the start and to the last frame flown. Next to it, how much trail the
 * arena draws.
 */

import { byId, listener } from '../../shared/dom.js';

/** Seconds of trail for "last 10 s" are the option's value; "all" draws every frame. */
const ALL = 'all';
/** Maneuvers a Page Up / Page Down key steps. */
const PAGE = 10;
/** Slack (s) when a time is on a maneuver boundary already. */
const EPS = 1e-6;

/**
 * The time one step of `period` seconds from `t` in direction `dir`: the next (or
 * previous) maneuver boundary, so stepping from a time between two maneuvers lands on
 * one; `steps` boundaries at once. Not clamped.
 * @param {number} t shown time, s
 * @param {1 | -1} dir
 * @param {number} period seconds of one maneuver (> 0)
 * @param {number} [steps]
 * @returns {number}
 */
export function stepTime(t, dir, period, steps = 1) {
  if (!(period > 0)) return t;
  const k = t / period;
  const at = dir > 0 ? Math.floor(k + EPS) + steps : Math.ceil(k - EPS) - steps;
  // Whole multiples stay exact (3 x 1 s is 3, not 2.9999999999999996).
  return Number((at * period).toPrecision(12));
}

/**
 * "12.0 s of 63.4 s": the shown time against the flown time.
 * @param {number} t
 * @param {number} end
 * @returns {string}
 */
export function timelineText(t, end) {
  return `${t.toFixed(1)} s of ${end.toFixed(1)} s`;
}

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ arena: import('../arena/arena.js').Arena, signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindTimeline(root, session, { arena, signal }) {
  const on = listener(signal);
  const slider = byId(root, 'timeline', HTMLInputElement);
  // Not an <output>: that is a live region, and this changes at every animation frame
  // (the slider's aria-valuetext says the same to screen readers).
  const out = byId(root, 'timeline-time');
  const trail = byId(root, 'trail', HTMLSelectElement);

  const show = (/** @type {number} */ t) => {
    const end = session.flownTime;
    slider.max = String(end);
    slider.value = String(t);
    slider.disabled = !(end > 0);
    const text = timelineText(t, end);
    slider.setAttribute('aria-valuetext', text);
    out.textContent = text;
  };
  on(slider, 'input', () => session.seek(Number(slider.value)));
  on(slider, 'keydown', (/** @type {KeyboardEvent} */ e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const dir = { ArrowRight: 1, ArrowUp: 1, PageUp: 1, ArrowLeft: -1, ArrowDown: -1, PageDown: -1 }[e.key];
    if (!dir) return;
    e.preventDefault();
    const steps = e.key.startsWith('Page') ? PAGE : 1;
    session.seek(stepTime(session.shownTime, /** @type {1 | -1} */ (dir), session.maneuverSeconds, steps));
  });
  on(trail, 'change', () => arena.setTrail(trail.value === ALL ? null : Number(trail.value)));
  arena.setTrail(trail.value === ALL ? null : Number(trail.value));
  const offs = [
    session.on('time', ({ t }) => show(t)),
    session.on('frames', () => show(session.shownTime)),
  ];
  show(session.shownTime);
  return { destroy() { for (const off of offs) off(); } };
}
