// @ts-check
// The widget's Goofspiel mode (<smcts-dogfight mode="goofspiel" cards="5"
// p2="smcts:policy=rm,iterations=5000">): the student plays player 1's cards against
// the search, which answers in a worker of the shared pool; after each turn the worker
// gives the exact value of the position and the solved (Nash) strategy of the turn
// just played (goofspiel.js holds the match and the words). The core reads the
// attributes (`goofspielWidget`: the game, its size limit, the search and its budget).

import { GoofspielMatch, describeValue, describeResult, describeTrick, cardOf, signed } from './goofspiel.js';

let widgets = 0;

/**
 * @param {string} tag
 * @param {Record<string, string>} [attrs]
 * @param {string} [text]
 */
function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export class GoofspielWidget {
  /**
   * @param {HTMLElement} container
   * @param {{ wasm: typeof import('../pkg/smcts_dogfight.js'), pool: import('../engine/pool.js').Pool, host: HTMLElement }} o
   */
  constructor(container, { wasm, pool, host }) {
    this.pool = pool;
    this.group = `goofspiel${++widgets}`;
    this.ids = `gs${widgets}`;
    /** Tricks already shown under "the last turn". */
    this.shownTricks = 0;
    this.box = el('section', { class: 'gs-panel', 'aria-labelledby': `${this.ids}-title` });
    container.replaceChildren(this.box);
    /** Cards per player, as the core read the attribute. */
    this.cards = 0;
    try {
      // The core checks the seed: a bad one is named, not replaced by another.
      const given = (host.getAttribute('seed') ?? '').trim();
      const seed = wasm.checkSeed(given === '' ? 1 : Number(given));
      // The core reads the game and the search from the attributes, and refuses what the
      // widget cannot play (too many cards, a tactic the game mode has not, a budget
      // too long for a turn), naming the attribute.
      const game = wasm.goofspielWidget({ cards: host.getAttribute('cards'), returns: host.getAttribute('returns'), p2: host.getAttribute('p2') });
      this.cards = game.cards;
      this.game = new GoofspielMatch({
        spec: game.spec,
        tactic: game.tactic,
        seed,
        ask: (req) => pool.run({ type: 'game', ...req }, { group: this.group, urgent: true }),
      });
    } catch (err) {
      this.game = null;
      this.#fail(`The Goofspiel mode could not start: ${/** @type {any} */ (err)?.message ?? err}`);
      return;
    }
    this.#build();
    void this.#start();
  }

  /** @param {string} text */
  #fail(text) {
    this.box.append(el('p', { class: 'banner error', role: 'alert' }, text));
  }

  /** A new match, dealt in a worker; a search still on its way is cancelled. */
  async #start() {
    const game = this.game;
    if (!game) return;
    this.pool.cancel(this.group);
    // What the last match's searches grew is given back (a worker that grew large
    // is replaced once idle).
    this.pool.reclaim([this.group]).catch(() => {});
    /** @type {HTMLElement} */ (this.status).textContent = 'Dealing the cards…';
    /** @type {HTMLElement} */ (this.hand).replaceChildren();
    try {
      this.#show(await game.start());
    } catch (err) {
      if (/** @type {any} */ (err)?.cancelled || !this.game) return;
      /** @type {HTMLElement} */ (this.status).textContent = `The game could not start: ${/** @type {any} */ (err)?.message ?? err}`;
    }
  }

  #build() {
    const ids = this.ids;
    const n = this.cards ?? 0;
    this.title = el('h3', { id: `${ids}-title`, class: 'gs-title' }, `Goofspiel(${n}) against the search`);
    const rules = el('p', { class: 'gs-rules' }, `You and the computer each hold the cards 1 to ${n}. Each turn a point card is turned up; you both pick a card at once, the higher card takes the point card's value, equal cards discard it. Cards are used once. The last cards are played by themselves.`);
    this.point = el('p', { class: 'gs-point', 'data-testid': 'goofspiel-point' });
    this.score = el('p', { class: 'gs-score', 'data-testid': 'goofspiel-score' });
    this.theirs = el('p', { class: 'gs-theirs', 'data-testid': 'goofspiel-computer-hand' });
    const handLabel = el('p', { class: 'gs-label', id: `${ids}-hand` }, 'Your hand: pick a card to play');
    this.hand = el('div', { class: 'gs-hand', role: 'group', 'aria-labelledby': `${ids}-hand` });
    this.status = el('p', { class: 'gs-status', 'data-testid': 'goofspiel-status', 'aria-live': 'polite' });
    this.last = el('ul', { class: 'gs-last', 'data-testid': 'goofspiel-last', 'aria-label': 'The last turn' });
    const valueLabel = el('p', { class: 'gs-label' }, 'Exact value of the position (from the solver)');
    this.value = el('p', { class: 'gs-value', 'data-testid': 'goofspiel-value' });
    this.nashTitle = el('p', { class: 'gs-label', id: `${ids}-nash` });
    this.nash = el('ul', { class: 'gs-nash', 'data-testid': 'goofspiel-nash', 'aria-labelledby': `${ids}-nash` });
    this.result = el('p', { class: 'gs-result', 'data-testid': 'goofspiel-result' });
    this.again = /** @type {HTMLButtonElement} */ (el('button', { type: 'button', class: 'gs-new', 'data-testid': 'goofspiel-new' }, 'New game'));
    // Also while the computer searches: that search is cancelled.
    this.again.addEventListener('click', async () => {
      if (!this.game) return;
      await this.#start();
      this.hand?.querySelector('button')?.focus();
    });
    const table = el('div', { class: 'gs-table' });
    table.append(this.point, this.score, this.theirs);
    const exact = el('div', { class: 'gs-exact' });
    exact.append(valueLabel, this.value, this.nashTitle, this.nash);
    this.box.append(this.title, rules, table, handLabel, this.hand, this.status, this.last, exact, this.result, this.again);
  }

  /** @param {import('./goofspiel.js').View} v */
  #show(v) {
    const s = v.state;
    const pos = s.position;
    if (!pos || !this.point) return;
    const hands = pos.hands;
    this.point.textContent = pos.pointCard == null ? 'No point card left.' : `Point card up: ${pos.pointCard}${pos.pointCardsLater.length ? ` (then ${pos.pointCardsLater.join(', ')})` : ''}`;
    /** @type {HTMLElement} */ (this.score).textContent = `Points: you ${s.points[0]}, computer ${s.points[1]}`;
    /** @type {HTMLElement} */ (this.score).dataset.p1 = String(s.points[0]);
    /** @type {HTMLElement} */ (this.score).dataset.p2 = String(s.points[1]);
    /** @type {HTMLElement} */ (this.theirs).textContent = `The computer's cards left: ${hands[1].length ? hands[1].join(', ') : 'none'}`;
    const hand = /** @type {HTMLElement} */ (this.hand);
    hand.replaceChildren(...s.actions[0].map((a) => {
      const card = cardOf(a.name);
      const b = /** @type {HTMLButtonElement} */ (el('button', { type: 'button', class: 'gs-card', 'data-testid': 'goofspiel-card', 'data-card': String(card), 'aria-label': `Play card ${card}` }, String(card)));
      b.addEventListener('click', () => void this.#play(card));
      return b;
    }));
    if (s.terminal) hand.append(el('span', { class: 'gs-empty' }, 'No cards left.'));
    const value = /** @type {HTMLElement} */ (this.value);
    value.dataset.value = String(v.value);
    value.dataset.turn = String(s.turn);
    const left = (pos.pointCard ?? 0) + pos.pointCardsLater.reduce((a, b) => a + b, 0);
    value.textContent = `${signed(v.value, 3)}: ${describeValue(v.value, v.pointDifference, s.terminal, [s.points[0], s.points[1]], left)}`;
    const last = /** @type {HTMLElement} */ (this.last);
    // The tricks of the turn just played: one, or two with the forced last cards.
    const before = s.tricks.length >= this.shownTricks ? this.shownTricks : 0;
    last.replaceChildren(...s.tricks.slice(before).map((t) => el('li', {}, describeTrick(t))));
    this.shownTricks = s.tricks.length;
    const nash = /** @type {HTMLElement} */ (this.nash);
    /** @type {HTMLElement} */ (this.nashTitle).textContent = v.lastNash ? 'What the solved (Nash) strategy would have played on that turn' : 'After your first card: what the solved (Nash) strategy would have played';
    nash.replaceChildren(...(v.lastNash ?? []).map(({ card, p }) => {
      const li = el('li', { class: 'gs-bar-row', 'data-card': String(card), 'data-p': String(p) });
      const mine = v.lastCards?.[0] === card;
      li.append(
        el('span', { class: 'gs-bar-card' }, `card ${card}${mine ? ' (yours)' : ''}`),
        el('span', { class: 'gs-bar', 'aria-hidden': 'true' }),
        el('span', { class: 'gs-bar-p' }, `${Math.round(p * 100)}%`),
      );
      /** @type {HTMLElement} */ (li.children[1]).style.setProperty('--p', String(p));
      if (mine) li.classList.add('gs-mine');
      return li;
    }));
    /** @type {HTMLElement} */ (this.result).textContent = s.terminal ? describeResult(/** @type {[number, number]} */ (s.points)) : '';
    /** @type {HTMLElement} */ (this.status).textContent = s.terminal ? 'Game over.' : s.turn === 0 ? 'Your move: pick a card.' : 'Your move.';
  }

  /** @param {number} card */
  async #play(card) {
    const game = this.game;
    if (!game || game.busy) return;
    for (const b of /** @type {HTMLElement} */ (this.hand).querySelectorAll('button')) b.disabled = true;
    /** @type {HTMLElement} */ (this.status).textContent = `You play ${card}. The computer is searching…`;
    try {
      const v = await game.play(card);
      if (!this.game) return;
      this.#show(v);
      const next = /** @type {HTMLElement} */ (this.hand).querySelector('button');
      (next ?? this.again)?.focus();
    } catch (err) {
      if (/** @type {any} */ (err)?.cancelled || !this.game) return;
      /** @type {HTMLElement} */ (this.status).textContent = `The turn failed: ${/** @type {any} */ (err)?.message ?? err}`;
      for (const b of /** @type {HTMLElement} */ (this.hand).querySelectorAll('button')) b.disabled = false;
    }
  }

  destroy() {
    this.pool.cancel(this.group);
    this.pool.reclaim([this.group]).catch(() => {});
    this.game?.destroy();
    this.game = null;
  }
}
