// @ts-check
/** A player's root actions: visits, values and the chosen one, as bars. */

import { DASH, formatCount, formatInteger, formatPercent, formatValue } from '../../shared/format.js';
import { begin, clamp01, drawNoData, drawTitle, finite, fitText, font, setLabel, textWidth } from '../../canvas/chart-base.js';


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
