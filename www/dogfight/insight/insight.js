// @ts-check
/**
 * The "search insight" panel: what each side's last decision was based on.
 *
 * ```js
 * import { renderInsight } from './insight.js';
 * const panel = renderInsight(container);
 * panel.update(1, { action, report, tactic, elapsedMs, workers });
 * panel.clear();
 * panel.destroy();
 * ```
 *
 * The DOM is built once (no inline styles or handlers, text through `textContent`
 * only); `update` fills one side. The charts redraw themselves when their canvases
 * change size (a ResizeObserver, drawing in the next animation frame so that the
 * observer never sees its own layout changes) and can be redrawn with `redraw()`,
 * e.g. after a theme switch. Layout lives in `insight.css`.
 */

import { drawActionBars, drawHeatmap, formatPrincipalLine } from '../charts/charts.js';
import { DASH, formatCount, formatInteger, formatValue } from '../../shared/format.js';
import { fillMgCard } from './mg-card.js';

const SIDES = [
  { player: 1, name: 'Aircraft 1', colour: 'blue', Colour: 'Blue' },
  { player: 2, name: 'Aircraft 2', colour: 'red', Colour: 'Red' },
];

const MANEUVER_TEXT = {
  left: 'Left (roll left)',
  hold: 'Hold (keep the current bank)',
  right: 'Right (roll right)',
};

/**
 * A maneuver name for display: "left" is "Left (roll left)", "hold" "Hold (keep the
 * current bank)"; other strings unchanged; missing an en dash.
 * @param {string | null | undefined} action
 * @returns {string}
 */
export function maneuverText(action) {
  if (typeof action !== 'string' || action === '') return DASH;
  return MANEUVER_TEXT[action] ?? action;
}

/**
 * A tactic spec (`"smcts-m:policy=rm"` or `{ kind, ...options }`) as one line of text:
 * strings as given, objects as `kind (key=value, ...)`, keys in the given order.
 * @param {string | {kind: string, [key: string]: unknown} | null | undefined} tactic
 * @returns {string}
 */
export function formatTactic(tactic) {
  if (typeof tactic === 'string') return tactic;
  if (!tactic || typeof tactic !== 'object') return DASH;
  const { kind, ...rest } = tactic;
  const opts = Object.entries(rest)
    .filter(([, v]) => v !== undefined)
    .map(([k, v]) => `${k}=${typeof v === 'object' ? JSON.stringify(v) : String(v)}`);
  const k = typeof kind === 'string' && kind ? kind : 'tactic';
  return opts.length ? `${k} (${opts.join(', ')})` : k;
}

const NOTES = {
  hold: 'Hold: keeps its bank every maneuver; no search, no tree.',
  random: 'Random: a uniformly random maneuver; no search, no tree.',
  greedy: 'Greedy: the best one-step shaped reward with the other aircraft held where it is; no tree.',
  mg: 'MG: one-step matrix game, solved exactly, maneuver sampled from its maxmin strategy; no tree.',
  mg2: 'MG-2: two-step recursive matrix game; no search tree, no visit statistics.',
  mg3: 'MG-3: three-step recursive matrix game; no search tree, no visit statistics.',
};

/**
 * What to say instead of search statistics for a tactic that has no report, from the
 * core's reading of it (`parseTactic`: its `kind` and whether it searches).
 * @param {{ kind?: string, search?: boolean } | null | undefined} parsed
 * @returns {string}
 */
export function noReportNote(parsed) {
  const k = typeof parsed?.kind === 'string' ? parsed.kind : '';
  return NOTES[k] ?? (parsed?.search
    ? 'No search report for this decision (the state was terminal or the search did not run).'
    : 'This tactic does not search: no tree statistics to show.');
}

/**
 * Iterations per second from an iteration count and the elapsed wall time (ms);
 * `NaN` when either is missing, negative or the time is zero.
 * @param {number} iterations
 * @param {number} elapsedMs
 * @returns {number}
 */
export function iterationsPerSecond(iterations, elapsedMs) {
  if (!Number.isFinite(iterations) || !Number.isFinite(elapsedMs) || iterations < 0 || elapsedMs <= 0) return NaN;
  return iterations / (elapsedMs / 1000);
}

/**
 * The table rows `[label, value]` of a search report's statistics (display strings).
 * @param {object} report a SearchReport
 * @param {{elapsedMs?: number, workers?: number, player?: 1 | 2}} [extra]
 * @returns {Array<[string, string]>}
 */
export function statsRows(report, extra = {}) {
  const ms = extra.elapsedMs ?? NaN;
  const ips = iterationsPerSecond(report?.iterations, ms);
  /** @type {Array<[string, string]>} */
  const rows = [
    ['Iterations', formatInteger(report?.iterations)],
    ['Nodes (tree size)', report?.ceilingReached === true
      ? `${formatInteger(report?.nodes)} (memory ceiling reached: the tree stopped growing)`
      : formatInteger(report?.nodes)],
    ['Max depth', formatInteger(report?.maxDepth)],
    ['Search time', Number.isFinite(ms) ? `${formatValue(ms, ms < 10 ? 1 : 0)} ms` : DASH],
    ['Iterations/s', Number.isFinite(ips) ? formatCount(ips) : DASH],
    ['Workers merged', formatInteger(Number.isFinite(extra.workers) ? extra.workers : 1)],
    ['Selection policy', typeof report?.policy === 'string' ? report.policy : DASH],
    ['Final move', typeof report?.finalMove === 'string' ? report.finalMove : DASH],
  ];
  const p = extra.player === 2 ? 1 : 0;
  if (report?.finalMove === 'robust-max' && Array.isArray(report.settled)) {
    rows.push(['Robust-max settled', report.settled[p] ? 'yes' : 'no (most visited taken)']);
  }
  return rows;
}

let instances = 0;

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

function buildSide(side, uid) {
  const id = `insight-${uid}-p${side.player}`;
  const section = el('section', `insight-side insight-side--${side.colour}`);
  section.setAttribute('aria-labelledby', `${id}-h`);
  const h = el('h3', 'insight-heading', `${side.name} (${side.colour})`);
  h.id = `${id}-h`;
  const chosen = el('p', 'insight-chosen');
  const chosenLabel = el('span', 'insight-label', 'Chosen maneuver: ');
  const chosenValue = el('strong', 'insight-chosen-value', DASH);
  chosen.append(chosenLabel, chosenValue);
  const tactic = el('p', 'insight-tactic');
  const tacticValue = el('code', 'insight-tactic-value', '');
  tactic.append(el('span', 'insight-label', 'Tactic: '), tacticValue);
  // Not a live region: the page's announcer (announce-view.js) says each decision once.
  const note = el('p', 'insight-note', 'No decision yet.');

  const body = el('div', 'insight-body');
  const figBars = el('figure', 'insight-figure');
  const bars = el('canvas', 'insight-canvas insight-canvas--bars');
  const barsCap = el('figcaption', 'insight-caption',
    `${side.Colour}'s root marginals (decoupled UCT): the bar is each maneuver's probability `
    + 'under the final-move rule, n its visits, q its mean normalised value; the outlined one was flown.');
  figBars.append(bars, barsCap);

  const figHeat = el('figure', 'insight-figure');
  const heat = el('canvas', 'insight-canvas insight-canvas--heat');
  const heatCap = el('figcaption', 'insight-caption',
    'Root value matrix: player 1\'s (blue\'s) mean normalised value of each joint maneuver, '
    + 'rows blue\'s maneuvers, columns red\'s (n = visits of that joint child). '
    + (side.player === 1
      ? 'Blue wants high (blue) cells. '
      : 'Red wants low (red) cells: the values are blue\'s, not red\'s. ')
    + 'Edge bars: the Nash strategies of this matrix (right: blue, bottom: red).');
  figHeat.append(heat, heatCap);

  const table = el('table', 'insight-table');
  table.append(el('caption', 'insight-table-caption', `Search statistics, ${side.name.toLowerCase()} (${side.colour})`));
  const tbody = el('tbody');
  table.append(tbody);

  const line = el('p', 'insight-line');
  const lineValue = el('span', 'insight-line-value', DASH);
  lineValue.setAttribute('data-testid', `insight-line-${side.player}`);
  const lineShort = el('span', 'insight-line-short', '');
  line.append(el('span', 'insight-label', 'Principal line (the most visited child each time, dashed in the arena): '), lineValue, lineShort);

  body.append(figBars, figHeat, table, line);
  body.hidden = true;
  const mg = el('div', 'insight-mg');
  mg.hidden = true;
  // It scrolls sideways in a narrow card: a keyboard must reach it to scroll it.
  mg.tabIndex = 0;
  mg.setAttribute('role', 'region');
  mg.setAttribute('aria-label', `The matrix game ${side.name} solved`);
  section.append(h, chosen, tactic, note, mg, body);
  return { side, section, chosenValue, tacticValue, note, body, bars, heat, tbody, lineValue, lineShort, mg, decision: null, drawn: new Map() };
}

/**
 * What the panel says of a report's principal line: the core's sentence when the
 * session spelled it out (`Engagement.spellLine`: "1 s: blue right, red left; ..."),
 * with the short form "(R/L, H/H)" beside it; the short form alone otherwise. `steps`:
 * the joint maneuvers the line has.
 * @param {{ principalLine?: number[][], players?: Array<{ actions?: string[] }> }} report
 * @param {{ text: string, steps: unknown[] } | null | undefined} spelled
 * @returns {{ text: string, short: string, steps: number }}
 */
export function principalLineText(report, spelled) {
  const short = formatPrincipalLine(
    /** @type {any} */ (report.principalLine),
    report.players?.[0]?.actions,
    report.players?.[1]?.actions,
    { max: 12 },
  );
  const steps = report.principalLine?.length ?? 0;
  if (spelled?.text) return { text: spelled.text, short: ` (${short})`, steps: spelled.steps?.length ?? steps };
  return { text: short, short: '', steps };
}

function fillTable(tbody, rows) {
  const trs = rows.map(([label, value]) => {
    const tr = el('tr');
    const th = el('th', '', label);
    th.scope = 'row';
    tr.append(th, el('td', '', value));
    return tr;
  });
  tbody.replaceChildren(...trs);
}

function drawSide(s) {
  const d = s.decision;
  if (!d?.report) return;
  const r = d.report;
  const p = s.side.player;
  drawActionBars(s.bars, p, r.players?.[p - 1] ?? null, { chosen: d.action });
  const names1 = r.players?.[0]?.actions ?? ['left', 'hold', 'right'];
  const names2 = r.players?.[1]?.actions ?? ['left', 'hold', 'right'];
  drawHeatmap(s.heat, r.rootMatrix, {
    rowLabels: names1,
    colLabels: names2,
    rowTitle: 'Blue (player 1)',
    colTitle: 'Red (player 2)',
    rowStrategy: r.nash?.row ?? null,
    colStrategy: r.nash?.col ?? null,
    visits: r.rootVisits,
    value: r.nash?.value ?? null,
  });
  for (const c of [s.bars, s.heat]) s.drawn.set(c, `${c.clientWidth}x${c.clientHeight}`);
}

/**
 * Builds the insight panel inside `container` (two columns, blue and red, and a
 * "what am I looking at?" explanation) and returns its controls:
 * `update(player, decision)` shows a decision of player 1 or 2, where `decision` is
 * `{ action, report, tactic, parsed, elapsedMs, workers }` (`report` a wasm `SearchReport`,
 * or `null` for tactics that do not search; `parsed` the tactic as the core reads it; `null` as the decision empties that side);
 * `clear()` empties both sides; `redraw()` repaints the charts (after a theme switch);
 * `destroy()` removes the panel and stops observing resizes. `element` is the root.
 * @param {HTMLElement} container
 * @returns {{element: HTMLElement, update: (player: 1 | 2, decision: {action: string, report: object | null, tactic?: unknown, parsed?: { kind?: string, search?: boolean }, elapsedMs?: number, workers?: number, mg?: import('./mg-card.js').MgReasoning | null, spelled?: { text: string, steps: unknown[] }} | null) => void, clear: () => void, redraw: () => void, destroy: () => void}}
 */
export function renderInsight(container) {
  if (!container || typeof container.append !== 'function') throw new TypeError('renderInsight: container must be an element');
  const uid = ++instances;
  const root = el('div', 'insight');
  const grid = el('div', 'insight-grid');
  const sides = SIDES.map((side) => buildSide(side, uid));
  grid.append(...sides.map((s) => s.section));

  const details = el('details', 'insight-help');
  details.append(
    el('summary', '', 'What am I looking at?'),
    el('p', '',
      'Each side runs its own simultaneous-move search from the current state. At the root, each '
      + 'aircraft keeps statistics only for its own maneuvers, visits n and mean value q, and picks '
      + 'its maneuver from them independently of the other (decoupled UCT); the bars show these '
      + 'marginals and how likely the final-move rule is to fly each maneuver. Underneath, every pair '
      + 'of maneuvers (blue\u2019s, red\u2019s) is its own child node, so the root has 3 \u00d7 3 joint '
      + 'children; their mean values for blue form the heat map (the game is constant-sum, so red '
      + 'wants those values low). Solving that matrix as a zero-sum game gives the Nash strategies on '
      + 'its edges: the mixes of maneuvers that neither side could exploit if the matrix were the true '
      + 'payoffs, and the value blue can guarantee with its mix.'),
    el('p', '',
      'Below a searching side\u2019s card its tree grows while it searches: the root on top, one row per '
      + 'depth, each cell a joint maneuver (blue\u2019s/red\u2019s) as wide as its share of the visits, '
      + 'coloured by blue\u2019s mean value. Click a cell of a decided tree to open that node: each '
      + 'player\u2019s own marginals with the selection policy\u2019s terms, the node\u2019s 3 \u00d7 3 '
      + 'joint-value matrix and its Nash strategies, and its line flown in the arena. At the paper\u2019s '
      + 'M_tree = 9 the tree is exactly the root\u2019s 9 joint actions; a bigger budget shows depth.'),
    el('p', '',
      'In the Step tab, \u201cStep one iteration\u201d runs a searching side\u2019s search '
      + 'yourself from the current position, one iteration per click (the same tactic, seeded as its next '
      + 'decision), and shows the four phases '
      + 'of the paper\u2019s Algorithm 1 one after the other; the phase buttons go back to any of them. '
      + 'Selection: the path down the tree, outlined on the small tree, with each aircraft\u2019s choice at each '
      + 'node and the scores it chose among (UCB\u2019s index, Thompson\u2019s draw, or EXP3\u2019s and regret '
      + 'matching\u2019s probabilities). Expansion: the node added, outlined thick. Playout: K_sim maneuvers '
      + 'flown by the playout policy, drawn as a ghost track in the arena, with each state\u2019s shaped reward, '
      + 'the discounted sums and the normalised value. Backup: each node of the path with the visits n and mean '
      + 'q of the maneuver each aircraft chose there, before and after. The root gains exactly one visit per '
      + 'iteration; \u201cReset steps\u201d starts the search again.'),
    el('p', '',
      'MG and MG-k do not search: their card shows the 3 \u00d7 3 matrix game they solve instead, from '
      + 'their own side (rows their maneuvers, columns the other\u2019s), its maxmin mix and the maneuver '
      + 'sampled from that mix.'));
  root.append(grid, details);
  container.append(root);

  let frame = 0;
  /** The task drawing the next side, and the sides still to draw. */
  let task = /** @type {ReturnType<typeof setTimeout> | 0} */ (0);
  /** @type {typeof sides} */
  let queue = [];
  let destroyed = false;
  // Redraw only canvases whose CSS size changed since they were last drawn.
  const stale = (/** @type {typeof sides[number]} */ s) => [s.bars, s.heat].some((c) => s.drawn.get(c) !== `${c.clientWidth}x${c.clientHeight}`);
  const drawNext = () => {
    task = 0;
    if (destroyed) return;
    const s = queue.shift();
    if (!s) return;
    if (stale(s)) drawSide(s);
    if (queue.length) task = setTimeout(drawNext, 0);
  };
  const schedule = () => {
    if (frame || destroyed) return;
    const raf = globalThis.requestAnimationFrame ?? ((f) => setTimeout(f, 16));
    frame = raf(() => {
      frame = 0;
      // Each side in a task of its own after the frame: the frame that shows a
      // decision already lays the panel out and draws the arena and the tree view, and
      // with both sides' charts (drawn cold the first time) it ran past 50 ms.
      for (const s of sides) if (!queue.includes(s)) queue.push(s);
      if (!task) task = setTimeout(drawNext, 0);
    });
  };
  const observer = typeof ResizeObserver === 'function' ? new ResizeObserver(schedule) : null;
  for (const s of sides) {
    observer?.observe(s.bars);
    observer?.observe(s.heat);
  }

  const setSide = (s, decision) => {
    s.decision = decision ?? null;
    s.drawn.clear();
    fillMgCard(s.mg, decision ?? null, { me: s.side.colour, other: s.side.colour === 'blue' ? 'red' : 'blue' });
    if (!decision) {
      s.chosenValue.textContent = DASH;
      s.tacticValue.textContent = '';
      s.note.textContent = 'No decision yet.';
      s.note.hidden = false;
      s.body.hidden = true;
      s.section.classList.remove('insight-side--search');
      return;
    }
    s.chosenValue.textContent = maneuverText(decision.action);
    s.tacticValue.textContent = formatTactic(decision.tactic);
    const report = decision.report;
    if (!report || typeof report !== 'object') {
      const ms = Number.isFinite(decision.elapsedMs) ? ` Decided in ${formatValue(decision.elapsedMs, 1)} ms.` : '';
      s.note.textContent = noReportNote(decision.parsed) + ms;
      s.note.hidden = false;
      s.body.hidden = true;
      s.section.classList.remove('insight-side--search');
      return;
    }
    s.note.hidden = true;
    s.body.hidden = false;
    s.section.classList.add('insight-side--search');
    fillTable(s.tbody, statsRows(report, { elapsedMs: decision.elapsedMs, workers: decision.workers, player: s.side.player }));
    const pl = principalLineText(report, decision.spelled);
    s.lineValue.textContent = pl.text;
    s.lineValue.dataset.steps = String(pl.steps);
    s.lineShort.textContent = pl.short;
    // Drawn in the next frame, not in the decision's own task: with the tree view's
    // and the arena's work that task ran past 50 ms (docs/performance.md).
    schedule();
  };

  return {
    element: root,
    update(player, decision) {
      if (destroyed) return;
      if (player !== 1 && player !== 2) throw new RangeError(`insight.update: player must be 1 or 2, got ${player}`);
      setSide(sides[player - 1], decision);
    },
    clear() {
      if (destroyed) return;
      for (const s of sides) setSide(s, null);
    },
    redraw() {
      if (destroyed) return;
      for (const s of sides) drawSide(s);
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      observer?.disconnect();
      if (frame) (globalThis.cancelAnimationFrame ?? clearTimeout)(frame);
      frame = 0;
      if (task) clearTimeout(task);
      task = 0;
      queue = [];
      root.remove();
    },
  };
}
