// @ts-check
// The playground page: one Playground in <main>, its setup mirrored in the URL hash
// (a link reproduces it), keyboard shortcuts page-wide, and `window.dogfight`, the
// page's scripting and test hooks (see tests/e2e).

import { loading } from './dogfight/page-loading.js';
import { loadWasm, acquirePool, engineSize } from './engine/runtime.js';
import { Playground } from './dogfight/playground.js';
import { byId } from './shared/dom.js';
import { stateAt } from './dogfight/arena/arena.js';
import { layoutOf } from './dogfight/explain.js';
import { bindFirstVisitHint } from './dogfight/first-hint.js';
import { isMatrixHash } from './matrix/matrix-hash.js';
import { setModeHash } from './shared/mode-hash.js';

/**
 * On a narrow screen the arena sticks to the top of the page: whatever the page
 * scrolls into view (a focused field, a link's target) goes under it, not behind it.
 * @param {HTMLElement} root
 */
function keepScrollTargetsClear(root) {
  const top = root.querySelector('.board-top');
  if (!(top instanceof HTMLElement) || typeof ResizeObserver !== 'function') return;
  new ResizeObserver(() => {
    const sticky = getComputedStyle(top).position === 'sticky';
    document.documentElement.style.scrollPaddingTop = sticky ? `${top.offsetHeight + 8}px` : '';
  }).observe(top);
}

async function main() {
  const { wasm } = await loadWasm();
  const pool = await acquirePool();
  // The loading view's markup makes way for the same markup, live.
  byId(document, 'playground').replaceChildren();
  byId(document, 'version').textContent = `smcts-dogfight ${wasm.version()}`;
  const info = () => {
    byId(document, 'pool-info').textContent = `${pool.alive()} of ${pool.size} workers up${pool.replaced ? `, ${pool.replaced} replaced` : ''}`;
  };
  pool.addEventListener('change', info);
  info();
  const pg = new Playground(byId(document, 'playground'), {
    wasm,
    pool,
    // A matrix link is the matrix tab's (matrix-mode.js): the dogfight starts on its defaults.
    setup: isMatrixHash(location.hash) ? '' : location.hash,
    globalKeys: true,
    keyTarget: window,
    on: {
      // In the address while the dogfight is shown (mode-hash.js keeps it meanwhile).
      setupchange: (detail) => setModeHash('dogfight', detail.text),
    },
  });
  bindFirstVisitHint(byId(document, 'playground'), pg.session);
  keepScrollTargetsClear(byId(document, 'playground'));
  window.addEventListener('hashchange', () => {
    if (!isMatrixHash(location.hash)) pg.session.applySetupString(location.hash);
  });
  await pool.ready;
  return pg;
}

engineSize().then((bytes) => loading.size(bytes));
const ready = main();
/** @type {Playground | null} */
let pg = null;
ready.then((p) => { pg = p; }, (err) => {
  loading.failed();
  const box = document.createElement('p');
  box.className = 'banner error';
  box.setAttribute('role', 'alert');
  box.textContent = `The playground could not start: ${err?.message ?? err}`;
  document.body.prepend(box);
});

/** The page's session, once it is up. */
const session = () => /** @type {Playground} */ (pg).session;

/** @type {any} */ (window).dogfight = {
  ready: ready.then(() => undefined),
  setup: () => session().setup && JSON.parse(JSON.stringify(session().setup)),
  state: () => session().engagement?.state(),
  /** The shown time and both aircraft there (what the arena draws). */
  shown: () => stateAt(session().frames, session().shownTime, layoutOf(session().wasm).frames),
  decide: (/** @type {1 | 2} */ player) => session().decide(player),
  lastDecision: (/** @type {1 | 2} */ player) => session().lastDecision[player - 1],
  get pool() { return pg?.session.pool; },
  get session() { return pg?.session; },
  get playground() { return pg; },
  lastStudy: () => session().study.lastStudy,
  hashErrors: () => session().hashErrors.slice(),
};
