// Every wasm entry point against hostile values of every JS type: numbers, strings,
// objects, arrays, undefined, null, BigInt, symbols, functions, throwing proxies. Each
// call must return or throw, and what it throws is a refusal: a `DogfightError` with
// `path` and `rule` (never a wasm trap, never a plain Error, never a non-Error), and the
// instance must still work afterwards. Runs on the Node build of the package
// (`bash scripts/build-npm.sh` makes pkg/node).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { Worker } from 'node:worker_threads';

const require = createRequire(import.meta.url);
const path = new URL('../../pkg/node/smcts_dogfight.js', import.meta.url).pathname;

const hostile = () => {
  const cyclic = {};
  cyclic.self = cyclic;
  const throwing = new Proxy({}, { get() { throw new Error('proxy get'); }, ownKeys() { throw new Error('proxy keys'); } });
  return [
    0, -0, 1, 2, 3, -1, 1.5, 1.9, NaN, Infinity, -Infinity, 2 ** 32 + 2, 2 ** 53, 2 ** 64, 1e308, 5e-324,
    '', 'left', 'hold', 'right', 'x', 'smcts-m', 'mg', '\u0000', 'a'.repeat(100_000), '{"kind":"mg"}', '1',
    {}, { kind: 'smcts' }, { kind: 'smcts-m', iterations: 50, horizon: 1, memoryMb: 1 }, { kind: 5 },
    { games: 2, case: 'I' }, { games: -1 }, { games: 1e12 }, { aircraft1: { speed: 5e-324 } },
    { toJSON() { throw new Error('toJSON'); } }, cyclic, throwing,
    [], [[]], [[0, 1]], [[0, 9]], [[1, 1], [1]], new Array(1_000_000).fill([0, 0]), [{}], [[0, 1, 2]],
    undefined, null, 1n, 2n ** 64n, -1n, Symbol('s'), () => 1, function named() {}, new Float64Array(3),
    new Date(0), new Map([[1, 2]]), true, false,
  ];
};

/** The checks of wasm-bindgen's own glue on an object argument (a `Search` of
 * something that is not an `Engagement`, a method of a freed object): thrown before
 * the core sees anything, so they are plain Errors, not refusals of a value. */
const GLUE_CHECKS = /^(expected instance of \w+|null pointer passed to rust)$/;

/** Loads pkg/node once. */
function load() {
  assert.ok(existsSync(path), 'pkg/node is not built: run bash scripts/build-npm.sh first');
  return require(path);
}

/** A refusal as the API promises it: an instance of the package's DogfightError (the
 * class every refusal is made from) with a string `path` and a non-empty `rule`. */
function isRefusal(err) {
  const wasm = load();
  return wasm.isDogfightError(err) && err instanceof Error && err.name === 'DogfightError'
    && typeof err.path === 'string' && typeof err.rule === 'string' && err.rule.length > 0;
}

test('no hostile value traps the wasm or throws anything but a DogfightError', () => {
  const wasm = load();
  const values = hostile();
  let calls = 0;
  const traps = [];
  const oddThrows = [];
  // Thrown Errors that are not refusals (a DogfightError with path and rule), by label.
  const notRefusals = new Map();
  const healthy = () => {
    const e = new wasm.Engagement();
    e.step('left', 'hold');
    e.free();
  };
  const attempt = (label, f) => {
    calls += 1;
    try {
      const r = f();
      // Free what was made, so the run's memory stays small.
      if (r && typeof r.free === 'function') r.free();
    } catch (err) {
      if (err instanceof WebAssembly.RuntimeError) traps.push(`${label}: ${err.message}`);
      else if (!(err instanceof Error)) oddThrows.push(`${label}: ${String(err)}`);
      else if (!isRefusal(err) && !GLUE_CHECKS.test(err.message)) {
        const key = `${label}: ${err.name}: ${String(err.message).slice(0, 120)}`;
        notRefusals.set(key, (notRefusals.get(key) ?? 0) + 1);
      }
    }
    try {
      healthy();
    } catch (err) {
      traps.push(`${label}: instance unusable afterwards: ${err?.message ?? err}`);
      throw new Error(`poisoned after ${label}: ${traps.join('; ')}`);
    }
  };
  const report = (() => {
    const e = new wasm.Engagement();
    const s = new wasm.Search(e, 1, 'smcts-m', 1);
    s.run(200);
    const r = s.report();
    s.free();
    e.free();
    return r;
  })();
  // A tree snapshot and a node detail, as root-parallel workers post them.
  const [tree, detail] = (() => {
    const e = new wasm.Engagement();
    const s = new wasm.Search(e, 1, 'smcts:iterations=300', 2);
    s.run(300);
    const out = [s.treeSnapshotPacked({ maxNodes: 40 }), s.nodeDetail([])];
    s.free();
    e.free();
    return out;
  })();
  const study = { case: 'I', games: 4 };
  const frames = (() => {
    const e = new wasm.Engagement({ seed: 4 });
    e.step('left', 'right');
    const f = e.snapshot();
    e.free();
    return f;
  })();
  // Hostile frames: wrong lengths, NaN, infinities, huge numbers, time going back,
  // other typed arrays.
  const badFrames = [
    new Float64Array(8), new Float64Array(9).fill(NaN), new Float64Array(18).fill(1e308),
    Float64Array.from([1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0]),
    Float64Array.from([0, 1e12, -1e12, 1e3, -1e3, -1e12, 1e12, -1e3, 1e3]),
    Float64Array.from([0, 0, 0, 0, 0, 0, 0, 0, 0]), new Float32Array(9), new Int8Array(9),
    new Float64Array(new SharedArrayBuffer(72)),
  ];
  values.push(...badFrames);
  // Each entry point with the hostile value in each argument position in turn (the
  // others valid), plus every argument hostile at once.
  const entries = [
    ['version', (a) => wasm.version(), []],
    ['solveMatrixGame', (a) => wasm.solveMatrixGame(a[0]), [[[0, -1], [1, 0]]]],
    ['checkMatrix', (a) => wasm.checkMatrix(a[0]), [[[0, -1], [1, 0]]]],
    ['new Engagement', (a) => new wasm.Engagement(a[0]), [{ seed: 1 }]],
    ['checkTactic', (a) => wasm.checkTactic(a[0]), ['mg']],
    ['snapshotStride', () => wasm.snapshotStride(), []],
    ['paperPresets', () => wasm.paperPresets(), []],
    ['matrixPresets', () => wasm.matrixPresets(), []],
    ['matrixNote', (a) => wasm.matrixNote(a[0]), [[[0, -1], [1, 0]]]],
    ['mergeReports', (a) => wasm.mergeReports(a[0], a[1]), [[report, report], 'smcts-m']],
    ['mergeTreeSnapshots', (a) => wasm.mergeTreeSnapshots(a[0], a[1]), [[tree, tree], { maxNodes: 30 }]],
    ['mergeNodeDetails', (a) => wasm.mergeNodeDetails(a[0], a[1]), [[detail, detail], 'smcts']],
    ['chooseMove', (a) => wasm.chooseMove(a[0], a[1], a[2], a[3]), [report, 1, 'smcts-m', 5]],
    ['matrixSearch', (a) => wasm.matrixSearch(a[0], a[1]), [[[0, -1], [1, 0]], { iterations: 100 }]],
    ['runGames', (a) => wasm.runGames(a[0], a[1], a[2], a[3]), [study, 0, 1, undefined]],
    ['checkStudy', (a) => wasm.checkStudy(a[0]), [study]],
    ['replayGame', (a) => wasm.replayGame(a[0], a[1], a[2]), [study, 0, undefined]],
    ['summarize', (a) => wasm.summarize(a[0]), [[]]],
    ['studyCsv', (a) => wasm.studyCsv(a[0]), [[]]],
    ['comparePaper', (a) => wasm.comparePaper(a[0], a[1], a[2]), [study, wasm.summarize([]), null]],
    ['describe', () => wasm.describe(), []],
    ['randomSeed', () => wasm.randomSeed(), []],
    ['parseTactic', (a) => wasm.parseTactic(a[0]), ['smcts-m']],
    ['isDogfightError', (a) => wasm.isDogfightError(a[0]), [new Error('x')]],
    ['frameGeometry', (a) => wasm.frameGeometry(a[0], a[1]), [frames, { dMax: 2 }]],
    ['explainOutcome', (a) => wasm.explainOutcome(a[0], a[1]), [frames, { outcome: 'draw', kGame: 1, check: 'decision' }]],
    ['solveGame', (a) => wasm.solveGame(a[0]), ['goofspiel:cards=4']],
    ['exploitability', (a) => wasm.exploitability(a[0], a[1]), ['goofspiel:cards=4', 'uniform']],
    ['new GameMatch', (a) => new wasm.GameMatch(a[0]), ['goofspiel:cards=4']],
    ['gameSearch', (a) => wasm.gameSearch(a[0], a[1], a[2]), ['goofspiel:cards=3', 'smcts:policy=rm,iterations=200', 2]],
    ['checkSeed', (a) => wasm.checkSeed(a[0]), [7]],
    ['poolLimits', (a) => wasm.poolLimits(a[0]), [8]],
    ['setTreeMemoryCeiling', (a) => wasm.setTreeMemoryCeiling(a[0]), [1024]],
    ['goofspielWidget', (a) => wasm.goofspielWidget(a[0]), [{ cards: '4', returns: 'wl', p2: 'smcts:iterations=100' }]],
    ['explainOutcome (win)', (a) => wasm.explainOutcome(a[0], a[1]), [frames, { outcome: 'win2', winSet: { dMax: 9 }, aircraft: { dt: 0.05 } }]],
  ];
  const methods = [
    ['state', (e, a) => e.state(), []],
    ['outcome', (e, a) => e.outcome(), []],
    ['step', (e, a) => e.step(a[0], a[1]), ['left', 'hold']],
    ['snapshot', (e, a) => e.snapshot(), []],
    ['preview', (e, a) => e.preview(a[0]), [[[0, 1]]]],
    ['spellLine', (e, a) => e.spellLine(a[0]), [[[0, 1], [2, 2]]]],
    ['reset', (e, a) => e.reset(), []],
    ['decide', (e, a) => e.decide(a[0], a[1], a[2]), [1, 'mg', undefined]],
    ['mgReasoning', (e, a) => e.mgReasoning(a[0], a[1]), [2, 'mg2']],
    ['new Search', (e, a) => new wasm.Search(a[0] === '__engagement' ? e : a[0], a[1], a[2], a[3]), ['__engagement', 1, 'smcts-m', 1]],
  ];
  const searchMethods = [
    ['run', (s, a) => s.run(a[0]), [10]],
    ['best', (s) => s.best(), []],
    ['advance', (s, a) => s.advance(a[0], a[1]), ['hold', 'hold']],
    ['reseed', (s, a) => s.reseed(a[0]), [3]],
    ['report', (s) => s.report(), []],
    ['merge', (s, a) => s.merge(a[0]), [report]],
    ['treeSnapshot', (s, a) => s.treeSnapshot(a[0]), [{ maxNodes: 50, minVisits: 1, maxDepth: 3 }]],
    ['treeSnapshotPacked', (s, a) => s.treeSnapshotPacked(a[0]), [{ maxNodes: 50 }]],
    ['nodeDetail', (s, a) => s.nodeDetail(a[0]), [[[1, 1]]]],
    ['iterateTraced', (s) => s.iterateTraced(), []],
  ];
  const gameMethods = [
    ['state', (m) => m.state(), []],
    ['play', (m, a) => m.play(a[0], a[1]), [0, 1]],
    ['value', (m) => m.value(), []],
    ['solution', (m) => m.solution(), []],
    ['search', (m, a) => m.search(a[0], a[1], a[2], a[3]), [2, 'smcts:policy=rm,iterations=200', 4, () => {}]],
  ];
  const variants = (good) => {
    const out = [good];
    for (let k = 0; k < Math.max(1, good.length); k++) {
      for (const v of values) {
        const args = good.slice();
        args[k] = v;
        out.push(args);
      }
    }
    for (const v of values) out.push(good.map(() => v));
    return out;
  };
  for (const [name, f, good] of entries) {
    for (const args of variants(good)) attempt(name, () => f(args));
  }
  for (const [name, f, good] of methods) {
    for (const args of variants(good)) {
      const e = new wasm.Engagement({ seed: 2 });
      attempt(`Engagement.${name}`, () => f(e, args));
      e.free();
    }
  }
  for (const [name, f, good] of searchMethods) {
    for (const args of variants(good)) {
      const e = new wasm.Engagement({ seed: 3 });
      const s = new wasm.Search(e, 1, 'smcts-m', 1);
      attempt(`Search.${name}`, () => f(s, args));
      s.free();
      e.free();
    }
  }
  for (const [name, f, good] of gameMethods) {
    for (const args of variants(good)) {
      const m = new wasm.GameMatch('goofspiel:cards=4');
      attempt(`GameMatch.${name}`, () => f(m, args));
      m.free();
    }
  }
  // No tree ceiling for what follows (a hostile call may have set a small one).
  wasm.setTreeMemoryCeiling(wasm.describe().searchOptions.find((o) => o.key === 'memory-mb').range.max);
  // Methods on freed objects and on objects of the wrong class.
  const e = new wasm.Engagement();
  e.free();
  attempt('freed Engagement.step', () => e.step('left', 'hold'));
  attempt('Search on a plain object', () => new wasm.Search({}, 1, 'smcts-m', 1));
  attempt('Search on a freed Engagement', () => new wasm.Search(e, 1, 'smcts-m', 1));
  console.log(`FIGURE: ${calls} hostile calls over ${entries.length + methods.length + searchMethods.length + gameMethods.length} entry points: ${traps.length} traps, ${oddThrows.length} non-Error throws, ${notRefusals.size} kinds of other Errors`);
  assert.deepEqual(traps, [], 'no traps');
  assert.deepEqual(oddThrows, [], 'every throw is an Error');
  assert.deepEqual([...notRefusals.keys()], [], 'every Error thrown is a DogfightError with path and rule');
  assert.ok(calls > 2000, `${calls} calls`);
});


// Payoffs at the edges of f64 (a span that overflows, entries near 9e307, tiny 1e-300
// ones, a near tie) through every entry point that takes payoffs or a game spec, under
// every selection policy (tests/wasm/edge-payoffs.worker.mjs): each call ends with
// finite numbers everywhere in its result, or a DogfightError refusal. The calls run in
// a worker, so that a call that never returns (a sampler that spins) fails the test
// instead of hanging it.
test('payoffs of any magnitude give finite results or a refusal', async () => {
  assert.ok(existsSync(path), 'pkg/node is not built: run bash scripts/build-npm.sh first');
  const worker = new Worker(new URL('./edge-payoffs.worker.mjs', import.meta.url), { workerData: { path } });
  let timer;
  let last = '';
  const outcome = await new Promise((resolve, reject) => {
    timer = setTimeout(() => resolve({ hang: true, last }), 240_000);
    worker.on('message', (m) => {
      if (m.progress) last = m.last;
      else resolve(m);
    });
    worker.on('error', reject);
  }).finally(() => {
    clearTimeout(timer);
    worker.terminate();
  });
  assert.ok(!outcome.hang, `no answer within 240 s (a hang), last call: ${outcome.last}`);
  console.log(`FIGURE: ${outcome.results} results and ${outcome.refusals} refusals over ${outcome.matrices} edge matrices and ${outcome.policies.length} policies (${outcome.policies.join(', ')})`);
  assert.deepEqual(outcome.bad, []);
  assert.ok(outcome.policies.includes('thompson') && outcome.policies.length >= 5, `policies: ${outcome.policies}`);
  assert.ok(outcome.results > outcome.refusals, `${outcome.results} results, ${outcome.refusals} refusals`);
});

test('the merges refuse counts that would pass 2^53 - 1 with a DogfightError naming the count', () => {
  const wasm = load();
  const e = new wasm.Engagement();
  const s = new wasm.Search(e, 1, 'smcts-m', 1);
  s.run(200);
  const report = s.report();
  const detail = s.nodeDetail([]);
  const BIG = 2 ** 53 - 1;
  /** A copy of `r` with `edit` applied. */
  const edited = (r, edit) => {
    const c = structuredClone(r);
    edit(c);
    return c;
  };
  // Each a report that is fine alone but whose count, added to another's, passes 2^53
  // - 1, or one whose count is past it already; `path` is where the refusal must point.
  const reports = [
    [edited(report, (r) => { r.iterations = 2 ** 53; }), /iterations$/],
    [edited(report, (r) => { r.iterations = BIG; }), /iterations$/],
    [edited(report, (r) => { r.nodes = BIG; }), /nodes$/],
    [edited(report, (r) => { r.stats.visits = BIG; }), /stats\.visits$/],
    [edited(report, (r) => { r.stats.jointVisits[0] = BIG; }), /stats\.jointVisits\[0\]$/],
    [edited(report, (r) => { r.stats.marginals[1][2].visits = BIG; }), /stats\.marginals\[1\]\[2\]\.visits$/],
    [edited(report, (r) => { r.players[0].visits[0] = 2 ** 53; }), /players\[0\]\.visits\[0\]$/],
    [edited(report, (r) => { r.rootVisits[1][1] = 2 ** 53; }), /rootVisits\[1\]\[1\]$/],
  ];
  const refused = (what, f, path) => {
    let thrown = null;
    try {
      f();
    } catch (err) {
      thrown = err;
    }
    assert.ok(thrown, `${what}: refused`);
    assert.ok(isRefusal(thrown), `${what}: a DogfightError with path and rule, not ${thrown?.name}: ${thrown?.message}`);
    assert.match(thrown.path, path, `${what}: the path names the count (${thrown.message})`);
  };
  for (const [big, path] of reports) {
    refused(`mergeReports [${path}]`, () => wasm.mergeReports([big, big], 'smcts-m'), path);
    refused(`mergeReports with one [${path}]`, () => wasm.mergeReports([report, big, big], 'smcts-m'), path);
    refused(`Search.merge [${path}]`, () => {
      const t = new wasm.Search(e, 1, 'smcts-m', 2);
      try {
        t.run(10);
        // The search's own report plus twice the big one: merged one at a time.
        return wasm.mergeReports([t.merge(big), big], 'smcts-m');
      } finally {
        t.free();
      }
    }, path);
  }
  // A count past 2^53 - 1 in one report alone is refused as it comes in.
  refused('one report', () => wasm.mergeReports([reports[0][0]], 'smcts-m'), /iterations$/);
  refused('chooseMove', () => wasm.chooseMove(reports[0][0], 1, 'smcts-m', 1), /iterations$/);
  const bigDetail = edited(detail, (d) => { d.stats.visits = BIG; d.visits = BIG; });
  refused('mergeNodeDetails', () => wasm.mergeNodeDetails([bigDetail, bigDetail], 'smcts-m'), /^details\[1\]\.visits$/);
  // Just within: two halves of 2^53 - 1 merge.
  const half = edited(report, (r) => { r.iterations = 2 ** 52 - 1; });
  assert.equal(wasm.mergeReports([half, edited(half, (r) => { r.iterations = 2 ** 52; })], 'smcts-m').iterations, BIG);
  s.free();
  e.free();
});
