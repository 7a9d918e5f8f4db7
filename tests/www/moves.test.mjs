// Tests of www/dogfight/moves.js: the move list's row at a time, its drawn window, its
// marks' labels and the record the session keeps. `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { rowAt, visibleRows, markLabel, MoveRecord } from '../../www/dogfight/moves.js';

const rows = [1, 2, 3].map((k) => ({ k, start: k - 1, end: k === 3 ? 2.4 : k, maneuvers: ['left', 'hold'], evaluation: 0.5 + k / 100, change: 0.01, marks: [] }));

test('the row of a time: the maneuver flown over it; none at the start', () => {
  assert.equal(rowAt(rows, 0), -1);
  assert.equal(rowAt(rows, 0.05), 0);
  assert.equal(rowAt(rows, 1), 0, 'the end of a maneuver is its row');
  assert.equal(rowAt(rows, 1.5), 1);
  assert.equal(rowAt(rows, 2.4), 2, 'a win ends the last maneuver early');
  assert.equal(rowAt(rows, 99), 2);
  assert.equal(rowAt([], 3), -1);
});

test('only the rows that show are drawn, a few beyond each edge, whatever the game\'s length', () => {
  assert.deepEqual(visibleRows(100_000, 0, 210, 30), [0, 16]);
  const [from, to] = visibleRows(100_000, 30 * 5000, 210, 30);
  assert.ok(from <= 5000 && to >= 5008 && to - from < 40, `${from}..${to}`);
  assert.deepEqual(visibleRows(3, 0, 210, 30), [0, 3]);
  assert.deepEqual(visibleRows(0, 0, 210, 30), [0, 0]);
});

test('marks read short, with whose cone or win and the size of a swing', () => {
  assert.equal(markLabel({ kind: 'entersCone', player: 1, text: 'red enters blue\'s win cone' }, 0), 'in blue\'s cone');
  assert.equal(markLabel({ kind: 'leavesCone', player: 2, text: '' }, 0), 'out of red\'s cone');
  assert.equal(markLabel({ kind: 'swing', player: 2, text: '' }, -0.071, 0.05), 'swing −0.07');
  assert.equal(markLabel({ kind: 'swing', player: 1, text: '' }, 0.44, 0.05), 'swing +0.44');
  assert.equal(markLabel({ kind: 'swing', player: 1, text: '' }, 0.0504, 0.05), 'swing +0.0504', 'the digits that show it is over 0.05');
  assert.equal(markLabel({ kind: 'swing', player: 1, text: '' }, 0.05004, 0.05), 'swing +0.05004');
  assert.equal(markLabel({ kind: 'win', player: 1, text: '' }, 0), 'blue wins');
});

test('the record: the start\'s evaluation, then one per row; a reset replaces both', () => {
  const r = new MoveRecord();
  r.reset([], 0.52);
  assert.deepEqual(r.evaluations, [{ t: 0, value: 0.52 }]);
  r.add(rows[0]);
  assert.equal(r.rows.length, 1);
  assert.deepEqual(r.evaluations.at(-1), { t: 1, value: 0.51 });
  r.reset(rows.slice(), 0.4);
  assert.deepEqual(r.evaluations.map((e) => e.t), [0, 1, 2, 2.4]);
  assert.equal(r.evaluations[0].value, 0.4);
});
