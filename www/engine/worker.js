// @ts-check
// A module Web Worker that owns one wasm instance and runs searches, decisions and
// study slices for the page's pool (www/engine/pool.js). Its messages, requests and
// replies, are protocol.js's typedefs; every request is `{ type, id, ... }` and every
// reply carries the request's `id`. Work is cut into slices of about 10 ms with a
// macrotask yield between slices, so a cancel message is seen promptly and progress
// flows.

let wasm = null;
let exports = null; // the instance's exports (its memory, for the grow-memory hook)
let testHooks = false;
let heartbeatMs = 250;
/** Why this instance cannot be trusted any more (the first trap), or null. */
let poisoned = null;
/** Set by the grow-memory test hook: the next request's first allocation fails. */
let exhausted = false;
const cancelled = new Set();
let engagement = null; // { key, moves, e }: the last position, stepped forward when possible
const kept = new Map(); // key (owner, config, player, tactic) -> { owner, moves, search }: trees kept for reuse
const streams = new Map(); // request id -> { items, need, done, fail }: lists coming in parts
// owner and player -> { owner, config, moves, search }: the search of that side's last
// shown decision, kept until its next one so that a node of the tree the page shows can
// be opened.
const last = new Map();
// owner and player -> { key, iterations, search }: the search a teacher steps one
// iteration at a time (step requests; the owner is the page's session, as widgets share
// the workers), kept until step-end or a step of another position; at most
// MAX_STEPPING of them, the oldest freed first.
const stepping = new Map();
const MAX_STEPPING = 8;

const SLICE_MS = 10;
/** How often a search posts a snapshot of its tree: the tree view's refresh rate. */
const TREE_MS = 250;

/** A snapshot of the top of the search tree under the core's default bound (what a
 * view can draw in a frame, whatever the tree's size), packed: one Float64Array,
 * posted by transfer, where thousands of small objects would cost the page
 * milliseconds to receive. The pool merges and unpacks it (mergeTreeSnapshots).
 * Undefined when the core has none. */
function treeOf(search) {
  return typeof search.treeSnapshotPacked === 'function' ? search.treeSnapshotPacked() : undefined;
}

/** What a message carrying a packed tree transfers. */
const treeTransfer = (tree) => (tree ? [tree.buffer] : []);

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

/** Messages that say how large the instance has grown (beats and progress too, so
 * that the page sees a search grow). */
const SIZED = new Set(['ready', 'pong', 'result', 'error', 'progress', 'beat']);

function post(msg, transfer) {
  if (SIZED.has(msg.type) && exports?.memory) msg.memory = exports.memory.buffer.byteLength;
  self.postMessage(msg, transfer ?? []);
}

/** True for a wasm trap, also when it is the cause of another error. */
function isTrap(err) {
  for (let e = err, depth = 0; e && depth < 8; e = e.cause, depth++) {
    if (e instanceof WebAssembly.RuntimeError) return true;
  }
  return false;
}

/** Marks the instance unusable for good and tells the pool, once. */
function poison(why) {
  if (poisoned) return;
  poisoned = why;
  // Nothing of the old instance may be touched again, not even to free it.
  engagement = null;
  kept.clear();
  last.clear();
  stepping.clear();
  post({ type: 'fatal', message: why });
}

/** Looks at an error that was not expected: a trap poisons the instance; anything else
 * is followed by a cheap check that the instance still works (a failed call can leave
 * a Rust value borrowed for good, or the allocator broken). */
function suspect(err) {
  if (poisoned) return;
  if (isTrap(err)) {
    poison(`the wasm instance trapped: ${err?.message ?? err}`);
    return;
  }
  try {
    const e = new wasm.Engagement(null);
    e.state();
    e.free();
    wasm.checkTactic('smcts-m');
  } catch (check) {
    poison(`the wasm instance failed its health check (${check?.message ?? check}) after: ${err?.message ?? err}`);
  }
}

/** Frees a wasm object; a failure is suspected, never thrown, so that it cannot hide
 * the error that brought us here. */
function release(obj) {
  if (poisoned || !obj) return;
  try {
    obj.free();
  } catch (err) {
    suspect(err);
  }
}

/** Frees a search unless a kept tree or a last decision still holds it. */
function releaseIfUnused(search) {
  const held = (m) => [...m.values()].some((t) => t.search === search);
  if (!held(kept) && !held(last)) release(search);
}

/** A heartbeat for request `id`: posts a beat at most every `heartbeatMs`. Passed to
 * the long wasm calls, which call it from inside. */
function beater(id) {
  let last = performance.now();
  return () => {
    const now = performance.now();
    if (now - last >= heartbeatMs) {
      last = now;
      post({ type: 'beat', id });
    }
  };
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
    const old = engagement;
    engagement = null;
    release(old?.e);
    engagement = { key, moves: [], e: new wasm.Engagement(config) };
  }
  for (let k = engagement.moves.length; k < moves.length; k++) {
    engagement.e.step(moves[k][0], moves[k][1]);
    engagement.moves.push(moves[k]);
  }
  return engagement.e;
}

function checkCancel(id) {
  if (cancelled.has(id)) {
    cancelled.delete(id);
    const err = /** @type {Error & { cancelled: boolean }} */ (new Error('cancelled'));
    err.cancelled = true;
    throw err;
  }
}

/** A search for this request: the kept tree when reuse is on and it fits. Returns
 * `{ search, owned }`; an owned search is freed after the decision.
 * @param {boolean} reuse the tactic's own `reuse`, as the core parsed it */
function searchFor(msg, e, reuse) {
  const owner = msg.owner ?? null;
  const key = JSON.stringify([owner, msg.config, msg.player, msg.tactic]);
  const tree = kept.get(key);
  if (tree && reuse && tree.moves.length + 1 === msg.moves.length && movesEqualPrefix(tree.moves, msg.moves)) {
    const [a1, a2] = msg.moves[msg.moves.length - 1];
    tree.search.advance(a1, a2);
    tree.search.reseed(msg.seed);
    tree.moves = msg.moves.slice();
    return { search: tree.search, owned: false };
  }
  if (tree) {
    kept.delete(key);
    releaseIfUnused(tree.search);
  }
  // The owner's trees of another engagement, or of this side under another tactic, are
  // of no further use; trees of other owners (other widgets of the page) are theirs.
  for (const [k, t] of kept) {
    if (t.owner !== owner) continue;
    if (t.config !== JSON.stringify(msg.config) || t.player === msg.player) {
      kept.delete(k);
      releaseIfUnused(t.search);
    }
  }
  const search = new wasm.Search(e, msg.player, msg.tactic, msg.seed);
  if (!reuse) return { search, owned: true };
  kept.set(key, { owner, config: JSON.stringify(msg.config), player: msg.player, moves: msg.moves.slice(), search });
  return { search, owned: false };
}

async function decide(msg) {
  const e = position(msg.config, msg.moves);
  // The core's reading of the tactic: whether it searches and keeps its tree.
  const tactic = wasm.parseTactic(msg.tactic);
  if (!tactic.search) {
    // MG's matrix and maxmin mix, for its card (null for tactics without one).
    const mg = e.mgReasoning(msg.player, msg.tactic);
    const decision = { ...e.decide(msg.player, msg.tactic, msg.seed), mg };
    post({ type: 'result', id: msg.id, decision });
    return;
  }
  const slot = lastSlot(msg);
  // The side's previous tree is shown no more once it decides again: freed before the
  // new tree grows, so that a worker holds one tree per side (the page's memory
  // ceiling counts on it).
  const old = last.get(slot);
  last.delete(slot);
  // (A tree kept for reuse stays: searchFor reuses it or frees it.)
  if (old) releaseIfUnused(old.search);
  const { search, owned } = searchFor(msg, e, tactic.options.reuse === true);
  let failed = false;
  try {
    // From one iteration up: a first slice that is too long would keep a cancel (and
    // the beats) waiting for as long as it runs.
    let chunk = 1;
    let lastPost = performance.now();
    let lastTree = lastPost;
    for (;;) {
      const t0 = performance.now();
      const p = search.run(chunk);
      const dt = performance.now() - t0;
      if (p.done) {
        const tree = msg.tree ? treeOf(search) : undefined;
        post({ type: 'result', id: msg.id, report: search.report(), progress: p, tree }, treeTransfer(tree));
        return;
      }
      // Aim each slice at SLICE_MS: cheap playouts get bigger chunks (at most 16 times
      // bigger a slice, so that a coarse clock reading cannot blow a slice up).
      const factor = dt > 0 ? Math.min(16, SLICE_MS / dt) : 4;
      chunk = Math.max(1, Math.min(1 << 20, Math.round(chunk * factor)));
      if (t0 - lastPost > 50) {
        const tree = msg.tree && t0 - lastTree >= TREE_MS ? treeOf(search) : undefined;
        if (tree) lastTree = t0;
        post({ type: 'progress', id: msg.id, iterations: p.iterations, nodes: p.nodes, ceilingReached: p.ceilingReached, tree }, treeTransfer(tree));
        lastPost = t0;
      }
      await yieldNow();
      checkCancel(msg.id);
    }
  } catch (err) {
    // Before the cleanup below: after a trap the search is still marked as borrowed,
    // and freeing it would throw an error of its own.
    if (isTrap(err)) suspect(err);
    failed = true;
    // A search that failed half-way is no use to a later decision either.
    for (const [k, t] of kept) if (t.search === search) kept.delete(k);
    for (const [k, t] of last) if (t.search === search) last.delete(k);
    throw err;
  } finally {
    if (msg.tree && !failed && !poisoned) last.set(slot, { owner: msg.owner ?? null, config: JSON.stringify(msg.config), moves: msg.moves.slice(), search });
    if (owned || ![...kept.values()].some((t) => t.search === search)) releaseIfUnused(search);
  }
}

/** Where the search of a side's last shown decision is kept: per owner, per side. */
const lastSlot = (msg) => JSON.stringify([msg.owner ?? null, msg.player]);

/** Frees every search that `owners` keep here (reused trees, last decisions, step
 * searches): a reset page gives its memory back. Replies how many searches of other
 * owners are still kept, so that the pool knows whether replacing this worker (the
 * only way to shrink its memory) would take anything from anyone. */
function reclaim(msg) {
  const owners = new Set(msg.owners ?? []);
  for (const [k, t] of [...kept]) {
    if (owners.has(t.owner)) {
      kept.delete(k);
      releaseIfUnused(t.search);
    }
  }
  for (const [k, t] of [...last]) {
    if (owners.has(t.owner)) {
      last.delete(k);
      releaseIfUnused(t.search);
    }
  }
  for (const [k, t] of [...stepping]) if (owners.has(t.owner)) stepEnd(k);
  post({ type: 'result', id: msg.id, holding: kept.size + last.size + stepping.size });
}

/** The detail of one node of the tree of `player`'s last decision at `moves`. */
function nodeDetail(msg) {
  const t = last.get(lastSlot(msg));
  if (!t || t.config !== JSON.stringify(msg.config) || t.moves.length !== msg.moves.length || !movesEqualPrefix(t.moves, msg.moves)) {
    throw new Error('that search is gone: a later decision replaced it');
  }
  if (typeof t.search.nodeDetail !== 'function') throw new Error('this build of the core cannot open a node');
  post({ type: 'result', id: msg.id, detail: t.search.nodeDetail(msg.path) });
}

/** Frees a step search (`slot`: its owner and player, see stepSlot). */
function stepEnd(slot) {
  const t = stepping.get(slot);
  stepping.delete(slot);
  release(t?.search);
}

/** Where a request's step search is kept. */
const stepSlot = (msg) => JSON.stringify([msg.owner ?? null, msg.player]);

/**
 * One more iteration of `player`'s step search, traced. The page counts the iterations
 * it has seen (`done`); a search that is not at that count here (another position, a
 * reset, a replaced worker) is built afresh and brought to it first: from the same seed
 * the core's iterations are the same, so the page never sees a gap or a repeat.
 */
async function step(msg) {
  const key = JSON.stringify([msg.config, msg.moves, msg.tactic, msg.seed]);
  const slot = stepSlot(msg);
  let t = stepping.get(slot);
  if (!t || t.key !== key || t.iterations !== msg.done) {
    stepEnd(slot);
    for (const old of [...stepping.keys()].slice(0, Math.max(0, stepping.size + 1 - MAX_STEPPING))) stepEnd(old);
    const e = position(msg.config, msg.moves);
    t = { key, owner: msg.owner ?? null, iterations: 0, search: new wasm.Search(e, msg.player, msg.tactic, msg.seed) };
    stepping.set(slot, t);
    try {
      await catchUp(t, msg);
    } catch (err) {
      if (isTrap(err)) suspect(err);
      stepEnd(slot);
      throw err;
    }
  }
  let trace;
  try {
    trace = t.search.iterateTraced();
  } catch (err) {
    // Before the cleanup: a trapped search is still marked as borrowed.
    if (isTrap(err)) suspect(err);
    stepEnd(slot);
    throw err;
  }
  t.iterations = trace.iteration;
  // A step tree is small (one node per click): a plain snapshot, not the packed one the
  // pool merges for decisions.
  post({ type: 'result', id: msg.id, trace, tree: t.search.treeSnapshot(), report: t.search.report() });
}

/** Runs a fresh step search's first `msg.done` iterations, in slices (a cancel is seen,
 * the watchdog hears beats). `run` stops at the tactic's budget, which a teacher may
 * have stepped past: the rest are single iterations, which do not stop there. */
async function catchUp(t, msg) {
  const beat = beater(msg.id);
  let chunk = 64;
  while (t.iterations < msg.done) {
    const t0 = performance.now();
    const before = t.iterations;
    t.iterations = t.search.run(Math.min(chunk, msg.done - t.iterations)).iterations;
    if (t.iterations === before) t.iterations = t.search.iterateTraced().iteration;
    const dt = performance.now() - t0;
    chunk = Math.max(1, Math.min(1 << 16, Math.round(chunk * (dt > 0 ? Math.min(16, SLICE_MS / dt) : 4))));
    beat();
    await yieldNow();
    checkCancel(msg.id);
  }
}

async function games(msg) {
  const beat = beater(msg.id);
  const results = [];
  let lastPost = performance.now();
  // Fast games would flood the page with a message each: at most one every 50 ms.
  const tell = (maneuvers) => {
    const now = performance.now();
    if (now - lastPost < 50) return false;
    post({ type: 'progress', id: msg.id, done: results.length, maneuvers });
    lastPost = now;
    return true;
  };
  for (let g = msg.from; g < msg.to; g++) {
    let told = 0;
    // The core's heartbeat says how far the game in play has flown: a study of slow
    // searches shows progress from its first maneuver, not only from its first game.
    const onBeat = (/** @type {number} */ maneuvers) => {
      if (typeof maneuvers === 'number' && maneuvers > told && tell(maneuvers)) told = maneuvers;
      else beat();
    };
    results.push(...wasm.runGames(msg.study, g, g + 1, onBeat));
    if (g + 1 < msg.to) tell(0);
    await yieldNow();
    checkCancel(msg.id);
  }
  post({ type: 'result', id: msg.id, results });
}

/** The `count` items of request `id`, as its part messages bring them. */
function receive(id, count) {
  return new Promise((resolve, reject) => {
    const s = { items: [], need: count, done: () => { streams.delete(id); resolve(s.items); }, fail: (err) => { streams.delete(id); reject(err); } };
    if (count <= 0) resolve(s.items);
    else streams.set(id, s);
  });
}

function onPart(msg) {
  const s = streams.get(msg.id);
  if (!s) return;
  for (const item of msg.items) s.items.push(item);
  post({ type: 'beat', id: msg.id });
  if (s.items.length >= s.need) s.done();
}

async function summarize(msg) {
  const results = await receive(msg.id, msg.count);
  post({ type: 'result', id: msg.id, summary: wasm.summarize(results) });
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

/** A game's position and, with `turn`, the computer's move (the widget's Goofspiel
 * mode): the match replayed from its joint actions, player 2 searched (beating, so that
 * the watchdog tells a long search from a hung worker) and both actions played, then
 * the position's exact value. The exact solution is computed here, off the page's
 * thread. */
function gameTurn(msg) {
  const m = new wasm.GameMatch(msg.spec);
  try {
    for (const [a1, a2] of msg.history) m.play(a1, a2);
    let answer = null;
    if (msg.turn) {
      const stage = m.solution();
      const r = m.search(2, msg.turn.tactic, msg.turn.seed, beater(msg.id));
      m.play(msg.turn.a1, r.action);
      answer = { action: r.action, name: r.name, iterations: r.report.iterations, stage };
    }
    post({ type: 'result', id: msg.id, state: m.state(), value: m.value(), answer });
  } finally {
    m.free();
  }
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
  /** Grows the wasm memory to (nearly) wasm32's 4 GiB and has the next request start
   * with a 1 GiB allocation, which the full memory cannot give: the allocator's refusal
   * traps, as any allocation without a fallback does when memory runs out (a search
   * tree's own growth has a fallback, the tree stops growing, so a big search alone no
   * longer traps). memory.grow only reserves address space: the pages are never touched. */
  'grow-memory'() {
    const memory = exports.memory;
    for (let pages = 65536; pages >= 1; ) {
      try {
        memory.grow(pages);
      } catch {
        pages = Math.floor(pages / 2);
      }
    }
    exhausted = true;
  },
};

async function handle(msg) {
  if (exhausted && msg.type !== 'init') {
    exhausted = false;
    exports.__wbindgen_malloc(2 ** 30, 8);
  }
  switch (msg.type) {
    case 'init': {
      const mod = await import(msg.module ?? '../pkg/smcts_dogfight.js');
      // A compiled module from the page (compiled once per page), else the URL.
      const source = msg.wasmModule ?? msg.wasmUrl;
      exports = await mod.default(source ? { module_or_path: source } : undefined);
      wasm = mod;
      testHooks = msg.testHooks === true;
      if (Number.isFinite(msg.heartbeatMs) && msg.heartbeatMs > 0) heartbeatMs = msg.heartbeatMs;
      // This worker's share of the page's memory: the ceiling of every tree it builds.
      if (msg.treeMemoryMb !== undefined) mod.setTreeMemoryCeiling(msg.treeMemoryMb);
      post({ type: 'ready', id: msg.id, version: mod.version() });
      return;
    }
    case 'decide':
      return decide(msg);
    case 'games':
      return games(msg);
    case 'node':
      return nodeDetail(msg);
    case 'step':
      return step(msg);
    case 'step-end':
      stepEnd(stepSlot(msg));
      post({ type: 'result', id: msg.id });
      return;
    case 'matrix':
      return matrixRuns(msg);
    case 'game':
      return gameTurn(msg);
    case 'reclaim':
      return reclaim(msg);
    case 'summarize':
      return summarize(msg);
    case 'replay': {
      const replay = wasm.replayGame(msg.study, msg.index, beater(msg.id));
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
    // A request waiting for its parts has no slice boundary to see the cancel at.
    streams.get(msg.target)?.fail(Object.assign(new Error('cancelled'), { cancelled: true }));
    return;
  }
  if (msg.type === 'part') {
    onPart(msg);
    return;
  }
  if (msg.type === 'test-hook') {
    if (testHooks && Object.hasOwn(TEST_HOOKS, msg.hook)) TEST_HOOKS[msg.hook]();
    return;
  }
  if (msg.type === 'ping') {
    post(poisoned ? { type: 'fatal', message: poisoned } : { type: 'pong', id: msg.id });
    return;
  }
  if (poisoned) {
    post({ type: 'error', id: msg.id, message: poisoned, cancelled: false, fatal: true });
    return;
  }
  // One request runs at a time per worker, so a cancel still pending is stale.
  cancelled.clear();
  handle(msg).catch((err) => {
    cancelled.delete(msg.id);
    const wasCancel = err?.cancelled === true;
    if (!wasCancel) suspect(err);
    post({
      type: 'error',
      id: msg.id,
      message: poisoned ?? String(err?.message ?? err),
      cancelled: wasCancel && !poisoned,
      fatal: poisoned !== null,
    });
  });
};
