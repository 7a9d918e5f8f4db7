// @ts-check
/**
 * The maneuvers' one-letter names, shared by the charts' principal line and the
 * tree's joint labels (a leaf module, so the tree does not reach into the charts).
 */

const ABBREV = { left: 'L', hold: 'H', right: 'R' };

/**
 * A maneuver's one-letter abbreviation: left "L", hold "H", right "R"; any other name
 * its first character upper-cased, a missing one "?".
 * @param {string | null | undefined} name
 * @returns {string}
 */
export function maneuverAbbrev(name) {
  if (typeof name !== 'string' || name.length === 0) return '?';
  const k = name.toLowerCase();
  return ABBREV[k] ?? name[0].toUpperCase();
}
