// @ts-check
/**
 * The arena canvas (arena.js) showing a session: its frames, the shown time, the
 * win set's cones, the ghost tracks of the principal lines, the outcome banner; a drag
 * of a start goes back to the session.
 */

import { Arena } from './arena.js';

/** A dragged start is kept to 1 mm and 0.01°: finer than a hand can place it, and
 * short in a link. */
const MM = 1000;
const CENTIDEG = 18000 / Math.PI;

/**
 * A start as dragged, rounded (x, y to 1 mm; heading and bank to 0.01°).
 * @template {{ x: number, y: number, heading: number, bank?: number }} T
 * @param {T} start
 * @returns {T}
 */
export function roundStart(start) {
  const r = (v, k) => Math.round(v * k) / k || 0;
  const out = { ...start, x: r(start.x, MM), y: r(start.y, MM), heading: r(start.heading, CENTIDEG) };
  if (typeof start.bank === 'number') out.bank = r(start.bank, CENTIDEG);
  return out;
}

/**
 * @param {HTMLCanvasElement} canvas
 * @param {import('./session.js').Session} session
 * @returns {{ arena: Arena, destroy(): void }}
 */
export function bindArena(canvas, session) {
  const arena = new Arena(canvas, { onStartChange: (player, start) => session.setStart(player, roundStart(start)) });
  const offs = [
    session.on('frames', ({ frames }) => arena.setFrames(frames)),
    session.on('time', ({ t }) => arena.setTime(t)),
    session.on('rules', ({ winSet }) => arena.setRules(winSet)),
    session.on('ghosts', ({ ghosts }) => arena.setGhosts(ghosts)),
    session.on('highlight', ({ text }) => arena.setHighlight(text)),
    session.on('editable', ({ editable }) => arena.setEditable(editable)),
    session.on('fit', () => arena.fit()),
  ];
  return {
    arena,
    destroy() {
      for (const off of offs) off();
      arena.destroy();
    },
  };
}
