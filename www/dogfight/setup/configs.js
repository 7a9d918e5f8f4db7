// @ts-check
/**
 * The setup itself (no description needed): its shape, a deep copy, and the core's
 * engagement and study configs made from it.
 */

/**
 * A setup: everything an engagement and a study of it are made from, as the setup
 * form edits it and the URL hash writes it (angles in radians).
 * @typedef {object} Setup
 * @property {string | null} case the paper case it is, if any
 * @property {string} p1 aircraft 1's tactic (the core's tactic syntax)
 * @property {string} p2
 * @property {{ speed: number, rollRate: number, bankMax: number }} aircraft1
 * @property {{ speed: number, rollRate: number, bankMax: number }} aircraft2
 * @property {{ dMin: number, dMax: number, bearingMax: number, angleOffMax: number }} winSet
 * @property {'substep' | 'decision'} check when wins are checked
 * @property {{ x: number, y: number, heading: number, bank: number } | null} start1 null: drawn from the seed
 * @property {{ x: number, y: number, heading: number, bank: number } | null} start2
 * @property {number} seed
 * @property {number} kGame maneuvers before a draw
 * @property {{ weight: number }} shaping
 */

/**
 * A deep copy of a setup (only the setup's own fields; frozen input gives a mutable copy).
 * @param {Setup} s
 * @returns {Setup}
 */
export function cloneSetup(s) {
  const air = (a) => ({ speed: a?.speed, rollRate: a?.rollRate, bankMax: a?.bankMax });
  const start = (t) => (t ? { x: t.x, y: t.y, heading: t.heading, bank: t.bank } : null);
  return {
    case: s?.case ?? null,
    p1: s?.p1,
    p2: s?.p2,
    aircraft1: air(s?.aircraft1),
    aircraft2: air(s?.aircraft2),
    winSet: {
      dMin: s?.winSet?.dMin,
      dMax: s?.winSet?.dMax,
      bearingMax: s?.winSet?.bearingMax,
      angleOffMax: s?.winSet?.angleOffMax,
    },
    check: s?.check,
    start1: start(s?.start1),
    start2: start(s?.start2),
    seed: s?.seed,
    kGame: s?.kGame,
    shaping: { weight: s?.shaping?.weight },
  };
}

const aircraftConfig = (a) => ({ speed: a.speed, rollRate: a.rollRate, bankMax: a.bankMax });
const winSetConfig = (w) => ({ dMin: w.dMin, dMax: w.dMax, bearingMax: w.bearingMax, angleOffMax: w.angleOffMax });

/**
 * The wasm `EngagementConfig` of a setup: `{ aircraft1, aircraft2, rules: { winSet,
 * check, shaping }, start1?, start2?, seed, kGame }` (starts only when both are set).
 * @param {Setup} setup
 * @returns {import('../../pkg/smcts_dogfight.js').EngagementConfig}
 */
export function toEngagementConfig(setup) {
  /** @type {import('../../pkg/smcts_dogfight.js').EngagementConfig} */
  const c = {
    aircraft1: aircraftConfig(setup.aircraft1),
    aircraft2: aircraftConfig(setup.aircraft2),
    rules: { winSet: winSetConfig(setup.winSet), check: setup.check, shaping: { weight: setup.shaping.weight } },
    seed: setup.seed,
    kGame: setup.kGame,
  };
  if (setup.start1 && setup.start2) {
    c.start1 = { ...setup.start1 };
    c.start2 = { ...setup.start2 };
  }
  return c;
}

/**
 * The wasm `StudyConfig` of a setup for `games` games: `{ p1, p2, aircraft1,
 * aircraft2, winSet, shaping, check, kGame, games, seed }` (a study draws its own
 * starts). `games` goes as given: the core says what it must be.
 * @param {Setup} setup
 * @param {number} games
 * @returns {import('../../pkg/smcts_dogfight.js').StudyConfig}
 */
export function toStudyConfig(setup, games) {
  return {
    p1: setup.p1,
    p2: setup.p2,
    aircraft1: aircraftConfig(setup.aircraft1),
    aircraft2: aircraftConfig(setup.aircraft2),
    winSet: winSetConfig(setup.winSet),
    shaping: { weight: setup.shaping.weight },
    check: setup.check,
    kGame: setup.kGame,
    games,
    seed: setup.seed,
  };
}
