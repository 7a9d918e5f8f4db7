// Tests of www/dogfight/explain.js, the words of the outcome card: `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { conditionText } from '../../www/dogfight/explain.js';

const range = (value, holds) => ({ key: 'range', label: 'range d', unit: 'm', value, min: 0.1, max: 3, holds, shortfall: 0 });
const bearing = (value, holds) => ({ key: 'bearing', label: 'bearing ψ', unit: '°', value, min: null, max: 30, holds, shortfall: 0 });

test('a condition that holds reads as the inequality it meets', () => {
  assert.equal(conditionText(range(2.62, true)), '0.1 m < range d 2.62 m < 3 m');
  assert.equal(conditionText(bearing(27.8, true)), 'bearing ψ 27.8° < 30°');
});

test('a condition that fails says on which side, then what it needed', () => {
  assert.equal(conditionText(range(3.42, false)), 'range d 3.42 m ≥ 3 m (needs 0.1 m to 3 m)');
  assert.equal(conditionText(range(0.05, false)), 'range d 0.05 m ≤ 0.1 m (needs 0.1 m to 3 m)');
  assert.equal(conditionText(bearing(120.3, false)), 'bearing ψ 120.3° ≥ 30° (needs < 30°)');
});
