// @ts-check
// The widget's Goofspiel mode without the DOM: a match of the core's GameMatch played in
// a worker (which replays it, searches the computer's card and solves the game, off the
// page's thread), the student as player 1, and the texts a teaching page shows. Rules,
// names, values, defaults and limits all come from the wasm (`goofspielWidget` reads
// the widget's attributes); this file only orders the turn and words the numbers.

/**
 * A signed number for the reader: "+1.25", "−0.5", "0".
 * @param {number} x
 * @param {number} [digits]
 */
export function signed(x, digits = 2) {
  if (!Number.isFinite(x)) return '–';
  const r = Number(x.toFixed(digits));
  if (r === 0) return '0';
  return `${r > 0 ? '+' : '−'}${Math.abs(r)}`;
}

/**
 * What the exact value means, in words, for the student as player 1. In points the
 * value is the final point difference, the points already won included: a student 5
 * behind is told both where they stand and what the rest of the game is worth, so that
 * "+0.16" while behind reads as "take 5.16 more of what is left", not as a mistake.
 * @param {number} value player 1's exact value of the position
 * @param {boolean} pointDifference the returns: point difference, else win/loss
 * @param {boolean} terminal the game is over (the value is the result)
 * @param {[number, number]} [points] both players' points so far (you, computer)
 * @param {number} [left] the points still to be played for
 */
export function describeValue(value, pointDifference, terminal, points, left) {
  const gapOf = (/** @type {number} */ x, /** @type {string} */ ahead, /** @type {string} */ behind, /** @type {string} */ level) => {
    const size = signed(Math.abs(x)).replace('+', '');
    return Math.abs(x) < 5e-3 ? level : `${size} ${size === '1' ? 'point' : 'points'} ${x > 0 ? ahead : behind}`;
  };
  const gap = gapOf(value, 'ahead of the computer', 'behind the computer', 'level with the computer');
  if (terminal) {
    return pointDifference
      ? `The game is over: you finished ${gap}.`
      : `The game is over: ${value > 0 ? 'you won' : value < 0 ? 'the computer won' : 'a draw'}.`;
  }
  if (pointDifference) {
    const best = `With best play from here by both sides, you expect to finish ${gap}`;
    if (!points || left === undefined) return `${best}.`;
    const now = points[0] - points[1];
    const rest = value - now;
    const standing = `You are ${gapOf(now, 'ahead', 'behind', 'level')} now.`;
    const share = `to take ${gapOf(rest, 'more than', 'fewer than', 'as many points as')} the computer from the ${left} left`;
    return `${standing} ${best}: ${share}.`;
  }
  return `With best play from here by both sides, you expect ${signed(value)} wins per game (a win counts +1, a loss −1).`;
}

/**
 * The result line of a finished match.
 * @param {[number, number]} points both players' points
 */
export function describeResult(points) {
  const [p1, p2] = points;
  const who = p1 > p2 ? 'You win' : p1 < p2 ? 'The computer wins' : 'A draw';
  return `${who}, ${p1} to ${p2}.`;
}

/**
 * A trick in words: "Point card 5: you 3, computer 4, the computer takes 5".
 * @param {{ pointCard: number, cards: number[], winner: number }} t
 */
export function describeTrick(t) {
  const outcome = t.winner === 1 ? `you take ${t.pointCard}` : t.winner === 2 ? `the computer takes ${t.pointCard}` : 'equal cards: discarded';
  return `Point card ${t.pointCard}: you ${t.cards[0]}, computer ${t.cards[1]}: ${outcome}.`;
}

/** The card of an action's name ("card 3" is 3).
 * @param {string} name */
export function cardOf(name) {
  const m = /(\d+)$/.exec(name);
  return m ? Number(m[1]) : NaN;
}

/**
 * The Nash strategy of a position as bars: each card of the hand and its probability.
 * @param {{ index: number, name: string }[]} actions player 1's actions then
 * @param {number[]} row the solved strategy over them
 */
export function nashBars(actions, row) {
  return actions.map((a) => ({ card: cardOf(a.name), p: row[a.index] ?? 0 }));
}

/**
 * @typedef {import('../pkg/smcts_dogfight.js').SessionState} SessionState
 * @typedef {import('../pkg/smcts_dogfight.js').StageView} StageView
 * @typedef {{ action: number, name: string, iterations: number, stage: StageView | null }} Answer
 * @typedef {{ state: SessionState, value: number, answer: Answer | null }} Position
 * @typedef {(req: { spec: string, history: Array<[number, number]>, turn?: { a1: number, tactic: string, seed: number } }) => Promise<Position>} AskFn
 * @typedef {{ card: number, p: number }} Bar
 * @typedef {{ state: SessionState, value: number, pointDifference: boolean, lastNash: Bar[] | null, lastCards: [number, number] | null }} View
 */

/** What `play` rejects with when a new game started before its turn came back. */
export class Superseded extends Error {
  constructor() {
    super('a new game started');
    this.name = 'Superseded';
    this.cancelled = true;
  }
}

/**
 * One match: the student's card, the computer's from the search, the exact value
 * after each turn, all asked of a worker (`ask`: a `game` request of worker.js).
 */
export class GoofspielMatch {
  /**
   * @param {object} o
   * @param {string} o.spec the game, as the core spells it (`goofspielWidget().spec`)
   * @param {string} o.tactic the computer's search tactic
   * @param {AskFn} o.ask a position (and a turn) worked out in a worker
   * @param {number} [o.seed] the search's seed (one per turn follows from it)
   */
  constructor({ spec, tactic, ask, seed = 1 }) {
    this.spec = spec;
    this.tactic = tactic;
    this.ask = ask;
    this.seed = seed;
    this.pointDifference = spec.endsWith('returns=pd');
    /** @type {Array<[number, number]>} */
    this.history = [];
    /** @type {Bar[] | null} */
    this.lastNash = null;
    /** @type {[number, number] | null} */
    this.lastCards = null;
    /** The position as the worker last gave it (null until `start` is done). @type {Position | null} */
    this.position = null;
    this.busy = false;
    /** Bumped by every new game: a turn of an older one is dropped when it comes. */
    this.generation = 0;
  }

  /** The match at its start, from the worker. @returns {Promise<View>} */
  async start() {
    const generation = ++this.generation;
    this.history = [];
    this.lastNash = null;
    this.lastCards = null;
    this.position = null;
    this.busy = false;
    const position = await this.ask({ spec: this.spec, history: [] });
    if (generation !== this.generation) throw new Superseded();
    this.position = position;
    return this.view();
  }

  /** @returns {View} */
  view() {
    if (!this.position) throw new Error('the match has not started');
    const { state, value } = this.position;
    return { state, value, pointDifference: this.pointDifference, lastNash: this.lastNash, lastCards: this.lastCards };
  }

  /**
   * The student plays `card`; the computer's search answers; both are played.
   * @param {number} card
   * @returns {Promise<View>}
   */
  async play(card) {
    if (this.busy) throw new Error('a turn is being played');
    const before = this.position?.state;
    if (!before) throw new Error('the match has not started');
    const mine = before.actions[0].find((a) => cardOf(a.name) === card);
    if (before.terminal || !mine) throw new Error(`card ${card} is not in your hand`);
    const generation = this.generation;
    this.busy = true;
    try {
      const turn = { a1: mine.index, tactic: this.tactic, seed: this.seed + this.history.length };
      const position = await this.ask({ spec: this.spec, history: this.history.slice(), turn });
      if (generation !== this.generation) throw new Superseded();
      const answer = /** @type {Answer} */ (position.answer);
      this.history.push([mine.index, answer.action]);
      this.position = position;
      this.lastNash = answer.stage ? nashBars(before.actions[0], answer.stage.row) : null;
      this.lastCards = [card, cardOf(answer.name)];
      return this.view();
    } finally {
      if (generation === this.generation) this.busy = false;
    }
  }

  /** A new match of the same game, also while a turn is on its way (that turn is
   * then dropped: its `play` rejects with Superseded). */
  restart() {
    return this.start();
  }

  destroy() {
    this.generation += 1;
  }
}
