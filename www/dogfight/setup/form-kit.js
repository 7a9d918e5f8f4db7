// @ts-check
/**
 * What the setup form's parts share, no state: its CSS classes, the element factory
 * (text and attributes, never markup), the `when` test of a search option, number
 * and angle text, and a paper case in words (from the description).
 */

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
  help: 'sc-help',
  visuallyHidden: 'sc-visually-hidden',
  advanced: 'sc-advanced',
  advancedToggle: 'sc-advanced-toggle',
  basic: 'sc-basic',
  typedStart: 'sc-typed-start',
  search: 'sc-search',
  group: 'sc-group',
  button: 'sc-button',
  startMode: 'sc-start-mode',
  readonly: 'sc-readonly',
  note: 'sc-note',
});
const C = CONTROLS_CSS_CLASSES;

/**
 * A new element with a class, attributes and text (never markup).
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {{ cls?: string, text?: string, attrs?: Record<string, unknown> }} [o]
 * @param {...(Node | string)} children
 * @returns {HTMLElementTagNameMap[K]}
 */
export function h(tag, { cls, text, attrs } = {}, ...children) {
  const el = document.createElement(tag);
  if (cls) el.className = cls;
  if (text !== undefined) el.textContent = text;
  for (const [k, v] of Object.entries(attrs ?? {})) {
    if (v !== undefined && v !== null && v !== false) el.setAttribute(k, v === true ? '' : String(v));
  }
  el.append(...children);
  return el;
}

export function whenHolds(when, enums) {
  return !when || Object.entries(when).every(([k, allowed]) => allowed.includes(enums[k]));
}

/** A position or angle for the read-only start display. */
export function short(x, digits = 2) {
  return Number.isFinite(x) ? x.toFixed(digits).replace(/\.?0+$/, '') || '0' : String(x);
}

/** An angle (rad) in degrees for a description, as people read it. */
export const degrees = (rad) => String(Number((rad * (180 / Math.PI)).toPrecision(6)));

/**
 * What a paper case is, for its button's tooltip: its tactics, both aircraft's roll
 * rates and what the paper found, all from the description.
 * @param {import('./setup.js').SetupModel} model
 * @param {string} name
 */
export function caseHelp(model, name) {
  const c = model.description.cases.find((x) => x.name === name);
  if (!c) return `Case ${name}`;
  const m = caseMatchup(model, c);
  return `Case ${name}: ${m.tactics}; ${m.roll}. The paper: ${c.finding}.`;
}

/**
 * A paper case's tactics and roll rates in words, from the description.
 * @param {import('./setup.js').SetupModel} model
 * @param {import('../../pkg/smcts_dogfight.js').CaseInfo} c
 * @returns {{ tactics: string, roll: string }}
 */
export function caseMatchup(model, c) {
  const label = (/** @type {string} */ t) => model.form.tactics.find((x) => x.name === t)?.label ?? t;
  const [a1, a2] = c.aircraft;
  return {
    tactics: `${label(c.tactics[0])} (blue) vs ${label(c.tactics[1])} (red)`,
    roll: `roll rates ${degrees(a1.rollRate)} and ${degrees(a2.rollRate)} deg/s`,
  };
}
