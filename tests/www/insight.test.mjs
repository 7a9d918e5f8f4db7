// The insight panel's statistics rows (www/dogfight/insight/insight.js, the pure part): what the table
// says about a search report.
import test from 'node:test';
import assert from 'node:assert/strict';

import { principalLineText, statsRows } from '../../www/dogfight/insight/insight.js';

const nodesRow = (report) => statsRows(report).find(([label]) => label.startsWith('Nodes'))[1];

test('the tree size says when the memory ceiling stopped the tree', () => {
  const report = { iterations: 20000, nodes: 2318, maxDepth: 7, policy: 'ucb1', finalMove: 'max' };
  assert.doesNotMatch(nodesRow({ ...report, ceilingReached: false }), /ceiling/);
  assert.doesNotMatch(nodesRow(report), /ceiling/, 'a report without the flag (an older core) says nothing');
  const full = nodesRow({ ...report, ceilingReached: true });
  assert.match(full, /^2,?318\b/, `the count comes first: "${full}"`);
  assert.match(full, /memory ceiling reached: the tree stopped growing/);
});

test('the principal line is the core\'s sentence, the short form beside it', () => {
  const report = { principalLine: [[2, 0], [1, 1]] };
  const spelled = { text: '1 s: blue right, red left; 2 s: blue hold, red hold', steps: [{}, {}] };
  const shown = principalLineText(report, spelled);
  assert.equal(shown.text, spelled.text, 'the text is the core\'s, not rebuilt here');
  assert.equal(shown.short, ' (R/L, H/H)');
  assert.equal(shown.steps, 2);
  // Without a spelled-out line (a decision not flown by a session): the short form.
  assert.deepEqual(principalLineText(report, null), { text: 'R/L, H/H', short: '', steps: 2 });
});
