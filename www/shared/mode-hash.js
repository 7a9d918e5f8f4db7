// @ts-check
/**
 * The playground page's two modes share its address: each mode keeps the hash of its
 * own state here, and the address shows the hash of the mode on screen. So a reload or
 * a copied link opens the mode it was taken in with its state, and switching tabs
 * neither loses the other mode's state nor leaves its hash behind. app.js (the
 * dogfight) and matrix-mode.js (the matrix tab) are separate scripts of the page; this
 * one module instance is what they share.
 */

/** The first token of the matrix mode's hash: no key of the dogfight's setup (whose
 * hash is `key=value` pairs only), so it tells the two apart by itself. */
export const MATRIX_TOKEN = 'matrix';

/**
 * Is `hash` (with or without '#') the matrix mode's?
 * @param {unknown} hash
 */
export function isMatrixHash(hash) {
  const text = typeof hash === 'string' ? hash : '';
  const t = text.startsWith('#') ? text.slice(1) : text;
  return t === MATRIX_TOKEN || t.startsWith(`${MATRIX_TOKEN}&`);
}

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
