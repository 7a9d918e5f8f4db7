// @ts-check
/**
 * A teaching view of the SMCTS engine on a one-shot zero-sum matrix game: pick a game
 * and a selection policy, press Run, and watch the exploitability of the engine's
 * final mixed strategy fall (or not) as the iteration budget grows, and the row
 * player's strategy settle on the exact Nash strategy.
 *
 * The view does not run searches itself: `onRun` hands the integrator the matrix, the
 * policy and a log-spaced schedule of budgets; the integrator runs one
 * `matrixSearch(matrix, { policy, iterations, final: "mixed", seed })` per budget
 * (in a worker) and feeds the results back with `showProgress` / `showResult`.
 *
 * DOM is built with `createElement` + `textContent` only and carries no inline styles
 * or handlers, so the view works under a strict Content-Security-Policy; the layout
 * is `matrix-view.css` (which also gives the canvases their CSS size: it is required).
 * Chart colours are read from the CSS custom properties `--fg --bg --muted --grid
 * --accent --blue --red` at every draw, with light-theme fallbacks.
 *
 * The pure helpers (schedule, log-scale ticks, formatting, point normalisation) are
 * model.js's and the two charts charts.js's; this module is the panel, and re-exports
 * both for the tests and for the integrator.
 */

import { elementMaker } from '../shared/dom.js';
import { DASH, formatPercent } from '../shared/format.js';
import {
  DEFAULT_POLICY, DEFAULT_PRESET, MATRIX_ITERATIONS, convergenceSchedule, describeConvergence, describeStrategy,
  formatIterations, formatPayoff, formatResult, normalizePoints, policyChoices, presetTable,
} from './model.js';

/** @typedef {import('./model.js').MatrixPreset} MatrixPreset */
import { drawConvergence, drawStrategy } from './charts.js';

export * from './model.js';
export * from './charts.js';
export { elementMaker };
export { legendLayout } from '../canvas/chart-kit.js';

// ---------------------------------------------------------------------------------
// The panel

/**
 * A preset key or a game object as the panel shows it; the game's matrix is checked by
 * `checkMatrix` (the core's), so that a bad game fails here in the core's words rather
 * than later inside a worker.
 * @param {any} preset
 * @param {(matrix: number[][]) => number[][]} checkMatrix
 */
function resolvePreset(preset, known, checkMatrix) {
  if (typeof preset === 'string') {
    const p = known[preset];
    if (!p) throw new RangeError(`preset: unknown game "${preset}" (known: ${Object.keys(known).join(', ')})`);
    return { key: preset, ...p };
  }
  if (!preset || typeof preset !== 'object') throw new TypeError('preset: expected a preset key or { label, rows, cols, matrix }');
  const matrix = checkMatrix(preset.matrix);
  const key = Object.keys(known).find((k) => known[k] === preset)
    ?? (typeof preset.key === 'string' && known[preset.key] ? preset.key : 'custom');
  const labels = (names, n, what) => {
    if (names == null) return Array.from({ length: n }, (_, i) => String(i + 1));
    if (!Array.isArray(names) || names.length !== n) throw new TypeError(`preset.${what}: expected ${n} labels`);
    return names.map(String);
  };
  return {
    key,
    label: typeof preset.label === 'string' ? preset.label : 'Custom game',
    rows: labels(preset.rows, matrix.length, 'rows'),
    cols: labels(preset.cols, matrix[0].length, 'cols'),
    matrix,
    note: typeof preset.note === 'string' ? preset.note : '',
  };
}

/**
 * Builds the matrix-game panel in `container` (appended; `destroy()` removes it):
 * game, policy and iteration pickers with a Run button, the payoff table, the
 * exploitability chart (`data-testid="matrix-chart"`), the strategy chart
 * (`data-testid="matrix-strategy"`) and the result line (`data-testid="matrix-result"`,
 * whose `data-exploitability` is the last point's exploitability and `data-state` is
 * `idle`, `running` or `done`).
 *
 * Run calls `onRun({ matrix, policy, iterations, schedule, presetKey })` (a fresh
 * copy of the matrix; `schedule = convergenceSchedule(iterations)`). The view does not
 * set itself busy: the integrator calls `setBusy(true)` when it starts the searches
 * and `setBusy(false)` when they end (busy disables the pickers and Run, so the game
 * cannot change under a run). A sync throw or a rejected promise from `onRun` is
 * shown in the result line (`data-state="error"`).
 *
 * @param {HTMLElement} container
 * `presets` are the core's `matrixPresets()`, `policies` its `describe().policies`,
 * `checkMatrix` its `checkMatrix` (a copy of a good matrix, or the core's refusal).
 *
 * `linked`: the game comes from an editor beside the panel (the lab), so the panel
 * shows no game picker, note or table of its own; `setGame(game)` hands it the
 * editor's game, or `setGame(null, why)` blocks Run while the editor holds a refused
 * cell. With `checkSeed` (the core's) the panel has a seed field, checked by the core
 * as it is typed; Run refuses while it is refused. `onChange({ policy, iterations,
 * seed })` hears each change of the pickers and the seed.
 *
 * @param {{ presets?: MatrixPreset[], policies?: import('./model.js').PolicyLabel[], checkMatrix?: (matrix: number[][]) => number[][], checkSeed?: (seed: number) => number, onRun?: (run: {matrix: number[][], policy: string, iterations: number, schedule: number[], presetKey: string, seed: number}) => unknown, onChange?: (o: { policy: string, iterations: number, seed: number | null }) => void, preset?: string, policy?: string, iterations?: number, seed?: number, linked?: boolean }} [options]
 * @returns {{ showGame(preset: string | {label?: string, rows?: string[], cols?: string[], matrix: number[][]}): void, setGame(game: {label?: string, rows?: string[], cols?: string[], matrix: number[][]} | null, why?: string): void, run(): void, settings(): { policy: string, iterations: number, seed: number | null }, showProgress(points: object[]): void, showResult(points: object[]): void, showError(error: unknown): void, setBusy(busy: boolean): void, redraw(): void, destroy(): void }}
 */
export function renderMatrixView(container, { presets, policies, checkMatrix, checkSeed, onRun, onChange, preset = DEFAULT_PRESET, policy = DEFAULT_POLICY, iterations = 100000, seed = 1, linked = false } = {}) {
  if (!container || typeof container.appendChild !== 'function') {
    throw new TypeError('renderMatrixView: container must be an element');
  }
  if (typeof checkMatrix !== 'function') throw new TypeError('checkMatrix: expected the core\'s checkMatrix');
  const checkGame = checkMatrix;
  const known = presetTable(/** @type {MatrixPreset[]} */ (presets));
  const choices = policyChoices(/** @type {import('./model.js').PolicyLabel[]} */ (policies));
  const el = elementMaker(container.ownerDocument ?? globalThis.document);
  const uid = `mv${Math.random().toString(36).slice(2, 8)}`;

  const root = el('section', { class: 'mv-panel', 'aria-label': 'Matrix game: convergence of the selection policies' });

  // Controls.
  const controls = el('div', { class: 'mv-controls' });
  const field = (labelText, select) => {
    const id = `${uid}-${select.getAttribute('data-testid')}`;
    select.setAttribute('id', id);
    const wrap = el('div', { class: 'mv-field' });
    wrap.append(el('label', { for: id }, labelText), select);
    return wrap;
  };
  const gameSelect = el('select', { 'data-testid': 'matrix-game' });
  for (const [k, p] of Object.entries(known)) gameSelect.append(el('option', { value: k }, p.label));
  let customOption = null;
  const policySelect = el('select', { 'data-testid': 'matrix-policy' });
  for (const p of choices) policySelect.append(el('option', { value: p.value }, p.label));
  policySelect.value = choices.some((p) => p.value === policy) ? policy : choices[0].value;
  const iterSelect = el('select', { 'data-testid': 'matrix-iterations' });
  for (const n of MATRIX_ITERATIONS) iterSelect.append(el('option', { value: String(n) }, n.toLocaleString('en-US')));
  iterSelect.value = String(MATRIX_ITERATIONS.includes(iterations) ? iterations : 100000);
  const runButton = el('button', { type: 'button', class: 'mv-run', 'data-testid': 'matrix-run' }, 'Run');
  const seedInput = /** @type {HTMLInputElement} */ (el('input', { type: 'text', inputmode: 'numeric', autocomplete: 'off', class: 'mv-seed', 'data-testid': 'matrix-seed' }));
  seedInput.value = String(seed);
  if (!linked) controls.append(field('Game', gameSelect));
  controls.append(field('Policy', policySelect), field('Iterations', iterSelect));
  if (checkSeed) controls.append(field('Seed', seedInput));
  controls.append(runButton);

  const note = el('p', { class: 'mv-note', 'data-testid': 'matrix-note' });

  // Payoff table.
  // Focusable, so that a keyboard can scroll it when it is wider than a phone.
  const tableWrap = el('div', { class: 'mv-table-wrap', tabindex: '0', role: 'group', 'aria-label': 'Payoff table' });
  const table = el('table', { class: 'mv-table', 'data-testid': 'matrix-table' });
  tableWrap.append(table);

  // Charts: each canvas is an image with a text alternative kept in step with it.
  const charts = el('div', { class: 'mv-charts' });
  const chart = el('canvas', { class: 'mv-chart', 'data-testid': 'matrix-chart', role: 'img' });
  const strategyChart = el('canvas', { class: 'mv-chart mv-chart-strategy', 'data-testid': 'matrix-strategy', role: 'img' });
  charts.append(chart, strategyChart);

  const result = el('p', { class: 'mv-result', 'data-testid': 'matrix-result', 'aria-live': 'polite', 'data-state': 'idle' });

  const seedError = el('p', { class: 'mv-seed-error', 'data-testid': 'matrix-seed-error', role: 'alert', hidden: '', id: `${uid}-seed-error` });
  if (linked) root.append(controls, seedError, charts, result);
  else root.append(controls, seedError, note, tableWrap, charts, result);
  container.appendChild(root);

  let game = null;
  let points = [];
  let schedule = [];
  let runPolicy = policySelect.value;
  let busy = false;
  let destroyed = false;
  /** Why Run is refused now (a refused cell of the editor, a refused seed), or null. */
  /** @type {string | null} */
  let blocked = null;
  /** @type {string | null} */
  let seedRefused = null;
  /** @type {{ rows: HTMLElement[], cols: HTMLElement[] }} */
  let nashCells = { rows: [], cols: [] };

  function buildTable() {
    const nRows = game.matrix.length;
    const nCols = game.matrix[0].length;
    const caption = el('caption', {}, `${game.label}: payoff to the row player (the column player gets the negative)`);
    const thead = el('thead');
    const top = el('tr');
    top.append(el('td', { class: 'mv-corner' }), el('th', { scope: 'colgroup', colspan: String(nCols), class: 'mv-side' }, 'Column player'), el('td', { class: 'mv-corner' }));
    const head = el('tr');
    head.append(el('th', { class: 'mv-side' }, 'Row player'));
    for (const c of game.cols) head.append(el('th', { scope: 'col' }, c));
    head.append(el('th', { scope: 'col', class: 'mv-nash-head' }, 'Nash'));
    thead.append(top, head);
    const tbody = el('tbody');
    nashCells = { rows: [], cols: [] };
    for (let i = 0; i < nRows; i++) {
      const tr = el('tr');
      tr.append(el('th', { scope: 'row' }, game.rows[i]));
      for (let j = 0; j < nCols; j++) {
        const v = game.matrix[i][j];
        const sign = v > 0 ? 'mv-pos' : v < 0 ? 'mv-neg' : 'mv-zero';
        tr.append(el('td', { class: `mv-cell ${sign}` }, formatPayoff(v)));
      }
      const nc = el('td', { class: 'mv-nash' }, DASH);
      nashCells.rows.push(nc);
      tr.append(nc);
      tbody.append(tr);
    }
    const tfoot = el('tfoot');
    const foot = el('tr');
    foot.append(el('th', { scope: 'row', class: 'mv-nash-head' }, 'Nash'));
    for (let j = 0; j < nCols; j++) {
      const nc = el('td', { class: 'mv-nash' }, DASH);
      nashCells.cols.push(nc);
      foot.append(nc);
    }
    foot.append(el('td', { class: 'mv-corner' }));
    tfoot.append(foot);
    table.replaceChildren(caption, thead, tbody, tfoot);
  }

  function fillNash() {
    const last = points[points.length - 1];
    nashCells.rows.forEach((c, i) => { c.textContent = formatPercent(last?.nashRow?.[i], 1); });
    nashCells.cols.forEach((c, j) => { c.textContent = formatPercent(last?.nashCol?.[j], 1); });
  }

  function redraw() {
    if (destroyed || !game) return;
    drawConvergence(chart, points, { schedule });
    drawStrategy(strategyChart, points, { rows: game.rows, schedule });
    chart.setAttribute('aria-label', describeConvergence(points));
    strategyChart.setAttribute('aria-label', describeStrategy(points, game.rows));
  }

  function updateResult(state) {
    result.textContent = formatResult(points, {
      rows: game.rows, cols: game.cols, policy: runPolicy, policies: choices, running: state === 'running',
    });
    result.setAttribute('data-state', state);
    const last = points[points.length - 1];
    if (last) result.setAttribute('data-exploitability', String(last.exploitability));
    else result.removeAttribute('data-exploitability');
  }

  function show(p, state) {
    if (destroyed || !game) return;
    points = normalizePoints(p);
    fillNash();
    redraw();
    updateResult(state);
  }

  function showError(error) {
    if (destroyed) return;
    const msg = error instanceof Error ? error.message : String(error);
    result.textContent = `Error: ${msg}`;
    result.setAttribute('data-state', 'error');
  }

  function showGame(p) {
    if (destroyed) return;
    const g = resolvePreset(p, known, checkGame);
    game = g;
    if (g.key === 'custom') {
      if (!customOption) {
        customOption = el('option', { value: 'custom' });
        gameSelect.append(customOption);
      }
      customOption.textContent = g.label;
    } else if (customOption) {
      customOption.remove();
      customOption = null;
    }
    gameSelect.value = g.key;
    note.textContent = g.note;
    points = [];
    schedule = [];
    buildTable();
    redraw();
    updateResult('idle');
  }

  /** The seed the core takes from the field, or null (and the refusal shown). */
  function readSeed() {
    if (!checkSeed) return seed;
    const text = seedInput.value.trim();
    try {
      const v = checkSeed(text === '' ? NaN : Number(text));
      seedRefused = null;
      return v;
    } catch (e) {
      seedRefused = `Seed ${text === '' ? '(empty)' : `\u201c${text}\u201d`}: ${/** @type {any} */ (e)?.rule ?? (e instanceof Error ? e.message : String(e))}.`;
      return null;
    } finally {
      seedError.textContent = seedRefused ?? '';
      seedError.toggleAttribute('hidden', !seedRefused);
      if (seedRefused) {
        seedInput.setAttribute('aria-invalid', 'true');
        seedInput.setAttribute('aria-describedby', seedError.id);
      } else {
        seedInput.removeAttribute('aria-invalid');
        seedInput.removeAttribute('aria-describedby');
      }
    }
  }

  function settings() {
    return { policy: policySelect.value, iterations: Number(iterSelect.value), seed: readSeed() };
  }

  function refreshRun() {
    runButton.disabled = busy || blocked !== null || seedRefused !== null;
  }

  function setBusy(b) {
    if (destroyed) return;
    busy = Boolean(b);
    for (const c of [gameSelect, policySelect, iterSelect, seedInput]) c.disabled = busy;
    refreshRun();
    runButton.textContent = busy ? 'Running\u2026' : 'Run';
    if (busy) root.setAttribute('aria-busy', 'true');
    else root.removeAttribute('aria-busy');
  }

  function onRunClick() {
    if (destroyed || busy || !game) return;
    const runSeed = readSeed();
    refreshRun();
    if (blocked !== null || runSeed === null) {
      result.textContent = blocked ?? seedRefused ?? '';
      result.setAttribute('data-state', 'invalid');
      return;
    }
    const n = Number(iterSelect.value);
    runPolicy = policySelect.value;
    schedule = convergenceSchedule(n);
    points = [];
    fillNash();
    redraw();
    updateResult('running');
    if (typeof onRun !== 'function') return;
    const run = {
      matrix: game.matrix.map((r) => [...r]),
      policy: runPolicy,
      iterations: n,
      schedule: [...schedule],
      presetKey: game.key,
      seed: runSeed,
    };
    try {
      const r = onRun(run);
      // An async onRun: its failure is shown like a thrown one.
      const thenable = /** @type {any} */ (r);
      if (thenable && typeof thenable.then === 'function') thenable.then(undefined, showError);
    } catch (e) {
      showError(e);
    }
  }

  function onGameChange() {
    if (gameSelect.value === 'custom' && game?.key === 'custom') return;
    showGame(gameSelect.value);
  }

  /** A picker or the seed changed. */
  function onSettings() {
    readSeed();
    refreshRun();
    onChange?.(settings());
  }

  /** The editor's game, or null while it holds a refused cell (`why` says which). */
  function setGame(g, why = '') {
    if (destroyed) return;
    if (g) {
      blocked = null;
      showGame(g);
    } else {
      blocked = why || 'The game has a refused cell.';
      points = [];
      schedule = [];
      redraw();
      result.textContent = blocked;
      result.setAttribute('data-state', 'invalid');
      result.removeAttribute('data-exploitability');
    }
    refreshRun();
  }

  runButton.addEventListener('click', onRunClick);
  gameSelect.addEventListener('change', onGameChange);
  policySelect.addEventListener('change', onSettings);
  iterSelect.addEventListener('change', onSettings);
  seedInput.addEventListener('input', onSettings);

  // Redraw on resize (coalesced to one per frame: drawing inside the observer callback
  // would also risk a "ResizeObserver loop" error) and on a colour-scheme switch, as
  // the colours are read at each draw.
  let frameId = 0;
  const requestRedraw = () => {
    if (destroyed) return;
    if (typeof globalThis.requestAnimationFrame !== 'function') {
      redraw();
      return;
    }
    if (!frameId) frameId = globalThis.requestAnimationFrame(() => { frameId = 0; redraw(); });
  };
  const observer = typeof globalThis.ResizeObserver === 'function' ? new globalThis.ResizeObserver(requestRedraw) : null;
  observer?.observe(chart);
  observer?.observe(strategyChart);
  const media = typeof globalThis.matchMedia === 'function' ? globalThis.matchMedia('(prefers-color-scheme: dark)') : null;
  media?.addEventListener?.('change', requestRedraw);

  showGame(preset);

  return {
    showGame,
    setGame,
    settings,
    run: onRunClick,
    showProgress: (p) => show(p, 'running'),
    showResult: (p) => show(p, 'done'),
    showError,
    setBusy,
    redraw,
    destroy() {
      if (destroyed) return;
      destroyed = true;
      observer?.disconnect();
      media?.removeEventListener?.('change', requestRedraw);
      if (frameId && typeof globalThis.cancelAnimationFrame === 'function') globalThis.cancelAnimationFrame(frameId);
      frameId = 0;
      runButton.removeEventListener('click', onRunClick);
      gameSelect.removeEventListener('change', onGameChange);
      policySelect.removeEventListener('change', onSettings);
      iterSelect.removeEventListener('change', onSettings);
      seedInput.removeEventListener('input', onSettings);
      root.remove();
    },
  };
}
