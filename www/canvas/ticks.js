// @ts-check
/** Axis ticks: "nice" steps for a linear axis (the charts', the evaluation chart's). */



/**
 * "Nice" axis ticks (steps of 1, 2, 2.5 or 5 times a power of ten) inside [min, max]:
 * the largest such step giving about `count` intervals at most, made finer when that
 * would leave fewer than two ticks (so an axis always has two labels). Both ends are
 * included when they are multiples of the step. Degenerate input gives `[min]`
 * (min == max) or `[]` (non-finite).
 * @param {number} min
 * @param {number} max
 * @param {number} [count]
 * @returns {number[]}
 */
export function niceTicks(min, max, count = 5) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [];
  if (min > max) [min, max] = [max, min];
  if (min === max) return [min];
  const n = Math.max(1, Math.floor(Number.isFinite(count) ? count : 5));
  const raw = (max - min) / n;
  let e = Math.floor(Math.log10(raw));
  const mantissas = [1, 2, 2.5, 5];
  let k = mantissas.findIndex((f) => f * 10 ** e >= raw * (1 - 1e-9));
  if (k < 0) {
    k = 0;
    e += 1;
  }
  for (let guard = 0; guard < 8; guard++) {
    const step = mantissas[k] * 10 ** e;
    const first = Math.ceil(min / step - 1e-9);
    const last = Math.floor(max / step + 1e-9);
    if (last - first >= 1 || guard === 7) {
      const digits = Math.max(0, -Math.floor(Math.log10(step)) + 1);
      const ticks = [];
      for (let i = first; i <= last; i++) ticks.push(+(i * step).toFixed(digits));
      return ticks;
    }
    // Next finer nice step.
    k -= 1;
    if (k < 0) {
      k = mantissas.length - 1;
      e -= 1;
    }
  }
  return [];
}
