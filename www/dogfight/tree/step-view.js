// @ts-check
/**
 * The step mode's panel of a searching side in the Step tab: "Step one
 * iteration" runs one iteration of that side's search at the current position (a
 * worker's `Search.iterateTraced`) and shows its four phases one after the other
 * (www/dogfight/tree/iteration-step.js): the path on the side's step tree, the new node, the
 * playout flown as a ghost track in the arena, and the marginals the backup changed.
 *
 * ```js
 * import { bindStepPanels } from './step-view.js';
 * bindStepPanels(insight.element, session, { say: (text) => announcer.say(text) });
 * ```
 *
 * The panel carries `data-iteration` and `data-root-visits`; its
 * `[data-testid="iteration-phase"]` names the phase shown (text and `data-phase`).
 */

import { createTreeView } from './tree-view.js';
import { reducedMotion } from '../../shared/motion.js';
import { DASH, formatInteger } from '../../shared/format.js';
import {
  PHASES, PHASE_TEXT, StepMode, backupRows, expansionText, namesOf, pathOf, phaseAnnouncement,
  playoutRows, playoutSummary, selectionLines,
} from './iteration-step.js';

/** @typedef {import('./iteration-step.js').Phase} Phase */

const TITLES = Object.freeze({ selection: 'Selection', expansion: 'Expansion', playout: 'Playout', backup: 'Backup' });

let uid = 0;

/**
 * @param {Document} doc
 * @param {string} tag
 * @param {string} [cls]
 * @param {string} [text]
 */
function el(doc, tag, cls, text) {
  const e = doc.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * A table with a caption, column headings and rows of cells (text only).
 * @param {Document} doc
 * @param {string} caption
 * @param {string[]} heads
 * @param {string[][]} rows
 * @param {string} testid
 */
function table(doc, caption, heads, rows, testid) {
  const t = el(doc, 'table', 'step-table');
  t.setAttribute('data-testid', testid);
  t.append(el(doc, 'caption', '', caption));
  const thead = el(doc, 'thead');
  const tr = el(doc, 'tr');
  for (const h of heads) {
    const th = el(doc, 'th', '', h);
    th.setAttribute('scope', 'col');
    tr.append(th);
  }
  thead.append(tr);
  const tbody = el(doc, 'tbody');
  for (const r of rows) {
    const row = el(doc, 'tr');
    r.forEach((cell, i) => {
      const c = el(doc, i === 0 ? 'th' : 'td', '', cell);
      if (i === 0) c.setAttribute('scope', 'row');
      row.append(c);
    });
    tbody.append(row);
  }
  t.append(thead, tbody);
  const box = el(doc, 'div', 'step-table-box');
  box.append(t);
  return box;
}

/**
 * One side's step panel (not attached) and its step mode.
 * @param {Document} doc
 * @param {import('../session.js').Session} session
 * @param {1 | 2} player
 * @param {{ say?: (text: string) => void }} [o]
 */
export function createStepPanel(doc, session, player, { say } = {}) {
  const id = `step-${++uid}`;
  const colour = player === 1 ? 'blue' : 'red';
  // Open in the Step tab, which holds nothing else; a side can still be folded away.
  const element = /** @type {HTMLDetailsElement} */ (el(doc, 'details', 'step-mode'));
  element.open = true;
  element.setAttribute('data-testid', 'step-mode');
  element.dataset.player = String(player);
  element.dataset.iteration = '0';
  element.dataset.rootVisits = '0';
  element.hidden = true;
  const heading = el(doc, 'summary', 'step-heading', `${colour === 'blue' ? 'Blue' : 'Red'}\u2019s search, one iteration at a time`);
  heading.setAttribute('data-testid', 'step-open');
  heading.id = `${id}-h`;
  const intro = el(doc, 'p', 'step-intro',
    `Run ${colour}\u2019s search yourself from the current position: each click is one iteration of the `
    + 'same search, shown in the four phases of the paper\u2019s Algorithm 1.');
  const buttons = el(doc, 'div', 'step-buttons');
  const stepButton = /** @type {HTMLButtonElement} */ (el(doc, 'button', '', 'Step one iteration'));
  stepButton.type = 'button';
  stepButton.setAttribute('data-testid', 'iteration-step');
  const resetButton = /** @type {HTMLButtonElement} */ (el(doc, 'button', '', 'Reset steps'));
  resetButton.type = 'button';
  resetButton.setAttribute('data-testid', 'iteration-reset');
  resetButton.disabled = true;
  buttons.append(stepButton, resetButton);
  const status = el(doc, 'p', 'step-status', 'No iteration yet: the search starts with the root alone.');
  status.setAttribute('data-testid', 'iteration-status');
  const why = el(doc, 'p', 'step-why', '');
  why.hidden = true;

  const tree = createTreeView(doc, { player, testid: 'step-tree' });
  tree.element.classList.add('step-tree');

  const tabs = el(doc, 'div', 'step-phases');
  tabs.setAttribute('role', 'group');
  tabs.setAttribute('aria-label', 'Phases of this iteration');
  /** @type {Map<Phase, HTMLButtonElement>} */
  const tabOf = new Map();
  PHASES.forEach((phase, i) => {
    const b = /** @type {HTMLButtonElement} */ (el(doc, 'button', 'step-phase-tab', `${i + 1}. ${TITLES[phase]}`));
    b.type = 'button';
    b.dataset.phase = phase;
    b.setAttribute('aria-pressed', 'false');
    b.disabled = true;
    tabOf.set(phase, b);
    tabs.append(b);
  });
  const phaseName = el(doc, 'p', 'step-phase-name', 'Phase: none yet');
  phaseName.setAttribute('data-testid', 'iteration-phase');
  phaseName.dataset.phase = '';
  const explain = el(doc, 'p', 'step-explain', '');
  const body = el(doc, 'div', 'step-body');
  body.setAttribute('data-testid', 'iteration-body');
  const shown = el(doc, 'div', 'step-shown');
  shown.hidden = true;
  shown.append(tabs, phaseName, explain, body);
  element.append(heading, intro, buttons, status, why, tree.element, shown);

  const mode = new StepMode({ player, source: session.trees, clock: session.clock, reduced: reducedMotion });

  const names = () => namesOf(mode.report);
  const gamma = () => {
    try {
      const v = session.wasm.parseTactic(session.setup[`p${player}`]).options?.discount;
      return typeof v === 'number' ? v : null;
    } catch {
      return null;
    }
  };

  /** @param {Phase} phase */
  const render = (phase) => {
    const trace = mode.trace;
    if (!trace) return;
    const n = names();
    const path = pathOf(trace);
    const added = trace.expansion !== null && trace.expansion !== undefined;
    explain.textContent = PHASE_TEXT[phase];
    if (phase === 'selection') {
      // The nodes the path went through; the new node shows with the expansion.
      tree.mark({ path: added ? path.slice(0, -1) : path });
      const list = el(doc, 'ol', 'step-list');
      list.setAttribute('data-testid', 'iteration-selection');
      for (const s of selectionLines(trace, { names: n, policy: mode.report?.policy, policies: session.model.description.policies })) {
        const li = el(doc, 'li');
        li.append(el(doc, 'strong', '', `At ${s.node} (depth ${s.depth}, ${s.visits} visits before):`));
        if (s.untried) li.append(el(doc, 'span', '', ' not every joint maneuver tried here yet, so Algorithm 1 expands an untried one drawn at random:'));
        const ul = el(doc, 'ul');
        for (const c of s.choices) ul.append(el(doc, 'li', '', c));
        li.append(ul);
        list.append(li);
      }
      body.replaceChildren(list.children.length ? list : el(doc, 'p', '', 'The root is a leaf: nothing to select yet.'));
    } else if (phase === 'expansion') {
      tree.mark({ path, strong: added });
      const p = el(doc, 'p', 'step-fact', expansionText(trace, n));
      p.setAttribute('data-testid', 'iteration-expansion');
      body.replaceChildren(p);
    } else if (phase === 'playout') {
      tree.mark({ path, strong: added });
      session.trees.showPlayout(trace.line);
      element.dataset.ghost = String(trace.line.length);
      const g = gamma();
      const rows = playoutRows(trace, n, g).map((r) => [r.k, r.blue, r.red, r.weight, r.flown]);
      body.replaceChildren(
        el(doc, 'p', 'step-fact', playoutSummary(trace) + (g === null ? '' : ` Discount \u03b3 = ${g}.`)),
        table(doc, 'Shaped rewards R(s(k)) of each state of the playout (k = 0: the leaf)',
          ['k', 'blue R', 'red R', '\u03b3^k', 'then flown (blue/red)'], rows, 'iteration-playout'),
      );
    } else {
      tree.mark({ path, strong: added });
      const rows = [];
      for (const r of backupRows(trace, n)) {
        for (const p of r.players) rows.push([`${r.node} (visits ${r.visits})`, `${p.colour}: ${p.maneuver}`, p.visits, p.mean]);
      }
      body.replaceChildren(
        el(doc, 'p', 'step-fact', 'Each node of the path, deepest first: the marginal (its own maneuver) of each aircraft that changed, before \u2192 after.'),
        table(doc, 'Marginals changed by the backup', ['node', 'aircraft: maneuver', 'visits n', 'mean q (change)'], rows, 'iteration-backup'),
      );
    }
  };

  const offs = [
    mode.on('phase', ({ phase }) => {
      phaseName.dataset.phase = phase;
      phaseName.textContent = `Phase ${PHASES.indexOf(phase) + 1} of 4: ${phase}`;
      for (const [p, b] of tabOf) b.setAttribute('aria-pressed', String(p === phase));
      render(phase);
      const trace = mode.trace;
      if (trace && say) say(phaseAnnouncement(phase, trace, { names: names(), rootVisits: mode.tree?.rootVisits }));
    }),
    mode.on('iteration', ({ tree: snap, iteration }) => {
      element.dataset.iteration = String(iteration);
      element.dataset.rootVisits = String(snap?.rootVisits ?? 0);
      shown.hidden = false;
      for (const b of tabOf.values()) b.disabled = false;
      resetButton.disabled = false;
      status.textContent = `Iteration ${formatInteger(iteration)} \u00b7 the root has ${formatInteger(snap?.rootVisits)} visits \u00b7 `
        + `${formatInteger(snap?.treeNodes)} nodes below it \u00b7 selection policy ${mode.report?.policy ?? DASH}`;
      if (snap) tree.show(snap, { live: false });
    }),
    mode.on('busy', ({ busy }) => { element.dataset.busy = String(busy); }),
    mode.on('error', ({ message }) => {
      status.textContent = `This iteration could not run: ${message}`;
    }),
    mode.on('reset', () => {
      element.dataset.iteration = '0';
      element.dataset.rootVisits = '0';
      delete element.dataset.ghost;
      phaseName.dataset.phase = '';
      phaseName.textContent = 'Phase: none yet';
      status.textContent = 'No iteration yet: the search starts with the root alone.';
      shown.hidden = true;
      resetButton.disabled = true;
      for (const b of tabOf.values()) {
        b.disabled = true;
        b.setAttribute('aria-pressed', 'false');
      }
      body.replaceChildren();
      tree.clear();
    }),
  ];
  stepButton.addEventListener('click', () => mode.click());
  resetButton.addEventListener('click', () => {
    mode.reset();
    session.trees.showPlayout([]);
  });
  for (const [phase, b] of tabOf) b.addEventListener('click', () => mode.show(phase));

  /** Shows or hides the panel and enables its button as the session allows. */
  const refresh = () => {
    const state = session.trees.stepState(player);
    element.hidden = !state.searches;
    stepButton.disabled = state.why !== null;
    why.hidden = state.why === null || !state.searches;
    if (why.textContent !== (state.why ?? '')) why.textContent = state.why ?? '';
  };

  return {
    element,
    mode,
    tree,
    refresh,
    destroy() {
      for (const off of offs) off();
      mode.destroy();
      tree.destroy();
      element.remove();
    },
  };
}

/**
 * A step panel under each side's card of the insight panel (`root`, from
 * `renderInsight`, after `bindTreeViews`), bound to the session: a panel shows while its
 * side's tactic searches, and starts again (a fresh search) whenever the position, the
 * setup or the engagement changes. `say(text)` announces each phase politely.
 * @param {HTMLElement} root
 * @param {import('../session.js').Session} session
 * @param {{ say?: (text: string) => void }} [o]
 */
export function bindStepPanels(root, session, o = {}) {
  const doc = root.ownerDocument;
  const panels = /** @type {const} */ ([1, 2]).map((player) => {
    const panel = createStepPanel(doc, session, player, o);
    root.append(panel.element);
    return panel;
  });
  // A setup where neither side searches has nothing to step: say so, and where to go.
  const none = doc.createElement('p');
  none.className = 'hint';
  none.dataset.testid = 'step-none';
  none.textContent = 'Neither aircraft searches in this setup (MG, MG-k, greedy, random and hold decide without a tree): choose an SMCTS tactic for one of them in the Setup tab.';
  root.prepend(none);
  const showNone = () => { none.hidden = panels.some((p) => !p.element.hidden); };
  const resetAll = () => {
    for (const p of panels) {
      p.mode.reset();
      p.refresh();
    }
  };
  const offs = [
    // A new position, setup or engagement: the stepped search was of the old one.
    session.on('decision', ({ player }) => { if (player === 2) resetAll(); }),
    session.on('setupchange', resetAll),
    session.on('cleared', resetAll),
    session.on('change', () => {
      for (const p of panels) p.refresh();
      showNone();
    }),
  ];
  for (const p of panels) p.refresh();
  showNone();
  return {
    panels,
    redraw() { for (const p of panels) p.tree.redraw(); },
    destroy() {
      for (const off of offs) off();
      for (const p of panels) p.destroy();
    },
  };
}
