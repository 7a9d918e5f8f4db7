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

test('a condition shows as many digits as decide it: never "30.0° < 30°"', () => {
  assert.equal(conditionText(bearing(29.97, true)), 'bearing ψ 29.97° < 30°');
  assert.equal(conditionText(bearing(29.9996, true)), 'bearing ψ 29.9996° < 30°');
  assert.equal(conditionText(range(2.9991, true)), '0.1 m < range d 2.999 m < 3 m');
  assert.equal(conditionText(range(0.1004, true)), '0.1 m < range d 0.1004 m < 3 m');
  // A limit with more digits than the usual shows them where they decide.
  assert.equal(conditionText({ ...bearing(29.96, true), max: 29.97 }), 'bearing ψ 29.96° < 29.97°');
  // A value that fails never contradicts its verdict at the usual digits.
  assert.equal(conditionText(bearing(30.02, false)), 'bearing ψ 30.0° ≥ 30° (needs < 30°)');
  // Degrees as the core gives them: the paper's 30° limit in degrees is 29.999999999999996.
  assert.equal(conditionText({ ...bearing(29.96, true), max: 29.999999999999996 }), 'bearing ψ 29.96° < 30°');
  assert.equal(conditionText({ ...bearing(29.999999999999996, false), max: 29.999999999999996 }), 'bearing ψ 30.0° ≥ 30° (needs < 30°)');
});

test('the readout shows a side in its win set with the digits that keep it inside', async () => {
  const { readoutText } = await import('../../www/dogfight/views/readout-view.js');
  const conditions = [
    { key: 'range', label: 'range d', unit: 'm', angle: false, limits: ['dMin', 'dMax'] },
    { key: 'bearing', label: 'bearing ψ', unit: 'rad', angle: true, limits: ['bearingMax'] },
    { key: 'angleOff', label: 'angle-off φ', unit: 'rad', angle: true, limits: ['angleOffMax'] },
  ];
  const rad = (deg) => (deg * Math.PI) / 180;
  const winSet = { dMin: 0.1, dMax: 3, bearingMax: rad(30), angleOffMax: rad(60) };
  const g = { t: 1, range: 2.9991, bearing: [rad(29.97), rad(100)], angleOff: [rad(10), rad(59.99)], inWinSet: [true, false] };
  const text = readoutText(g, conditions, winSet);
  assert.equal(text.lines[0], 'Blue: bearing ψ 29.97° · angle-off φ 10.0° · range d 2.999 m · in its win set');
  // Out of its win set, nothing is claimed and the usual digits stay.
  assert.equal(text.lines[1], 'Red: bearing ψ 100.0° · angle-off φ 60.0° · range d 3.00 m');
});
