// @ts-check
/**
 * How the page writes numbers: shares, values, counts. Every helper writes a missing
 * or non-finite number as `DASH`, so a table never shows "NaN".
 */

/** An en dash: "no value". */
export const DASH = '\u2013';

/**
 * A share in [0, 1] as a percentage: `formatPercent(0.543)` is "54%",
 * `formatPercent(0.543, 1)` "54.3%"; non-finite or missing is an en dash.
 * @param {number | null | undefined} p
 * @param {number} [digits]
 * @returns {string}
 */
export function formatPercent(p, digits = 0) {
  if (typeof p !== 'number' || !Number.isFinite(p)) return DASH;
  const s = (p * 100).toFixed(digits);
  return `${Object.is(+s, -0) ? (0).toFixed(digits) : s}%`;
}

/**
 * A value with fixed decimals ("0.573"); non-finite or missing is an en dash.
 * @param {number | null | undefined} v
 * @param {number} [digits]
 * @returns {string}
 */
export function formatValue(v, digits = 2) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return DASH;
  const s = v.toFixed(digits);
  return Object.is(+s, -0) ? (0).toFixed(digits) : s;
}

/**
 * A count, compact: 950, "12.3k", "4.56M", "1.2G"; non-finite or missing is an en dash.
 * @param {number | null | undefined} n
 * @returns {string}
 */
export function formatCount(n) {
  if (typeof n !== 'number' || !Number.isFinite(n)) return DASH;
  const a = Math.abs(n);
  const sign = n < 0 && Math.round(a) !== 0 ? '-' : '';
  if (Math.round(a) < 1000) return sign + String(Math.round(a));
  for (const [unit, div] of /** @type {const} */ ([['k', 1e3], ['M', 1e6], ['G', 1e9]])) {
    const x = a / div;
    const s = x < 10 ? x.toFixed(2) : x < 100 ? x.toFixed(1) : x.toFixed(0);
    // 999.6k rounds to "1000k": move on to the next unit instead.
    if (+s < 1000 || unit === 'G') return sign + s.replace(/\.?0+$/, '') + unit;
  }
  return sign + String(a); // unreachable
}

/**
 * A whole number with thousands separators ("12,345"), en dash when not finite.
 * @param {number | null | undefined} n
 * @returns {string}
 */
export function formatInteger(n) {
  if (typeof n !== 'number' || !Number.isFinite(n)) return DASH;
  return INTEGER.format(Math.round(n));
}

/** One formatter for every call: `toLocaleString` builds a new one each time, which
 * cost the tree view's labels (thousands a second) most of a frame. */
const INTEGER = new Intl.NumberFormat('en-US', { maximumFractionDigits: 0 });
