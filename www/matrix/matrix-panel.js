// @ts-check
/**
 * The matrix mode as the playground's tab and the matrix widget show it: the lab (the
 * payoff editor, the exact Nash point, three policies on the simplex) and under it the
 * convergence panel of one policy (matrix-view.js, linked to the lab's game), with a
 * "Copy link" of the whole state in the matrix hash (matrix-hash.js). The state comes
 * from a hash too: every part of it the core refuses is listed and left at its
 * default.
 */

import { renderMatrixLab, poolPaths } from './matrix-lab.js';
import { renderMatrixView, MATRIX_ITERATIONS, DEFAULT_POLICY, presetTable, elementMaker } from './matrix-view.js';
import { decodeMatrixHash, encodeMatrixHash } from './matrix-hash.js';
import { playgroundLink } from '../shared/links.js';

let panels = 0;

/**
 * What a hash (and the widget's attributes) asks for, each part checked by the core;
 * the refused parts are in `errors` and left out.
 * @param {typeof import('../pkg/smcts_dogfight.js')} wasm
 * @param {ReturnType<typeof decodeMatrixHash>} asked
 * @returns {{ game?: string, matrix?: number[][], policy?: string, iterations?: number, seed?: number, errors: string[] }}
 */
export function checkedState(wasm, asked) {
  const errors = asked.errors.map((e) => e.message);
  /** @type {ReturnType<typeof checkedState>} */
  const out = { errors };
  const games = presetTable(wasm.matrixPresets());
  const { policies, matrix: limits } = wasm.describe();
  if (asked.game !== undefined) {
    if (Object.hasOwn(games, asked.game)) out.game = asked.game;
    else errors.push(`game = "${asked.game.slice(0, 40)}" is not allowed: must be one of ${Object.keys(games).join(', ')}`);
  }
  if (asked.matrix) {
    // The shape is the core's to judge (cells it refuses are the lab's to mark): the
    // payoffs stood in by zeros.
    const shape = asked.matrix.map((r) => r.map(() => 0));
    let why = '';
    try {
      wasm.checkMatrix(shape);
    } catch (e) {
      why = String(/** @type {any} */ (e)?.message ?? e);
    }
    const m = shape.length;
    const n = shape[0]?.length ?? 0;
    if (!why && (m < limits.minActions || n < limits.minActions)) {
      why = `matrix has ${m} \u00d7 ${n} actions: ${limits.minActions} to ${limits.maxActions} rows and columns are allowed`;
    }
    if (why) errors.push(`m: ${why}`);
    else out.matrix = asked.matrix;
  }
  if (asked.policy !== undefined) {
    if (policies.some((p) => p.value === asked.policy)) out.policy = asked.policy;
    else errors.push(`policy = "${asked.policy.slice(0, 40)}" is not allowed: must be one of ${policies.map((p) => p.value).join(', ')}`);
  }
  if (asked.iterations !== undefined) {
    if (MATRIX_ITERATIONS.includes(asked.iterations)) out.iterations = asked.iterations;
    else errors.push(`iterations = ${asked.iterations} is not allowed: must be one of ${MATRIX_ITERATIONS.join(', ')}`);
  }
  if (asked.seed !== undefined) {
    try {
      out.seed = wasm.checkSeed(asked.seed);
    } catch (e) {
      errors.push(String(/** @type {any} */ (e)?.message ?? e));
    }
  }
  return out;
}

/**
 * Builds the mode in `container`.
 * @param {HTMLElement} container
 * @param {{
 *   wasm: typeof import('../pkg/smcts_dogfight.js'),
 *   pool: import('../engine/pool.js').Pool,
 *   initial?: ReturnType<typeof checkedState>,
 *   onHash?: (hash: string) => void,
 *   base?: string,
 * }} options  `initial` the checked state to start from; `onHash` hears the state's
 *   hash after every change; `base` is the folder of index.html for Copy link
 *   (default: this module's).
 */
export function renderMatrixPanel(container, { wasm, pool, initial = { errors: [] }, onHash, base }) {
  const el = elementMaker(container.ownerDocument ?? globalThis.document);
  const group = `matrix-panel${++panels}`;
  const presets = wasm.matrixPresets();
  const description = wasm.describe();
  const { policies } = description;
  const limits = description.matrix;
  const box = el('div', { class: 'mp-panel' });
  const errors = el('ul', { class: 'mp-errors', 'data-testid': 'matrix-hash-errors', role: 'status' });
  const share = el('div', { class: 'mp-share' });
  const copy = el('button', { type: 'button', class: 'mp-copy', 'data-testid': 'matrix-copy-link' }, 'Copy link');
  const linkText = /** @type {HTMLInputElement} */ (el('input', { type: 'text', readonly: '', class: 'mp-link', 'data-testid': 'matrix-link-text', 'aria-label': 'Link to this game', hidden: '' }));
  const linkNote = el('span', { class: 'mp-link-note', 'data-testid': 'matrix-link-note', 'aria-live': 'polite' });
  share.append(copy, linkNote, linkText);
  const labBox = el('div');
  const viewBox = el('div');
  const viewTitle = el('h2', { class: 'ml-title' }, 'One policy at growing budgets: how close to the Nash point its final strategy gets');
  box.append(errors, labBox, share, viewTitle, viewBox);
  container.append(box);
  const showErrors = (/** @type {string[]} */ list) => {
    errors.replaceChildren(...list.map((m) => el('li', {}, m)));
    errors.toggleAttribute('hidden', list.length === 0);
  };
  showErrors(initial.errors);

  /** @type {ReturnType<typeof renderMatrixView> | null} */
  let view = null;
  const paths = poolPaths(pool, `${group}-lab`);
  const hash = () => {
    const s = lab.state();
    const v = view?.settings();
    return encodeMatrixHash({
      game: s.game,
      // While a cell is refused the link keeps what is typed: NaN for it, marked again when opened.
      matrix: s.edited ? (s.matrix ?? lab.typed()) : null,
      policy: v?.policy,
      iterations: v?.iterations,
      seed: v?.seed,
    });
  };
  const changed = () => {
    linkText.hidden = true;
    linkNote.textContent = '';
    onHash?.(hash());
  };
  const lab = renderMatrixLab(labBox, {
    presets,
    policies,
    preset: initial.game,
    matrix: initial.matrix,
    seed: initial.seed ?? limits.seed.default,
    limits,
    solve: (m) => wasm.solveMatrixGame(m),
    check: (m) => wasm.checkMatrix(m),
    note: (m) => wasm.matrixNote(m),
    runPath: paths.runPath,
    onChange: (s) => {
      if (!view) return;
      if (s.matrix) view.setGame({ label: s.label, rows: s.rows, cols: s.cols, matrix: s.matrix });
      else view.setGame(null, s.invalid ?? '');
      changed();
    },
  });

  async function run({ matrix, policy, schedule, seed }) {
    pool.cancel(group);
    view?.setBusy(true);
    try {
      const r = await pool.run({ type: 'matrix', matrix, policy, schedule, final: 'mixed', seed }, {
        group,
        // A destroyed panel (view null) ignores what its last run still reports.
        onProgress: (p) => view?.showProgress(p.points),
      });
      view?.showResult(r.points);
    } catch (err) {
      if (!/** @type {any} */ (err)?.cancelled) view?.showError(err);
    } finally {
      view?.setBusy(false);
    }
  }

  const s0 = lab.state();
  view = renderMatrixView(viewBox, {
    presets,
    policies,
    checkMatrix: (m) => wasm.checkMatrix(m),
    checkSeed: (x) => wasm.checkSeed(x),
    preset: s0.game,
    policy: initial.policy ?? DEFAULT_POLICY,
    iterations: initial.iterations,
    seed: initial.seed ?? limits.seed.default,
    linked: true,
    onRun: (req) => run(req),
    onChange: (v) => {
      if (v.seed !== null) lab.setSeed(v.seed);
      changed();
    },
  });
  if (s0.matrix) view.setGame({ label: s0.label, rows: s0.rows, cols: s0.cols, matrix: s0.matrix });
  else view.setGame(null, s0.invalid ?? '');

  copy.addEventListener('click', async () => {
    const text = playgroundLink(hash(), base);
    linkText.hidden = false;
    linkText.value = text;
    try {
      await navigator.clipboard.writeText(text);
      linkNote.textContent = 'Link copied.';
    } catch {
      linkText.focus();
      linkText.select();
      linkNote.textContent = 'Copy the link from the box (Ctrl+C or \u2318C).';
    }
  });

  return {
    lab,
    view,
    hash,
    /** Runs the convergence panel's search (as Run does). */
    run: () => view?.run(),
    redraw() {
      lab.redraw();
      view?.redraw();
    },
    destroy() {
      pool.cancel(group);
      paths.cancel();
      lab.destroy();
      view?.destroy();
      view = null;
      box.remove();
    },
  };
}

/**
 * The checked state of a hash.
 * @param {typeof import('../pkg/smcts_dogfight.js')} wasm
 * @param {string} text
 */
export function stateOfHash(wasm, text) {
  return checkedState(wasm, decodeMatrixHash(text));
}
