// @ts-check
/**
 * Colours as numbers: parse a CSS colour, mix two, write one back, luminance and
 * contrast (WCAG), the text colour that reads on a background, and the diverging
 * blue-neutral-red scale the heatmaps and the tree colour values with.
 */

import { FALLBACK_THEME } from './canvas.js';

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
