// @ts-check
// The widget's Goofspiel mode without the DOM: a match of the core's GameMatch (the
// page's wasm instance holds it and its exact solution), the student as player 1, the
// computer's card asked of a search in a worker, and the texts a teaching page shows.
// Rules, names, values and limits all come from the wasm; this file only orders the
// turn and words the numbers.

/** The computer's search when the page names none: regret matching (the policy that
 * converges to a Nash equilibrium in Goofspiel) on a fixed budget, a few milliseconds
 * of a worker for Goofspiel(5). */
export const DEFAULT_P2 = 'smcts:policy=rm,iterations=5000';

/** Cards per player when the page names none: Goofspiel(5), the published benchmark. */
export const DEFAULT_CARDS = 5;

/** The most cards the widget plays: the page's thread solves the whole game at the
 * start, a few milliseconds for Goofspiel(5) but tens for Goofspiel(6). */
export const MAX_WIDGET_CARDS = 5;

/**
 * The spec of the widget's game from its attributes (the core parses and checks it).
 * @param {{ cards?: string | null, returns?: string | null }} attrs
 */
export function goofspielSpec({ cards, returns }) {
  const n = (cards ?? '').trim() || String(DEFAULT_CARDS);
  const r = (returns ?? '').trim().toLowerCase() || 'pd';
  return `goofspiel:cards=${n},order=descending,returns=${r}`;
}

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
 * @typedef {import('./pkg/smcts_dogfight.js').SessionState} SessionState
 * @typedef {{ state(): SessionState, play(a1: number, a2: number): SessionState, value(): number, solution(): any, free?(): void }} MatchLike
 * @typedef {(req: { spec: string, history: Array<[number, number]>, tactic: string, seed: number }) => Promise<{ action: number, name: string }>} SearchFn
 * @typedef {{ card: number, p: number }} Bar
 * @typedef {{ state: SessionState, value: number, pointDifference: boolean, lastNash: Bar[] | null, lastCards: [number, number] | null }} View
 */

/**
 * One match: the student's card, the computer's from the search, the exact value
 * after each turn.
 */
export class GoofspielMatch {
  /**
   * @param {object} o
   * @param {(spec: string) => MatchLike} o.newMatch the wasm's `new GameMatch(spec)`
   * @param {string} o.spec the game
   * @param {SearchFn} o.search the computer's search (a worker)
   * @param {string} [o.tactic] the computer's search tactic
   * @param {number} [o.seed] the search's seed (one per turn follows from it)
   */
  constructor({ newMatch, spec, search, tactic = DEFAULT_P2, seed = 1 }) {
    this.newMatch = newMatch;
    this.search = search;
    this.tactic = tactic;
    this.seed = seed;
    this.match = newMatch(spec);
    this.spec = this.match.state().spec;
    this.pointDifference = this.spec.endsWith('returns=pd');
    /** @type {Array<[number, number]>} */
    this.history = [];
    /** @type {Bar[] | null} */
    this.lastNash = null;
    /** @type {[number, number] | null} */
    this.lastCards = null;
    this.busy = false;
  }

  /** @returns {View} */
  view() {
    return { state: this.match.state(), value: this.match.value(), pointDifference: this.pointDifference, lastNash: this.lastNash, lastCards: this.lastCards };
  }

  /**
   * The student plays `card`; the computer's search answers; both are played.
   * @param {number} card
   * @returns {Promise<View>}
   */
  async play(card) {
    if (this.busy) throw new Error('a turn is being played');
    const before = this.match.state();
    const mine = before.actions[0].find((a) => cardOf(a.name) === card);
    if (before.terminal || !mine) throw new Error(`card ${card} is not in your hand`);
    this.busy = true;
    try {
      const stage = this.match.solution();
      const answer = await this.search({ spec: this.spec, history: this.history.slice(), tactic: this.tactic, seed: this.seed + this.history.length });
      this.match.play(mine.index, answer.action);
      this.history.push([mine.index, answer.action]);
      this.lastNash = stage ? nashBars(before.actions[0], stage.row) : null;
      this.lastCards = [card, cardOf(answer.name)];
      return this.view();
    } finally {
      this.busy = false;
    }
  }

  /** A new match of the same game. */
  restart() {
    this.match.free?.();
    this.match = this.newMatch(this.spec);
    this.history = [];
    this.lastNash = null;
    this.lastCards = null;
    return this.view();
  }

  destroy() {
    this.match.free?.();
  }
}
