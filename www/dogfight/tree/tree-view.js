// @ts-check
/**
 * The search tree, live: an icicle (www/dogfight/tree/tree-layout.js) of the searching side's tree
 * on a canvas, fed by the snapshots the decision worker posts while it searches.
 *
 * ```js
 * import { createTreeView, bindTreeViews } from './tree-view.js';
 * const view = createTreeView(document, { player: 1 });
 * parent.append(view.element);
 * view.show(snapshot, { iterations, elapsedMs, workers, live: true });
 * bindTreeViews(insightRoot, session); // one view under each side's card
 * ```
 *
 * A snapshot is bounded in size (the core cuts it at its node limit), and the view
 * draws at most once per animation frame, only the last snapshot it was given, so a
 * stream of snapshots of a 100,000-node tree costs the main thread one small layout
 * per frame. The element carries `data-nodes` and `data-depth`: the node count and
 * depth of the whole tree the snapshot was taken from (of every root-parallel
 * worker's tree, for a merged snapshot).
 */

import { readTheme, fitCanvas } from '../../canvas/canvas.js';
import { divergingScale, textColorOn } from '../../canvas/colour.js';
import { formatCount, formatInteger, formatValue } from '../../shared/format.js';
import { SELECTION_KEYS, cellAt, layoutTree, moveSelection, nodesOnPath, pathTo } from './tree-layout.js';
import { createNodeDetail, lineTitle } from './tree-detail.js';

/** @typedef {import('./tree-layout.js').TreeSnapshot} TreeSnapshot */
/** @typedef {import('./tree-layout.js').TreeCell} TreeCell */

/**
 * What the view says of the search that made the snapshot.
 * @typedef {object} TreeInfo
 * @property {number} [iterations] iterations so far, every worker's together
 * @property {number} [elapsedMs] since the decision began
 * @property {number} [workers] root-parallel workers merged into the decision
 * @property {boolean} [live] still searching
 */

/**
 * The stats line under the tree: depth, node count, iterations/s and workers.
 * @param {TreeSnapshot | null} snapshot
 * @param {TreeInfo} info
 * @returns {string}
 */
export function treeStatsText(snapshot, info = {}) {
  if (!snapshot) return 'No search tree yet.';
  const parts = [
    `Depth ${formatInteger(snapshot.maxDepth ?? 0)}`,
    `${formatInteger(snapshot.treeNodes ?? 0)} nodes`,
  ];
  const ms = info.elapsedMs ?? NaN;
  const it = info.iterations ?? snapshot.iterations ?? NaN;
  if (Number.isFinite(ms) && ms > 0 && Number.isFinite(it)) parts.push(`${formatCount(it / (ms / 1000))} iterations/s`);
  const w = info.workers ?? 1;
  if (w > 1) parts.push(`${w} workers searched in parallel: merged tree`);
  if (info.live) parts.push('searching\u2026');
  return parts.join(' \u00b7 ');
}

/** A short accessible description of what the canvas shows. */
function describe(snapshot, shown) {
  if (!snapshot) return 'Search tree: none yet.';
  return `Search tree (icicle): the root on top, one row per depth, each cell a joint maneuver (blue/red) `
    + `as wide as its share of the visits, coloured by blue's mean value; ${shown} cells drawn of `
    + `${snapshot.treeNodes ?? 0} nodes, depth ${snapshot.maxDepth ?? 0}. Arrow keys choose a node, Enter opens it.`;
}

/** What the selection line says with nothing selected. */
const SELECTION_HINT = 'Click a node, or focus the tree and choose one with the arrow keys (Enter opens it).';

/**
 * The selection in words, for the line a screen reader hears: the node's line from
 * the root, its depth, visits and blue's mean value.
 * @param {TreeSnapshot} snapshot
 * @param {number} node
 * @param {boolean} [opened] it was just opened in the node panel
 */
export function selectionText(snapshot, node, opened = false) {
  const n = snapshot.nodes[node];
  const what = `${lineTitle(pathTo(snapshot, node))}, depth ${n.depth}, ${formatInteger(n.visits)} visits, blue's mean value ${formatValue(n.value, 2)}`;
  return `Selected: ${what}. ${opened ? 'Its marginals and matrix are opened below.' : 'Enter opens it.'}`;
}

/**
 * Nodes marked on the tree (the step mode's path): `path` the joint actions from the
 * root, every node along it outlined; with `strong`, the last one (the node just added)
 * outlined thicker.
 * @typedef {{ path: Array<[number, number]>, strong?: boolean }} TreeMarks
 */

/**
 * Outlines the marked nodes' cells; returns how many were drawn.
 * @param {CanvasRenderingContext2D} ctx
 * @param {TreeCell[]} cells
 * @param {typeof import('../../canvas/canvas.js').FALLBACK_THEME & {font: string}} theme
 * @param {number[]} nodes the marked nodes, from the root down
 * @param {boolean} strong the last is the node just added
 */
function paintMarks(ctx, cells, theme, nodes, strong) {
  let drawn = 0;
  nodes.forEach((k, i) => {
    const c = cells.find((x) => x.node === k);
    if (!c) return;
    const last = strong && i === nodes.length - 1;
    ctx.strokeStyle = theme.fg;
    ctx.lineWidth = last ? 4 : 2;
    ctx.setLineDash?.(last ? [] : [4, 3]);
    ctx.strokeRect(c.x + 1.5, c.y + 1.5, Math.max(1, c.w - 4), c.h - 4);
    drawn++;
  });
  ctx.setLineDash?.([]);
  return drawn;
}

/** Glyph widths by font, measured once each: a label's width is the sum of its
 * glyphs' (kerning ignored; the 4 px margin covers it). */
const glyphs = new Map();

/**
 * The width of `text` in the context's current font, from cached glyph widths.
 * @param {CanvasRenderingContext2D} ctx
 * @param {string} font
 * @param {string} text
 */
function textWidth(ctx, font, text) {
  let widths = glyphs.get(font);
  if (!widths) glyphs.set(font, (widths = new Map()));
  let w = 0;
  for (const ch of text) {
    let g = widths.get(ch);
    if (g === undefined) {
      g = ctx.measureText(ch)?.width ?? 6;
      widths.set(ch, g);
    }
    w += g;
  }
  return w;
}

/** Steps of the colour scale: finer than the eye tells apart on a cell. */
const COLOUR_STEPS = 256;

/** Cells (or labels) painted between two looks at the clock. */
const CHUNK = 128;

/** Milliseconds of one frame the tree view paints for, at most (about one chunk more). */
const PAINT_BUDGET_MS = 8;

/**
 * Paints the cells on a 2D context, a chunk at a time: the generator yields after every
 * CHUNK cells or labels, so that the caller can spread a large tree over frames.
 * Nothing is done per cell that can be done per colour: values are quantised to
 * COLOUR_STEPS, each colour (and the text colour on it) is worked out once, cells of
 * one colour are filled together and labels are measured from cached glyph widths.
 * @param {CanvasRenderingContext2D} ctx
 * @param {TreeCell[]} cells
 * @param {typeof import('../../canvas/canvas.js').FALLBACK_THEME & {font: string}} theme
 * @returns {Generator<void, void, void>}
 */
function* paintSteps(ctx, cells, theme) {
  const font = `11px ${theme.font}`;
  const colour = divergingScale(theme);
  /** @type {Map<string, { fill: string, text: string, cells: TreeCell[] }>} by colour */
  const groups = new Map();
  /** @type {Map<number | string, { fill: string, text: string, cells: TreeCell[] }>} by step */
  const byStep = new Map();
  for (const c of cells) {
    const step = c.node === null ? 'more' : Number.isFinite(c.value) ? Math.round(c.value * COLOUR_STEPS) : 'none';
    let g = byStep.get(step);
    if (!g) {
      const fill = typeof step === 'number' ? colour(step / COLOUR_STEPS) : step === 'more' ? theme.grid : colour(NaN);
      g = groups.get(fill);
      if (!g) groups.set(fill, (g = { fill, text: '', cells: [] }));
      byStep.set(step, g);
    }
    g.cells.push(c);
  }
  /** @type {Map<string, Array<[string, number, number]>>} labels by text colour */
  const labels = new Map();
  // The context is the view's own offscreen one, untouched between two chunks: its
  // state holds across a pause.
  ctx.font = font;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'center';
  let n = 0;
  for (const g of groups.values()) {
    ctx.fillStyle = g.fill;
    for (const c of g.cells) {
      if (++n % CHUNK === 0) yield;
      ctx.fillRect(c.x, c.y, Math.max(1, c.w - 1), c.h - 1);
      // No label is worked out in a cell too narrow for its shortest one.
      if (c.h < 12 || c.w < 4 * c.label.length + 4) continue;
      const label = c.w >= 64 && c.node !== null ? `${c.label} ${formatInteger(c.visits)}` : c.label;
      if (textWidth(ctx, font, label) + 4 > c.w) continue;
      if (!g.text) g.text = textColorOn(g.fill, theme);
      let list = labels.get(g.text);
      if (!list) labels.set(g.text, (list = []));
      list.push([label, c.x + c.w / 2, c.y + c.h / 2]);
    }
  }
  for (const [text, list] of labels) {
    ctx.fillStyle = text;
    for (const [label, x, y] of list) {
      if (++n % CHUNK === 0) yield;
      ctx.fillText(label, x, y);
    }
  }
}

let uid = 0;

/**
 * A tree view element (not attached) and its controls: `show(snapshot, info)` shows a
 * snapshot (drawn in the next animation frame; later calls in the same frame replace
 * it), `clear()`, `redraw()`, `destroy()`; `cellAt(x, y)` the cell under a point in CSS
 * pixels of the canvas; `onSelect(fn)` calls `fn(cell)` when a node's cell is clicked
 * (or chosen with the arrow keys and opened with Enter);
 * `mark(marks)` outlines a path (the step mode's), `null` none: `data-marked` says how
 * many of its cells were drawn. `testid` names the element (default "tree-view").
 * @param {Document} doc
 * `frame`, `cancelFrame` and `now` stand in for the browser's animation frames and clock
 * (tests).
 * @param {{ player: 1 | 2, testid?: string, frame?: (fn: FrameRequestCallback) => number, cancelFrame?: (id: number) => void, now?: () => number }} opts
 */
export function createTreeView(doc, { player, testid = 'tree-view', frame, cancelFrame, now }) {
  const clock = now ?? (() => globalThis.performance?.now?.() ?? Date.now());
  const raf = frame ?? globalThis.requestAnimationFrame?.bind(globalThis) ?? ((f) => setTimeout(() => f(0), 16));
  const caf = cancelFrame ?? globalThis.cancelAnimationFrame?.bind(globalThis) ?? clearTimeout;
  const id = `tree-view-${++uid}`;
  const element = doc.createElement('figure');
  element.className = 'tree-view';
  element.setAttribute('data-testid', testid);
  element.dataset.player = String(player);
  element.dataset.nodes = '0';
  element.dataset.depth = '0';
  element.hidden = true;
  const canvas = doc.createElement('canvas');
  canvas.className = 'tree-view-canvas';
  canvas.setAttribute('role', 'img');
  // In the tab order: the arrow keys choose a node of a decided tree (a canvas has no
  // items to tab through).
  canvas.setAttribute('tabindex', '0');
  const stats = doc.createElement('figcaption');
  stats.className = 'tree-view-stats';
  stats.id = `${id}-stats`;
  stats.textContent = treeStatsText(null);
  const legend = doc.createElement('p');
  legend.className = 'tree-view-legend';
  legend.textContent = 'The search tree: the root on top, one row per depth; each cell is a joint maneuver '
    + '(blue\u2019s/red\u2019s: L left, H hold, R right), as wide as its share of the visits, blue when the '
    + 'mean value favours blue, red when it favours red; grey "+k more" cells gather children too narrow to draw.';
  const said = doc.createElement('p');
  said.className = 'tree-view-selection';
  said.setAttribute('data-testid', 'tree-selection');
  said.setAttribute('aria-live', 'polite');
  said.textContent = SELECTION_HINT;
  element.append(stats, canvas, said, legend);
  /** A live region speaks at each change: only a new selection changes it. @param {string} text */
  const say = (text) => { if (said.textContent !== text) said.textContent = text; };

  /** @type {TreeSnapshot | null} */
  let snapshot = null;
  /** @type {TreeInfo} */
  let info = {};
  /** @type {TreeCell[]} */
  let cells = [];
  let pending = 0;
  let destroyed = false;
  /** @type {((cell: TreeCell, snapshot: TreeSnapshot) => void) | null} */
  let select = null;
  /** @type {number | null} */
  let selected = null;
  /** @type {TreeMarks | null} */
  let marks = null;

  /**
   * A tree painted (or being painted) offscreen: the snapshot, the CSS size, the laid
   * out cells and, while unfinished, the paint's steps.
   * @typedef {{ snapshot: TreeSnapshot, width: number, height: number, cells: TreeCell[], shown: number, steps: Generator<void, void, void> | null }} Picture
   */
  const offscreen = /** @type {HTMLCanvasElement} */ (/** @type {unknown} */ (doc.createElement('canvas')));
  /** The picture on show (finished). @type {Picture | null} */
  let picture = null;
  /** The picture being painted. @type {Picture | null} */
  let painting = null;

  /** @returns {Picture | null} */
  const startPicture = (/** @type {TreeSnapshot} */ snap, /** @type {number} */ width, /** @type {number} */ height, /** @type {typeof import('../../canvas/canvas.js').FALLBACK_THEME & {font: string}} */ theme) => {
    const fit = fitCanvas(offscreen, { width, height });
    if (!fit) return null;
    fit.ctx.clearRect(0, 0, width, height);
    fit.ctx.fillStyle = theme.bg;
    fit.ctx.fillRect(0, 0, width, height);
    const laid = layoutTree(snap, { width, height });
    return { snapshot: snap, width, height, cells: laid.cells, shown: laid.shown, steps: paintSteps(fit.ctx, laid.cells, theme) };
  };

  // A tree of 2,000 cells is painted offscreen over as many frames as it needs, at most
  // PAINT_BUDGET_MS of each (one frame of it took 27-35 ms cold, and its frame's task
  // ran past 50 ms), and shown whole once done: the canvas never shows half a tree. A
  // picture being painted is finished before the newest snapshot is started, so a
  // stream of snapshots cannot keep the view from ever showing one.
  const draw = () => {
    pending = 0;
    if (destroyed || !snapshot) return;
    // A hidden panel draws nothing: its ResizeObserver redraws it once it shows. The
    // observer's size, when it has one, spares a layout forced in every frame.
    const c = /** @type {HTMLCanvasElement} */ (/** @type {unknown} */ (canvas));
    const fit = box ? (box.w > 0 && box.h > 0 ? fitCanvas(c, { width: box.w, height: box.h }) : null) : fitCanvas(c, { laidOut: true });
    if (!fit) return;
    const { ctx, width, height } = fit;
    const theme = readTheme(canvas);
    const current = (/** @type {Picture | null} */ p) => p !== null && p.snapshot === snapshot && p.width === width && p.height === height;
    // The budget counts the layout too: a cold start (the first large tree, its code
    // not yet compiled) lays out in one frame and paints from the next.
    const t0 = clock();
    const fresh = !painting && !current(picture);
    if (fresh) painting = startPicture(snapshot, width, height, theme);
    if (painting) {
      let done = false;
      // At least one chunk a frame, but for a frame that already spent its budget on
      // the layout.
      if (!fresh || clock() - t0 < PAINT_BUDGET_MS) {
        do done = painting.steps?.next().done ?? true;
        while (!done && clock() - t0 < PAINT_BUDGET_MS);
      }
      if (!done) {
        schedule();
        return;
      }
      picture = { ...painting, steps: null };
      painting = null;
      if (!current(picture)) schedule();
    }
    if (!picture || picture.width !== width || picture.height !== height) return;
    ctx.save?.();
    ctx.setTransform?.(1, 0, 0, 1, 0, 0);
    ctx.drawImage?.(offscreen, 0, 0);
    ctx.restore?.();
    cells = picture.cells;
    const open = selected === null ? undefined : cells.find((x) => x.node === selected);
    if (open) {
      ctx.strokeStyle = theme.fg;
      ctx.lineWidth = 2;
      ctx.strokeRect(open.x + 1, open.y + 1, Math.max(1, open.w - 3), open.h - 3);
    }
    const marked = marks ? nodesOnPath(picture.snapshot, marks.path) : [];
    const full = marks !== null && marked.length === marks.path.length + 1;
    element.dataset.marked = String(marked.length ? paintMarks(ctx, cells, theme, marked, full && marks?.strong === true) : 0);
    canvas.setAttribute('aria-label', describe(picture.snapshot, picture.shown));
  };
  const schedule = () => {
    if (!pending && !destroyed) pending = raf(draw);
  };

  /** The canvas's CSS size as its ResizeObserver last reported it. @type {{ w: number, h: number } | null} */
  let box = null;
  const observer = typeof ResizeObserver === 'function'
    ? new ResizeObserver((entries) => {
      const r = entries[entries.length - 1]?.contentRect;
      if (r) box = { w: r.width, h: r.height };
      if (snapshot) schedule();
    })
    : null;
  observer?.observe(/** @type {Element} */ (/** @type {unknown} */ (canvas)));

  /** Opens cell `c` in the node panel, and says so. @param {TreeCell} c */
  const openCell = (c) => {
    if (!select || !snapshot || c.node === null) return;
    selected = c.node;
    schedule();
    say(selectionText(snapshot, c.node, true));
    select(c, snapshot);
  };
  canvas.addEventListener?.('click', (/** @type {MouseEvent} */ ev) => {
    if (!select || !snapshot || info.live) return;
    const r = canvas.getBoundingClientRect();
    const c = cellAt(cells, ev.clientX - r.left, ev.clientY - r.top);
    if (c) openCell(c);
  });
  // A decided tree by keyboard: the arrows move the selection over the drawn cells,
  // Enter opens it (not space: that plays and pauses the game anywhere on the page).
  canvas.addEventListener?.('keydown', (/** @type {KeyboardEvent} */ ev) => {
    if (!snapshot || info.live || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (ev.key === 'Enter') {
      const c = selected === null ? undefined : cells.find((x) => x.node === selected);
      if (!c) return;
      ev.preventDefault();
      openCell(c);
      return;
    }
    if (!SELECTION_KEYS.includes(ev.key)) return;
    ev.preventDefault();
    const next = moveSelection(snapshot, cells, selected, ev.key);
    if (next === null || next === undefined) return;
    selected = next;
    schedule();
    say(selectionText(snapshot, next));
  });

  return {
    element,
    canvas,
    /** @param {TreeSnapshot | null | undefined} snap @param {TreeInfo} [about] */
    show(snap, about = {}) {
      if (destroyed || !snap || !Array.isArray(snap.nodes)) return;
      if (snap !== snapshot && selected !== null) {
        selected = null;
        say(SELECTION_HINT);
      }
      snapshot = snap;
      info = about;
      element.hidden = false;
      element.dataset.nodes = String(snap.treeNodes ?? 0);
      element.dataset.depth = String(snap.maxDepth ?? 0);
      element.dataset.live = about.live ? 'true' : 'false';
      stats.textContent = treeStatsText(snap, about);
      schedule();
    },
    clear() {
      snapshot = null;
      selected = null;
      say(SELECTION_HINT);
      marks = null;
      element.dataset.marked = '0';
      info = {};
      cells = [];
      picture = null;
      painting = null;
      element.hidden = true;
      element.dataset.nodes = '0';
      element.dataset.depth = '0';
      stats.textContent = treeStatsText(null);
    },
    /** Paints the tree again (after a theme switch: its colours are the theme's). */
    redraw() {
      picture = null;
      painting = null;
      if (snapshot) schedule();
    },
    /** @param {TreeMarks | null} m */
    mark(m) {
      marks = m;
      if (snapshot) schedule();
    },
    /** @param {number} x @param {number} y */
    cellAt(x, y) { return cellAt(cells, x, y); },
    /** @param {(cell: TreeCell, snapshot: TreeSnapshot) => void} fn */
    onSelect(fn) { select = fn; },
    get snapshot() { return snapshot; },
    get info() { return info; },
    destroy() {
      destroyed = true;
      observer?.disconnect();
      if (pending) caf(pending);
      pending = 0;
      element.remove();
    },
  };
}

/**
 * What the node panel shows of the core's node detail (merged over `workers` workers).
 * @param {import('../../pkg/smcts_dogfight.js').NodeDetail & { workers?: number }} d
 * @param {Array<[number, number]>} line
 * @returns {import('./tree-detail.js').NodeShown}
 */
export function shownOf(d, line) {
  const w = d.workers ?? 1;
  return {
    title: w > 1 ? `${lineTitle(line)} (${w} workers merged)` : lineTitle(line),
    terms: /** @type {any} */ (d.players),
    matrix: d.matrix ?? null,
    visits: d.jointVisits ?? null,
    nash: d.nash ?? null,
    policy: d.policy,
  };
}

/**
 * One tree view under each side's card of the insight panel (`root`, from
 * `renderInsight`), bound to the session: a side's view grows with its search's
 * progress, shows its decision's final tree, and empties when the session is cleared.
 * Returns `{ views, destroy }`.
 * @param {HTMLElement} root the insight panel's element
 * @param {import('../session.js').Session} session
 */
export function bindTreeViews(root, session) {
  const doc = root.ownerDocument;
  const details = [];
  const views = /** @type {const} */ ([1, 2]).map((player) => {
    const view = createTreeView(doc, { player });
    const detail = createNodeDetail(doc);
    details.push(detail);
    const card = root.querySelector(`.insight-side--${player === 1 ? 'blue' : 'red'}`);
    (card ?? root).append(view.element, detail.element);
    view.onSelect((cell, snapshot) => {
      if (cell.node === null) return;
      const line = pathTo(snapshot, cell.node);
      session.trees.showLine(player, line);
      session.trees.nodeDetail(player, line).then((d) => {
        if (view.snapshot !== snapshot) return; // a later decision's tree is shown
        if (d) detail.show(shownOf(/** @type {import('../../pkg/smcts_dogfight.js').NodeDetail} */ (d), line));
      }, (err) => detail.showError(String(err?.message ?? err)));
    });
    return view;
  });
  const offs = [
    session.on('searchprogress', (/** @type {any} */ p) => {
      if (p?.tree) views[p.player - 1]?.show(p.tree, { iterations: p.iterations, elapsedMs: p.elapsedMs, workers: p.workers, live: true });
    }),
    session.on('decision', (/** @type {any} */ d) => {
      const view = views[d.player - 1];
      const tree = session.lastDecision?.[d.player - 1]?.tree;
      details[d.player - 1]?.hide();
      if (tree) view.show(tree, { iterations: d.report?.iterations, elapsedMs: d.elapsedMs, workers: d.workers, live: false });
      else view.clear();
    }),
    session.on('cleared', () => {
      for (const v of views) v.clear();
      for (const d of details) d.hide();
    }),
  ];
  return {
    views,
    details,
    redraw() {
      for (const v of views) v.redraw();
      for (const d of details) d.redraw();
    },
    destroy() {
      for (const off of offs) off();
      for (const v of views) v.destroy();
    },
  };
}
