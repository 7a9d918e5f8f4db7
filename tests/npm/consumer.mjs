// The packed npm package as a user gets it: installed from the tarball into a fresh
// project, imported from Node ESM, one engagement played (the README's example).
import assert from "node:assert/strict";
import { Engagement, solveMatrixGame, runGames, summarize, version } from "smcts-dogfight";

const e = new Engagement({ seed: 42 });
let n = 0;
while (e.outcome() === "ongoing") {
  const blue = e.decide(1, "smcts-m").action;
  const red = e.decide(2, { kind: "mg" }).action;
  e.step(blue, red);
  n += 1;
}
assert.ok(["win1", "win2", "draw"].includes(e.outcome()));
assert.ok(n >= 1 && n <= 70);
assert.equal(e.state().maneuvers, n);
assert.ok(Math.abs(solveMatrixGame([[0, -1, 1], [1, 0, -1], [-1, 1, 0]]).value) < 1e-12);
const s = summarize(runGames({ case: "I", games: 6, seed: 1 }, 0, 6));
assert.equal(s.wins1 + s.wins2 + s.draws, 6);
assert.throws(() => new Engagement({ aircraft1: { speed: -1 } }), /aircraft1\.speed/);
console.log(`smcts-dogfight ${version()}: ${e.outcome()} after ${n} maneuvers; consumer test passed`);
