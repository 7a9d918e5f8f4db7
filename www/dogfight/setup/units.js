// @ts-check
/**
 * The setup's units and number text: degrees and radians as the core converts them,
 * the shortest text of a number or an angle, a range's rule in words, and the
 * messages and errors of one key (the core's wording). Pure, no description needed.
 */

/**
 * Degrees to radians exactly as Rust's `f64::to_radians` computes it
 * (`x * (PI / 180)`), so that 45 deg here is bit for bit the core's 45 deg.
 */
export const toRad = (deg) => deg * (Math.PI / 180);
/** Radians to degrees as Rust's `f64::to_degrees` does (`x * (180 / PI)`). */
export const toDeg = (rad) => rad * (180 / Math.PI);

/** Longest value accepted in a hash, in characters: a link is no place for essays. */
export const MAX_VALUE_LENGTH = 200;

/**
 * A decimal number as Rust's `f64::from_str` reads it (without inf / NaN, which no
 * range admits anyway): optional sign, digits with an optional point, exponent.
 */
export const NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
/** A whole number in a link (seed, game length): plain digits. */
export const DIGITS_RE = /^\d+$/;

/** The shortest text that reads back as `x` (JS's own shortest round trip); -0 is 0. */
export function numText(x) {
  return Object.is(x, -0) ? '0' : String(x);
}

/**
 * An angle (rad) as degrees for the hash and the form: at most 6 significant digits
 * when that reads back within 1e-9 relative (so 45 deg stays "45", not
 * "45.00000000000001"), else the shortest text that reads back exactly, else full
 * precision.
 */
export function angleText(rad) {
  if (typeof rad !== 'number' || !Number.isFinite(rad)) return String(rad);
  const short = shortDegrees(rad);
  if (short !== null) return numText(short);
  const deg = toDeg(rad);
  for (let p = 7; p <= 17; p++) {
    const r = Number(deg.toPrecision(p));
    if (toRad(r) === rad) return numText(r);
  }
  // deg -> rad is not onto: the degree value nearest to `rad * 180 / pi` may miss
  // `rad` by an ulp. A neighbour a few ulps away usually hits it exactly.
  for (let step = 1; step <= 4; step++) {
    for (const r of [nextUlp(deg, step), nextUlp(deg, -step)]) {
      if (toRad(r) === rad) return numText(r);
    }
  }
  return numText(deg);
}

/**
 * An angle (rad, finite) in degrees of at most 6 significant digits that reads back
 * within 1e-9 relative (a limit set in degrees: 90, 23), else null (one set in
 * radians: 10000 rad is 572957.795... deg).
 * @param {number} rad
 * @returns {number | null}
 */
function shortDegrees(rad) {
  if (rad === 0) return 0;
  const deg = toDeg(rad);
  for (let p = 1; p <= 6; p++) {
    const r = Number(deg.toPrecision(p));
    if (Math.abs(toRad(r) - rad) <= 1e-9 * Math.abs(rad)) return r;
  }
  return null;
}

/** The double `n` ulps above (n > 0) or below `x` (x finite, non-zero). */
function nextUlp(x, n) {
  const f = new Float64Array([x]);
  const b = new BigInt64Array(f.buffer);
  // For a positive double a larger bit pattern is a larger number; for a negative one
  // it is a more negative number.
  b[0] += BigInt(x > 0 ? n : -n);
  return f[0];
}

/** A bound for a message: whole numbers exactly (a seed's 2^53 - 1), others in 7 digits. */
export function boundText(x) {
  return Number.isSafeInteger(x) ? String(x) : numText(Number(x.toPrecision(7)));
}

/**
 * A description range (`{ min, max, minOpen, maxOpen, integer }`, the core's units).
 * @typedef {import('../../pkg/smcts_dogfight.js').Range} Range
 */

/**
 * The rule of a range as a message says it: "must be a number in [0, 90) deg".
 * @param {Range} range in the core's units
 * @param {boolean} angle shown in degrees
 * @param {string} unit the unit shown (for a number)
 */
export function rangeRule(range, angle, unit) {
  const what = range.integer ? 'an integer' : 'a number';
  const interval = (/** @type {string} */ lo, /** @type {string} */ hi) => `${range.minOpen ? '(' : '['}${lo}, ${hi}${range.maxOpen ? ')' : ']'}`;
  const [lo, hi] = angle ? [shortDegrees(range.min), shortDegrees(range.max)] : [range.min, range.max];
  if (lo === null || hi === null) {
    // A limit set in radians has no short form in degrees ("572957.8 deg/s"): rounded
    // inward, every number the message shows is allowed, and the core's own limits
    // follow in its unit.
    const r = `must be ${what} in ${interval(inward(toDeg(range.min), 1), inward(toDeg(range.max), -1))}`;
    return `${r} ${unit} (${interval(boundText(range.min), boundText(range.max))} ${unit.replace(/^deg/, 'rad')})`;
  }
  const r = `must be ${what} in ${interval(boundText(lo), boundText(hi))}`;
  return unit && !range.integer ? `${r} ${unit}` : r;
}

/**
 * A limit rounded towards the inside of its range (`towards` +1 for a lower limit, -1
 * for an upper one): to 0.1 below 1000, to whole numbers above.
 * @param {number} x
 * @param {1 | -1} towards
 */
function inward(x, towards) {
  const f = Math.abs(x) < 1000 ? 10 : 1;
  return numText((towards > 0 ? Math.ceil(x * f) : Math.floor(x * f)) / f);
}

/**
 * @param {unknown} v
 * @param {Range} range
 */
export function inRange(v, range) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return false;
  if (range.integer && !Number.isInteger(v)) return false;
  if (range.minOpen ? !(v > range.min) : !(v >= range.min)) return false;
  if (range.maxOpen ? !(v < range.max) : !(v <= range.max)) return false;
  return true;
}

/** A value for a message: quoted, control characters escaped, long values cut. */
export function shown(value) {
  const s = typeof value === 'string' ? value : String(value);
  const cut = s.length > 60 ? `${s.slice(0, 60)}…` : s;
  return JSON.stringify(cut);
}

/** `key = "value" is not allowed: rule`, the core's wording. */
export function notAllowed(key, value, rule) {
  return `${key} = ${shown(value)} is not allowed: ${rule}`;
}

/** A unit as the hash and the form show it: degrees for the core's radians. */
export function shownUnit(unit, angle) {
  return angle ? unit.replace(/^rad/, 'deg') : unit;
}

export function deepFreeze(o) {
  if (o && typeof o === 'object' && !Object.isFrozen(o)) {
    Object.freeze(o);
    for (const v of Object.values(o)) deepFreeze(v);
  }
  return o;
}

/**
 * A problem with one key: `{ key, value, message }`, and `option` when a tactic's
 * option is at fault (the form puts the message there).
 * @param {string} key
 * @param {string} value
 * @param {string} message
 * @param {string | null} [option]
 * @returns {{ key: string, value: string, message: string, option?: string }}
 */
export function errorOf(key, value, message, option = null) {
  const k = String(key);
  const v = String(value);
  const e = {
    key: k.length > 50 ? `${k.slice(0, 50)}…` : k,
    value: v.length > MAX_VALUE_LENGTH ? `${v.slice(0, MAX_VALUE_LENGTH)}…` : v,
    message,
  };
  return option ? { ...e, option } : e;
}
