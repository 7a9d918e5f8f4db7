// @ts-check
/**
 * What a search would have flown in the person's place: after each of their
 * maneuvers, a decision for their side from the same position (before the step) by a
 * search tactic, the opponent's if it searches, else the paper's SMCTS-M; from its
 * report, its choice and the root marginal means of the person's maneuver and of its
 * best. The game goes first: the advice is asked for once the step is done, at the
 * back of the pool's queue on one worker, and the next decision (or a reset, or a
 * replay) cancels it if it has not finished.
 */

import { Cancelled, mixSeed } from '../engine/pool.js';
import { Emitter } from '../shared/emitter.js';

/** Keeps the advice's seeds apart from the game's own decisions. */
const ADVICE_SALT = 0xad71ce;

/**
 * The search that advises `side`: the opponent's tactic when it is a search, else the
 * paper's SMCTS-M (the description's tactic whose playout is the SMCTS-M preset's).
 * @param {typeof import('../pkg/smcts_dogfight.js')} wasm
 * @param {import('./setup/setup.js').Setup} setup
 * @param {1 | 2} side
 * @returns {{ tactic: string, label: string, opponents: boolean }}
 */
export function adviceTactic(wasm, setup, side) {
  const d = wasm.describe();
  const labelOf = (/** @type {string} */ kind) => d.tactics.find((t) => t.name === kind)?.label ?? kind;
  const theirs = setup[side === 1 ? 'p2' : 'p1'];
  const parsed = wasm.parseTactic(theirs);
  if (parsed.search) return { tactic: theirs, label: labelOf(parsed.kind), opponents: true };
  const paper = d.tactics.find((t) => t.search && t.playout === d.presets.smctsM.playout.kind);
  const name = paper?.name ?? 'smcts-m';
  return { tactic: name, label: labelOf(name), opponents: false };
}

/**
 * One piece of advice.
 * @typedef {object} Advice
 * @property {'thinking' | 'done' | 'skipped' | 'failed'} state
 * @property {number} maneuver the person's maneuver it is about (1 for the first)
 * @property {import('../pkg/smcts_dogfight.js').Maneuver} yours what the person flew
 * @property {string} tactic the advising search, as a tactic string
 * @property {string} label its name for people
 * @property {boolean} opponents it is the opponent's own tactic
 * @property {string} [choice] what the search would have flown (its final-move rule)
 * @property {number} [value] its marginal mean of the person's maneuver
 * @property {number} [best] its best marginal mean
 * @property {string} [bestAction] the maneuver with that mean
 * @property {number} [chosenValue] its marginal mean of its choice
 * @property {string} [message] why it failed
 */

/** Advice asked for once the step is over. @typedef {{ advice: Advice, req: Record<string, unknown> }} Pending */

/**
 * Events: `advice` (an Advice, at each change of state), `adviceclear` (nothing to
 * show: a new engagement, a replay, nobody flies).
 */
export class Advisor extends Emitter {
  /** @type {Advice | null} */
  current = null;
  #session;
  #group;
  /** The request waiting for the step to end. @type {Pending | null} */
  #pending = null;
  /** Bumps at each new piece of advice and each cancel: older answers are dropped. */
  #token = 0;
  #running = false;
  /** @type {Array<() => void>} */
  #offs;

  /** @param {import('./session.js').Session} session */
  constructor(session) {
    super();
    this.#session = session;
    this.#group = `${session.groups.game}:advice`;
    this.#offs = [
      session.on('decision', (d) => this.#onDecision(d)),
      session.on('cleared', () => this.clear()),
      session.on('change', () => this.#onChange()),
    ];
  }

  /**
   * @param {{ player: 1 | 2, action: import('../pkg/smcts_dogfight.js').Maneuver, maneuver: number }} d
   */
  #onDecision({ player, action, maneuver }) {
    const s = this.#session;
    if (player !== s.human.side || s.lastDecision[player - 1]?.tactic !== 'human') return;
    this.#stop();
    const { tactic, label, opponents } = adviceTactic(s.wasm, s.setup, player);
    const seed = mixSeed(s.setup.seed, maneuver - 1, player, ADVICE_SALT);
    const req = { type: 'decide', config: s.config, moves: s.moves.slice(0, maneuver - 1), player, tactic, seed };
    this.#pending = { advice: { state: 'thinking', maneuver, yours: action, tactic, label, opponents }, req };
  }

  /** Starts the advice once the step is over; gives way when the next decision starts. */
  #onChange() {
    if (!this.#pending && !this.#running) return;
    const deciding = this.#session.status()?.deciding ?? false;
    if (this.#pending && !deciding) this.#start();
    else if (this.#running && deciding && this.current) {
      const c = this.current;
      this.#stop();
      this.#show({ ...c, state: 'skipped' });
    }
  }

  #start() {
    const { advice, req } = /** @type {Pending} */ (this.#pending);
    this.#pending = null;
    const token = ++this.#token;
    this.#running = true;
    this.#show(advice);
    const s = this.#session;
    const player = /** @type {1 | 2} */ (req.player);
    s.pool.run(req, { group: this.#group }).then((r) => {
      if (token !== this.#token) return;
      this.#running = false;
      const report = /** @type {import('../pkg/smcts_dogfight.js').SearchReport} */ (r.report);
      const choice = s.wasm.chooseMove(report, player, advice.tactic, mixSeed(/** @type {number} */ (req.seed), 0xfeed));
      const { actions, mean, visits } = report.players[player - 1];
      let b = -1;
      for (let k = 0; k < actions.length; k++) if (visits[k] > 0 && (b < 0 || mean[k] > mean[b])) b = k;
      const at = (/** @type {string} */ a) => mean[actions.indexOf(a)];
      this.#show({ ...advice, state: 'done', choice, value: at(advice.yours), chosenValue: at(choice), best: mean[b], bestAction: actions[b] });
    }, (err) => {
      if (token !== this.#token) return;
      this.#running = false;
      if (err instanceof Cancelled) return;
      this.#show({ ...advice, state: 'failed', message: String(err?.message ?? err) });
    });
  }

  /** Cancels what is asked or waited for. */
  #stop() {
    this.#token += 1;
    this.#pending = null;
    if (this.#running) this.#session.pool.cancel(this.#group);
    this.#running = false;
  }

  /** @param {Advice} advice */
  #show(advice) {
    this.current = advice;
    this.emit('advice', advice);
  }

  /** Cancels the advice and shows none. */
  clear() {
    this.#stop();
    this.current = null;
    this.emit('adviceclear');
  }

  destroy() {
    this.#stop();
    for (const off of this.#offs) off();
    this.clearListeners();
  }
}
