// Type-checked (never run) against the generated declarations by scripts/test.sh:
// the JS API's configurations and results have real types, and wrong ones are refused.
import init, {
  Engagement,
  Search,
  runGames,
  summarize,
  solveMatrixGame,
  checkMatrix,
  matrixNote,
  matrixSearch,
  paperPresets,
  mergeReports,
  chooseMove,
  checkTactic,
  snapshotStride,
  describe,
  parseTactic,
  isDogfightError,
  studyCsv,
  frameGeometry,
  explainOutcome,
  matrixPresets,
  solveGame,
  gameSearch,
  checkSeed,
  checkStudy,
  exploitability,
  GameMatch,
  poolLimits,
  setTreeMemoryCeiling,
  goofspielWidget,
  type Decision,
  type EngagementState,
  type GameResult,
  type Summary,
} from "../../www/pkg/smcts_dogfight.js";

/** A trajectory's geometry and the explanation of its outcome are typed. */
export function explained(frames: Float64Array): number {
  const g: Float64Array = frameGeometry(frames, { dMax: 2 });
  const e = explainOutcome(frames, { outcome: "win1", kGame: 70, check: "decision" });
  const held: number = e.closest.reduce((n, a) => n + a.held, 0);
  const limit: number = e.conditions[0]?.min ?? e.conditions[0]?.max ?? 0;
  const stride: number = describe().geometryStride + describe().winConditions.length;
  // @ts-expect-error an outcome is one of the four codes
  explainOutcome(frames, { outcome: "won" });
  return g.length + held + limit + stride + (e.winner ?? 0);
}

/** The description, the parsed tactic and errors are typed: no `unknown` where the shape is known. */
export function typed(results: GameResult[]): number {
  const d = describe();
  const speed = d.aircraft.find((f) => f.key === "speed");
  const lo: number = speed?.range.min ?? 0;
  const opt = d.searchOptions[0];
  const kind: "choice" | "number" | "integer" | "boolean" = opt.kind;
  const p = parseTactic("smcts-m:iterations=100");
  const it = p.options.iterations;
  const presets = paperPresets();
  const c: number = presets.smctsM.memoryMb + presets.aircraft.speed + (presets.smctsM.discount.gamma ?? 0);
  const e = new Engagement();
  const r = e.decide(1, "smcts-m").report;
  const visits: number = r ? r.stats.jointVisits[0] + r.stats.marginals[0][0].visits : 0;
  try {
    new Engagement({ kGame: 0 });
  } catch (err) {
    if (isDogfightError(err)) return err.path.length + err.rule.length;
  }
  // @ts-expect-error: an outcome of a finished game is one of three words
  const o: GameResult["outcome"] = "ongoing";
  // What a page reads instead of its own copies: policy words, case labels, the
  // study limit, a tactic's short options, the core's check of a study.
  const words: string = d.policies[0].label + d.policies[0].short + d.policies[0].score + d.cases[0].label;
  const random: boolean = d.policies[0].random;
  const pairs: [string, string][] = p.shortPairs;
  const games: number = checkStudy({ case: "II", games: 10 }) + d.studyGamesMax;
  // @ts-expect-error: a study needs games
  checkStudy({ case: "I" });
  // @ts-expect-error: not a tactic option
  e.decide(1, { kind: "smcts-m", iterationz: 5 });
  return lo + kind.length + Number(it) + c + visits + studyCsv(results).length + o.length + words.length + Number(random) + pairs.length + games;
}

export async function demo(): Promise<number> {
  await init();
  const e = new Engagement({ seed: 42, rules: { check: "substep" }, aircraft2: { rollRate: 0.39 } });
  const s: EngagementState = e.state();
  const d: Decision = e.decide(1, { kind: "smcts-m", policy: "rm", iterations: 500, final: "mixed" });
  const d2: Decision = e.decide(2, "mg");
  e.step(d.action, d2.action);
  const xs: Float64Array = e.snapshot();
  const best: number | undefined = d.report?.players[0].probabilities[0];
  const search = new Search(e, 1, "smcts-m:iterations=1000", 7);
  const p = search.run(100);
  const done: boolean = p.done;
  const merged = search.merge(search.report());
  const games: GameResult[] = runGames({ case: "II", games: 10, seed: 1 }, 0, 10);
  const sum: Summary = summarize(games);
  const v: number = solveMatrixGame([[0, -1], [-1, 0]]).value;
  const r = matrixSearch([[0, -1, 1], [1, 0, -1], [-1, 1, 0]], { policy: "exp3", iterations: 1000 });
  const k: number = paperPresets().kGame;
  // The matrix mode: the core's games, a search's strategy path, MG's matrix.
  const games0: number[][] = checkMatrix(matrixPresets()[0].matrix);
  // @ts-expect-error a matrix is rows of numbers
  checkMatrix([1, 2]);
  const noteText: string = matrixNote(games0).text;
  const maxActions: number = describe().matrix.maxActions;
  const aircraft: [number, number] = describe().frameAircraft;
  const pathRow: number[] = r.path[r.path.length - 1].row;
  const mgMix: number[] | undefined = new Engagement().mgReasoning(2, "mg")?.strategy;
  // The benchmark games: the solver, NashConv and a match played card by card.
  const gv: number = solveGame("goofspiel:cards=5").value;
  const perDepth: number[] = solveGame("oshi-zumo:coins=5,size=2,min-bid=1").nodesPerDepth;
  const nc: number = exploitability("brps", "uniform").nashConv;
  // @ts-expect-error: the policy is one of uniform, first, solved
  exploitability("brps", "best");
  const gm = new GameMatch("goofspiel:cards=5");
  const card: string = gm.state().actions[0][0].name;
  const after: boolean = gm.play(0, 1).terminal;
  const exact: number = gm.value();
  const mixed: number[] | undefined = gm.solution()?.row;
  const chosen: number = gm.search(2, "smcts:policy=rm,iterations=500", 1).action;
  // @ts-expect-error: a game search takes a tactic string, read as `dogfight game` reads it
  gm.search(2, { kind: "smcts" }, 1);
  const searched: number = gameSearch("brps", "smcts:policy=rm,iterations=1000", 1).nashConv;
  const ceiling: boolean = gameSearch("brps", "smcts", 1).ceilingReached;
  const seed: number = checkSeed(3);
  // The page's bounds: one memory ceiling shared by the pool, the widget's game.
  const share: number = poolLimits(8).treeMemoryMb;
  setTreeMemoryCeiling(share);
  const beat: number = gm.search(2, "smcts", 1, () => {}).report.iterations;
  const widget = goofspielWidget({ cards: "4", returns: null });
  const widgetSpec: string = widget.spec;
  const widgetCards: number = widget.cards + widget.maxCards;
  // @ts-expect-error: the attributes are strings as the page found them
  goofspielWidget({ cards: 4 });
  const pos = gm.state().position;
  const up: number | null | undefined = pos?.game === "goofspiel" ? pos.pointCard : undefined;
  // @ts-expect-error: the state's points are numbers
  const badPoints: string[] = gm.state().points;
  // @ts-expect-error: a preset's note is a string
  const badNote: number = matrixPresets()[0].note;
  const fresh = new Engagement();
  const ghost: Float64Array = fresh.preview([[0, 2], [1, 1]]);
  const seeded: Decision = fresh.decide(1, "random", 3);
  const both = mergeReports([search.report(), search.report()], "smcts-m");
  const m: "left" | "hold" | "right" = chooseMove(both, 1, "smcts-m", 1);
  const name: string = checkTactic({ kind: "smcts", policy: "thompson" });
  const kept: boolean = search.advance("left", m);
  search.reseed(2);
  const stride: number = snapshotStride() + ghost.length + name.length + Number(kept) + seeded.action.length;
  // @ts-expect-error: a preview is a list of index pairs
  fresh.preview("LR");
  // @ts-expect-error: not a maneuver
  const bad: Decision["action"] = "up";
  // @ts-expect-error: not a policy
  e.decide(1, { kind: "smcts-m", policy: "alphazero" });
  // @ts-expect-error: a study needs games
  runGames({ case: "I" }, 0, 1);
  // @ts-expect-error: the check mode is one of two
  new Engagement({ rules: { check: "sometimes" } });
  return s.time + xs.length + (best ?? 0) + Number(done) + merged.iterations + sum.pW1 + v + r.exploitability + k + stride + bad.length;
}

/** Seeing the search: the snapshot, a node opened and a traced iteration are typed. */
export function seen(e: Engagement): number {
  const search = new Search(e, 1, "smcts:iterations=2000", 3);
  search.run(2000);
  const snap = search.treeSnapshot({ maxNodes: 500, minVisits: 2 });
  const parent: number | null | undefined = snap.nodes[1].parent;
  const hidden: number = snap.nodes[0].hiddenVisits + snap.nodes[0].ended;
  const all = search.treeSnapshot();
  const detail = search.nodeDetail([[1, 1]]);
  const bonus: number | null | undefined = detail.players[0][0].exploration;
  const nash: number | undefined = detail.nash?.row[0];
  const t = search.iterateTraced();
  const ghost: Float64Array = e.preview(t.line);
  const value: number = t.playout.value[0] + t.backup[0].players[1].meanAfter;
  // @ts-expect-error: limits are typed
  search.treeSnapshot({ maxNodes: "all" });
  return all.treeNodes + hidden + (parent ?? 0) + (bonus ?? 0) + (nash ?? 0) + ghost.length + value;
}

/** Players are 1 or 2 in every signature and result; the module exports no `start`. */
export function players(e: Engagement, m: typeof import("../../www/pkg/smcts_dogfight.js")): number {
  const p: 1 | 2 = e.decide(2, "mg").report ? 2 : 1;
  // @ts-expect-error: there is no player 3
  e.decide(3, "mg");
  // @ts-expect-error: a Search is for player 1 or 2
  new Search(e, 0, "smcts:iterations=10", 1);
  const why = explainOutcome(new Float64Array(), { outcome: "draw", kGame: 70, check: "decision" });
  const closest: (1 | 2)[] = why.closest.map((a) => a.player);
  const winner: 1 | 2 | null = why.winner;
  // @ts-expect-error: players are the numbers 1 and 2; there is no type of strings "1" | "2"
  type Named = import("../../www/pkg/smcts_dogfight.js").Player;
  // @ts-expect-error: the panic hook is installed when the module starts, by the module
  m.start();
  return p + closest.length + (winner ?? 0);
}
