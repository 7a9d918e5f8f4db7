// @ts-check
/**
 * The matrix mode, hands on: pick one of the core's matrix games (`matrixPresets()`),
 * edit its payoffs, and see the exact Nash point (`solveMatrixGame`) and the
 * strategy path of UCB1 (DUCT), regret matching and EXP3 drawn side by side on the
 * probability simplex (each path the `path` checkpoints of one `matrixSearch`).
 *
 * The lab solves on the main thread (a small linear program) and hands the searches
 * to `runPath`, the integrator's bridge to the worker pool. Rows and columns are added
 * and removed within the core's bounds (`describe().matrix`); a cell the core refuses
 * (`checkMatrix`: empty, not a number, not finite) is marked and the game is not
 * solved or searched until it is fixed; the note under the picker is the preset's
 * only while the payoffs are the preset's, else the core's `matrixNote` of the matrix.
 * DOM by `createElement` and `textContent` only, no inline styles (the layout is
 * matrix-lab.css).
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
 * @returns {{ runPath: (req: { matrix: number[][], policy: string, iterations: number, seed: number }) => Promise<any>, cancel: () => void }}
 */
export function poolPaths(pool, group) {
  return {
    async runPath({ matrix, policy, iterations, seed }) {
      pool.cancel(`${group}-${policy}`);
      const r = await pool.run({ type: 'matrix', matrix, policy, schedule: [iterations], final: 'mixed', seed }, { group: `${group}-${policy}` });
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
 * The number a payoff input holds for the core to check: NaN for an empty field or
 * one that is not a number (the core refuses both and names the cell).
 * @param {string} text
 * @returns {number}
 */
export function cellValue(text) {
  const t = String(text).trim().replace('\u2212', '-');
  return t === '' ? NaN : Number(t);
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
 * The action names of a game `n` long: the preset's where it has them, numbered after.
 * @param {string[]} names
 * @param {number} n
 * @param {string} side 'row' or 'column'
 */
function namesFor(names, n, side) {
  return Array.from({ length: n }, (_, i) => names[i] ?? `${side} ${i + 1}`);
}

/** @param {number[][]} a @param {readonly (readonly number[])[]} b */
function sameMatrix(a, b) {
  return a.length === b.length && a.every((r, i) => r.length === b[i].length && r.every((v, j) => Object.is(v, b[i][j]) || v === b[i][j]));
}

/**
 * Builds the lab in `container`.
 * @param {HTMLElement} container
 * @param {{
 *   presets: { key: string, label: string, rows: string[], cols: string[], matrix: number[][], note: string }[],
 *   policies: readonly import('./model.js').PolicyLabel[],
 *   solve: (matrix: number[][]) => { value: number, row: number[], col: number[] },
 *   check: (matrix: number[][]) => number[][],
 *   note: (matrix: number[][]) => { text: string },
 *   limits: { minActions: number, maxActions: number },
 *   runPath: (req: { matrix: number[][], policy: string, iterations: number, seed: number }) => Promise<{ path: { iterations: number, row: number[], col: number[], exploitability: number }[] }>,
 *   preset?: string,
 *   matrix?: number[][],
 *   seed: number,
 *   onChange?: (state: LabState) => void,
 * }} options
 */
export function renderMatrixLab(container, { presets, policies, solve, check, note: noteOf, limits, runPath, preset, matrix, seed, onChange }) {
  const compared = LAB_POLICIES.map((p) => ({ ...p, label: policyLabel(p.value, policies) }));
  const names = compared.map((p) => p.label);
  const el = elementMaker(container.ownerDocument ?? globalThis.document);
  const uid = `ml${Math.random().toString(36).slice(2, 8)}`;
  const root = el('section', { class: 'ml-panel', 'data-testid': 'matrix-lab', 'aria-label': 'Matrix game lab' });
  const pick = el('select', { id: `${uid}-preset`, 'data-testid': 'matrix-preset' });
  for (const p of presets) pick.append(el('option', { value: p.key }, p.label));
  const editedOption = el('option', { value: 'edited', 'data-testid': 'matrix-preset-edited' });
  const pickWrap = el('div', { class: 'ml-field' });
  pickWrap.append(el('label', { for: pick.id }, 'Game'), pick);
  const note = el('p', { class: 'ml-note', 'data-testid': 'matrix-lab-note' });
  const table = el('table', { class: 'ml-table', 'data-testid': 'payoff-table' });
  // Focusable, so that a keyboard can scroll a table wider than a phone.
  const tableWrap = el('div', { class: 'ml-table-wrap', tabindex: '0', role: 'group', 'aria-label': 'Payoff table (scrolls sideways when wider than the screen)' });
  tableWrap.append(table);
  const sizeButton = (testid, text, label) => el('button', { type: 'button', class: 'ml-size', 'data-testid': testid, 'aria-label': label, title: label }, text);
  const addRow = sizeButton('matrix-add-row', '+ row', 'Add a row');
  const removeRow = sizeButton('matrix-remove-row', '\u2212 row', 'Remove the last row');
  const addCol = sizeButton('matrix-add-col', '+ column', 'Add a column');
  const removeCol = sizeButton('matrix-remove-col', '\u2212 column', 'Remove the last column');
  const sizeLine = el('p', { class: 'ml-size-line', 'data-testid': 'matrix-size' });
  const sizes = el('div', { class: 'ml-sizes', role: 'group', 'aria-label': `Size of the game: ${limits.minActions} to ${limits.maxActions} rows and columns` });
  sizes.append(addRow, removeRow, addCol, removeCol, sizeLine);
  const cellError = el('p', { class: 'ml-cell-error', 'data-testid': 'matrix-cell-error', role: 'alert', hidden: '' });
  const nashLine = el('p', { class: 'ml-nash', 'data-testid': 'matrix-nash', 'aria-live': 'polite' });
  const simplexes = el('div', { class: 'ml-simplexes' });
  const hint = el('p', { class: 'ml-hint' },
    'Each triangle is the row player\u2019s mixed strategies: a corner plays one action, the centre mixes evenly (for two actions, the bottom segment, with the path coming down it in time). '
    + `The line is the policy\u2019s mean strategy from its first iteration (hollow dot) to ${LAB_ITERATIONS.toLocaleString('en-US')} (filled dot); the cross is the exact Nash point.`);
  const heading = el('h2', { class: 'ml-title' }, `Hands on: edit the payoffs, compare ${names.slice(0, -1).join(', ')} and ${names.at(-1)} on the simplex`);
  root.append(heading, pickWrap, note, tableWrap, sizes, cellError, nashLine, simplexes, hint);
  container.appendChild(root);

  const presetOf = (/** @type {string | undefined} */ key) => presets.find((p) => p.key === key) ?? presets[0];
  /** The preset the game was made from (its names, its note while unedited). */
  let base = presetOf(preset);
  /** What each cell holds as typed. */
  /** @type {string[][]} */
  let texts = [];
  let rows = [...base.rows];
  let cols = [...base.cols];
  /** The payoffs when every cell is good, else null. */
  /** @type {number[][] | null} */
  let good = null;
  /** @type {{ i: number, j: number, message: string }[]} */
  let bad = [];
  let labSeed = seed;
  /** @type {{ value: number, row: number[], col: number[] } | null} */
  let nash = null;
  let generation = 0;
  /** @type {{ policy: typeof compared[number], canvas: HTMLCanvasElement, caption: HTMLElement, path: number[][] }[]} */
  let cards = [];
  /** @type {HTMLInputElement[][]} */
  let inputs = [];

  const edited = () => !good || !sameMatrix(good, base.matrix);

  function buildTable() {
    const head = el('tr');
    head.append(el('th', { scope: 'col' }, 'row \\ column'));
    for (const c of cols) head.append(el('th', { scope: 'col' }, c));
    const body = el('tbody');
    inputs = texts.map((r, i) => {
      const tr = el('tr');
      tr.append(el('th', { scope: 'row' }, rows[i]));
      const line = r.map((text, j) => {
        const input = /** @type {HTMLInputElement} */ (el('input', {
          type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', class: 'ml-cell', 'data-testid': 'payoff-cell',
          'data-row': String(i), 'data-col': String(j),
          'aria-label': `payoff to the row player: ${rows[i]} against ${cols[j]}`,
        }));
        input.value = text;
        input.addEventListener('input', () => edit(i, j, input.value));
        const td = el('td');
        td.append(input);
        tr.append(td);
        return input;
      });
      body.append(tr);
      return line;
    });
    const thead = el('thead');
    thead.append(head);
    table.replaceChildren(el('caption', {}, 'Payoff to the row player (the column player gets minus it); edit any cell'), thead, body);
    const m = texts.length;
    const n = texts[0].length;
    sizeLine.textContent = `${m} \u00d7 ${n} (${limits.minActions} to ${limits.maxActions} each)`;
    addRow.disabled = m >= limits.maxActions;
    removeRow.disabled = m <= limits.minActions;
    addCol.disabled = n >= limits.maxActions;
    removeCol.disabled = n <= limits.minActions;
  }

  /** The cells the core refuses, each found by its path, one at a time. */
  function validate() {
    const values = texts.map((r) => r.map(cellValue));
    const trial = values.map((r) => [...r]);
    bad = [];
    // Each refusal names one cell: stand it in with a good number and ask again.
    for (let k = 0; k <= trial.length * trial[0].length; k++) {
      try {
        check(trial);
        break;
      } catch (e) {
        const err = /** @type {any} */ (e);
        const at = /^matrix\[(\d+)\]\[(\d+)\]/.exec(String(err?.path ?? ''));
        const rule = String(err?.rule ?? err?.message ?? err);
        if (!at) {
          bad.push({ i: -1, j: -1, message: String(err?.message ?? err) });
          break;
        }
        const i = Number(at[1]);
        const j = Number(at[2]);
        const text = texts[i][j].trim();
        bad.push({ i, j, message: `Row ${i + 1} (${rows[i]}), column ${j + 1} (${cols[j]}): ${text === '' ? 'empty' : `\u201c${text}\u201d`} is not used: ${rule}.` });
        trial[i][j] = 0;
      }
    }
    good = bad.length ? null : values;
    inputs.forEach((line, i) => line.forEach((input, j) => {
      const wrong = bad.some((b) => b.i === i && b.j === j);
      if (wrong) input.setAttribute('aria-invalid', 'true');
      else input.removeAttribute('aria-invalid');
      if (wrong) input.setAttribute('aria-describedby', `${uid}-cell-error`);
      else input.removeAttribute('aria-describedby');
    }));
    cellError.id = `${uid}-cell-error`;
    cellError.textContent = bad.length ? `${bad.map((b) => b.message).join(' ')} Fix ${bad.length === 1 ? 'it' : 'them'} to solve and run the game.` : '';
    cellError.toggleAttribute('hidden', bad.length === 0);
    root.toggleAttribute('data-invalid', bad.length > 0);
  }

  function showNote() {
    if (!edited()) {
      editedOption.remove();
      pick.value = base.key;
      note.textContent = base.note;
      note.removeAttribute('data-edited');
      return;
    }
    editedOption.textContent = `Edited game (from ${base.label})`;
    if (!editedOption.parentNode) pick.append(editedOption);
    pick.value = 'edited';
    note.setAttribute('data-edited', 'true');
    if (!good) {
      note.textContent = `Edited from ${base.label}; a cell is not a payoff yet.`;
      return;
    }
    try {
      note.textContent = `Edited from ${base.label}. ${noteOf(good).text}`;
    } catch (e) {
      note.textContent = `Edited from ${base.label}: ${e instanceof Error ? e.message : String(e)}`;
    }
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
      k: rows.length, names: rows, path: card.path, nash: nash?.row ?? null, color, title: card.policy.label,
    });
  }

  function showNash() {
    if (!good) {
      nash = null;
      nashLine.textContent = 'Nash: not solved while a cell is not a payoff.';
      nashLine.removeAttribute('data-row');
      nashLine.removeAttribute('data-value');
      nashLine.setAttribute('data-error', '1');
      return;
    }
    try {
      nash = solve(good);
      nashLine.textContent = `Nash: row player ${formatStrategy(nash.row, rows)}; column player ${formatStrategy(nash.col, cols)}; value ${formatPayoff(nash.value)}`;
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
    if (!good) {
      // The paths of the last good game are not this game's: they go until it is one.
      for (const card of cards) {
        card.path = [];
        card.canvas.removeAttribute('data-end');
        card.caption.textContent = `${card.policy.label}: not searched while a cell is not a payoff`;
        card.canvas.setAttribute('aria-label', card.caption.textContent);
        draw(card);
      }
      root.setAttribute('data-state', 'invalid');
      return;
    }
    root.setAttribute('data-state', 'running');
    const m = good.map((r) => [...r]);
    await Promise.all(cards.map(async (card) => {
      card.path = [];
      card.canvas.removeAttribute('data-end');
      card.canvas.setAttribute('aria-label', searchingLabel(card.policy));
      card.caption.textContent = card.policy.label;
      draw(card);
      try {
        const r = await runPath({ matrix: m, policy: card.policy.value, iterations: LAB_ITERATIONS, seed: labSeed });
        if (mine !== generation) return;
        card.path = r.path.map((c) => c.row);
        const last = r.path[r.path.length - 1];
        card.canvas.setAttribute('data-end', JSON.stringify(last.row));
        const gap = strategyGap(last.row, nash?.row);
        card.caption.textContent = `${card.policy.label}: ${formatStrategy(last.row, rows)}; exploitability ${formatExploitability(last.exploitability)}`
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

  /** @returns {LabState} */
  function state() {
    return {
      game: base.key,
      matrix: good && good.map((r) => [...r]),
      edited: edited(),
      rows: [...rows],
      cols: [...cols],
      label: edited() ? `Edited game (from ${base.label})` : base.label,
      invalid: bad.length ? cellError.textContent : null,
    };
  }

  /** Everything after a change of the payoffs or the size: marks, note, Nash, charts. */
  function changed({ rebuild = false, search = true } = {}) {
    if (rebuild) buildTable();
    validate();
    showNote();
    showNash();
    if (rebuild) buildSimplexes();
    cards.forEach(draw);
    onChange?.(state());
    clearTimeout(timer);
    // Typing "-0.5" is four edits: run the searches once it pauses.
    if (search) timer = Number(setTimeout(runAll, rebuild ? 0 : 250));
  }

  /**
   * Shows a preset, or a matrix made from one (a link's): its payoffs and size.
   * @param {string} key
   * @param {number[][]} [payoffs]
   */
  function showGame(key, payoffs) {
    base = presetOf(key);
    const m = payoffs ?? base.matrix;
    texts = m.map((r) => r.map((v) => String(v)));
    rows = namesFor(base.rows, m.length, 'row');
    cols = namesFor(base.cols, m[0].length, 'column');
    changed({ rebuild: true });
  }

  /** @param {number} di @param {number} dj */
  function resize(di, dj) {
    const m = texts.length + di;
    const n = texts[0].length + dj;
    if (m < limits.minActions || m > limits.maxActions || n < limits.minActions || n > limits.maxActions) return;
    texts = Array.from({ length: m }, (_, i) => Array.from({ length: n }, (_, j) => texts[i]?.[j] ?? '0'));
    rows = namesFor(base.rows, m, 'row');
    cols = namesFor(base.cols, n, 'column');
    changed({ rebuild: true });
  }

  let timer = 0;
  /** A payoff edited: re-solve at once, search again once the typing pauses. */
  function edit(i, j, text) {
    texts[i][j] = text;
    changed();
  }
  pick.addEventListener('change', () => {
    if (pick.value !== 'edited') showGame(pick.value);
  });
  addRow.addEventListener('click', () => resize(1, 0));
  removeRow.addEventListener('click', () => resize(-1, 0));
  addCol.addEventListener('click', () => resize(0, 1));
  removeCol.addEventListener('click', () => resize(0, -1));

  const redraw = () => cards.forEach(draw);
  const observer = typeof globalThis.ResizeObserver === 'function' ? new globalThis.ResizeObserver(() => requestAnimationFrame(redraw)) : null;
  observer?.observe(simplexes);
  showGame(base.key, matrix);
  return {
    showGame,
    redraw,
    state,
    /** The payoffs as typed, NaN for a cell that is not a number. */
    typed: () => texts.map((r) => r.map(cellValue)),
    /** A new seed for the searches: they run again. @param {number} s */
    setSeed(s) {
      if (s === labSeed) return;
      labSeed = s;
      void runAll();
    },
    destroy() {
      clearTimeout(timer);
      generation++;
      observer?.disconnect();
      root.remove();
    },
  };
}

/**
 * @typedef {{ game: string, matrix: number[][] | null, edited: boolean, rows: string[], cols: string[], label: string, invalid: string | null }} LabState
 *   What the lab holds: the preset it was made from, the payoffs (null while a cell
 *   is refused), whether they differ from the preset's, the action names, a name for
 *   the game and the refusal shown.
 */
