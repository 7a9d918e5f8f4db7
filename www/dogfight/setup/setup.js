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
 * limit, ...) is the core's, asked through `decodeHash`'s `check`. A tactic is all the
 * core's: `parseTactic` refuses an option outside its choices or range, and the page
 * shows that refusal as it comes.
 */

import { cloneSetup } from './configs.js';
import { FIELD_SPECS, HASH_KEYS } from './fields.js';
import { createHashCodec } from './hash.js';
import {
  DIGITS_RE, MAX_VALUE_LENGTH, NUMBER_RE, angleText, deepFreeze, errorOf, inRange, notAllowed, numText, rangeRule,
  shown, shownUnit, toDeg, toRad,
} from './units.js';

/** @typedef {import('./configs.js').Setup} Setup */
/** @typedef {import('./fields.js').FieldSpec} FieldSpec */
/** @typedef {import('./units.js').Range} Range */

/** The paper case the page starts from, and its seed. */
const PAGE_CASE = 'II';
const PAGE_SEED = 1;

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

  // ---- tactics, read by the core
  /** @type {Map<string, ReadTactic | { error: Error & { path?: string } }>} */
  const tactics = new Map();
  const textOf = (kind, pairs) => (pairs.length ? `${kind}:${pairs.map(([k, v]) => `${k}=${v}`).join(',')}` : kind);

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
        // The core checks every option (its choices and ranges) as it parses.
        const parsed = core.parseTactic(/** @type {any} */ (tactic));
        // The fewest options that read back as the tactic are the core's to say.
        const pairs = parsed.shortPairs ?? [];
        r = { parsed, pairs, text: textOf(parsed.kind, pairs) };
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


  const { encodeHash, decodeHash } = createHashCodec({ fieldByKey, parseField, fieldText, matchCase, cases, caseNames, defaultSetup });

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

/** The setup model of each core, built once from its description (one per page). */
const models = new WeakMap();

/**
 * The setup model of a core (`createSetupModel(wasm.describe(), wasm)`), made on
 * first use and shared by every session of the page.
 * @param {typeof import('../../pkg/smcts_dogfight.js')} wasm
 * @returns {SetupModel}
 */
export function setupModelOf(wasm) {
  let m = models.get(wasm);
  if (!m) {
    m = createSetupModel(wasm.describe(), wasm);
    models.set(wasm, m);
  }
  return m;
}
