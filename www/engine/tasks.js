// @ts-check
/**
 * The pool's two tasks that fan out over its workers: a root-parallel decision (each
 * worker searches the same position from its own seed; the page merges the reports
 * and the trees) and a Monte Carlo study cut into slices of games. Built on the
 * pool's `run`, so what a worker that dies was doing is queued again as ever.
 */

import { mixSeed } from './protocol.js';

/**
 * What the tasks use of the pool (pool.js `Pool`; named by shape, so that tasks.js
 * does not import pool.js, which imports it).
 * @typedef {{ size: number, wasm: typeof import('../pkg/smcts_dogfight.js'), run: (msg: import('./protocol.js').Request, opts?: any) => Promise<any>, cancel: (group?: string) => void }} PoolLike
 */

/**
 * One decision. `req`: `{ config, moves, player, tactic, seed, workers? }` (moves =
 * the joint maneuvers flown so far). A search tactic runs on `workers` workers (all
 * by default) from seeds derived from `seed`, and their reports are merged.
 * Resolves with `{ action, report, parsed, elapsedMs, workers }` (`parsed`: the
 * tactic as the core reads it, `parseTactic`).
 */
/**
 * @param {PoolLike} pool
 * @param {{ owner?: string, config: unknown, moves: unknown, player: 1 | 2, tactic: string, seed: number, workers?: number }} req
 * @param {{ onProgress?: (p: { iterations: number, tree?: import('../pkg/smcts_dogfight.js').TreeSnapshot, elapsedMs: number, workers: number }) => void, group?: string }} [opts]
 * @returns {Promise<{ action: import('../pkg/smcts_dogfight.js').Maneuver, report: import('../pkg/smcts_dogfight.js').SearchReport | null, parsed: import('../pkg/smcts_dogfight.js').ParsedTactic, elapsedMs: number, workers: number, tree?: import('../pkg/smcts_dogfight.js').TreeSnapshot }>}
 */
export async function decide(pool, req, { onProgress, group } = {}) {
  const t0 = performance.now();
  const parsed = pool.wasm.parseTactic(req.tactic);
  const base = { type: /** @type {const} */ ('decide'), owner: req.owner, config: req.config, moves: req.moves, player: req.player, tactic: req.tactic };
  if (!parsed.search) {
    const r = await pool.run({ ...base, seed: req.seed }, { group, urgent: true });
    return { ...r.decision, parsed, elapsedMs: performance.now() - t0, workers: 1 };
  }
  const n = Math.max(1, Math.min(pool.size, req.workers ?? pool.size));
  const seen = new Array(n).fill(0);
  /** Each worker's latest tree snapshot: merged into one tree (wasm mergeTreeSnapshots). */
  const trees = new Array(n).fill(undefined);
  const parts = await Promise.all(Array.from({ length: n }, (_, i) => pool.run(
    { ...base, seed: mixSeed(req.seed, i), tree: true },
    {
      group,
      urgent: true,
      prefer: i, // the same worker each time, so that a reused tree is found again
      onProgress: (p) => {
        seen[i] = p.iterations;
        if (p.tree) trees[i] = p.tree;
        // The first worker's snapshots set the pace: the others' latest are merged
        // into each of its, so the merge runs once per snapshot interval whatever n.
        const tree = i === 0 && p.tree ? mergeTrees(pool, trees) : undefined;
        onProgress?.({ iterations: seen.reduce((a, b) => a + b, 0), tree, elapsedMs: performance.now() - t0, workers: n });
      },
      onRestart: () => { seen[i] = 0; trees[i] = undefined; },
    },
  )));
  const reports = parts.map((p) => p.report);
  const report = n > 1 ? pool.wasm.mergeReports(reports, req.tactic) : reports[0];
  const action = pool.wasm.chooseMove(report, req.player, req.tactic, mixSeed(req.seed, 0xfeed));
  const tree = mergeTrees(pool, parts.map((p) => p.tree));
  return { action, report, parsed, elapsedMs: performance.now() - t0, workers: n, tree };
}

/** One tree (a TreeSnapshot) from the workers' packed snapshots of the same
 * position, those they have: merged and unpacked by the core (one alone is
 * unpacked), cut to the core's default bound as the workers cut theirs. */
function mergeTrees(pool, trees) {
  const have = trees.filter(Boolean);
  return have.length ? pool.wasm.mergeTreeSnapshots(have) : undefined;
}

/**
 * A Monte Carlo study across the pool: resolves with every game's result in index
 * order. `onProgress` after each report of a worker: `done` games finished, `inPlay`
 * the joint maneuvers flown so far by the games still in play, `reporting` how many
 * slices have told any progress and `busy` how many run at once (the pool's size, or
 * fewer slices): what a page needs to see a long study move before its first game ends.
 * @typedef {{ done: number, games: number, inPlay: number, reporting: number, busy: number }} StudyProgress
 */
/**
 * @param {PoolLike} pool
 * @param {import('../pkg/smcts_dogfight.js').StudyConfig} config
 * @param {{ onProgress?: (p: StudyProgress) => void, group?: string }} [opts]
 * @returns {Promise<import('../pkg/smcts_dogfight.js').GameResult[]>}
 */
export async function study(pool, config, { onProgress, group } = {}) {
  const games = config.games;
  // Small slices balance the load and lose little when a worker dies; big studies
  // get bigger ones, so that the page is not flooded with messages.
  const most = Math.max(5, Math.ceil(games / 2000));
  const slice = Math.max(1, Math.min(most, Math.ceil(games / (pool.size * 6))));
  const busy = Math.min(pool.size, Math.ceil(games / slice));
  // Running totals: summing every slice on each update would cost O(slices) each.
  let done = 0;
  let inPlay = 0;
  /** @type {Map<number, import('./protocol.js').GamesProgress>} */
  const bySlice = new Map();
  const report = (/** @type {number} */ from, /** @type {import('./protocol.js').GamesProgress | null} */ p) => {
    const was = bySlice.get(from);
    const now = p ?? { done: 0, maneuvers: 0 };
    done += now.done - (was?.done ?? 0);
    inPlay += now.maneuvers - (was?.maneuvers ?? 0);
    if (p) bySlice.set(from, now);
    else bySlice.delete(from);
    onProgress?.({ done, games, inPlay, reporting: bySlice.size, busy });
  };
  const slices = [];
  for (let from = 0; from < games; from += slice) {
    const to = Math.min(games, from + slice);
    slices.push(pool.run({ type: 'games', study: config, from, to }, {
      group,
      onProgress: (p) => report(from, { done: Number(p.done) || 0, maneuvers: Number(p.maneuvers) || 0 }),
      onRestart: () => report(from, null),
    }).then((r) => { report(from, { done: to - from, maneuvers: 0 }); return r.results; }));
  }
  try {
    return (await Promise.all(slices)).flat();
  } catch (err) {
    pool.cancel(group);
    throw err;
  }
}
