// @ts-check
/**
 * The messages between the pool (pool.js) and its workers (worker.js), as types, and
 * the two values both sides of a task share: decorrelated seeds and the cancellation
 * error. Every request is `{ type, id, ... }`; every reply carries the request's `id`.
 *
 * While a request runs the worker also sends `beat` at least every `heartbeatMs`
 * (progress counts as a beat), from inside long wasm calls too (runGames and
 * replayGame call back), so that the pool can tell a long task from a dead or hung
 * worker. A worker whose wasm instance trapped is poisoned for good: it sends `fatal`
 * once and answers every later request with `error { fatal: true }`, and the pool
 * replaces it. Every ready, pong, beat, progress, result and error carries `memory`,
 * the bytes of the instance's wasm memory (which never shrinks): the pool replaces a
 * worker that grew large once its searches are given back.
 */

/** @typedef {import('../pkg/smcts_dogfight.js').StudyConfig} StudyConfig */

/**
 * A request from the pool. Replies, by type:
 * - `init` -> `ready { version }`; `treeMemoryMb` is this worker's share of the page's
 *   memory, the ceiling of every tree it builds.
 * - `ping` -> `pong` (while idle; the pool's liveness check).
 * - `decide` -> `progress { iterations, nodes, tree? }`* then `result { decision }`
 *   (a tactic without search) or `result { report, progress, tree? }` (SMCTS); `tree`,
 *   a packed snapshot of the top of the tree at most every TREE_MS, when the request
 *   has `tree: true` and the core can take one.
 * - `node` -> `result { detail }`: wasm Search.nodeDetail of the node at `path` in the
 *   tree of `owner`'s `player`'s last decision with `tree: true` at `moves`.
 * - `step` -> `result { trace, tree, report }`: one more iteration of the step search
 *   of `player` (wasm Search.iterateTraced) with the tree after it; a worker that does
 *   not hold that search at `done` iterations rebuilds it from the seed first (the
 *   same iterations).
 * - `step-end` -> `result {}` (the step search is freed).
 * - `games` -> `progress { done, maneuvers }`* then `result { results }`: `done`
 *   games of the slice finished, `maneuvers` the joint maneuvers the game in play has
 *   flown (0 between games), a GamesProgress.
 * - `matrix` -> `progress { points }`* then `result { points }`.
 * - `replay` -> `result { replay }` (one study game's frames).
 * - `summarize` then `part { items }`* until `count` items have come -> `result { summary }`.
 * - `game` -> `result { state, value, answer? }`: a match of a game spec replayed from
 *   its joint actions; with `turn`, player 2's action searched (GameMatch.search,
 *   beating) and played with a1, `answer { action, name, iterations, stage }` where
 *   stage is the solved stage game before the turn; then the state and its exact value.
 * - `reclaim` -> `result { holding }`: frees the searches the owners' decisions and
 *   steps keep; `holding`, how many searches of others are still kept.
 * - `cancel` -> the running request `target` stops and replies `error { cancelled: true }`.
 * - `test-hook` -> a fault on purpose, for the tests of the pool's recovery; ignored
 *   unless init had `testHooks: true`.
 * @typedef {{ id?: number } & (
 *   | { type: 'init', heartbeatMs?: number, testHooks?: boolean, treeMemoryMb?: number, module?: string, wasm?: unknown }
 *   | { type: 'ping' }
 *   | { type: 'decide', owner?: string, config: unknown, moves: unknown, player: 1 | 2, tactic: string, seed: number, search?: unknown, tree?: boolean }
 *   | { type: 'node', owner?: string, config: unknown, player: 1 | 2, moves: unknown, path: number[] }
 *   | { type: 'step', owner?: string, config: unknown, moves: unknown, player: 1 | 2, tactic: string, seed: number, done: number }
 *   | { type: 'step-end', owner?: string, player: 1 | 2 }
 *   | { type: 'games', study: StudyConfig, from: number, to: number }
 *   | { type: 'matrix', matrix: number[][], policy: string, schedule: number[], final?: string, seed?: number }
 *   | { type: 'replay', study: StudyConfig, index: number }
 *   | { type: 'summarize', count: number }
 *   | { type: 'part', items: unknown[] }
 *   | { type: 'game', spec: string, history: unknown[], turn?: { a1: number, tactic: string, seed: number } }
 *   | { type: 'reclaim', owners: string[] }
 *   | { type: 'cancel', target: number }
 *   | { type: 'test-hook', hook: string }
 * )} Request
 */

/**
 * A message from a worker: the reply to request `id` (`result`, `error`, `progress`,
 * `beat`), or `ready`, `pong` and `fatal`. `memory`: the instance's wasm memory (bytes).
 * @typedef {{ id?: number, memory?: number } & (
 *   | { type: 'ready', version: string }
 *   | { type: 'pong' }
 *   | { type: 'beat' }
 *   | { type: 'progress', [k: string]: unknown }
 *   | { type: 'result', [k: string]: unknown }
 *   | { type: 'error', message: string, cancelled?: boolean, fatal?: boolean }
 *   | { type: 'fatal', message: string }
 * )} Reply
 */

/**
 * The progress of a `games` request (a study slice): games finished and how far the
 * game in play has flown.
 * @typedef {{ done: number, maneuvers: number }} GamesProgress
 */

/** A 32-bit mix of a few integers: decorrelated seeds for workers and decisions. */
export function mixSeed(...parts) {
  let h = 0x9e3779b9;
  for (const p of parts) {
    let x = Math.floor(Math.abs(Number(p) || 0));
    // fold in the high bits of numbers above 2^32 too
    for (const word of [x % 0x100000000, Math.floor(x / 0x100000000)]) {
      h = Math.imul(h ^ word, 0x85ebca6b);
      h ^= h >>> 13;
      h = Math.imul(h, 0xc2b2ae35);
      h ^= h >>> 16;
    }
  }
  return h >>> 0;
}

/** An error that means the work was cancelled, not that it failed. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
    this.cancelled = true;
  }
}
