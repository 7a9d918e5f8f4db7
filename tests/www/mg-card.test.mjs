// Tests of www/dogfight/insight/mg-card.js (MG's insight card) on a minimal fake DOM.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { fillMgCard } from '../../www/dogfight/insight/mg-card.js';

class El {
  constructor(doc, tag) {
    Object.assign(this, { ownerDocument: doc, tagName: tag.toUpperCase(), children: [], attrs: {}, className: '', hidden: false, text: '' });
  }
  get textContent() { return this.children.length ? this.children.map((c) => c.textContent).join('') : this.text; }
  set textContent(v) { this.children = []; this.text = String(v); }
  append(...n) { this.children.push(...n); }
  replaceChildren(...n) { this.children = n; }
  setAttribute(k, v) { this.attrs[k] = String(v); }
  *walk() { yield this; for (const c of this.children) yield* c.walk(); }
  all(tag) { return [...this.walk()].filter((e) => e.tagName === tag); }
}
const doc = { createElement: (t) => new El(doc, t) };

const mg = { matrix: [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6], [0.7, 0.8, 0.9]], strategy: [0, 0.25, 0.75], value: 0.65 };

test('fillMgCard: the matrix, the maxmin mix, the sampled maneuver; hidden without MG', () => {
  const box = new El(doc, 'div');
  fillMgCard(box, { action: 'right', mg }, { me: 'red', other: 'blue' });
  assert.equal(box.hidden, false);
  const table = box.all('TABLE')[0];
  assert.equal(table.attrs['data-testid'], 'mg-matrix');
  const rows = table.all('TBODY')[0].children;
  assert.deepEqual(rows.map((r) => r.children[0].textContent), ['left', 'hold', 'right']);
  assert.deepEqual(rows[2].children.slice(1, 4).map((c) => c.textContent), ['0.700', '0.800', '0.900']);
  assert.deepEqual(rows.map((r) => r.children[4].textContent), ['0%', '25%', '75%']);
  assert.equal(rows[2].className, 'mg-sampled');
  assert.match(box.textContent, /sampled: right\./);
  assert.match(box.textContent, /value 0\.650/);
  assert.match(table.all('CAPTION')[0].textContent, /rows red's maneuvers, columns blue's/);

  fillMgCard(box, { action: 'hold', report: {}, mg: null }, { me: 'red', other: 'blue' });
  assert.equal(box.hidden, true);
  assert.equal(box.children.length, 0);
  fillMgCard(box, null, { me: 'red', other: 'blue' });
  assert.equal(box.hidden, true);
});
