// @ts-check
// The playground page's matrix tab: the dogfight and the matrix mode share the page,
// one shown at a time. The mode is built on the first visit, from the same wasm and
// worker pool as the playground (runtime.js shares them), so opening it costs no
// second engine. Its state is in the address (`#matrix&game=...`, matrix-hash.js) while
// it is shown, so a reload or a link opens it as it was; `?tab=matrix` opens it too.

import { loadWasm, acquirePool } from '../engine/runtime.js';
import { renderMatrixPanel, stateOfHash } from './matrix-panel.js';
import { isMatrixHash } from './matrix-hash.js';
import { currentMode, setModeHash, showModeHash } from '../shared/mode-hash.js';

const tabs = /** @type {HTMLButtonElement[]} */ ([...document.querySelectorAll('[data-mode-tab]')]);
const panels = { dogfight: document.getElementById('playground'), matrix: document.getElementById('matrix-mode') };
/** @type {ReturnType<typeof renderMatrixPanel> | null} */
let panel = null;
/** @type {Promise<void> | null} */
let opening = null;

/** Builds the mode from `hash` (a matrix hash, or '' for the defaults), replacing one built before. */
async function openPanel(/** @type {string} */ hash) {
  const { wasm } = await loadWasm();
  const pool = await acquirePool();
  const box = /** @type {HTMLElement} */ (panels.matrix);
  panel?.destroy();
  box.replaceChildren();
  panel = renderMatrixPanel(box, {
    wasm,
    pool,
    initial: hash ? stateOfHash(wasm, hash) : { errors: [] },
    onHash: (h) => setModeHash('matrix', h),
  });
  setModeHash('matrix', panel.hash());
  // A link opens on a finished run, not on two empty charts.
  panel.run();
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
  showModeHash(mode);
  if (mode === 'matrix') {
    if (!opening) {
      opening = openPanel(isMatrixHash(location.hash) ? location.hash : '').catch((e) => {
        /** @type {HTMLElement} */ (panels.matrix).textContent = `The matrix mode could not start: ${e?.message ?? e}`;
      });
    } else panel?.redraw();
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

// A hash typed or pasted into the address: a matrix one opens the mode with it (a
// dogfight one is app.js's, and shows the dogfight).
window.addEventListener('hashchange', () => {
  if (isMatrixHash(location.hash)) {
    const hash = location.hash.replace(/^#/, '');
    setModeHash('matrix', hash);
    const built = opening;
    show('matrix');
    if (built) opening = built.then(() => openPanel(hash));
  } else if (currentMode() === 'matrix') {
    setModeHash('dogfight', location.hash.replace(/^#/, ''));
    show('dogfight');
  }
});

if (currentMode() === 'matrix') show('matrix');
