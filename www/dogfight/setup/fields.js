// @ts-check
/**
 * The hash's fields: key, where the value lives, where the description says what it
 * is (`from`: a list of the description and a key in it), the core's paths that name
 * it in a refusal, and the form's label.
 */

/** @typedef {import('./configs.js').Setup} Setup */

/** @param {1 | 2} i @param {'speed' | 'rollRate' | 'bankMax'} k */
const aircraftField = (i, k) => ({
  get: (s) => s[`aircraft${i}`][k],
  set: (s, v) => { s[`aircraft${i}`][k] = v; },
  from: /** @type {const} */ (['aircraft', k]),
  paths: [`aircraft${i}.${k}`],
});
/** @param {'dMin' | 'dMax' | 'bearingMax' | 'angleOffMax'} k */
const winSetField = (k) => ({
  get: (s) => s.winSet[k],
  set: (s, v) => { s.winSet[k] = v; },
  from: /** @type {const} */ (['winSet', k]),
  paths: [`rules.winSet.${k}`, `winSet.${k}`],
});

/**
 * @typedef {object} FieldSpec
 * @property {string} key the hash key
 * @property {'case' | 'tactic' | 'value' | 'check' | 'start'} type
 * @property {string} label the form's label
 * @property {(s: Setup) => any} get
 * @property {(s: Setup, v: any) => void} set
 * @property {readonly [string, string]} [from] the description's list and key
 * @property {string[]} paths the core's paths of this field (longest match wins)
 * @property {1 | 2} [player] for tactics and starts
 * @property {string} [help] a page's help where the description has none
 */

/** @type {FieldSpec[]} */
export const FIELD_SPECS = [
  { key: 'case', type: 'case', label: 'Paper case', get: (s) => s.case ?? '', set: () => {}, paths: [] },
  { key: 'p1', type: 'tactic', player: 1, label: 'Blue tactic', get: (s) => s.p1, set: (s, v) => { s.p1 = v; }, paths: ['p1'] },
  { key: 'p2', type: 'tactic', player: 2, label: 'Red tactic', get: (s) => s.p2, set: (s, v) => { s.p2 = v; }, paths: ['p2'] },
  ...(/** @type {const} */ ([1, 2])).flatMap((i) => [
    { key: `v${i}`, type: /** @type {const} */ ('value'), label: 'Speed', ...aircraftField(i, 'speed') },
    { key: `roll${i}`, type: /** @type {const} */ ('value'), label: 'Roll rate', ...aircraftField(i, 'rollRate') },
    { key: `bank${i}`, type: /** @type {const} */ ('value'), label: 'Bank limit', ...aircraftField(i, 'bankMax') },
  ]),
  { key: 'dmin', type: 'value', label: 'Range min d_min', ...winSetField('dMin') },
  { key: 'dmax', type: 'value', label: 'Range max d_max', ...winSetField('dMax') },
  { key: 'psi', type: 'value', label: 'Bearing max', ...winSetField('bearingMax') },
  { key: 'phi', type: 'value', label: 'Angle-off max', ...winSetField('angleOffMax') },
  {
    key: 'check', type: 'check', label: 'Win check', get: (s) => s.check, set: (s, v) => { s.check = v; }, paths: ['rules.check', 'check'],
    help: 'When the win sets are tested: after every integration substep (a pass through the zone counts) or only between maneuvers (the paper).',
  },
  { key: 's1', type: 'start', player: 1, label: 'Blue start', get: (s) => s.start1, set: (s, v) => { s.start1 = v; }, paths: ['start1', 'aircraft1.state'] },
  { key: 's2', type: 'start', player: 2, label: 'Red start', get: (s) => s.start2, set: (s, v) => { s.start2 = v; }, paths: ['start2', 'aircraft2.state'] },
  { key: 'seed', type: 'value', label: 'Seed', get: (s) => s.seed, set: (s, v) => { s.seed = v; }, from: ['engagement', 'seed'], paths: ['seed'] },
  { key: 'k', type: 'value', label: 'K_game', get: (s) => s.kGame, set: (s, v) => { s.kGame = v; }, from: ['engagement', 'kGame'], paths: ['kGame'] },
  {
    key: 'w', type: 'value', label: 'Shaping weight w', get: (s) => s.shaping.weight, set: (s, v) => { s.shaping.weight = v; },
    from: ['shaping', 'weight'], paths: ['rules.shaping.weight', 'shaping.weight'],
  },
];

/** The hash keys in their stable order. */
export const HASH_KEYS = Object.freeze(FIELD_SPECS.map((f) => f.key));

/** The keys set together with `key`: the starts go in pairs. */
export const pairOf = (key) => (key === 's1' ? ['s1', 's2'] : [key]);
