// @ts-check
// The widget's matrix mode (<smcts-dogfight mode="matrix" game="rps" policy="rm">): the
// SMCTS engine on a one-shot matrix game at growing budgets, run in the shared worker
// pool, drawn by matrix-view.js as a convergence curve.

import { renderMatrixView, presetTable, DEFAULT_POLICY, DEFAULT_PRESET } from './matrix-view.js';
import { renderMatrixLab, poolPaths } from './matrix-lab.js';

let runs = 0;

export class MatrixWidget {
  /**
   * @param {HTMLElement} container
   * @param {{ wasm: typeof import('../pkg/smcts_dogfight.js'), pool: import('../engine/pool.js').Pool, host: HTMLElement }} o
   */
  constructor(container, { wasm, pool, host }) {
    this.pool = pool;
    this.group = `matrix${++runs}`;
    const game = (host.getAttribute('game') ?? '').trim();
    const policy = (host.getAttribute('policy') ?? '').trim().toLowerCase();
    const presets = wasm.matrixPresets();
    const games = presetTable(presets);
    const preset = Object.hasOwn(games, game) ? game : DEFAULT_PRESET;
    const { policies } = wasm.describe();
    const known = policies.some((p) => p.value === policy);
    this.box = document.createElement('div');
    container.replaceChildren(this.box);
    /** @type {ReturnType<typeof renderMatrixView> | null} */
    this.view = renderMatrixView(this.box, {
      presets,
      policies,
      checkMatrix: (m) => wasm.checkMatrix(m),
      preset,
      policy: known ? policy : DEFAULT_POLICY,
      onRun: (req) => this.run(req),
    });
    // Under the convergence curve, the hands-on lab on the same game.
    this.paths = poolPaths(pool, `${this.group}-lab`);
    const labBox = document.createElement('div');
    this.box.after(labBox);
    /** @type {ReturnType<typeof renderMatrixLab> | null} */
    this.lab = renderMatrixLab(labBox, { presets, policies, preset, solve: (m) => wasm.solveMatrixGame(m), runPath: this.paths.runPath });
    if (game && !Object.hasOwn(games, game)) {
      this.view?.showError(new Error(`game = "${game}" is not allowed: must be one of ${Object.keys(games).join(', ')}`));
    } else if (policy && !known) {
      this.view?.showError(new Error(`policy = "${policy}" is not allowed: must be one of ${policies.map((p) => p.value).join(', ')}`));
    }
  }

  async run({ matrix, policy, schedule }) {
    this.pool.cancel(this.group);
    this.view?.setBusy(true);
    try {
      const r = await this.pool.run({ type: 'matrix', matrix, policy, schedule, final: 'mixed', seed: 1 }, {
        group: this.group,
        // A destroyed widget (view null) ignores what its last run still reports.
        onProgress: (p) => this.view?.showProgress(p.points),
      });
      this.view?.showResult(r.points);
    } catch (err) {
      if (!err?.cancelled) this.view?.showError(err);
    } finally {
      this.view?.setBusy(false);
    }
  }

  destroy() {
    this.pool.cancel(this.group);
    this.paths.cancel();
    this.lab?.destroy();
    this.lab = null;
    this.view?.destroy();
    this.view = null;
  }
}
