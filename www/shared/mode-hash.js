// @ts-check
/**
 * The playground page's two modes share its address: each mode keeps the hash of its
 * own state here, and the address shows the hash of the mode on screen. So a reload or
 * a copied link opens the mode it was taken in with its state, and switching tabs
 * neither loses the other mode's state nor leaves its hash behind. app.js (the
 * dogfight) and matrix-mode.js (the matrix tab) are separate scripts of the page; this
 * one module instance is what they share.
 */

import { isMatrixHash } from '../matrix/matrix-hash.js';

/** @typedef {'dogfight' | 'matrix'} Mode */

/** The mode the address opens: a matrix hash, or the older `?tab=matrix`. */
function initialMode() {
  if (typeof location === 'undefined') return 'dogfight';
  return isMatrixHash(location.hash) || new URLSearchParams(location.search).get('tab') === 'matrix' ? 'matrix' : 'dogfight';
}

/** @type {Mode} */
let mode = initialMode();
/** @type {Record<Mode, string>} */
const hashes = {
  dogfight: typeof location === 'undefined' || isMatrixHash(location.hash) ? '' : location.hash.replace(/^#/, ''),
  matrix: typeof location !== 'undefined' && isMatrixHash(location.hash) ? location.hash.replace(/^#/, '') : '',
};

/** The mode on screen. */
export function currentMode() {
  return mode;
}

/** The address with `hash`, without the `tab` query (the hash names the mode now). */
function write(/** @type {string} */ hash) {
  const query = new URLSearchParams(location.search);
  query.delete('tab');
  const q = query.toString();
  const url = `${location.pathname}${q ? `?${q}` : ''}${hash ? `#${hash}` : ''}`;
  // replaceState fires no hashchange, so the modes do not hear their own writes.
  if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
}

/**
 * A mode's state changed: its hash is kept, and shown if the mode is.
 * @param {Mode} m
 * @param {string} hash without '#'
 */
export function setModeHash(m, hash) {
  hashes[m] = hash;
  if (m === mode) write(hash);
}

/**
 * Shows mode `m` in the address (its last hash).
 * @param {Mode} m
 */
export function showModeHash(m) {
  mode = m;
  write(hashes[m]);
}
