// Tests of www/matrix/matrix-hash.js: the matrix mode's URL hash, written and read
// back, told apart from the dogfight's. Run with `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { MATRIX_HASH_KEYS, decodeMatrixHash, encodeMatrixHash, isMatrixHash } from '../../www/matrix/matrix-hash.js';

test('isMatrixHash: the leading token, with or without #; never a dogfight setup', () => {
  for (const h of ['matrix', '#matrix', '#matrix&game=rps', 'matrix&m=1,2;3,4']) assert.equal(isMatrixHash(h), true, h);
  for (const h of ['', '#', '#case=III&seed=7', 'p1=mg&p2=mg3', 'matrixx', '#matrix=1', 'seed=1&matrix', null, 7]) {
    assert.equal(isMatrixHash(h), false, String(h));
  }
});

test('encode then decode gives the state back, numbers to the bit', () => {
  const state = {
    game: 'biased-rps',
    matrix: [[0, -0.25, 0.5], [0.25, 1 / 3, -0.05], [-1e-7, 1e21, 5e-324]],
    policy: 'exp3',
    iterations: 10000,
    seed: 9007199254740991,
  };
  const hash = encodeMatrixHash(state);
  assert.ok(hash.startsWith('matrix&game=biased-rps&m=0,-0.25,0.5;'), hash);
  // Commas and semicolons stay readable in a link.
  assert.ok(!/%2C|%3B/i.test(hash), hash);
  const back = decodeMatrixHash(`#${hash}`);
  assert.deepEqual(back, { ...state, errors: [] });
  assert.ok(isMatrixHash(hash));
});

test('encode leaves out what is not given; the keys in a fixed order', () => {
  assert.equal(encodeMatrixHash({ game: 'rps', policy: 'rm', iterations: 1000, seed: 1 }), 'matrix&game=rps&policy=rm&iterations=1000&seed=1');
  assert.equal(encodeMatrixHash({}), 'matrix');
  assert.deepEqual(MATRIX_HASH_KEYS, ['game', 'm', 'policy', 'iterations', 'seed']);
  assert.deepEqual(decodeMatrixHash('matrix'), { errors: [] });
});

test('decode: bad parts are reported and left out; a bad payoff is NaN for the core to name', () => {
  const r = decodeMatrixHash('#matrix&m=1,,x;2,3,%E2%88%924&iterations=1e3&seed=-2&what=1&policy=rm&policy=ucb1&game=%ZZ');
  assert.equal(r.policy, 'rm');
  assert.equal(r.iterations, undefined);
  assert.equal(r.seed, undefined);
  assert.equal(r.game, undefined);
  assert.equal(r.matrix?.length, 2);
  assert.ok(Number.isNaN(r.matrix?.[0][1]) && Number.isNaN(r.matrix?.[0][2]));
  assert.deepEqual(r.matrix?.[1], [2, 3, -4], 'a typed minus sign reads as minus');
  const keys = r.errors.map((e) => e.key);
  assert.deepEqual(keys, ['iterations', 'seed', 'what', 'policy', 'game']);
  assert.match(r.errors[0].message, /iterations = "1e3" is not allowed: must be a whole number/);
  assert.match(r.errors[2].message, /"what" is not a key of the matrix mode/);
  assert.match(r.errors[3].message, /more than once/);
  // Not a matrix hash at all: one error, nothing read.
  const d = decodeMatrixHash('#case=II');
  assert.equal(d.errors.length, 1);
  assert.equal(d.matrix, undefined);
  // An over-long hash is cut, and says so.
  const long = decodeMatrixHash(`matrix&m=${'1,'.repeat(5000)}1`);
  assert.match(long.errors[0].message, /longer than/);
});
