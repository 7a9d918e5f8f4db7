// @ts-check
/**
 * The arena's readout in words, outside the canvas: for each aircraft its bearing ψ,
 * angle-off φ and the range d at the shown time (the frame at or before it), and
 * whether it is in its win set there, all from the core (`frameGeometry`); the names
 * of the quantities from the core's description (`winConditions`).
 */

import { frameIndexAt } from '../arena/arena.js';
import { NAMES, decidingDecimals, geometryAt, geometryOf, layoutOf, rulesShown, withUnit } from '../explain.js';

/**
 * The readout's lines at one frame: the time, then one line per aircraft. A side in
 * its win set shows its values with the digits that keep them inside their limits (no
 * "bearing ψ 30.0°" in a 30° win set).
 * @param {NonNullable<ReturnType<typeof geometryAt>>} g
 * @param {import('../../pkg/smcts_dogfight.js').ConditionInfo[]} conditions
 * @param {import('../../pkg/smcts_dogfight.js').WinSet} winSet the limits (radians)
 * @returns {{ time: string, lines: [string, string] }}
 */
export function readoutText(g, conditions, winSet) {
  const value = (key, k) => {
    const c = conditions.find((x) => x.key === key);
    const deg = (/** @type {number} */ x) => (c?.angle ? (x * 180) / Math.PI : x);
    const raw = key === 'range' ? g.range : key === 'bearing' ? g.bearing[k] : g.angleOff[k];
    const unit = c?.angle ? '°' : 'm';
    const limits = (c?.limits ?? []).map((l) => deg(/** @type {Record<string, number>} */ (winSet)[l]));
    const [min, max] = limits.length > 1 ? limits : [null, limits[0]];
    const digits = decidingDecimals({ value: deg(raw), min, max, holds: g.inWinSet[k] && Number.isFinite(max), unit });
    return `${c?.label ?? key} ${withUnit(deg(raw), unit, digits)}`;
  };
  const line = (k) => {
    const parts = conditions.map((c) => value(c.key, k));
    // Bearing and angle-off first: they differ between the two; the range is shared.
    parts.sort((a, b) => Number(a.startsWith('range')) - Number(b.startsWith('range')));
    return `${NAMES[k]}: ${parts.join(' · ')}${g.inWinSet[k] ? ' · in its win set' : ''}`;
  };
  return { time: `t = ${g.t.toFixed(2)} s`, lines: [line(0), line(1)] };
}

/**
 * @param {HTMLElement} el the readout element (`data-testid="readout"`)
 * @param {import('../session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindReadout(el, session) {
  const doc = el.ownerDocument;
  const time = doc.createElement('p');
  time.className = 'readout-time';
  const lines = [1, 2].map((p) => {
    const line = doc.createElement('p');
    line.className = 'readout-line';
    line.dataset.player = String(p);
    return line;
  });
  el.replaceChildren(time, ...lines);
  /** @type {Float64Array | null} */
  let geometry = null;
  let shownIndex = -1;
  const refresh = () => {
    try {
      geometry = session.frames.length ? geometryOf(session.wasm, session.frames, rulesShown(session).winSet) : null;
    } catch (err) {
      geometry = null;
      session.reportError(err);
    }
    shownIndex = -1;
    render();
  };
  /** @param {number} [t] the shown time (s): the event's, else the session's */
  const render = (t = session.shownTime) => {
    if (!geometry) return;
    const index = Math.max(0, frameIndexAt(session.frames, t, session.stride));
    if (index === shownIndex) return;
    shownIndex = index;
    const layout = layoutOf(session.wasm);
    const g = geometryAt(geometry, index, layout.geometry);
    if (!g) return;
    const text = readoutText(g, layout.conditions, { ...layout.winSet, ...rulesShown(session).winSet });
    time.textContent = text.time;
    lines.forEach((line, k) => {
      line.textContent = text.lines[k];
      line.dataset.inWinSet = String(g.inWinSet[k]);
    });
  };
  const offs = [
    session.on('frames', refresh),
    session.on('time', ({ t }) => render(t)),
  ];
  refresh();
  return { destroy: () => { for (const off of offs) off(); } };
}
