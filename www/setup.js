// @ts-check
/**
 * The playground's setup model and its URL-hash codec.
 *
 * The whole setup of the page is one plain object (see `DEFAULT_SETUP`); the URL hash
 * carries it so that a link reproduces the engagement. This module is pure (no DOM):
 * it runs in the page, in workers and under plain `node`.
 *
 * Units inside a setup are the core's: metres, m/s, radians, rad/s. The hash and the
 * form show angles in degrees because people read degrees.
 *
 * Every range below mirrors the core's validation (`src/aircraft.rs`,
 * `src/rules.rs`, `src/runner.rs`, `src/api.rs`, `src/search/config.rs`,
 * `src/tactics.rs`). The core validates again; these checks exist so that the page
 * can name a bad field of a link or of the form before anything reaches the wasm.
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

/** Longest value (and tactic string) accepted, in characters. */
const MAX_VALUE_LENGTH = 200;
/** Most hash entries read; the setup has 18 keys, so anything far beyond is junk. */
const MAX_ENTRIES = 64;
/** Largest seed: JS numbers are exact integers up to 2^53 - 1 (the core's whole_number). */
const MAX_SEED = Number.MAX_SAFE_INTEGER;
/** The core's `MAX_K_GAME`. */
const MAX_K_GAME = 100000;
/** The core's `MAX_POSITION` (m). */
const MAX_POSITION = 1e6;
/**
 * Largest |heading| of a custom start, deg. The core wraps any finite heading, but
 * wrapping loses all precision on huge values; a million degrees is ample.
 */
const MAX_HEADING_DEG = 1e6;

/**
 * A decimal number as Rust's `f64::from_str` reads it (without inf / NaN, which the
 * core refuses anyway): optional sign, digits with an optional point, exponent.
 */
const NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
/** An unsigned integer as Rust's `u64::from_str` reads it. */
const INTEGER_RE = /^\+?\d+$/;
/** A seed or game length in a link: plain digits. */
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

/** A bound for a message: few digits, as people read it. */
function boundText(x) {
  return numText(Number(x.toPrecision(7)));
}

/** An angle (rad) in degrees for a message (a bound, a limit): 7 significant digits. */
function degText(rad) {
  return Number.isFinite(rad) ? boundText(toDeg(rad)) : String(rad);
}

/** "[0, 1]", "(0, 10000]", ">= 0" ... from the bounds (null = unbounded). */
function intervalText(lo, hi, loOpen, hiOpen) {
  if (hi === null) return `${loOpen ? '>' : '>='} ${boundText(lo)}`;
  if (lo === null) return `${hiOpen ? '<' : '<='} ${boundText(hi)}`;
  return `in ${loOpen ? '(' : '['}${boundText(lo)}, ${boundText(hi)}${hiOpen ? ')' : ']'}`;
}

function inRange(v, lo, hi, loOpen, hiOpen) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return false;
  if (lo !== null && (loOpen ? !(v > lo) : !(v >= lo))) return false;
  if (hi !== null && (hiOpen ? !(v < hi) : !(v <= hi))) return false;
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

/**
 * An error thrown by the tactic parser; `key` is the option (or "kind") at fault, so
 * that a form can put the message next to the right field.
 */
function tacticError(key, message) {
  const e = /** @type {Error & { key: string }} */ (new Error(message));
  e.key = key;
  return e;
}

function deepFreeze(o) {
  if (o && typeof o === 'object' && !Object.isFrozen(o)) {
    Object.freeze(o);
    for (const v of Object.values(o)) deepFreeze(v);
  }
  return o;
}

// ---------------------------------------------------------------------------------
// Tactics

/**
 * Every tactic kind the page offers, in menu order (the core's `Tactic::NAMES` plus
 * `smcts-eg`, which the core also reads).
 */
export const TACTIC_KINDS = Object.freeze([
  'hold', 'random', 'greedy', 'mg', 'mg2', 'mg3', 'smcts', 'smcts-g', 'smcts-m', 'smcts-eg',
]);

/** A short label and one-line help per tactic kind, for menus and descriptions. */
export const TACTIC_INFO = deepFreeze({
  hold: { label: 'Hold', help: 'Never rolls: keeps its bank (a fixed turn or a straight line).' },
  random: { label: 'Random', help: 'Picks left, hold or right uniformly at random.' },
  greedy: { label: 'Greedy', help: 'Best shaped reward one maneuver ahead, the other aircraft held still.' },
  mg: { label: 'MG', help: "The paper's one-step matrix game, solved exactly; samples its maxmin strategy." },
  mg2: { label: 'MG-2', help: 'Two-step recursive matrix game (9^2 leaves per decision).' },
  mg3: { label: 'MG-3', help: 'Three-step recursive matrix game (9^3 leaves per decision).' },
  smcts: { label: 'SMCTS', help: 'Simultaneous-move MCTS with random playouts.' },
  'smcts-g': { label: 'SMCTS-G', help: 'Simultaneous-move MCTS with greedy playouts.' },
  'smcts-m': { label: 'SMCTS-M', help: 'Simultaneous-move MCTS with matrix-game playouts (the paper).' },
  'smcts-eg': { label: 'SMCTS-EG', help: 'Simultaneous-move MCTS with epsilon-greedy playouts.' },
});

const SMCTS_KINDS = new Set(['smcts', 'smcts-g', 'smcts-m', 'smcts-eg']);
/** The playout each SMCTS kind names (the core derives the name from the playout). */
const KIND_PLAYOUT = { smcts: 'random', 'smcts-g': 'greedy', 'smcts-m': 'matrix', 'smcts-eg': 'epsilon-greedy' };
const PLAYOUT_KIND = { random: 'smcts', greedy: 'smcts-g', matrix: 'smcts-m', 'epsilon-greedy': 'smcts-eg' };

/** Each selection policy's parameters and their defaults (`SelectionPolicy::from_name`). */
const POLICY_PARAMS = {
  ucb1: { c: 0.2 },
  thompson: { c1: 1, c2: 1 },
  'ucb1-tuned': { c: 1 },
  exp3: { explore: 0.007 },
  rm: { explore: 0.02 },
};
const POLICY_ALIASES = {
  ucb1: 'ucb1', ucb: 'ucb1', duct: 'ucb1', thompson: 'thompson', ts: 'thompson',
  'ucb1-tuned': 'ucb1-tuned', ucb1tuned: 'ucb1-tuned', tuned: 'ucb1-tuned', exp3: 'exp3',
  rm: 'rm', 'regret-matching': 'rm',
};
const PLAYOUT_ALIASES = {
  random: 'random', 'epsilon-greedy': 'epsilon-greedy', 'eps-greedy': 'epsilon-greedy',
  egreedy: 'epsilon-greedy', greedy: 'greedy', matrix: 'matrix', mg: 'matrix',
};
const FINAL_ALIASES = {
  max: 'max', robust: 'robust', 'robust-max': 'robust-max', robustmax: 'robust-max',
  secure: 'secure', mixed: 'mixed', nash: 'nash',
};
/** Alternative option names the core reads (`Tactic::with_option`). */
const OPTION_ALIASES = {
  exploration: 'explore', 'final-move': 'final', gamma: 'discount', 'k-sim': 'horizon',
};
const DEFAULT_EPSILON = 0.1;
const DEFAULT_SECURE_A = 1;

/**
 * The SMCTS options, in canonical order: the form is generated from this table and
 * `formatTactic` writes keys in this order. Each entry: `key` (the core's option
 * name), `type` ("enum" | "number" | "integer" | "boolean"), `values` (enums),
 * `min`/`max` with `minOpen`/`maxOpen` (numbers; null = unbounded), `default` (null =
 * not set), `defaults` (per-policy or per-kind defaults where they differ), `when`
 * (the option applies only while these enum options have one of these values),
 * `group` (for layout), `label`, `unit`, `help`.
 *
 * The budget keys come as iterations, time-ms, nodes: the core resets the paper
 * budget (nodes = 9) when the first budget key is set, so writing nodes last is the
 * only order in which every budget reads back as written (`nodes=9` first would be
 * undone by a following `iterations=...`).
 */
export const SMCTS_OPTIONS = deepFreeze([
  {
    key: 'policy', type: 'enum', values: ['ucb1', 'thompson', 'ucb1-tuned', 'exp3', 'rm'],
    valueLabels: { ucb1: 'UCB1', thompson: 'Thompson sampling', 'ucb1-tuned': 'UCB1-Tuned', exp3: 'EXP3', rm: 'Regret matching' },
    default: 'ucb1', group: 'policy', label: 'Selection policy', unit: '',
    help: "How each player picks its action at a tree node from its own statistics (the paper: UCB1).",
  },
  {
    key: 'c', type: 'number', min: 0, max: 1e6, minOpen: false, maxOpen: false,
    default: 0.2, defaults: { ucb1: 0.2, 'ucb1-tuned': 1 }, when: { policy: ['ucb1', 'ucb1-tuned'] },
    group: 'policy', label: 'Exploration c', unit: '',
    help: "UCB1's exploration constant on rewards in [0, 1] (the paper's 0.2); UCB1-Tuned's multiplier (1).",
  },
  {
    key: 'c1', type: 'number', min: 0, max: 1e6, minOpen: true, maxOpen: false,
    default: 1, when: { policy: ['thompson'] }, group: 'policy', label: 'Prior c1', unit: '',
    help: 'First Beta prior parameter of Thompson sampling.',
  },
  {
    key: 'c2', type: 'number', min: 0, max: 1e6, minOpen: true, maxOpen: false,
    default: 1, when: { policy: ['thompson'] }, group: 'policy', label: 'Prior c2', unit: '',
    help: 'Second Beta prior parameter of Thompson sampling.',
  },
  {
    key: 'explore', type: 'number', min: 0, max: 1, minOpen: true, maxOpen: false,
    default: 0.02, defaults: { exp3: 0.007, rm: 0.02 }, when: { policy: ['exp3', 'rm'] },
    group: 'policy', label: 'Exploration gamma', unit: '',
    help: 'Probability of a uniformly random action mixed into EXP3 or regret matching.',
  },
  {
    key: 'playout', type: 'enum', values: ['random', 'epsilon-greedy', 'greedy', 'matrix'],
    valueLabels: { random: 'Random', 'epsilon-greedy': 'Epsilon-greedy', greedy: 'Greedy', matrix: 'Matrix game' },
    default: 'matrix', defaults: { ...KIND_PLAYOUT }, group: 'playout', label: 'Playout', unit: '',
    help: 'How a playout picks moves; it also names the kind (smcts, smcts-eg, smcts-g, smcts-m).',
  },
  {
    key: 'epsilon', type: 'number', min: 0, max: 1, minOpen: false, maxOpen: false,
    default: DEFAULT_EPSILON, when: { playout: ['epsilon-greedy'] }, group: 'playout', label: 'Epsilon', unit: '',
    help: 'Probability of a random move instead of the greedy one in a playout.',
  },
  {
    key: 'final', type: 'enum', values: ['max', 'robust', 'robust-max', 'secure', 'mixed', 'nash'],
    valueLabels: { max: 'Max child', robust: 'Robust child', 'robust-max': 'Robust-max child', secure: 'Secure child', mixed: 'Mixed (visit counts)', nash: 'Nash of root matrix' },
    default: 'max', group: 'final', label: 'Final move', unit: '',
    help: "How the root's statistics become the move (the paper: max child).",
  },
  {
    key: 'a', type: 'number', min: 0, max: 1e6, minOpen: false, maxOpen: false,
    default: DEFAULT_SECURE_A, when: { final: ['secure'] }, group: 'final', label: 'Secure width a', unit: '',
    help: 'The secure child maximises q - a / sqrt(n).',
  },
  {
    key: 'iterations', type: 'integer', min: 1, max: 1e10, minOpen: false, maxOpen: false,
    default: null, group: 'budget', label: 'Iterations', unit: '',
    help: 'Iteration budget per decision (empty: not set).',
  },
  {
    key: 'time-ms', type: 'number', min: 0, max: 3.6e6, minOpen: true, maxOpen: false,
    default: null, group: 'budget', label: 'Time', unit: 'ms',
    help: 'Wall-time budget per decision (empty: not set); results then depend on the machine.',
  },
  {
    key: 'nodes', type: 'integer', min: 1, max: 5e7, minOpen: false, maxOpen: false,
    default: null, paperDefault: 9, group: 'budget', label: 'Nodes (M_tree)', unit: '',
    help: "Tree size cap below the root. With every budget empty the paper's M_tree = 9 applies; setting any budget replaces it.",
  },
  {
    key: 'discount', type: 'number', min: 0, max: 1, minOpen: true, maxOpen: false,
    default: 0.8, group: 'discount', label: 'Discount gamma', unit: '',
    help: "Playout discount per maneuver (the paper's 0.8).",
  },
  {
    key: 'horizon', type: 'integer', min: 1, max: 1000, minOpen: false, maxOpen: false,
    default: 10, group: 'discount', label: 'Horizon K_sim', unit: 'maneuvers',
    help: "Playout length (the paper's 10).",
  },
  {
    key: 'reuse', type: 'boolean', default: false, group: 'reuse', label: 'Reuse tree', unit: '',
    help: 'Keep the subtree of the joint maneuver flown as the next root.',
  },
]);

const OPTION_BY_KEY = new Map(SMCTS_OPTIONS.map((o) => [o.key, o]));
const OPTION_KEYS_TEXT = SMCTS_OPTIONS.map((o) => o.key).join(', ');

/**
 * The full configuration of an SMCTS kind's paper preset (`SearchConfig::PAPER_M`
 * with the kind's playout).
 */
function kindConfig(kind) {
  const playout = KIND_PLAYOUT[kind];
  return {
    policy: 'ucb1',
    params: { ...POLICY_PARAMS.ucb1 },
    playout,
    epsilon: playout === 'epsilon-greedy' ? DEFAULT_EPSILON : null,
    final: 'max',
    a: null,
    budget: { nodes: 9, iterations: null, timeMs: null },
    discount: 0.8,
    horizon: 10,
    reuse: false,
  };
}

function budgetIsPaper(b) {
  return b.nodes === 9 && b.iterations === null && b.timeMs === null;
}

/** A kind name (`mg-2`, `MG2`, ...) to its canonical kind, or throws. */
function kindOf(name) {
  const t = name.trim();
  if (TACTIC_KINDS.includes(t)) return t;
  const digits = t.startsWith('mg-') ? t.slice(3) : t.startsWith('mg') ? t.slice(2) : null;
  if (digits !== null && INTEGER_RE.test(digits) && Number(digits) <= 255) {
    const k = Number(digits);
    if (k < 1 || k > 3) {
      throw tacticError('kind', `tactic ${shown(name)}: the mg-k depth k must be in [1, 3]`);
    }
    // MG-1 is MG (the same matrix, the same draw), so it gets MG's name.
    return k === 1 ? 'mg' : `mg${k}`;
  }
  throw tacticError('kind', `${shown(name)} is not a tactic: use one of ${TACTIC_KINDS.join(', ')}`);
}

function enumValue(key, value, aliases, values) {
  const v = typeof value === 'string' ? value.trim().toLowerCase() : value;
  if (typeof v === 'string' && Object.hasOwn(aliases, v)) return aliases[v];
  throw tacticError(key, notAllowed(key, value, `must be one of ${values.join(', ')}`));
}

/** A number option from text (read like the core's `f64` parse) or from a JS number. */
function numberValue(spec, value) {
  let v;
  if (typeof value === 'number') v = value;
  else if (typeof value === 'string' && NUMBER_RE.test(value.trim())) v = Number(value.trim());
  else v = NaN;
  if (spec.type === 'integer') {
    const textOk = typeof value !== 'string' || INTEGER_RE.test(value.trim());
    if (!textOk || !Number.isInteger(v) || v < 0) {
      throw tacticError(spec.key, notAllowed(spec.key, value,
        `must be an integer ${intervalText(spec.min, spec.max, spec.minOpen, spec.maxOpen)}`));
    }
  }
  if (!inRange(v, spec.min, spec.max, spec.minOpen, spec.maxOpen)) {
    const what = spec.type === 'integer' ? 'an integer' : 'a number';
    throw tacticError(spec.key, notAllowed(spec.key, value,
      `must be ${what} ${intervalText(spec.min, spec.max, spec.minOpen, spec.maxOpen)}`));
  }
  return v === 0 ? 0 : v; // -0 reads as 0
}

function boolValue(key, value) {
  if (typeof value === 'boolean') return value;
  const v = typeof value === 'string' ? value.trim().toLowerCase() : null;
  if (v === 'true' || v === 'yes' || v === '1' || v === 'on' || v === '') return true;
  if (v === 'false' || v === 'no' || v === '0' || v === 'off') return false;
  throw tacticError(key, notAllowed(key, value, 'must be true or false'));
}

/**
 * Applies one option to a configuration, in place, exactly as the core's
 * `Tactic::with_option` does (so the order of options matters as it does there:
 * `policy=` resets the policy's parameters, `epsilon=` switches to epsilon-greedy
 * playouts, `a=` to the secure final move, the first budget key drops the paper budget).
 */
function applyOption(cfg, rawKey, value) {
  let key = String(rawKey).trim().toLowerCase().replaceAll('_', '-');
  if (Object.hasOwn(OPTION_ALIASES, key)) key = OPTION_ALIASES[key];
  const spec = OPTION_BY_KEY.get(key);
  if (!spec) {
    throw tacticError('kind', `${shown(String(rawKey))} is not an SMCTS option: use one of ${OPTION_KEYS_TEXT}`);
  }
  const wrongPolicy = () => {
    const own = Object.keys(POLICY_PARAMS[cfg.policy]).join(', ');
    return tacticError(key, `${key} does not apply to policy ${cfg.policy} (its option: ${own})`);
  };
  switch (key) {
    case 'policy': {
      cfg.policy = enumValue(key, value, POLICY_ALIASES, spec.values);
      cfg.params = { ...POLICY_PARAMS[cfg.policy] };
      break;
    }
    case 'c': case 'c1': case 'c2': case 'explore': {
      if (!Object.hasOwn(POLICY_PARAMS[cfg.policy], key)) throw wrongPolicy();
      cfg.params[key] = numberValue(spec, value);
      break;
    }
    case 'playout': {
      cfg.playout = enumValue(key, value, PLAYOUT_ALIASES, spec.values);
      cfg.epsilon = cfg.playout === 'epsilon-greedy' ? DEFAULT_EPSILON : null;
      break;
    }
    case 'epsilon': {
      cfg.epsilon = numberValue(spec, value);
      cfg.playout = 'epsilon-greedy';
      break;
    }
    case 'final': {
      cfg.final = enumValue(key, value, FINAL_ALIASES, spec.values);
      cfg.a = cfg.final === 'secure' ? DEFAULT_SECURE_A : null;
      break;
    }
    case 'a': {
      cfg.a = numberValue(spec, value);
      cfg.final = 'secure';
      break;
    }
    case 'nodes': case 'iterations': case 'time-ms': {
      const v = numberValue(spec, value);
      if (budgetIsPaper(cfg.budget)) cfg.budget = { nodes: null, iterations: null, timeMs: null };
      cfg.budget[key === 'time-ms' ? 'timeMs' : key] = v;
      break;
    }
    case 'discount': cfg.discount = numberValue(spec, value); break;
    case 'horizon': cfg.horizon = numberValue(spec, value); break;
    case 'reuse': cfg.reuse = boolValue(key, value); break;
    default: throw tacticError('kind', `${shown(key)} is not an SMCTS option`);
  }
}

/**
 * The options of a configuration that differ from its kind's preset, in table order.
 * @returns {Record<string, string | number | boolean>}
 */
function configOptions(cfg) {
  /** @type {Record<string, string | number | boolean>} */
  const o = {};
  if (cfg.policy !== 'ucb1') o.policy = cfg.policy;
  const defaults = POLICY_PARAMS[cfg.policy];
  for (const k of ['c', 'c1', 'c2', 'explore']) {
    if (Object.hasOwn(defaults, k) && cfg.params[k] !== defaults[k]) o[k] = cfg.params[k];
  }
  if (cfg.playout === 'epsilon-greedy' && cfg.epsilon !== DEFAULT_EPSILON) o.epsilon = cfg.epsilon;
  if (cfg.final !== 'max') o.final = cfg.final;
  if (cfg.final === 'secure' && cfg.a !== DEFAULT_SECURE_A) o.a = cfg.a;
  if (!budgetIsPaper(cfg.budget)) {
    if (cfg.budget.iterations !== null) o.iterations = cfg.budget.iterations;
    if (cfg.budget.timeMs !== null) o['time-ms'] = cfg.budget.timeMs;
    if (cfg.budget.nodes !== null) o.nodes = cfg.budget.nodes;
  }
  if (cfg.discount !== 0.8) o.discount = cfg.discount;
  if (cfg.horizon !== 10) o.horizon = cfg.horizon;
  if (cfg.reuse) o.reuse = true;
  return o;
}

function optionsText(options) {
  return Object.entries(options)
    .map(([k, v]) => `${k}=${typeof v === 'number' ? numText(v) : String(v)}`)
    .join(',');
}

/**
 * Reads a tactic in the core's syntax (`smcts-m:policy=rm,iterations=500`, any case,
 * spaces allowed around names and values) into `{ kind, options }`, the canonical
 * form: `kind` is one of `TACTIC_KINDS` (for SMCTS it follows the playout, as the
 * core names it: `smcts-m:playout=random` is `smcts`), `options` holds only the SMCTS
 * options that differ from the kind's paper preset, keyed as in `SMCTS_OPTIONS`
 * (`"time-ms"`), numbers as numbers, `reuse` as a boolean.
 * Throws an `Error` naming the problem (its `key` property is the option at fault, or
 * "kind"); options are applied left to right, with the core's rules.
 * @param {string} text
 * @returns {{ kind: string, options: Record<string, string | number | boolean> }}
 */
export function parseTactic(text) {
  if (typeof text !== 'string') throw tacticError('kind', 'a tactic must be a string');
  if (text.length > MAX_VALUE_LENGTH) {
    throw tacticError('kind', `tactic is longer than ${MAX_VALUE_LENGTH} characters`);
  }
  const t = text.trim().toLowerCase();
  if (t === '') throw tacticError('kind', `empty tactic: use one of ${TACTIC_KINDS.join(', ')}`);
  const colon = t.indexOf(':');
  const kind = kindOf(colon < 0 ? t : t.slice(0, colon));
  const parts = colon < 0 ? [] : t.slice(colon + 1).split(',').filter((p) => p.trim() !== '');
  if (!SMCTS_KINDS.has(kind)) {
    if (parts.length > 0) {
      const key = parts[0].split('=')[0].trim();
      throw tacticError('kind', `tactic ${kind} has no options (${shown(key)} is an SMCTS option)`);
    }
    return { kind, options: {} };
  }
  const cfg = kindConfig(kind);
  for (const part of parts) {
    const eq = part.indexOf('=');
    applyOption(cfg, eq < 0 ? part : part.slice(0, eq), eq < 0 ? '' : part.slice(eq + 1));
  }
  return { kind: PLAYOUT_KIND[cfg.playout], options: configOptions(cfg) };
}

/**
 * The canonical string of a tactic: `kind` alone when no option differs from the
 * kind's preset, else `kind:key=value,...` with keys in `SMCTS_OPTIONS` order.
 * `options` may hold typed values or text (as a form gives them); `null`,
 * `undefined` and "" mean "not set". The options are applied in table order with
 * the core's rules, so an option that does not apply (e.g. `c` with policy
 * thompson, any option on a non-SMCTS kind) throws, like `parseTactic`.
 * @param {{ kind?: unknown, options?: Record<string, unknown> | null }} [tactic]
 * @returns {string}
 */
export function formatTactic({ kind, options = {} } = {}) {
  if (typeof kind !== 'string') throw tacticError('kind', 'a tactic needs a string kind');
  const k = kindOf(kind.toLowerCase());
  const given = Object.entries(options ?? {}).filter(([, v]) => v !== null && v !== undefined && v !== '');
  if (!SMCTS_KINDS.has(k)) {
    if (given.length > 0) {
      throw tacticError(given[0][0], `tactic ${k} has no options (${shown(given[0][0])} is an SMCTS option)`);
    }
    return k;
  }
  const byKey = new Map();
  for (const [key, v] of given) {
    let norm = key === 'timeMs' ? 'time-ms' : key.trim().toLowerCase().replaceAll('_', '-');
    if (Object.hasOwn(OPTION_ALIASES, norm)) norm = OPTION_ALIASES[norm];
    if (!OPTION_BY_KEY.has(norm)) {
      throw tacticError('kind', `${shown(key)} is not an SMCTS option: use one of ${OPTION_KEYS_TEXT}`);
    }
    byKey.set(norm, v);
  }
  const cfg = kindConfig(k);
  for (const spec of SMCTS_OPTIONS) {
    if (byKey.has(spec.key)) applyOption(cfg, spec.key, byKey.get(spec.key));
  }
  const text = optionsText(configOptions(cfg));
  const name = PLAYOUT_KIND[cfg.playout];
  return text === '' ? name : `${name}:${text}`;
}

/** The canonical text of a tactic string, or the string itself if it does not parse. */
function canonicalTactic(text) {
  try {
    return formatTactic(parseTactic(text));
  } catch {
    return String(text);
  }
}

// ---------------------------------------------------------------------------------
// Setups

const PAPER_AIRCRAFT = () => ({ speed: 2.5, rollRate: toRad(45), bankMax: toRad(23) });
const SLOW_ROLL_AIRCRAFT = () => ({ speed: 2.5, rollRate: toRad(22.5), bankMax: toRad(23) });
const PAPER_WIN_SET = () => ({ dMin: 0.1, dMax: 3, bearingMax: toRad(30), angleOffMax: toRad(60) });

function caseSetup(name, p1, aircraft1, aircraft2) {
  return {
    case: name,
    p1,
    p2: 'mg',
    aircraft1,
    aircraft2,
    winSet: PAPER_WIN_SET(),
    check: 'substep',
    start1: null,
    start2: null,
    seed: 1,
    kGame: 70,
    shaping: { weight: 0.5 },
  };
}

/**
 * The paper's cases (Table 3), each with seed 1: I MG vs MG; II SMCTS-M vs MG;
 * III the same with aircraft 2's roll rate halved (22.5 deg/s); IV with aircraft
 * 1's halved. Paper win set, checks after every substep, K_game = 70.
 */
export const CASES = deepFreeze({
  I: caseSetup('I', 'mg', PAPER_AIRCRAFT(), PAPER_AIRCRAFT()),
  II: caseSetup('II', 'smcts-m', PAPER_AIRCRAFT(), PAPER_AIRCRAFT()),
  III: caseSetup('III', 'smcts-m', PAPER_AIRCRAFT(), SLOW_ROLL_AIRCRAFT()),
  IV: caseSetup('IV', 'smcts-m', SLOW_ROLL_AIRCRAFT(), PAPER_AIRCRAFT()),
});
/** @type {ReadonlyArray<'I' | 'II' | 'III' | 'IV'>} */
const CASE_NAMES = Object.freeze(['I', 'II', 'III', 'IV']);

/** The page's default: case II with seed 1. */
export const DEFAULT_SETUP = CASES.II;

/**
 * A deep copy of a setup (only the setup's own fields; frozen input gives a mutable copy).
 * @param {object} s
 */
/**
 * A setup: everything an engagement and a study of it are made from, as the setup
 * form edits it and the URL hash writes it (angles in radians).
 * @typedef {object} Setup
 * @property {'I' | 'II' | 'III' | 'IV' | null} case the paper case it is, if any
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
 * A deep copy of a setup.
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
    shaping: { weight: s?.shaping?.weight ?? 0.5 },
  };
}

function isSeed(x) {
  return Number.isInteger(x) && x >= 0 && x <= MAX_SEED;
}

/**
 * A fresh setup of a paper case ("I", "II", "III" or "IV") with the given seed
 * (default 1). Throws a `RangeError` on an unknown case or a bad seed.
 * @param {string} caseName
 * @param {number} [seed]
 */
export function presetSetup(caseName, seed = 1) {
  const name = typeof caseName === 'string' ? caseName.trim().toUpperCase() : '';
  if (!(/** @type {ReadonlyArray<string>} */ (CASE_NAMES)).includes(name)) {
    throw new RangeError(`case ${shown(String(caseName))} is not a paper case: use one of ${CASE_NAMES.join(', ')}`);
  }
  if (!isSeed(seed)) throw new RangeError(`seed ${shown(String(seed))} must be an integer in [0, 2^53 - 1]`);
  const s = cloneSetup(CASES[name]);
  s.seed = seed;
  return s;
}

function startText(t) {
  if (!t) return '';
  return `${numText(t.x)},${numText(t.y)},${angleText(t.heading)},${angleText(t.bank)}`;
}

/**
 * A number field of the setup: hash key, where it lives, its unit in the hash and the
 * form, and the core's range (in the core's units, so angles are checked in radians
 * after conversion, exactly as the core would see them).
 */
function numberField(key, label, unit, get, set, range, extra = {}) {
  return { key, label, unit, type: extra.angle ? 'angle' : 'number', get, set, ...range, ...extra };
}

const RANGE = (min, max, minOpen, maxOpen) => ({ min, max, minOpen, maxOpen });

const FIELD_LIST = [
  { key: 'case', label: 'Paper case', unit: '', type: 'enum', values: CASE_NAMES, get: (s) => s.case ?? '', set: () => {} },
  { key: 'p1', label: 'Blue tactic', unit: '', type: 'tactic', get: (s) => s.p1, set: (s, v) => { s.p1 = v; } },
  { key: 'p2', label: 'Red tactic', unit: '', type: 'tactic', get: (s) => s.p2, set: (s, v) => { s.p2 = v; } },
  ...[1, 2].flatMap((i) => [
    numberField(`v${i}`, 'Speed', 'm/s', (s) => s[`aircraft${i}`].speed, (s, v) => { s[`aircraft${i}`].speed = v; },
      RANGE(0, 1e4, true, false), { help: "Constant airspeed (the paper's 2.5 m/s)." }),
    numberField(`roll${i}`, 'Roll rate', 'deg/s', (s) => s[`aircraft${i}`].rollRate, (s, v) => { s[`aircraft${i}`].rollRate = v; },
      RANGE(0, 1e4, false, false), { angle: true, help: "How fast the bank changes (the paper's 45 deg/s; 22.5 in cases III and IV)." }),
    numberField(`bank${i}`, 'Bank limit', 'deg', (s) => s[`aircraft${i}`].bankMax, (s, v) => { s[`aircraft${i}`].bankMax = v; },
      RANGE(0, Math.PI / 2, false, true), { angle: true, help: "Largest bank angle (the paper's 23 deg)." }),
  ]),
  numberField('dmin', 'Range min d_min', 'm', (s) => s.winSet.dMin, (s, v) => { s.winSet.dMin = v; },
    RANGE(0, null, false, false), { help: "The other aircraft must be farther than this (the paper's 0.1 m)." }),
  numberField('dmax', 'Range max d_max', 'm', (s) => s.winSet.dMax, (s, v) => { s.winSet.dMax = v; },
    RANGE(0, null, true, false), { help: "...and nearer than this (the paper's 3 m); must exceed d_min." }),
  numberField('psi', 'Bearing max', 'deg', (s) => s.winSet.bearingMax, (s, v) => { s.winSet.bearingMax = v; },
    RANGE(0, Math.PI, true, false), { angle: true, help: "The other aircraft within this angle of the nose (the paper's 30 deg)." }),
  numberField('phi', 'Angle-off max', 'deg', (s) => s.winSet.angleOffMax, (s, v) => { s.winSet.angleOffMax = v; },
    RANGE(0, Math.PI, true, false), { angle: true, help: "The other flying within this angle of the line of sight (the paper's 60 deg); bearing + angle-off at most 180 deg." }),
  { key: 'check', label: 'Win check', unit: '', type: 'enum', values: ['substep', 'decision'], get: (s) => s.check, set: (s, v) => { s.check = v; },
    help: 'When the win sets are tested: after every integration substep (a pass through the zone counts) or only between maneuvers (the paper).' },
  { key: 's1', label: 'Blue start', unit: 'x m, y m, heading deg, bank deg', type: 'start', aircraft: 1, get: (s) => s.start1, set: (s, v) => { s.start1 = v; } },
  { key: 's2', label: 'Red start', unit: 'x m, y m, heading deg, bank deg', type: 'start', aircraft: 2, get: (s) => s.start2, set: (s, v) => { s.start2 = v; } },
  { key: 'seed', label: 'Seed', unit: '', type: 'integer', ...RANGE(0, MAX_SEED, false, false), get: (s) => s.seed, set: (s, v) => { s.seed = v; },
    help: 'Seeds the drawn starts and both tactics\u2019 randomness.' },
  { key: 'k', label: 'K_game', unit: 'maneuvers', type: 'integer', ...RANGE(1, MAX_K_GAME, false, false), get: (s) => s.kGame, set: (s, v) => { s.kGame = v; },
    help: "Maneuvers before the game is a draw (the paper's 70)." },
  numberField('w', 'Shaping weight w', '', (s) => s.shaping.weight, (s, v) => { s.shaping.weight = v; },
    RANGE(0, 1, false, false), { help: "Weight of the range term in the shaped reward that playouts and MG score (Eqs. 8-9; the paper's 0.5)." }),
];
const FIELDS = new Map(FIELD_LIST.map((f) => [f.key, f]));
/** The hash keys in their stable order. */
const HASH_KEYS = FIELD_LIST.map((f) => f.key);

/**
 * The setup's fields, in hash order, for forms and docs: `key` (the hash key),
 * `label`, `unit` (as in the hash and the form: degrees for angles), `type`
 * ("tactic" | "number" | "angle" | "integer" | "enum" | "start"), `values` (enums),
 * `min`/`max`/`minOpen`/`maxOpen` (in the form's units; null = unbounded), `help`.
 */
export const SETUP_FIELDS = deepFreeze(FIELD_LIST.map((f) => {
  const d = { key: f.key, label: f.label, unit: f.unit, type: f.type, help: f.help ?? '' };
  if (f.values) d.values = [...f.values];
  if (f.min !== undefined) {
    const conv = (x) => (x === null ? null : f.type === 'angle' ? Number(toDeg(x).toPrecision(12)) : x);
    Object.assign(d, { min: conv(f.min), max: conv(f.max), minOpen: f.minOpen, maxOpen: f.maxOpen });
  }
  return d;
}));

function rangeRule(f) {
  const what = f.type === 'integer' ? 'an integer' : 'a number';
  const conv = (x) => (x === null ? null : f.type === 'angle' ? toDeg(x) : x);
  let r = `must be ${what} ${intervalText(conv(f.min), conv(f.max), f.minOpen, f.maxOpen)}`;
  if (f.key === 'seed') r = 'must be an integer in [0, 2^53 - 1]';
  return f.unit && f.type !== 'integer' ? `${r} ${f.unit}` : r;
}

/**
 * The text of one field as the hash and the form write it ("" for no start / no case).
 * @param {object} setup
 * @param {string} key a hash key (see `SETUP_FIELDS`)
 * @returns {string}
 */
export function fieldText(setup, key) {
  const f = FIELDS.get(key);
  if (!f) throw new RangeError(`${shown(String(key))} is not a setup key`);
  let v;
  try {
    v = f.get(setup);
  } catch {
    return '';
  }
  switch (f.type) {
    case 'tactic': return canonicalTactic(v);
    case 'angle': return angleText(v);
    case 'number': case 'integer': return typeof v === 'number' ? numText(v) : String(v);
    case 'start': return startText(v);
    default: return v === null || v === undefined ? '' : String(v);
  }
}

/** Reads one field's text into the core's units, or returns `{ rule }`. */
function parseField(f, text, setup) {
  const t = text.trim();
  switch (f.type) {
    case 'tactic': {
      try {
        return { value: formatTactic(parseTactic(text)) };
      } catch (e) {
        return { rule: e.message };
      }
    }
    case 'enum': {
      const v = t.toLowerCase();
      return f.values.includes(v) ? { value: v } : { rule: `must be one of ${f.values.join(', ')}` };
    }
    case 'integer': {
      const v = DIGITS_RE.test(t) ? Number(t) : NaN;
      return inRange(v, f.min, f.max, f.minOpen, f.maxOpen) && Number.isInteger(v) ? { value: v } : { rule: rangeRule(f) };
    }
    case 'number': case 'angle': {
      let v = NUMBER_RE.test(t) ? Number(t) : NaN;
      if (f.type === 'angle') v = toRad(v);
      return inRange(v, f.min, f.max, f.minOpen, f.maxOpen) ? { value: v === 0 ? 0 : v } : { rule: rangeRule(f) };
    }
    case 'start': {
      const rule = 'must be four numbers x,y,heading,bank: x and y in [-1000000, 1000000] m, '
        + `heading in [-1000000, 1000000] deg, |bank| at most the bank limit (bank${f.aircraft})`;
      const parts = t.split(',').map((p) => p.trim());
      if (parts.length !== 4 || !parts.every((p) => NUMBER_RE.test(p))) return { rule };
      const [x, y, h, b] = parts.map(Number);
      const pos = (u) => inRange(u, -MAX_POSITION, MAX_POSITION, false, false);
      if (!pos(x) || !pos(y) || !inRange(h, -MAX_HEADING_DEG, MAX_HEADING_DEG, false, false)) return { rule };
      const bank = toRad(b);
      const max = setup[`aircraft${f.aircraft}`].bankMax;
      if (!(Math.abs(bank) <= max)) {
        return { rule: `the bank ${numText(b)} deg exceeds the bank limit of aircraft ${f.aircraft} (${degText(max)} deg)` };
      }
      const z = (u) => (u === 0 ? 0 : u);
      return { value: { x: z(x), y: z(y), heading: z(toRad(h)), bank: z(bank) } };
    }
    default:
      return { rule: 'cannot be set' };
  }
}

/** The cross-field rule a setup breaks, for the keys it involves, or null. */
function crossRule(s, key) {
  const w = s.winSet;
  if ((key === 'dmin' || key === 'dmax') && !(w.dMax > w.dMin)) {
    return key === 'dmin'
      ? `must be less than d_max (${numText(w.dMax)} m)`
      : `must be greater than d_min (${numText(w.dMin)} m)`;
  }
  if ((key === 'psi' || key === 'phi') && Math.cos(w.bearingMax) + Math.cos(w.angleOffMax) < 0) {
    return `bearing max + angle-off max must be at most 180 deg so that the two win sets cannot both hold (here ${degText(w.bearingMax)} + ${degText(w.angleOffMax)})`;
  }
  const i = key === 'bank1' ? 1 : key === 'bank2' ? 2 : 0;
  if (i) {
    const st = s[`start${i}`];
    if (st && !(Math.abs(st.bank) <= s[`aircraft${i}`].bankMax)) {
      return `must be at least the custom start's bank (${degText(Math.abs(st.bank))} deg); draw the starts from the seed first`;
    }
  }
  return null;
}

function errorOf(key, value, message) {
  const k = String(key);
  const v = String(value);
  return {
    key: k.length > 50 ? `${k.slice(0, 50)}…` : k,
    value: v.length > MAX_VALUE_LENGTH ? `${v.slice(0, MAX_VALUE_LENGTH)}…` : v,
    message,
  };
}

/**
 * Which paper case a setup is, whatever its seed (compared field by field as the
 * hash writes them), or null. A custom start is never a case.
 * @param {object} setup
 * @returns {"I" | "II" | "III" | "IV" | null}
 */
export function matchCase(setup) {
  for (const name of CASE_NAMES) {
    if (HASH_KEYS.every((k) => k === 'case' || k === 'seed' || fieldText(setup, k) === fieldText(CASES[name], k))) {
      return name;
    }
  }
  return null;
}

/**
 * Sets one field from its text in the form's units (degrees for angles) and returns
 * `{ setup, error }`: a new setup with the field set and `case` reset to null, or the
 * setup unchanged (a copy) with `error = { key, value, message }`. The field is
 * checked alone and against the rest of the setup (d_max > d_min, bearing + angle-off,
 * a custom start's bank). `s1`/`s2` take "x,y,headingDeg,bankDeg" and need the other
 * start set already; "" for either clears both (starts drawn from the seed).
 * @param {object} setup
 * @param {string} key
 * @param {string} text
 * @returns {{ setup: object, error: null | { key: string, value: string, message: string } }}
 */
export function setField(setup, key, text) {
  const s = cloneSetup(setup);
  const f = FIELDS.get(key);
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
    const other = f.aircraft === 1 ? 'start2' : 'start1';
    if (!s[other]) return fail(`give both starts or neither (${f.aircraft === 1 ? 's2' : 's1'} is not set)`);
  }
  const r = parseField(f, value, s);
  if (r.rule) return fail(r.rule);
  const next = cloneSetup(s);
  f.set(next, r.value);
  const cross = crossRule(next, key);
  if (cross) return fail(cross);
  next.case = null;
  return { setup: next, error: null };
}

/**
 * Checks a whole setup the way the core will, and returns every problem as
 * `{ key, value, message }` (empty when the setup is valid). Never throws.
 * @param {object} setup
 */
export function validateSetup(setup) {
  const errors = [];
  if (!setup || typeof setup !== 'object') return [errorOf('', '', 'the setup must be an object')];
  const s = cloneSetup(setup);
  for (const f of FIELD_LIST) {
    if (f.key === 'case') {
      if (s.case !== null && !CASE_NAMES.includes(s.case)) {
        errors.push(errorOf('case', s.case, notAllowed('case', String(s.case), `must be null or one of ${CASE_NAMES.join(', ')}`)));
      }
      continue;
    }
    let v;
    try {
      v = f.get(s);
    } catch {
      v = undefined;
    }
    const text = fieldText(s, f.key);
    let rule = null;
    switch (f.type) {
      case 'tactic':
        try {
          if (typeof v !== 'string') throw new Error('must be a tactic string');
          parseTactic(v);
        } catch (e) {
          rule = e.message;
        }
        break;
      case 'enum':
        if (!f.values.includes(v)) rule = `must be one of ${f.values.join(', ')}`;
        break;
      case 'integer':
        if (!Number.isInteger(v) || !inRange(v, f.min, f.max, f.minOpen, f.maxOpen)) rule = rangeRule(f);
        break;
      case 'number': case 'angle':
        if (!inRange(v, f.min, f.max, f.minOpen, f.maxOpen)) rule = rangeRule(f);
        break;
      case 'start': {
        const other = f.aircraft === 1 ? s.start2 : s.start1;
        if (v && !other) rule = `give both starts or neither (${f.aircraft === 1 ? 'start2' : 'start1'} is null)`;
        else if (v) {
          const pos = (u) => inRange(u, -MAX_POSITION, MAX_POSITION, false, false);
          const max = s[`aircraft${f.aircraft}`].bankMax;
          if (!pos(v.x) || !pos(v.y) || !inRange(v.heading, -toRad(MAX_HEADING_DEG), toRad(MAX_HEADING_DEG), false, false)) {
            rule = 'x and y must be numbers in [-1000000, 1000000] m and the heading a finite angle';
          } else if (!(typeof v.bank === 'number' && Math.abs(v.bank) <= max)) {
            rule = `the bank must be within the bank limit of aircraft ${f.aircraft} (${degText(max)} deg)`;
          }
        }
        break;
      }
      default:
        break;
    }
    if (rule === null && (f.key === 'dmax' || f.key === 'phi')) rule = crossRule(s, f.key);
    if (rule !== null) errors.push(errorOf(f.key, text, notAllowed(f.key, text, rule)));
  }
  return errors;
}

// ---------------------------------------------------------------------------------
// The hash codec

/**
 * The setup as a URL hash (without '#'): URLSearchParams syntax, only the fields that
 * differ from the default (or, when the setup is a paper case with another seed, from
 * that case, which `case=` then names), keys in the stable order
 * `case, p1, p2, v1, roll1, bank1, v2, roll2, bank2, dmin, dmax, psi, phi, check, s1,
 * s2, seed, k`. Angles are in degrees; `s1`/`s2` are `x,y,headingDeg,bankDeg`. The
 * setup's own `case` field is ignored: the hash names the case the values are.
 * @param {object} setup
 * @returns {string}
 */
export function encodeHash(setup) {
  const c = matchCase(setup);
  const isDefault = c === DEFAULT_SETUP.case && fieldText(setup, 'seed') === fieldText(DEFAULT_SETUP, 'seed');
  const base = c && !isDefault ? CASES[c] : DEFAULT_SETUP;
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
 * from the preset of `case=` if given, else from `DEFAULT_SETUP`, then applies the
 * other keys. Every unknown key, repeated key, over-long value (> 200 characters) or
 * bad value is reported in `errors` as `{ key, value, message }` and skipped; the
 * message names the key and the rule. Starts go in pairs (s1 and s2, or neither).
 * The result's `case` is the paper case its values are, if any. Never throws.
 *
 * `check(setup)`, when given, is the core's verdict on a whole setup: its refusal (a
 * message) or null. The page's ranges above are only a first reading; a setup the
 * core refuses is taken apart: the given keys are applied one at a time (the starts
 * as a pair), and each one the core refuses is reported, with the core's reason, and
 * left at its default, so that what comes back always passes `check`.
 * @param {string} hash
 * @param {{ check?: (setup: object) => string | null }} [options]
 * @returns {{ setup: object, errors: Array<{ key: string, value: string, message: string }> }}
 */
export function decodeHash(hash, { check } = {}) {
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
    if (!FIELDS.has(key)) {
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

  let base = DEFAULT_SETUP;
  if (given.has('case')) {
    const v = given.get('case').trim().toUpperCase();
    if (CASE_NAMES.includes(v)) base = CASES[v];
    else errors.push(errorOf('case', given.get('case'), notAllowed('case', given.get('case'), `must be one of ${CASE_NAMES.join(', ')}`)));
  }
  const s = cloneSetup(base);
  const applied = new Set();
  for (const key of HASH_KEYS) {
    if (key === 'case' || key === 's1' || key === 's2' || !given.has(key)) continue;
    const f = FIELDS.get(key);
    const r = parseField(f, given.get(key), s);
    if (r.rule) errors.push(errorOf(key, given.get(key), notAllowed(key, given.get(key), r.rule)));
    else {
      f.set(s, r.value);
      applied.add(key);
    }
  }
  // Pairs that must agree: blame the later key of the pair (the one a reader would
  // fix), fall back to the base value, and blame the other only if that is not enough.
  for (const [first, second] of [['dmin', 'dmax'], ['psi', 'phi']]) {
    for (const key of [second, first]) {
      const rule = crossRule(s, key);
      if (rule === null) break;
      if (!applied.has(key)) continue;
      errors.push(errorOf(key, given.get(key), notAllowed(key, given.get(key), rule)));
      FIELDS.get(key).set(s, FIELDS.get(key).get(base));
      applied.delete(key);
    }
  }
  const has1 = given.has('s1');
  const has2 = given.has('s2');
  if (has1 || has2) {
    if (has1 !== has2) {
      const [k, other] = has1 ? ['s1', 's2'] : ['s2', 's1'];
      errors.push(errorOf(k, given.get(k), notAllowed(k, given.get(k), `give ${other} as well (both starts or neither); starts are drawn from the seed`)));
    } else {
      const r1 = parseField(FIELDS.get('s1'), given.get('s1'), s);
      const r2 = parseField(FIELDS.get('s2'), given.get('s2'), s);
      if (r1.rule) errors.push(errorOf('s1', given.get('s1'), notAllowed('s1', given.get('s1'), `${r1.rule} (s2 is ignored too: the starts go in pairs)`)));
      if (r2.rule) errors.push(errorOf('s2', given.get('s2'), notAllowed('s2', given.get('s2'), `${r2.rule} (s1 is ignored too: the starts go in pairs)`)));
      if (!r1.rule && !r2.rule) {
        s.start1 = r1.value;
        s.start2 = r2.value;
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
      return check(s) ?? null;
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
      for (const k of pairOf(key)) FIELDS.get(k).set(trial, FIELDS.get(k).get(setup));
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

/** The keys set together with `key`: the starts go in pairs. */
const pairOf = (key) => (key === 's1' ? ['s1', 's2'] : [key]);

// ---------------------------------------------------------------------------------
// To the core

const aircraftConfig = (a) => ({ speed: a.speed, rollRate: a.rollRate, bankMax: a.bankMax });
const winSetConfig = (w) => ({ dMin: w.dMin, dMax: w.dMax, bearingMax: w.bearingMax, angleOffMax: w.angleOffMax });

/**
 * The wasm `EngagementConfig` of a setup: `{ aircraft1, aircraft2, rules: { winSet,
 * check }, start1?, start2?, seed, kGame }` (starts only when both are set).
 * @param {object} setup
 */
export function toEngagementConfig(setup) {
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
 * aircraft2, winSet, check, kGame, games, seed }` (a study draws its own starts).
 * @param {object} setup
 * @param {number} games
 */
export function toStudyConfig(setup, games) {
  return {
    p1: canonicalTactic(setup.p1),
    p2: canonicalTactic(setup.p2),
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

function tacticLabel(text) {
  const canon = canonicalTactic(text);
  return Object.hasOwn(TACTIC_INFO, canon) ? TACTIC_INFO[canon].label : canon;
}

/**
 * A short label: "Case II: SMCTS-M vs MG, seed 3" for a paper case, else
 * "custom: smcts-m:policy=rm vs mg3".
 * @param {object} setup
 * @returns {string}
 */
export function describeSetup(setup) {
  const c = matchCase(setup);
  if (c) return `Case ${c}: ${tacticLabel(setup.p1)} vs ${tacticLabel(setup.p2)}, seed ${fieldText(setup, 'seed')}`;
  return `custom: ${canonicalTactic(setup.p1)} vs ${canonicalTactic(setup.p2)}`;
}
