// @ts-check
/**
 * Honours `prefers-reduced-motion: reduce`: then nothing animates. Playing runs at the
 * play loop's instant speed (each maneuver is shown as soon as it is flown, with no
 * interpolation in between), so Play jumps to the result as fast as the search decides.
 */

/** The play loop's speed that jumps to the flown end at once (play-loop.js). */
export const INSTANT_SPEED = 1000;

/** Whether the person asked for reduced motion (false where it cannot be told). */
export function reducedMotion() {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/** How a scroll into view should move: at once under reduced motion. */
export function scrollBehavior() {
  return reducedMotion() ? 'auto' : 'smooth';
}

/**
 * Under reduced motion, the toolbar's speed menu gets (and shows) the instant speed and
 * the session plays at it; otherwise nothing changes.
 * @param {ParentNode} root the playground's markup
 * @param {{ speed: number }} session the playing session (its speed is set)
 */
export function applyReducedMotion(root, session) {
  if (!reducedMotion()) return;
  const speed = root.querySelector('#speed');
  if (speed instanceof HTMLSelectElement && ![...speed.options].some((o) => Number(o.value) === INSTANT_SPEED)) {
    const o = (speed.ownerDocument ?? document).createElement('option');
    o.value = String(INSTANT_SPEED);
    o.textContent = 'instant (reduced motion)';
    speed.append(o);
  }
  session.speed = INSTANT_SPEED;
}
