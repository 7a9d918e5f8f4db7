// @ts-check
// The playground page's matrix tab: the dogfight and the matrix lab share the page,
// one shown at a time. The lab is built on the first visit, from the same wasm and
// worker pool as the playground (runtime.js shares them), so opening it costs no
// second engine. `?tab=matrix` opens the page on it (a link a teacher can hand out).

import { loadWasm, acquirePool } from '../engine/runtime.js';
import { renderMatrixLab, poolPaths } from './matrix-lab.js';

const tabs = /** @type {HTMLButtonElement[]} */ ([...document.querySelectorAll('[data-mode-tab]')]);
const panels = { dogfight: document.getElementById('playground'), matrix: document.getElementById('matrix-mode') };
/** @type {ReturnType<typeof renderMatrixLab> | null} */
let lab = null;

async function openLab() {
  const { wasm } = await loadWasm();
  const pool = await acquirePool();
  const box = /** @type {HTMLElement} */ (panels.matrix);
  box.replaceChildren();
  lab = renderMatrixLab(box, {
    presets: wasm.matrixPresets(),
    policies: wasm.describe().policies,
    solve: (m) => wasm.solveMatrixGame(m),
    runPath: poolPaths(pool, 'matrix-tab').runPath,
  });
}

/** @param {'dogfight' | 'matrix'} mode */
function show(mode) {
  for (const t of tabs) {
    const on = t.dataset.modeTab === mode;
    t.setAttribute('aria-selected', String(on));
    t.tabIndex = on ? 0 : -1;
  }
  panels.dogfight?.toggleAttribute('hidden', mode !== 'dogfight');
  panels.matrix?.toggleAttribute('hidden', mode !== 'matrix');
  if (mode === 'matrix') {
    if (!lab) void openLab().catch((e) => {
      /** @type {HTMLElement} */ (panels.matrix).textContent = `The matrix mode could not start: ${e?.message ?? e}`;
    });
    else lab.redraw();
  }
}

for (const t of tabs) {
  t.addEventListener('click', () => show(/** @type {'dogfight' | 'matrix'} */ (t.dataset.modeTab)));
  t.addEventListener('keydown', (ev) => {
    if (ev.key !== 'ArrowLeft' && ev.key !== 'ArrowRight') return;
    const next = tabs[(tabs.indexOf(t) + (ev.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length];
    next.focus();
    next.click();
  });
}
if (new URLSearchParams(location.search).get('tab') === 'matrix') show('matrix');
