// The worker pool's bookkeeping (www/pool.js) with fake workers: tasks are queued and
// handed to free workers, a dead worker's task is redone on its replacement, cancelled
// groups stop, a worker that cannot start is not retried forever, and root-parallel
// decisions merge one report per worker. The real workers are tested end to end in
// tests/e2e/.
import test from 'node:test';
import assert from 'node:assert/strict';

/** A scripted stand-in for a module Worker speaking worker.js's protocol. */
class FakeWorker {
  static all = [];
  static behaviour = {};
  constructor(url, opts) {
    this.url = String(url);
    this.name = opts?.name;
    this.terminated = false;
    this.received = [];
    FakeWorker.all.push(this);
  }
  postMessage(msg) {
    if (this.terminated) return;
    this.received.push(msg);
    const b = FakeWorker.behaviour;
    setTimeout(() => {
      if (this.terminated) return;
      if (msg.type === 'init') {
        if (b.failStart) this.onerror?.({ message: 'no script', preventDefault() {} });
        else this.onmessage?.({ data: { type: 'ready', id: msg.id, version: 'fake' } });
      } else if (msg.type === 'games') {
        if (b.dieOnGames && b.dieOnGames(this, msg)) {
          this.onerror?.({ message: 'boom', preventDefault() {} });
          return;
        }
        const results = [];
        for (let g = msg.from; g < msg.to; g++) {
          results.push({ index: g, by: this.name });
          this.onmessage?.({ data: { type: 'progress', id: msg.id, done: results.length } });
        }
        setTimeout(() => this.onmessage?.({ data: { type: 'result', id: msg.id, results } }), b.delay ?? 0);
      } else if (msg.type === 'decide') {
        this.onmessage?.({ data: { type: 'result', id: msg.id, report: { seed: msg.seed, worker: this.name } } });
      }
    }, 0);
  }
  terminate() {
    this.terminated = true;
  }
}

globalThis.Worker = FakeWorker;
const { Pool, Cancelled, mixSeed } = await import('../../www/pool.js');

const fakeWasm = {
  checkTactic: (t) => String(t),
  mergeReports: (reports) => ({ merged: reports }),
  chooseMove: () => 'hold',
};

function fresh(behaviour = {}) {
  FakeWorker.all = [];
  FakeWorker.behaviour = behaviour;
}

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

test('mixSeed is deterministic, 32-bit and sensitive to every part', () => {
  assert.equal(mixSeed(1, 2, 3), mixSeed(1, 2, 3));
  const seen = new Set();
  for (let a = 0; a < 20; a++) for (let b = 0; b < 20; b++) seen.add(mixSeed(a, b));
  assert.equal(seen.size, 400, 'no collisions on a small grid');
  for (const x of seen) assert.ok(Number.isInteger(x) && x >= 0 && x < 2 ** 32);
  assert.notEqual(mixSeed(2 ** 40), mixSeed(2 ** 40 + 2 ** 33), 'high bits count');
});
