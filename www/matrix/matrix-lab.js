// @ts-check
/**
 * The matrix mode, hands on: pick one of the core's matrix games (`matrixPresets()`),
 * edit its payoffs, and see the exact Nash point (`solveMatrixGame`) and the
 * strategy path of UCB1 (DUCT), regret matching and EXP3 drawn side by side on the
 * probability simplex (each path the `path` checkpoints of one `matrixSearch`).
 *
 * The lab solves on the main thread (a small linear program) and hands the searches
 * to `runPath`, the integrator's bridge to the worker pool. DOM by `createElement`
 * and `textContent` only, no inline styles (the layout is matrix-lab.css).
 */

import { formatPayoff, formatStrategy, formatExploitability, elementMaker, policyLabel } from './matrix-view.js';
import { readTheme } from '../canvas/canvas.js';
import { drawSimplex, strategyGap } from './simplex.js';

/**
 * The policies compared, in the order of the simplexes (their labels are the core's).
 * `color` names a theme colour.
 */
export const LAB_POLICIES = Object.freeze([
  Object.freeze({ value: 'ucb1', color: 'blue' }),
  Object.freeze({ value: 'rm', color: 'accent' }),
  Object.freeze({ value: 'exp3', color: 'red' }),
]);

/** Iterations of each search; enough for regret matching to settle on small games. */
export const LAB_ITERATIONS = 20000;

/**
 * The lab's `runPath` on a worker pool: one `matrix` job per policy (a budget
 * schedule of one, whose result carries the checkpoint path), each policy in its own
 * cancel group so that a new run replaces only that policy's last one.
 * @param {import('../engine/pool.js').Pool} pool
 * @param {string} group  a prefix unique to this lab
 * @returns {{ runPath: (req: { matrix: number[][], policy: string, iterations: number }) => Promise<any>, cancel: () => void }}
 */
export function poolPaths(pool, group) {
  return {
    async runPath({ matrix, policy, iterations }) {
      pool.cancel(`${group}-${policy}`);
      const r = await pool.run({ type: 'matrix', matrix, policy, schedule: [iterations], final: 'mixed', seed: 1 }, { group: `${group}-${policy}` });
      return r.points[r.points.length - 1];
    },
    cancel() {
      for (const p of LAB_POLICIES) pool.cancel(`${group}-${p.value}`);
    },
  };
}

/**
 * A preset as the lab edits it: a deep copy with its payoffs as plain arrays.
 * @param {{ key: string, label: string, rows: string[], cols: string[], matrix: number[][], note: string }} p
 */
export function copyPreset(p) {
  return { ...p, rows: [...p.rows], cols: [...p.cols], matrix: p.matrix.map((r) => [...r]) };
}

/**
 * The number a payoff input holds, or `null` when it is not a finite number (an
 * empty or half-typed field does not re-solve).
 * @param {string} text
 * @returns {number | null}
 */
export function parsePayoff(text) {
  const t = String(text).trim().replace('\u2212', '-');
  if (t === '') return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/**
 * Builds the lab in `container`.
 * @param {HTMLElement} container
 * @param {{
 *   presets: { key: string, label: string, rows: string[], cols: string[], matrix: number[][], note: string }[],
 *   policies: readonly import('./model.js').PolicyLabel[],
 *   solve: (matrix: number[][]) => { value: number, row: number[], col: number[] },
 *   runPath: (req: { matrix: number[][], policy: string, iterations: number }) => Promise<{ path: { iterations: number, row: number[], col: number[], exploitability: number }[] }>,
 *   preset?: string,
 * }} options
 */
export function renderMatrixLab(container, { presets, policies, solve, runPath, preset }) {
  const compared = LAB_POLICIES.map((p) => ({ ...p, label: policyLabel(p.value, policies) }));
  const names = compared.map((p) => p.label);
  const el = elementMaker(container.ownerDocument ?? globalThis.document);
  const uid = `ml${Math.random().toString(36).slice(2, 8)}`;
  const root = el('section', { class: 'ml-panel', 'data-testid': 'matrix-lab', 'aria-label': 'Matrix game lab' });
  const pick = el('select', { id: `${uid}-preset`, 'data-testid': 'matrix-preset' });
  for (const p of presets) pick.append(el('option', { value: p.key }, p.label));
  const pickWrap = el('div', { class: 'ml-field' });
  pickWrap.append(el('label', { for: pick.id }, 'Game'), pick);
  const note = el('p', { class: 'ml-note', 'data-testid': 'matrix-lab-note' });
  const table = el('table', { class: 'ml-table', 'data-testid': 'payoff-table' });
  const tableWrap = el('div', { class: 'ml-table-wrap' });
  tableWrap.append(table);
  const nashLine = el('p', { class: 'ml-nash', 'data-testid': 'matrix-nash', 'aria-live': 'polite' });
  const simplexes = el('div', { class: 'ml-simplexes' });
  const hint = el('p', { class: 'ml-hint' },
    'Each triangle is the row player\u2019s mixed strategies: a corner plays one action, the centre mixes evenly (for two actions, the bottom segment, with the path coming down it in time). '
    + `The line is the policy\u2019s mean strategy from its first iteration (hollow dot) to ${LAB_ITERATIONS.toLocaleString('en-US')} (filled dot); the cross is the exact Nash point.`);
  const heading = el('h2', { class: 'ml-title' }, `Hands on: edit the payoffs, compare ${names.slice(0, -1).join(', ')} and ${names.at(-1)} on the simplex`);
  root.append(heading, pickWrap, note, tableWrap, nashLine, simplexes, hint);
  container.appendChild(root);

  /** @type {ReturnType<typeof copyPreset>} */
  let game = copyPreset(presets.find((p) => p.key === preset) ?? presets[0]);
  /** @type {{ value: number, row: number[], col: number[] } | null} */
  let nash = null;
  let generation = 0;
  /** @type {{ policy: typeof compared[number], canvas: HTMLCanvasElement, caption: HTMLElement, path: number[][] }[]} */
  let cards = [];

  function buildTable() {
    const head = el('tr');
    head.append(el('th', { scope: 'col' }, 'row \\ column'));
    for (const c of game.cols) head.append(el('th', { scope: 'col' }, c));
    const body = el('tbody');
    game.matrix.forEach((r, i) => {
      const tr = el('tr');
      tr.append(el('th', { scope: 'row' }, game.rows[i]));
      r.forEach((v, j) => {
        const input = el('input', {
          type: 'number', step: 'any', inputmode: 'decimal', class: 'ml-cell', 'data-testid': 'payoff-cell',
          'data-row': String(i), 'data-col': String(j),
          'aria-label': `payoff to the row player: ${game.rows[i]} against ${game.cols[j]}`,
        });
        /** @type {HTMLInputElement} */ (input).value = String(v);
        input.addEventListener('input', () => edit(i, j, /** @type {HTMLInputElement} */ (input).value));
        const td = el('td');
        td.append(input);
        tr.append(td);
      });
      body.append(tr);
    });
    const thead = el('thead');
    thead.append(head);
    table.replaceChildren(el('caption', {}, 'Payoff to the row player (the column player gets minus it); edit any cell'), thead, body);
  }

  /** @param {{ label: string }} policy */
  function searchingLabel(policy) {
    return `${policy.label}: the row player's mixed strategy on the simplex, searching`;
  }

  function buildSimplexes() {
    cards = compared.map((policy) => {
      const fig = el('figure', { class: 'ml-simplex' });
      // A reader meets the chart before its search ends: it says so until the result replaces it.
      const canvas = /** @type {HTMLCanvasElement} */ (el('canvas', {
        'data-testid': 'simplex', 'data-policy': policy.value, role: 'img', 'aria-label': searchingLabel(policy),
      }));
      const caption = el('figcaption', {}, policy.label);
      fig.append(canvas, caption);
      return { policy, canvas, caption, path: [] };
    });
    simplexes.replaceChildren(...cards.map((c) => /** @type {HTMLElement} */ (c.canvas.parentNode)));
  }

  function draw(card) {
    const color = /** @type {Record<string, string>} */ (readTheme(card.canvas))[card.policy.color];
    drawSimplex(card.canvas, {
      k: game.rows.length, names: game.rows, path: card.path, nash: nash?.row ?? null, color, title: card.policy.label,
    });
  }

  function showNash() {
    try {
      nash = solve(game.matrix);
      nashLine.textContent = `Nash: row player ${formatStrategy(nash.row, game.rows)}; column player ${formatStrategy(nash.col, game.cols)}; value ${formatPayoff(nash.value)}`;
      nashLine.setAttribute('data-row', JSON.stringify(nash.row));
      nashLine.setAttribute('data-value', String(nash.value));
      nashLine.removeAttribute('data-error');
    } catch (e) {
      nash = null;
      nashLine.textContent = `No equilibrium: ${e instanceof Error ? e.message : String(e)}`;
      nashLine.setAttribute('data-error', '1');
    }
  }

  async function runAll() {
    const mine = ++generation;
    root.setAttribute('data-state', 'running');
    const matrix = game.matrix.map((r) => [...r]);
    await Promise.all(cards.map(async (card) => {
      card.path = [];
      card.canvas.removeAttribute('data-end');
      card.canvas.setAttribute('aria-label', searchingLabel(card.policy));
      draw(card);
      try {
        const r = await runPath({ matrix, policy: card.policy.value, iterations: LAB_ITERATIONS });
        if (mine !== generation) return;
        card.path = r.path.map((c) => c.row);
        const last = r.path[r.path.length - 1];
        card.canvas.setAttribute('data-end', JSON.stringify(last.row));
        const gap = strategyGap(last.row, nash?.row);
        card.caption.textContent = `${card.policy.label}: ${formatStrategy(last.row, game.rows)}; exploitability ${formatExploitability(last.exploitability)}`
          + (Number.isFinite(gap) ? `, ${gap < 0.05 ? 'near' : 'off'} the Nash point by ${gap.toFixed(3)}` : '');
        card.canvas.setAttribute('aria-label', card.caption.textContent);
        draw(card);
      } catch (e) {
        if (mine !== generation || /** @type {any} */ (e)?.cancelled) return;
        card.caption.textContent = `${card.policy.label}: ${e instanceof Error ? e.message : String(e)}`;
        card.canvas.setAttribute('aria-label', card.caption.textContent);
      }
    }));
    if (mine === generation) root.setAttribute('data-state', 'done');
  }

  function showGame(key) {
    game = copyPreset(presets.find((p) => p.key === key) ?? presets[0]);
    pick.value = game.key;
    note.textContent = game.note;
    buildTable();
    buildSimplexes();
    showNash();
    void runAll();
  }

  let timer = 0;
  /** A payoff edited: re-solve at once, search again once the typing pauses. */
  function edit(i, j, text) {
    const v = parsePayoff(text);
    if (v === null) return;
    game.matrix[i][j] = v;
    showNash();
    cards.forEach(draw);
    // Typing "-0.5" is four edits: run the searches once it pauses.
    clearTimeout(timer);
    timer = Number(setTimeout(runAll, 250));
  }
  pick.addEventListener('change', () => showGame(pick.value));

  const redraw = () => cards.forEach(draw);
  const observer = typeof globalThis.ResizeObserver === 'function' ? new globalThis.ResizeObserver(() => requestAnimationFrame(redraw)) : null;
  observer?.observe(simplexes);
  showGame(game.key);
  return {
    showGame,
    redraw,
    destroy() {
      clearTimeout(timer);
      generation++;
      observer?.disconnect();
      root.remove();
    },
  };
}
