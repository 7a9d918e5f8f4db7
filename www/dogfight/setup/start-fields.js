// @ts-check
/**
 * The setup form's Start fieldset: the seed with "New seed", whether the starts are
 * drawn or custom (with "Draw from seed"), and the typed starts (the keyboard's way to
 * do what a drag in the arena does). It reads and commits through the form's own
 * helpers, so a typed start is checked by the model and then by the core like any
 * other field.
 */

import { cloneSetup } from './configs.js';
import { CONTROLS_CSS_CLASSES as C, h, short } from './form-kit.js';

/**
 * @typedef {object} FormParts what the form lends its Start fieldset
 * @property {import('./setup.js').SetupModel} model
 * @property {string} idp the form's id prefix
 * @property {(el: EventTarget, type: string, fn: (ev: any) => void) => void} on
 * @property {() => import('./setup.js').Setup} current the setup the form shows
 * @property {(() => (ReadonlyArray<{ x: number, y: number, heading: number, bank: number }> | null)) | undefined} drawnStarts
 * @property {(key: string, parent: Element) => { key: string, input: any, err: HTMLElement }} setupField
 * @property {(testid: string, integer?: boolean) => HTMLInputElement} numberInput
 * @property {(key: string, label: string, input: HTMLElement, o?: { unit?: string, help?: string }) => { el: HTMLElement, err: HTMLElement }} row
 * @property {(key: string, input: HTMLElement, err: HTMLElement, message: string, value: string) => void} showError
 * @property {(key: string, input: HTMLElement, err: HTMLElement) => void} clearError
 * @property {(next: import('./setup.js').Setup, edited: string, value: string) => void} commit
 * @property {Map<string, unknown>} pending the keys whose shown text is invalid
 * @property {Array<{ key: string, player: 1 | 2, part: string, input: HTMLInputElement, err: HTMLElement }>} typedStarts
 *   filled here: the form places the core's refusals of a start on them
 */

/** The decimals a typed start shows: 1 mm, 0.01 deg. @param {string} part */
const decimalsOf = (part) => (part === 'heading' ? 2 : 3);

/**
 * The characters of the longest value a typed start field shows: its range's largest
 * magnitude (an angle in degrees) with a sign and its decimals.
 * @param {{ key: string, angle: boolean, range: { min: number, max: number } }} q
 */
export function longestText(q) {
  const scale = q.angle ? 180 / Math.PI : 1;
  const most = Math.max(Math.abs(q.range.min), Math.abs(q.range.max)) * scale;
  const d = decimalsOf(q.key);
  return Number(q.range.min < 0) + String(Math.trunc(most)).length + (d > 0 ? 1 + d : 0);
}

/**
 * Builds the Start fieldset; `refresh()` shows the form's current setup in it,
 * `refreshTyped()` only the typed starts (a new engagement drew new starts).
 * @param {FormParts} o
 * @returns {{ el: HTMLElement, refresh(): void, refreshTyped(): void }}
 */
export function startFields({ model, idp, on, current, drawnStarts, setupField, numberInput, row, showError, clearError, commit, pending, typedStarts }) {
  const start = h('fieldset', { cls: `${C.fieldset} ${C.start}` }, h('legend', { text: 'Start' }));
  const seedField = setupField('seed', start);
  const newSeed = h('button', { cls: C.button, text: 'New seed', attrs: { type: 'button', 'data-testid': 'new-seed' } });
  seedField.input.closest(`.${C.control}`)?.append(newSeed);
  const mode = h('p', { cls: C.startMode, attrs: { 'data-testid': 'start-mode', 'aria-live': 'polite' } });
  const readouts = {};
  const custom = h('div', { cls: C.readonly });
  for (const p of [1, 2]) {
    const id = `${idp}-start${p}`;
    const out = h('output', { attrs: { id, 'data-testid': `start${p}` } });
    custom.append(h('div', { cls: C.field }, h('label', { cls: C.label, text: p === 1 ? 'Blue start' : 'Red start', attrs: { for: id } }), out));
    readouts[p] = out;
  }
  const drawBtn = h('button', { cls: C.button, text: 'Draw from seed', attrs: { type: 'button', 'data-testid': 'draw-from-seed' } });
  custom.append(drawBtn);
  start.append(mode, custom);

  // Typed starts (the keyboard's way to do what a drag does): x, y and heading per
  // aircraft, with the description's labels, units and help; the bank is kept.
  const parts = (model.description.start ?? []).filter((q) => q.key !== 'bank');
  const typed = h('div', { cls: C.typedStart });
  // Every box is as wide as the longest value its field takes, as it is shown (the
  // stylesheet reads --start-ch): a narrow box cut "-95.123" to "-95.".
  typed.style.setProperty('--start-ch', String(Math.max(...parts.map((q) => longestText(q)))));
  for (const p of /** @type {const} */ ([1, 2])) {
    const fs = h('fieldset', { cls: `${C.fieldset} ${p === 1 ? C.aircraft1 : C.aircraft2}` },
      h('legend', { text: p === 1 ? 'Blue start' : 'Red start' }));
    for (const q of parts) {
      const key = `s${p}.${q.key}`;
      const input = numberInput(`start${p}-${q.key}`);
      const unit = q.angle ? 'deg' : q.unit;
      const r = row(key, q.label, input, { unit, help: q.help });
      fs.append(r.el);
      const t = { key, player: p, part: q.key, input, err: r.err };
      typedStarts.push(t);
      on(input, 'change', () => startTyped(t));
    }
    typed.append(fs);
  }
  start.append(typed);

  /** Both starts (rad): the setup's, else the drawn ones; null when there are none yet. */
  function startsNow() {
    const drawn = drawnStarts?.() ?? null;
    const pick = (p) => current()[`start${p}`] ?? drawn?.[p - 1] ?? null;
    const both = [pick(1), pick(2)];
    return both[0] && both[1] ? both.map((a) => ({ x: a.x, y: a.y, heading: a.heading, bank: a.bank })) : null;
  }

  /**
   * A typed part of a start: both starts become custom (the other one where it is),
   * read by the model and then put to the core, as any other field.
   * @param {{ key: string, player: 1 | 2, part: string, input: HTMLInputElement, err: HTMLElement }} t
   */
  function startTyped(t) {
    for (const x of typedStarts.filter((y) => y.player === t.player)) clearError(x.key, x.input, x.err);
    if (t.input.validity?.badInput || t.input.value.trim() === '') {
      showError(t.key, t.input, t.err, `${t.key} is not allowed: must be a number`, t.input.value);
      return;
    }
    const now = startsNow();
    if (!now) return;
    // Both starts become custom, the other one exactly where it is (as a drag does);
    // the typed one is read by the model from its text, as a link's would be.
    const base = cloneSetup(current());
    base.start1 = now[0];
    base.start2 = now[1];
    const own = model.fieldText(base, `s${t.player}`).split(',');
    own[{ x: 0, y: 1, heading: 2 }[t.part]] = t.input.value.trim();
    const r = model.setField(base, `s${t.player}`, own.join(','));
    if (r.error) {
      showError(t.key, t.input, t.err, r.error.message, t.input.value);
      return;
    }
    commit(r.setup, t.key, t.input.value);
  }

  on(newSeed, 'click', () => {
    let seed = model.randomSeed();
    // A fresh seed should look fresh: one more draw on the (rare) same value.
    if (seed === current().seed) seed = model.randomSeed();
    const r = model.setField(current(), 'seed', String(seed));
    clearError('seed', seedField.input, seedField.err);
    if (!r.error) commit(r.setup, 'seed', String(seed));
  });
  on(drawBtn, 'click', () => {
    const r = model.setField(current(), 's1', '');
    if (!r.error) commit(r.setup, 's1', '');
  });

  function refreshStart() {
    refreshTypedStarts();
    const s1 = current().start1;
    const s2 = current().start2;
    const isCustom = Boolean(s1 && s2);
    mode.textContent = isCustom
      ? 'Custom starts (drag the aircraft on the canvas, or type below, to move them).'
      : 'Starts drawn from the seed (drag an aircraft on the canvas, or type a start below, to set custom starts).';
    custom.hidden = !isCustom;
    drawBtn.disabled = !isCustom;
    for (const [p, s] of /** @type {const} */ ([[1, s1], [2, s2]])) {
      readouts[p].textContent = s
        ? `x ${short(s.x)} m, y ${short(s.y)} m, heading ${short(s.heading * (180 / Math.PI), 1)}°, bank ${short(s.bank * (180 / Math.PI), 1)}°`
        : '';
    }
  }

  /** The typed starts show the setup's starts, else the drawn ones (1 mm, 0.01 deg). */
  function refreshTypedStarts() {
    const now = startsNow();
    for (const t of typedStarts) {
      if (pending.has(t.key)) continue;
      const a = now?.[t.player - 1];
      const v = a ? (t.part === 'heading' ? a.heading * (180 / Math.PI) : a[t.part]) : NaN;
      t.input.value = Number.isFinite(v) ? String(Number(v.toFixed(decimalsOf(t.part)))) : '';
    }
  }

  return { el: start, refresh: refreshStart, refreshTyped: refreshTypedStarts };
}
