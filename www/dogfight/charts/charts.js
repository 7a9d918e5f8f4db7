// @ts-check
/**
 * Small, dependency-free canvas charts for the playground.
 *
 * Every draw function sizes the canvas backing store to its CSS box times
 * `devicePixelRatio` (crisp on high-DPI screens), reads its colours from CSS custom
 * properties on the canvas at each call (so a theme switch only needs a redraw), and
 * draws a "no data" state instead of throwing on empty or degenerate input. Call the
 * draw function again after the canvas is resized.
 *
 * Give each canvas a CSS width and height (e.g. `width: 100%; height: 220px`): the
 * backing store is derived from the CSS box, so a canvas sized only by its `width` /
 * `height` attributes is pinned to that size once (see `fitCanvas`).
 *
 * The pure helpers (colour scale, ticks, labels) are exported for tests and for the
 * other modules of the page; the canvas plumbing is canvas.js, number formats format.js.
 */

import { FALLBACK_THEME, readTheme, fitCanvas } from '../../canvas/canvas.js';
import { maneuverAbbrev } from '../maneuver-names.js';
import { DASH, formatCount, formatInteger, formatPercent, formatValue } from '../../shared/format.js';

export { maneuverAbbrev };

// ---------------------------------------------------------------------------------
// Colours

/**
 * Parses `#rgb`, `#rrggbb`, `#rrggbbaa`, `rgb(r, g, b)` and `rgba(r, g, b, a)` (also the
 * space-separated CSS 4 form) into `{ r, g, b, a }` (0-255, alpha 0-1); `null` for
 * anything else (named colours, `oklch()`, ...), so callers can fall back.
 * @param {string} s
 * @returns {{r: number, g: number, b: number, a: number} | null}
 */
export function parseColor(s) {
  if (typeof s !== 'string') return null;
  const t = s.trim().toLowerCase();
  let m = /^#([0-9a-f]{3,8})$/.exec(t);
  if (m) {
    const h = m[1];
    if (h.length === 3 || h.length === 4) {
      const d = [...h].map((c) => parseInt(c + c, 16));
      return { r: d[0], g: d[1], b: d[2], a: h.length === 4 ? d[3] / 255 : 1 };
    }
    if (h.length === 6 || h.length === 8) {
      const d = [0, 2, 4, 6].map((i) => parseInt(h.slice(i, i + 2), 16));
      return { r: d[0], g: d[1], b: d[2], a: h.length === 8 ? d[3] / 255 : 1 };
    }
    return null;
  }
  m = /^rgba?\(\s*([^)]*)\)$/.exec(t);
  if (m) {
    const parts = m[1].split(/[\s,/]+/).filter(Boolean);
    if (parts.length < 3 || parts.length > 4) return null;
    const ch = parts.slice(0, 3).map((p) => (p.endsWith('%') ? parseFloat(p) * 2.55 : parseFloat(p)));
    let a = 1;
    if (parts.length === 4) a = parts[3].endsWith('%') ? parseFloat(parts[3]) / 100 : parseFloat(parts[3]);
    if (![...ch, a].every(Number.isFinite)) return null;
    const c = (x) => Math.min(255, Math.max(0, x));
    return { r: c(ch[0]), g: c(ch[1]), b: c(ch[2]), a: Math.min(1, Math.max(0, a)) };
  }
  return null;
}

/**
 * `a + (b - a) * t` per channel, `t` clamped to [0, 1].
 * @param {{r: number, g: number, b: number}} a
 * @param {{r: number, g: number, b: number}} b
 * @param {number} t
 * @returns {{r: number, g: number, b: number, a: number}}
 */
export function mixColor(a, b, t) {
  const u = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0));
  return {
    r: a.r + (b.r - a.r) * u,
    g: a.g + (b.g - a.g) * u,
    b: a.b + (b.b - a.b) * u,
    a: 1,
  };
}

/**
 * A colour as `rgb(r, g, b)` (channels rounded), or `rgba(...)` when translucent.
 * @param {{r: number, g: number, b: number, a?: number}} c
 * @returns {string}
 */
export function colorToCss(c) {
  const r = Math.round(c.r);
  const g = Math.round(c.g);
  const b = Math.round(c.b);
  const a = c.a ?? 1;
  return a >= 1 ? `rgb(${r}, ${g}, ${b})` : `rgba(${r}, ${g}, ${b}, ${+a.toFixed(3)})`;
}

/**
 * WCAG relative luminance of a colour (0 black to 1 white).
 * @param {{r: number, g: number, b: number}} c
 * @returns {number}
 */
export function luminance(c) {
  const lin = (x) => {
    const s = x / 255;
    return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

/**
 * WCAG contrast ratio of two colours (1 to 21).
 * @param {{r: number, g: number, b: number}} a
 * @param {{r: number, g: number, b: number}} b
 * @returns {number}
 */
export function contrastRatio(a, b) {
  const la = luminance(a);
  const lb = luminance(b);
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}

/**
 * The more legible of the theme's `fg` and `bg` on a background colour (CSS string).
 * @param {string} background
 * @param {{fg: string, bg: string}} [theme]
 * @returns {string}
 */
export function textColorOn(background, theme = FALLBACK_THEME) {
  const bgc = parseColor(background);
  const fg = colorOr(theme.fg, FALLBACK_THEME.fg);
  const bg = colorOr(theme.bg, FALLBACK_THEME.bg);
  if (!bgc) return theme.fg;
  return contrastRatio(bgc, fg) >= contrastRatio(bgc, bg) ? theme.fg : theme.bg;
}

/**
 * `s` parsed, or else `fallback` (one of the page's own colours, which always parse).
 * @param {string} s
 * @param {string} fallback
 * @returns {{r: number, g: number, b: number, a: number}}
 */
function colorOr(s, fallback) {
  return parseColor(s) ?? /** @type {{r: number, g: number, b: number, a: number}} */ (parseColor(fallback));
}

/**
 * The heat-map colour of a value in [0, 1] (player 1's normalised value), diverging
 * around 0.5: red-ish below (good for player 2), blue-ish above (good for player 1),
 * a neutral between the theme's background and foreground at 0.5. Values outside
 * [0, 1] are clamped; a non-finite value gets the neutral colour with no hue (the
 * caller prints a dash in it). Saturation grows as sqrt(|v - 0.5|) so the small
 * differences typical of a root matrix (0.45 vs 0.55) are still visible.
 * @param {number} value
 * @param {{fg: string, bg: string, blue: string, red: string}} [theme]
 * @returns {string}
 */
export function divergingColor(value, theme = FALLBACK_THEME) {
  return divergingScale(theme)(value);
}

/**
 * `divergingColor` under one theme, its colours parsed once: for drawing thousands of
 * cells (the tree view), where parsing the theme for each cell cost most of a frame.
 * @param {{fg: string, bg: string, blue: string, red: string}} [theme]
 * @returns {(value: number) => string}
 */
export function divergingScale(theme = FALLBACK_THEME) {
  const fg = colorOr(theme.fg, FALLBACK_THEME.fg);
  const bg = colorOr(theme.bg, FALLBACK_THEME.bg);
  const neutral = mixColor(bg, fg, 0.07);
  const red = colorOr(theme.red, FALLBACK_THEME.red);
  const blue = colorOr(theme.blue, FALLBACK_THEME.blue);
  return (value) => {
    if (typeof value !== 'number' || !Number.isFinite(value)) return colorToCss(neutral);
    const t = Math.min(1, Math.max(-1, (value - 0.5) / 0.5));
    const end = t < 0 ? red : blue;
    // Cap at 85 % of the end colour so the printed value stays readable on the cell.
    return colorToCss(mixColor(neutral, end, 0.85 * Math.sqrt(Math.abs(t))));
  };
}

// ---------------------------------------------------------------------------------
// Numbers and labels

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

const DEFAULT_ACTIONS = ['left', 'hold', 'right'];

/**
 * The principal line (joint actions `[a1, a2]` from the root down, as in
 * `SearchReport.principalLine`) as text, player 1's maneuver first: "L/H, H/R, R/R".
 * `names1` / `names2` are the players' action names (default left/hold/right); an
 * index without a name is "?". At most `max` steps are shown, then an ellipsis.
 * An empty or missing line is an en dash.
 * @param {Array<[number, number]> | null | undefined} line
 * @param {string[]} [names1]
 * @param {string[]} [names2]
 * @param {{max?: number}} [opts]
 * @returns {string}
 */
export function formatPrincipalLine(line, names1 = DEFAULT_ACTIONS, names2 = DEFAULT_ACTIONS, opts = {}) {
  if (!Array.isArray(line) || line.length === 0) return DASH;
  const m = opts.max;
  const max = m !== undefined && Number.isFinite(m) && m > 0 ? Math.floor(m) : Infinity;
  const name = (names, i) => (Array.isArray(names) && Number.isInteger(i) ? names[i] : undefined);
  const steps = line.slice(0, max).map((pair) => {
    const [a, b] = Array.isArray(pair) ? pair : [];
    return `${maneuverAbbrev(name(names1, a))}/${maneuverAbbrev(name(names2, b))}`;
  });
  return steps.join(', ') + (line.length > max ? ', \u2026' : '');
}

// ---------------------------------------------------------------------------------
// Canvas plumbing

function font(theme, size, weight = 'normal') {
  return `${weight} ${Math.max(7, Math.round(size))}px ${theme.font}`;
}

function textWidth(ctx, s) {
  const m = ctx.measureText(s);
  return m && Number.isFinite(m.width) ? m.width : s.length * 6;
}

/** Shortens `s` with an ellipsis to fit `max` CSS pixels in the current font. */
function fitText(ctx, s, max) {
  if (textWidth(ctx, s) <= max) return s;
  let lo = 0;
  let hi = s.length;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (textWidth(ctx, `${s.slice(0, mid)}\u2026`) <= max) lo = mid;
    else hi = mid - 1;
  }
  return lo > 0 ? `${s.slice(0, lo)}\u2026` : '';
}

function setLabel(canvas, text) {
  if (typeof canvas.setAttribute !== 'function') return;
  if (typeof canvas.getAttribute === 'function' && !canvas.getAttribute('role')) canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', text);
}

/**
 * Prepares a draw: fits the canvas, reads the theme, paints the background (so an
 * exported PNG has the page's background, not transparency).
 */
function begin(canvas, opts) {
  const fit = fitCanvas(canvas, opts);
  if (!fit) return null;
  const theme = readTheme(canvas);
  const { ctx, width, height } = fit;
  ctx.clearRect(0, 0, width, height);
  ctx.fillStyle = theme.bg;
  ctx.fillRect(0, 0, width, height);
  ctx.textBaseline = 'alphabetic';
  ctx.lineCap = 'butt';
  ctx.globalAlpha = 1;
  return { ctx, width, height, theme };
}

function drawTitle(ctx, theme, title, width) {
  if (!title) return 0;
  ctx.fillStyle = theme.fg;
  ctx.font = font(theme, 13, '600');
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(fitText(ctx, String(title), width - 16), 8, 6);
  return 24;
}

function drawNoData(ctx, theme, x, y, w, h, message = 'No data') {
  ctx.fillStyle = theme.muted;
  ctx.font = font(theme, 12);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(fitText(ctx, message, Math.max(0, w - 8)), x + w / 2, y + h / 2);
}

/** @type {(v: unknown) => v is number} */
const finite = (v) => typeof v === 'number' && Number.isFinite(v);
const clamp01 = (v) => Math.min(1, Math.max(0, v));

// ---------------------------------------------------------------------------------
// Outcome bars (the paper's Figures 2-3)

const OUTCOMES = [
  { key: 'pW1', color: 'blue', label: 'Blue wins' },
  { key: 'pW2', color: 'red', label: 'Red wins' },
  { key: 'pD', color: 'draw', label: 'Draw' },
];

function groupHasData(g) {
  return g && finite(g.games) && g.games > 0 && OUTCOMES.some((o) => finite(g[o.key]));
}

/**
 * A text description of outcome groups (the canvas's accessible name).
 * @param {Array<object>} groups
 * @param {{labels?: {pW1?: string, pW2?: string, pD?: string}}} [opts]
 * @returns {string}
 */
export function describeOutcomes(groups, opts = {}) {
  if (!Array.isArray(groups) || !groups.some(groupHasData)) return 'Outcome chart: no data';
  return groups
    .map((g, i) => {
      const label = g?.label ?? `Group ${i + 1}`;
      if (!groupHasData(g)) return `${label}: no data`;
      const parts = OUTCOMES.map((o) => {
        const ci = g.ci?.[o.key];
        const range = Array.isArray(ci) && finite(ci[0]) && finite(ci[1])
          ? ` (95% ${formatPercent(ci[0])}\u2013${formatPercent(ci[1])})` : '';
        return `${opts.labels?.[o.key] ?? o.label} ${formatPercent(g[o.key])}${range}`;
      });
      return `${label}, ${g.games} games: ${parts.join(', ')}`;
    })
    .join('; ');
}

/**
 * Grouped bars of P(aircraft 1 wins), P(aircraft 2 wins) and P(draw) with 95 %
 * interval whiskers, one group per study (the paper's Figures 2-3).
 * `groups`: `[{ label, games, pW1, pW2, pD, ci: { pW1: [lo, hi], ... }, paper?: { pW1, pW2, pD } }]`
 * (a wasm `summarize()` output plus a label); `paper` values are drawn as markers.
 * A group with 0 games, or no groups, is drawn as "no data".
 * @param {HTMLCanvasElement} canvas
 * @param {Array<{label?: string, games: number, pW1: number, pW2: number, pD: number, ci?: {pW1?: number[], pW2?: number[], pD?: number[]}, paper?: {pW1?: number, pW2?: number, pD?: number}}>} groups
 * @param {{title?: string, labels?: {pW1?: string, pW2?: string, pD?: string}, showValues?: boolean, width?: number, height?: number}} [opts]
 */
export function drawOutcomeBars(canvas, groups, opts = {}) {
  const b = begin(canvas, opts);
  if (!b) return;
  const { ctx, width, height, theme } = b;
  const list = Array.isArray(groups) ? groups : [];
  setLabel(canvas, `${opts.title ? `${opts.title}. ` : ''}${describeOutcomes(list, opts)}`);
  let top = drawTitle(ctx, theme, opts.title, width) + 4;

  // Legend: one row of swatches, then the whisker note.
  const hasPaper = list.some((g) => groupHasData(g) && OUTCOMES.some((o) => finite(g.paper?.[o.key])));
  const items = OUTCOMES.map((o) => ({ label: opts.labels?.[o.key] ?? o.label, color: theme[o.color], kind: 'box' }));
  if (hasPaper) items.push({ label: 'Paper', color: theme.accent, kind: 'mark' });
  ctx.font = font(theme, 11);
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  let lx = 8;
  const ly = top + 6;
  for (const it of items) {
    if (it.kind === 'box') {
      ctx.fillStyle = it.color;
      ctx.fillRect(lx, ly - 5, 10, 10);
    } else {
      ctx.fillStyle = it.color;
      ctx.fillRect(lx - 1, ly - 1.5, 12, 3);
    }
    ctx.fillStyle = theme.fg;
    ctx.fillText(it.label, lx + 14, ly);
    lx += 14 + textWidth(ctx, it.label) + 14;
  }
  const note = 'whiskers: 95% interval';
  if (lx + textWidth(ctx, note) < width - 8) {
    ctx.fillStyle = theme.muted;
    ctx.fillText(note, lx, ly);
  }
  top += 20;

  const left = 44;
  const right = width - 10;
  const plotTop = top + 14; // head-room for the labels of bars near 100 %
  const plotBottom = height - 34;
  const pw = right - left;
  const ph = plotBottom - plotTop;
  if (!list.some(groupHasData)) {
    drawNoData(ctx, theme, 0, top, width, height - top);
    return;
  }
  if (pw < 40 || ph < 30) {
    drawNoData(ctx, theme, 0, top, width, height - top, 'Too small');
    return;
  }
  const y = (p) => plotBottom - clamp01(p) * ph;

  // Grid and y axis (percent).
  ctx.font = font(theme, 10);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 1;
  for (const t of niceTicks(0, 100, ph > 160 ? 5 : 2)) {
    const yy = Math.round(y(t / 100)) + 0.5;
    ctx.strokeStyle = theme.grid;
    ctx.beginPath();
    ctx.moveTo(left, yy);
    ctx.lineTo(right, yy);
    ctx.stroke();
    ctx.fillStyle = theme.muted;
    ctx.fillText(`${t}%`, left - 5, yy);
  }

  const slot = pw / list.length;
  const barW = Math.max(3, Math.min(46, (slot * 0.78) / 3));
  const valueFont = barW >= 26 ? 11 : barW >= 16 ? 10 : 8;
  list.forEach((g, gi) => {
    const cx = left + slot * (gi + 0.5);
    // Group label and size under the axis.
    ctx.fillStyle = theme.fg;
    ctx.font = font(theme, 12, '600');
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillText(fitText(ctx, String(g?.label ?? `Group ${gi + 1}`), slot - 4), cx, plotBottom + 5);
    ctx.fillStyle = theme.muted;
    ctx.font = font(theme, 10);
    ctx.fillText(fitText(ctx, `n = ${finite(g?.games) ? g.games : 0}`, slot - 4), cx, plotBottom + 20);
    if (!groupHasData(g)) {
      drawNoData(ctx, theme, cx - slot / 2, plotTop, slot, ph);
      return;
    }
    OUTCOMES.forEach((o, k) => {
      const x0 = cx + (k - 1.5) * barW;
      const p = g[o.key];
      const bx = x0 + 1;
      const bw = barW - 2;
      let labelTop = plotBottom;
      if (finite(p)) {
        ctx.fillStyle = theme[o.color];
        const yt = y(p);
        ctx.fillRect(bx, yt, bw, plotBottom - yt);
        labelTop = yt;
      }
      const ci = g.ci?.[o.key];
      if (Array.isArray(ci) && finite(ci[0]) && finite(ci[1])) {
        const ylo = y(Math.min(ci[0], ci[1]));
        const yhi = y(Math.max(ci[0], ci[1]));
        const xm = Math.round(bx + bw / 2) + 0.5;
        const cap = Math.max(2, bw * 0.22);
        ctx.strokeStyle = theme.fg;
        ctx.lineWidth = 1.25;
        ctx.beginPath();
        ctx.moveTo(xm, ylo);
        ctx.lineTo(xm, yhi);
        ctx.moveTo(xm - cap, yhi);
        ctx.lineTo(xm + cap, yhi);
        ctx.moveTo(xm - cap, ylo);
        ctx.lineTo(xm + cap, ylo);
        ctx.stroke();
        labelTop = Math.min(labelTop, yhi);
      }
      const pp = g.paper?.[o.key];
      if (finite(pp)) {
        const yp = y(pp);
        ctx.fillStyle = theme.accent;
        ctx.fillRect(bx - 2, yp - 1.5, bw + 4, 3);
        ctx.strokeStyle = theme.bg; // a thin halo keeps the marker visible on its bar
        ctx.lineWidth = 0.75;
        ctx.strokeRect(bx - 2, yp - 1.5, bw + 4, 3);
        labelTop = Math.min(labelTop, yp - 2);
      }
      if (opts.showValues !== false && finite(p)) {
        ctx.fillStyle = theme.fg;
        ctx.font = font(theme, valueFont);
        ctx.textAlign = 'center';
        ctx.textBaseline = 'bottom';
        ctx.fillText(formatPercent(p), bx + bw / 2, Math.max(labelTop - 3, plotTop - 2));
      }
    });
  });
  // Baseline over the bars' feet.
  ctx.strokeStyle = theme.muted;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(left, Math.round(plotBottom) + 0.5);
  ctx.lineTo(right, Math.round(plotBottom) + 0.5);
  ctx.stroke();
}

// ---------------------------------------------------------------------------------
// Heat map

/**
 * The matrix as rows of numbers (`NaN` for bad entries) and its shape, or `null` when
 * there is nothing to draw.
 */
function normaliseMatrix(matrix) {
  if (!Array.isArray(matrix) || matrix.length === 0) return null;
  const cols = Math.max(0, ...matrix.map((r) => (Array.isArray(r) ? r.length : 0)));
  if (cols === 0) return null;
  const rows = matrix.map((r) =>
    Array.from({ length: cols }, (_, j) => (Array.isArray(r) && finite(r[j]) ? r[j] : NaN)));
  return { rows, n: rows.length, m: cols };
}

/**
 * @param {unknown} s
 * @param {number} len
 * @returns {s is number[]}
 */
function validStrategy(s, len) {
  return Array.isArray(s) && s.length === len && s.every(finite);
}

/**
 * A text description of a heat map (the canvas's accessible name).
 * @param {number[][]} matrix
 * @param {{rowLabels?: string[], colLabels?: string[], rowTitle?: string, colTitle?: string, rowStrategy?: number[] | null, colStrategy?: number[] | null}} [opts]
 * @returns {string}
 */
export function describeHeatmap(matrix, opts = {}) {
  const mm = normaliseMatrix(matrix);
  if (!mm) return 'Heat map: no data';
  const rl = (i) => opts.rowLabels?.[i] ?? `row ${i + 1}`;
  const cl = (j) => opts.colLabels?.[j] ?? `column ${j + 1}`;
  const cells = mm.rows.map((r, i) => `${rl(i)}: ${r.map((v, j) => `${cl(j)} ${formatValue(v)}`).join(', ')}`);
  let s = `${opts.rowTitle ?? 'Rows'} by ${opts.colTitle ?? 'columns'}. ${cells.join('; ')}.`;
  if (validStrategy(opts.rowStrategy, mm.n)) s += ` Row Nash strategy: ${opts.rowStrategy.map((p, i) => `${rl(i)} ${formatPercent(p)}`).join(', ')}.`;
  if (validStrategy(opts.colStrategy, mm.m)) s += ` Column Nash strategy: ${opts.colStrategy.map((p, j) => `${cl(j)} ${formatPercent(p)}`).join(', ')}.`;
  return s;
}

/**
 * An n x m value matrix as a heat map (colour from `divergingColor`: blue-ish above
 * 0.5 is good for player 1, red-ish below good for player 2), its value printed in
 * each cell with the visit count below when `opts.visits` is given, and the Nash
 * mixed strategies as bars with percentages along the right edge (rows, `rowStrategy`)
 * and the bottom (columns, `colStrategy`). Passing a strategy as `null` (no Nash
 * solution) shows "n/a" there; leaving both out hides the strips. Non-finite cells
 * are printed as a dash; an empty matrix draws "no data".
 * @param {HTMLCanvasElement} canvas
 * @param {number[][]} matrix
 * @param {{rowLabels?: string[], colLabels?: string[], rowTitle?: string, colTitle?: string, rowStrategy?: number[] | null, colStrategy?: number[] | null, visits?: number[][], title?: string, value?: number | null, rowColor?: string, colColor?: string, width?: number, height?: number}} [opts]
 */
export function drawHeatmap(canvas, matrix, opts = {}) {
  const b = begin(canvas, opts);
  if (!b) return;
  const { ctx, width, height, theme } = b;
  setLabel(canvas, `${opts.title ? `${opts.title}. ` : ''}${describeHeatmap(matrix, opts)}`);
  let title = opts.title ?? '';
  if (finite(opts.value)) title += `${title ? ' \u00b7 ' : ''}Nash value ${formatValue(opts.value, 3)}`;
  const top0 = drawTitle(ctx, theme, title, width) + 2;
  const mm = normaliseMatrix(matrix);
  if (!mm) {
    drawNoData(ctx, theme, 0, top0, width, height - top0);
    return;
  }
  const { rows, n, m } = mm;
  const strips = 'rowStrategy' in opts || 'colStrategy' in opts;
  const rowLabels = Array.from({ length: n }, (_, i) => String(opts.rowLabels?.[i] ?? i + 1));
  const colLabels = Array.from({ length: m }, (_, j) => String(opts.colLabels?.[j] ?? j + 1));

  ctx.font = font(theme, 11);
  const rowTitleW = opts.rowTitle ? 16 : 0;
  const labelW = Math.min(width * 0.25, Math.max(...rowLabels.map((s) => textWidth(ctx, s)), strips ? textWidth(ctx, 'Nash') : 0) + 8);
  const left = 6 + rowTitleW + labelW;
  const stripR = strips ? Math.min(78, Math.max(50, width * 0.16)) : 0;
  const stripB = strips ? 30 : 0;
  const colTitleH = opts.colTitle ? 15 : 0;
  const top = top0 + colTitleH + 16;
  const right = width - 6 - stripR;
  const bottom = height - 6 - stripB;
  const gw = right - left;
  const gh = bottom - top;
  if (gw < 20 * m || gh < 12 * n) {
    drawNoData(ctx, theme, 0, top0, width, height - top0, 'Too small');
    return;
  }
  const cw = gw / m;
  const ch = gh / n;

  // Axis titles.
  ctx.fillStyle = theme.muted;
  ctx.font = font(theme, 11, '600');
  if (opts.colTitle) {
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillText(fitText(ctx, String(opts.colTitle), gw), left + gw / 2, top0);
  }
  if (opts.rowTitle) {
    ctx.save();
    ctx.translate(6 + 6, top + gh / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(fitText(ctx, String(opts.rowTitle), gh), 0, 0);
    ctx.restore();
  }
  // Row and column labels.
  ctx.fillStyle = theme.fg;
  ctx.font = font(theme, 11);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  colLabels.forEach((s, j) => ctx.fillText(fitText(ctx, s, cw - 2), left + cw * (j + 0.5), top - 3));
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  rowLabels.forEach((s, i) => ctx.fillText(fitText(ctx, s, labelW - 4), left - 5, top + ch * (i + 0.5)));

  // Cells.
  const valueSize = Math.max(8, Math.min(16, ch * 0.3, cw * 0.22));
  const visitSize = Math.max(7, Math.min(11, valueSize * 0.7));
  const showVisits = Array.isArray(opts.visits) && ch >= valueSize + visitSize + 8;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      const v = rows[i][j];
      const x = left + cw * j;
      const yy = top + ch * i;
      const fill = divergingColor(v, theme);
      ctx.fillStyle = fill;
      ctx.fillRect(x, yy, cw, ch);
      ctx.fillStyle = textColorOn(fill, theme);
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.font = font(theme, valueSize, '600');
      const cy = yy + ch / 2 - (showVisits ? visitSize * 0.6 : 0);
      ctx.fillText(formatValue(v), x + cw / 2, cy);
      if (showVisits) {
        const visits = opts.visits?.[i]?.[j];
        ctx.font = font(theme, visitSize);
        ctx.fillText(fitText(ctx, `n ${formatCount(visits)}`, cw - 4), x + cw / 2, cy + valueSize * 0.6 + visitSize * 0.7);
      }
    }
  }
  // Cell borders in the background colour: a clean grid in both themes.
  ctx.strokeStyle = theme.bg;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (let j = 1; j < m; j++) {
    ctx.moveTo(left + cw * j, top);
    ctx.lineTo(left + cw * j, bottom);
  }
  for (let i = 1; i < n; i++) {
    ctx.moveTo(left, top + ch * i);
    ctx.lineTo(right, top + ch * i);
  }
  ctx.stroke();
  ctx.strokeStyle = theme.grid;
  ctx.lineWidth = 1;
  ctx.strokeRect(left + 0.5, top + 0.5, gw - 1, gh - 1);

  if (!strips) return;
  const rowColor = opts.rowColor ?? theme.blue;
  const colColor = opts.colColor ?? theme.red;
  // Right strip: the row player's Nash probabilities.
  const sx = right + 8;
  const sw = stripR - 10;
  ctx.fillStyle = theme.muted;
  ctx.font = font(theme, 10, '600');
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText('Nash', sx, top - 3);
  if (validStrategy(opts.rowStrategy, n)) {
    ctx.font = font(theme, 10);
    ctx.textBaseline = 'middle';
    opts.rowStrategy.forEach((p, i) => {
      const cy = top + ch * (i + 0.5);
      const barH = Math.min(8, ch * 0.3);
      ctx.fillStyle = theme.grid;
      ctx.fillRect(sx, cy - barH - 1, sw, barH);
      ctx.fillStyle = rowColor;
      ctx.fillRect(sx, cy - barH - 1, sw * clamp01(p), barH);
      ctx.fillStyle = theme.fg;
      ctx.fillText(formatPercent(p), sx, cy + 7);
    });
  } else {
    drawNoData(ctx, theme, sx - 4, top, sw + 8, gh, 'n/a');
  }
  // Bottom strip: the column player's Nash probabilities.
  const sy = bottom + 6;
  ctx.fillStyle = theme.muted;
  ctx.font = font(theme, 10, '600');
  ctx.textAlign = 'right';
  ctx.textBaseline = 'top';
  ctx.fillText('Nash', left - 5, sy);
  if (validStrategy(opts.colStrategy, m)) {
    ctx.font = font(theme, 10);
    opts.colStrategy.forEach((p, j) => {
      const x = left + cw * j + 4;
      const w = cw - 8;
      ctx.fillStyle = theme.grid;
      ctx.fillRect(x, sy + 1, w, 6);
      ctx.fillStyle = colColor;
      ctx.fillRect(x, sy + 1, w * clamp01(p), 6);
      ctx.fillStyle = theme.fg;
      ctx.textAlign = 'center';
      ctx.fillText(formatPercent(p), x + w / 2, sy + 10);
    });
  } else {
    drawNoData(ctx, theme, left, sy, gw, stripB - 6, 'n/a');
  }
}

// ---------------------------------------------------------------------------------
// Action bars

function chosenIndex(report, chosen) {
  if (Number.isInteger(chosen)) return chosen;
  if (typeof chosen === 'string' && Array.isArray(report?.actions)) return report.actions.indexOf(chosen);
  return -1;
}

/**
 * A text description of one player's root marginals (the canvas's accessible name).
 * @param {1 | 2} player
 * @param {{actions: string[], visits: number[], mean: Array<number | null>, probabilities: number[]} | null} report
 * @param {{chosen?: number | string}} [opts]
 * @returns {string}
 */
export function describeActions(player, report, opts = {}) {
  const who = player === 2 ? 'Aircraft 2 (red)' : 'Aircraft 1 (blue)';
  if (!report || !Array.isArray(report.actions) || report.actions.length === 0) return `${who}: no data`;
  const c = chosenIndex(report, opts.chosen);
  return `${who}: ${report.actions.map((a, i) => {
    const visited = finite(report.visits?.[i]) && report.visits[i] > 0;
    return `${a} ${formatPercent(report.probabilities?.[i])}, ${formatInteger(report.visits?.[i] ?? NaN)} visits, mean ${visited ? formatValue(report.mean?.[i], 3) : 'none'}${i === c ? ' (chosen)' : ''}`;
  }).join('; ')}`;
}

/**
 * One player's root marginals (a `PlayerReport`): per maneuver a bar of its
 * probability under the final-move rule, with the visit count `n` and mean value `q`
 * (a dash when unvisited: a mean of an unvisited action means nothing, whatever the
 * report holds). `opts.chosen` (index or action name) highlights the maneuver flown.
 * @param {HTMLCanvasElement} canvas
 * @param {1 | 2} player
 * @param {{actions: string[], visits: number[], mean: Array<number | null>, probabilities: number[]} | null} report
 * @param {{chosen?: number | string, title?: string, width?: number, height?: number}} [opts]
 */
export function drawActionBars(canvas, player, report, opts = {}) {
  const b = begin(canvas, opts);
  if (!b) return;
  const { ctx, width, height, theme } = b;
  setLabel(canvas, describeActions(player, report, opts));
  const color = player === 2 ? theme.red : theme.blue;
  const top = drawTitle(ctx, theme, opts.title, width) + 4;
  if (!report || !Array.isArray(report.actions) || report.actions.length === 0) {
    drawNoData(ctx, theme, 0, top, width, height - top);
    return;
  }
  const actions = report.actions;
  const k = actions.length;
  const rowH = (height - top - 6) / k;
  if (rowH < 10 || width < 120) {
    drawNoData(ctx, theme, 0, top, width, height - top, 'Too small');
    return;
  }
  const c = chosenIndex(report, opts.chosen);
  const size = Math.max(9, Math.min(13, rowH * 0.4));
  ctx.font = font(theme, size, '700');
  const labelW = Math.min(width * 0.3, Math.max(...actions.map((a) => textWidth(ctx, String(a)))) + 22);
  ctx.font = font(theme, size - 1);
  const stats = actions.map((_, i) => {
    const n = report.visits?.[i];
    const visited = finite(n) && n > 0;
    return `n ${formatCount(n)}  q ${visited ? formatValue(report.mean?.[i], 3) : DASH}`;
  });
  const statsW = Math.min(width * 0.38, Math.max(...stats.map((s) => textWidth(ctx, s))) + 10);
  const pctW = textWidth(ctx, '100%') + 8;
  const barX = 8 + labelW;
  const barW = Math.max(10, width - 8 - statsW - pctW - barX);
  actions.forEach((a, i) => {
    const y0 = top + rowH * i;
    const cy = y0 + rowH / 2;
    const barH = Math.max(6, Math.min(18, rowH * 0.5));
    const p = report.probabilities?.[i];
    const isChosen = i === c;
    if (isChosen) {
      // Marker triangle and outline: visible without relying on colour alone.
      ctx.fillStyle = theme.accent;
      ctx.beginPath();
      ctx.moveTo(6, cy - 5);
      ctx.lineTo(12, cy);
      ctx.lineTo(6, cy + 5);
      ctx.closePath();
      ctx.fill();
      ctx.strokeStyle = theme.accent;
      ctx.lineWidth = 2;
      ctx.strokeRect(barX - 2, cy - barH / 2 - 2, barW + 4, barH + 4);
    }
    ctx.fillStyle = theme.fg;
    ctx.font = font(theme, size, isChosen ? '700' : 'normal');
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText(fitText(ctx, String(a), labelW - 20), 16, cy);
    ctx.fillStyle = theme.grid;
    ctx.fillRect(barX, cy - barH / 2, barW, barH);
    if (finite(p)) {
      ctx.fillStyle = color;
      ctx.globalAlpha = isChosen || c < 0 ? 1 : 0.6;
      ctx.fillRect(barX, cy - barH / 2, barW * clamp01(p), barH);
      ctx.globalAlpha = 1;
    }
    ctx.fillStyle = theme.fg;
    ctx.font = font(theme, size - 1, '600');
    ctx.fillText(formatPercent(p), barX + barW + 6, cy);
    ctx.fillStyle = theme.muted;
    ctx.font = font(theme, size - 1);
    ctx.textAlign = 'right';
    ctx.fillText(fitText(ctx, stats[i], statsW), width - 8, cy);
  });
}
