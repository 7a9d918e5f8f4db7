// Tests of www/goofspiel.js: the words, the turn order against a fake match and a fake
// search, and, when the wasm web build is in www/pkg, a whole Goofspiel(5) match on the
// real GameMatch with the search run as the worker runs it. Run with
// `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { GoofspielMatch, goofspielSpec, describeValue, describeResult, describeTrick, cardOf, signed, nashBars, DEFAULT_P2 } from '../../www/goofspiel.js';

test('the spec defaults to Goofspiel(5) in points and passes the attributes to the core', () => {
  assert.equal(goofspielSpec({}), 'goofspiel:cards=5,order=descending,returns=pd');
  assert.equal(goofspielSpec({ cards: ' 4 ', returns: 'WL' }), 'goofspiel:cards=4,order=descending,returns=wl');
});

test('values, tricks and results in words', () => {
  assert.equal(signed(1.25), '+1.25');
  assert.equal(signed(-0.5), '−0.5');
  assert.equal(signed(1e-9), '0');
  assert.equal(signed(NaN), '–');
  assert.match(describeValue(1.5, true, false), /finish 1\.5 points ahead of the computer/);
  assert.match(describeValue(-2, true, false), /finish 2 points behind the computer/);
  assert.match(describeValue(-4, true, true), /over: you finished 4 points behind/);
  assert.match(describeValue(0, true, false), /level with the computer/);
  assert.match(describeValue(0.25, false, false), /\+0\.25 wins per game/);
  assert.match(describeValue(-1, false, true), /the computer won/);
  // The value counts the points already won: 5 behind now and +0.16 at the end means
  // taking 5.16 more than the computer from the 10 points left.
  const behind = describeValue(0.161, true, false, [0, 5], 10);
  assert.match(behind, /You are 5 points behind now/);
  assert.match(behind, /finish 0\.16 points ahead of the computer/);
  assert.match(behind, /5\.16 points more than the computer from the 10 left/);
  assert.match(describeValue(3, true, false, [4, 1], 6), /3 points ahead now.*as many points as the computer from the 6 left/);
  assert.match(describeValue(-2, true, false, [0, 0], 15), /level now.*2 points fewer than the computer from the 15 left/);
  assert.equal(describeResult([9, 6]), 'You win, 9 to 6.');
  assert.equal(describeResult([3, 3]), 'A draw, 3 to 3.');
  assert.equal(describeTrick({ pointCard: 5, cards: [2, 4], winner: 2 }), 'Point card 5: you 2, computer 4: the computer takes 5.');
  assert.match(describeTrick({ pointCard: 1, cards: [3, 3], winner: 0 }), /discarded/);
  assert.equal(cardOf('card 12'), 12);
  assert.deepEqual(nashBars([{ index: 0, name: 'card 2' }, { index: 1, name: 'card 5' }], [0.25, 0.75]), [{ card: 2, p: 0.25 }, { card: 5, p: 0.75 }]);
});

/** A fake GameMatch of Goofspiel(2) that records what is played. */
function fakeMatch() {
  const played = [];
  const hand = (used) => [1, 2].filter((c) => !used.includes(c)).map((c, index) => ({ index, name: `card ${c}` }));
  const state = () => ({
    spec: 'goofspiel:cards=2,order=descending,returns=pd',
    turn: played.length,
    terminal: played.length > 0,
    actions: played.length ? [[], []] : [hand([]), hand([])],
    position: null,
    tricks: [],
    points: [0, 0],
    result: null,
  });
  return {
    played,
    state,
    play(a1, a2) { played.push([a1, a2]); return state(); },
    value: () => played.length * 10,
    solution: () => ({ value: 0, row: [0.5, 0.5], col: [0.5, 0.5], matrix: [] }),
  };
}

test('a turn asks the search with the history so far, plays both cards and keeps the Nash bars', async () => {
  const m = fakeMatch();
  const asked = [];
  const g = new GoofspielMatch({
    newMatch: () => m,
    spec: 'x',
    seed: 7,
    search: async (req) => { asked.push(req); return { action: 1, name: 'card 2' }; },
  });
  assert.equal(g.view().value, 0);
  await assert.rejects(() => g.play(3), /not in your hand/);
  const v = await g.play(1);
  assert.deepEqual(m.played, [[0, 1]]);
  assert.deepEqual(asked, [{ spec: 'goofspiel:cards=2,order=descending,returns=pd', history: [], tactic: DEFAULT_P2, seed: 7 }]);
  assert.equal(v.value, 10);
  assert.deepEqual(v.lastCards, [1, 2]);
  assert.deepEqual(v.lastNash, [{ card: 1, p: 0.5 }, { card: 2, p: 0.5 }]);
  assert.equal(v.pointDifference, true);
});

const pkgDir = fileURLToPath(new URL('../../www/pkg/', import.meta.url));
const hasPkg = existsSync(`${pkgDir}smcts_dogfight.js`) && existsSync(`${pkgDir}smcts_dogfight_bg.wasm`);

/** The web build of the wasm, initialised from its file. */
async function loadWasm() {
  const wasm = await import('../../www/pkg/smcts_dogfight.js');
  await wasm.default({ module_or_path: readFileSync(`${pkgDir}smcts_dogfight_bg.wasm`) });
  return wasm;
}

test('wasm: a whole Goofspiel(5) match, the value after each turn that of the solved position', { skip: hasPkg ? false : 'www/pkg not built' }, async () => {
  const wasm = await loadWasm();
  // The search as the worker runs it: the match replayed, then searched for player 2.
  const search = async ({ spec, history, tactic, seed }) => {
    const m = new wasm.GameMatch(spec);
    for (const [a1, a2] of history) m.play(a1, a2);
    const r = m.search(2, tactic, seed);
    m.free();
    return r;
  };
  const g = new GoofspielMatch({ newMatch: (s) => new wasm.GameMatch(s), spec: goofspielSpec({}), search });
  const solved = wasm.solveGame(g.spec);
  assert.equal(g.view().value, solved.value);
  const theirs = [];
  let v = g.view();
  while (!v.state.terminal) {
    const mine = cardOf(v.state.actions[0].at(-1).name);
    const before = v.state.position.hands[1];
    v = await g.play(mine);
    assert.ok(before.includes(v.lastCards[1]), 'the computer plays a card it holds');
    theirs.push(v.lastCards[1]);
    // The value is the solved successor's: replayed independently.
    const check = new wasm.GameMatch(g.spec);
    for (const [a1, a2] of g.history) check.play(a1, a2);
    assert.equal(v.value, check.value());
    check.free();
  }
  const total = v.state.tricks.reduce((s, t) => s + (t.winner ? t.pointCard : 0), 0);
  assert.equal(v.state.points[0] + v.state.points[1], total);
  assert.equal(v.state.tricks.length, 5);
  assert.equal(v.value, v.state.points[0] - v.state.points[1], 'the last value is the result');
  assert.equal(new Set(v.state.tricks.map((t) => t.cards[1])).size, 5, 'every computer card once');
  g.destroy();
});

test('wasm: a game search in the browser is the CLI\'s: the game defaults (no discount, mixed final move), and gameSearch measures its strategy', { skip: hasPkg ? false : 'www/pkg not built' }, async () => {
  const wasm = await loadWasm();
  const m = new wasm.GameMatch('goofspiel:cards=4');
  const r = m.search(2, 'smcts:policy=rm,iterations=300', 3);
  m.free();
  // The dogfight's defaults (discount 0.8 over 10 steps, the most visited move) are
  // not Goofspiel's: the computer would play a pure, exploitable card.
  assert.equal(r.report.finalMove, 'mixed');
  assert.equal(r.report.iterations, 300);
  const g = wasm.gameSearch('brps', 'smcts:policy=rm,iterations=20000', 1);
  assert.match(g.tactic, /policy=rm/);
  assert.match(g.tactic, /discount=1/);
  assert.equal(g.iterations, 20000);
  assert.ok(g.nodes >= 0 && g.nashConv >= 0 && g.nashConv < 0.1, JSON.stringify(g));
  assert.equal(g.exploitability, g.nashConv / 2);
  // Seeded: the same search twice is the same strategy.
  assert.equal(wasm.gameSearch('brps', 'smcts:policy=rm,iterations=20000', 1).nashConv, g.nashConv);
  assert.throws(() => wasm.gameSearch('brps', 'mg', 1), /tactic/);
});

// The native CLI that `cargo test --all-targets` (scripts/test.sh's first step) builds.
const cli = path.join(process.env.CARGO_TARGET_DIR ?? fileURLToPath(new URL('../../target/', import.meta.url)), 'debug', 'dogfight');

test('wasm: gameSearch gives the native CLI\'s NashConv bit for bit (same seed, same draws)', { skip: !hasPkg ? 'www/pkg not built' : !existsSync(cli) ? `${cli} not built (cargo build)` : false }, async () => {
  const wasm = await loadWasm();
  for (const [spec, tactic, seed] of [['brps', 'smcts:policy=rm,iterations=20000', 1], ['goofspiel:cards=4', 'smcts:policy=ucb1,ties=0.01,iterations=5000', 9]]) {
    const native = JSON.parse(execFileSync(cli, ['game', 'exploitability', spec, '--policy', tactic, '--seed', String(seed), '--json'], { encoding: 'utf8' }));
    const here = wasm.gameSearch(spec, tactic, seed);
    assert.equal(here.nashConv, native.nash_conv, `${spec} ${tactic}`);
    assert.equal(here.iterations, native.search.iterations);
  }
});
