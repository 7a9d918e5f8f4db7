// One rule for every end of an engagement, in the core: once it is over, by a win or
// by the draw after kGame maneuvers, nothing is decided or searched there any more.
// `decide` answers hold with no report (whatever the tactic, with or without a seed),
// `mgReasoning` is null and a new `Search` of it is refused with a DogfightError naming
// the engagement. Runs on the Node build of the package (pkg/node, see fuzz.test.mjs).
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

/** An engagement that ended in a draw: one maneuver of kGame = 1, no win in it. */
function drawn(wasm) {
  const e = new wasm.Engagement({ seed: 1, kGame: 1 });
  assert.equal(e.step('hold', 'hold'), 'draw');
  return e;
}

/** An engagement that ended in a win: MG against a pilot that holds, the first seed
 * where MG wins. */
function won(wasm) {
  for (let seed = 1; seed < 60; seed++) {
    const e = new wasm.Engagement({ seed });
    for (let k = 0; k < 200 && e.outcome() === 'ongoing'; k++) e.step(e.decide(1, 'mg').action, 'hold');
    if (e.outcome() === 'win1') return e;
    e.free();
  }
  throw new Error('MG never beat a pilot that holds');
}

const TACTICS = ['mg', 'mg2', 'greedy', 'random', 'smcts-m:iterations=50', 'smcts:iterations=50'];

for (const [end, make] of [['a draw at kGame', drawn], ['a win', won]]) {
  test(`after ${end}: decide holds without a report, mgReasoning is null, a Search is refused`, () => {
    const wasm = load();
    const e = make(wasm);
    assert.notEqual(e.outcome(), 'ongoing');
    for (const tactic of TACTICS) {
      for (const player of [1, 2]) {
        assert.equal(e.mgReasoning(player, tactic), null, `mgReasoning(${player}, ${tactic})`);
        for (const seed of [undefined, 7]) {
          assert.deepEqual(e.decide(player, tactic, seed), { action: 'hold', report: null }, `decide(${player}, ${tactic}, ${seed})`);
        }
      }
    }
    for (const tactic of ['smcts-m:iterations=50', 'smcts']) {
      let thrown = null;
      try {
        new wasm.Search(e, 1, tactic, 1).free();
      } catch (err) {
        thrown = err;
      }
      assert.ok(thrown && wasm.isDogfightError(thrown), `new Search(${tactic}) is refused: ${thrown?.message ?? 'it was not'}`);
      assert.equal(thrown.path, 'engagement');
      assert.match(thrown.rule, new RegExp(`over: ${e.outcome()}`));
    }
    // Reset: the engagement is on again and decides as before.
    e.reset();
    assert.equal(e.outcome(), 'ongoing');
    assert.notEqual(e.mgReasoning(1, 'mg'), null);
    assert.ok(e.decide(1, 'smcts-m:iterations=50').report);
    const s = new wasm.Search(e, 1, 'smcts-m:iterations=50', 1);
    assert.equal(s.run(100).iterations, 50);
    s.free();
    e.free();
  });
}
