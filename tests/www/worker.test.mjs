// The worker's own bookkeeping (www/engine/worker.js) with the real wasm, in this thread: a
// trap poisons the instance for good (the error reply names the trap, not what the
// cleanup threw after it), every later request and ping answers fatal, and an ordinary
// error (a refused tactic) leaves the instance in use. Needs the web package in
// www/pkg (scripts/e2e.sh builds it); skipped without it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';

const PKG = fileURLToPath(new URL('../../www/pkg/', import.meta.url));
const GLUE = `${PKG}smcts_dogfight.js`;
const WASM = `${PKG}smcts_dogfight_bg.wasm`;
const skip = existsSync(GLUE) && existsSync(WASM) ? false : 'www/pkg is not built (scripts/e2e.sh builds it)';

let fresh = 0;

// worker.js yields through a MessageChannel; in node its open ports would keep this
// process alive after the tests.
const NativeChannel = globalThis.MessageChannel;
globalThis.MessageChannel = class extends NativeChannel {
  constructor() {
    super();
    for (const port of [this.port1, this.port2]) {
      // Setting onmessage refs the port again: unref it after.
      let handler = null;
      Object.defineProperty(port, 'onmessage', {
        get: () => handler,
        set: (fn) => {
          if (handler) port.removeEventListener('message', handler);
          handler = fn;
          if (fn) port.addEventListener('message', fn);
          port.start();
          port.unref();
        },
      });
    }
  }
};

/** A worker.js instance in this thread: `send(msg)` delivers a message, `replies`
 * collects what it posts, `next(pred)` waits for a matching reply. */
async function startWorker(init = {}) {
  const replies = [];
  const waiters = [];
  globalThis.self = globalThis;
  globalThis.postMessage = (msg) => {
    replies.push(msg);
    for (const w of waiters.splice(0)) w();
  };
  await import(`../../www/engine/worker.js?instance=${++fresh}`);
  const onmessage = globalThis.onmessage;
  const send = (msg) => onmessage({ data: msg });
  const next = async (pred, what, ms = 20_000) => {
    const t0 = Date.now();
    for (;;) {
      const hit = replies.find(pred);
      if (hit) return hit;
      if (Date.now() - t0 > ms) throw new Error(`no ${what} within ${ms} ms; got ${JSON.stringify(replies.map((r) => r.type))}`);
      await new Promise((resolve) => {
        waiters.push(resolve);
        setTimeout(resolve, 50);
      });
    }
  };
  const module = await WebAssembly.compile(readFileSync(WASM));
  // A glue module of its own (a query makes it a separate module): a real worker has one.
  send({ type: 'init', id: 1, module: `${pathToFileURL(GLUE).href}?instance=${fresh}`, wasmModule: module, testHooks: true, heartbeatMs: 50, ...init });
  await next((r) => r.type === 'ready', 'ready');
  return { send, next, replies };
}

const DECIDE = { type: 'decide', config: null, moves: [], player: 1, seed: 1 };

test('a trap poisons the worker: the reply names the trap, and every later request is fatal', { skip }, async () => {
  const w = await startWorker();
  w.send({ type: 'test-hook', hook: 'grow-memory' });
  // The memory is full: the decision's first allocation is refused, and the refusal traps.
  w.send({ ...DECIDE, id: 2, tactic: 'smcts-m:iterations=20000' });
  const err = await w.next((r) => r.type === 'error' && r.id === 2, 'the error of the trapped decision');
  assert.equal(err.fatal, true, `fatal: ${JSON.stringify(err)}`);
  assert.match(err.message, /trapped/);
  assert.doesNotMatch(err.message, /borrowed|ownership/, 'the cleanup error does not hide the trap');
  assert.ok(w.replies.some((r) => r.type === 'fatal'), 'the pool is told at once');

  w.send({ ...DECIDE, id: 3, tactic: 'mg' });
  const later = await w.next((r) => r.id === 3, 'the reply to a later request');
  assert.deepEqual([later.type, later.fatal], ['error', true], 'a later request is fatal too');
  const before = w.replies.length;
  w.send({ type: 'ping', id: 4 });
  const pong = await w.next((r, k) => k >= before && (r.type === 'fatal' || r.type === 'pong'), 'the answer to a ping');
  assert.equal(pong.type, 'fatal', 'a ping answers fatal, not pong');
});

test('an ordinary error is not fatal and the worker keeps working', { skip }, async () => {
  const w = await startWorker();
  w.send({ ...DECIDE, id: 2, tactic: 'smcts-m:iterations=0' });
  const err = await w.next((r) => r.id === 2, 'the refusal');
  assert.deepEqual([err.type, err.fatal], ['error', false]);
  assert.match(err.message, /iterations/);
  w.send({ ...DECIDE, id: 3, tactic: 'smcts-m:iterations=200' });
  const ok = await w.next((r) => r.id === 3 && r.type !== 'progress', 'the next decision');
  assert.equal(ok.type, 'result');
  assert.equal(ok.report.iterations, 200);
  assert.ok(!w.replies.some((r) => r.type === 'fatal'));
});

test('a long study game beats while it runs, from inside runGames', { skip }, async () => {
  const w = await startWorker();
  // One game of SMCTS-M with a big budget per decision: several seconds in one call.
  const study = { p1: 'smcts-m:iterations=3000', p2: 'mg', games: 1, seed: 1, kGame: 3 };
  w.send({ type: 'games', id: 2, study, from: 0, to: 1 });
  const done = await w.next((r) => r.id === 2 && r.type === 'result', 'the game');
  const beats = w.replies.filter((r) => r.type === 'beat' && r.id === 2).length;
  assert.equal(done.results.length, 1);
  assert.ok(beats >= 1, `beats during the game: ${beats}`);
});

test('a study slice tells how far the game in play has flown, before the game ends', { skip }, async () => {
  const w = await startWorker();
  // Slow decisions (about 40 ms a maneuver): the first maneuvers come long before the end.
  const study = { p1: 'smcts-m:time-ms=40', p2: 'mg', games: 1, seed: 1, kGame: 12 };
  w.send({ type: 'games', id: 2, study, from: 0, to: 1 });
  const done = await w.next((r) => r.id === 2 && r.type === 'result', 'the game');
  const told = w.replies.filter((r) => r.type === 'progress' && r.id === 2);
  assert.ok(told.length >= 1, `progress during the game: ${JSON.stringify(told)}`);
  assert.ok(told.every((p) => p.done === 0 && p.maneuvers >= 1 && p.maneuvers <= done.results[0].maneuvers), JSON.stringify(told));
  assert.ok(told.every((p, k) => k === 0 || p.maneuvers > told[k - 1].maneuvers), 'each report flew further');
});

test('step: one traced iteration per request; a worker without that search rebuilds it from the seed to the same iteration', { skip }, async () => {
  const STEP = { type: 'step', config: null, moves: [], player: 1, tactic: 'smcts-m:iterations=2000', seed: 5 };
  const a = await startWorker();
  const traces = [];
  for (let done = 0; done < 12; done++) {
    a.send({ ...STEP, id: 10 + done, done });
    const r = await a.next((m) => m.id === 10 + done && m.type !== 'beat', `step ${done}`);
    assert.equal(r.type, 'result', JSON.stringify(r));
    assert.equal(r.trace.iteration, done + 1);
    assert.equal(r.tree.rootVisits, traces.length ? traces.at(-1).tree.rootVisits + 1 : r.tree.rootVisits, 'the root one visit more each time');
    traces.push(r);
  }
  // Freed, then asked for the 12th iteration again: rebuilt, the same iteration.
  a.send({ type: 'step-end', id: 30, player: 1 });
  assert.equal((await a.next((m) => m.id === 30, 'step-end')).type, 'result');
  a.send({ ...STEP, id: 31, done: 11 });
  const again = await a.next((m) => m.id === 31 && m.type !== 'beat', 'the rebuilt step');
  assert.deepEqual(again.trace, traces[11].trace);
  assert.deepEqual(again.tree, traces[11].tree);
  // A fresh worker (the pool's replacement of a dead one) gives it too.
  const b = await startWorker();
  b.send({ ...STEP, id: 2, done: 11 });
  const fresh = await b.next((m) => m.id === 2 && m.type !== 'beat', 'the step on a fresh worker');
  assert.deepEqual(fresh.trace, traces[11].trace);
  // Another position is another search: its first iteration, not the 13th.
  b.send({ ...STEP, id: 3, seed: 6, done: 0 });
  assert.equal((await b.next((m) => m.id === 3 && m.type !== 'beat', 'another seed')).trace.iteration, 1);
});

test('a game turn beats while its search runs, from inside GameMatch.search, and is solved in the worker', { skip }, async () => {
  const w = await startWorker();
  const spec = 'goofspiel:cards=5,order=descending,returns=pd';
  // A search long enough for several heartbeats (50 ms here), in one wasm call.
  w.send({ type: 'game', id: 2, spec, history: [], turn: { a1: 4, tactic: 'smcts:policy=rm,iterations=300000', seed: 3 } });
  const r = await w.next((m) => m.id === 2 && m.type !== 'beat', 'the turn', 120_000);
  assert.equal(r.type, 'result', JSON.stringify(r));
  const beats = w.replies.filter((m) => m.type === 'beat' && m.id === 2).length;
  assert.ok(beats >= 2, `beats during the game search: ${beats}`);
  assert.equal(r.answer.iterations, 300000);
  assert.equal(r.state.turn, 1, 'both cards were played');
  assert.ok(Number.isFinite(r.value), 'the exact value of the new position');
  assert.ok(Math.abs(r.answer.stage.row.reduce((a, b) => a + b, 0) - 1) < 1e-9, 'the solved stage game before the turn');
  // The start of a match: its state and value, no search.
  w.send({ type: 'game', id: 3, spec, history: [] });
  const start = await w.next((m) => m.id === 3, 'the start');
  assert.deepEqual([start.type, start.state.turn, start.answer], ['result', 0, null]);
});

test('the worker builds its trees within its share of the page\'s memory and says how large it is', { skip }, async () => {
  const small = await startWorker({ treeMemoryMb: 1 });
  const ready = small.replies.find((r) => r.type === 'ready');
  assert.ok(ready.memory > 0, 'ready carries the wasm memory size');
  const tactic = 'smcts-m:iterations=6000,memory-mb=1024';
  small.send({ ...DECIDE, id: 2, tactic });
  const r = await small.next((m) => m.id === 2 && m.type === 'result', 'the capped decision', 120_000);
  assert.equal(r.report.ceilingReached, true, 'the share holds the tree, not the tactic\'s 1024 MiB');
  assert.ok(r.memory >= ready.memory, 'results carry the memory size');
  const wide = await startWorker({ treeMemoryMb: 1024 });
  wide.send({ ...DECIDE, id: 2, tactic });
  const free = await wide.next((m) => m.id === 2 && m.type === 'result', 'the uncapped decision', 120_000);
  assert.equal(free.report.ceilingReached, false);
});

test('reclaim frees what its owners keep and says what others still keep', { skip }, async () => {
  const w = await startWorker();
  const mine = { ...DECIDE, tactic: 'smcts-m:iterations=300,reuse=true', tree: true };
  w.send({ ...mine, id: 2, owner: 'a' });
  await w.next((m) => m.id === 2 && m.type === 'result', 'a\'s decision');
  w.send({ ...mine, id: 3, owner: 'b', player: 2 });
  await w.next((m) => m.id === 3 && m.type === 'result', 'b\'s decision');
  w.send({ type: 'reclaim', id: 4, owners: ['a'] });
  const a = await w.next((m) => m.id === 4, 'a reclaimed');
  assert.equal(a.holding, 2, 'b\'s reused tree and its last decision are still kept');
  // a's tree is gone: its node detail is too, b's is not.
  w.send({ type: 'node', id: 5, owner: 'a', config: null, player: 1, moves: [], path: [] });
  assert.equal((await w.next((m) => m.id === 5, 'a\'s node')).type, 'error');
  w.send({ type: 'node', id: 6, owner: 'b', config: null, player: 2, moves: [], path: [] });
  assert.equal((await w.next((m) => m.id === 6, 'b\'s node')).type, 'result');
  w.send({ type: 'reclaim', id: 7, owners: ['b'] });
  assert.equal((await w.next((m) => m.id === 7, 'b reclaimed')).holding, 0);
});
