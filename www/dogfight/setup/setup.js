// @ts-check
/**
 * The playground's setup, its URL-hash codec and its labels.
 *
 * The whole setup of the page is one plain object (see `Setup`); the URL hash carries
 * it so that a link reproduces the engagement. Everything the engine knows (tactics,
 * search options with their choices, aliases, defaults and ranges, the fields' ranges,
 * units and help, the paper's presets and cases) comes from the engine's description
 * (`describe()` of the wasm), given to `createSetupModel`; what this module adds is
 * the hash's keys and spelling and the form's labels. The module is pure (no DOM, no
 * wasm of its own): it runs in the page and under plain `node`.
 *
 * ```js
 * const model = createSetupModel(wasm.describe(), wasm);
 * const { setup, errors } = model.decodeHash(location.hash, { check });
 * location.hash = model.encodeHash(setup);
 * ```
 *
 * Units inside a setup are the core's: metres, m/s, radians, rad/s. The hash and the
 * form show angles (the description's `angle` fields) in degrees because people read
 * degrees. A field is checked against its range from the description; every rule
 * beyond one field's range (d_max above d_min, a start's bank within its aircraft's
 * limit, ...) is the core's, asked through `decodeHash`'s `check`.
 */

// ---------------------------------------------------------------------------------
// Units and number text

/**
 * Degrees to radians exactly as Rust's `f64::to_radians` computes it
 * (`x * (PI / 180)`), so that 45 deg here is bit for bit the core's 45 deg.
 */
const toRad = (deg) => deg * (Math.PI / 180);
/** Radians to degrees as Rust's `f64::to_degrees` does (`x * (180 / PI)`). */
const toDeg = (rad) => rad * (180 / Math.PI);

/** Longest value accepted in a hash, in characters: a link is no place for essays. */
const MAX_VALUE_LENGTH = 200;
/** Most hash entries read; the setup has 19 keys, so anything far beyond is junk. */
const MAX_ENTRIES = 64;
/** The paper case the page starts from, and its seed. */
const PAGE_CASE = 'II';
const PAGE_SEED = 1;

/**
 * A decimal number as Rust's `f64::from_str` reads it (without inf / NaN, which no
 * range admits anyway): optional sign, digits with an optional point, exponent.
 */
const NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
/** A whole number in a link (seed, game length): plain digits. */
const DIGITS_RE = /^\d+$/;

/** The shortest text that reads back as `x` (JS's own shortest round trip); -0 is 0. */
function numText(x) {
  return Object.is(x, -0) ? '0' : String(x);
}

/**
 * An angle (rad) as degrees for the hash and the form: at most 6 significant digits
 * when that reads back within 1e-9 relative (so 45 deg stays "45", not
 * "45.00000000000001"), else the shortest text that reads back exactly, else full
 * precision.
 */
function angleText(rad) {
  if (typeof rad !== 'number' || !Number.isFinite(rad)) return String(rad);
  if (rad === 0) return '0';
  const deg = toDeg(rad);
  for (let p = 1; p <= 6; p++) {
    const r = Number(deg.toPrecision(p));
    if (Math.abs(toRad(r) - rad) <= 1e-9 * Math.abs(rad)) return numText(r);
  }
  for (let p = 7; p <= 17; p++) {
    const r = Number(deg.toPrecision(p));
    if (toRad(r) === rad) return numText(r);
  }
  // deg -> rad is not onto: the degree value nearest to `rad * 180 / pi` may miss
  // `rad` by an ulp. A neighbour a few ulps away usually hits it exactly.
  for (let step = 1; step <= 4; step++) {
    for (const r of [nextUlp(deg, step), nextUlp(deg, -step)]) {
      if (toRad(r) === rad) return numText(r);
    }
  }
  return numText(deg);
}

/** The double `n` ulps above (n > 0) or below `x` (x finite, non-zero). */
function nextUlp(x, n) {
  const f = new Float64Array([x]);
  const b = new BigInt64Array(f.buffer);
  // For a positive double a larger bit pattern is a larger number; for a negative one
  // it is a more negative number.
  b[0] += BigInt(x > 0 ? n : -n);
  return f[0];
}

/** A bound for a message: whole numbers exactly (a seed's 2^53 - 1), others in 7 digits. */
function boundText(x) {
  return Number.isSafeInteger(x) ? String(x) : numText(Number(x.toPrecision(7)));
}

/**
 * A description range (`{ min, max, minOpen, maxOpen, integer }`, the core's units).
 * @typedef {import('../../pkg/smcts_dogfight.js').Range} Range
 */

/**
 * The rule of a range as a message says it: "must be a number in [0, 90) deg".
 * @param {Range} range in the core's units
 * @param {boolean} angle shown in degrees
 * @param {string} unit the unit shown (for a number)
 */
function rangeRule(range, angle, unit) {
  const conv = (x) => (angle ? toDeg(x) : x);
  const what = range.integer ? 'an integer' : 'a number';
  const r = `must be ${what} in ${range.minOpen ? '(' : '['}${boundText(conv(range.min))}, `
    + `${boundText(conv(range.max))}${range.maxOpen ? ')' : ']'}`;
  return unit && !range.integer ? `${r} ${unit}` : r;
}

/**
 * @param {unknown} v
 * @param {Range} range
 */
function inRange(v, range) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return false;
  if (range.integer && !Number.isInteger(v)) return false;
  if (range.minOpen ? !(v > range.min) : !(v >= range.min)) return false;
  if (range.maxOpen ? !(v < range.max) : !(v <= range.max)) return false;
  return true;
}

/** A value for a message: quoted, control characters escaped, long values cut. */
function shown(value) {
  const s = typeof value === 'string' ? value : String(value);
  const cut = s.length > 60 ? `${s.slice(0, 60)}…` : s;
  return JSON.stringify(cut);
}

/** `key = "value" is not allowed: rule`, the core's wording. */
function notAllowed(key, value, rule) {
  return `${key} = ${shown(value)} is not allowed: ${rule}`;
}

/** A unit as the hash and the form show it: degrees for the core's radians. */
function shownUnit(unit, angle) {
  return angle ? unit.replace(/^rad/, 'deg') : unit;
}

function deepFreeze(o) {
  if (o && typeof o === 'object' && !Object.isFrozen(o)) {
    Object.freeze(o);
    for (const v of Object.values(o)) deepFreeze(v);
  }
  return o;
}

/**
 * A problem with one key: `{ key, value, message }`, and `option` when a tactic's
 * option is at fault (the form puts the message there).
 * @param {string} key
 * @param {string} value
 * @param {string} message
 * @param {string | null} [option]
 * @returns {{ key: string, value: string, message: string, option?: string }}
 */
function errorOf(key, value, message, option = null) {
  const k = String(key);
  const v = String(value);
  const e = {
    key: k.length > 50 ? `${k.slice(0, 50)}…` : k,
    value: v.length > MAX_VALUE_LENGTH ? `${v.slice(0, MAX_VALUE_LENGTH)}…` : v,
    message,
  };
  return option ? { ...e, option } : e;
}

// ---------------------------------------------------------------------------------
// The setup itself (no description needed)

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

// ---------------------------------------------------------------------------------
// The hash's fields: key, where the value lives, where the description says what it
// is (`from`: a list of the description and a key in it), the core's paths that name
// it in a refusal, and the form's label.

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
const FIELD_SPECS = [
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
const pairOf = (key) => (key === 's1' ? ['s1', 's2'] : [key]);

// ---------------------------------------------------------------------------------
// The model: the setup, the hash and the form as the description says

/**
 * What the model needs of the core: its tactic parser and its seeds.
 * @typedef {object} Core
 * @property {(tactic: string | object) => import('../../pkg/smcts_dogfight.js').ParsedTactic} parseTactic
 * @property {() => number} [randomSeed]
 */

/**
 * One field of the form (and of the hash), in the form's units.
 * @typedef {object} FormField
 * @property {string} key the hash key (`roll1`)
 * @property {string} label
 * @property {string} unit as shown: degrees for angles (`deg/s`)
 * @property {'tactic' | 'number' | 'angle' | 'integer' | 'choice' | 'start' | 'case'} type
 * @property {Array<{ value: string, label: string }>} [choices]
 * @property {Range} [range] in the core's units (`angle`: radians)
 * @property {{ min: number, max: number, minOpen: boolean, maxOpen: boolean, integer: boolean }} [shownRange] in the form's units
 * @property {number} [default] the paper's value, core's units
 * @property {string} help
 */

/**
 * A tactic read through the core: its parsed form, the pairs the hash writes (the
 * options that differ from what the core gives without them) and that text.
 * @typedef {{ parsed: import('../../pkg/smcts_dogfight.js').ParsedTactic, pairs: Array<[string, string]>, text: string }} ReadTactic
 */

/**
 * The setup model of an engine description: the paper's cases, the form's fields and
 * options, the hash codec and the field checks, all from `description`; tactics are
 * read by `core.parseTactic` (the wasm's). Throws when the description lacks a field
 * the hash carries.
 * @param {import('../../pkg/smcts_dogfight.js').Description} description
 * @param {Core} core
 */
export function createSetupModel(description, core) {
  const d = description;
  const lists = { aircraft: d.aircraft, winSet: d.winSet, shaping: d.shaping, engagement: d.engagement, start: d.start };
  const infoOf = (list, key) => {
    const f = lists[list]?.find((x) => x.key === key);
    if (!f) throw new Error(`the engine's description has no ${list}.${key}`);
    return f;
  };
  const options = d.searchOptions;
  const optionByKey = new Map(options.map((o) => [o.key, o]));
  const tacticInfo = new Map(d.tactics.map((t) => [t.name, t]));
  const caseNames = d.cases.map((c) => c.name);

  // ---- the paper's cases, each with the page's seed
  const rules = d.presets.rules;
  const air = (a) => ({ speed: a.speed, rollRate: a.rollRate, bankMax: a.bankMax });
  /** @type {Record<string, Setup>} */
  const cases = deepFreeze(Object.fromEntries(d.cases.map((c) => [c.name, {
    case: c.name,
    p1: c.tactics[0],
    p2: c.tactics[1],
    aircraft1: air(c.aircraft[0]),
    aircraft2: air(c.aircraft[1]),
    winSet: { ...rules.winSet },
    check: rules.check,
    start1: null,
    start2: null,
    seed: PAGE_SEED,
    kGame: d.presets.kGame,
    shaping: { weight: rules.shaping.weight },
  }])));
  const defaultSetup = cases[PAGE_CASE] ?? cases[caseNames[0]];

  // ---- the fields, as the form shows them
  const fields = FIELD_SPECS.map((spec) => {
    /** @type {FormField & { spec: FieldSpec, angle: boolean, parts?: any[] }} */
    const f = { spec, key: spec.key, label: spec.label, unit: '', type: 'tactic', help: spec.help ?? '', angle: false };
    if (spec.type === 'value' && spec.from) {
      const info = infoOf(spec.from[0], spec.from[1]);
      f.angle = info.angle;
      f.type = info.range.integer ? 'integer' : info.angle ? 'angle' : 'number';
      f.unit = shownUnit(info.unit, info.angle);
      f.range = info.range;
      const conv = (x) => (info.angle ? Number(toDeg(x).toPrecision(12)) : x);
      f.shownRange = { ...info.range, min: conv(info.range.min), max: conv(info.range.max) };
      f.default = info.default;
      f.help = info.help;
    } else if (spec.type === 'check') {
      f.type = 'choice';
      f.choices = d.check.map((c) => ({ value: c.value, label: c.label }));
    } else if (spec.type === 'case') {
      f.type = 'case';
      f.choices = caseNames.map((n) => ({ value: n, label: n }));
    } else if (spec.type === 'start') {
      f.type = 'start';
      f.parts = d.start;
      f.unit = d.start.map((p) => `${p.key} ${shownUnit(p.unit, p.angle)}`).join(', ');
      f.help = d.start.map((p) => p.help).join(' ');
    }
    return f;
  });
  const fieldByKey = new Map(fields.map((f) => [f.key, f]));
  /** A field by its hash key, for keys known to be hash keys. */
  const field = (key) => /** @type {(typeof fields)[number]} */ (fieldByKey.get(key));

  // ---- tactics, read by the core
  /** @type {Map<string, ReadTactic | { error: Error & { path?: string } }>} */
  const tactics = new Map();
  const sameValue = (a, b) => a === b || (a == null && b == null);
  const valueText = (v) => (typeof v === 'number' ? numText(v) : String(v));
  const textOf = (kind, pairs) => (pairs.length ? `${kind}:${pairs.map(([k, v]) => `${k}=${v}`).join(',')}` : kind);

  /**
   * The options a link writes: in the description's order, each option whose value
   * differs from what the core gives without it, so that defaults (and the core's
   * rules about them: a policy's own constants, the paper budget) stay unwritten.
   * Null when that text does not read back as the tactic (then the core's name is used).
   */
  function shortPairs(parsed) {
    /** @type {Array<[string, string]>} */
    const pairs = [];
    if (!parsed.search) return pairs;
    let now = core.parseTactic(parsed.kind);
    for (const o of options) {
      const want = parsed.options[o.jsKey];
      if (sameValue(now.options[o.jsKey], want) || want === null || want === undefined) continue;
      pairs.push([o.key, valueText(want)]);
      now = core.parseTactic(textOf(parsed.kind, pairs));
    }
    return now.name === parsed.name ? pairs : null;
  }

  /** The description's own check of a parsed tactic's values (its choices and ranges). */
  function checkOptions(parsed) {
    for (const o of options) {
      const v = parsed.options[o.jsKey];
      if (v === null || v === undefined) continue;
      let rule = null;
      if (o.kind === 'choice' && !o.choices.some((c) => c.value === v)) rule = `must be one of ${o.choices.map((c) => c.value).join(', ')}`;
      else if (o.kind === 'boolean' && typeof v !== 'boolean') rule = 'must be true or false';
      else if ((o.kind === 'number' || o.kind === 'integer') && o.range && !inRange(v, o.range)) rule = rangeRule(o.range, false, o.unit);
      if (rule) throw tacticError(o.key, notAllowed(o.key, valueText(v), rule));
    }
  }

  function tacticError(path, message) {
    const e = /** @type {Error & { path: string }} */ (new Error(message));
    e.path = path;
    return e;
  }

  /**
   * A tactic (a string in the core's syntax, or a tactic object) through the core:
   * throws the core's error (its `path` names the option, see `optionOf`).
   * @param {string | object} tactic
   * @returns {ReadTactic}
   */
  function readTactic(tactic) {
    const key = typeof tactic === 'string' ? tactic : JSON.stringify(tactic);
    let r = tactics.get(key);
    if (!r) {
      try {
        const parsed = core.parseTactic(/** @type {any} */ (tactic));
        checkOptions(parsed);
        const pairs = shortPairs(parsed);
        r = { parsed, pairs: pairs ?? [], text: pairs ? textOf(parsed.kind, pairs) : parsed.name };
      } catch (e) {
        r = { error: e instanceof Error ? e : new Error(String(e)) };
      }
      if (tactics.size > 500) tactics.clear();
      tactics.set(key, r);
    }
    if ('error' in r) throw r.error;
    return r;
  }

  /** The tactic's text as the hash writes it, or the text itself if it does not read. */
  function tacticText(text) {
    try {
      return readTactic(text).text;
    } catch {
      return String(text);
    }
  }

  /**
   * The search option a core path names (`time-ms`, `timeMs`, an alias), or null.
   * @param {string} path
   */
  function optionOf(path) {
    const p = String(path ?? '').trim().toLowerCase().replaceAll('_', '-');
    return options.find((o) => o.key === p || o.jsKey.toLowerCase() === p || o.aliases.includes(p)) ?? null;
  }

  /**
   * The form's place for a refusal of the core: the hash key of the field its path
   * names (`aircraft1.rollRate` is `roll1`), and for a tactic the option (`p1.time-ms`
   * is `p1` and `time-ms`); null when no field of the form holds it.
   * @param {string} path
   * @returns {{ key: string, option: string | null } | null}
   */
  function fieldOfPath(path) {
    const p = String(path ?? '');
    let best = null;
    let length = -1;
    for (const f of FIELD_SPECS) {
      for (const q of f.paths) {
        const hit = p === q || p.startsWith(`${q}.`) || p.startsWith(`${q} `);
        if (hit && q.length > length) {
          best = f;
          length = q.length;
        }
      }
    }
    if (!best) return null;
    const rest = p.slice(length + 1);
    const option = best.type === 'tactic' && rest ? optionOf(rest)?.key ?? null : null;
    return { key: best.key, option };
  }

  // ---- one field: its text, and its text read back
  function startText(t) {
    if (!t) return '';
    return `${numText(t.x)},${numText(t.y)},${angleText(t.heading)},${angleText(t.bank)}`;
  }

  /**
   * The text of one field as the hash and the form write it ("" for no start / no case).
   * @param {Setup} setup
   * @param {string} key a hash key
   * @returns {string}
   */
  function fieldText(setup, key) {
    const f = fieldByKey.get(key);
    if (!f) throw new RangeError(`${shown(String(key))} is not a setup key`);
    let v;
    try {
      v = f.spec.get(setup);
    } catch {
      return '';
    }
    switch (f.type) {
      case 'tactic': return tacticText(v);
      case 'angle': return angleText(v);
      case 'number': case 'integer': return typeof v === 'number' ? numText(v) : String(v);
      case 'start': return startText(v);
      default: return v === null || v === undefined ? '' : String(v);
    }
  }

  /**
   * Reads one field's text into the core's units, or returns `{ rule }`.
   * @returns {{ value: any, rule?: undefined } | { rule: string, option?: string }}
   */
  function parseField(f, text) {
    const t = text.trim();
    switch (f.type) {
      case 'tactic': {
        try {
          return { value: readTactic(text).text };
        } catch (e) {
          return { rule: e.message, option: optionOf(e.path)?.key };
        }
      }
      case 'choice': {
        const v = t.toLowerCase();
        const c = d.check.find((x) => x.value === v || x.aliases.includes(v));
        return c ? { value: c.value } : { rule: `must be one of ${d.check.map((x) => x.value).join(', ')}` };
      }
      case 'integer': {
        const v = DIGITS_RE.test(t) ? Number(t) : NaN;
        return inRange(v, f.range) ? { value: v } : { rule: rangeRule(f.range, false, f.unit) };
      }
      case 'number': case 'angle': {
        let v = NUMBER_RE.test(t) ? Number(t) : NaN;
        if (f.angle) v = toRad(v);
        return inRange(v, f.range) ? { value: v === 0 ? 0 : v } : { rule: rangeRule(f.range, f.angle, f.unit) };
      }
      case 'start': {
        const parts = t.split(',').map((p) => p.trim());
        const names = f.parts.map((p) => p.key).join(',');
        if (parts.length !== f.parts.length || !parts.every((p) => NUMBER_RE.test(p))) {
          return { rule: `must be ${f.parts.length} numbers ${names} (${f.unit})` };
        }
        /** @type {Record<string, number>} */
        const value = {};
        for (const [i, p] of f.parts.entries()) {
          const x = Number(parts[i]);
          const v = p.angle ? toRad(x) : x;
          // A start's bank range depends on its aircraft's bank limit: the
          // description's is the paper aircraft's, so the core judges this one.
          if (p.key !== 'bank' && !inRange(v, p.range)) {
            return { rule: `${p.key} ${rangeRule(p.range, p.angle, shownUnit(p.unit, p.angle))}` };
          }
          value[p.key] = v === 0 ? 0 : v;
        }
        return { value };
      }
      default:
        return { rule: 'cannot be set' };
    }
  }

  /**
   * Which paper case a setup is, whatever its seed (compared field by field as the
   * hash writes them), or null. A custom start is never a case.
   * @param {Setup} setup
   * @returns {string | null}
   */
  function matchCase(setup) {
    for (const name of caseNames) {
      if (HASH_KEYS.every((k) => k === 'case' || k === 'seed' || fieldText(setup, k) === fieldText(cases[name], k))) {
        return name;
      }
    }
    return null;
  }

  /**
   * A fresh setup of a paper case with the given seed (default the page's). Throws a
   * `RangeError` on an unknown case; the seed is the core's to judge.
   * @param {string} caseName
   * @param {number} [seed]
   * @returns {Setup}
   */
  function presetSetup(caseName, seed = PAGE_SEED) {
    const name = typeof caseName === 'string' ? caseName.trim().toUpperCase() : '';
    if (!caseNames.includes(name)) {
      throw new RangeError(`case ${shown(String(caseName))} is not a paper case: use one of ${caseNames.join(', ')}`);
    }
    const s = cloneSetup(cases[name]);
    s.seed = seed;
    return s;
  }

  /**
   * Sets one field from its text in the form's units (degrees for angles) and returns
   * `{ setup, error }`: a new setup with the field set and `case` reset to null, or the
   * setup unchanged (a copy) with `error = { key, value, message }`. The field is
   * checked against its own range; the rest is the core's (see `decodeHash`). `s1`/`s2`
   * take "x,y,headingDeg,bankDeg" and need the other start set already; "" for either
   * clears both (starts drawn from the seed).
   * @param {Setup} setup
   * @param {string} key
   * @param {string} text
   * @returns {{ setup: Setup, error: null | { key: string, value: string, message: string } }}
   */
  function setField(setup, key, text) {
    const s = cloneSetup(setup);
    const f = fieldByKey.get(key);
    const value = String(text ?? '');
    const fail = (rule) => ({ setup: s, error: errorOf(key, value, notAllowed(key, value, rule)) });
    if (!f || key === 'case') return { setup: s, error: errorOf(key, value, `${shown(String(key))} is not a field that can be set`) };
    if (value.length > MAX_VALUE_LENGTH) return fail(`longer than ${MAX_VALUE_LENGTH} characters`);
    if (f.type === 'start') {
      if (value.trim() === '') {
        s.start1 = null;
        s.start2 = null;
        s.case = null;
        return { setup: s, error: null };
      }
      const other = f.spec.player === 1 ? 'start2' : 'start1';
      if (!s[other]) return fail(`give both starts or neither (${f.spec.player === 1 ? 's2' : 's1'} is not set)`);
    }
    const r = parseField(f, value);
    if (r.rule !== undefined) return fail(r.rule);
    const next = cloneSetup(s);
    f.spec.set(next, r.value);
    next.case = null;
    return { setup: next, error: null };
  }

  /**
   * The setup as a URL hash (without '#'): URLSearchParams syntax, only the fields
   * that differ from the default (or, when the setup is a paper case with another seed,
   * from that case, which `case=` then names), keys in the stable order of `HASH_KEYS`.
   * Angles are in degrees; `s1`/`s2` are `x,y,headingDeg,bankDeg`; tactics write only
   * the options that are not their defaults. The setup's own `case` is ignored: the
   * hash names the case the values are.
   * @param {Setup} setup
   * @returns {string}
   */
  function encodeHash(setup) {
    const c = matchCase(setup);
    const isDefault = c === defaultSetup.case && fieldText(setup, 'seed') === fieldText(defaultSetup, 'seed');
    const base = c && !isDefault ? cases[c] : defaultSetup;
    const pairs = [];
    if (c && !isDefault) pairs.push(['case', c]);
    const startsDiffer = ['s1', 's2'].some((k) => fieldText(setup, k) !== fieldText(base, k));
    for (const key of HASH_KEYS) {
      if (key === 'case') continue;
      const text = fieldText(setup, key);
      const differs = key === 's1' || key === 's2' ? startsDiffer : text !== fieldText(base, key);
      if (differs) pairs.push([key, text]);
    }
    return new URLSearchParams(pairs).toString();
  }

  /**
   * Reads a URL hash (with or without the leading '#') into `{ setup, errors }`. Starts
   * from the preset of `case=` if given, else from the default, then applies the other
   * keys. Every unknown key, repeated key, over-long value or value outside its range
   * is reported in `errors` as `{ key, value, message }` and skipped; the message names
   * the key and the rule. Starts go in pairs (s1 and s2, or neither). The result's
   * `case` is the paper case its values are, if any. Never throws.
   *
   * `check(setup)`, when given, is the core's verdict on a whole setup: its refusal (a
   * message, or an error-like `{ message }`) or null. A setup the core refuses is taken
   * apart: the given keys are applied one at a time (the starts as a pair), and each
   * one the core refuses is reported, with the core's reason, and left at its default,
   * so that what comes back always passes `check`.
   * @param {string} hash
   * @param {{ check?: (setup: Setup) => string | { message: string } | null }} [options]
   * @returns {{ setup: Setup, errors: Array<{ key: string, value: string, message: string, option?: string }> }}
   */
  function decodeHash(hash, { check } = {}) {
    const errors = [];
    let text = typeof hash === 'string' ? hash : '';
    if (text.startsWith('#')) text = text.slice(1);
    let entries = [];
    try {
      entries = [...new URLSearchParams(text)];
    } catch {
      errors.push(errorOf('', text, 'the hash cannot be read as key=value pairs'));
    }
    const given = new Map();
    let count = 0;
    for (const [key, value] of entries) {
      if (++count > MAX_ENTRIES) {
        errors.push(errorOf('', '', `the hash has more than ${MAX_ENTRIES} entries; the rest are ignored`));
        break;
      }
      if (!fieldByKey.has(key)) {
        const k = key.length > 50 ? `${key.slice(0, 50)}…` : key;
        errors.push(errorOf(key, value, `${shown(k)} is not a setup key: use one of ${HASH_KEYS.join(', ')}`));
      } else if (given.has(key)) {
        errors.push(errorOf(key, value, notAllowed(key, value, 'given more than once (the first is used)')));
      } else if (value.length > MAX_VALUE_LENGTH) {
        errors.push(errorOf(key, value, notAllowed(key, value, `longer than ${MAX_VALUE_LENGTH} characters`)));
      } else {
        given.set(key, value);
      }
    }

    let base = defaultSetup;
    if (given.has('case')) {
      const v = given.get('case').trim().toUpperCase();
      if (caseNames.includes(v)) base = cases[v];
      else errors.push(errorOf('case', given.get('case'), notAllowed('case', given.get('case'), `must be one of ${caseNames.join(', ')}`)));
    }
    const s = cloneSetup(base);
    const applied = new Set();
    for (const key of HASH_KEYS) {
      if (key === 'case' || key === 's1' || key === 's2' || !given.has(key)) continue;
      const f = field(key);
      const r = parseField(f, given.get(key));
      if (r.rule !== undefined) errors.push(errorOf(key, given.get(key), notAllowed(key, given.get(key), r.rule), r.option));
      else {
        f.spec.set(s, r.value);
        applied.add(key);
      }
    }
    const has1 = given.has('s1');
    const has2 = given.has('s2');
    if (has1 || has2) {
      if (has1 !== has2) {
        const [k, other] = has1 ? ['s1', 's2'] : ['s2', 's1'];
        errors.push(errorOf(k, given.get(k), notAllowed(k, given.get(k), `give ${other} as well (both starts or neither); starts are drawn from the seed`)));
      } else {
        const r1 = parseField(fieldByKey.get('s1'), given.get('s1'));
        const r2 = parseField(fieldByKey.get('s2'), given.get('s2'));
        if (r1.rule !== undefined) errors.push(errorOf('s1', given.get('s1'), notAllowed('s1', given.get('s1'), `${r1.rule} (s2 is ignored too: the starts go in pairs)`)));
        if (r2.rule !== undefined) errors.push(errorOf('s2', given.get('s2'), notAllowed('s2', given.get('s2'), `${r2.rule} (s1 is ignored too: the starts go in pairs)`)));
        if (r1.rule === undefined && r2.rule === undefined) {
          s.start1 = /** @type {any} */ (r1).value;
          s.start2 = /** @type {any} */ (r2).value;
          applied.add('s1');
        }
      }
    }
    const checked = check ? coreChecked(s, base, applied, given, check, errors) : s;
    checked.case = matchCase(checked);
    return { setup: checked, errors };
  }

  /**
   * `setup` if `check` accepts it; else `base` with the keys of `applied` set one at a
   * time as in `setup`, each kept only if `check` still accepts the result. Every key
   * dropped is added to `errors`.
   */
  function coreChecked(setup, base, applied, given, check, errors) {
    const verdict = (s) => {
      try {
        const v = check(s) ?? null;
        return v === null || typeof v === 'string' ? v : String(v.message);
      } catch (e) {
        return String(e?.message ?? e);
      }
    };
    if (verdict(setup) === null) return setup;
    let t = cloneSetup(base);
    // A base the core refuses has nothing to fall back to: say so, keep the setup.
    const baseWhy = verdict(t);
    if (baseWhy !== null) {
      errors.push(errorOf('setup', '', `the core refuses the setup: ${baseWhy}`));
      return setup;
    }
    // Keys that only go together (d_min above the default d_max, say) are refused
    // alone: each pass retries what the one before refused, until a pass adds nothing.
    let pending = HASH_KEYS.filter((k) => applied.has(k));
    const refused = new Map();
    for (let progress = true; progress && pending.length;) {
      progress = false;
      const next = [];
      for (const key of pending) {
        const trial = cloneSetup(t);
        for (const k of pairOf(key)) field(k).spec.set(trial, field(k).spec.get(setup));
        const why = verdict(trial);
        if (why === null) {
          t = trial;
          progress = true;
          refused.delete(key);
        } else {
          refused.set(key, why);
          next.push(key);
        }
      }
      pending = next;
    }
    for (const [key, why] of refused) {
      for (const k of pairOf(key)) {
        errors.push(errorOf(k, given.get(k), notAllowed(k, given.get(k), `the core refuses it (${why})`)));
      }
    }
    return t;
  }

  function tacticLabel(text) {
    try {
      const { parsed, pairs } = readTactic(text);
      return pairs.length === 0 ? tacticInfo.get(parsed.kind)?.label ?? parsed.kind : tacticText(text);
    } catch {
      return String(text);
    }
  }

  /**
   * A short label: "Case II: SMCTS-M vs MG, seed 3" for a paper case, else
   * "custom: smcts-m:policy=rm vs mg3".
   * @param {Setup} setup
   * @returns {string}
   */
  function describeSetup(setup) {
    const c = matchCase(setup);
    if (c) return `Case ${c}: ${tacticLabel(setup.p1)} vs ${tacticLabel(setup.p2)}, seed ${fieldText(setup, 'seed')}`;
    return `custom: ${tacticText(setup.p1)} vs ${tacticText(setup.p2)}`;
  }

  /**
   * What the form shows, from the description: the tactics (menu order), the search
   * options (canonical order, with their choices, range, defaults, `when`, group,
   * label, unit and help) and the setup's fields (hash order, ranges in the form's
   * units).
   */
  const form = deepFreeze({
    tactics: d.tactics.map((t) => ({ name: t.name, label: t.label, help: t.help, search: t.search, playout: t.playout })),
    options: options.map((o) => ({
      key: o.key,
      jsKey: o.jsKey,
      kind: o.kind,
      choices: o.choices.map((c) => ({ value: c.value, label: c.label })),
      range: o.range,
      default: o.default,
      defaults: o.defaults,
      when: o.when,
      group: o.group,
      label: o.label,
      unit: o.unit,
      help: o.help,
    })),
    fields: fields.map(({ spec, angle, parts, ...rest }) => rest),
  });

  return {
    description: d,
    form,
    /** The paper's cases, frozen setups by name. */
    cases,
    caseNames: Object.freeze(caseNames.slice()),
    /** The page's default setup (case II, seed 1). */
    defaultSetup,
    cloneSetup,
    presetSetup,
    matchCase,
    fieldText,
    setField,
    encodeHash,
    decodeHash,
    describeSetup,
    readTactic,
    tacticText,
    optionOf,
    fieldOfPath,
    /** @param {string} key */
    option: (key) => optionByKey.get(key) ?? null,
    /** A fresh seed from the core (for the form's "new seed"). */
    randomSeed: () => {
      if (typeof core.randomSeed !== 'function') throw new Error('the core gives no seeds');
      return core.randomSeed();
    },
  };
}

/** @typedef {ReturnType<typeof createSetupModel>} SetupModel */
