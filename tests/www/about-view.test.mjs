// Tests of www/dogfight/views/about-view.js: the numbers of "How it works" come from the
// core's description, and every place the markup keeps for one has its fact.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { aboutFacts } from '../../www/dogfight/views/about-view.js';
import { PLAYGROUND_HTML } from '../../www/dogfight/markup.js';

const DESCRIPTION = JSON.parse(readFileSync(new URL('../../src/boundary/description.json', import.meta.url), 'utf8'));

test('the panel\'s numbers are the description\'s: the paper\'s aircraft, win set, game length and playouts', () => {
  assert.deepEqual(aboutFacts(DESCRIPTION), {
    speed: '2.5 m/s', maneuver: 'second', rollRate: '45°/s', bankMax: '23°', dMin: '0.1 m', dMax: '3 m',
    bearingMax: '30°', angleOffMax: '60°', kGame: '70', playout: '10 s', substep: '0.05 s', closing: '5 m/s',
    evaluation: DESCRIPTION.evaluation.label, swing: '0.05',
  });
  // Another core, other words: nothing of the paper is kept here.
  const d = structuredClone(DESCRIPTION);
  d.presets.aircraft.speed = 3;
  d.presets.aircraft.substeps = 10;
  d.presets.kGame = 50;
  const f = aboutFacts(d);
  assert.deepEqual([f.speed, f.maneuver, f.kGame, f.playout, f.closing], ['3 m/s', '0.5 s', '50', '5 s', '6 m/s']);
});

test('every place the markup keeps for a number has its fact, and no number of the core is written in the panel', () => {
  const keys = [...PLAYGROUND_HTML.matchAll(/data-fact="([^"]+)"/g)].map((m) => m[1]);
  const facts = aboutFacts(DESCRIPTION);
  assert.ok(keys.length >= 10, `${keys.length} places`);
  for (const k of keys) assert.ok(Object.hasOwn(facts, k), k);
  const about = PLAYGROUND_HTML.slice(PLAYGROUND_HTML.indexOf('id="about"'));
  for (const written of ['2.5 m/s', '45°', '23°', '0.1 m', '3 m away', '30°', '60°', '70 maneuvers', '0.05 s']) {
    assert.ok(!about.includes(written), written);
  }
});
