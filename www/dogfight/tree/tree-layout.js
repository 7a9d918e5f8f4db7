// @ts-check
/**
 * The icicle layout of a search tree snapshot (wasm `Search.treeSnapshot`): pure, no
 * DOM. The root is the top row; each row below is one depth; a node's children share
 * its width in proportion to their visits, so every cell's width is its share of the
 * root's visits. Children too narrow to see (under `minPx`) and the children the
 * snapshot left out (its `hiddenChildren` / `hiddenVisits`) are drawn as one
 * "+k more" cell per parent, with their subtrees left out: the layout stays readable
 * whether the tree has 10 or 100,000 nodes.
 *
 * ```js
 * import { layoutTree } from './tree-layout.js';
 * const { cells, rows } = layoutTree(snapshot, { width: 600, height: 240 });
 * ```
 */

import { maneuverAbbrev } from '../maneuver-names.js';

/** A snapshot of the top of the tree (the core's `Search.treeSnapshot`): `nodes`
 * breadth-first, the root first; `treeNodes` and `maxDepth` the whole tree's.
 * @typedef {import('../../pkg/smcts_dogfight.js').TreeSnapshot} TreeSnapshot */

/**
 * One drawn cell. `node` is the index of its node in the snapshot's nodes, or null for
 * a "+k more" cell (`more` nodes aggregated, with `visits` between them).
 * @typedef {object} TreeCell
 * @property {number} x
 * @property {number} y
 * @property {number} w
 * @property {number} h
 * @property {number} depth
 * @property {number} visits
 * @property {number} value NaN for an aggregate
 * @property {string} label
 * @property {number | null} node
 * @property {number} more
 */

const DEFAULT_ACTIONS = ['left', 'hold', 'right'];

/**
 * A joint action's label, blue's maneuver first: "L/R".
 * @param {number} a1
 * @param {number} a2
 * @param {string[]} [names1]
 * @param {string[]} [names2]
 * @returns {string}
 */
export function jointLabel(a1, a2, names1 = DEFAULT_ACTIONS, names2 = DEFAULT_ACTIONS) {
  return `${maneuverAbbrev(names1[a1])}/${maneuverAbbrev(names2[a2])}`;
}

/**
 * The line of joint actions `[a1, a2]` from the root down to node `index`.
 * @param {TreeSnapshot} snapshot
 * @param {number} index
 * @returns {Array<[number, number]>}
 */
export function pathTo(snapshot, index) {
  /** @type {Array<[number, number]>} */
  const line = [];
  const list = snapshot?.nodes ?? [];
  for (let k = index, guard = 0; k !== null && k !== undefined && list[k] && guard <= list.length; guard++) {
    const n = list[k];
    if (n.parent === null || n.parent === undefined) break;
    line.push([n.a1, n.a2]);
    k = n.parent;
  }
  return line.reverse();
}

/**
 * The indices in the snapshot of the nodes along `line` (joint actions from the root),
 * the root first; it stops where the snapshot does not have the next node.
 * @param {TreeSnapshot | null | undefined} snapshot
 * @param {Array<[number, number]>} line
 * @returns {number[]}
 */
export function nodesOnPath(snapshot, line) {
  const list = snapshot?.nodes ?? [];
  if (!list.length) return [];
  const found = [0];
  for (const [a1, a2] of line) {
    const at = found[found.length - 1];
    // Breadth-first: a node's children come after it.
    let next = -1;
    for (let k = at + 1; k < list.length; k++) {
      const n = list[k];
      if (n.parent === at && n.a1 === a1 && n.a2 === a2) {
        next = k;
        break;
      }
    }
    if (next < 0) break;
    found.push(next);
  }
  return found;
}

/**
 * Lays out `snapshot` as an icicle in a `width` x `height` box.
 * @param {TreeSnapshot | null | undefined} snapshot
 * @param {{ width: number, height: number, minPx?: number, maxRows?: number, names1?: string[], names2?: string[] }} box
 * @returns {{ cells: TreeCell[], rows: number, shown: number }}
 */
export function layoutTree(snapshot, { width, height, minPx = 2, maxRows = 12, names1, names2 }) {
  const list = snapshot?.nodes ?? [];
  /** @type {TreeCell[]} */
  const cells = [];
  if (!list.length || !(width > 0) || !(height > 0)) return { cells, rows: 0, shown: 0 };
  const kids = list.map(() => /** @type {number[]} */ ([]));
  let deepest = 0;
  for (let k = 0; k < list.length; k++) {
    const p = list[k].parent;
    if (p !== null && p !== undefined && kids[p]) kids[p].push(k);
    deepest = Math.max(deepest, list[k].depth);
  }
  const rows = Math.min(maxRows, deepest + 1);
  const rowH = height / rows;
  let shown = 0;
  // BFS from the root: the list is BFS already, but cells dropped as too narrow take
  // their subtrees with them.
  /** @type {Array<{ k: number, x: number, w: number }>} */
  let level = [{ k: 0, x: 0, w: width }];
  for (let row = 0; row < rows && level.length; row++) {
    /** @type {Array<{ k: number, x: number, w: number }>} */
    const next = [];
    for (const { k, x, w } of level) {
      const n = list[k];
      cells.push({
        x, y: row * rowH, w, h: rowH, depth: n.depth, visits: n.visits, value: n.value,
        label: n.parent === null || n.parent === undefined ? 'root' : jointLabel(n.a1, n.a2, names1, names2),
        node: k, more: 0,
      });
      shown++;
      if (row + 1 >= rows) continue;
      const total = Math.max(1, n.visits);
      let cx = x;
      let more = n.hiddenChildren ?? 0;
      let moreVisits = n.hiddenVisits ?? 0;
      const sorted = kids[k].slice().sort((a, b) => list[b].visits - list[a].visits);
      for (const c of sorted) {
        const cw = (w * list[c].visits) / total;
        if (cw < minPx) {
          more += 1;
          moreVisits += list[c].visits;
          continue;
        }
        next.push({ k: c, x: cx, w: cw });
        cx += cw;
      }
      if (more > 0) {
        const mw = Math.min(x + w - cx, Math.max(minPx, (w * moreVisits) / total));
        if (mw > 0) {
          cells.push({ x: cx, y: (row + 1) * rowH, w: mw, h: rowH, depth: n.depth + 1, visits: moreVisits, value: NaN, label: `+${more} more`, node: null, more });
        }
      }
    }
    level = next;
  }
  return { cells, rows, shown };
}

/**
 * The cell under the point (x, y) of the layout's box, or null.
 * @param {TreeCell[]} cells
 * @param {number} x
 * @param {number} y
 * @returns {TreeCell | null}
 */
export function cellAt(cells, x, y) {
  for (const c of cells) {
    if (x >= c.x && x < c.x + c.w && y >= c.y && y < c.y + c.h) return c;
  }
  return null;
}

/** The keys that move a tree's selection (the view takes them from the page). */
export const SELECTION_KEYS = Object.freeze(['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'Home']);

/**
 * The node `key` moves the selection to among the drawn cells: ArrowUp the parent,
 * ArrowDown the first child drawn (the most visited), ArrowLeft / ArrowRight the
 * sibling drawn before / after it, Home the root; from no selection every one of them
 * selects the root. Null where there is no such node, undefined for another key.
 * @param {TreeSnapshot} snapshot
 * @param {TreeCell[]} cells the layout's cells
 * @param {number | null} from the selected node, null for none
 * @param {string} key
 * @returns {number | null | undefined}
 */
export function moveSelection(snapshot, cells, from, key) {
  if (!SELECTION_KEYS.includes(key)) return undefined;
  const list = snapshot?.nodes ?? [];
  if (!list.length) return null;
  if (from === null || !list[from] || key === 'Home') return 0;
  const drawnUnder = (/** @type {number | null | undefined} */ parent) => cells
    .filter((c) => c.node !== null && list[c.node].parent === parent)
    .sort((a, b) => a.x - b.x)
    .map((c) => /** @type {number} */ (c.node));
  const parent = list[from].parent;
  if (key === 'ArrowUp') return parent ?? null;
  if (key === 'ArrowDown') return drawnUnder(from)[0] ?? null;
  if (parent === null || parent === undefined) return null;
  const siblings = drawnUnder(parent);
  return siblings[siblings.indexOf(from) + (key === 'ArrowRight' ? 1 : -1)] ?? null;
}
