// Tests of the tree view's layout (www/dogfight/tree/tree-layout.js) and of the view on a stub
// canvas (www/dogfight/tree/tree-view.js), from fake snapshots of the shape the core's
// `Search.treeSnapshot` gives: `node --test tests/www/`.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { cellAt, jointLabel, layoutTree, pathTo } from '../../www/dogfight/tree/tree-layout.js';
import { createTreeView, shownOf, treeStatsText } from '../../www/dogfight/tree/tree-view.js';
import { stubCanvas } from './fakes.mjs';

/**
 * A fake snapshot: a full tree of `depth` levels below the root, each node with
 * `branching` children whose visits split the parent's (minus the one that expanded
 * it) in the ratios `weights` (cycled).
 */
function fakeSnapshot({ depth = 2, branching = 9, rootVisits = 1000, weights = [1] } = {}) {
  const list = [{ parent: null, a1: 0, a2: 0, depth: 0, visits: rootVisits, value: 0.5, children: 0, hiddenChildren: 0, hiddenVisits: 0 }];
  let level = [0];
  for (let d = 1; d <= depth; d++) {
    const next = [];
    for (const p of level) {
      const ws = Array.from({ length: branching }, (_, k) => weights[k % weights.length]);
      const sum = ws.reduce((a, b) => a + b, 0);
      const share = list[p].visits - 1;
      list[p].children = branching;
      ws.forEach((w, k) => {
        list.push({ parent: p, a1: Math.floor(k / 3) % 3, a2: k % 3, depth: d, visits: Math.floor((share * w) / sum), value: (k % 3) / 2, children: 0, hiddenChildren: 0, hiddenVisits: 0 });
        next.push(list.length - 1);
      });
    }
    level = next;
  }
  return { iterations: rootVisits, treeNodes: list.length - 1, maxDepth: depth, rootVisits, nodes: list };
}

test('jointLabel: blue first, one letter each', () => {
  assert.equal(jointLabel(0, 2), 'L/R');
  assert.equal(jointLabel(1, 1), 'H/H');
});

test('layout: the root spans the width; each cell is as wide as its share of the root visits', () => {
  const snap = fakeSnapshot({ depth: 2, weights: [4, 2, 1] });
  const width = 900;
  const { cells, rows } = layoutTree(snap, { width, height: 300, minPx: 0 });
  assert.equal(rows, 3);
  const root = cells.find((c) => c.node === 0);
  assert.equal(root.w, width);
  assert.equal(root.label, 'root');
  for (const c of cells) {
    if (c.node === null) continue;
    const n = snap.nodes[c.node];
    // The width of a cell is the product of its visits' shares down from the root.
    let share = 1;
    for (let k = c.node; snap.nodes[k].parent !== null; k = snap.nodes[k].parent) share *= snap.nodes[k].visits / snap.nodes[snap.nodes[k].parent].visits;
    assert.ok(Math.abs(c.w - width * share) < 1e-6, `${c.label} width ${c.w} vs ${width * share}`);
    assert.equal(c.y, n.depth * 100);
  }
  // Children lie inside their parent's span.
  for (const c of cells) {
    if (c.node === null || c.node === 0) continue;
    const p = cells.find((q) => q.node === snap.nodes[c.node].parent);
    assert.ok(c.x >= p.x - 1e-9 && c.x + c.w <= p.x + p.w + 1e-6);
  }
});

test('layout: children under minPx and hidden children go into one "+k more" cell per parent', () => {
  const snap = fakeSnapshot({ depth: 1, weights: [1000, 1, 1, 1, 1, 1, 1, 1, 1] });
  snap.nodes[0].hiddenChildren = 2;
  snap.nodes[0].hiddenVisits = 3;
  const { cells } = layoutTree(snap, { width: 300, height: 100, minPx: 2 });
  const more = cells.filter((c) => c.node === null);
  assert.equal(more.length, 1);
  assert.equal(more[0].more, 8 + 2);
  assert.equal(more[0].label, '+10 more');
  assert.ok(more[0].w >= 2);
  for (const c of cells) assert.ok(c.w >= 2, `${c.label} is ${c.w} px wide`);
});

test('layout: a 100,000-node tree stays bounded: cells >= 2 px and far fewer than nodes', () => {
  // 9 + 81 + 729 + 6561 + 59049 + 1 = 66,430 nodes, visits split evenly.
  const snap = fakeSnapshot({ depth: 5, rootVisits: 200000 });
  const { cells, rows } = layoutTree(snap, { width: 600, height: 240 });
  assert.equal(rows, 6);
  assert.ok(cells.length < 2000, `${cells.length} cells`);
  for (const c of cells) assert.ok(c.w >= 2 - 1e-9, `${c.label} ${c.w}`);
  assert.ok(cells.some((c) => c.node === null), 'some aggregated');
});

test('cellAt and pathTo: the cell under a point and its line of joint actions', () => {
  const snap = fakeSnapshot({ depth: 2 });
  const { cells } = layoutTree(snap, { width: 900, height: 300, minPx: 0 });
  const c = cellAt(cells, 5, 250);
  assert.ok(c && c.depth === 2);
  const line = pathTo(snap, c.node);
  assert.equal(line.length, 2);
  const parent = snap.nodes[snap.nodes[c.node].parent];
  assert.deepEqual(line[0], [parent.a1, parent.a2]);
  assert.equal(cellAt(cells, 5, 400), null);
});

test('treeStatsText: depth, nodes, iterations/s and the workers', () => {
  const snap = fakeSnapshot({ depth: 2 });
  const text = treeStatsText(snap, { iterations: 2000, elapsedMs: 500, workers: 2, live: true });
  assert.match(text, /Depth 2/);
  assert.match(text, /90 nodes/);
  assert.match(text, /4,000 iterations\/s|4\.0k iterations\/s|4k iterations\/s/);
  assert.match(text, /2 workers searched in parallel: merged tree/);
  assert.doesNotMatch(treeStatsText(snap, { workers: 1 }), /workers/);
  assert.equal(treeStatsText(null), 'No search tree yet.');
});

test('shownOf: a merged node says how many workers had it', () => {
  const d = { players: [[], []], matrix: [[0.5]], jointVisits: [[1]], nash: null, policy: 'ucb1' };
  assert.equal(shownOf({ ...d, workers: 3 }, [[0, 2]]).title, 'L/R (3 workers merged)');
  assert.equal(shownOf({ ...d, workers: 1 }, [[0, 2]]).title, 'L/R');
  assert.equal(shownOf(/** @type {any} */ (d), []).title, 'root');
});

/** A document just big enough for the view: elements with attributes and children. */
function fakeDocument({ clientWidth = 600, clientHeight = 224 } = {}) {
  const made = [];
  const element = (tag) => {
    if (tag === 'canvas') {
      const { canvas, texts, calls, measured } = stubCanvas({ clientWidth, clientHeight });
      const listeners = {};
      Object.assign(canvas, {
        tagName: 'CANVAS', dataset: {}, getBoundingClientRect: () => ({ left: 0, top: 0 }), texts, calls, measured,
        addEventListener(type, fn) { (listeners[type] ??= []).push(fn); },
        dispatch(type, ev) { for (const fn of listeners[type] ?? []) fn(ev); },
      });
      made.push(canvas);
      return canvas;
    }
    const attrs = {};
    const e = {
      tagName: tag.toUpperCase(), dataset: {}, hidden: false, textContent: '', children: [], className: '', id: '',
      setAttribute: (k, v) => { attrs[k] = String(v); },
      getAttribute: (k) => attrs[k] ?? null,
      append: (...xs) => e.children.push(...xs),
      remove() {},
    };
    made.push(e);
    return e;
  };
  return { createElement: element, made };
}

test('view: shows the totals in data-nodes / data-depth, draws once per frame, labels cells', () => {
  // The clock stands still: with the real one a loaded machine (CI) spent the frame's
  // paint budget on this small tree and the test saw a second frame asked for.
  const doc = fakeDocument();
  const frames = [];
  const view = createTreeView(/** @type {any} */ (doc), { player: 1, frame: (fn) => { frames.push(fn); return frames.length; }, cancelFrame() {}, now: () => 0 });
  assert.equal(view.element.hidden, true);
  const small = fakeSnapshot({ depth: 1 });
  const big = fakeSnapshot({ depth: 2 });
  view.show(small, { live: true });
  view.show(big, { iterations: 1000, elapsedMs: 100, live: true });
  assert.equal(frames.length, 1, 'one frame for two snapshots');
  assert.equal(view.element.hidden, false);
  assert.equal(view.element.dataset.nodes, String(big.treeNodes));
  assert.equal(view.element.dataset.depth, '2');
  frames.shift()(0);
  assert.equal(frames.length, 0, 'a small tree is painted and shown in one frame');
  assert.ok(view.canvas.calls.some((c) => c[0] === 'drawImage'), 'shown on the canvas');
  const texts = paintedOn(doc, view).texts();
  assert.ok(texts.some((t) => t.startsWith('root')), texts.join(','));
  assert.ok(texts.some((t) => /^[LHR]\/[LHR]/.test(t)), texts.join(','));
  assert.match(view.canvas.getAttribute('aria-label'), /90 nodes, depth 2/);
  view.clear();
  assert.equal(view.element.hidden, true);
  assert.equal(view.element.dataset.nodes, '0');
});

/** The view's offscreen canvas, where the tree is painted before it is shown. */
function paintedOn(doc, view) {
  return doc.made.find((e) => e.tagName === 'CANVAS' && e !== view.canvas);
}

/** Runs animation frames until none is asked for; returns how many ran. */
function flush(frames, most = 1000) {
  let n = 0;
  while (frames.length && n < most) {
    frames.shift()(0);
    n++;
  }
  return n;
}

/** A depth-5 tree of about 700 cells at 1400 px, values spread over the colour scale. */
function bigSnapshot() {
  const snap = fakeSnapshot({ depth: 5, rootVisits: 200000, weights: [9, 5, 3, 2, 1, 1, 1, 1, 1] });
  snap.nodes.forEach((n, i) => { n.value = (i * 0.6180339887) % 1; });
  return snap;
}

test('view: a tree of hundreds of cells sets each colour once and measures each glyph once', () => {
  // A frame of the tree view is one task of the main thread: at 2,000 cells a colour
  // parsed and a label measured per cell cost it tens of milliseconds (the
  // 50 ms bound of a main-thread task). Cells of one colour are filled together, labels are measured from
  // cached glyph widths.
  const doc = fakeDocument({ clientWidth: 1400, clientHeight: 224 });
  const frames = [];
  const view = createTreeView(/** @type {any} */ (doc), { player: 1, frame: (fn) => { frames.push(fn); return frames.length; }, cancelFrame() {}, now: () => 0 });
  view.show(bigSnapshot(), {});
  flush(frames);
  const off = paintedOn(doc, view);
  // Every cell is one fillRect, after the background's.
  const cells = off.calls.filter((c) => c[0] === 'fillRect').length - 1;
  assert.ok(cells > 500, `${cells} cells drawn`);
  const fills = off.calls.filter((c) => c[0] === 'set:fillStyle');
  const distinct = new Set(fills.map((c) => c[1])).size;
  assert.ok(fills.length <= distinct + 4, `${fills.length} fill styles set for ${distinct} colours`);
  assert.ok(off.measured.length <= 64, `${off.measured.length} strings measured for ${cells} cells`);
  assert.ok(off.texts().length > 20, 'labels drawn');
  // Painting again measures nothing new.
  const before = off.measured.length;
  view.redraw();
  flush(frames);
  assert.equal(off.measured.length, before);
});

test('view: a large tree is painted over several frames, shown whole, and finished before a newer one', () => {
  // Each look at the clock says 10 ms have passed: a frame paints one chunk.
  let t = 0;
  const doc = fakeDocument({ clientWidth: 1400, clientHeight: 224 });
  const frames = [];
  const view = createTreeView(/** @type {any} */ (doc), { player: 1, frame: (fn) => { frames.push(fn); return frames.length; }, cancelFrame() {}, now: () => (t += 10) });
  const first = bigSnapshot();
  view.show(first, {});
  const shown = () => view.canvas.calls.filter((c) => c[0] === 'drawImage').length;
  frames.shift()(0);
  assert.equal(frames.length, 1, 'the paint goes on in the next frame');
  assert.equal(shown(), 0, 'nothing half painted is shown');
  frames.shift()(0);
  // A newer snapshot mid-paint waits for the picture being painted.
  const second = bigSnapshot();
  second.nodes[0].visits += 1;
  view.show(second, {});
  let n = 2;
  while (frames.length && shown() === 0 && n < 1000) {
    frames.shift()(0);
    n++;
  }
  assert.equal(shown(), 1, 'the first picture is shown once done');
  assert.ok(n > 3, `painted over ${n} frames`);
  assert.match(view.canvas.getAttribute('aria-label'), /depth 5/);
  const cellsFirst = view.cellAt(700, 20);
  assert.equal(cellsFirst?.node, 0, 'the cells answer clicks as shown');
  assert.ok(flush(frames) > 1, 'then the newer one is painted');
  assert.equal(shown(), 2);
  assert.equal(frames.length, 0, 'and nothing more is asked for');
});

test('node detail: the columns are those the policy fills; an untried action says so', async () => {
  const { termColumns, termText, lineTitle } = await import('../../www/dogfight/tree/tree-detail.js');
  const ucb = [{ visits: 10, mean: 0.6, score: 0.7, exploration: 0.1, variance: null }, { visits: 0, mean: 0, score: null, exploration: null }];
  assert.deepEqual(termColumns(ucb).map(([k]) => k), ['visits', 'mean', 'score', 'exploration']);
  const rm = [{ visits: 3, mean: 0.5, score: 0.2, regret: 1.5, probability: 0.2, average: 0.3 }];
  assert.deepEqual(termColumns(rm).map(([k]) => k), ['visits', 'mean', 'score', 'regret', 'probability', 'average']);
  assert.equal(termText('score', null), 'untried');
  assert.equal(termText('visits', 1234), '1,234');
  assert.equal(termText('mean', 0.61234), '0.612');
  assert.equal(lineTitle([]), 'root');
  assert.equal(lineTitle([[0, 2], [1, 1]]), 'L/R, H/H');
});

test('keys move the selection over the drawn cells: up the parent, down the first child, left and right the siblings', async () => {
  const { moveSelection } = await import('../../www/dogfight/tree/tree-layout.js');
  const snap = fakeSnapshot({ depth: 2, branching: 3, weights: [3, 2, 1] });
  const { cells } = layoutTree(snap, { width: 900, height: 300, minPx: 0 });
  const drawn = (k) => cells.find((c) => c.node === k);
  const kidsOf = (p) => cells.filter((c) => c.node !== null && snap.nodes[c.node].parent === p).sort((a, b) => a.x - b.x).map((c) => c.node);
  // From nothing, any key starts at the root.
  assert.equal(moveSelection(snap, cells, null, 'ArrowDown'), 0);
  assert.equal(moveSelection(snap, cells, null, 'ArrowRight'), 0);
  const [first, second, third] = kidsOf(0);
  assert.equal(moveSelection(snap, cells, 0, 'ArrowDown'), first, 'down: the first child drawn (the most visited)');
  assert.ok(drawn(first).x < drawn(second).x);
  assert.equal(moveSelection(snap, cells, first, 'ArrowRight'), second);
  assert.equal(moveSelection(snap, cells, second, 'ArrowLeft'), first);
  assert.equal(moveSelection(snap, cells, third, 'ArrowRight'), null, 'no sibling after the last');
  assert.equal(moveSelection(snap, cells, first, 'ArrowLeft'), null);
  assert.equal(moveSelection(snap, cells, first, 'ArrowUp'), 0);
  assert.equal(moveSelection(snap, cells, 0, 'ArrowUp'), null, 'the root has no parent');
  const grandchild = kidsOf(second)[0];
  assert.equal(moveSelection(snap, cells, second, 'ArrowDown'), grandchild);
  assert.equal(moveSelection(snap, cells, grandchild, 'ArrowDown'), null, 'no child drawn below the last row');
  assert.equal(moveSelection(snap, cells, grandchild, 'Home'), 0);
  assert.equal(moveSelection(snap, cells, grandchild, 'x'), undefined, 'not a key of the tree');
});

test('view: the canvas takes the focus; arrows select, Enter opens the selected node, a live region says which', () => {
  const doc = fakeDocument();
  const frames = [];
  const view = createTreeView(/** @type {any} */ (doc), { player: 1, frame: (f) => frames.push(f), cancelFrame: () => {}, now: () => 0 });
  const snap = fakeSnapshot({ depth: 2, branching: 3, weights: [3, 2, 1] });
  const opened = [];
  view.onSelect((cell) => opened.push(cell.node));
  view.show(snap, { live: false });
  while (frames.length) frames.shift()(0);
  const canvas = /** @type {any} */ (view.canvas);
  assert.equal(canvas.getAttribute('tabindex'), '0', 'in the tab order');
  const said = doc.made.find((e) => e.getAttribute?.('data-testid') === 'tree-selection');
  assert.ok(said, 'a line that says the selection');
  assert.equal(said.getAttribute('aria-live'), 'polite');
  const press = (key) => {
    const ev = { key, defaultPrevented: false, preventDefault() { this.defaultPrevented = true; } };
    canvas.dispatch('keydown', ev);
    while (frames.length) frames.shift()(0);
    return ev;
  };
  assert.equal(press('ArrowDown').defaultPrevented, true);
  assert.match(said.textContent, /^Selected: root/);
  press('ArrowDown');
  const first = snap.nodes.findIndex((n) => n.parent === 0);
  assert.match(said.textContent, new RegExp(`^Selected: ${jointLabel(snap.nodes[first].a1, snap.nodes[first].a2)}, depth 1, ${snap.nodes[first].visits} visits`));
  assert.deepEqual(opened, [], 'moving does not open');
  press('Enter');
  assert.deepEqual(opened, [first], 'Enter opens the selected node');
  assert.match(said.textContent, /opened below/);
  // While the search runs, its tree is not for picking.
  view.show({ ...snap }, { live: true });
  assert.equal(press('ArrowDown').defaultPrevented, false);
});
