// The calls of fuzz.test.mjs's edge-payoff test, in a worker that the test can stop:
// every entry point that takes payoffs or a game spec, on matrices at the edges of f64,
// under every selection policy that describe() lists. Posts what it found.
import { createRequire } from 'node:module';
import { parentPort, workerData } from 'node:worker_threads';

const require = createRequire(import.meta.url);
const wasm = require(workerData.path);

const found = [];
const walk = (x) => {
  if (x && typeof x === 'object') {
    if (x.key === 'policy' && Array.isArray(x.choices)) found.push(...x.choices.map((c) => c.value));
    for (const v of Object.values(x)) walk(v);
  }
};
walk(wasm.describe());
const policies = [...new Set(found)];

const matrices = [
  [[1e308, -1e308]],
  [[1e308, -1e308], [-1e308, 1e308]],
  [[9e307, -9e307], [-9e307, 9e307]],
  [[9e307, 0], [0, 9e307]],
  [[1e308, 1.7e308], [1.5e308, 1e308]],
  [[1e-300, -1e-300], [-1e-300, 1e-300]],
  [[5e-324, -5e-324], [-5e-324, 5e-324]],
  [[1e12, 1], [1, 0]],
];
const bad = [];
let results = 0;
let refusals = 0;

// Every number anywhere in `x` is finite, and the `required` keys hold numbers (not
// null, not missing).
const finite = (label, x, required) => {
  const seen = [];
  const visit = (v, at) => {
    if (typeof v === 'number' && !Number.isFinite(v)) seen.push(`${at} = ${v}`);
    else if (v && typeof v === 'object') for (const [k, w] of Object.entries(v)) visit(w, `${at}.${k}`);
  };
  visit(x, '');
  for (const k of required) {
    if (typeof x?.[k] !== 'number') seen.push(`${k} is ${x?.[k]}`);
  }
  if (seen.length) bad.push(`${label}: ${seen.join(', ')}`);
};

const call = (label, f, required = []) => {
  // Where a hang stops, the test says which call it was.
  parentPort.postMessage({ last: label, progress: true });
  let r;
  try {
    r = f();
  } catch (err) {
    if (wasm.isDogfightError(err)) refusals += 1;
    else bad.push(`${label}: threw ${err?.message ?? err}`);
    return;
  }
  results += 1;
  finite(label, r, required);
};

for (const m of matrices) {
  const spec = `matrix:${JSON.stringify(m)}`;
  call(`solveMatrixGame ${spec}`, () => wasm.solveMatrixGame(m), ['value']);
  call(`solveGame ${spec}`, () => wasm.solveGame(spec), ['value']);
  for (const p of ['uniform', 'first', 'solved']) {
    call(`exploitability ${spec} ${p}`, () => wasm.exploitability(spec, p), ['nashConv', 'exploitability']);
  }
  for (const policy of policies) {
    call(`matrixSearch ${spec} ${policy}`, () => wasm.matrixSearch(m, { policy, iterations: 300 }), [
      'exploitability',
      'value',
    ]);
    const t = `smcts:policy=${policy},iterations=300`;
    call(`gameSearch ${spec} ${t}`, () => wasm.gameSearch(spec, t, 1), ['nashConv', 'exploitability']);
    let g;
    try {
      g = new wasm.GameMatch(spec);
    } catch (err) {
      if (wasm.isDogfightError(err)) refusals += 1;
      else bad.push(`new GameMatch ${spec}: threw ${err?.message ?? err}`);
      continue;
    }
    call(`GameMatch.value ${spec}`, () => ({ value: g.value() }), ['value']);
    call(`GameMatch.solution ${spec}`, () => g.solution(), ['value']);
    call(`GameMatch.search ${spec} ${t}`, () => g.search(1, t, 2));
    call(`GameMatch.play ${spec}`, () => g.play(0, 0));
    call(`GameMatch.value after play ${spec}`, () => ({ value: g.value() }), ['value']);
    g.free();
  }
}
// A 10 MB input is refused with a short message that says it quotes an excerpt.
const huge = 'x'.repeat(10_000_000);
for (const [label, f] of [
  ['solveGame', () => wasm.solveGame(huge)],
  ['solveGame options', () => wasm.solveGame(`oshi-zumo:coins=${huge}`)],
  ['solveGame matrix', () => wasm.solveGame(`matrix:[[1]]${huge}`)],
  ['exploitability', () => wasm.exploitability('brps', huge)],
  ['gameSearch', () => wasm.gameSearch('brps', `smcts:${huge}=1`, 1)],
  ['new GameMatch', () => new wasm.GameMatch(`goofspiel:order=${huge}`)],
  ['parseTactic', () => wasm.parseTactic(`smcts:iterations=${huge}`)],
  ['matrixSearch', () => wasm.matrixSearch([[1]], { policy: huge })],
]) {
  parentPort.postMessage({ last: label, progress: true });
  try {
    f();
    bad.push(`${label}: a 10 MB input was accepted`);
  } catch (err) {
    const m = String(err?.message);
    if (!wasm.isDogfightError(err)) bad.push(`${label}: threw ${m.slice(0, 200)}`);
    else if (m.length > 1000 || (m.includes('x'.repeat(200)) && !m.includes('cut'))) {
      bad.push(`${label}: a message of ${m.length} characters: ${m.slice(0, 200)}`);
    }
  }
}
parentPort.postMessage({ bad, results, refusals, policies, matrices: matrices.length });
