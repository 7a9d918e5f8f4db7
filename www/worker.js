// A module Web Worker that owns one wasm instance and runs searches, decisions and
// study slices for the page's pool (www/pool.js). Protocol: every request is
// `{ type, id, ... }`; every reply carries the request's `id`:
//   init                                   -> ready { version }
//   decide { config, moves, player, tactic, seed, search }
//                                          -> progress { iterations, nodes }* then
//                                             result { decision } (non-search tactic) or
//                                             result { report, progress } (SMCTS)
//   games { study, from, to }              -> progress { done }* then result { results }
//   matrix { matrix, policy, schedule, final?, seed? }
//                                          -> progress { points }* then result { points }
//   replay { study, index }                -> result { replay } (one study game's frames)
//   cancel { target }                      -> the running request `target` stops and
//                                             replies error { cancelled: true }
//   test-hook { hook }                     -> a fault on purpose, for the tests of the
//                                             pool's recovery; ignored unless init had
//                                             `testHooks: true` (see TEST_HOOKS)
// Work is cut into slices of about 10 ms with a macrotask yield between slices, so a
// cancel message is seen promptly and progress flows.

let wasm = null;
let exports = null; // the instance's exports (its memory, for the grow-memory hook)
let testHooks = false;
const cancelled = new Set();
let engagement = null; // { key, moves, e }: the last position, stepped forward when possible
const kept = new Map(); // key (config, player, tactic) -> { moves, search }: trees kept for reuse

const SLICE_MS = 10;

/** A macrotask yield without setTimeout's 4 ms clamping. */
const yieldNow = (() => {
  const ch = new MessageChannel();
  const waiting = [];
  ch.port1.onmessage = () => waiting.shift()?.();
  return () => new Promise((resolve) => {
    waiting.push(resolve);
    ch.port2.postMessage(null);
  });
})();

function post(msg, transfer) {
  self.postMessage(msg, transfer ?? []);
}

function movesEqualPrefix(prefix, moves) {
  if (prefix.length > moves.length) return false;
  for (let k = 0; k < prefix.length; k++) {
    if (prefix[k][0] !== moves[k][0] || prefix[k][1] !== moves[k][1]) return false;
  }
  return true;
}

/** The engagement at `config` after `moves`, reusing the last one when it is a prefix. */
function position(config, moves) {
  const key = JSON.stringify(config);
  if (!engagement || engagement.key !== key || !movesEqualPrefix(engagement.moves, moves)) {
    engagement?.e.free();
    engagement = { key, moves: [], e: new wasm.Engagement(config) };
  }
  for (let k = engagement.moves.length; k < moves.length; k++) {
    engagement.e.step(moves[k][0], moves[k][1]);
    engagement.moves.push(moves[k]);
  }
  return engagement.e;
}

function isSearch(tactic) {
  const name = wasm.checkTactic(tactic);
  return name.startsWith('smcts');
}

function checkCancel(id) {
  if (cancelled.has(id)) {
    cancelled.delete(id);
    const err = new Error('cancelled');
    err.cancelled = true;
    throw err;
  }
}

/** A search for this request: the kept tree when reuse is on and it fits. Returns
 * `{ search, owned }`; an owned search is freed after the decision. */
function searchFor(msg, e) {
  const key = JSON.stringify([msg.config, msg.player, msg.tactic]);
  const reuse = /(^|[:,])reuse(=(true|yes|1|on))?($|,)/.test(String(msg.tactic))
    || (typeof msg.tactic === 'object' && msg.tactic.reuse === true);
  const tree = kept.get(key);
  if (tree && reuse && tree.moves.length + 1 === msg.moves.length && movesEqualPrefix(tree.moves, msg.moves)) {
    const [a1, a2] = msg.moves[msg.moves.length - 1];
    tree.search.advance(a1, a2);
    tree.search.reseed(msg.seed);
    tree.moves = msg.moves.slice();
    return { search: tree.search, owned: false };
  }
  if (tree) {
    tree.search.free();
    kept.delete(key);
  }
  // Trees of another engagement are of no further use.
  for (const [k, t] of kept) {
    if (!k.startsWith(`[${JSON.stringify(msg.config)},`)) {
      t.search.free();
      kept.delete(k);
    }
  }
  const search = new wasm.Search(e, msg.player, msg.tactic, msg.seed);
  if (!reuse) return { search, owned: true };
  kept.set(key, { moves: msg.moves.slice(), search });
  return { search, owned: false };
}

async function decide(msg) {
  const e = position(msg.config, msg.moves);
  if (!isSearch(msg.tactic)) {
    const decision = e.decide(msg.player, msg.tactic, msg.seed);
    post({ type: 'result', id: msg.id, decision });
    return;
  }
  const { search, owned } = searchFor(msg, e);
  try {
    let chunk = 64;
    let lastPost = 0;
    for (;;) {
      const t0 = performance.now();
      const p = search.run(chunk);
      const dt = performance.now() - t0;
      if (p.done) {
        post({ type: 'result', id: msg.id, report: search.report(), progress: p });
        return;
      }
      // Aim each slice at SLICE_MS: cheap playouts get bigger chunks.
      chunk = Math.max(1, Math.min(1 << 20, Math.round(chunk * (dt > 0 ? SLICE_MS / dt : 4))));
      if (t0 - lastPost > 50) {
        post({ type: 'progress', id: msg.id, iterations: p.iterations, nodes: p.nodes });
        lastPost = t0;
      }
      await yieldNow();
      checkCancel(msg.id);
    }
  } finally {
    if (owned) search.free();
  }
}

async function games(msg) {
  const results = [];
  for (let g = msg.from; g < msg.to; g++) {
    results.push(...wasm.runGames(msg.study, g, g + 1));
    post({ type: 'progress', id: msg.id, done: results.length });
    await yieldNow();
    checkCancel(msg.id);
  }
  post({ type: 'result', id: msg.id, results });
}

/** The engine on a one-shot matrix game at growing budgets: a convergence curve. */
async function matrixRuns(msg) {
  const points = [];
  const nash = wasm.solveMatrixGame(msg.matrix);
  for (const iterations of msg.schedule) {
    const r = wasm.matrixSearch(msg.matrix, { policy: msg.policy, iterations, final: msg.final ?? 'mixed', seed: msg.seed ?? 0 });
    points.push({ ...r, iterations, nashRow: r.nashRow ?? nash.row, nashCol: r.nashCol ?? nash.col });
    post({ type: 'progress', id: msg.id, points });
    await yieldNow();
    checkCancel(msg.id);
  }
  post({ type: 'result', id: msg.id, points });
}

/** Faults on purpose, one per way a worker can fail in the field. Only honoured when
 * the pool was created with `testHooks`, so that no page message can set them off. */
const TEST_HOOKS = {
  /** An uncaught error: reaches the page as the worker's error event. */
  crash() {
    // Outside any promise so that it is uncaught.
    setTimeout(() => {
      throw new Error('worker crash requested');
    });
  },
  /** The worker ends itself: no error event, no reply, ever. */
  close() {
    self.close();
  },
  /** A busy loop that never yields: the worker is alive but deaf. */
  hang() {
    for (;;);
  },
  /** Grows the wasm memory to (nearly) wasm32's 4 GiB, so that the next allocation the
   * heap cannot serve from its free lists fails and traps, as a real out-of-memory
   * would. memory.grow only reserves address space: the pages are never touched. */
  'grow-memory'() {
    const memory = exports.memory;
    for (let pages = 65536; pages >= 1; ) {
      try {
        memory.grow(pages);
      } catch {
        pages = Math.floor(pages / 2);
      }
    }
  },
};

async function handle(msg) {
  switch (msg.type) {
    case 'init': {
      const mod = await import(msg.module ?? './pkg/smcts_dogfight.js');
      // A compiled module from the page (compiled once per page), else the URL.
      const source = msg.wasmModule ?? msg.wasmUrl;
      exports = await mod.default(source ? { module_or_path: source } : undefined);
      wasm = mod;
      testHooks = msg.testHooks === true;
      post({ type: 'ready', id: msg.id, version: mod.version() });
      return;
    }
    case 'decide':
      return decide(msg);
    case 'games':
      return games(msg);
    case 'matrix':
      return matrixRuns(msg);
    case 'replay': {
      const replay = wasm.replayGame(msg.study, msg.index);
      post({ type: 'result', id: msg.id, replay }, [replay.frames.buffer]);
      return;
    }
    default:
      throw new Error(`unknown request type ${JSON.stringify(msg.type)}`);
  }
}

self.onmessage = (event) => {
  const msg = event.data;
  if (msg.type === 'cancel') {
    cancelled.add(msg.target);
    return;
  }
  if (msg.type === 'test-hook') {
    if (testHooks && Object.hasOwn(TEST_HOOKS, msg.hook)) TEST_HOOKS[msg.hook]();
    return;
  }
  // One request runs at a time per worker, so a cancel still pending is stale.
  cancelled.clear();
  handle(msg).catch((err) => {
    cancelled.delete(msg.id);
    // A wasm trap (a panic or an out-of-bounds access) leaves the instance unusable:
    // say so, so that the pool replaces this worker.
    const fatal = err instanceof WebAssembly.RuntimeError;
    post({
      type: 'error',
      id: msg.id,
      message: String(err?.message ?? err),
      cancelled: err?.cancelled === true,
      fatal,
    });
  });
};
