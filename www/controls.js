// @ts-check
/**
 * The playground's setup form: tactics and their search options, both aircraft, the
 * rules, the seed and starts, and the paper's case presets.
 *
 * ```js
 * import { renderControls } from './controls.js';
 * const ui = renderControls(container, setup, { onChange(newSetup, errors) {} });
 * ui.update(setup);  // show a setup changed elsewhere, without calling onChange
 * ui.destroy();
 * ```
 *
 * Every field is checked by `setup.js` (the same rules as the URL hash, which mirror
 * the core). A valid change calls `onChange(newSetup, errors)` with a fresh setup
 * (`case` reset to null; a preset button gives that case) and the errors of the
 * fields that are still invalid; an invalid value is shown next to its field
 * (`aria-invalid`, a `role="alert"` message linked by `aria-describedby`) and does not
 * call `onChange`. After a valid change the form shows the new setup itself, so the
 * caller need not call `update` back.
 *
 * The DOM is built once with `createElement` and `textContent` only (no markup from
 * data, no inline styles or handlers, so a strict CSP is fine); showing and hiding
 * uses the `hidden` attribute. Style it with `controls.css` or the classes in
 * `CONTROLS_CSS_CLASSES`. Test hooks: `data-testid` = `p1-tactic`, `p2-tactic`,
 * `p1-opt-<option>` (e.g. `p1-opt-policy`, `p2-opt-time-ms`), `field-<hash key>` (e.g.
 * `field-roll1`, `field-dmax`, `field-k`, `field-seed`), `case-I` ... `case-IV`,
 * `new-seed`, `draw-from-seed`, `start-mode`.
 */

import {
  SMCTS_OPTIONS, TACTIC_KINDS, TACTIC_INFO, SETUP_FIELDS, CASES,
  cloneSetup, presetSetup, parseTactic, formatTactic, setField, fieldText, matchCase,
} from './setup.js';

/** The CSS classes the form uses, by role (all prefixed `sc-`). */
export const CONTROLS_CSS_CLASSES = Object.freeze({
  root: 'sc-form',
  cases: 'sc-cases',
  caseButton: 'sc-case',
  fieldset: 'sc-fieldset',
  aircraft: 'sc-aircraft',
  aircraft1: 'sc-aircraft-1',
  aircraft2: 'sc-aircraft-2',
  rules: 'sc-rules',
  start: 'sc-start',
  field: 'sc-field',
  checkboxField: 'sc-field-checkbox',
  label: 'sc-label',
  control: 'sc-control',
  unit: 'sc-unit',
  error: 'sc-error',
  help: 'sc-visually-hidden',
  search: 'sc-search',
  group: 'sc-group',
  button: 'sc-button',
  startMode: 'sc-start-mode',
  readonly: 'sc-readonly',
  note: 'sc-note',
});
const C = CONTROLS_CSS_CLASSES;

/** What each preset is, for its tooltip and its accessible description. */
const CASE_HELP = {
  I: "Case I: MG (blue) vs MG (red), both aircraft as in the paper's Table 1.",
  II: 'Case II: SMCTS-M (blue) vs MG (red), both aircraft as in the paper.',
  III: "Case III: SMCTS-M (blue) vs MG (red); red's roll rate halved to 22.5 deg/s.",
  IV: "Case IV: SMCTS-M (blue) vs MG (red); blue's roll rate halved to 22.5 deg/s.",
};

/** The check modes as a menu shows them. */
const CHECK_LABELS = { substep: 'after every substep', decision: 'between maneuvers (paper)' };

const FIELD_INFO = new Map(SETUP_FIELDS.map((f) => [f.key, f]));
const SMCTS = new Set(['smcts', 'smcts-g', 'smcts-m', 'smcts-eg']);
const KIND_PLAYOUT = SMCTS_OPTIONS.find((o) => o.key === 'playout').defaults;

/** Distinct ids per form, so that two forms on a page keep their labels apart. */
let formCount = 0;

/**
 * A new element with a class, attributes and text (never markup).
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {{ cls?: string, text?: string, attrs?: Record<string, unknown> }} [o]
 * @param {...(Node | string)} children
 * @returns {HTMLElementTagNameMap[K]}
 */
function h(tag, { cls, text, attrs } = {}, ...children) {
  const el = document.createElement(tag);
  if (cls) el.className = cls;
  if (text !== undefined) el.textContent = text;
  for (const [k, v] of Object.entries(attrs ?? {})) {
    if (v !== undefined && v !== null && v !== false) el.setAttribute(k, v === true ? '' : String(v));
  }
  el.append(...children);
  return el;
}

function whenHolds(when, enums) {
  return !when || Object.entries(when).every(([k, allowed]) => allowed.includes(enums[k]));
}

/** A position or angle for the read-only start display. */
function short(x, digits = 2) {
  return Number.isFinite(x) ? x.toFixed(digits).replace(/\.?0+$/, '') || '0' : String(x);
}

/** A random seed; crypto when there is one (for variety, not security). */
function randomSeed() {
  const c = globalThis.crypto;
  if (c && typeof c.getRandomValues === 'function') return c.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 2 ** 32);
}

/**
 * Builds the setup form inside `container` (which it appends to) and returns
 * `{ update(setup), destroy(), getSetup() }`.
 * @param {Element} container where the form goes
 * @param {object} setup the setup to show (see setup.js)
 * @param {{ onChange?: (setup: object, errors: Array<{key: string, value: string, message: string}>) => void }} [options]
 * @returns {{ update(setup: object): void, destroy(): void, getSetup(): object }}
 */
export function renderControls(container, setup, { onChange } = {}) {
  const idp = `sc${++formCount}`;
  const abort = new AbortController();
  const on = (el, type, fn) => el.addEventListener(type, fn, { signal: abort.signal });
  let current = cloneSetup(setup);
  /** Fields whose shown text is invalid: key -> { key, value, message }. */
  const pending = new Map();
  /** The setup's own fields (not tactics): { key, input, err }. */
  const fields = [];

  const root = h('div', { cls: C.root });

  // ---- one labelled row: label, control (+ unit), hidden help, error
  function row(key, labelText, input, { unit = '', help = '', checkbox = false } = {}) {
    const id = `${idp}-${key}`;
    input.id = id;
    const err = h('span', { cls: C.error, attrs: { id: `${id}-err`, role: 'alert' } });
    const described = [];
    const parts = [];
    const label = h('label', { cls: C.label, text: labelText, attrs: { for: id } });
    if (help) {
      parts.push(h('span', { cls: C.help, text: help, attrs: { id: `${id}-help` } }));
      described.push(`${id}-help`);
      input.title = help;
    }
    described.push(`${id}-err`);
    input.setAttribute('aria-describedby', described.join(' '));
    const control = h('span', { cls: C.control }, input);
    if (unit) control.append(h('span', { cls: C.unit, text: unit, attrs: { 'aria-hidden': 'true' } }));
    const el = checkbox
      ? h('div', { cls: `${C.field} ${C.checkboxField}` }, control, label, ...parts, err)
      : h('div', { cls: C.field }, label, control, ...parts, err);
    return { el, err };
  }

  function numberInput(testid, integer = false) {
    return h('input', {
      attrs: {
        type: 'number', step: integer ? '1' : 'any', inputmode: integer ? 'numeric' : 'decimal',
        'data-testid': testid, autocomplete: 'off',
      },
    });
  }

  function select(testid, values, labels = {}) {
    const s = h('select', { attrs: { 'data-testid': testid } });
    for (const v of values) s.append(h('option', { text: labels[v] ?? v, attrs: { value: v } }));
    return s;
  }

  function showError(key, input, err, message, value) {
    input.setAttribute('aria-invalid', 'true');
    err.textContent = message;
    pending.set(key, { key, value: String(value), message });
  }

  function clearError(key, input, err) {
    input.removeAttribute('aria-invalid');
    err.textContent = '';
    pending.delete(key);
  }

  function emit() {
    if (typeof onChange === 'function') onChange(cloneSetup(current), [...pending.values()]);
  }

  /** Takes a new valid setup: show it, then tell the caller. */
  function commit(next) {
    const prev = current;
    current = next;
    refresh(prev);
    emit();
  }

  // ---- a setup field edited through setField (aircraft, rules, seed)
  /**
   * @param {string} key
   * @param {Element} parent
   * @param {{ label?: string }} [o]
   */
  function setupField(key, parent, { label } = {}) {
    const info = FIELD_INFO.get(key);
    const input = info.type === 'enum'
      ? select(`field-${key}`, info.values, key === 'check' ? CHECK_LABELS : {})
      : numberInput(`field-${key}`, info.type === 'integer');
    if (info.type === 'integer') input.setAttribute('min', String(info.min));
    const unit = info.unit === 'maneuvers' ? '' : info.unit;
    const { el, err } = row(key, label ?? (info.unit === 'maneuvers' ? `${info.label} (maneuvers)` : info.label), input, { unit, help: info.help });
    parent.append(el);
    const f = { key, input, err };
    fields.push(f);
    on(input, 'change', () => {
      if (input.validity && input.validity.badInput) {
        showError(key, input, err, `${key} is not allowed: must be a number`, '');
        return;
      }
      const r = setField(current, key, input.value);
      if (r.error) {
        showError(key, input, err, r.error.message, input.value);
        return;
      }
      clearError(key, input, err);
      if (fieldText(r.setup, key) === fieldText(current, key)) {
        input.value = fieldText(current, key); // same value, other spelling: show ours
        return;
      }
      commit(r.setup);
    });
    return f;
  }

  // ---- case presets
  const casesId = `${idp}-cases`;
  const cases = h('div', { cls: C.cases, attrs: { role: 'group', 'aria-labelledby': casesId } },
    h('span', { cls: C.label, text: 'Paper case', attrs: { id: casesId } }));
  const caseButtons = {};
  for (const name of Object.keys(CASES)) {
    const descId = `${idp}-case-${name}-desc`;
    const b = h('button', {
      cls: C.caseButton, text: name,
      attrs: { type: 'button', 'data-testid': `case-${name}`, title: CASE_HELP[name], 'aria-describedby': descId, 'aria-pressed': 'false' },
    });
    cases.append(b, h('span', { cls: C.help, text: CASE_HELP[name], attrs: { id: descId } }));
    caseButtons[name] = b;
    on(b, 'click', () => {
      const next = presetSetup(name, current.seed);
      // A preset replaces every field, so no pending error is left standing.
      for (const f of fields) clearError(f.key, f.input, f.err);
      for (const p of [1, 2]) clearTacticErrors(p);
      commit(next);
    });
  }
  root.append(cases);

  // ---- both aircraft: tactic, search options, flight parameters
  const players = {};
  for (const p of [1, 2]) {
    const fs = h('fieldset', { cls: `${C.fieldset} ${C.aircraft} ${p === 1 ? C.aircraft1 : C.aircraft2}` },
      h('legend', { text: p === 1 ? 'Blue (1)' : 'Red (2)' }));
    const kindSel = select(`p${p}-tactic`, TACTIC_KINDS, Object.fromEntries(TACTIC_KINDS.map((k) => [k, TACTIC_INFO[k].label])));
    for (const o of kindSel.options) o.title = TACTIC_INFO[o.value].help;
    const kindRow = row(`p${p}`, 'Tactic', kindSel, { help: 'How this aircraft chooses its maneuver each second.' });
    const kindNote = h('p', { cls: C.note, attrs: { 'aria-live': 'polite' } });
    fs.append(kindRow.el, kindNote);

    const details = h('details', { cls: C.search }, h('summary', { text: 'Search options' }));
    const opts = new Map();
    let budget = null;
    for (const spec of SMCTS_OPTIONS) {
      const testid = `p${p}-opt-${spec.key}`;
      let input;
      if (spec.type === 'enum') input = select(testid, spec.values, spec.valueLabels);
      else if (spec.type === 'boolean') input = h('input', { attrs: { type: 'checkbox', 'data-testid': testid } });
      else input = numberInput(testid, spec.type === 'integer');
      const r = row(`p${p}-${spec.key}`, spec.label, input, { unit: spec.unit === 'maneuvers' ? '' : spec.unit, help: spec.help, checkbox: spec.type === 'boolean' });
      /** @type {HTMLElement} */
      let parent = details;
      if (spec.group === 'budget') {
        if (!budget) {
          budget = h('fieldset', { cls: `${C.fieldset} ${C.group}` }, h('legend', { text: 'Budget per decision' }),
            h('p', { cls: C.note, text: "All empty: the paper's M_tree = 9 nodes. Any value replaces that; values set together combine." }));
          details.append(budget);
        }
        parent = budget;
      }
      parent.append(r.el);
      opts.set(spec.key, { spec, input, row: r.el, err: r.err });
    }
    fs.append(details);
    const aircraftFields = [`v${p}`, `roll${p}`, `bank${p}`].map((k) => setupField(k, fs));
    players[p] = { fs, kindSel, kindRow, kindNote, details, opts, aircraftFields };

    on(kindSel, 'change', () => tacticChanged(p, true));
    for (const { input } of opts.values()) on(input, 'change', () => tacticChanged(p, false));
    root.append(fs);
  }

  function clearTacticErrors(p) {
    const pl = players[p];
    clearError(`p${p}`, pl.kindSel, pl.kindRow.err);
    for (const [key, c] of pl.opts) clearError(`p${p}.${key}`, c.input, c.err);
  }

  /** Reads player p's tactic controls into a tactic string; shows the first problem. */
  function tacticChanged(p, kindChanged) {
    const pl = players[p];
    const kind = pl.kindSel.value;
    /** @type {Record<string, unknown>} */
    const options = {};
    if (SMCTS.has(kind)) {
      const enums = {};
      for (const spec of SMCTS_OPTIONS) {
        const c = pl.opts.get(spec.key);
        if (spec.type === 'enum') {
          // A new kind brings its own playout (the playout select still shows the old one).
          enums[spec.key] = spec.key === 'playout' && kindChanged ? KIND_PLAYOUT[kind] : c.input.value;
        }
        if (!whenHolds(spec.when, enums)) continue;
        if (spec.type === 'enum') options[spec.key] = enums[spec.key];
        else if (spec.type === 'boolean') options[spec.key] = c.input.checked;
        else {
          if (c.input.validity && c.input.validity.badInput) {
            clearTacticErrors(p);
            showError(`p${p}.${spec.key}`, c.input, c.err, `${spec.key} is not allowed: must be a number`, '');
            return;
          }
          const v = c.input.value.trim();
          if (v !== '') options[spec.key] = v;
        }
      }
    }
    let text;
    try {
      text = formatTactic({ kind, options });
    } catch (e) {
      clearTacticErrors(p);
      const c = pl.opts.get(e.key);
      if (c && !c.row.hidden) showError(`p${p}.${e.key}`, c.input, c.err, e.message, c.input.value);
      else showError(`p${p}`, pl.kindSel, pl.kindRow.err, e.message, kind);
      return;
    }
    clearTacticErrors(p);
    const r = setField(current, `p${p}`, text);
    if (r.error) {
      showError(`p${p}`, pl.kindSel, pl.kindRow.err, r.error.message, text);
      return;
    }
    if (r.setup[`p${p}`] === current[`p${p}`]) {
      refreshPlayer(p); // e.g. a value equal to the default: show it as the default
      return;
    }
    commit(r.setup);
  }

  /** Shows player p's tactic (from `current`). */
  function refreshPlayer(p) {
    const pl = players[p];
    let parsed;
    try {
      parsed = parseTactic(current[`p${p}`]);
    } catch (e) {
      parsed = null;
      showError(`p${p}`, pl.kindSel, pl.kindRow.err, e.message, current[`p${p}`]);
    }
    const kind = parsed?.kind ?? 'mg';
    const o = parsed?.options ?? {};
    pl.kindSel.value = kind;
    pl.kindNote.textContent = TACTIC_INFO[kind].help;
    const search = SMCTS.has(kind);
    pl.details.hidden = !search;
    /** @type {Record<string, string>} */
    const enums = { policy: String(o.policy ?? 'ucb1'), playout: KIND_PLAYOUT[kind] ?? 'matrix', final: String(o.final ?? 'max') };
    const budgetSet = ['nodes', 'iterations', 'time-ms'].some((k) => o[k] !== undefined);
    for (const [key, c] of pl.opts) {
      const { spec } = c;
      c.row.hidden = !whenHolds(spec.when, enums);
      if (spec.type === 'enum') c.input.value = enums[key];
      else if (spec.type === 'boolean') c.input.checked = o[key] === true;
      else {
        c.input.value = o[key] === undefined ? '' : String(o[key]);
        let ph = spec.default;
        if (spec.defaults && enums.policy in spec.defaults) ph = spec.defaults[enums.policy];
        if (key === 'nodes') ph = budgetSet ? 'no cap' : `${spec.paperDefault} (paper)`;
        else if (ph === null) ph = 'not set';
        c.input.placeholder = String(ph);
      }
    }
  }

  // ---- rules
  const rules = h('fieldset', { cls: `${C.fieldset} ${C.rules}` }, h('legend', { text: 'Rules' }));
  for (const k of ['dmin', 'dmax', 'psi', 'phi', 'check', 'k', 'w']) setupField(k, rules);
  root.append(rules);

  // ---- seed and starts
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
  root.append(start);

  on(newSeed, 'click', () => {
    let seed = randomSeed();
    if (seed === current.seed) seed = (seed + 1) % 2 ** 32;
    const r = setField(current, 'seed', String(seed));
    clearError('seed', seedField.input, seedField.err);
    if (!r.error) commit(r.setup);
  });
  on(drawBtn, 'click', () => {
    const r = setField(current, 's1', '');
    if (!r.error) commit(r.setup);
  });

  function refreshStart() {
    const s1 = current.start1;
    const s2 = current.start2;
    const isCustom = Boolean(s1 && s2);
    mode.textContent = isCustom
      ? 'Custom starts (drag the aircraft on the canvas to move them).'
      : 'Starts drawn from the seed (drag an aircraft on the canvas to set custom starts).';
    custom.hidden = !isCustom;
    drawBtn.disabled = !isCustom;
    for (const [p, s] of /** @type {const} */ ([[1, s1], [2, s2]])) {
      readouts[p].textContent = s
        ? `x ${short(s.x)} m, y ${short(s.y)} m, heading ${short(s.heading * (180 / Math.PI), 1)}°, bank ${short(s.bank * (180 / Math.PI), 1)}°`
        : '';
    }
  }

  function refreshCases() {
    const c = matchCase(current);
    for (const [name, b] of Object.entries(caseButtons)) b.setAttribute('aria-pressed', String(c === name));
  }

  /**
   * Shows `current`; a field whose text is invalid keeps it (and its message) when the
   * setup's value of that field did not change, so typing is never thrown away.
   */
  function refresh(prev) {
    for (const f of fields) {
      const text = fieldText(current, f.key);
      if (pending.has(f.key) && prev && fieldText(prev, f.key) === text) continue;
      clearError(f.key, f.input, f.err);
      const bad = setField(current, f.key, text).error;
      // A number input refuses (and the browser warns about) text that is not a number:
      // show such a value, from a setup given by the caller, as an error instead.
      if (bad && f.input.type === 'number' && !Number.isFinite(Number(text))) {
        f.input.value = '';
        showError(f.key, f.input, f.err, bad.message, text);
      } else {
        f.input.value = text;
      }
    }
    for (const p of [1, 2]) {
      const keep = prev && prev[`p${p}`] === current[`p${p}`] && [...pending.keys()].some((k) => k === `p${p}` || k.startsWith(`p${p}.`));
      if (keep) continue;
      clearTacticErrors(p);
      refreshPlayer(p);
    }
    refreshStart();
    refreshCases();
  }

  refresh(null);
  container.append(root);

  return {
    /** Shows `setup` (changed elsewhere: a drag, a preset, the hash) without calling onChange. */
    update(next) {
      const prev = current;
      current = cloneSetup(next);
      refresh(prev);
    },
    /** Removes the form and its listeners. */
    destroy() {
      abort.abort();
      root.remove();
      pending.clear();
    },
    /** A copy of the setup the form shows. */
    getSetup() {
      return cloneSetup(current);
    },
  };
}
