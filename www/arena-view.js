// @ts-check
/**
 * The arena canvas (arena.js) showing a session: its frames, the shown time, the
 * win set's cones (lit where the core finds an aircraft in its win set), the ghost
 * tracks of the principal lines, the outcome banner; a drag of a start goes back to
 * the session.
 */

import { Arena } from './arena.js';
import { geometryAt, geometryOf, layoutOf, rulesShown } from './explain.js';

/**
 * @param {HTMLCanvasElement} canvas
 * @param {import('./session.js').Session} session
 * @returns {{ arena: Arena, destroy(): void }}
 */
export function bindArena(canvas, session) {
  const arena = new Arena(canvas, { onStartChange: (player, start) => session.setStart(player, start) });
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
