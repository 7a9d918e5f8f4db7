// What the page reads from the core instead of keeping its own copies: policy words,
// case labels, the page's study limit, a tactic's short options, and the core's check
// of a whole study (what `runGames(config, 0, 0)` was used for). Runs on the Node
// build of the package (pkg/node, see fuzz.test.mjs).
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

test('describe() carries the policy words, the case labels and the study limit', () => {
  const d = load().describe();
  const policy = d.searchOptions.find((o) => o.key === 'policy');
  assert.deepEqual(d.policies.map((p) => p.value), policy.choices.map((c) => c.value));
  const rm = d.policies.find((p) => p.value === 'rm');
  assert.equal(rm.short, 'RM+');
  assert.equal(rm.random, true);
  assert.equal(d.policies.find((p) => p.value === 'ucb1').random, false);
  assert.deepEqual(d.cases.map((c) => c.label.split(':')[0]), ['Case I', 'Case II', 'Case III', 'Case IV']);
  assert.match(d.cases[2].label, /red rolls slower/);
  assert.equal(d.studyGamesMax, 100000);
  assert.equal(d.snapshotStride, 9);
  assert.deepEqual(d.frameAircraft, [1, 5]);
});

test('parseTactic gives the short options a link writes, and they read back', () => {
  const wasm = load();
  for (const text of ['smcts-m', 'smcts-m:policy=rm,iterations=2000', 'smcts:reuse', 'smcts-m:final=secure,a=2,nodes=40']) {
    const p = wasm.parseTactic(text);
    const written = p.shortPairs.length ? `${p.kind}:${p.shortPairs.map(([k, v]) => `${k}=${v}`).join(',')}` : p.kind;
    assert.equal(written, p.name, text);
    assert.equal(wasm.parseTactic(written).name, p.name, text);
  }
  assert.deepEqual(wasm.parseTactic('mg').shortPairs, []);
});

test('checkStudy refuses what runGames refuses, with the same path and rule, and plays nothing', () => {
  const wasm = load();
  assert.equal(wasm.checkStudy({ case: 'II', games: 7 }), 7);
  for (const bad of [{ case: 'II', games: 0 }, { p1: 'smcts-m:iterations=0', games: 2 }, { case: 'V', games: 2 }, {}]) {
    let want;
    try {
      wasm.runGames(bad, 0, 0);
    } catch (e) {
      want = e;
    }
    assert.ok(want, JSON.stringify(bad));
    assert.throws(() => wasm.checkStudy(bad), (e) => {
      assert.ok(wasm.isDogfightError(e));
      assert.equal(e.path, want.path);
      assert.equal(e.rule, want.rule);
      return true;
    });
  }
});
