// @ts-check
/**
 * What the playground's charts share on a canvas: fonts, text that fits a width, the
 * canvas's text alternative (aria-label), the start of a draw (sizing, theme,
 * background), the title and the "no data" state.
 */

import { readTheme, fitCanvas } from './canvas.js';


export function font(theme, size, weight = 'normal') {
  return `${weight} ${Math.max(7, Math.round(size))}px ${theme.font}`;
}

export function textWidth(ctx, s) {
  const m = ctx.measureText(s);
  return m && Number.isFinite(m.width) ? m.width : s.length * 6;
}

/** Shortens `s` with an ellipsis to fit `max` CSS pixels in the current font. */
export function fitText(ctx, s, max) {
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

export function setLabel(canvas, text) {
  if (typeof canvas.setAttribute !== 'function') return;
  if (typeof canvas.getAttribute === 'function' && !canvas.getAttribute('role')) canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', text);
}

/**
 * Prepares a draw: fits the canvas, reads the theme, paints the background (so an
 * exported PNG has the page's background, not transparency).
 */
export function begin(canvas, opts) {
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

export function drawTitle(ctx, theme, title, width) {
  if (!title) return 0;
  ctx.fillStyle = theme.fg;
  ctx.font = font(theme, 13, '600');
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(fitText(ctx, String(title), width - 16), 8, 6);
  return 24;
}

export function drawNoData(ctx, theme, x, y, w, h, message = 'No data') {
  ctx.fillStyle = theme.muted;
  ctx.font = font(theme, 12);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(fitText(ctx, message, Math.max(0, w - 8)), x + w / 2, y + h / 2);
}

/** @type {(v: unknown) => v is number} */
export const finite = (v) => typeof v === 'number' && Number.isFinite(v);
export const clamp01 = (v) => Math.min(1, Math.max(0, v));
