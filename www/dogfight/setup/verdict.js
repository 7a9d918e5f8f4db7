// @ts-check
/**
 * The core's verdict on a whole setup, as everything that will use it asks: both
 * tactics, the engagement and a study of it. Nothing is judged here; the core says.
 */

import { toEngagementConfig, toStudyConfig } from './configs.js';

/**
 * The core's refusal of `setup` (`path` the field in JS spelling, `p1.time-ms` for a
 * tactic's option; `message` naming it), or null when the core takes it.
 * @param {typeof import('../../pkg/smcts_dogfight.js')} wasm
 * @param {import('./configs.js').Setup} setup
 * @returns {{ path: string, message: string } | null}
 */
export function coreRefusal(wasm, setup) {
  try {
    for (const p of /** @type {const} */ (['p1', 'p2'])) {
      try {
        wasm.checkTactic(setup[p]);
      } catch (e) {
        const inner = String(e?.path ?? '');
        return { path: inner && inner !== 'tactic' ? `${p}.${inner}` : p, message: `${p}: ${e?.message ?? e}` };
      }
    }
    new wasm.Engagement(toEngagementConfig(setup)).free();
    wasm.checkStudy(toStudyConfig(setup, 1));
    return null;
  } catch (e) {
    return { path: String(e?.path ?? ''), message: String(e?.message ?? e) };
  }
}
