// The page's memory, one ceiling for the whole pool: `poolLimits(n)` gives each of n
// workers its share, and an instance given a share (`setTreeMemoryCeiling`) builds no
// tree above it, whatever a tactic's own `memory-mb` says (in a Search, in decide, in a
// game search; study games read the same tactics). Its own process (node --test runs each file
// apart): the ceiling is the instance's. Runs on pkg/node, see fuzz.test.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';

const require = createRequire(import.meta.url);
const path = new URL('../../pkg/node/smcts_dogfight.js', import.meta.url).pathname;

function load() {
  assert.ok(existsSync(path), 'pkg/node is not built: run bash scripts/build-npm.sh first');
  return require(path);
}

test('the pool limits share one page ceiling among the workers', () => {
  const wasm = load();
  const one = wasm.poolLimits(1);
  assert.ok(one.pageMemoryMb > 0 && one.keepMemoryMb > 0);
  for (const n of [1, 2, 8, 64, 1000]) {
    const l = wasm.poolLimits(n);
    assert.equal(l.workers, Math.min(n, l.maxWorkers));
    // Two trees per worker (one per side) within the page's ceiling.
    assert.ok(l.treeMemoryMb * 2 * l.workers <= l.pageMemoryMb, JSON.stringify(l));
  }
  assert.ok(wasm.poolLimits(64).treeMemoryMb < wasm.poolLimits(2).treeMemoryMb);
  for (const bad of [0, -1, 1.5, NaN, '8', null]) assert.throws(() => wasm.poolLimits(bad), (e) => wasm.isDogfightError(e) && e.path === 'workers');
});

test('an instance with a tree ceiling builds no tree above it, whatever the tactic asks', () => {
  const wasm = load();
  const e = new wasm.Engagement({ seed: 4 });
  // Without a ceiling, memory-mb=1 stops the tree; memory-mb=1024 does not within 6,000 iterations.
  const grow = (tactic) => {
    const s = new wasm.Search(e, 1, tactic, 1);
    const p = s.run(6000);
    s.free();
    return p;
  };
  assert.equal(grow('smcts-m:iterations=6000,memory-mb=1').ceilingReached, true);
  assert.equal(grow('smcts-m:iterations=6000,memory-mb=1024').ceilingReached, false);
  for (const bad of [0, 1.5, 1e9, 'x', undefined]) assert.throws(() => wasm.setTreeMemoryCeiling(bad), (err) => wasm.isDogfightError(err) && err.path === 'mb');
  wasm.setTreeMemoryCeiling(1);
  const capped = grow('smcts-m:iterations=6000,memory-mb=1024');
  assert.equal(capped.ceilingReached, true, 'the instance ceiling holds the tree');
  assert.equal(grow('smcts-m:iterations=6000,memory-mb=1').nodes, capped.nodes, 'as memory-mb=1 does');
  // decide builds its tree under the same ceiling.
  assert.equal(e.decide(1, 'smcts-m:iterations=6000,memory-mb=1024', 1).report.ceilingReached, true);
  // So do game searches.
  // (Oshi-Zumo's nodes are wide: up to 10 x 10 joint actions each.)
  const m = new wasm.GameMatch('oshi-zumo:coins=10,size=3,min-bid=1');
  assert.equal(m.search(2, 'smcts:iterations=5000,memory-mb=1024', 1).report.ceilingReached, true);
  m.free();
  assert.equal(wasm.gameSearch('oshi-zumo:coins=10,size=3,min-bid=1', 'smcts:iterations=5000,memory-mb=1024', 1).ceilingReached, true);
  wasm.setTreeMemoryCeiling(1024);
  assert.equal(grow('smcts-m:iterations=6000,memory-mb=1024').ceilingReached, false, 'a larger ceiling lifts it');
  e.free();
});
