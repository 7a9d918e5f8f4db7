// @ts-check
/**
 * The matrix mode's URL hash: `#matrix&game=rps&m=0,-1,1;1,0,-1;-1,1,0&policy=rm&iterations=100000&seed=1`.
 * The leading `matrix` token is no key of the dogfight's setup (whose hash is
 * `key=value` pairs only), so the page tells the two apart by it alone. `game` is the
 * preset the matrix was edited from (its action names), `m` the payoffs, rows split by
 * `;` and cells by `,` (left out while they are the preset's). Written by hand rather
 * than by URLSearchParams, which would spell every `,` and `;` as `%2C` / `%3B` and
 * read a `+` (of `1e+21`) as a space. Which mode a hash is is the page's to say
 * (shared/mode-hash.js); this module reads and writes the matrix mode's.
 *
 * This module reads only the syntax: whether the payoffs, policy, budget and seed are
 * allowed is the core's to say (the lab and the view check them with it).
 */

import { MATRIX_TOKEN, isMatrixHash } from '../shared/mode-hash.js';

export { MATRIX_TOKEN, isMatrixHash };

/** Longest hash read (81 cells of 24 characters and the rest, with room to spare). */
const MAX_LENGTH = 4096;

/** The keys of the hash after its token, in the order they are written. */
export const MATRIX_HASH_KEYS = Object.freeze(['game', 'm', 'policy', 'iterations', 'seed']);

/** @param {unknown} hash */
function body(hash) {
  const text = typeof hash === 'string' ? hash : '';
  return text.startsWith('#') ? text.slice(1) : text;
}

/**
 * The hash (without '#') of a matrix mode's state; a key whose value is null or
 * undefined is left out.
 * @param {{ game?: string | null, matrix?: number[][] | null, policy?: string | null, iterations?: number | null, seed?: number | null }} state
 * @returns {string}
 */
export function encodeMatrixHash({ game, matrix, policy, iterations, seed }) {
  const parts = [MATRIX_TOKEN];
  const put = (/** @type {string} */ key, /** @type {unknown} */ value) => {
    if (value !== null && value !== undefined && value !== '') parts.push(`${key}=${encodeURIComponent(String(value))}`);
  };
  put('game', game);
  if (Array.isArray(matrix)) parts.push(`m=${matrix.map((r) => r.map((v) => String(v)).join(',')).join(';')}`);
  put('policy', policy);
  put('iterations', iterations);
  put('seed', seed);
  return parts.join('&');
}

/**
 * A whole number as a hash spells it (digits only), or NaN.
 * @param {string} text
 */
function wholeNumber(text) {
  return /^\d{1,20}$/.test(text) ? Number(text) : NaN;
}

/**
 * Reads a matrix hash (with or without '#'). Every key not of `MATRIX_HASH_KEYS`,
 * repeated key and unreadable value is reported in `errors` (`{ key, value, message }`)
 * and left out; never throws. A payoff that is not a number is read as NaN, so that the
 * core names the cell when it checks the matrix.
 * @param {string} hash
 * @returns {{ game?: string, matrix?: number[][], policy?: string, iterations?: number, seed?: number, errors: { key: string, value: string, message: string }[] }}
 */
export function decodeMatrixHash(hash) {
  /** @type {ReturnType<typeof decodeMatrixHash>} */
  const out = { errors: [] };
  let text = body(hash);
  if (!isMatrixHash(text)) {
    out.errors.push({ key: '', value: text.slice(0, 40), message: `the hash does not start with "${MATRIX_TOKEN}"` });
    return out;
  }
  if (text.length > MAX_LENGTH) {
    out.errors.push({ key: '', value: '', message: `the hash is longer than ${MAX_LENGTH} characters; the rest is ignored` });
    text = text.slice(0, MAX_LENGTH);
  }
  const seen = new Set();
  for (const part of text.split('&').slice(1)) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    let key = eq < 0 ? part : part.slice(0, eq);
    let value = eq < 0 ? '' : part.slice(eq + 1);
    try {
      key = decodeURIComponent(key);
      value = decodeURIComponent(value);
    } catch {
      out.errors.push({ key, value, message: `${key} = "${value}" cannot be read (a bad %-escape)` });
      continue;
    }
    const shown = value.length > 40 ? `${value.slice(0, 40)}\u2026` : value;
    if (!MATRIX_HASH_KEYS.includes(key)) {
      out.errors.push({ key, value, message: `"${key.slice(0, 40)}" is not a key of the matrix mode: use one of ${MATRIX_HASH_KEYS.join(', ')}` });
      continue;
    }
    if (seen.has(key)) {
      out.errors.push({ key, value, message: `${key} is given more than once (the first is used)` });
      continue;
    }
    seen.add(key);
    if (key === 'm') {
      out.matrix = value.split(';').map((r) => r.split(',').map((c) => (c.trim() === '' ? NaN : Number(c.trim().replace('\u2212', '-')))));
    } else if (key === 'iterations' || key === 'seed') {
      const n = wholeNumber(value.trim());
      if (Number.isNaN(n)) out.errors.push({ key, value, message: `${key} = "${shown}" is not allowed: must be a whole number` });
      else out[key] = n;
    } else {
      out[key] = value.trim();
    }
  }
  return out;
}
