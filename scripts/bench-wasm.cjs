// The engine under wasm in Node: the figures of `dogfight bench` for the same work
// (paper settings; M_tree = 9 plus 10,000 iterations per search). Run by
// scripts/bench-wasm.sh, which builds the Node package first.
const m = require(require('path').resolve(process.argv[2]));
function time(label, n, f) {
  const t0 = performance.now();
  let work = 0;
  for (let i = 0; i < n; i++) work += f(i);
  const dt = performance.now() - t0;
  return { label, ms: dt, per: dt / n, work };
}
const engines = [];
for (let s = 0; s < 64; s++) engines.push(new m.Engagement({ seed: s }));
for (const [kind, playout] of [['smcts', 'random'], ['smcts-g', 'greedy'], ['smcts-m', 'matrix']]) {
  const r = time(kind, 20, i => {
    const d = engines[i % 64].decide(1, { kind, nodes: 9, iterations: 10000 });
    return d.report.iterations;
  });
  console.log(`${playout}PlayoutIterationsPerSecond ${(r.work / (r.ms / 1000)).toFixed(0)}`);
}
const r = time('paper', 2000, i => { engines[i % 64].decide(1, 'smcts-m'); return 1; });
console.log(`paperDecisionMs ${r.per.toFixed(4)}`);
// The same decision without building the JS report object: the engine alone
// (Search.run to the budget, then the final move), as `dogfight bench` measures it.
const q = time('engine', 2000, i => {
  const s = new m.Search(engines[i % 64], 1, 'smcts-m', i);
  s.run(1000);
  s.best();
  s.free();
  return 1;
});
console.log(`paper_decision_engine_only_ms ${q.per.toFixed(4)}`);
