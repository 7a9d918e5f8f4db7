// @ts-check
/**
 * The URL-hash codec of a setup model: a setup as a hash (only what differs from the
 * default or the named case) and a hash read back, every bad part reported and, with
 * the core's `check`, every part the core refuses taken out one at a time.
 */

import { cloneSetup } from './configs.js';
import { HASH_KEYS, pairOf } from './fields.js';
import { MAX_VALUE_LENGTH, errorOf, notAllowed, shown } from './units.js';

/** @typedef {import('./configs.js').Setup} Setup */

/** Most hash entries read; the setup has 19 keys, so anything far beyond is junk. */
const MAX_ENTRIES = 64;

/**
 * The codec over a model's fields (see `createSetupModel`).
 * @param {object} m
 * @param {Map<string, any>} m.fieldByKey the form's fields by hash key
 * @param {(f: any, text: string) => ({ value: any, rule?: undefined } | { rule: string, option?: string })} m.parseField
 * @param {(setup: Setup, key: string) => string} m.fieldText
 * @param {(setup: Setup) => string | null} m.matchCase
 * @param {Record<string, Setup>} m.cases
 * @param {string[]} m.caseNames
 * @param {Setup} m.defaultSetup
 */
export function createHashCodec({ fieldByKey, parseField, fieldText, matchCase, cases, caseNames, defaultSetup }) {
  /** A field by its hash key, for keys known to be hash keys. */
  const field = (/** @type {string} */ key) => fieldByKey.get(key);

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

  return { encodeHash, decodeHash };
}
