// @ts-check
/**
 * How an engagement's outcome is said and when it may be shown: the words of the status
 * line and the arena's banner, and the outcome as far as the animation has reached it.
 * A leaf of the playground: the session, the status line, the outcome card and the
 * human view all read it, and it reads none of them.
 */

/**
 * What `shownOutcome` reads of the session's status (a StatusInfo of session.js).
 * @typedef {{ outcome: string, shown: number, time: number, replay: { outcome: string } | null }} Shown
 */

/**
 * An outcome as the status line and the arena's banner say it; null while ongoing.
 * @param {string} outcome
 * @param {number} time (s)
 * @param {number} kGame
 * @returns {string | null}
 */
export function outcomeText(outcome, time, kGame) {
  switch (outcome) {
    case 'win1': return `Blue wins at ${time.toFixed(2)} s`;
    case 'win2': return `Red wins at ${time.toFixed(2)} s`;
    case 'draw': return `Draw: no win in ${kGame} maneuvers`;
    default: return null;
  }
}

/** How close the shown time must be to the flown time to show the outcome (s). */
const AT_END = 1e-9;

/**
 * The outcome as far as the animation has shown it: the final outcome of a finished
 * game (live or replayed) once the shown time has reached its end, else `ongoing` (no
 * spoilers: a game is decided a maneuver ahead of what is shown, and a replay is
 * known whole before it plays).
 * @param {Shown} s
 * @returns {string}
 */
export function shownOutcome(s) {
  const final = s.replay ? s.replay.outcome : s.outcome;
  return final !== 'ongoing' && s.shown >= s.time - AT_END ? final : 'ongoing';
}
