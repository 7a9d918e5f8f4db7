// @ts-check
/**
 * The pieces a canvas chart is drawn with: fonts and text widths, a cleared
 * background, the "nothing yet" message, the title, the legend (laid out on the
 * title's line or in rows under it), the x axis and the plot's frame. Colours come
 * from the theme that canvas.js reads (`readTheme`).
 */

// One font rule and one measure of text for every chart: the playground's charts use
// the same.
import { font, textWidth } from './chart-base.js';

export function setFont(ctx, theme, size, weight = 'normal') {
  ctx.font = font(theme, size, weight);
}

export { textWidth };

export function clear(ctx, theme, width, height) {
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  ctx.fillStyle = theme.bg;
  ctx.fillRect(0, 0, width, height);
}

export function emptyMessage(ctx, theme, width, height, text) {
  setFont(ctx, theme, 12);
  ctx.fillStyle = theme.muted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, width / 2, height / 2);
}

/** Draws a chart title at the top left and returns where it ends (CSS px). */
export function title(ctx, theme, text, x) {
  setFont(ctx, theme, 12, '600');
  ctx.fillStyle = theme.fg;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(text, x, 4);
  return x + textWidth(ctx, text);
}

export const LEGEND_ROW = 15; // CSS px per legend row
export const SWATCH = 20; // swatch line + gap before the text

/**
 * Places legend entries right-aligned: on the title's line when they all fit to the
 * right of it, else on as many rows under the title as the width needs (a narrow
 * screen or many actions). Returns each entry's `{ x, y }` (swatch start, text
 * middle) and the y where the plot may start.
 * @param {number[]} widths  text widths of the entries (CSS px)
 * @param {number} titleEnd  x where the title ends
 * @param {number} left  leftmost x the legend may use
 * @param {number} right  rightmost x
 * @param {number} plotTop  the plot's top when the legend shares the title's line
 * @returns {{ positions: {x: number, y: number}[], top: number }}
 */
export function legendLayout(widths, titleEnd, left, right, plotTop) {
  const gap = 10;
  const sizes = widths.map((w) => SWATCH + (Number.isFinite(w) ? w : 0));
  const total = sizes.reduce((a, b) => a + b, 0) + gap * Math.max(0, sizes.length - 1);
  if (sizes.length === 0) return { positions: [], top: plotTop };
  if (right - total >= titleEnd + 16) {
    let x = right - total;
    const positions = sizes.map((w) => {
      const at = { x, y: 11 };
      x += w + gap;
      return at;
    });
    return { positions, top: plotTop };
  }
  // Greedy rows, each right-aligned; an entry wider than the room gets a row alone.
  const rows = [];
  let row = [];
  let used = 0;
  sizes.forEach((w, i) => {
    const need = row.length ? used + gap + w : w;
    if (row.length && need > right - left) {
      rows.push(row);
      row = [];
      used = 0;
    }
    used = row.length ? used + gap + w : w;
    row.push(i);
  });
  rows.push(row);
  const positions = new Array(sizes.length);
  rows.forEach((r, k) => {
    const width = r.reduce((a, i) => a + sizes[i], 0) + gap * (r.length - 1);
    let x = Math.max(left, right - width);
    for (const i of r) {
      positions[i] = { x, y: 11 + LEGEND_ROW * (k + 1) };
      x += sizes[i] + gap;
    }
  });
  return { positions, top: plotTop + LEGEND_ROW * rows.length };
}

export function drawLegend(ctx, theme, items, titleEnd, left, right, plotTop) {
  setFont(ctx, theme, 11);
  const { positions, top } = legendLayout(items.map((it) => textWidth(ctx, it.text)), titleEnd, left, right, plotTop);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  items.forEach((it, i) => legendSwatch(ctx, it, positions[i].x, positions[i].y, theme));
  return top;
}

// Plot-area margins (CSS px): room for the y tick labels on the left and the x tick
// labels plus axis title below.
export const MARGIN = Object.freeze({ left: 50, right: 14, top: 24, bottom: 32 });


export function frame(ctx, theme, plot) {
  ctx.strokeStyle = theme.muted;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(plot.x0 + 0.5, plot.y0);
  ctx.lineTo(plot.x0 + 0.5, plot.y1 + 0.5);
  ctx.lineTo(plot.x1, plot.y1 + 0.5);
  ctx.stroke();
}

/** A legend entry: a short line in its colour and dash, then its text. */
export function legendSwatch(ctx, item, x, y, theme) {
  ctx.strokeStyle = item.color;
  ctx.lineWidth = 2;
  ctx.setLineDash(item.dash);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + 16, y);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = theme.fg;
  ctx.fillText(item.text, x + 20, y);
}
