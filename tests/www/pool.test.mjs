// The worker pool's bookkeeping (www/engine/pool.js) with fake workers: tasks are queued and
// handed to free workers, a dead worker's task is redone on its replacement, cancelled
// groups stop, a worker that cannot start is not retried forever, root-parallel
// decisions merge one report per worker, silent deaths and hangs are caught by the
// watchdog, and a task that does not stop when cancelled has its worker replaced. The
// real workers are tested end to end in tests/e2e/.
import test from 'node:test';
import assert from 'node:assert/strict';

/** A scripted stand-in for a module Worker speaking worker.js's protocol. A worker made
 * `deaf` (a silent death or a hang, which look the same from outside) never answers
 * again; `behaviour.onGames` / `onDecide` may take a request over (return true). */
class FakeWorker {
  static all = [];
  static behaviour = {};
  constructor(url, opts) {
    this.url = String(url);
    this.name = opts?.name;
    this.type = opts?.type ?? 'classic';
    this.terminated = false;
    this.deaf = false;
    this.received = [];
    this.timers = new Set();
    FakeWorker.all.push(this);
  }
  /** Posts `data` to the pool unless this worker is dead or deaf. */
  send(data) {
    if (!this.terminated && !this.deaf) this.onmessage?.({ data });
  }
  /** A timer that dies with the worker. */
  every(ms, fn) {
    const id = setInterval(() => {
      if (this.terminated || this.deaf) this.stopTimers();
      else fn();
    }, ms);
    this.timers.add(id);
    return id;
  }
  stopTimers() {
    for (const id of this.timers) clearInterval(id);
    this.timers.clear();
  }
  postMessage(msg) {
    if (this.terminated) return;
    this.received.push(msg);
    const b = FakeWorker.behaviour;
    setTimeout(() => {
      if (this.terminated || this.deaf) return;
      if (msg.type === 'init') {
        // Firefox's way with a module worker from another origin: created, then an
        // error event, never a word from the script.
        if (b.refuseModuleFrom && this.type === 'module' && this.url.startsWith(b.refuseModuleFrom)) this.onerror?.({ message: '', preventDefault() {} });
        else if (b.failStart) this.onerror?.({ message: 'no script', preventDefault() {} });
        else this.send({ type: 'ready', id: msg.id, version: 'fake', memory: b.freshMemory ?? 1 << 20 });
      } else if (msg.type === 'ping') {
        this.send({ type: 'pong', id: msg.id });
      } else if (msg.type === 'cancel') {
        b.onCancel?.(this, msg);
      } else if (msg.type === 'games') {
        if (b.onGames?.(this, msg)) return;
        if (b.dieOnGames && b.dieOnGames(this, msg)) {
          this.onerror?.({ message: 'boom', preventDefault() {} });
          return;
        }
        const results = [];
        for (let g = msg.from; g < msg.to; g++) {
          results.push({ index: g, by: this.name });
          this.send({ type: 'progress', id: msg.id, done: results.length });
        }
        setTimeout(() => this.send({ type: 'result', id: msg.id, results }), b.delay ?? 0);
      } else if (msg.type === 'summarize') {
        this.stream = { id: msg.id, need: msg.count, items: [], parts: 0 };
      } else if (msg.type === 'part') {
        const st = this.stream;
        if (b.dieOnPart?.(this, st)) {
          this.onerror?.({ message: 'boom', preventDefault() {} });
          return;
        }
        st.items.push(...msg.items);
        st.parts += 1;
        if (st.items.length >= st.need) this.send({ type: 'result', id: st.id, summary: { games: st.items.length, parts: st.parts, first: st.items[0], last: st.items.at(-1) } });
      } else if (msg.type === 'reclaim') {
        // What the worker says it still holds of others, and how large it grew.
        this.send({ type: 'result', id: msg.id, holding: b.holding?.(this) ?? 0, memory: b.memory?.(this) ?? b.freshMemory ?? 1 << 20 });
      } else if (msg.type === 'decide') {
        if (b.onDecide?.(this, msg)) return;
        this.send({ type: 'result', id: msg.id, report: { seed: msg.seed, worker: this.name } });
      }
    }, 0);
  }
  terminate() {
    this.terminated = true;
    this.stopTimers();
  }
}

globalThis.Worker = FakeWorker;
const { Pool, Cancelled, mixSeed } = await import('../../www/engine/pool.js');

// The tactics of these tests are 'smcts-m' (searches) and 'mg' (does not).
const fakeWasm = {
  // The core's bounds of a pool: a page of 1024 MiB, two trees a worker, 64 workers.
  poolLimits: (n) => {
    const workers = Math.min(64, n);
    return { workers, maxWorkers: 64, pageMemoryMb: 1024, treeMemoryMb: Math.floor(1024 / (2 * workers)), keepMemoryMb: 32 };
  },
  parseTactic: (t) => ({ name: String(t), kind: String(t), search: t === 'smcts-m', options: {} }),
  mergeReports: (reports) => ({ merged: reports }),
  mergeTreeSnapshots: (trees, limits) => ({ mergedTrees: trees, limits }),
  mergeNodeDetails: (details, tactic) => ({ mergedDetails: details, tactic }),
  chooseMove: () => 'hold',
};

function fresh(behaviour = {}) {
  for (const w of FakeWorker.all) w.terminate();
  FakeWorker.all = [];
  FakeWorker.behaviour = behaviour;
}

/** Watchdog timings short enough for unit tests (the defaults are seconds). */
const FAST = { watchdogMs: 150, pingMs: 30, heartbeatMs: 20, cancelGraceMs: 60 };

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** `promise`, or a rejection naming `what` after `ms` (a bound, not a speed test). */
function within(promise, ms, what) {
  let timer;
  return Promise.race([
    promise,
    new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`${what}: not settled within ${ms} ms`)), ms); }),
  ]).finally(() => clearTimeout(timer));
}

/** Waits until `cond()` holds, polling, for at most `ms`. */
async function until(cond, ms, what) {
  const t0 = Date.now();
  while (!cond()) {
    if (Date.now() - t0 > ms) throw new Error(`${what}: still false after ${ms} ms`);
    await sleep(5);
  }
}

const indices = (results) => results.map((r) => r.index);
const range = (n) => [...Array(n).keys()];

test('a study is spread over the workers and comes back in index order', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 3 });
  await pool.ready;
  assert.equal(pool.alive(), 3);
  const seen = [];
  const results = await pool.study({ games: 40 }, { onProgress: (p) => seen.push(p.done) });
  assert.deepEqual(results.map((r) => r.index), [...Array(40).keys()]);
  assert.equal(new Set(results.map((r) => r.by)).size, 3, 'every worker took a share');
  assert.equal(seen.at(-1), 40);
  assert.ok(seen.every((d, k) => k === 0 || d >= seen[k - 1] - 5), 'progress only moves back by a redone slice');
  pool.destroy();
});

test('a worker that dies mid-task is replaced and its task redone', async () => {
  let deaths = 0;
  fresh({ dieOnGames: (w, msg) => msg.from === 0 && deaths++ === 0 });
  const pool = new Pool({ wasm: fakeWasm, size: 2 });
  await pool.ready;
  const results = await pool.study({ games: 12 });
  assert.deepEqual(results.map((r) => r.index), [...Array(12).keys()], 'nothing lost');
  assert.equal(pool.replaced, 1);
  assert.equal(FakeWorker.all.length, 3, 'two workers and one replacement');
  assert.ok(FakeWorker.all[0].terminated || FakeWorker.all[1].terminated, 'the dead one was terminated');
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(pool.alive(), 2);
  pool.destroy();
});

test('kill() replaces a worker and the study still completes', async () => {
  fresh({ delay: 5 });
  const pool = new Pool({ wasm: fakeWasm, size: 2 });
  await pool.ready;
  const run = pool.study({ games: 30 });
  setTimeout(() => pool.kill(0), 2);
  const results = await run;
  assert.equal(results.length, 30);
  assert.deepEqual(results.map((r) => r.index), [...Array(30).keys()]);
  assert.ok(pool.replaced >= 1);
  pool.destroy();
});

test('a task that kills every worker it meets fails after three attempts instead of looping', async () => {
  fresh({ dieOnGames: (w, msg) => msg.from === 0 });
  const pool = new Pool({ wasm: fakeWasm, size: 2 });
  await pool.ready;
  await assert.rejects(pool.study({ games: 4 }), /died 3 times/);
  pool.destroy();
});

test('workers that cannot start make the pool fail clearly, not respawn forever', async () => {
  fresh({ failStart: true });
  const pool = new Pool({ wasm: fakeWasm, size: 1 });
  await assert.rejects(pool.ready, /failed to start/);
  await new Promise((r) => setTimeout(r, 50));
  assert.ok(FakeWorker.all.length <= 4, `spawned ${FakeWorker.all.length} workers`);
  await assert.rejects(pool.study({ games: 2 }), /cannot start/);
  pool.destroy();
});

/** Runs `fn` with the page at `href` (its origin as `self.origin` says it). */
async function atPage(href, fn) {
  const had = { location: globalThis.location, origin: Object.getOwnPropertyDescriptor(globalThis, 'origin') };
  globalThis.location = /** @type {any} */ ({ href });
  Object.defineProperty(globalThis, 'origin', { value: new URL(href).origin, configurable: true, writable: true });
  try {
    return await fn();
  } finally {
    globalThis.location = had.location;
    if (had.origin) Object.defineProperty(globalThis, 'origin', had.origin);
    else delete globalThis.origin;
  }
}

test('a worker script on another origin (a hot-linked widget) is started from blobs without trying a module worker', async () => {
  fresh({ refuseModuleFrom: 'http://127.0.0.2:9/' });
  await atPage('http://127.0.0.1:8/page.html', async () => {
    const pool = new Pool({ wasm: fakeWasm, size: 3, workerUrl: 'http://127.0.0.2:9/www/engine/worker.js' });
    try {
      await within(pool.ready, 2000, 'the pool starts');
      assert.equal(pool.alive(), 3);
      assert.equal(pool.replaced, 0);
      assert.deepEqual(FakeWorker.all.map((w) => w.type), ['classic', 'classic', 'classic'], 'no module worker was refused');
      assert.ok(FakeWorker.all.every((w) => w.url.startsWith('blob:')));
      assert.deepEqual(indices(await pool.study({ games: 6 })), range(6));
    } finally {
      pool.destroy();
    }
  });
});

test('a module worker refused after it was created (Firefox\'s error event) is started again from a blob, and so is every later one', async () => {
  // The page thinks the script is its own, the browser refuses it all the same.
  fresh({ refuseModuleFrom: 'http://127.0.0.1:8/' });
  await atPage('http://127.0.0.1:8/page.html', async () => {
    const pool = new Pool({ wasm: fakeWasm, size: 3, workerUrl: 'http://127.0.0.1:8/www/engine/worker.js' });
    try {
      await within(pool.ready, 2000, 'the pool starts');
      assert.equal(pool.alive(), 3);
      assert.equal(pool.replaced, 0, 'a refusal is no death');
      const modules = FakeWorker.all.filter((w) => w.type === 'module');
      const blobs = FakeWorker.all.filter((w) => w.type === 'classic');
      assert.ok(modules.length >= 1 && modules.length <= 3, `module workers tried: ${modules.length}`);
      assert.ok(modules.every((w) => w.terminated), 'each refused module worker was terminated');
      assert.equal(blobs.length, 3, 'one blob worker per slot');
      assert.deepEqual(indices(await pool.study({ games: 6 })), range(6));
      pool.kill(0);
      await until(() => pool.alive() === 3, 2000, 'the killed worker is replaced');
      assert.equal(FakeWorker.all.at(-1).type, 'classic', 'a replacement starts from a blob straight away');
    } finally {
      pool.destroy();
    }
  });
});

test('a worker that cannot start from a blob either makes the pool fail clearly', async () => {
  fresh({ failStart: true });
  await atPage('http://127.0.0.1:8/page.html', async () => {
    const pool = new Pool({ wasm: fakeWasm, size: 1, workerUrl: 'http://127.0.0.1:8/www/engine/worker.js' });
    try {
      await assert.rejects(pool.ready, /failed to start/);
      await sleep(50);
      assert.ok(FakeWorker.all.length <= 5, `spawned ${FakeWorker.all.length} workers`);
    } finally {
      pool.destroy();
    }
  });
});

test('cancelling a group rejects its tasks with Cancelled and leaves other groups alone', async () => {
  fresh({ delay: 20 });
  const pool = new Pool({ wasm: fakeWasm, size: 1 });
  await pool.ready;
  const a = pool.study({ games: 20 }, { group: 'a' });
  const b = pool.study({ games: 3 }, { group: 'b' });
  pool.cancel('a');
  await assert.rejects(a, (e) => e instanceof Cancelled);
  const rb = await b;
  assert.equal(rb.length, 3);
  const cancels = FakeWorker.all[0].received.filter((m) => m.type === 'cancel');
  assert.ok(cancels.length >= 1, 'the running task was told to stop');
  pool.destroy();
});

test('a search decision runs on every worker from distinct seeds and merges the reports', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 3 });
  await pool.ready;
  const d = await pool.decide({ config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 7 });
  assert.equal(d.workers, 3);
  assert.equal(d.action, 'hold');
  const reports = d.report.merged;
  assert.equal(reports.length, 3);
  assert.equal(new Set(reports.map((r) => r.seed)).size, 3, 'one seed per worker');
  assert.deepEqual(reports.map((r) => r.worker).sort(), ['dogfight-0', 'dogfight-1', 'dogfight-2'], 'pinned to the worker slots');
  const one = await pool.decide({ config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 7, workers: 1 });
  assert.equal(one.workers, 1);
  const mg = await pool.decide({ config: {}, moves: [], player: 2, tactic: 'mg', seed: 7 });
  assert.equal(mg.workers, 1, 'a non-search tactic runs once');
  pool.destroy();
});

test('a root-parallel decision shows the merged tree of every worker, live and at the end', async () => {
  fresh({
    onDecide(w, msg) {
      const tree = (k) => ({ by: w.name, k });
      assert.equal(msg.tree, true, 'every worker takes snapshots');
      w.send({ type: 'progress', id: msg.id, iterations: 10, tree: tree(1) });
      setTimeout(() => w.send({ type: 'result', id: msg.id, report: { worker: w.name }, tree: tree(2) }), 5);
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 2 });
  await pool.ready;
  const live = [];
  const d = await pool.decide({ config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 3 }, { onProgress: (p) => live.push(p) });
  assert.deepEqual(d.tree.mergedTrees.map((t) => [t.by, t.k]).sort(), [['dogfight-0', 2], ['dogfight-1', 2]]);
  assert.equal(d.tree.limits, undefined, 'cut to the core\'s default bound, as the workers cut theirs');
  const shown = live.filter((p) => p.tree);
  assert.ok(shown.length >= 1 && shown.length <= live.length);
  // Only the first worker's snapshots trigger a merge: one per snapshot interval.
  assert.ok(shown.length <= live.filter((p) => p.workers === 2).length);
  const one = await pool.decide({ config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 3, workers: 1 });
  assert.deepEqual(one.tree.mergedTrees.map((t) => t.by), ['dogfight-0'], 'one worker: its own snapshot, unpacked by the core');
  pool.destroy();
});

test('a node of a merged tree is opened on every worker that has it and merged', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 3 });
  await pool.ready;
  let asked = 0;
  for (const w of FakeWorker.all) {
    const post = w.postMessage.bind(w);
    w.postMessage = (msg) => {
      if (msg.type !== 'node') return post(msg);
      asked += 1;
      setTimeout(() => {
        // The third worker never expanded that node.
        if (w.name === 'dogfight-2') w.send({ type: 'error', id: msg.id, message: 'path[0]: never expanded' });
        else w.send({ type: 'result', id: msg.id, detail: { by: w.name, path: msg.path } });
      }, 0);
    };
  }
  const d = await pool.nodeDetail({ config: {}, moves: [], player: 1, path: [[0, 1]], workers: 3, tactic: 'smcts-m' });
  assert.equal(asked, 3);
  assert.equal(d.workers, 2, 'merged from the two that had it');
  assert.equal(d.tactic, 'smcts-m');
  assert.deepEqual(d.mergedDetails.map((x) => x.by).sort(), ['dogfight-0', 'dogfight-1']);
  const single = await pool.nodeDetail({ config: {}, moves: [], player: 1, path: [], workers: 1 });
  assert.equal(single.workers, 1);
  assert.equal(single.by, 'dogfight-0');
  pool.destroy();
});

test('mixSeed is deterministic, 32-bit and sensitive to every part', () => {
  assert.equal(mixSeed(1, 2, 3), mixSeed(1, 2, 3));
  const seen = new Set();
  for (let a = 0; a < 20; a++) for (let b = 0; b < 20; b++) seen.add(mixSeed(a, b));
  assert.equal(seen.size, 400, 'no collisions on a small grid');
  for (const x of seen) assert.ok(Number.isInteger(x) && x >= 0 && x < 2 ** 32);
  assert.notEqual(mixSeed(2 ** 40), mixSeed(2 ** 40 + 2 ** 33), 'high bits count');
});

// ------------------------------------------------------------------ the watchdog

test('a worker that dies silently mid-study (no error event) is replaced and its slice redone', async () => {
  let victim = null;
  fresh({
    onGames: (w, msg) => {
      if (victim || msg.from !== 0) return false;
      victim = w;
      w.deaf = true; // self.close() or terminate() from outside: nothing more, ever
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  const results = await within(pool.study({ games: 12 }), 3000, 'the study');
  assert.deepEqual(indices(results), range(12), 'nothing lost');
  assert.equal(pool.replaced, 1);
  assert.ok(victim.terminated, 'the silent worker was terminated');
  await until(() => pool.alive() === 2, 1000, 'two workers up again');
  pool.destroy();
});

test('a worker that hangs mid-decision is terminated and replaced, and the decision completes', async () => {
  let hung = null;
  fresh({
    onDecide: (w) => {
      if (hung) return false;
      hung = w;
      w.deaf = true; // a busy loop: alive but deaf
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  const d = await within(pool.decide({ config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 7 }), 3000, 'the decision');
  assert.equal(d.report.merged.length, 2, 'both reports merged');
  assert.equal(new Set(d.report.merged.map((r) => r.seed)).size, 2, 'each with its own seed');
  assert.ok(hung.terminated, 'the hung worker was terminated');
  assert.equal(pool.replaced, 1);
  pool.destroy();
});

test('an idle worker that dies is noticed and replaced, so alive() tells the truth', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  const seen = [];
  pool.addEventListener('change', () => seen.push(pool.alive()));
  const victim = FakeWorker.all[0];
  victim.deaf = true;
  await until(() => pool.replaced === 1 && pool.alive() === 2, 2000, 'the idle death replaced');
  assert.ok(seen.includes(1), `alive() went down while it was replaced (saw ${seen})`);
  assert.ok(victim.terminated);
  const results = await within(pool.study({ games: 4 }), 2000, 'a study afterwards');
  assert.deepEqual(indices(results), range(4));
  pool.destroy();
});

test('a long task that keeps beating is not mistaken for a hang', async () => {
  const LONG = 6 * FAST.watchdogMs;
  fresh({
    onGames: (w, msg) => {
      w.every(20, () => w.send({ type: 'beat', id: msg.id }));
      setTimeout(() => {
        w.stopTimers();
        w.send({ type: 'result', id: msg.id, results: [{ index: msg.from, by: w.name }] });
      }, LONG);
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 1, ...FAST });
  await pool.ready;
  const results = await within(pool.study({ games: 1 }), LONG + 2000, 'the long game');
  assert.deepEqual(indices(results), [0]);
  assert.equal(pool.replaced, 0, 'no worker was replaced');
  assert.equal(FakeWorker.all.length, 1);
  pool.destroy();
});

test('a main thread that was itself stalled does not blame the workers', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  // Block this thread well past the watchdog: the pongs the workers would have sent
  // meanwhile are still queued behind this task.
  const t0 = Date.now();
  while (Date.now() - t0 < 3 * FAST.watchdogMs);
  await sleep(2 * FAST.watchdogMs);
  assert.equal(pool.replaced, 0);
  pool.destroy();
});

test('destroy() leaves no timer behind', async () => {
  const timers = () => process.getActiveResourcesInfo().filter((r) => r === 'Timeout').length;
  fresh({
    onGames: (w, msg) => {
      w.every(10, () => w.send({ type: 'beat', id: msg.id }));
      return true; // never finishes, ignores cancel
    },
  });
  await sleep(20);
  const before = timers();
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  const run = pool.study({ games: 4 }, { group: 'g' });
  await sleep(20);
  pool.cancel('g'); // a grace timer is pending now
  await assert.rejects(within(run, 1000, 'the cancelled study'), (e) => e instanceof Cancelled);
  pool.destroy();
  await sleep(20); // the fake workers' own timeouts run out
  assert.equal(timers(), before, 'timers left after destroy()');
});

// ------------------------------------------------------------------ cancelling

test('a cancelled task whose worker does not stop is rejected at once, its worker replaced, and it is not redone', async () => {
  fresh({
    onGames: (w, msg) => {
      if (!msg.study.stubborn) return false;
      // A game that takes an hour inside one wasm call: beats, never sees the cancel.
      w.every(10, () => w.send({ type: 'beat', id: msg.id }));
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 1, ...FAST, watchdogMs: 60_000 });
  await pool.ready;
  const run = pool.study({ games: 2, stubborn: true }, { group: 'g' });
  await sleep(30);
  const stubborn = FakeWorker.all[0];
  pool.cancel('g');
  await assert.rejects(within(run, 1000, 'the cancelled study'), (e) => e instanceof Cancelled);
  await until(() => stubborn.terminated, 1000, 'the stubborn worker terminated');
  const results = await within(pool.study({ games: 3 }), 2000, 'the next study');
  assert.deepEqual(indices(results), range(3));
  const stubbornRuns = FakeWorker.all.flatMap((w) => w.received).filter((m) => m.type === 'games' && m.study.stubborn);
  assert.equal(stubbornRuns.length, 1, 'the cancelled slice was not redone');
  assert.equal(pool.replaced, 1);
  pool.destroy();
});

test('a worker that stops when cancelled is kept', async () => {
  fresh({
    onGames: (w, msg) => {
      w.every(10, () => w.send({ type: 'beat', id: msg.id }));
      return true;
    },
    onCancel: (w, msg) => {
      w.stopTimers();
      w.send({ type: 'error', id: msg.target, message: 'cancelled', cancelled: true });
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 1, ...FAST, watchdogMs: 60_000 });
  await pool.ready;
  const run = pool.study({ games: 2 }, { group: 'g' });
  await sleep(30);
  pool.cancel('g');
  await assert.rejects(within(run, 1000, 'the cancelled study'), (e) => e instanceof Cancelled);
  await sleep(3 * FAST.cancelGraceMs);
  assert.equal(pool.replaced, 0, 'no replacement');
  assert.equal(FakeWorker.all[0].terminated, false);
  pool.destroy();
});

test('a decision cancelled while its workers hang (a reset) frees them within the grace; the next decision completes', async () => {
  let hangs = 2;
  fresh({
    onDecide: (w) => {
      if (hangs <= 0) return false;
      hangs -= 1;
      w.deaf = true;
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST, watchdogMs: 60_000 });
  await pool.ready;
  const req = { config: {}, moves: [], player: 1, tactic: 'smcts-m', seed: 3 };
  const first = pool.decide(req, { group: 'game' });
  await sleep(30);
  pool.cancel('game');
  await assert.rejects(within(first, 1000, 'the cancelled decision'), (e) => e instanceof Cancelled);
  const next = await within(pool.decide(req, { group: 'game' }), 2000, 'the next decision');
  assert.equal(next.report.merged.length, 2);
  assert.equal(pool.replaced, 2);
  pool.destroy();
});

// ------------------------------------------------------------------ summaries

test('a summary is computed in a worker from the results streamed in chunks, and redone if the worker dies', async () => {
  let deaths = 0;
  fresh({ dieOnPart: (w, st) => st.parts === 1 && deaths++ === 0 });
  const pool = new Pool({ wasm: fakeWasm, size: 2, ...FAST });
  await pool.ready;
  const results = Array.from({ length: 10_000 }, (_, i) => ({ index: i }));
  const summary = await within(pool.summarize(results), 3000, 'the summary');
  assert.equal(summary.games, 10_000, 'every result reached the worker');
  assert.ok(summary.parts > 1, `in ${summary.parts} parts`);
  assert.deepEqual([summary.first.index, summary.last.index], [0, 9999], 'in order');
  assert.equal(pool.replaced, 1, 'the worker that died mid-stream was replaced and the stream sent again');
  pool.destroy();
});

test('a decision goes before the queued slices of a running study', async () => {
  fresh({ delay: 20 });
  const pool = new Pool({ wasm: fakeWasm, size: 1, ...FAST });
  await pool.ready;
  let studyDone = false;
  const study = pool.study({ games: 60 }).then((r) => { studyDone = true; return r; });
  await sleep(5);
  await within(pool.decide({ config: {}, moves: [], player: 2, tactic: 'mg', seed: 1 }), 2000, 'the decision');
  assert.equal(studyDone, false, 'the decision did not wait for the whole study');
  assert.equal((await study).length, 60);
  pool.destroy();
});

test('a task silent for longer than the watchdog, every time, gets longer on each attempt; a hang still fails', async () => {
  // One long call with no beat inside (a game of non-search tactics): 3 watchdogs long.
  const LONG = 3 * FAST.watchdogMs;
  fresh({
    onGames: (w, msg) => {
      setTimeout(() => w.send({ type: 'result', id: msg.id, results: [{ index: msg.from, by: w.name }] }), LONG);
      return true;
    },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 1, ...FAST });
  await pool.ready;
  const results = await within(pool.study({ games: 1 }), 20 * FAST.watchdogMs, 'the long game');
  assert.deepEqual(indices(results), [0]);
  assert.equal(pool.replaced, 1, 'one attempt was cut short, the next had time');
  pool.destroy();

  fresh({ onGames: (w) => { w.deaf = true; return true; } });
  const hung = new Pool({ wasm: fakeWasm, size: 1, ...FAST, watchdogMs: 40 });
  await hung.ready;
  await assert.rejects(within(hung.study({ games: 1 }), 30_000, 'the hung game'), /died 3 times .*silent/);
  hung.destroy();
});

test('each worker gets its share of the page\'s memory from the core, and the pool size its bounds', async () => {
  fresh();
  const pool = new Pool({ wasm: fakeWasm, size: 4 });
  await pool.ready;
  const inits = FakeWorker.all.map((w) => w.received.find((m) => m.type === 'init'));
  assert.deepEqual(inits.map((m) => m.treeMemoryMb), [128, 128, 128, 128], '1024 MiB over 4 workers of 2 trees');
  assert.equal(pool.memory().bytes, 4 << 20, 'the workers\' memory as they said it');
  pool.destroy();
  fresh();
  const big = new Pool({ wasm: fakeWasm, size: 100 });
  assert.equal(big.size, 64, 'the core\'s most workers');
  big.destroy();
});

test('reclaim replaces the idle workers that grew and hold nothing of others; a busy one once its task ends', async () => {
  const grown = new Set();
  const busy = [];
  fresh({
    // Worker 1 grew, worker 2 grew but still holds another owner's search, worker 0 is small.
    memory: (w) => (grown.has(w) ? 900 << 20 : 1 << 20),
    holding: (w) => (w === FakeWorker.all[2] ? 1 : 0),
    onGames: (w, msg) => { busy.push({ w, msg }); return true; },
  });
  const pool = new Pool({ wasm: fakeWasm, size: 4 });
  await pool.ready;
  const [w0, w1, w2, w3] = FakeWorker.all;
  grown.add(w1).add(w2).add(w3);
  // Worker 3 is busy with a game when the reclaim comes.
  const game = pool.run({ type: 'games', study: {}, from: 0, to: 1 }, { prefer: 3 });
  await until(() => busy.length === 1, 1000, 'the game started');
  const done = pool.reclaim(['me']);
  await until(() => w1.terminated, 1000, 'the grown idle worker replaced');
  assert.equal(w0.terminated, false, 'a small worker stays');
  assert.equal(w2.terminated, false, 'a worker that holds another owner\'s search stays');
  assert.equal(w3.terminated, false, 'a busy worker finishes first');
  assert.deepEqual(w1.received.filter((m) => m.type === 'reclaim').map((m) => m.owners), [['me']]);
  w3.send({ type: 'result', id: busy[0].msg.id, results: [] });
  await game;
  await within(done, 1000, 'every worker answered');
  assert.equal(w3.terminated, true, 'the busy one is replaced once its task ended');
  assert.equal(pool.recycled, 2);
  assert.equal(pool.replaced, 0, 'not deaths');
  await until(() => pool.alive() === 4, 1000, 'the fresh workers are up');
  assert.equal(pool.memory().bytes, 3 * (1 << 20) + (900 << 20), 'the memory went back (worker 2 keeps its own)');
  pool.destroy();
});
