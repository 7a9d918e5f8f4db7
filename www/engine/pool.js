// @ts-check
// The page's pool of module Web Workers (www/engine/worker.js), one wasm instance each.
//
// Searches are root-parallel: every worker searches the same position from its own
// seed and the page merges the root statistics (wasm `mergeReports`) and picks the
// final move (`chooseMove`). Studies are cut into slices of games handed to whichever
// worker is free. A worker that throws, traps or is terminated is replaced and the
// task it held is queued again at the front, so nothing is lost; results do not
// depend on which worker ran what (game seeds derive from the study seed and index).
// Workers can also die without a word (closed, terminated from outside) or hang: a
// watchdog replaces any worker silent for `watchdogMs` (busy workers beat, idle ones
// are pinged). A cancelled task is rejected at once and, if its worker cannot stop
// (one long wasm call), that worker is replaced after `cancelGraceMs`.
// Memory: the page has one ceiling for all its search trees, from the core
// (`poolLimits`): each worker's instance gets its share. Wasm memory never shrinks, so
// when a page gives its searches back (`reclaim`, on a reset) a worker that grew more
// than the core's `keepMemoryMb` beyond a fresh one, and holds nothing of anyone else,
// is replaced by a fresh one.

import { mixSeed, Cancelled } from './protocol.js';
import { decide, study } from './tasks.js';

export { mixSeed, Cancelled };

const MAX_ATTEMPTS = 3;
/** How much longer a task may stay silent on each attempt after one the watchdog
 * ended: a dead worker is found as fast as ever, a call that is merely long (say 40 s)
 * gets there on a later attempt. */
const SILENCE_GROWTH = 8;
/** Items per message when a long list is streamed to a worker (`summarize`): copying
 * one message blocks the main thread, so each stays a few milliseconds. */
const STREAM_CHUNK = 4000;

/** A macrotask: lets the page run between two chunks of a stream. */
const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

/** Watchdog timings (ms), each overridable by the constructor's option of that name. */
export const POOL_DEFAULTS = Object.freeze({
  /** How often a busy worker beats (sent to the workers). */
  heartbeatMs: 250,
  /** A worker silent this long (no beat, progress, reply or pong) is dead or hung. */
  watchdogMs: 5000,
  /** An idle worker silent this long is pinged. */
  pingMs: 1000,
  /** A cancelled task still running this long after the cancel has its worker
   * terminated: a worker inside one long wasm call cannot see the cancel. */
  cancelGraceMs: 300,
  /** A worker not ready this long after it was started did not start. */
  startMs: 60_000,
});

/**
 * Options of one request.
 * @typedef {object} RunOptions
 * @property {string} [group] cancelled together by `cancel(group)`
 * @property {number} [prefer] the slot to run on (a reused tree is found again there)
 * @property {(progress: any) => void} [onProgress]
 * @property {() => void} [onRestart] the request starts again on another worker
 * @property {unknown[]} [stream] a long list sent after the request, in parts
 * @property {boolean} [urgent] someone waits for it: before the queued study slices
 * @property {(slot: Slot, msg: any) => void} [settled] see Task
 */
/**
 * A request in the queue or on a worker.
 * @typedef {object} Task
 * @property {Record<string, unknown>} msg
 * @property {string | undefined} group
 * @property {number | undefined} prefer
 * @property {((progress: any) => void) | undefined} onProgress
 * @property {(() => void) | undefined} onRestart
 * @property {unknown[] | undefined} stream
 * @property {(value: any) => void} resolve
 * @property {(reason: unknown) => void} reject
 * @property {number} attempts
 * @property {number} [id]
 * @property {boolean} [cancelled]
 * @property {number} [silenceMs] how long it may stay silent on this attempt
 * @property {(slot: Slot, msg: any) => void} [settled] called with its result on the
 *   worker that gave it, before that worker is handed anything else
 */
/**
 * One worker's place in the pool (a dead worker is replaced in its slot). `memory`: the
 * bytes of its wasm memory as it last said; `freshMemory`: as it said when it started.
 * @typedef {{ index: number, worker: Worker | null, ready: boolean, task: Task | null, heard: number, pinged: boolean, spoke?: boolean, memory?: number, freshMemory?: number }} Slot
 */

export class Pool extends EventTarget {
  /** The watchdog's interval, or undefined once destroyed. */
  /** @type {ReturnType<typeof setInterval> | undefined} */
  #watchTimer = undefined;
  /** When the watchdog last ran (performance.now()). */
  #lastWatch = 0;
  /** One-shot timers (cancel graces), cleared by destroy(). */
  #timers = new Set();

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
   * @param {number} [o.heartbeatMs] see POOL_DEFAULTS, like the four below
   * @param {number} [o.watchdogMs]
   * @param {number} [o.pingMs]
   * @param {number} [o.cancelGraceMs]
   * @param {number} [o.startMs]
   */
  constructor({ wasm, size, workerUrl, module, wasmUrl, wasmModule, onChange, testHooks = false, ...timing } = /** @type {any} */ ({})) {
    super();
    this.testHooks = testHooks === true;
    this.wasm = wasm;
    this.wasmModule = wasmModule;
    /** The core's bounds for this pool: its size, each tree's share of the page's
     * memory, what a worker may keep (see `poolLimits`). */
    this.limits = wasm.poolLimits(Math.max(1, Math.round(Number(size ?? globalThis.navigator?.hardwareConcurrency) || 2)));
    this.size = this.limits.workers;
    this.workerUrl = workerUrl ?? new URL('./worker.js', import.meta.url);
    this.module = module ?? new URL('../pkg/smcts_dogfight.js', import.meta.url).href;
    this.wasmUrl = wasmUrl;
    /** The watchdog timings in use (POOL_DEFAULTS, overridden by the options given). */
    this.timing = { ...POOL_DEFAULTS };
    for (const k of Object.keys(POOL_DEFAULTS)) {
      const v = timing[k];
      if (Number.isFinite(v) && v > 0) this.timing[k] = v;
    }
    this.onChange = (pool) => {
      onChange?.(pool);
      this.dispatchEvent(new Event('change'));
    };
    /** How many workers were replaced after a death. */
    this.replaced = 0;
    /** How many workers were replaced to give their memory back (not deaths). */
    this.recycled = 0;
    /** The last death: `{ index, why }` (for the status line and tests), or null. */
    this.lastDeath = null;
    /** @type {Task[]} */
    this.queue = [];
    this.nextId = 1;
    this.destroyed = false;
    /** @type {Slot[]} */
    this.slots = Array.from({ length: this.size }, (_, index) => ({ index, worker: null, ready: false, task: null, heard: 0, pinged: false }));
    this.ready = Promise.all(this.slots.map((s) => this.#spawn(s)));
    const { watchdogMs, pingMs } = this.timing;
    this.tickMs = Math.max(10, Math.min(pingMs, watchdogMs / 4));
    this.#lastWatch = performance.now();
    this.#watchTimer = setInterval(() => this.#watch(), this.tickMs);
  }

  /** Live workers (started and not dead). */
  alive() {
    return this.slots.filter((s) => s.worker && s.ready).length;
  }

  /** The workers' wasm memory as they last said: `{ bytes, workers }`, `bytes` the
   * total and `workers` each live worker's (0 for a slot without one). */
  memory() {
    const workers = this.slots.map((s) => (s.worker && s.ready ? s.memory ?? 0 : 0));
    return { bytes: workers.reduce((a, b) => a + b, 0), workers };
  }

  /**
   * Gives back the memory of `owners`' searches (the owners of decisions and steps, e.g.
   * a session's groups): every worker frees what they keep there and, if it then holds
   * nothing of anyone else and has grown more than the core's `keepMemoryMb` beyond a
   * fresh instance, is replaced by a fresh one, the only way to shrink wasm memory. A
   * busy worker does so once its task ends. Resolves when every worker has answered.
   * @param {string[]} owners
   */
  reclaim(owners) {
    const keep = this.limits.keepMemoryMb * 2 ** 20;
    return Promise.allSettled(this.slots.map((_, i) => this.#run({ type: 'reclaim', owners }, {
      prefer: i,
      settled: (slot, msg) => {
        const grown = (slot.memory ?? 0) - (slot.freshMemory ?? 0);
        if (msg.holding === 0 && grown > keep) this.#recycle(slot);
      },
    }))).then(() => {});
  }

  /**
   * Sets off a fault in worker `i` (see worker.js's TEST_HOOKS): `crash` (an uncaught
   * error), `close` (the worker ends itself silently), `hang` (a busy loop that never
   * yields), `grow-memory` (memory full: the next request's allocation traps). Throws unless the pool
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

  /** Terminates every worker, rejects what is pending and stops every timer. */
  destroy() {
    this.destroyed = true;
    clearInterval(this.#watchTimer);
    this.#watchTimer = undefined;
    for (const id of this.#timers) clearTimeout(id);
    this.#timers.clear();
    for (const s of this.slots) {
      s.worker?.terminate();
      s.worker = null;
      if (s.task && !s.task.cancelled) s.task.reject(new Cancelled());
      s.task = null;
    }
    for (const t of this.queue) t.reject(new Cancelled());
    this.queue = [];
  }

  /** A one-shot timer that destroy() clears. */
  #later(fn, ms) {
    const id = setTimeout(() => {
      this.#timers.delete(id);
      fn();
    }, ms);
    this.#timers.add(id);
  }

  /** The watchdog: a worker silent for longer than `watchdogMs` (no beat, no progress,
   * no reply, no pong) is dead or hung, whether busy or idle, and is replaced; idle
   * workers are pinged so that they have something to say. */
  #watch() {
    if (this.destroyed) return;
    const now = performance.now();
    const { watchdogMs, pingMs, startMs } = this.timing;
    // A main thread that was itself stalled (a long task, a throttled background tab)
    // has not read what the workers sent meanwhile: their silence proves nothing yet.
    const stalled = now - this.#lastWatch > 2 * this.tickMs + 100;
    this.#lastWatch = now;
    for (const slot of this.slots) {
      if (!slot.worker) continue;
      if (stalled) {
        slot.heard = now;
        continue;
      }
      const silent = now - slot.heard;
      if (!slot.ready) {
        if (silent > startMs) this.#died(slot, `did not start within ${startMs} ms`);
      } else if (silent > (slot.task?.silenceMs ?? watchdogMs)) {
        // The same silence on the next attempt is more likely a long call than a hang
        // (inside one game of non-search tactics nothing beats): give it longer.
        if (slot.task) slot.task.silenceMs = SILENCE_GROWTH * (slot.task.silenceMs ?? watchdogMs);
        this.#died(slot, `silent for ${Math.round(silent)} ms`);
      } else if (!slot.task && silent >= pingMs && !slot.pinged) {
        slot.pinged = true;
        slot.worker.postMessage({ type: 'ping', id: this.nextId++ });
      }
    }
  }

  /** A module worker from `workerUrl`, or a classic worker from a same-origin blob
   * that imports worker.js (the files then need CORS) where a module worker would be
   * refused: worker.js on another origin than the page (a widget hot-linked from a
   * CDN; no browser runs a cross-origin worker script), or the page's origin opaque (a
   * sandboxed iframe without allow-same-origin, where Chromium also refuses module
   * workers from blobs). Both are known before trying, so neither browser logs a
   * refusal. Anything else that refuses a module worker is caught when it happens:
   * Chromium throws at once, Firefox reports it later as an error event, which
   * `#spawn` answers by calling this again with `blob` set. Messages that arrive
   * before worker.js has loaded are kept and handed to it. */
  #newWorker(slot, blob = false) {
    const name = `dogfight-${slot.index}`;
    if (!blob && !this.#foreignScript()) {
      try {
        return { worker: new Worker(this.workerUrl, { type: 'module', name }), blob: false };
      } catch (err) {
        if (err?.name !== 'SecurityError') throw err;
      }
    }
    const href = new URL(this.workerUrl, globalThis.location?.href).href;
    const boot = new Blob([
      'const early = []; self.onmessage = (e) => early.push(e);\n'
      + `import(${JSON.stringify(href)}).then(() => { for (const e of early) self.onmessage(e); });\n`,
    ], { type: 'text/javascript' });
    /** Whether this pool starts its workers from blobs (for the status and tests). */
    this.blobWorkers = true;
    return { worker: new Worker(URL.createObjectURL(boot), { name }), blob: true };
  }

  /** True when the worker script's origin is not the page's (`self.origin`, which is
   * "null" in an opaque origin): a module worker from it would be refused. */
  #foreignScript() {
    const here = globalThis.location?.href;
    const origin = globalThis.origin;
    if (!here || typeof origin !== 'string') return false;
    return new URL(this.workerUrl, here).origin !== origin;
  }

  #spawn(slot) {
    const { worker, blob } = this.#newWorker(slot, this.blobWorkers === true);
    slot.worker = worker;
    slot.ready = false;
    slot.heard = performance.now();
    slot.pinged = false;
    slot.spoke = false;
    return new Promise((resolve, reject) => {
      const id = this.nextId++;
      slot.initId = id;
      slot.rejectStart = reject;
      worker.onmessage = (ev) => this.#message(slot, worker, ev.data, resolve);
      worker.onerror = (ev) => {
        // Handled here: replacing the worker is the answer, not a console error.
        ev.preventDefault();
        if (slot.worker !== worker) return;
        // A module worker that fails before its first word was refused after the
        // fact (Firefox's way): every slot starts from a blob from now on, and this
        // refusal is no failure. A blob worker that fails too is a real failure.
        if (!blob && !slot.ready && !slot.spoke) {
          this.blobWorkers = true;
          worker.terminate();
          slot.worker = null;
          this.#spawn(slot).then(resolve, reject);
          return;
        }
        this.#died(slot, ev.message || 'error');
      };
      worker.onmessageerror = () => {
        if (slot.worker === worker) this.#died(slot, 'message error');
      };
      const { heartbeatMs } = this.timing;
      const { treeMemoryMb } = this.limits;
      worker.postMessage({ type: 'init', id, module: this.module, wasmUrl: this.wasmUrl, wasmModule: this.wasmModule, testHooks: this.testHooks, heartbeatMs, treeMemoryMb });
    });
  }

  #message(slot, worker, msg, resolveReady) {
    if (slot.worker !== worker) return; // a reply from a worker already replaced
    slot.spoke = true;
    slot.heard = performance.now();
    slot.pinged = false;
    if (Number.isFinite(msg.memory)) slot.memory = msg.memory;
    if (msg.type === 'ready' && msg.id === slot.initId) {
      slot.freshMemory = slot.memory;
      slot.ready = true;
      slot.failures = 0;
      resolveReady();
      this.onChange(this);
      this.#pump();
      return;
    }
    if (msg.type === 'error' && msg.id === slot.initId && !slot.ready) {
      this.#died(slot, msg.message);
      return;
    }
    if (msg.type === 'fatal') {
      // The instance trapped (maybe while idle, freeing something): replace it, and
      // redo what it held.
      this.#died(slot, msg.message);
      return;
    }
    if (msg.type === 'pong' || msg.type === 'beat') return;
    const task = slot.task;
    if (!task || task.id !== msg.id) return;
    if (msg.type === 'progress') {
      if (!task.cancelled) task.onProgress?.(msg);
      return;
    }
    if (msg.type === 'error' && msg.fatal) {
      // The instance trapped: redo the task on a fresh one.
      this.#died(slot, msg.message);
      return;
    }
    slot.task = null;
    // A cancelled task was rejected when it was cancelled: its end only frees the slot.
    if (!task.cancelled) {
      if (msg.type === 'result') {
        task.settled?.(slot, msg);
        task.resolve(msg);
      } else if (msg.type === 'error') task.reject(msg.cancelled ? new Cancelled() : new Error(msg.message));
    }
    this.#pump();
  }

  /** Replaces an idle worker by a fresh one to give its memory back (not a death: its
   * task, if it had one, is not redone, and it does not count as replaced). */
  #recycle(slot) {
    if (this.destroyed || !slot.worker || slot.task) return;
    slot.worker.terminate();
    slot.worker = null;
    slot.ready = false;
    this.recycled += 1;
    this.#spawn(slot).catch(() => {});
    this.onChange(this);
  }

  #died(slot, why) {
    if (this.destroyed || !slot.worker) return;
    const wasReady = slot.ready;
    slot.worker.terminate();
    slot.worker = null;
    slot.ready = false;
    if (!wasReady) slot.rejectStart?.(new Error(`worker ${slot.index} failed to start: ${why}`));
    const task = slot.task;
    slot.task = null;
    if (task && !task.cancelled) {
      task.attempts += 1;
      task.onRestart?.();
      if (task.attempts >= MAX_ATTEMPTS) task.reject(new Error(`a worker died ${task.attempts} times on this task (${why})`));
      else this.queue.unshift(task);
    }
    this.replaced += 1;
    this.lastDeath = { index: slot.index, why };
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
      // The silence of an idle worker does not count against its new task.
      slot.heard = performance.now();
      slot.worker?.postMessage({ ...task.msg, id: task.id });
      if (task.stream) this.#stream(slot, task);
    }
  }

  /** Sends a task's `stream` (a long list) after its request, in chunks with the page's
   * own tasks in between; stops if the task ends, is cancelled or its worker goes. */
  async #stream(slot, task) {
    const { worker } = slot;
    const items = task.stream;
    for (let k = 0; k < items.length; k += STREAM_CHUNK) {
      if (k > 0) await nextTask();
      if (this.destroyed || task.cancelled || slot.task !== task || slot.worker !== worker) return;
      worker.postMessage({ type: 'part', id: task.id, items: items.slice(k, k + STREAM_CHUNK) });
    }
  }

  /** Runs one request on a worker: resolves with its `result` message. `stream`: a
   * list sent after the request in `part` messages (see #stream). `urgent`: someone is
   * waiting for it (a decision, a replay), so it goes before the queued slices of a
   * study. */
  /**
   * @param {Record<string, unknown>} msg
   * @param {RunOptions} [opts]
   * @returns {Promise<any>}
   */
  #run(msg, { group, prefer, onProgress, onRestart, stream, urgent = false, settled } = {}) {
    return new Promise((resolve, reject) => {
      if (this.broken) {
        reject(new Error(this.broken));
        return;
      }
      const task = { msg, group, prefer, onProgress, onRestart, stream, settled, resolve, reject, attempts: 0 };
      if (urgent) this.queue.unshift(task);
      else this.queue.push(task);
      this.#pump();
    });
  }

  /** Runs one raw request (`{ type, ... }`, see worker.js) on the first free worker. */
  /**
   * @param {Record<string, unknown>} msg
   * @param {RunOptions} [opts]
   */
  run(msg, opts) {
    return this.#run(msg, opts);
  }

  /** A study's summary (wasm `summarize`) computed in a worker: for 100,000 games it
   * takes the best part of a second, which would freeze the page. The results are
   * streamed to the worker in chunks, so that no single copy blocks the page either. */
  /**
   * @param {import('../pkg/smcts_dogfight.js').GameResult[]} results
   * @param {{ group?: string }} [opts]
   * @returns {Promise<import('../pkg/smcts_dogfight.js').Summary>}
   */
  async summarize(results, { group } = {}) {
    const r = await this.#run({ type: 'summarize', count: results.length }, { group, stream: results });
    return r.summary;
  }

  /** The full trajectory of one study game, replayed in a worker (`replayGame`). */
  /**
   * @param {import('../pkg/smcts_dogfight.js').StudyConfig} study
   * @param {number} index
   * @param {{ group?: string }} [opts]
   * @returns {Promise<import('../pkg/smcts_dogfight.js').GameReplay>}
   */
  async replay(study, index, { group = 'replay' } = {}) {
    return (await this.#run({ type: 'replay', study, index }, { group, urgent: true })).replay;
  }

  /** Cancels every queued or running task of `group`: each is rejected with Cancelled at
   * once; a running one is told to stop, and if it is still running `cancelGraceMs`
   * later (inside one long wasm call, where no message is read) its worker is
   * terminated and replaced. A cancelled task is never redone. */
  cancel(group) {
    this.queue = this.queue.filter((t) => {
      if (t.group !== group) return true;
      t.reject(new Cancelled());
      return false;
    });
    for (const slot of this.slots) {
      const task = slot.task;
      if (!task || task.group !== group || task.cancelled) continue;
      task.cancelled = true;
      task.reject(new Cancelled());
      slot.worker?.postMessage({ type: 'cancel', target: task.id });
      this.#later(() => {
        if (slot.task === task) this.#died(slot, 'still running after it was cancelled');
      }, this.timing.cancelGraceMs);
    }
  }



  /**
   * The detail of one node of the tree shown for `player`'s last decision (each of its
   * `workers` keeps its search until the side's next decision): `path` the joint
   * actions from the root, `config` and `moves` the decision's position. The workers
   * that expanded the node are asked and their details merged (wasm mergeNodeDetails
   * under `tactic`'s policy); the detail's `workers` says how many had it.
   * @param {{ owner?: string, config: unknown, moves: unknown, player: 1 | 2, path: Array<[number, number]>, workers?: number, tactic?: string }} req
   * @returns {Promise<unknown>}
   */
  async nodeDetail({ workers = 1, tactic, ...req }, { group } = /** @type {{ group?: string }} */ ({})) {
    const n = Math.max(1, Math.min(this.size, workers));
    const asked = await Promise.allSettled(Array.from({ length: n }, (_, i) => this.#run({ type: 'node', ...req }, { group, urgent: true, prefer: i })));
    const details = asked.flatMap((r) => (r.status === 'fulfilled' ? [r.value.detail] : []));
    if (!details.length) throw /** @type {PromiseRejectedResult} */ (asked[0]).reason;
    const detail = details.length > 1 ? this.wasm.mergeNodeDetails(details, tactic) : details[0];
    return { ...detail, workers: details.length };
  }

  /**
   * One more iteration of `player`'s step search (the step mode: `Search.iterateTraced`
   * in the first worker, which keeps the search between clicks): `done` is the number
   * of iterations already seen. Resolves with `{ trace, tree, report }`. A worker that
   * died is replaced and the request redone: the new worker rebuilds the search from
   * the same seed to `done` iterations first, so the iteration is the same.
   * @param {{ owner?: string, config: unknown, moves: unknown, player: 1 | 2, tactic: string, seed: number, done: number }} req
   *   (`owner`: whose search it is, e.g. a session's group, when several share the pool)
   * @param {{ group?: string }} [opts]
   * @returns {Promise<{ trace: import('../pkg/smcts_dogfight.js').IterationTrace, tree: import('../pkg/smcts_dogfight.js').TreeSnapshot | undefined, report: import('../pkg/smcts_dogfight.js').SearchReport }>}
   */
  async step(req, { group } = {}) {
    const r = await this.#run({ type: 'step', ...req }, { group, urgent: true, prefer: 0 });
    return { trace: r.trace, tree: r.tree, report: r.report };
  }

  /**
   * Frees `owner`'s step search of `player` in the first worker (nothing to wait for).
   * @param {1 | 2} player
   * @param {string} [owner]
   */
  stepEnd(player, owner) {
    return this.#run({ type: 'step-end', player, owner }, { prefer: 0 }).then(() => {}, () => {});
  }

  /**
   * A root-parallel decision over the workers (tasks.js `decide`).
   * @param {Parameters<typeof decide>[1]} req
   * @param {Parameters<typeof decide>[2]} [opts]
   */
  decide(req, opts) {
    return decide(this, req, opts);
  }

  /**
   * A Monte Carlo study across the pool (tasks.js `study`): every game's result in
   * index order.
   * @param {Parameters<typeof study>[1]} config
   * @param {Parameters<typeof study>[2]} [opts]
   */
  study(config, opts) {
    return study(this, config, opts);
  }
}
