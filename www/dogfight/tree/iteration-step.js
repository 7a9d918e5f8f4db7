// @ts-check
/**
 * One iteration at a time (the step mode), without a DOM: the four phases of the
 * paper's Algorithm 1 (selection, expansion, playout, backup), their order and timing,
 * and what each says of one traced iteration of the core (`Search.iterateTraced`, run
 * in a worker: the search itself, not a copy of it in JS).
 *
 * ```js
 * import { StepMode } from './iteration-step.js';
 * const mode = new StepMode({ player: 1, source: session, clock: session.clock });
 * mode.on('phase', ({ phase, trace }) => draw(phase, trace));
 * mode.click();          // one more iteration; its phases follow one another
 * mode.show('playout');  // a student goes back to a phase
 * mode.reset();          // a fresh search
 * ```
 *
 * Each click is exactly one iteration. Its phases are shown in order, `phaseMs` apart
 * (at once under reduced motion); a click while they play shows the rest at once, in
 * order, then runs the next iteration, so every iteration passes through all four.
 * Clicks that come while an iteration is on its way are queued, one iteration each.
 */

import { Emitter } from '../../shared/emitter.js';
import { DASH, formatInteger, formatValue } from '../../shared/format.js';
import { jointLabel } from './tree-layout.js';

/** @typedef {import('../../pkg/smcts_dogfight.js').IterationTrace} IterationTrace */
/** @typedef {import('./tree-layout.js').TreeSnapshot} TreeSnapshot */
/** @typedef {'selection' | 'expansion' | 'playout' | 'backup'} Phase */

/** The phases, in Algorithm 1's order. @type {readonly Phase[]} */
export const PHASES = Object.freeze(/** @type {Phase[]} */ (['selection', 'expansion', 'playout', 'backup']));

/** How long each phase shows before the next, ms. */
export const PHASE_MS = 700;

/** What each phase is, for a student (UI words; the numbers come from the trace). */
export const PHASE_TEXT = Object.freeze({
  selection: 'Selection: from the root down the tree. At each node each aircraft picks its own maneuver '
    + 'from its own statistics for its three maneuvers (decoupled), without seeing the other\u2019s pick; '
    + 'the pair is the joint maneuver to the next node.',
  expansion: 'Expansion: where the path leaves the tree, one new node is added for the joint maneuver '
    + 'tried (one node per iteration).',
  playout: 'Playout: from the new node the playout policy flies on for K_sim maneuvers (the ghost track in '
    + 'the arena). Each state\u2019s shaped reward is weighted by \u03b3^k and summed, and the sum is '
    + 'normalised onto [0, 1]: the value backed up.',
  backup: 'Backup: every node on the path gains a visit, and at each node each aircraft\u2019s statistics '
    + 'for the maneuver it chose there take in its own value: n (visits) rises by one and the mean q moves '
    + 'toward the value.',
});

const COLOURS = ['Blue', 'Red'];
const DEFAULT_NAMES = ['left', 'hold', 'right'];

/**
 * Maneuver names per player, from a search report (`report.players[p].actions`).
 * @param {{ players?: Array<{ actions?: string[] }> } | null | undefined} report
 * @returns {[string[], string[]]}
 */
export function namesOf(report) {
  const at = (/** @type {number} */ p) => {
    const a = report?.players?.[p]?.actions;
    return Array.isArray(a) && a.length ? a : DEFAULT_NAMES;
  };
  return [at(0), at(1)];
}

/**
 * What a selection policy's scores are and how the choice is made from them: the
 * core's words for its policy name (`report.policy`), from `describe().policies`.
 * @param {string | undefined} policy
 * @param {ReadonlyArray<{ value: string, score: string, rule: string, random: boolean }>} [policies]
 * @returns {{ score: string, rule: string, random: boolean }}
 */
export function scoreMeaning(policy, policies = []) {
  const p = policies.find((x) => x.value === policy);
  return p ? { score: p.score, rule: p.rule, random: p.random } : { score: 'score', rule: 'the policy\u2019s choice', random: false };
}

/**
 * A node's line as text: "the root", or its joint maneuvers "L/R, H/H".
 * @param {Array<[number, number]>} line
 * @param {[string[], string[]]} names
 */
export function nodeName(line, names) {
  return line.length ? line.map(([a, b]) => jointLabel(a, b, names[0], names[1])).join(', ') : 'the root';
}

/**
 * One level of the selection, in words.
 * @typedef {object} SelectionLine
 * @property {number} depth
 * @property {string} node the node the choice is made at ("the root", "L/R")
 * @property {string} visits its visits before this iteration
 * @property {boolean} untried expanded at random instead of selected
 * @property {[string, string]} choices blue's and red's choice and why
 */

/**
 * The selection of `trace`, level by level: each player's choice and why (the scores
 * it chose among, as the policy reads them).
 * @param {IterationTrace} trace
 * @param {{ names: [string[], string[]], policy?: string, policies?: ReadonlyArray<{ value: string, score: string, rule: string, random: boolean }> }} o
 *   `policies` the core's words for each policy (`describe().policies`)
 * @returns {SelectionLine[]}
 */
export function selectionLines(trace, { names, policy, policies }) {
  const meaning = scoreMeaning(policy, policies);
  /** @type {Array<[number, number]>} */
  const line = [];
  return (trace.selection ?? []).map((s) => {
    const node = nodeName(line, names);
    line.push([s.actions[0], s.actions[1]]);
    const choices = /** @type {[string, string]} */ ([0, 1].map((p) => {
      const chosen = names[p][s.actions[p]] ?? String(s.actions[p]);
      if (s.untried) return `${COLOURS[p]} ${chosen}`;
      const scores = (s.scores?.[p] ?? []).map((v, a) => `${names[p][a] ?? a} ${v === null || v === undefined ? '\u221e (untried, goes first)' : formatValue(v, 3)}`);
      const prob = s.probabilities?.[p];
      const chance = typeof prob === 'number' && prob < 1 ? ` (chance of this choice: ${formatValue(prob, 3)})` : '';
      return `${COLOURS[p]} chose ${chosen}: ${meaning.rule}${chance}; ${meaning.score}: ${scores.join(', ')}`;
    }));
    return { depth: s.depth, node, visits: formatInteger(s.visits), untried: s.untried, choices };
  });
}

/**
 * The expansion of `trace`, in words.
 * @param {IterationTrace} trace
 * @param {[string[], string[]]} names
 * @returns {string}
 */
export function expansionText(trace, names) {
  const e = trace.expansion;
  if (e) {
    const [a1, a2] = e.actions;
    return `New node ${jointLabel(a1, a2, names[0], names[1])} at depth ${formatInteger(e.depth)}: blue ${names[0][a1]}, red ${names[1][a2]}`
      + (e.terminal ? '. It is a terminal state (a win or the end of the game): no playout is needed, its outcome is its value.' : '. The playout starts from it.');
  }
  if (trace.unexpanded) {
    const [a1, a2] = trace.unexpanded;
    return `No node added: the tree is at its node budget M_tree (or the memory ceiling). The playout starts from the joint maneuver ${jointLabel(a1, a2, names[0], names[1])} without a node for it.`;
  }
  return 'No node added: the path ended at a terminal state (a win or the end of the game), which is its own value.';
}

/**
 * One state of the playout as table cells.
 * @typedef {{ k: string, blue: string, red: string, weight: string, flown: string }} PlayoutRow
 */

/**
 * The playout of `trace`: one row per state s(k) (k = 0 the leaf) with both shaped
 * rewards, the weight gamma^k when `gamma` is known and the joint maneuver flown next.
 * @param {IterationTrace} trace
 * @param {[string[], string[]]} names
 * @param {number | null} [gamma]
 * @returns {PlayoutRow[]}
 */
export function playoutRows(trace, names, gamma = null) {
  const p = trace.playout;
  return (p?.rewards ?? []).map((r, k) => {
    const next = p.actions?.[k];
    return {
      k: String(k),
      blue: formatValue(r[0], 3),
      red: formatValue(r[1], 3),
      weight: typeof gamma === 'number' ? formatValue(gamma ** k, 3) : DASH,
      flown: next ? jointLabel(next[0], next[1], names[0], names[1]) : DASH,
    };
  });
}

/**
 * The playout's sums in words: K_sim, the maneuvers flown, a terminal state if one was
 * reached, the discounted sums and the values backed up.
 * @param {IterationTrace} trace
 * @returns {string}
 */
export function playoutSummary(trace) {
  const p = trace.playout;
  if (!p) return '';
  const flown = p.actions?.length ?? 0;
  const terminal = typeof p.terminalAt === 'number'
    ? ` A terminal state was reached at k = ${p.terminalAt}: its reward counts for every remaining step.`
    : '';
  return `K_sim = ${formatInteger(p.horizon)}: ${formatInteger(flown)} maneuvers flown by the playout policy.${terminal}`
    + ` Discounted sums \u03a3 \u03b3^k R(s(k)): blue ${formatValue(p.discounted?.[0], 3)}, red ${formatValue(p.discounted?.[1], 3)}.`
    + ` Normalised values backed up: blue ${formatValue(p.value?.[0], 3)}, red ${formatValue(p.value?.[1], 3)}.`;
}

/**
 * One node of the backup, as table cells: per player the maneuver it chose there, its
 * visits and mean before and after.
 * @typedef {{ node: string, visits: string, players: Array<{ colour: string, maneuver: string, visits: string, mean: string }> }} BackupRow
 */

/**
 * The backup of `trace`, from the deepest node of the path up to the root.
 * @param {IterationTrace} trace
 * @param {[string[], string[]]} names
 * @returns {BackupRow[]}
 */
export function backupRows(trace, names) {
  const lines = [];
  /** @type {Array<[number, number]>} */
  const line = [];
  // The node at depth d is reached by the first d selection steps.
  for (const s of trace.selection ?? []) {
    lines.push(line.slice());
    line.push([s.actions[0], s.actions[1]]);
  }
  return (trace.backup ?? []).map((b) => ({
    node: nodeName(lines[b.depth] ?? [], names),
    visits: `${formatInteger(b.visits - 1)} \u2192 ${formatInteger(b.visits)}`,
    players: b.players.map((m, p) => {
      const delta = m.meanAfter - m.meanBefore;
      return {
        colour: COLOURS[p],
        maneuver: names[p][m.action] ?? String(m.action),
        visits: `${formatInteger(m.visitsBefore)} \u2192 ${formatInteger(m.visitsAfter)}`,
        mean: `${formatValue(m.meanBefore, 3)} \u2192 ${formatValue(m.meanAfter, 3)} (${delta >= 0 ? '+' : '\u2212'}${formatValue(Math.abs(delta), 3)})`,
      };
    }),
  }));
}

/**
 * The joint actions from the root to the nodes an iteration went through: the
 * selection's (the last one leads to the new node when one was added).
 * @param {IterationTrace} trace
 * @returns {Array<[number, number]>}
 */
export function pathOf(trace) {
  return (trace.selection ?? []).map((s) => /** @type {[number, number]} */ ([s.actions[0], s.actions[1]]));
}

/**
 * What a screen reader hears when a phase shows: one short sentence.
 * @param {Phase} phase
 * @param {IterationTrace} trace
 * @param {{ names: [string[], string[]], rootVisits?: number }} o
 * @returns {string}
 */
export function phaseAnnouncement(phase, trace, { names, rootVisits }) {
  const head = `Iteration ${formatInteger(trace.iteration)}, ${phase}`;
  switch (phase) {
    case 'selection': {
      const path = pathOf(trace);
      return `${head}: ${path.length ? `path ${nodeName(path, names)}` : 'the root only'}.`;
    }
    case 'expansion':
      return `${head}: ${trace.expansion ? `new node at depth ${trace.expansion.depth}` : 'no node added'}.`;
    case 'playout':
      return `${head}: ${formatInteger(trace.playout?.actions?.length ?? 0)} maneuvers flown, value ${formatValue(trace.playout?.value?.[0], 3)} for blue.`;
    default:
      return `${head}: ${formatInteger(trace.backup?.length ?? 0)} nodes updated; the root has ${formatInteger(rootVisits)} visits.`;
  }
}

/**
 * What the step source gives for one iteration: the trace, the tree after it and the
 * search's report (names, policy).
 * @typedef {{ trace: IterationTrace, tree?: TreeSnapshot, report?: import('../../pkg/smcts_dogfight.js').SearchReport | null }} StepResult
 */

/**
 * The step mode of one side. Events: `iteration` (a trace came in: `{ trace, tree,
 * report, iteration }`), `phase` (`{ phase, trace, iteration }`: the phase shown),
 * `busy` (`{ busy }`), `error` (`{ message }`), `reset`.
 */
export class StepMode extends Emitter {
  /** Iterations of the stepped search so far. */
  iteration = 0;
  /** @type {IterationTrace | null} */
  trace = null;
  /** @type {TreeSnapshot | null} */
  tree = null;
  /** @type {StepResult['report']} */
  report = null;
  /** The phase shown. @type {Phase | null} */
  phase = null;
  /** An iteration is on its way. */
  busy = false;
  /** Clicks waiting for their iteration. */
  pending = 0;
  /** @type {string | null} */
  error = null;
  #token = 0;
  /** Where the shown iteration's sequence is (an index into PHASES). */
  #at = PHASES.length - 1;
  /** @type {number | undefined} */
  #timer = undefined;

  /**
   * @param {object} o
   * @param {1 | 2} o.player
   * @param {{ stepIteration(player: 1 | 2, done: number): Promise<StepResult>, stepEnd(player: 1 | 2): void }} o.source
   * @param {import('../../shared/clock.js').Clock} o.clock
   * @param {number} [o.phaseMs]
   * @param {() => boolean} [o.reduced] reduced motion asked for: the phases show at once
   */
  constructor({ player, source, clock, phaseMs = PHASE_MS, reduced = () => false }) {
    super();
    this.player = player;
    this.source = source;
    this.clock = clock;
    this.phaseMs = phaseMs;
    this.reduced = reduced;
  }

  /** The shown iteration's phases are still playing. */
  get playing() { return this.#timer !== undefined; }

  /** One more iteration: the current one's remaining phases show at once first. */
  click() {
    this.#finish();
    this.pending += 1;
    this.#next();
  }

  /**
   * Shows `phase` of the current iteration (a student going back to it): the
   * automatic sequence stops.
   * @param {Phase} phase
   */
  show(phase) {
    if (!this.trace || !PHASES.includes(phase)) return;
    this.#stop();
    this.#at = PHASES.length - 1;
    this.#set(phase);
  }

  /** A fresh search: what was shown goes, the worker frees its search. */
  reset() {
    this.#token += 1;
    this.#stop();
    const had = this.iteration > 0 || this.busy;
    this.iteration = 0;
    this.trace = null;
    this.tree = null;
    this.report = null;
    this.phase = null;
    this.busy = false;
    this.pending = 0;
    this.error = null;
    this.#at = PHASES.length - 1;
    if (had) this.source.stepEnd(this.player);
    this.emit('reset');
  }

  destroy() {
    this.#token += 1;
    this.#stop();
    this.clearListeners();
  }

  #next() {
    if (this.busy || this.pending <= 0) return;
    this.pending -= 1;
    this.busy = true;
    this.emit('busy', { busy: true });
    const token = this.#token;
    this.source.stepIteration(this.player, this.iteration).then((r) => {
      if (token !== this.#token) return;
      // The shown iteration's remaining phases first, with its own trace.
      this.#finish();
      this.busy = false;
      this.error = null;
      this.trace = r.trace;
      this.tree = r.tree ?? null;
      this.report = r.report ?? null;
      this.iteration = r.trace.iteration;
      this.emit('busy', { busy: false });
      this.emit('iteration', { trace: r.trace, tree: this.tree, report: this.report, iteration: this.iteration });
      this.#play();
      this.#next();
    }, (err) => {
      if (token !== this.#token) return;
      this.busy = false;
      this.pending = 0;
      this.emit('busy', { busy: false });
      if (err?.cancelled === true) return;
      this.error = String(err?.message ?? err);
      this.emit('error', { message: this.error });
    });
  }

  /** The new iteration's phases, from selection on. */
  #play() {
    this.#at = 0;
    this.#set(PHASES[0]);
    if (this.reduced()) {
      this.#finish();
      return;
    }
    this.#schedule();
  }

  #schedule() {
    this.#timer = this.clock.timeout(() => {
      this.#timer = undefined;
      this.#at += 1;
      this.#set(PHASES[this.#at]);
      if (this.#at < PHASES.length - 1) this.#schedule();
    }, this.phaseMs);
  }

  /** The shown iteration's remaining phases, at once and in order. */
  #finish() {
    this.#stop();
    while (this.trace && this.#at < PHASES.length - 1) {
      this.#at += 1;
      this.#set(PHASES[this.#at]);
    }
  }

  #stop() {
    if (this.#timer !== undefined) this.clock.cancelTimeout(this.#timer);
    this.#timer = undefined;
  }

  /** @param {Phase} phase */
  #set(phase) {
    this.phase = phase;
    this.emit('phase', { phase, trace: this.trace, iteration: this.iteration });
  }
}
