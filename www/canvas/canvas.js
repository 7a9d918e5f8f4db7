// @ts-check
/**
 * What every canvas of the page shares: its backing store fitted to its CSS box and
 * the device pixel ratio (crisp on high-DPI screens), its colours from the page's CSS
 * custom properties (read at each draw, so a theme switch only needs a redraw), and
 * its picture as a PNG.
 */

/** Light-theme colours used when a CSS custom property is missing or unreadable. */
export const FALLBACK_THEME = Object.freeze({
  fg: '#1b1f24',
  bg: '#ffffff',
  muted: '#636c76',
  grid: '#d8dee4',
  blue: '#1f6feb',
  red: '#cf222e',
  draw: '#8c959f',
  accent: '#bf8700',
});

/**
 * The chart colours `{ fg, bg, muted, grid, blue, red, draw, accent }` from the CSS
 * custom properties `--fg`, `--bg`, ... as computed on `el`, each falling back to
 * `fallback` (by default `FALLBACK_THEME`) when absent (or when there is no DOM, as in
 * Node). A `fallback` with other keys reads those properties instead (the arena has its
 * own palette).
 * @template {Record<string, string>} [T=typeof FALLBACK_THEME]
 * @param {Element | null | undefined} el
 * @param {T} [fallback]
 * @returns {T & {font: string}}
 */
export function readTheme(el, fallback = /** @type {T} */ (/** @type {unknown} */ (FALLBACK_THEME))) {
  /** @type {Record<string, string>} */
  const all = { ...fallback, font: 'system-ui, -apple-system, "Segoe UI", sans-serif' };
  const theme = /** @type {T & {font: string}} */ (all);
  const gcs = globalThis.getComputedStyle;
  if (!el || typeof gcs !== 'function') return theme;
  let style;
  try {
    style = gcs.call(globalThis, el);
  } catch {
    return theme; // not an Element (e.g. a stub canvas): keep the fallbacks
  }
  for (const k of Object.keys(fallback)) {
    const v = String(style.getPropertyValue(`--${k}`) || '').trim();
    if (v) all[k] = v;
  }
  if (style.fontFamily) all.font = style.fontFamily;
  return theme;
}

/**
 * The device pixel ratio, at most `max`; 1 where there is none (Node) or it is not a
 * positive number.
 * @param {number} [max]
 * @returns {number}
 */
export function pixelRatio(max = Infinity) {
  const raw = Number(globalThis.devicePixelRatio);
  return Number.isFinite(raw) && raw > 0 ? Math.min(raw, max) : 1;
}

const pinned = new WeakMap();

/**
 * Sizes `canvas`'s backing store to its CSS box times `devicePixelRatio` and returns
 * its 2D context scaled so that drawing is in CSS pixels, with the CSS size. The CSS
 * size is `opts.width` / `opts.height` when given, else the canvas's client size; a
 * canvas without layout (detached, hidden, or a stub in Node) keeps its last size (or
 * its attributes). A canvas whose CSS box is just its attributes (no CSS size) would
 * grow by the pixel ratio at each call, so its style size is pinned once, to the
 * attribute size. Returns `null` when there is no 2D context, or with `opts.laidOut`
 * when the canvas has no layout (hidden, zero-sized).
 * @param {HTMLCanvasElement} canvas
 * @param {{width?: number, height?: number, laidOut?: boolean}} [opts]
 * @returns {{ctx: CanvasRenderingContext2D, width: number, height: number, dpr: number} | null}
 */
export function fitCanvas(canvas, opts = {}) {
  if (!canvas || typeof canvas.getContext !== 'function') return null;
  // A chart in a hidden panel would be drawn at a guessed size and look wrong once shown.
  if (opts.laidOut && !(canvas.clientWidth > 0 && canvas.clientHeight > 0)) return null;
  const dpr = pixelRatio(4);
  const last = pinned.get(canvas);
  let w = Number(opts.width) || canvas.clientWidth || 0;
  let h = Number(opts.height) || canvas.clientHeight || 0;
  if (!(w > 0 && h > 0)) {
    w = last?.w || canvas.width || 300;
    h = last?.h || canvas.height || 150;
  } else if (!last && !opts.width && dpr !== 1 && w === canvas.width && h === canvas.height && canvas.style
             && !canvas.style.width && !canvas.style.height) {
    // Laid out at exactly its attribute size: most likely no CSS size at all.
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
  }
  const bw = Math.max(1, Math.round(w * dpr));
  const bh = Math.max(1, Math.round(h * dpr));
  if (canvas.width !== bw) canvas.width = bw;
  if (canvas.height !== bh) canvas.height = bh;
  pinned.set(canvas, { w, h });
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  ctx.setTransform(bw / w, 0, 0, bh / h, 0, 0);
  return { ctx, width: w, height: h, dpr };
}

/**
 * The canvas as a PNG blob (rejects when the browser cannot encode it).
 * @param {HTMLCanvasElement} canvas
 * @returns {Promise<Blob>}
 */
export function canvasToPNG(canvas) {
  return new Promise((resolve, reject) => {
    if (!canvas || typeof canvas.toBlob !== 'function') {
      reject(new TypeError('canvasToPNG: not a canvas'));
      return;
    }
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('canvasToPNG: the canvas could not be encoded'))), 'image/png');
  });
}
