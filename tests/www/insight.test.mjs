// The insight panel's statistics rows (www/insight.js, the pure part): what the table
// says about a search report.
import test from 'node:test';
import assert from 'node:assert/strict';

import { statsRows } from '../../www/insight.js';

const nodesRow = (report) => statsRows(report).find(([label]) => label.startsWith('Nodes'))[1];

test('the tree size says when the memory ceiling stopped the tree', () => {
  const report = { iterations: 20000, nodes: 2318, maxDepth: 7, policy: 'ucb1', finalMove: 'max' };
  assert.doesNotMatch(nodesRow({ ...report, ceilingReached: false }), /ceiling/);
  assert.doesNotMatch(nodesRow(report), /ceiling/, 'a report without the flag (an older core) says nothing');
  const full = nodesRow({ ...report, ceilingReached: true });
  assert.match(full, /^2,?318\b/, `the count comes first: "${full}"`);
  assert.match(full, /memory ceiling reached: the tree stopped growing/);
});
