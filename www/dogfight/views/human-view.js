// @ts-check
/**
 * "You vs the AI": who flies and how (turn by turn or in real time), the maneuver
 * buttons right under the arena with the prompt that asks for your move, how the game
 * ended for you, what a search would have flown in your place (advice.js), the hint
 * and the score.
 */

import { byId, listener } from '../../shared/dom.js';
import { Advisor } from '../advice.js';
import { shownOutcome } from '../outcome.js';

const MANEUVERS = /** @type {const} */ (['left', 'hold', 'right']);
const PROMPTS = {
  realtime: 'Your move: left, hold or right? (within the second, or you hold)',
  turn: 'Your move: left, hold or right?',
};
const HINTS = {
  realtime: 'Choose within the second (hold if you do not).',
  turn: 'Your move: ← ↓ → or A S D (the AI decides without seeing yours).',
};

/**
 * How the game ended, said to the person who flew `side`.
 * @param {string} outcome `win1`, `win2` or `draw`
 * @param {1 | 2} side
 * @param {number} time (s)
 * @param {number} kGame
 */
export function endText(outcome, side, time, kGame) {
  if (outcome === 'draw') return `Draw: no one got behind the other in ${kGame} maneuvers.`;
  return outcome === `win${side}`
    ? `You win: you got behind the AI at ${time.toFixed(2)} s.`
    : `The AI got behind you at ${time.toFixed(2)} s.`;
}

/** @param {number} q */
const q2 = (q) => q.toFixed(2);

/**
 * The advice as a sentence. Values are compared as they are shown (two decimals): two
 * maneuvers whose shown means are equal are "as good as" each other, and a gap is the
 * difference of the shown means, never "0.00 below".
 * @param {import('../advice.js').Advice} a
 */
export function adviceText(a) {
  const who = a.opponents ? `${a.label} (your opponent's search, ${a.tactic})` : `${a.label} (the paper's search; your opponent does not search)`;
  switch (a.state) {
    case 'thinking': return `Asking ${who} what it would have flown in your place at maneuver ${a.maneuver}…`;
    case 'skipped': return `${who} had not finished weighing your maneuver ${a.maneuver} when the next one began: the game goes first.`;
    case 'failed': return `${who} could not weigh your maneuver ${a.maneuver}: ${a.message}`;
    default: {
      const value = q2(/** @type {number} */ (a.value));
      const best = q2(/** @type {number} */ (a.best));
      const chosen = q2(/** @type {number} */ (a.chosenValue));
      const head = a.choice === a.yours
        ? `In your place ${who} would also have flown ${a.choice}.`
        : `In your place ${who} would have flown ${a.choice} (q = ${chosen}${chosen === value ? `, as good as your ${a.yours}` : ''}).`;
      const gap = Number(best) - Number(value);
      let tail;
      if (a.bestAction === a.yours || gap < 0) tail = `q = ${value}, the best of the three.`;
      else if (best === value) tail = `q = ${value}, as good as its best (${a.bestAction}, q = ${best}).`;
      else tail = `q = ${value}, ${q2(gap)} below its best (${a.bestAction}, q = ${best}).`;
      return `${head} Its marginal mean of your ${a.yours}: ${tail}`;
    }
  }
}

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindHuman(root, session, { signal }) {
  const on = listener(signal);
  const side = byId(root, 'human-side', HTMLSelectElement);
  const mode = byId(root, 'human-mode', HTMLSelectElement);
  const hint = byId(root, 'human-hint');
  const score = byId(root, 'score');
  const moves = byId(root, 'human-moves');
  const prompt = byId(root, 'human-prompt');
  const result = byId(root, 'human-result');
  const adviceEl = byId(root, 'human-advice');
  const buttons = MANEUVERS.map((m) => /** @type {const} */ ([m, byId(root, `human-${m}`, HTMLButtonElement)]));
  const advisor = new Advisor(session);
  /** The score after the game whose end is not shown yet (no spoilers). @type {{ you: number, ai: number, draws: number } | null} */
  let pendingScore = null;

  on(side, 'change', () => session.setHumanSide(side.value === 'none' ? 0 : /** @type {1 | 2} */ (Number(side.value))));
  on(mode, 'change', () => session.setHumanMode(mode.value === 'realtime' ? 'realtime' : 'turn'));
  for (const [m, b] of buttons) on(b, 'click', () => session.humanInput(m));

  /** @param {{ you: number, ai: number, draws: number }} s */
  const showScore = ({ you, ai, draws }) => {
    score.dataset.you = String(you);
    score.dataset.ai = String(ai);
    score.dataset.draws = String(draws);
    score.textContent = `You ${you} – AI ${ai} – draws ${draws}`;
  };
  /** @param {HTMLElement} el @param {string | null} text */
  const setText = (el, text) => {
    if (el.hidden !== (text === null)) el.hidden = text === null;
    if (text !== null && el.textContent !== text) el.textContent = text;
  };

  const render = () => {
    const h = session.human;
    const flying = h.side !== 0 && !session.replayed;
    if (moves.hidden === flying) moves.hidden = !flying;
    const can = session.canFly;
    for (const [, b] of buttons) if (b.disabled === can) b.disabled = !can;
    const st = session.status();
    const yourTurn = can && st !== null && (h.waiting || (h.mode === 'turn' && !st.deciding));
    setText(prompt, yourTurn ? PROMPTS[h.mode] : null);
    // The same moment as the status line's: the end only once the animation shows it.
    const shown = flying && st !== null ? shownOutcome(st) : 'ongoing';
    const ended = st !== null && shown !== 'ongoing';
    if (ended && pendingScore) {
      showScore(pendingScore);
      pendingScore = null;
    }
    result.dataset.outcome = ended ? shown : '';
    setText(result, ended && st ? endText(shown, /** @type {1 | 2} */ (h.side), st.time, st.kGame) : null);
  };

  /** @param {import('../advice.js').Advice | null} a */
  const showAdvice = (a) => {
    for (const k of ['state', 'maneuver', 'yours', 'tactic', 'choice', 'value', 'best']) {
      const v = a ? /** @type {Record<string, unknown>} */ (a)[k] : undefined;
      if (v === undefined) delete adviceEl.dataset[k];
      else adviceEl.dataset[k] = String(v);
    }
    setText(adviceEl, a ? adviceText(a) : null);
  };

  const offs = [
    session.on('change', render),
    session.on('cleared', () => {
      if (pendingScore) showScore(pendingScore);
      pendingScore = null;
      render();
    }),
    session.on('prompt', (/** @type {{ mode: 'turn' | 'realtime' }} */ { mode: m }) => { hint.textContent = HINTS[m]; }),
    session.on('flew', ({ action }) => { hint.textContent = `You flew ${action}.`; }),
    session.on('chosen', ({ action }) => {
      for (const [m, b] of buttons) b.classList.toggle('chosen', m === action);
    }),
    session.on('score', (s) => { pendingScore = { ...s }; }),
    advisor.on('advice', showAdvice),
    advisor.on('adviceclear', () => showAdvice(null)),
  ];
  render();
  return {
    destroy() {
      for (const off of offs) off();
      advisor.destroy();
    },
  };
}
