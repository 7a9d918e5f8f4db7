// @ts-check
/**
 * "You vs the AI": who flies and how (turn by turn or in real time), the maneuver
 * buttons, the hint that says what is expected, and the score.
 */

import { byId, listener } from './dom.js';

const MANEUVERS = /** @type {const} */ (['left', 'hold', 'right']);
const PROMPTS = {
  realtime: 'Choose within the second (hold if you do not).',
  turn: 'Your move: ← ↓ → or A S D (the AI decides without seeing yours).',
};

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('./session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindHuman(root, session, { signal }) {
  const on = listener(signal);
  const side = byId(root, 'human-side', HTMLSelectElement);
  const mode = byId(root, 'human-mode', HTMLSelectElement);
  const hint = byId(root, 'human-hint');
  const score = byId(root, 'score');
  const buttons = MANEUVERS.map((m) => /** @type {const} */ ([m, byId(root, `human-${m}`, HTMLButtonElement)]));
  on(side, 'change', () => session.setHumanSide(side.value === 'none' ? 0 : /** @type {1 | 2} */ (Number(side.value))));
  on(mode, 'change', () => session.setHumanMode(mode.value === 'realtime' ? 'realtime' : 'turn'));
  for (const [m, b] of buttons) on(b, 'click', () => session.humanInput(m));
  const offs = [
    session.on('change', () => {
      const can = session.canFly;
      for (const [, b] of buttons) b.disabled = !can;
    }),
    session.on('prompt', (/** @type {{ mode: 'turn' | 'realtime' }} */ { mode: m }) => { hint.textContent = PROMPTS[m]; }),
    session.on('flew', ({ action }) => { hint.textContent = `You flew ${action}.`; }),
    session.on('chosen', ({ action }) => {
      for (const [m, b] of buttons) b.classList.toggle('chosen', m === action);
    }),
    session.on('score', ({ you, ai, draws }) => {
      score.dataset.you = String(you);
      score.dataset.ai = String(ai);
      score.dataset.draws = String(draws);
      score.textContent = `You ${you} – AI ${ai} – draws ${draws}`;
    }),
  ];
  return { destroy() { for (const off of offs) off(); } };
}
