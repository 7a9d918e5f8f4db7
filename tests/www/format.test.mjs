// Tests of www/shared/format.js, the page's number formats: `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { DASH, formatCount, formatInteger, formatPercent, formatValue } from '../../www/shared/format.js';

test('formatPercent, formatValue, formatCount, formatInteger', () => {
  assert.equal(formatPercent(0.543), '54%');
  assert.equal(formatPercent(0.5436, 1), '54.4%');
  assert.equal(formatPercent(1), '100%');
  assert.equal(formatPercent(-0.001), '0%');
  assert.equal(formatPercent(NaN), '\u2013');
  assert.equal(formatPercent(null), '\u2013');
  assert.equal(formatValue(0.57349, 3), '0.573');
  assert.equal(formatValue(-0.0001), '0.00');
  assert.equal(formatValue(undefined), '\u2013');
  assert.equal(formatCount(950), '950');
  assert.equal(formatCount(999.6), '1k');
  assert.equal(formatCount(1000), '1k');
  assert.equal(formatCount(12345), '12.3k');
  assert.equal(formatCount(2210), '2.21k');
  assert.equal(formatCount(999999), '1M');
  assert.equal(formatCount(4.56e6), '4.56M');
  assert.equal(formatCount(-12345), '-12.3k');
  assert.equal(formatCount(-0.2), '0');
  assert.equal(formatCount(Infinity), '\u2013');
  assert.equal(formatInteger(12345), '12,345');
  assert.equal(formatInteger(null), '\u2013');
  // One decimal, as the matrix view writes strategies.
  assert.equal(formatPercent(1 / 3, 1), '33.3%');
  assert.equal(formatPercent(1, 1), '100.0%');
  assert.equal(formatPercent(-1e-12, 1), '0.0%');
  assert.equal(formatPercent(null, 1), '\u2013');
});

test('DASH is the en dash every helper writes for no value', () => {
  assert.equal(DASH, '\u2013');
  for (const f of [formatCount, formatInteger, formatPercent, formatValue]) assert.equal(f(undefined), DASH);
});
