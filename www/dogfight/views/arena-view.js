// @ts-check
/**
 * The arena canvas (arena.js) showing a session: its frames, the shown time, the
 * win set's cones (lit where the core finds an aircraft in its win set), the ghost
 * tracks of the principal lines, the outcome banner, YOU on the aircraft a person
 * flies; a drag of a start goes back to the session.
 */

import { Arena } from '../arena/arena.js';
import { geometryAt, geometryOf, layoutOf, rulesShown } from '../explain.js';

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
 * @param {import('../session.js').Session} session
 * @returns {{ arena: Arena, destroy(): void }}
 */
export function bindArena(canvas, session) {
  const arena = new Arena(canvas, { layout: layoutOf(session.wasm).frames, onStartChange: (player, start) => session.setStart(player, roundStart(start)) });
  // The ghost tracks fly on from the last maneuver flown: scrubbed back further than
  // that (the timeline), they would start where the aircraft are not.
  /** @type {Float64Array[]} */
  let ghosts = [];
  /** @type {import('../arena/arena.js').GhostMark[][]} */
  let labels = [];
  let live = true;
  // How many ghost tracks are drawn, for the page's tests (and the curious).
  const draw = (/** @type {Float64Array[]} */ list, /** @type {import('../arena/arena.js').GhostMark[][]} */ marks = []) => {
    arena.setGhosts(list, marks);
    canvas.dataset.ghosts = String(list.length);
  };
  const showGhosts = (/** @type {number} */ t) => {
    const now = t >= session.flownTime - session.maneuverSeconds - 1e-9;
    if (now !== live) draw(now ? ghosts : [], now ? labels : []);
    live = now;
  };
  const offs = [
    session.on('frames', ({ frames }) => {
      arena.setFrames(frames);
      // The cones of what is shown: a replayed study's win set may not be the setup's.
      const winSet = rulesShown(session).winSet;
      arena.setRules(winSet ?? layoutOf(session.wasm).winSet);
      try {
        const g = geometryOf(session.wasm, frames, winSet);
        const stride = layoutOf(session.wasm).geometry;
        arena.setInWinSet((i) => geometryAt(g, i, stride)?.inWinSet ?? [false, false]);
      } catch (err) {
        arena.setInWinSet(null);
        session.reportError(err);
      }
    }),
    session.on('time', ({ t }) => {
      arena.setTime(t);
      showGhosts(t);
    }),
    session.on('rules', ({ winSet }) => arena.setRules(winSet)),
    session.on('ghosts', ({ ghosts: g, labels: l }) => {
      ghosts = g;
      labels = l ?? [];
      if (live) draw(g, labels);
    }),
    session.on('highlight', ({ text }) => arena.setHighlight(text)),
    session.on('editable', ({ editable }) => arena.setEditable(editable)),
    session.on('fit', () => arena.fit()),
    // The person's aircraft is marked while they fly it (not in a replay).
    session.on('change', () => arena.setYou(session.replayed ? 0 : session.human.side)),
  ];
  return {
    arena,
    destroy() {
      for (const off of offs) off();
      arena.destroy();
    },
  };
}
