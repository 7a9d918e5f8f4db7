// Links to a setup (www/shared/links.js), the loading line (www/dogfight/loading.js) and the rounding
// of a dragged start (www/dogfight/views/arena-view.js): the parts of sharing and loading that need
// no DOM.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { playgroundLink, embedCode } from '../../www/shared/links.js';
import { loadingText } from '../../www/dogfight/loading.js';
import { roundStart } from '../../www/dogfight/views/arena-view.js';

const BASE = 'https://course.example/smcts/www/widget.js';

test('playgroundLink: index.html next to the base, the setup as its hash', () => {
  assert.equal(playgroundLink('case=I&seed=7', BASE), 'https://course.example/smcts/www/index.html#case=I&seed=7');
  assert.equal(playgroundLink('#seed=2', BASE), 'https://course.example/smcts/www/index.html#seed=2');
  assert.equal(playgroundLink('', BASE), 'https://course.example/smcts/www/index.html');
});

test('embedCode: the module script and an element with the setup, attribute-escaped', () => {
  assert.equal(
    embedCode('case=I&seed=7', BASE),
    '<script type="module" src="https://course.example/smcts/www/widget.js"></script>\n'
      + '<smcts-dogfight setup="case=I&amp;seed=7" autoplay controls="minimal" show="arena"></smcts-dogfight>',
  );
  // Nothing in a setup string can close the attribute or open a tag.
  const code = embedCode('p1="><script>x</script>', BASE);
  assert.doesNotMatch(code.split('\n')[1], /"><script>|<script>x/);
  assert.match(code, /setup="p1=&quot;&gt;&lt;script&gt;x&lt;\/script&gt;"/);
  assert.doesNotMatch(embedCode('', BASE), /setup=/);
});

test('loadingText: the size on the wire when known', () => {
  assert.equal(loadingText(null), 'Loading the engine…');
  assert.equal(loadingText(NaN), 'Loading the engine…');
  assert.equal(loadingText(0), 'Loading the engine…');
  assert.equal(loadingText(205_275), 'Loading the engine (0.2 MB)…');
  assert.equal(loadingText(590_092), 'Loading the engine (0.6 MB)…');
});

test('roundStart: 1 mm and 0.01°, and short in a link', () => {
  const deg = Math.PI / 180;
  const r = roundStart({ x: 1.23456789, y: -0.0004, heading: 12.345678 * deg, bank: -3.14159 * deg });
  assert.equal(r.x, 1.235);
  assert.equal(r.y, 0); // not -0
  assert.ok(Math.abs(r.heading / deg - 12.35) < 1e-9, String(r.heading / deg));
  assert.ok(Math.abs(r.bank / deg + 3.14) < 1e-9, String(r.bank / deg));
  assert.equal(Object.is(r.y, -0), false);
  const noBank = roundStart({ x: 0.1, y: 0.2, heading: 0 });
  assert.equal('bank' in noBank, false);
});
