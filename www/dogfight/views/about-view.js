// @ts-check
/**
 * The numbers of the "How it works" panel, from the core's description: the paper's
 * aircraft (speed, roll rate, bank limit, one maneuver a period), its win set, the game
 * length, the playouts' horizon and the integration substep. The markup holds only
 * `<span data-fact="...">` places for them.
 */

/** Radians as whole-ish degrees ("45", "22.5"). */
const degrees = (/** @type {number} */ rad) => String(Number(((rad * 180) / Math.PI).toPrecision(6)));
/** A number as people read it ("0.05", "2.5"). */
const num = (/** @type {number} */ x) => String(Number(x.toPrecision(6)));

/**
 * Each fact's text by its `data-fact` key.
 * @param {import('../../pkg/smcts_dogfight.js').Description} d
 * @returns {Record<string, string>}
 */
export function aboutFacts(d) {
  const a = d.presets.aircraft;
  const w = d.presets.rules.winSet;
  const maneuver = a.dt * a.substeps;
  return {
    speed: `${num(a.speed)} m/s`,
    maneuver: maneuver === 1 ? 'second' : `${num(maneuver)} s`,
    rollRate: `${degrees(a.rollRate)}°/s`,
    bankMax: `${degrees(a.bankMax)}°`,
    dMin: `${num(Number(w.dMin))} m`,
    dMax: `${num(Number(w.dMax))} m`,
    bearingMax: `${degrees(Number(w.bearingMax))}°`,
    angleOffMax: `${degrees(Number(w.angleOffMax))}°`,
    kGame: String(d.presets.kGame),
    playout: `${num(Number(d.presets.smctsM.discount.horizon) * maneuver)} s`,
    substep: `${num(a.dt)} s`,
    closing: `${num(2 * a.speed)} m/s`,
    evaluation: d.evaluation.label,
    swing: num(d.evaluation.swing),
  };
}

/**
 * Fills the panel's facts in `root` from the session's core.
 * @param {ParentNode} root
 * @param {{ model: { description: import('../../pkg/smcts_dogfight.js').Description } }} session
 * @returns {{ destroy(): void }}
 */
export function bindAbout(root, session) {
  const facts = aboutFacts(session.model.description);
  for (const el of root.querySelectorAll('[data-fact]')) {
    const key = el.getAttribute('data-fact') ?? '';
    if (Object.hasOwn(facts, key)) el.textContent = facts[key];
  }
  return { destroy() {} };
}
