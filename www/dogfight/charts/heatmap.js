// @ts-check
/** The heatmap of a joint-action value matrix, with the players' strategies beside it. */

import { formatCount, formatPercent, formatValue } from '../../shared/format.js';
import { divergingColor, textColorOn } from '../../canvas/colour.js';
import { begin, clamp01, drawNoData, drawTitle, finite, fitText, font, setLabel, textWidth } from '../../canvas/chart-base.js';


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
