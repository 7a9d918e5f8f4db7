// Tests of www/goofspiel/goofspiel.js: the words, the turn order against a fake worker, and,
// when the wasm web build is in www/pkg, the widget's attributes as the core reads them
// and a whole Goofspiel(5) match on the real GameMatch with each turn worked out as
// www/engine/worker.js's `game` request works it out (tests/www/worker.test.mjs runs that
// request itself). Run with `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { GoofspielMatch, describeValue, describeResult, describeTrick, cardOf, signed, nashBars } from '../../www/goofspiel/goofspiel.js';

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

/** A fake worker for Goofspiel(2): the position after `history` (a turn played when
 * asked), what it was asked, and a way to hold its answers. */
function fakeWorker() {
  const asked = [];
  const hand = (used) => [1, 2].filter((c) => !used.includes(c)).map((c, index) => ({ index, name: `card ${c}` }));
  const stateAt = (turns) => ({
    spec: 'goofspiel:cards=2,order=descending,returns=pd',
    turn: turns,
    terminal: turns > 0,
    actions: turns ? [[], []] : [hand([]), hand([])],
    position: null,
    tricks: [],
    points: [0, 0],
    result: null,
  });
  let held = null;
  const ask = (req) => {
    asked.push(structuredClone(req));
    const turns = req.history.length + (req.turn ? 1 : 0);
    const answer = req.turn ? { action: 1, name: 'card 2', iterations: 5, stage: { value: 0, row: [0.5, 0.5], col: [0.5, 0.5], matrix: [] } } : null;
    const position = { state: stateAt(turns), value: turns * 10, answer };
    if (!held) return Promise.resolve(position);
    return new Promise((resolve) => held.push(() => resolve(position)));
  };
  return { asked, ask, hold: () => { held = []; }, answerHeld: () => held.splice(0).forEach((f) => f()) };
}

const SPEC = 'goofspiel:cards=2,order=descending,returns=pd';

test('a turn is worked out in the worker: the history so far and the turn, then both cards and the Nash bars', async () => {
  const w = fakeWorker();
  const g = new GoofspielMatch({ spec: SPEC, tactic: 'smcts:iterations=5', seed: 7, ask: w.ask });
  assert.throws(() => g.view(), /not started/);
  const v0 = await g.start();
  assert.equal(v0.value, 0);
  assert.deepEqual(w.asked, [{ spec: SPEC, history: [] }], 'the start is asked of the worker too (its exact value)');
  await assert.rejects(() => g.play(3), /not in your hand/);
  const v = await g.play(1);
  assert.deepEqual(w.asked[1], { spec: SPEC, history: [], turn: { a1: 0, tactic: 'smcts:iterations=5', seed: 7 } });
  assert.deepEqual(g.history, [[0, 1]]);
  assert.equal(v.value, 10);
  assert.deepEqual(v.lastCards, [1, 2]);
  assert.deepEqual(v.lastNash, [{ card: 1, p: 0.5 }, { card: 2, p: 0.5 }]);
  assert.equal(v.pointDifference, true);
});

test('a new game while the computer searches drops that turn', async () => {
  const w = fakeWorker();
  const g = new GoofspielMatch({ spec: SPEC, tactic: 'smcts:iterations=5', ask: w.ask });
  await g.start();
  w.hold();
  const turn = g.play(2);
  assert.equal(g.busy, true);
  const again = g.restart();
  w.answerHeld();
  await assert.rejects(turn, (err) => err.cancelled === true, 'the old turn is superseded');
  const v = await again;
  assert.equal(g.busy, false);
  assert.deepEqual(g.history, [], 'nothing of the old turn was played');
  assert.equal(v.state.turn, 0);
  assert.equal(v.lastCards, null);
});

const pkgDir = fileURLToPath(new URL('../../www/pkg/', import.meta.url));
const hasPkg = existsSync(`${pkgDir}smcts_dogfight.js`) && existsSync(`${pkgDir}smcts_dogfight_bg.wasm`);

/** The web build of the wasm, initialised from its file. */
async function loadWasm() {
  const wasm = await import('../../www/pkg/smcts_dogfight.js');
  await wasm.default({ module_or_path: readFileSync(`${pkgDir}smcts_dogfight_bg.wasm`) });
  return wasm;
}

test('wasm: the core reads the widget\'s attributes: the card limit, the returns, a game search within a turn\'s budget', { skip: hasPkg ? false : 'www/pkg not built' }, async () => {
  const wasm = await loadWasm();
  const g = wasm.goofspielWidget({});
  assert.equal(g.spec, 'goofspiel:cards=5,order=descending,returns=pd');
  assert.equal(g.cards, 5);
  assert.match(g.tactic, /^smcts/);
  assert.equal(wasm.goofspielWidget({ cards: ' 4 ', returns: 'WL', p2: null }).spec, 'goofspiel:cards=4,order=descending,returns=wl');
  assert.equal(wasm.goofspielWidget({ cards: '+4' }).cards, 4, 'the core reads the number');
  /** The attribute a refusal names. */
  const refused = (attrs) => {
    try {
      wasm.goofspielWidget(attrs);
    } catch (err) {
      assert.ok(wasm.isDogfightError(err), `a DogfightError: ${err}`);
      return err.path;
    }
    return null;
  };
  // Past the widget's cap, however it is spelled.
  for (const cards of ['+16', '+8', '6', '16', ' 8 ', '0', 'x', '5,order=ascending']) assert.equal(refused({ cards }), 'cards', `cards="${cards}"`);
  assert.match((() => { try { wasm.goofspielWidget({ cards: '+8' }); } catch (e) { return e.message; } return ''; })(), new RegExp(`at most ${g.maxCards} cards`));
  assert.equal(refused({ returns: 'sometimes' }), 'returns');
  // What the game mode plays: game search tactics, not the dogfight's MG.
  for (const p2 of ['mg', 'mg2', 'greedy', 'hold']) assert.equal(refused({ p2 }), 'p2', `p2="${p2}"`);
  assert.equal(refused({ p2: `smcts:policy=rm,iterations=${g.maxIterations + 1}` }), 'p2.iterations');
  assert.equal(refused({ p2: 'smcts:policy=rm,iterations=10000000000' }), 'p2.iterations');
  assert.equal(refused({ p2: `smcts:time-ms=${g.maxTimeMs + 1}` }), 'p2.time-ms');
  assert.equal(refused({ p2: `smcts:policy=rm,iterations=${g.maxIterations}` }), null);
});

test('wasm: a whole Goofspiel(5) match, each turn worked out by the worker, the value after each turn that of the solved position', { skip: hasPkg ? false : 'www/pkg not built' }, async () => {
  const wasm = await loadWasm();
  const { spec, tactic } = wasm.goofspielWidget({});
  // The turn as worker.js works it out: the match replayed, searched, played, solved.
  const ask = async ({ spec: s, history, turn }) => {
    const m = new wasm.GameMatch(s);
    for (const [a1, a2] of history) m.play(a1, a2);
    let answer = null;
    if (turn) {
      const stage = m.solution();
      const r = m.search(2, turn.tactic, turn.seed);
      m.play(turn.a1, r.action);
      answer = { action: r.action, name: r.name, iterations: r.report.iterations, stage };
    }
    const position = { state: m.state(), value: m.value(), answer };
    m.free();
    return position;
  };
  const g = new GoofspielMatch({ spec, tactic, ask });
  const solved = wasm.solveGame(g.spec);
  let v = await g.start();
  assert.equal(v.value, solved.value);
  const theirs = [];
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
