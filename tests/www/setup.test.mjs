// Tests of www/dogfight/setup/setup.js: the setup model the engine's description drives, and its
// URL-hash codec, on the Node build of the wasm (`bash scripts/build-npm.sh`).
// Run with `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

import { createSetupModel } from '../../www/dogfight/setup/setup.js';
import { cloneSetup, toEngagementConfig, toStudyConfig } from '../../www/dogfight/setup/configs.js';
import { HASH_KEYS } from '../../www/dogfight/setup/fields.js';
import { rangeRule } from '../../www/dogfight/setup/units.js';
import { nodeWasm, NEEDS_WASM } from './fakes.mjs';

const wasm = nodeWasm();
const opts = { skip: NEEDS_WASM };
const model = wasm ? createSetupModel(wasm.describe(), wasm) : null;
const m = /** @type {NonNullable<typeof model>} */ (model);
const { encodeHash, decodeHash, describeSetup, setField, matchCase, fieldText, presetSetup } = m ?? {};
const CASES = m?.cases;
const DEFAULT_SETUP = m?.defaultSetup;
const OPTIONS = m?.form.options ?? [];
const TACTIC_KINDS = (m?.form.tactics ?? []).map((t) => t.name);

/**
 * The core's verdict on a whole setup, as the session asks it: the tactics, the
 * engagement and a study of it. Its message, or null.
 */
function coreCheck(setup) {
  try {
    for (const p of ['p1', 'p2']) wasm.checkTactic(setup[p]);
    new wasm.Engagement(toEngagementConfig(setup)).free();
    wasm.checkStudy(toStudyConfig(setup, 1));
    return null;
  } catch (e) {
    return String(e.message);
  }
}

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const deg = (d) => d * (Math.PI / 180);

// A small seeded generator (mulberry32) so that the random setups are the same on every run.
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const pick = (r, list) => list[Math.floor(r() * list.length)];

/// A value of one SMCTS option: "nice" decimals half the time, raw doubles otherwise.
function optionValue(r, o) {
  if (o.kind === 'boolean') return r() < 0.5;
  if (o.kind === 'choice') return pick(r, o.choices).value;
  const { min, minOpen } = o.range;
  // Whole numbers up to 1000: the wasm core caps memory-mb below the description's range.
  const max = Math.min(o.range.max, o.kind === 'integer' ? 1000 : 50);
  let v = min + (max - min) * r();
  if (o.kind === 'integer') v = Math.max(min, Math.round(v));
  else if (r() < 0.5) v = Math.round(v * 1000) / 1000;
  if (minOpen && v <= min) v = min + 1e-3;
  return Math.min(v, max);
}

/// A random valid tactic string (options valid for the choices made, from `when`).
function randomTactic(r) {
  const t = pick(r, m.form.tactics);
  if (!t.search) return t.name;
  const chosen = { playout: t.playout };
  const parts = [];
  for (const o of OPTIONS) {
    if (o.kind === 'choice' && chosen[o.key] === undefined) chosen[o.key] = o.default;
    if (!Object.entries(o.when).every(([k, allowed]) => allowed.includes(chosen[k]))) continue;
    if (r() < 0.35) continue;
    const v = optionValue(r, o);
    if (o.kind === 'choice') chosen[o.key] = v;
    parts.push(`${o.key}=${v}`);
  }
  return parts.length ? `${t.name}:${parts.join(',')}` : t.name;
}

/// A random valid setup (case derived from its values, as decodeHash derives it).
function randomSetup(r) {
  const t1 = m.tacticText(randomTactic(r));
  const t2 = m.tacticText(randomTactic(r));
  const aircraft = () => ({
    speed: r() < 0.5 ? 0.5 + Math.round(r() * 100) / 10 : 0.01 + r() * 100,
    rollRate: r() < 0.5 ? deg(Math.round(r() * 180)) : r() * 3,
    bankMax: r() < 0.5 ? deg(Math.round(r() * 89)) : r() * (Math.PI / 2) * 0.999,
  });
  const aircraft1 = aircraft();
  const aircraft2 = aircraft();
  const dMin = r() < 0.5 ? Math.round(r() * 50) / 10 : r() * 5;
  const dMax = dMin + 0.01 + r() * 10;
  const bearingMax = 0.01 + r() * (Math.PI - 0.2);
  const angleOffMax = 0.01 + (Math.PI - bearingMax - 0.02) * r();
  const starts = r() < 0.5;
  const start = (a) => ({
    x: (r() - 0.5) * 20,
    y: (r() - 0.5) * 20,
    heading: (r() - 0.5) * 2 * Math.PI,
    bank: (r() - 0.5) * 2 * a.bankMax * 0.999,
  });
  const s = {
    case: null,
    p1: t1,
    p2: t2,
    aircraft1,
    aircraft2,
    winSet: { dMin, dMax, bearingMax, angleOffMax },
    check: pick(r, ['substep', 'decision']),
    start1: starts ? start(aircraft1) : null,
    start2: starts ? start(aircraft2) : null,
    seed: Math.floor(r() * 2 ** 32) * 2 ** 21 + Math.floor(r() * 2 ** 21),
    kGame: 1 + Math.floor(r() * 100000),
    shaping: { weight: r() < 0.5 ? 0.5 : Math.round(r() * 1000) / 1000 },
  };
  s.case = matchCase(s);
  return s;
}

const ANGLES = new Set(['rollRate', 'bankMax', 'bearingMax', 'angleOffMax', 'heading', 'bank']);

/// Deep equality with angles (which travel as degrees) compared at 1e-9 relative.
function assertSetupClose(actual, expected, where = 'setup') {
  if (expected === null || typeof expected !== 'object') {
    assert.equal(actual, expected, where);
    return;
  }
  assert.ok(actual && typeof actual === 'object', `${where}: expected an object`);
  assert.deepEqual(Object.keys(actual).sort(), Object.keys(expected).sort(), `${where}: keys`);
  for (const [k, v] of Object.entries(expected)) {
    const a = actual[k];
    if (ANGLES.has(k)) {
      assert.ok(Math.abs(a - v) <= 1e-9 * Math.abs(v), `${where}.${k}: ${a} vs ${v}`);
    } else {
      assertSetupClose(a, v, `${where}.${k}`);
    }
  }
}

test('the presets: DEFAULT_SETUP is case II with seed 1, everything frozen', opts, () => {
  assert.deepEqual(Object.keys(CASES), wasm.describe().cases.map((c) => c.name));
  assert.deepEqual(cloneSetup(DEFAULT_SETUP), presetSetup('II', 1));
  assert.equal(DEFAULT_SETUP.case, 'II');
  assert.ok(Object.isFrozen(DEFAULT_SETUP) && Object.isFrozen(DEFAULT_SETUP.aircraft1) && Object.isFrozen(CASES.III.aircraft2));
  assert.ok(Object.isFrozen(m.form.options) && Object.isFrozen(m.form.options[0]) && Object.isFrozen(m.form.fields));
  assert.throws(() => { 'use strict'; DEFAULT_SETUP.aircraft1.speed = 3; }, TypeError);
  // Table 1 and Table 3 of the paper, with 45 deg computed as the core does.
  assert.equal(DEFAULT_SETUP.aircraft1.speed, 2.5);
  assert.equal(DEFAULT_SETUP.aircraft1.rollRate, 45 * (Math.PI / 180));
  assert.equal(DEFAULT_SETUP.aircraft2.bankMax, 23 * (Math.PI / 180));
  assert.deepEqual(DEFAULT_SETUP.winSet, { dMin: 0.1, dMax: 3, bearingMax: deg(30), angleOffMax: deg(60) });
  assert.equal(DEFAULT_SETUP.check, 'substep');
  assert.equal(DEFAULT_SETUP.kGame, 70);
  assert.equal(CASES.I.p1, 'mg');
  assert.equal(CASES.I.p2, 'mg');
  for (const c of ['II', 'III', 'IV']) assert.equal(CASES[c].p1, 'smcts-m');
  assert.equal(CASES.III.aircraft2.rollRate, deg(22.5));
  assert.equal(CASES.III.aircraft1.rollRate, deg(45));
  assert.equal(CASES.IV.aircraft1.rollRate, deg(22.5));
  assert.equal(CASES.IV.aircraft2.rollRate, deg(45));
  const p = presetSetup('IV', 42);
  assert.equal(p.seed, 42);
  assert.equal(p.case, 'IV');
  p.aircraft1.speed = 9; // a fresh, mutable copy
  assert.equal(CASES.IV.aircraft1.speed, 2.5);
  assert.throws(() => presetSetup('V', 1), RangeError);
});

test('the default encodes to an empty string and decodes back', opts, () => {
  assert.equal(encodeHash(DEFAULT_SETUP), '');
  for (const h of ['', '#']) {
    const { setup, errors } = decodeHash(h);
    assert.deepEqual(errors, []);
    assert.deepEqual(setup, cloneSetup(DEFAULT_SETUP));
  }
});

test('every case round-trips for several seeds, naming the case', opts, () => {
  for (const c of Object.keys(CASES)) {
    for (const seed of [0, 1, 3, 123456789, Number.MAX_SAFE_INTEGER]) {
      const s = presetSetup(c, seed);
      const h = encodeHash(s);
      if (!(c === 'II' && seed === 1)) assert.match(h, new RegExp(`^case=${c}(&|$)`));
      // A case differs from its preset only in the seed, so nothing else is written.
      assert.equal(h.replace(/^case=[IV]+&?/, '').replace(/seed=\d+/, ''), '', h);
      const { setup, errors } = decodeHash(h);
      assert.deepEqual(errors, [], h);
      assert.deepEqual(setup, s, h);
      assert.equal(describeSetup(setup), `Case ${c}: ${c === 'I' ? 'MG' : 'SMCTS-M'} vs MG, seed ${seed}`);
    }
  }
});

test('many random valid setups round-trip through the hash', opts, () => {
  const r = rng(20240601);
  for (let i = 0; i < 300; i++) {
    const s = randomSetup(r);
    assert.equal(coreCheck(s), null, JSON.stringify(s));
    const h = encodeHash(s);
    const { setup, errors } = decodeHash(`#${h}`);
    assert.deepEqual(errors, [], h);
    assertSetupClose(setup, s, `setup ${i} (${h})`);
    // The text is stable: encoding the decoded setup gives the same hash.
    assert.equal(encodeHash(setup), h);
  }
});

test('the hash writes only what differs, in the stable key order, angles in degrees', opts, () => {
  const s = presetSetup('II', 3);
  s.p1 = 'smcts-m:policy=rm';
  s.aircraft2.rollRate = deg(30);
  s.winSet.bearingMax = deg(25);
  s.kGame = 100;
  s.shaping.weight = 0.25;
  s.check = 'decision';
  s.start1 = { x: 1, y: -2, heading: deg(90), bank: 0 };
  s.start2 = { x: 0, y: 0, heading: deg(-45), bank: deg(10) };
  const h = encodeHash(s);
  assert.equal(h, 'p1=smcts-m%3Apolicy%3Drm&roll2=30&psi=25&check=decision&s1=1%2C-2%2C90%2C0&s2=0%2C0%2C-45%2C10&seed=3&k=100&w=0.25');
  const keys = [...new URLSearchParams(h).keys()];
  const order = ['case', 'p1', 'p2', 'v1', 'roll1', 'bank1', 'v2', 'roll2', 'bank2', 'dmin', 'dmax', 'psi', 'phi', 'check', 's1', 's2', 'seed', 'k', 'w'];
  assert.deepEqual(keys, order.filter((k) => keys.includes(k)));
  assert.deepEqual(m.form.fields.map((f) => f.key), order);
  assert.deepEqual([...HASH_KEYS], order);
  // An angle that is not a round number of degrees keeps full precision.
  const t = cloneSetup(DEFAULT_SETUP);
  t.aircraft1.bankMax = 0.3;
  const v = new URLSearchParams(encodeHash(t)).get('bank1');
  assert.ok(v.length > 10, v);
  assert.equal(decodeHash(encodeHash(t)).setup.aircraft1.bankMax, 0.3);
  // A tiny perturbation of a round angle still writes the round number.
  t.aircraft1.bankMax = deg(20) * (1 + 1e-12);
  assert.equal(new URLSearchParams(encodeHash(t)).get('bank1'), '20');
});

test('the paper case is read from the values, and case= starts from that preset', opts, () => {
  const { setup, errors } = decodeHash('case=III&seed=7');
  assert.deepEqual(errors, []);
  assert.deepEqual(setup, presetSetup('III', 7));
  // The same values without case= are still case III.
  const d = decodeHash('roll2=22.5&seed=7');
  assert.deepEqual(d.setup, presetSetup('III', 7));
  // A case with another key on top is that case's values plus the key.
  const e = decodeHash('case=IV&k=10');
  assert.equal(e.setup.aircraft1.rollRate, deg(22.5));
  assert.equal(e.setup.kGame, 10);
  assert.equal(e.setup.case, null);
  assert.equal(describeSetup(e.setup), 'custom: smcts-m vs mg');
  assert.equal(decodeHash('case=ii').setup.case, 'II');
});

// Bad values of every key: each gives exactly one error that names the key, and the
// default stays. Those outside a field's own range are the description's to refuse;
// those that break a rule between fields (d_min below d_max, bearing + angle-off at
// most 180 deg) the core's, asked through `check`.
const BAD_VALUES = {
  case: ['V', '0', '', 'I I'],
  p1: ['foo', 'mg:policy=rm', 'smcts-m:policy=thompson,c=1', 'mg4', 'smcts:c=-1', 'smcts-m:nodes=0', ''],
  p2: ['smcts-m:discount=0', 'mg-0', 'smcts:bogus=1'],
  v1: ['0', '-1', 'abc', '10000.001', '1e999', 'NaN', 'Infinity', '', '0x10', '2.5m'],
  roll1: ['-1', 'abc', '572958', '-0.001'],
  bank1: ['90', '-1', '1000', ''],
  v2: ['-2.5', '1e5'],
  roll2: ['1e6', 'x'],
  bank2: ['90.0', '180'],
  dmin: ['-0.1', '5', 'abc', '3'],
  dmax: ['0.05', '0', '-1', '0.1', 'inf'],
  psi: ['0', '181', 'abc', '-30'],
  phi: ['0', '170', '200', '150.0001'],
  check: ['sometimes', '', 'sub step'],
  seed: ['-1', '1.5', '9007199254740992', 'abc', '', '1e3', '+5'],
  k: ['0', '100001', '1.5', 'abc', '-70'],
};

test('each bad value gives one error naming the key and keeps the default', opts, () => {
  for (const [key, values] of Object.entries(BAD_VALUES)) {
    for (const value of values) {
      const hash = new URLSearchParams([[key, value]]).toString();
      const { setup, errors } = decodeHash(hash, { check: coreCheck });
      assert.equal(errors.length, 1, `${hash}: ${JSON.stringify(errors)}`);
      assert.equal(errors[0].key, key, hash);
      assert.equal(errors[0].value, value, hash);
      assert.ok(errors[0].message.startsWith(`${key} = ${JSON.stringify(value)} is not allowed: `), errors[0].message);
      assert.deepEqual(setup, cloneSetup(DEFAULT_SETUP), hash);
    }
  }
  // The message gives the rule with its unit.
  assert.equal(decodeHash('roll1=abc').errors[0].message,
    'roll1 = "abc" is not allowed: must be a number in [0, 572957] deg/s ([0, 10000] rad/s)');
  assert.equal(decodeHash('bank1=90').errors[0].message,
    'bank1 = "90" is not allowed: must be a number in [0, 90) deg');
  assert.match(decodeHash('dmax=0.05', { check: coreCheck }).errors[0].message, /the core refuses it \(rules\.winSet\.dMax = 0\.05 is not allowed: .*\(0\.1, /);
  // The ranges are the description's: its own least speed, not a page's guess.
  const speed = wasm.describe().aircraft.find((f) => f.key === 'speed').range;
  assert.equal(decodeHash(`v1=${speed.min}`).errors.length, 0);
  assert.match(decodeHash(`v1=${speed.min / 2}`).errors[0].message, new RegExp(`must be a number in \\[${speed.min}, `));
});

test('bad starts: each start is checked, against its own aircraft\'s bank limit', opts, () => {
  const good = '1,2,90,0';
  for (const bad of ['1,2,3', 'a,b,c,d', '0,0,0,30', '2e6,0,0,0', '0,0,1e7,0', '', '1,2,3,4,5']) {
    for (const [k, other] of [['s1', 's2'], ['s2', 's1']]) {
      const hash = new URLSearchParams([[k, bad], [other, good]]).toString();
      const { setup, errors } = decodeHash(hash, { check: coreCheck });
      // A start the page reads but the core refuses (a bank beyond the limit) drops
      // both starts, each named.
      const named = errors.map((e) => e.key);
      assert.ok(named.includes(k) && named.every((x) => x === 's1' || x === 's2'), `${hash}: ${JSON.stringify(errors)}`);
      assert.match(errors.find((e) => e.key === k).message, new RegExp(`^${k} = `));
      assert.equal(setup.start1, null);
      assert.equal(setup.start2, null);
    }
  }
  // A bank of 30 deg is fine once that aircraft's bank limit allows it.
  const ok = decodeHash('bank1=40&s1=0,0,0,30&s2=1,1,0,-23', { check: coreCheck });
  assert.deepEqual(ok.errors, []);
  assert.equal(ok.setup.start1.bank, deg(30));
  assert.equal(ok.setup.start2.bank, deg(-23));
  assert.ok(decodeHash('bank2=10&s1=0,0,0,0&s2=1,1,0,-23', { check: coreCheck }).errors.some((e) => e.key === 's2'));
});

test('s1 without s2 (and s2 without s1) is an error; the starts stay drawn', opts, () => {
  for (const k of ['s1', 's2']) {
    const { setup, errors } = decodeHash(`${k}=0,0,0,0`);
    assert.equal(errors.length, 1);
    assert.equal(errors[0].key, k);
    assert.match(errors[0].message, /both starts or neither/);
    assert.equal(setup.start1, null);
    assert.equal(setup.start2, null);
  }
});

test('unknown and repeated keys are reported; "#" is optional', opts, () => {
  for (const [hash, key] of [['foo=1', 'foo'], ['SEED=3', 'SEED'], ['seed=3&Seed=4', 'Seed'], ['=5', ''], ['s3=1', 's3']]) {
    const { setup, errors } = decodeHash(hash);
    assert.equal(errors.length, 1, hash);
    assert.equal(errors[0].key, key);
    assert.match(errors[0].message, /is not a setup key: use one of case, p1, p2/);
    assert.equal(setup.seed, hash.startsWith('seed=3') ? 3 : 1);
  }
  const dup = decodeHash('seed=2&seed=3');
  assert.equal(dup.setup.seed, 2);
  assert.equal(dup.errors.length, 1);
  assert.match(dup.errors[0].message, /^seed = "3" is not allowed: given more than once/);
  assert.deepEqual(decodeHash('#seed=3&k=5'), decodeHash('seed=3&k=5'));
  assert.equal(decodeHash('#seed=3').setup.seed, 3);
});

test('decodeHash asks the core: a value it refuses is named and replaced by its default, the rest kept', opts, () => {
  // A stand-in for the core (the page passes the wasm's own checks): it refuses
  // one speed and one start, as a core with a physical maximum would.
  const asked = [];
  const check = (setup) => {
    asked.push(setup);
    if (setup.aircraft1.speed === 7777) return 'aircraft1.speed = 7777 is not allowed: must be below the physical maximum';
    if (setup.start1?.x === 7) return 'aircraft1.state.x: refused';
    return null;
  };
  const { setup, errors } = decodeHash('v1=7777&v2=3&seed=7&p2=mg3', { check });
  assert.deepEqual(errors.map((e) => e.key), ['v1']);
  assert.match(errors[0].message, /^v1 = "7777" is not allowed: .*aircraft1\.speed/);
  assert.equal(setup.aircraft1.speed, DEFAULT_SETUP.aircraft1.speed, 'v1 back to its default');
  assert.equal(setup.aircraft2.speed, 3, 'v2 kept');
  assert.equal(setup.seed, 7, 'seed kept');
  assert.equal(setup.p2, 'mg3', 'p2 kept');
  assert.equal(check(setup), null, 'what comes out passes the core');

  // Under a case, the default is the case's value.
  const c = decodeHash('case=III&v1=7777', { check });
  assert.deepEqual(c.errors.map((e) => e.key), ['v1']);
  assert.equal(c.setup.aircraft1.speed, CASES.III.aircraft1.speed);
  assert.equal(c.setup.case, 'III');

  // The starts go in pairs: both are named and both dropped.
  const st = decodeHash('s1=7,0,0,0&s2=1,1,0,0&seed=4', { check });
  assert.deepEqual(st.errors.map((e) => e.key).sort(), ['s1', 's2']);
  assert.equal(st.setup.start1, null);
  assert.equal(st.setup.start2, null);
  assert.equal(st.setup.seed, 4);

  // Keys that the core accepts only together are kept together (d_min = 4 alone is
  // above the default d_max).
  const dCheck = (x) => check(x) ?? (x.winSet.dMax > x.winSet.dMin ? null : 'rules.win_set.d_max: must exceed d_min');
  const d = decodeHash('dmin=4&dmax=6&v1=7777', { check: dCheck });
  assert.deepEqual(d.errors.map((e) => e.key), ['v1']);
  assert.deepEqual([d.setup.winSet.dMin, d.setup.winSet.dMax], [4, 6]);

  // A setup the core accepts is asked about once, and unchanged.
  asked.length = 0;
  const fine = decodeHash('v1=3&seed=2', { check });
  assert.deepEqual(fine.errors, []);
  assert.equal(asked.length, 1);
  assert.equal(fine.setup.aircraft1.speed, 3);
  // Without a check, decodeHash stays the page's own reading.
  assert.deepEqual(decodeHash('v1=7777').errors, []);
});

test('hostile input never throws and comes back as plain data', opts, () => {
  const xss = '<img src=x onerror=alert(1)>';
  for (const hash of [
    `p1=${encodeURIComponent(xss)}`, `${encodeURIComponent(xss)}=1`, xss, `#${xss}`,
    '%E0%A4%A', 'seed=%E0%A4%A', '%', '%%%', 'p1=%FF%FE', '====', '#?#?',
  ]) {
    const { setup, errors } = decodeHash(hash);
    assert.ok(Array.isArray(errors));
    assert.ok(errors.length >= 1, hash);
    for (const e of errors) {
      assert.deepEqual(Object.keys(e).sort(), ['key', 'message', 'value']);
      for (const v of Object.values(e)) assert.equal(typeof v, 'string');
    }
    assert.deepEqual(setup, cloneSetup(DEFAULT_SETUP), hash);
  }
  const e = decodeHash(`p1=${encodeURIComponent(xss)}`).errors[0];
  assert.equal(e.key, 'p1');
  assert.equal(e.value, xss); // the raw text, for textContent; never markup
  // Over-long values are refused and cut in the report.
  const long = `p1=${'x'.repeat(10000)}`;
  assert.equal(long.length, 10003);
  const l = decodeHash(long);
  assert.equal(l.errors.length, 1);
  assert.match(l.errors[0].message, /longer than 200 characters/);
  assert.ok(l.errors[0].value.length <= 201 && l.errors[0].message.length < 300);
  assert.equal(decodeHash(`seed=${'9'.repeat(201)}`).errors.length, 1);
  // Thousands of junk keys are cut off.
  const junk = decodeHash('a&'.repeat(5000));
  assert.ok(junk.errors.length <= 65, String(junk.errors.length));
  // Empty entries are no entries.
  assert.deepEqual(decodeHash('&&&'), { setup: cloneSetup(DEFAULT_SETUP), errors: [] });
  // Not even a string.
  for (const v of [undefined, null, 42, {}, []]) assert.deepEqual(decodeHash(v).setup, cloneSetup(DEFAULT_SETUP));
});

// Tactics as a link writes them (only the options that are not defaults), of every
// kind and option.
const SHORT = [
  'hold', 'random', 'greedy', 'mg', 'mg2', 'mg3', 'smcts', 'smcts-g', 'smcts-m', 'smcts-eg',
  'smcts-m:policy=thompson', 'smcts-m:policy=thompson,c1=2,c2=0.5', 'smcts-m:policy=ucb1-tuned',
  'smcts-m:policy=ucb1-tuned,c=0.7', 'smcts-m:c=0', 'smcts-m:c=1000000', 'smcts:policy=exp3',
  'smcts:policy=exp3,explore=0.1', 'smcts-g:policy=rm', 'smcts-g:policy=rm,explore=1',
  'smcts-eg:epsilon=0', 'smcts-eg:epsilon=1', 'smcts-eg:epsilon=0.25',
  'smcts-m:final=robust', 'smcts-m:final=robust-max', 'smcts-m:final=secure', 'smcts-m:final=secure,a=0',
  'smcts-m:final=secure,a=2.5', 'smcts-m:final=mixed', 'smcts-m:final=nash',
  'smcts-m:iterations=1', 'smcts-m:iterations=10000000000', 'smcts-m:time-ms=0.5', 'smcts-m:time-ms=3600000',
  'smcts-m:nodes=1', 'smcts-m:nodes=50000000', 'smcts-m:iterations=500,nodes=9',
  'smcts-m:iterations=500,time-ms=20,nodes=100', 'smcts-m:time-ms=20,nodes=9',
  'smcts-m:discount=1', 'smcts-m:discount=0.001', 'smcts-m:horizon=1', 'smcts-m:horizon=1000',
  'smcts-m:reuse=true', 'smcts-m:memory-mb=64',
  'smcts-m:policy=rm,explore=0.05,final=mixed,iterations=5000,discount=0.9,horizon=20,reuse=true',
];

test('tactics: the short text reads back as the same tactic, for every kind and option', opts, () => {
  for (const t of SHORT) {
    const r = m.readTactic(t);
    assert.equal(r.text, t);
    assert.equal(wasm.checkTactic(r.text), wasm.checkTactic(t), t);
    assert.ok(TACTIC_KINDS.includes(r.parsed.kind), t);
  }
  for (const kind of TACTIC_KINDS) assert.deepEqual(m.readTactic(kind).pairs, []);
  // The random tactics of the setup generator too.
  const r = rng(7);
  for (let i = 0; i < 500; i++) {
    const text = randomTactic(r);
    const short = m.tacticText(text);
    assert.equal(wasm.checkTactic(short), wasm.checkTactic(text), `${text} -> ${short}`);
    assert.equal(m.tacticText(short), short);
  }
});

test('tactics: the core\'s spellings and its left-to-right rules', opts, () => {
  const t = (x) => m.tacticText(x);
  assert.equal(t('mg-2'), 'mg2');
  assert.equal(t('MG-3'), 'mg3');
  assert.equal(t(' SMCTS-M : POLICY = RM , Iterations = 500 '), 'smcts-m:policy=rm,iterations=500');
  assert.equal(t('smcts-m:policy=ucb,final_move=robustmax,k_sim=5,gamma=0.5'), 'smcts-m:final=robust-max,discount=0.5,horizon=5');
  assert.equal(t('smcts-m:policy=rm,exploration=0.1'), 'smcts-m:policy=rm,explore=0.1');
  assert.equal(t('smcts-m:policy=duct'), 'smcts-m');
  assert.equal(t('smcts-m:policy=ucb1,c=0.2,nodes=9'), 'smcts-m'); // the paper's own values
  assert.equal(t('smcts-m:c=0.5,policy=rm'), 'smcts-m:policy=rm'); // policy= resets its parameters
  assert.equal(t('smcts-m:nodes=9,iterations=500'), 'smcts-m:iterations=500'); // the first budget replaces the paper's
  assert.equal(t('smcts-m:iterations=500,nodes=9'), 'smcts-m:iterations=500,nodes=9');
  assert.equal(t('smcts-m:playout=random'), 'smcts'); // the kind follows the playout, as the core names it
  assert.equal(t('smcts:playout=eps-greedy'), 'smcts-eg');
  assert.equal(t('smcts-m:epsilon=0.3'), 'smcts-eg:epsilon=0.3');
  assert.equal(t('smcts-m:a=3'), 'smcts-m:final=secure,a=3');
  assert.equal(t('smcts-m:reuse'), 'smcts-m:reuse=true');
  assert.equal(t('smcts-m:reuse=off'), 'smcts-m');
  assert.equal(t('smcts-m:memory=128'), 'smcts-m');
  // A tactic object reads as its string does.
  assert.equal(m.readTactic({ kind: 'smcts-m', timeMs: 50, iterations: 100 }).text, 'smcts-m:iterations=100,time-ms=50');
});

test('tactics: a bad one throws the core\'s error, whose path names the option', opts, () => {
  const cases = [
    ['foo', null], ['', null], ['mg4', null], ['smcts-m:bogus=1', null],
    ['smcts-m:policy=thompson,c=1', 'c'], ['smcts-m:c1=1', 'c1'], ['smcts-m:c=abc', 'c'], ['smcts-m:c=-1', 'c'],
    ['smcts-m:policy=rm,explore=0', 'explore'], ['smcts-m:epsilon=1.5', 'epsilon'], ['smcts-m:a=-1', 'a'],
    ['smcts-m:nodes=0', 'nodes'], ['smcts-m:nodes=1.5', 'nodes'], ['smcts-m:iterations=10000000001', 'iterations'],
    ['smcts-m:time-ms=0', 'time-ms'], ['smcts-m:discount=0', 'discount'], ['smcts-m:horizon=1001', 'horizon'],
    ['smcts-m:policy=foo', 'policy'], ['smcts-m:playout=foo', 'playout'], ['smcts-m:final=foo', 'final'],
    ['smcts-m:reuse=maybe', 'reuse'], ['smcts-m:memory-mb=0', 'memory-mb'], ['mg:policy=rm', 'policy'],
  ];
  for (const [text, option] of cases) {
    assert.throws(() => m.readTactic(text), (e) => {
      assert.ok(wasm.isDogfightError(e), `${text}: ${e}`);
      assert.equal(m.optionOf(e.path)?.key ?? null, option, `${text}: path ${e.path}`);
      return true;
    }, text);
    // In a setup the field is named, and the option within it.
    const why = coreCheck({ ...cloneSetup(DEFAULT_SETUP), p1: text });
    assert.ok(why, text);
    assert.equal(setField(DEFAULT_SETUP, 'p1', text).error?.key, 'p1', text);
  }
  // A link's bad option is named for the form to show it next to that option.
  assert.equal(decodeHash('p1=smcts-m:horizon=5000').errors[0].option, 'horizon');
  assert.equal(decodeHash('p2=smcts-m:time-ms=0').errors[0].option, 'time-ms');
  assert.equal(decodeHash('p2=nope').errors[0].option, undefined);
  assert.deepEqual(m.fieldOfPath('p1.time-ms'), { key: 'p1', option: 'time-ms' });
  assert.deepEqual(m.fieldOfPath('p2.timeMs'), { key: 'p2', option: 'time-ms' });
  assert.deepEqual(m.fieldOfPath('p2.tactic'), { key: 'p2', option: null });
});

test('toEngagementConfig and toStudyConfig give the wasm shapes', opts, () => {
  const s = presetSetup('III', 9);
  const e = toEngagementConfig(s);
  assert.deepEqual(e, {
    aircraft1: { speed: 2.5, rollRate: deg(45), bankMax: deg(23) },
    aircraft2: { speed: 2.5, rollRate: deg(22.5), bankMax: deg(23) },
    rules: { winSet: { dMin: 0.1, dMax: 3, bearingMax: deg(30), angleOffMax: deg(60) }, check: 'substep', shaping: { weight: 0.5 } },
    seed: 9,
    kGame: 70,
  });
  assert.ok(!('start1' in e) && !('start2' in e));
  s.start1 = { x: 1, y: 2, heading: 0.5, bank: 0 };
  s.start2 = { x: -1, y: 0, heading: -0.5, bank: 0.1 };
  const f = toEngagementConfig(s);
  assert.deepEqual(f.start1, s.start1);
  assert.deepEqual(f.start2, s.start2);
  assert.notEqual(f.start1, s.start1); // a copy, not the setup's object
  const st = toStudyConfig(presetSetup('IV', 5), 200);
  assert.deepEqual(st, {
    p1: 'smcts-m', p2: 'mg',
    aircraft1: { speed: 2.5, rollRate: deg(22.5), bankMax: deg(23) },
    aircraft2: { speed: 2.5, rollRate: deg(45), bankMax: deg(23) },
    winSet: { dMin: 0.1, dMax: 3, bearingMax: deg(30), angleOffMax: deg(60) },
    shaping: { weight: 0.5 },
    check: 'substep', kGame: 70, games: 200, seed: 5,
  });
});

test('describeSetup names the case or the tactics', opts, () => {
  assert.equal(describeSetup(presetSetup('II', 3)), 'Case II: SMCTS-M vs MG, seed 3');
  assert.equal(describeSetup(presetSetup('I', 0)), 'Case I: MG vs MG, seed 0');
  const s = presetSetup('II', 3);
  s.p1 = 'smcts-m:policy=rm';
  s.p2 = 'mg-3';
  assert.equal(describeSetup(s), 'custom: smcts-m:policy=rm vs mg3');
});

test('setField edits one field, checks it against the rest, resets the case', opts, () => {
  const s = presetSetup('II', 1);
  const a = setField(s, 'roll2', '22.5');
  assert.equal(a.error, null);
  assert.equal(a.setup.aircraft2.rollRate, deg(22.5));
  assert.equal(a.setup.case, null);
  assert.equal(matchCase(a.setup), 'III');
  assert.equal(s.aircraft2.rollRate, deg(45)); // the input is not touched
  // A rule between fields is the core's, not this module's: d_min = 3 reads, and the
  // core refuses it (naming d_max, which must exceed it).
  const b = setField(s, 'dmin', '3');
  assert.equal(b.error, null);
  assert.match(coreCheck(b.setup), /^rules\.winSet\.dMax /);
  assert.deepEqual(m.fieldOfPath('rules.winSet.dMax'), { key: 'dmax', option: null });
  assert.equal(setField(s, 'dmin', '-1').error.key, 'dmin');
  assert.equal(setField(s, 'p1', 'smcts-m:c=9,policy=rm').setup.p1, 'smcts-m:policy=rm');
  assert.match(setField(s, 'p1', 'mg:c=1').error.message, /^p1 = "mg:c=1" is not allowed: .*tactic mg has no options/);
  assert.equal(setField(s, 'k', '12').setup.kGame, 12);
  assert.equal(setField(s, 'check', 'decision').setup.check, 'decision');
  assert.equal(setField(s, 'seed', '77').setup.seed, 77);
  assert.equal(setField(s, 'case', 'I').error.key, 'case');
  // A custom start's bank limits the bank limit, and the starts go in pairs.
  const c = cloneSetup(s);
  c.start1 = { x: 0, y: 0, heading: 0, bank: deg(20) };
  c.start2 = { x: 1, y: 1, heading: 0, bank: 0 };
  assert.match(coreCheck(setField(c, 'bank1', '15').setup), /^aircraft1\.state\.bank /);
  assert.deepEqual(m.fieldOfPath('aircraft1.state.bank'), { key: 's1', option: null });
  assert.equal(coreCheck(setField(c, 'bank1', '25').setup), null);
  assert.equal(setField(c, 's1', '1,1,45,-10').setup.start1.heading, deg(45));
  assert.equal(setField(s, 's1', '1,1,45,-10').error.key, 's1');
  const cleared = setField(c, 's2', '');
  assert.equal(cleared.setup.start1, null);
  assert.equal(cleared.setup.start2, null);
  // fieldText is what the form shows.
  assert.equal(fieldText(s, 'roll1'), '45');
  assert.equal(fieldText(c, 's1'), '0,0,0,20');
  assert.equal(fieldText(s, 's1'), '');
});

// The same values are refused by this module and by the core (the native CLI reads
// the same validation as the wasm build). Skipped without cargo.
test('the numeric limits agree with the core (native CLI)', { timeout: 900000, skip: NEEDS_WASM }, (t) => {
  const which = spawnSync('cargo', ['--version'], { encoding: 'utf8' });
  if (which.error || which.status !== 0) {
    t.skip('cargo is not installed: cannot run the native CLI to compare limits');
    return;
  }
  const help = spawnSync('cargo', ['run', '--release', '-q', '--bin', 'dogfight', '--', 'play', '--help'], { cwd: REPO, encoding: 'utf8' });
  if (help.status !== 0) {
    t.skip(`the native CLI did not build or run (status ${help.status}): ${String(help.stderr).slice(0, 300)}`);
    return;
  }
  for (const flag of ['--p1-roll-rate', '--p2-bank-max', '--p1-speed', '--k-game', '--p1']) assert.ok(help.stdout.includes(flag), flag);
  const targetDir = process.env.CARGO_TARGET_DIR ? path.resolve(REPO, process.env.CARGO_TARGET_DIR) : path.join(REPO, 'target');
  const bin = path.join(targetDir, 'release', process.platform === 'win32' ? 'dogfight.exe' : 'dogfight');
  const run = (args) => {
    // One maneuver is enough to get past validation; keep the accepted runs short.
    const all = ['play', ...(args[0] === '--k-game' ? [] : ['--k-game', '1']), ...args];
    const r = existsSync(bin)
      ? spawnSync(bin, all, { cwd: REPO, encoding: 'utf8' })
      : spawnSync('cargo', ['run', '--release', '-q', '--bin', 'dogfight', '--', ...all], { cwd: REPO, encoding: 'utf8' });
    return r.status;
  };
  // [CLI flag, value, hash key (same units: deg/s, deg, m/s), should both refuse?]
  const limits = [
    ['--p1-roll-rate', '-1', 'roll1', true],
    ['--p1-roll-rate', '572957', 'roll1', false],
    ['--p1-roll-rate', '572958', 'roll1', true], // just above 10^4 rad/s
    ['--p2-bank-max', '90', 'bank2', true],
    ['--p2-bank-max', '89.99', 'bank2', false],
    ['--p1-speed', '0', 'v1', true],
    ['--p1-speed', '10000', 'v1', false],
    ['--p1-speed', '10000.01', 'v1', true],
    ['--k-game', '0', 'k', true],
    ['--k-game', '100001', 'k', true],
    ['--p1', 'smcts-m:policy=thompson,c=1', 'p1', true],
    ['--p1', 'smcts-m:horizon=1001', 'p1', true],
    ['--p1', 'smcts-m:horizon=1000,nodes=1', 'p1', false],
    ['--p1', 'smcts-m:policy=rm,explore=0', 'p1', true],
    ['--p1', 'mg4', 'p1', true],
  ];
  for (const [flag, value, key, refuse] of limits) {
    const status = run([flag, value]);
    const js = decodeHash(new URLSearchParams([[key, value]]).toString()).errors;
    assert.equal(status, refuse ? 2 : 0, `CLI ${flag} ${value}: exit ${status}`);
    assert.equal(js.length > 0, refuse, `JS ${key}=${value}: ${JSON.stringify(js)}`);
  }
});

// ---------------------------------------------------------------------------------
// The form, the hash and the checks are the description's

/** Degrees for an angle field's range, as the form shows it. */
const shownBound = (x, angle) => (angle ? Number((x * (180 / Math.PI)).toPrecision(12)) : x);

test('the form is the description: every tactic, option and field with its range, default and help', opts, () => {
  const d = wasm.describe();
  assert.deepEqual(m.form.tactics.map((t) => [t.name, t.label, t.help, t.search, t.playout]),
    d.tactics.map((t) => [t.name, t.label, t.help, t.search, t.playout]));
  // Every search option, in the core's order, as the core describes it.
  assert.deepEqual(m.form.options.map((o) => o.key), d.searchOptions.map((o) => o.key));
  for (const [i, o] of d.searchOptions.entries()) {
    const f = m.form.options[i];
    for (const k of ['jsKey', 'kind', 'range', 'default', 'defaults', 'when', 'group', 'label', 'unit', 'help']) {
      assert.deepEqual(f[k], o[k], `${o.key}.${k}`);
    }
    assert.deepEqual(f.choices, o.choices.map((c) => ({ value: c.value, label: c.label })), `${o.key}.choices`);
  }
  // Every field of the hash that the description has, with its range (degrees for
  // angles), default, unit and help.
  const lists = { v: ['aircraft', 'speed'], roll: ['aircraft', 'rollRate'], bank: ['aircraft', 'bankMax'] };
  const where = {
    ...Object.fromEntries([1, 2].flatMap((i) => Object.entries(lists).map(([k, v]) => [`${k}${i}`, v]))),
    dmin: ['winSet', 'dMin'], dmax: ['winSet', 'dMax'], psi: ['winSet', 'bearingMax'], phi: ['winSet', 'angleOffMax'],
    seed: ['engagement', 'seed'], k: ['engagement', 'kGame'], w: ['shaping', 'weight'],
  };
  for (const [key, [list, name]] of Object.entries(where)) {
    const info = d[list].find((x) => x.key === name);
    const f = m.form.fields.find((x) => x.key === key);
    assert.ok(info && f, key);
    assert.deepEqual(f.range, info.range, `${key}.range`);
    assert.deepEqual(f.shownRange, { ...info.range, min: shownBound(info.range.min, info.angle), max: shownBound(info.range.max, info.angle) }, `${key}.shownRange`);
    assert.equal(f.default, info.default, `${key}.default`);
    assert.equal(f.help, info.help, `${key}.help`);
    assert.equal(f.type, info.range.integer ? 'integer' : info.angle ? 'angle' : 'number', `${key}.type`);
    assert.equal(f.unit, info.angle ? info.unit.replace('rad', 'deg') : info.unit, `${key}.unit`);
  }
  assert.deepEqual(m.form.fields.find((f) => f.key === 'check').choices, d.check.map((c) => ({ value: c.value, label: c.label })));
  assert.deepEqual(m.form.fields.find((f) => f.key === 'case').choices.map((c) => c.value), d.cases.map((c) => c.name));
  // The paper's cases are the description's.
  for (const c of d.cases) {
    const s = CASES[c.name];
    assert.deepEqual([s.p1, s.p2], c.tactics);
    assert.deepEqual([s.aircraft1.rollRate, s.aircraft2.rollRate], c.aircraft.map((a) => a.rollRate));
    assert.deepEqual(s.winSet, d.presets.rules.winSet);
    assert.equal(s.kGame, d.presets.kGame);
  }
});

/** A search option the engine does not have: the test's own. */
const KNOB = {
  key: 'test-knob', jsKey: 'testKnob', aliases: ['knob'], kind: 'number', choices: [],
  range: { min: 0, max: 10, minOpen: true, maxOpen: false, integer: false },
  default: 2.5, defaults: [], when: {}, group: 'knobs', label: 'Test knob', unit: 'kN', help: 'A knob only this test has.',
};

/**
 * The real core, plus `test-knob`: it reads the knob from tactic strings and objects
 * and hands the rest to the wasm. It refuses a knob outside `KNOB.range` as the core
 * refuses an option out of its range (a `DogfightError` with `path` and `rule`), unless
 * `checks` is false: then any value passes, so that a refusal seen with it could only
 * be the page's own.
 */
function coreWithKnob({ checks = true } = {}) {
  const split = (spec) => {
    if (typeof spec !== 'string') {
      const { testKnob, ...rest } = spec;
      return [rest, testKnob];
    }
    const [kind, tail = ''] = spec.split(/:(.*)/s);
    let knob;
    const parts = tail.split(',').filter((p) => {
      const [k, v] = p.split('=').map((x) => x.trim());
      if (k === 'test-knob' || k === 'knob' || k === 'testKnob') knob = Number(v);
      return !(k === 'test-knob' || k === 'knob' || k === 'testKnob');
    });
    return [parts.length ? `${kind}:${parts.join(',')}` : kind, knob];
  };
  return {
    parseTactic(spec) {
      const [rest, knob] = split(spec);
      const p = wasm.parseTactic(rest);
      if (!p.search) return p;
      const v = knob ?? KNOB.default;
      const { min, max } = KNOB.range;
      if (checks && !(v > min && v <= max)) {
        const rule = `must be a finite number in (${min}, ${max}]`;
        throw Object.assign(new Error(`test-knob = ${v} is not allowed: ${rule}`), { name: 'DogfightError', path: 'test-knob', rule });
      }
      return {
        ...p,
        name: v === KNOB.default ? p.name : `${p.name}${p.name.includes(':') ? ',' : ':'}test-knob=${v}`,
        options: { ...p.options, testKnob: v },
        // A core that knows the knob writes it when it is not its default.
        shortPairs: v === KNOB.default ? p.shortPairs : [...p.shortPairs, ['test-knob', String(v)]],
      };
    },
    randomSeed: () => wasm.randomSeed(),
  };
}

test('an option added to the description shows up in the form, the hash and the checks with no JS edit', opts, () => {
  const d = structuredClone(wasm.describe());
  d.searchOptions.push(KNOB);
  const k = createSetupModel(d, coreWithKnob());
  // The form has it, with its label, help, unit, range and default.
  const f = k.form.options.find((o) => o.key === 'test-knob');
  assert.ok(f, 'test-knob is in the form');
  assert.deepEqual([f.label, f.help, f.unit, f.kind, f.default, f.group], [KNOB.label, KNOB.help, KNOB.unit, KNOB.kind, KNOB.default, KNOB.group]);
  assert.deepEqual(f.range, KNOB.range);
  assert.equal(k.form.options.at(-1).key, 'test-knob', 'in the description\'s order');
  // A hash carrying it decodes and encodes back; its default is not written.
  const { setup, errors } = k.decodeHash('p1=smcts-m:policy=rm,test-knob=7&seed=3');
  assert.deepEqual(errors, []);
  assert.equal(k.encodeHash(setup), 'p1=smcts-m%3Apolicy%3Drm%2Ctest-knob%3D7&seed=3');
  assert.equal(k.readTactic(setup.p1).parsed.options.testKnob, 7);
  assert.equal(k.tacticText('smcts-m:test-knob=2.5'), 'smcts-m');
  assert.equal(k.tacticText({ kind: 'smcts-m', testKnob: 4 }), 'smcts-m:test-knob=4');
  // The form sets it like any option, and names it in the core's paths.
  assert.equal(k.setField(k.defaultSetup, 'p2', 'smcts:test-knob=0.5').setup.p2, 'smcts:test-knob=0.5');
  assert.equal(k.optionOf('testKnob')?.key, 'test-knob');
  assert.equal(k.optionOf('knob')?.key, 'test-knob');
  assert.deepEqual(k.fieldOfPath('p1.test-knob'), { key: 'p1', option: 'test-knob' });
  // A value outside its range is refused by the core, and the page shows the core's words.
  for (const bad of ['0', '10.5', '-1']) {
    const r = k.decodeHash(`p1=smcts-m:test-knob=${bad}`);
    assert.equal(r.errors.length, 1, bad);
    assert.equal(r.errors[0].key, 'p1');
    assert.match(r.errors[0].message, /test-knob = -?[\d.]+ is not allowed: must be a finite number in \(0, 10\]$/, r.errors[0].message);
    assert.equal(r.setup.p1, k.defaultSetup.p1, 'the default stays');
    const e = k.setField(k.defaultSetup, 'p1', `smcts-m:test-knob=${bad}`).error;
    assert.match(e.message, /must be a finite number in \(0, 10\]/);
  }
  assert.throws(() => k.readTactic('smcts-m:test-knob=11'), (e) => k.optionOf(e.path)?.key === 'test-knob');
  // The page has no check of its own: what its core takes, it takes.
  const lax = createSetupModel(d, coreWithKnob({ checks: false }));
  assert.deepEqual(lax.decodeHash('p1=smcts-m:test-knob=11').errors, []);
  assert.equal(lax.readTactic('smcts-m:test-knob=-1').parsed.options.testKnob, -1);
  // And the real model knows nothing of it: the page holds no list of its own.
  assert.equal(m.form.options.some((o) => o.key === 'test-knob'), false);
  assert.equal(m.decodeHash('p1=smcts-m:test-knob=7').errors.length, 1);
});

test('a field\'s range is the description\'s: a changed range changes the hash\'s check', opts, () => {
  const d = structuredClone(wasm.describe());
  d.engagement.find((f) => f.key === 'kGame').range.max = 50;
  const k = createSetupModel(d, wasm);
  assert.match(k.decodeHash('k=60').errors[0]?.message ?? '', /^k = "60" is not allowed: must be an integer in \[1, 50\]$/);
  assert.deepEqual(m.decodeHash('k=60').errors, []);
  assert.equal(k.form.fields.find((f) => f.key === 'k').range.max, 50);
});

test('a range in degrees says its limits round: a limit set in radians is rounded inward, with its radians', () => {
  const r = (min, max, o = {}) => ({ min, max, minOpen: false, maxOpen: false, integer: false, ...o });
  // Limits set in degrees read as degrees.
  assert.equal(rangeRule(r(0, Math.PI / 2, { maxOpen: true }), true, 'deg'), 'must be a number in [0, 90) deg');
  assert.equal(rangeRule(r(-(23 * Math.PI) / 180, (23 * Math.PI) / 180), true, 'deg'), 'must be a number in [-23, 23] deg');
  // Limits set in radians: every number shown is allowed, the core's limits follow.
  assert.equal(rangeRule(r(0, 10000), true, 'deg/s'), 'must be a number in [0, 572957] deg/s ([0, 10000] rad/s)');
  assert.equal(rangeRule(r(-1.5, 1.5), true, 'deg'), 'must be a number in [-85.9, 85.9] deg ([-1.5, 1.5] rad)');
  assert.equal(rangeRule(r(-1000, 1000), true, 'deg'), 'must be a number in [-57295, 57295] deg ([-1000, 1000] rad)');
  // Other units as they are.
  assert.equal(rangeRule(r(0.001, 10000), false, 'm/s'), 'must be a number in [0.001, 10000] m/s');
});
