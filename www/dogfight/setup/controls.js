// @ts-check
/**
 * The playground's setup form: tactics and their search options, both aircraft, the
 * rules, the seed and starts, and the paper's case presets.
 *
 * ```js
 * import { renderControls } from './controls.js';
 * const ui = renderControls(container, setup, { model, check, onChange(newSetup, errors) {} });
 * ui.update(setup);  // show a setup changed elsewhere, without calling onChange
 * ui.destroy();
 * ```
 *
 * The form is generated from the setup model (`createSetupModel` in setup.js, made
 * from the engine's description): its tactics, search options (choices, ranges,
 * defaults, units, help) and fields, so an option added to the engine shows up here
 * with no edit. A field is read and checked against its range by the model; a change
 * it accepts is then put to `check(setup)`, the core's verdict, whose refusal is shown
 * next to the field its path names. A change both accept calls `onChange(newSetup,
 * errors)` with a fresh setup (`case` reset to null; a preset button gives that case)
 * and the errors of the fields that are still invalid; an invalid value is shown next
 * to its field (`aria-invalid`, a `role="alert"` message linked by `aria-describedby`)
 * and does not call `onChange`. After a valid change the form shows the new setup
 * itself, so the caller need not call `update` back.
 *
 * The DOM is built once with `createElement` and `textContent` only (no markup from
 * data, no inline styles or handlers, so a strict CSP is fine); showing and hiding
 * uses the `hidden` attribute. Style it with `controls.css` or the classes in
 * `CONTROLS_CSS_CLASSES`. Test hooks: `data-testid` = `p1-tactic`, `p2-tactic`,
 * `p1-opt-<option>` (e.g. `p1-opt-policy`, `p2-opt-time-ms`), `field-<hash key>` (e.g.
 * `field-roll1`, `field-dmax`, `field-k`, `field-seed`), `case-I` ... `case-IV`,
 * `new-seed`, `draw-from-seed`, `start-mode`.
 */

import { cloneSetup } from './configs.js';
import { CONTROLS_CSS_CLASSES, caseHelp, h, whenHolds } from './form-kit.js';
import { startFields } from './start-fields.js';

export { CONTROLS_CSS_CLASSES } from './form-kit.js';

const C = CONTROLS_CSS_CLASSES;

/** Distinct ids per form, so that two forms on a page keep their labels apart. */
let formCount = 0;

/**
 * Builds the setup form inside `container` (which it appends to) and returns
 * `{ update(setup), showErrors(errors), destroy(), getSetup() }`.
 * @param {Element} container where the form goes
 * @param {import('./setup.js').Setup} setup the setup to show
 * @param {object} o
 * @param {import('./setup.js').SetupModel} o.model what the form shows and how it reads it
 * @param {(setup: import('./setup.js').Setup) => ({ key: string, option?: string | null, message: string } | null)} [o.check]
 *   the core's verdict on a changed setup: its refusal placed on a field (a hash key,
 *   and for a tactic the option), or null
 * @param {(setup: import('./setup.js').Setup, errors: Array<{key: string, value: string, message: string}>) => void} [o.onChange]
 * @param {() => (ReadonlyArray<{ x: number, y: number, heading: number, bank: number }> | null)} [o.drawnStarts]
 *   the starts drawn from the seed (rad), shown in the typed start fields while the setup has none
 * @returns {{ showErrors(errors: Array<{ key: string, option?: string | null, value?: string, message: string }>): void, update(setup: import('./setup.js').Setup): void, refreshStarts(): void, destroy(): void, getSetup(): import('./setup.js').Setup }}
 */
export function renderControls(container, setup, { model, check, onChange, drawnStarts }) {
  const idp = `sc${++formCount}`;
  const abort = new AbortController();
  const on = (el, type, fn) => el.addEventListener(type, fn, { signal: abort.signal });
  let current = cloneSetup(setup);
  /** Fields whose shown text is invalid: key -> { key, value, message }. */
  const pending = new Map();
  /** The keys of `pending` that hold a refusal of the core (gone at the next change). */
  const fromCore = new Set();
  /** The setup's own fields (not tactics): { key, input, err }. */
  const fields = [];
  /** The typed parts of both starts: { key (`s1.x`), player, part, input, err }. */
  const typedStarts = [];
  const fieldInfo = new Map(model.form.fields.map((f) => [f.key, f]));
  const tacticInfo = new Map(model.form.tactics.map((t) => [t.name, t]));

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

  /**
   * @param {string} testid
   * @param {ReadonlyArray<{ value: string, label: string }>} choices
   */
  function select(testid, choices) {
    const s = h('select', { attrs: { 'data-testid': testid } });
    for (const c of choices) s.append(h('option', { text: c.label, attrs: { value: c.value } }));
    return s;
  }

  function showError(key, input, err, message, value) {
    // A problem inside the collapsed Advanced part must not stay out of sight.
    if (input.closest(`.${C.advanced}`)) setAdvanced(true);
    input.setAttribute('aria-invalid', 'true');
    err.textContent = message;
    pending.set(key, { key, value: String(value), message });
  }

  function clearError(key, input, err) {
    input.removeAttribute('aria-invalid');
    err.textContent = '';
    pending.delete(key);
    fromCore.delete(key);
  }

  function emit() {
    if (typeof onChange === 'function') onChange(cloneSetup(current), [...pending.values()]);
  }

  /** The control of a pending key: a field (`roll1`), a tactic (`p1`) or an option (`p1.c`). */
  function controlOf(key) {
    const f = fields.find((x) => x.key === key) ?? typedStarts.find((x) => x.key === key);
    if (f) return f;
    // The core's refusal of a start goes next to that aircraft's first typed part.
    const st = /^s([12])$/.exec(key);
    if (st) return typedStarts.find((x) => x.player === Number(st[1])) ?? null;
    const m = /^p([12])(?:\.(.+))?$/.exec(key);
    if (!m) return null;
    const pl = players[Number(m[1])];
    if (!m[2]) return { key, input: pl.kindSel, err: pl.kindRow.err };
    const c = pl.opts.get(m[2]);
    return c && !c.row.hidden ? { key, input: c.input, err: c.err } : { key: `p${m[1]}`, input: pl.kindSel, err: pl.kindRow.err };
  }

  function clearCoreErrors() {
    for (const key of [...fromCore]) {
      const c = controlOf(key);
      if (c) clearError(key, c.input, c.err);
      else {
        pending.delete(key);
        fromCore.delete(key);
      }
    }
  }

  /**
   * Takes a new setup the model accepted, if the core accepts it too: show it, then tell
   * the caller. A refusal goes next to the field its path names (else next to
   * `edited`, the control that was changed); the setup stays as it was.
   * @param {import('./setup.js').Setup} next
   * @param {string} edited the key of the control that was changed
   * @param {string} value its text
   */
  function commit(next, edited, value) {
    const why = check?.(next) ?? null;
    clearCoreErrors();
    if (why) {
      const at = controlOf(why.option ? `${why.key}.${why.option}` : why.key) ?? controlOf(edited);
      if (at) {
        showError(at.key, at.input, at.err, why.message, at.key === edited ? value : '');
        fromCore.add(at.key);
      }
      // The edited control holds a value that was not taken: say so there too.
      const own = controlOf(edited);
      if (own && own.key !== at?.key) {
        showError(own.key, own.input, own.err, why.message, value);
        fromCore.add(own.key);
      }
      return;
    }
    const prev = current;
    current = next;
    refresh(prev);
    emit();
  }

  // ---- a setup field edited through setField (aircraft, rules, seed)
  /**
   * @param {string} key
   * @param {Element} parent
   */
  function setupField(key, parent) {
    const info = fieldInfo.get(key);
    const integer = info.type === 'integer';
    const input = info.type === 'choice'
      ? select(`field-${key}`, info.choices ?? [])
      : numberInput(`field-${key}`, integer);
    if (integer && info.shownRange) input.setAttribute('min', String(info.shownRange.min));
    // A count of maneuvers reads better in the label than as a unit after the box.
    const counted = info.unit === 'maneuvers';
    const { el, err } = row(key, counted ? `${info.label} (maneuvers)` : info.label, input, { unit: counted ? '' : info.unit, help: info.help });
    parent.append(el);
    const f = { key, input, err };
    fields.push(f);
    on(input, 'change', () => {
      if (input.validity && input.validity.badInput) {
        showError(key, input, err, `${key} is not allowed: must be a number`, '');
        return;
      }
      const r = model.setField(current, key, input.value);
      if (r.error) {
        showError(key, input, err, r.error.message, input.value);
        return;
      }
      clearError(key, input, err);
      if (model.fieldText(r.setup, key) === model.fieldText(current, key)) {
        input.value = model.fieldText(current, key); // same value, other spelling: show ours
        return;
      }
      commit(r.setup, key, input.value);
    });
    return f;
  }

  // ---- case presets
  const casesId = `${idp}-cases`;
  const cases = h('div', { cls: C.cases, attrs: { role: 'group', 'aria-labelledby': casesId } },
    h('span', { cls: C.label, text: 'Paper case', attrs: { id: casesId } }));
  const caseButtons = {};
  for (const name of model.caseNames) {
    const descId = `${idp}-case-${name}-desc`;
    const help = caseHelp(model, name);
    const b = h('button', {
      cls: C.caseButton, text: name,
      attrs: { type: 'button', 'data-testid': `case-${name}`, title: help, 'aria-describedby': descId, 'aria-pressed': 'false' },
    });
    cases.append(b, h('span', { cls: C.visuallyHidden, text: help, attrs: { id: descId } }));
    caseButtons[name] = b;
    on(b, 'click', () => {
      const next = model.presetSetup(name, current.seed);
      // A preset replaces every field, so no pending error is left standing.
      for (const f of fields) clearError(f.key, f.input, f.err);
      for (const p of [1, 2]) clearTacticErrors(p);
      commit(next, 'case', name);
    });
  }
  root.append(cases);

  // ---- Advanced: the search options and the rules, collapsed so a beginner sees few controls
  const advancedToggle = h('button', {
    cls: `${C.button} ${C.advancedToggle}`, text: 'Advanced: search options and rules',
    attrs: { type: 'button', 'aria-expanded': 'false', 'data-testid': 'advanced-toggle' },
  });
  root.append(advancedToggle);
  /** @param {boolean} open */
  function setAdvanced(open) {
    advancedToggle.setAttribute('aria-expanded', String(open));
    root.classList.toggle(C.basic, !open);
  }
  setAdvanced(false);
  on(advancedToggle, 'click', () => setAdvanced(advancedToggle.getAttribute('aria-expanded') !== 'true'));

  // ---- both aircraft: tactic, search options, flight parameters
  const players = {};
  for (const p of [1, 2]) {
    const fs = h('fieldset', { cls: `${C.fieldset} ${C.aircraft} ${p === 1 ? C.aircraft1 : C.aircraft2}` },
      h('legend', { text: p === 1 ? 'Blue (1)' : 'Red (2)' }));
    const kindSel = select(`p${p}-tactic`, model.form.tactics.map((t) => ({ value: t.name, label: t.label })));
    for (const o of kindSel.options) o.title = tacticInfo.get(o.value)?.help ?? '';
    const kindRow = row(`p${p}`, 'Tactic', kindSel, { help: 'How this aircraft chooses its maneuver each second.' });
    const kindNote = h('p', { cls: C.note, attrs: { 'aria-live': 'polite' } });
    fs.append(kindRow.el, kindNote);

    const details = h('details', { cls: `${C.search} ${C.advanced}` }, h('summary', { text: 'Search options' }));
    const opts = new Map();
    let budget = null;
    for (const o of model.form.options) {
      const testid = `p${p}-opt-${o.key}`;
      let input;
      if (o.kind === 'choice') input = select(testid, o.choices);
      else if (o.kind === 'boolean') input = h('input', { attrs: { type: 'checkbox', 'data-testid': testid } });
      else input = numberInput(testid, o.kind === 'integer');
      const r = row(`p${p}-${o.key}`, o.label, input, { unit: o.unit === 'maneuvers' ? '' : o.unit, help: o.help, checkbox: o.kind === 'boolean' });
      /** @type {HTMLElement} */
      let parent = details;
      if (o.group === 'budget') {
        if (!budget) {
          budget = h('fieldset', { cls: `${C.fieldset} ${C.group}` }, h('legend', { text: 'Budget per decision' }));
          details.append(budget);
        }
        parent = budget;
      }
      parent.append(r.el);
      opts.set(o.key, { o, input, row: r.el, err: r.err });
    }
    // Outside the advanced options: a teacher's first step to a tree worth looking at.
    const bigger = h('div', {}, ...biggerSearch(p, opts, () => tacticChanged(p, false)));
    fs.append(bigger, details);
    const aircraftFields = [`v${p}`, `roll${p}`, `bank${p}`].map((k) => setupField(k, fs));
    players[p] = { fs, kindSel, kindRow, kindNote, details, bigger, opts, aircraftFields };

    on(kindSel, 'change', () => tacticChanged(p, true));
    for (const { input } of opts.values()) on(input, 'change', () => tacticChanged(p, false));
    root.append(fs);
  }

  /**
   * A suggestion next to the paper's budget: the core's bigger-search preset
   * (`describe().presets.biggerSearch`), a search big enough for a tree deeper than the
   * root (the tree view shows it), with its note on what the paper's M_tree = 9 means.
   * The button sets the preset's budget options and clears the other budget fields.
   */
  function biggerSearch(p, opts, changed) {
    const preset = model.description.presets.biggerSearch;
    const budget = new Map(model.readTactic(preset.tactic).pairs.filter(([key]) => opts.get(key)?.o.group === 'budget'));
    const button = h('button', { cls: C.button, text: preset.label, attrs: { type: 'button', 'data-testid': `p${p}-bigger-search` } });
    on(button, 'click', () => {
      for (const [key, c] of opts) if (c.o.group === 'budget' && c.o.kind !== 'choice' && c.o.kind !== 'boolean' && key !== 'memory-mb') c.input.value = budget.get(key) ?? '';
      changed();
    });
    const note = h('p', { cls: C.note, text: preset.note, attrs: { 'data-testid': `p${p}-bigger-search-note` } });
    return [note, button];
  }

  function clearTacticErrors(p) {
    const pl = players[p];
    clearError(`p${p}`, pl.kindSel, pl.kindRow.err);
    for (const [key, c] of pl.opts) clearError(`p${p}.${key}`, c.input, c.err);
  }

  /**
   * Reads player p's tactic controls into a tactic string (options in the
   * description's order, as the core applies them); shows the first problem.
   */
  function tacticChanged(p, kindChanged) {
    const pl = players[p];
    const kind = pl.kindSel.value;
    const info = tacticInfo.get(kind);
    /** @type {Array<[string, string]>} */
    const pairs = [];
    if (info?.search) {
      /** @type {Record<string, string>} */
      const chosen = {};
      for (const o of model.form.options) {
        const c = pl.opts.get(o.key);
        if (o.kind === 'choice') {
          // A new kind brings its own playout (the playout select still shows the old one).
          chosen[o.key] = o.key === 'playout' && kindChanged && info.playout ? info.playout : c.input.value;
        }
        if (!whenHolds(o.when, chosen)) continue;
        if (o.kind === 'choice') pairs.push([o.key, chosen[o.key]]);
        else if (o.kind === 'boolean') pairs.push([o.key, String(c.input.checked)]);
        else {
          if (c.input.validity && c.input.validity.badInput) {
            clearTacticErrors(p);
            showError(`p${p}.${o.key}`, c.input, c.err, `${o.key} is not allowed: must be a number`, '');
            return;
          }
          const v = c.input.value.trim();
          if (v !== '') pairs.push([o.key, v]);
        }
      }
    }
    const text = pairs.length ? `${kind}:${pairs.map(([k, v]) => `${k}=${v}`).join(',')}` : kind;
    clearTacticErrors(p);
    const r = model.setField(current, `p${p}`, text);
    if (r.error) {
      let message = r.error.message;
      let option = null;
      try {
        model.readTactic(text);
      } catch (e) {
        // The option the core names (its path) gets the message.
        option = model.optionOf(e.path)?.key ?? null;
        message = e.message;
      }
      const c = option ? pl.opts.get(option) : null;
      if (c && !c.row.hidden) showError(`p${p}.${option}`, c.input, c.err, message, c.input.value);
      else showError(`p${p}`, pl.kindSel, pl.kindRow.err, message, kind);
      return;
    }
    if (r.setup[`p${p}`] === current[`p${p}`]) {
      refreshPlayer(p); // e.g. a value equal to the default: show it as the default
      return;
    }
    commit(r.setup, `p${p}`, text);
  }

  /** Shows player p's tactic (from `current`): set options as values, the rest as placeholders. */
  function refreshPlayer(p) {
    const pl = players[p];
    /** @type {import('./setup.js').ReadTactic | null} */
    let read = null;
    try {
      read = model.readTactic(current[`p${p}`]);
    } catch (e) {
      showError(`p${p}`, pl.kindSel, pl.kindRow.err, e.message, current[`p${p}`]);
    }
    const kind = read?.parsed.kind ?? model.defaultSetup.p2;
    const values = read?.parsed.options ?? {};
    const set = new Map(read?.pairs ?? []);
    pl.kindSel.value = kind;
    pl.kindNote.textContent = tacticInfo.get(kind)?.help ?? '';
    pl.details.hidden = !read?.parsed.search;
    pl.bigger.hidden = !read?.parsed.search;
    /** @type {Record<string, string>} */
    const chosen = {};
    for (const { o } of pl.opts.values()) {
      if (o.kind === 'choice') chosen[o.key] = String(values[o.jsKey] ?? o.default);
    }
    for (const [key, c] of pl.opts) {
      const { o } = c;
      const v = values[o.jsKey];
      c.row.hidden = !whenHolds(o.when, chosen);
      if (o.kind === 'choice') c.input.value = chosen[key];
      else if (o.kind === 'boolean') c.input.checked = (v ?? o.default) === true;
      else {
        c.input.value = set.get(key) ?? '';
        c.input.placeholder = v === null || v === undefined ? 'not set' : String(v);
      }
    }
  }

  // ---- rules
  const rules = h('fieldset', { cls: `${C.fieldset} ${C.rules} ${C.advanced}` }, h('legend', { text: 'Rules' }));
  for (const k of ['dmin', 'dmax', 'psi', 'phi', 'check', 'k', 'w']) setupField(k, rules);
  root.append(rules);

  // ---- seed and starts
  const starts = startFields({
    model, idp, on, current: () => current, drawnStarts, setupField, numberInput, row, showError, clearError, commit, pending, typedStarts,
  });
  root.append(starts.el);

  function refreshCases() {
    const c = model.matchCase(current);
    for (const [name, b] of Object.entries(caseButtons)) b.setAttribute('aria-pressed', String(c === name));
  }

  /**
   * Shows `current`; a field whose text is invalid keeps it (and its message) when the
   * setup's value of that field did not change, so typing is never thrown away.
   */
  function refresh(prev) {
    for (const f of fields) {
      const text = model.fieldText(current, f.key);
      if (pending.has(f.key) && prev && model.fieldText(prev, f.key) === text) continue;
      clearError(f.key, f.input, f.err);
      const bad = model.setField(current, f.key, text).error;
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
    starts.refresh();
    refreshCases();
  }

  refresh(null);
  container.append(root);

  return {
    /**
     * Shows problems found elsewhere (the parts of a setup string the core or the model
     * refused) next to their fields, until the next change; those of no field are left
     * to the caller.
     * @param {Array<{ key: string, option?: string | null, value?: string, message: string }>} errors
     */
    showErrors(errors) {
      clearCoreErrors();
      for (const e of errors) {
        const at = controlOf(e.option ? `${e.key}.${e.option}` : e.key);
        if (!at || pending.has(at.key)) continue;
        showError(at.key, at.input, at.err, e.message, e.value ?? '');
        fromCore.add(at.key);
      }
    },
    /** Shows `setup` (changed elsewhere: a drag, a preset, the hash) without calling onChange. */
    update(next) {
      const prev = current;
      current = cloneSetup(next);
      clearCoreErrors();
      refresh(prev);
    },
    /** Shows the drawn starts again (a new engagement drew them). */
    refreshStarts() {
      starts.refreshTyped();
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
