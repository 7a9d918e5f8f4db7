// The playground page: one Playground in <main>, its setup mirrored in the URL hash
// (a link reproduces it), keyboard shortcuts page-wide, and `window.dogfight`, the
// page's scripting and test hooks (see tests/e2e).

import { loadWasm, acquirePool } from './runtime.js';
import { Playground } from './playground.js';

const $ = (id) => document.getElementById(id);

async function main() {
  const { wasm } = await loadWasm();
  const pool = await acquirePool();
  $('version').textContent = `smcts-dogfight ${wasm.version()}`;
  const info = () => {
    $('pool-info').textContent = `${pool.alive()} of ${pool.size} workers up${pool.replaced ? `, ${pool.replaced} replaced` : ''}`;
  };
  pool.addEventListener('change', info);
  info();
  const pg = new Playground($('playground'), {
    wasm,
    pool,
    setup: location.hash,
    globalKeys: true,
    keyTarget: window,
    emit: (type, detail) => {
      if (type !== 'setupchange') return;
      const url = `${location.pathname}${location.search}${detail.text ? `#${detail.text}` : ''}`;
      // replaceState fires no hashchange, so this does not loop back.
      if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
    },
  });
  window.addEventListener('hashchange', () => pg.applySetupString(location.hash));
  await pool.ready;
  return pg;
}

const ready = main();
let pg = null;
ready.then((p) => { pg = p; }, (err) => {
  const box = document.createElement('p');
  box.className = 'banner error';
  box.setAttribute('role', 'alert');
  box.textContent = `The playground could not start: ${err?.message ?? err}`;
  document.body.prepend(box);
});

window.dogfight = {
  ready: ready.then(() => undefined),
  setup: () => pg.setup && JSON.parse(JSON.stringify(pg.setup)),
  state: () => pg.engagement.state(),
  decide: (player) => pg.decide(player),
  lastDecision: (player) => pg.lastDecision[player - 1],
  get pool() { return pg?.pool; },
  get playground() { return pg; },
  lastStudy: () => pg.lastStudy,
  hashErrors: () => pg.hashErrors.slice(),
};
