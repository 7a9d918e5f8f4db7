// Stand-ins for the page's session tests: a clock the test drives, a pool that
// answers in-process (the real wasm for studies and replays, decisions as the test
// says), and the Node build of the wasm when it is built (`bash scripts/build-npm.sh`).

import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { Cancelled } from '../../www/engine/pool.js';

const PKG = fileURLToPath(new URL('../../pkg/node/smcts_dogfight.js', import.meta.url));

/** The Node build of the wasm, or null when pkg/node is not built. */
export function nodeWasm() {
  if (!existsSync(PKG)) return null;
  return createRequire(import.meta.url)(PKG);
}

/** Why a test that needs the wasm is skipped, or false. */
export const NEEDS_WASM = existsSync(PKG) ? false : 'pkg/node not built (bash scripts/build-npm.sh)';

/**
 * A clock that moves only when told: `tick(ms)` advances the time and runs the
 * animation frames that were pending (one frame each call); `advance(ms)` runs the
 * timeouts that fall due.
 */
export class FakeClock {
  t = 0;
  #next = 1;
  #frames = new Map();
  #timeouts = new Map();

  now() { return this.t; }

  frame(fn) {
    const id = this.#next++;
    this.#frames.set(id, fn);
    return id;
  }

  cancelFrame(id) { this.#frames.delete(id); }

  timeout(fn, ms) {
    const id = this.#next++;
    this.#timeouts.set(id, { fn, at: this.t + ms });
    return id;
  }

  cancelTimeout(id) { this.#timeouts.delete(id); }

  get pendingFrames() { return this.#frames.size; }

  get pendingTimeouts() { return this.#timeouts.size; }

  /** One animation frame, `ms` after the last. */
  tick(ms = 16) {
    this.t += ms;
    const due = [...this.#frames.values()];
    this.#frames.clear();
    for (const fn of due) fn(this.t);
  }

  /** Runs the timeouts due within `ms`, in time order. */
  advance(ms) {
    const until = this.t + ms;
    for (;;) {
      const due = [...this.#timeouts.entries()].filter(([, x]) => x.at <= until).sort((a, b) => a[1].at - b[1].at)[0];
      if (!due) break;
      this.#timeouts.delete(due[0]);
      this.t = due[1].at;
      due[1].fn();
    }
    this.t = until;
  }
}

/** Lets every queued promise reaction run. */
export const settle = () => new Promise((resolve) => setImmediate(resolve));

/**
 * A pool answering in-process. `decisions` are answered by `choose(req)` (default:
 * hold, no report) at once, or held until `release()` when `hold` is set; studies,
 * summaries and replays run the real wasm. `cancel(group)` rejects what is pending in
 * the group with Cancelled, as the real pool does.
 */
export class FakePool {
  size = 2;
  calls = [];
  cancelled = [];
  hold = false;
  #pending = [];

  constructor(wasm, { choose } = {}) {
    this.wasm = wasm;
    this.choose = choose ?? (() => ({ action: 'hold', report: null }));
  }

  #task(group, work) {
    return new Promise((resolve, reject) => {
      const task = { group, resolve, reject, work };
      if (this.hold) this.#pending.push(task);
      else Promise.resolve().then(() => this.#finish(task));
    });
  }

  #finish(task) {
    try {
      task.resolve(task.work());
    } catch (e) {
      task.reject(e);
    }
  }

  /** Answers the decisions held so far. */
  release() {
    const now = this.#pending;
    this.#pending = [];
    for (const t of now) this.#finish(t);
  }

  get held() { return this.#pending.length; }

  decide(req, { group } = {}) {
    this.calls.push({ type: 'decide', req, group });
    return this.#task(group, () => ({ ...this.choose(req), elapsedMs: 1, workers: 1 }));
  }

  /** A raw request; a `decide` runs the real search from the position, as a worker does. */
  run(msg, { group } = {}) {
    this.calls.push({ type: msg.type, req: msg, group });
    return this.#task(group, () => {
      if (msg.type !== 'decide') throw new Error(`FakePool.run: no ${msg.type}`);
      const e = new this.wasm.Engagement(msg.config);
      for (const [a1, a2] of msg.moves) e.step(a1, a2);
      const search = new this.wasm.Search(e, msg.player, msg.tactic, msg.seed);
      while (!search.run(1000).done);
      const report = search.report();
      search.free();
      e.free();
      return { report };
    });
  }

  /** One traced iteration of a step search, kept per player as a worker keeps it; a
   * search not at `done` iterations is rebuilt from the seed and run to it first. */
  step(req, { group } = {}) {
    this.calls.push({ type: 'step', req, group });
    return this.#task(group, () => {
      this.steps ??= new Map();
      const key = JSON.stringify([req.config, req.moves, req.tactic, req.seed]);
      let t = this.steps.get(req.player);
      if (!t || t.key !== key || t.done !== req.done) {
        t?.search.free();
        const e = new this.wasm.Engagement(req.config);
        for (const [a1, a2] of req.moves) e.step(a1, a2);
        t = { key, done: 0, search: new this.wasm.Search(e, req.player, req.tactic, req.seed) };
        e.free();
        while (t.done < req.done) t.done = t.search.iterateTraced().iteration;
        this.steps.set(req.player, t);
      }
      const trace = t.search.iterateTraced();
      t.done = trace.iteration;
      return { trace, tree: t.search.treeSnapshot(), report: t.search.report() };
    });
  }

  stepEnd(player, owner) {
    this.calls.push({ type: 'step-end', req: { player, owner } });
    this.steps?.get(player)?.search.free();
    this.steps?.delete(player);
  }

  study(config, { group, onProgress } = {}) {
    this.calls.push({ type: 'study', config, group });
    return this.#task(group, () => {
      const results = this.wasm.runGames(config, 0, config.games);
      onProgress?.({ done: config.games, games: config.games });
      return results;
    });
  }

  summarize(results, { group } = {}) {
    return Promise.resolve(this.wasm.summarize(results));
  }

  replay(config, index, { group } = {}) {
    this.calls.push({ type: 'replay', config, index, group });
    return this.#task(group, () => this.wasm.replayGame(config, index));
  }

  /** Records what was given back (`reclaimed`: one list of owners a call). */
  reclaim(owners) {
    (this.reclaimed ??= []).push(owners);
    return Promise.resolve();
  }

  cancel(group) {
    this.cancelled.push(group);
    const keep = [];
    for (const t of this.#pending) {
      if (t.group === group) t.reject(new Cancelled());
      else keep.push(t);
    }
    this.#pending = keep;
  }
}

/** A stub canvas whose 2D context records every call and property write. */
export function stubCanvas({ clientWidth = 400, clientHeight = 240, width = 300, height = 150 } = {}) {
  const calls = [];
  const props = {};
  /** Every string measured, in order (kept apart from `calls`: tests count them). */
  const measured = [];
  const target = {
    measureText: (s) => {
      measured.push(String(s));
      return { width: String(s).length * 6 };
    },
  };
  const ctx = new Proxy(target, {
    get(t, k) {
      if (k in t) return t[k];
      if (k in props) return props[k];
      return (...args) => {
        calls.push([k, ...args]);
      };
    },
    set(t, k, v) {
      props[k] = v;
      calls.push([`set:${String(k)}`, v]);
      return true;
    },
  });
  const attrs = {};
  const canvas = {
    width,
    height,
    clientWidth,
    clientHeight,
    style: {},
    getContext: (kind) => (kind === '2d' ? ctx : null),
    setAttribute: (k, v) => {
      attrs[k] = String(v);
    },
    getAttribute: (k) => attrs[k] ?? null,
  };
  const texts = () => calls.filter((c) => c[0] === 'fillText').map((c) => String(c[1]));
  return { canvas, calls, texts, attrs, props, measured };
}
