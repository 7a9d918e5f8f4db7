// The page's pool of module Web Workers (www/worker.js), one wasm instance each.
//
// Searches are root-parallel: every worker searches the same position from its own
// seed and the page merges the root statistics (wasm `mergeReports`) and picks the
// final move (`chooseMove`). Studies are cut into slices of games handed to whichever
// worker is free. A worker that throws, traps or is terminated is replaced and the
// task it held is queued again at the front, so nothing is lost; results do not
// depend on which worker ran what (game seeds derive from the study seed and index).

/** A 32-bit mix of a few integers: decorrelated seeds for workers and decisions. */
export function mixSeed(...parts) {
  let h = 0x9e3779b9;
  for (const p of parts) {
    let x = Math.floor(Math.abs(Number(p) || 0));
    // fold in the high bits of numbers above 2^32 too
    for (const word of [x % 0x100000000, Math.floor(x / 0x100000000)]) {
      h = Math.imul(h ^ word, 0x85ebca6b);
      h ^= h >>> 13;
      h = Math.imul(h, 0xc2b2ae35);
      h ^= h >>> 16;
    }
  }
  return h >>> 0;
}

/** An error that means the work was cancelled, not that it failed. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
    this.cancelled = true;
  }
}

const MAX_ATTEMPTS = 3;

export class Pool extends EventTarget {
  /**
   * @param {object} o
   * @param {object} o.wasm the page's initialised wasm module (for merging reports)
   * @param {number} [o.size] workers (default: navigator.hardwareConcurrency)
   * @param {URL|string} [o.workerUrl] the worker script
   * @param {string} [o.module] the wasm glue module's URL, as the worker imports it
   * @param {string} [o.wasmUrl] the .wasm URL (default: next to the glue module)
   * @param {WebAssembly.Module} [o.wasmModule] the compiled module, sent to every worker
   *   so that the page compiles the wasm once
   * @param {(pool: Pool) => void} [o.onChange] called when workers start, die or are
   *   replaced (also dispatched as a `change` event)
   * @param {boolean} [o.testHooks] lets `testHook` fault the workers on purpose (tests only)
   */
  constructor({ wasm, size, workerUrl, module, wasmUrl, wasmModule, onChange, testHooks = false } = {}) {
    super();
    this.testHooks = testHooks === true;
    this.wasm = wasm;
    this.wasmModule = wasmModule;
    this.size = Math.max(1, Math.min(64, size ?? (globalThis.navigator?.hardwareConcurrency || 2)));
    this.workerUrl = workerUrl ?? new URL('./worker.js', import.meta.url);
    this.module = module ?? new URL('./pkg/smcts_dogfight.js', import.meta.url).href;
    this.wasmUrl = wasmUrl;
    this.onChange = (pool) => {
      onChange?.(pool);
      this.dispatchEvent(new Event('change'));
    };
    /** How many workers were replaced after a death. */
    this.replaced = 0;
    this.queue = [];
    this.nextId = 1;
    this.destroyed = false;
    this.slots = Array.from({ length: this.size }, (_, index) => ({ index, worker: null, ready: false, task: null }));
    this.ready = Promise.all(this.slots.map((s) => this.#spawn(s)));
  }

  /** Live workers (started and not dead). */
  alive() {
    return this.slots.filter((s) => s.worker && s.ready).length;
  }

  /**
   * Sets off a fault in worker `i` (see worker.js's TEST_HOOKS): `crash` (an uncaught
   * error), `close` (the worker ends itself silently), `hang` (a busy loop that never
   * yields), `grow-memory` (the next large allocation traps). Throws unless the pool
   * was created with `testHooks: true`.
   */
  testHook(i, hook) {
    if (!this.testHooks) throw new Error('this pool was not created with testHooks');
    this.slots[i % this.size].worker?.postMessage({ type: 'test-hook', hook });
  }

  /** Makes worker `i` throw an uncaught error (as a real fault would); tests only. */
  crash(i) {
    this.testHook(i, 'crash');
  }

  /** Terminates worker `i` abruptly, as if it had died; it is replaced. */
  kill(i) {
    this.#died(this.slots[i % this.size], 'killed');
  }

  /** Terminates every worker and rejects what is pending. */
  destroy() {
    this.destroyed = true;
    for (const s of this.slots) {
      s.worker?.terminate();
      s.worker = null;
      if (s.task) s.task.reject(new Cancelled());
      s.task = null;
    }
    for (const t of this.queue) t.reject(new Cancelled());
    this.queue = [];
  }

  /** A module worker from `workerUrl`, or, where the page's origin is opaque (a
   * sandboxed iframe without allow-same-origin, where only same-origin worker URLs are
   * allowed and Chromium refuses module workers from blobs), a classic worker from a
   * same-origin blob that imports worker.js (the files then need CORS). Messages that
   * arrive before worker.js has loaded are kept and handed to it. */
  #newWorker(slot) {
    const name = `dogfight-${slot.index}`;
    try {
      return new Worker(this.workerUrl, { type: 'module', name });
    } catch (err) {
      if (err?.name !== 'SecurityError') throw err;
      const href = new URL(this.workerUrl, globalThis.location?.href).href;
      const boot = new Blob([
        'const early = []; self.onmessage = (e) => early.push(e);\n'
        + `import(${JSON.stringify(href)}).then(() => { for (const e of early) self.onmessage(e); });\n`,
      ], { type: 'text/javascript' });
      return new Worker(URL.createObjectURL(boot), { name });
    }
  }

  #spawn(slot) {
    const worker = this.#newWorker(slot);
    slot.worker = worker;
    slot.ready = false;
    return new Promise((resolve, reject) => {
      const id = this.nextId++;
      slot.initId = id;
      worker.onmessage = (ev) => this.#message(slot, worker, ev.data, resolve);
      worker.onerror = (ev) => {
        // Handled here: replacing the worker is the answer, not a console error.
        ev.preventDefault();
        if (!slot.ready) reject(new Error(`worker ${slot.index} failed to start: ${ev.message ?? 'error'}`));
        this.#died(slot, ev.message ?? 'error');
      };
      worker.onmessageerror = () => this.#died(slot, 'message error');
      worker.postMessage({ type: 'init', id, module: this.module, wasmUrl: this.wasmUrl, wasmModule: this.wasmModule, testHooks: this.testHooks });
    });
  }

  #message(slot, worker, msg, resolveReady) {
    if (slot.worker !== worker) return; // a reply from a worker already replaced
    if (msg.type === 'ready' && msg.id === slot.initId) {
      slot.ready = true;
      slot.failures = 0;
      resolveReady();
      this.onChange(this);
      this.#pump();
      return;
    }
    const task = slot.task;
    if (!task || task.id !== msg.id) return;
    if (msg.type === 'progress') {
      task.onProgress?.(msg);
      return;
    }
    slot.task = null;
    if (msg.type === 'result') task.resolve(msg);
    else if (msg.type === 'error') {
      if (msg.cancelled) task.reject(new Cancelled());
      else if (msg.fatal) {
        // The instance trapped: redo the task on a fresh one.
        slot.task = task;
        this.#died(slot, msg.message);
        return;
      } else task.reject(new Error(msg.message));
    }
    this.#pump();
  }

  #died(slot, why) {
    if (this.destroyed) return;
    const wasReady = slot.ready;
    slot.worker?.terminate();
    slot.worker = null;
    slot.ready = false;
    const task = slot.task;
    slot.task = null;
    if (task) {
      task.attempts += 1;
      task.onRestart?.();
      if (task.attempts >= MAX_ATTEMPTS) task.reject(new Error(`a worker died ${task.attempts} times on this task (${why})`));
      else this.queue.unshift(task);
    }
    this.replaced += 1;
    this.onChange(this);
    // A worker that cannot even start (missing script or wasm) is not retried forever.
    slot.failures = wasReady ? 0 : (slot.failures ?? 0) + 1;
    if (slot.failures >= MAX_ATTEMPTS) {
      this.broken = `worker ${slot.index} cannot start: ${why}`;
      for (const t of this.queue.splice(0)) t.reject(new Error(this.broken));
      return;
    }
    this.#spawn(slot).catch(() => {});
  }

  #pump() {
    for (const slot of this.slots) {
      if (!slot.ready || slot.task || !this.queue.length) continue;
      const k = this.queue.findIndex((t) => t.prefer === undefined || t.prefer === slot.index);
      if (k < 0) continue;
      const [task] = this.queue.splice(k, 1);
      task.id = this.nextId++;
      slot.task = task;
      slot.worker.postMessage({ ...task.msg, id: task.id });
    }
  }

  /** Runs one request on a worker: resolves with its `result` message. */
  #run(msg, { group, prefer, onProgress, onRestart } = {}) {
    return new Promise((resolve, reject) => {
      if (this.broken) {
        reject(new Error(this.broken));
        return;
      }
      this.queue.push({ msg, group, prefer, onProgress, onRestart, resolve, reject, attempts: 0 });
      this.#pump();
    });
  }

  /** Runs one raw request (`{ type, ... }`, see worker.js) on the first free worker. */
  run(msg, opts) {
    return this.#run(msg, opts);
  }

  /** The full trajectory of one study game, replayed in a worker (`replayGame`). */
  async replay(study, index) {
    return (await this.#run({ type: 'replay', study, index }, { group: 'replay' })).replay;
  }

  /** Cancels every queued or running task of `group`. */
  cancel(group) {
    this.queue = this.queue.filter((t) => {
      if (t.group !== group) return true;
      t.reject(new Cancelled());
      return false;
    });
    for (const s of this.slots) {
      if (s.task && s.task.group === group) s.worker?.postMessage({ type: 'cancel', target: s.task.id });
    }
  }

  /**
   * One decision. `req`: `{ config, moves, player, tactic, seed, workers? }` (moves =
   * the joint maneuvers flown so far). A search tactic runs on `workers` workers (all
   * by default) from seeds derived from `seed`, and their reports are merged.
   * Resolves with `{ action, report, elapsedMs, workers }`.
   */
  async decide(req, { onProgress, group } = {}) {
    const t0 = performance.now();
    const name = this.wasm.checkTactic(req.tactic);
    const base = { type: 'decide', config: req.config, moves: req.moves, player: req.player, tactic: req.tactic };
    if (!name.startsWith('smcts')) {
      const r = await this.#run({ ...base, seed: req.seed }, { group });
      return { ...r.decision, elapsedMs: performance.now() - t0, workers: 1 };
    }
    const n = Math.max(1, Math.min(this.size, req.workers ?? this.size));
    const seen = new Array(n).fill(0);
    const parts = await Promise.all(Array.from({ length: n }, (_, i) => this.#run(
      { ...base, seed: mixSeed(req.seed, i) },
      {
        group,
        prefer: i, // the same worker each time, so that a reused tree is found again
        onProgress: (p) => {
          seen[i] = p.iterations;
          onProgress?.({ iterations: seen.reduce((a, b) => a + b, 0) });
        },
        onRestart: () => { seen[i] = 0; },
      },
    )));
    const reports = parts.map((p) => p.report);
    const report = n > 1 ? this.wasm.mergeReports(reports, req.tactic) : reports[0];
    const action = this.wasm.chooseMove(report, req.player, req.tactic, mixSeed(req.seed, 0xfeed));
    return { action, report, elapsedMs: performance.now() - t0, workers: n };
  }

  /**
   * A Monte Carlo study across the pool: resolves with every game's result in index
   * order. `onProgress({ done, games })` after each game.
   */
  async study(config, { onProgress, group } = {}) {
    const games = config.games;
    const slice = Math.max(1, Math.min(5, Math.ceil(games / (this.size * 6))));
    const doneBy = new Map();
    const report = () => {
      let done = 0;
      for (const v of doneBy.values()) done += v;
      onProgress?.({ done, games });
    };
    const slices = [];
    for (let from = 0; from < games; from += slice) {
      const to = Math.min(games, from + slice);
      slices.push(this.#run({ type: 'games', study: config, from, to }, {
        group,
        onProgress: (p) => { doneBy.set(from, p.done); report(); },
        onRestart: () => { doneBy.set(from, 0); report(); },
      }).then((r) => { doneBy.set(from, to - from); report(); return r.results; }));
    }
    try {
      return (await Promise.all(slices)).flat();
    } catch (err) {
      this.cancel(group);
      throw err;
    }
  }
}
