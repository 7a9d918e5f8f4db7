// @ts-check
/** The outcome bars of a study (the paper's Figures 2-3): wins and draws per setup, with error bars. */

import { formatPercent } from '../../shared/format.js';
import { niceTicks } from '../../canvas/ticks.js';
import { begin, clamp01, drawNoData, drawTitle, finite, fitText, font, setLabel, textWidth } from '../../canvas/chart-base.js';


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
