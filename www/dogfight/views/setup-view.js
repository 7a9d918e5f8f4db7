// @ts-check
/**
 * The setup as the page shows it: the setup form (controls.js, which shows the core's
 * refusal of a change next to its field), the one-line label under the arena, and the
 * alert box that lists what could not be used (bad parts of a setup string, a setup
 * the core refuses, an error while flying).
 */

import { renderControls } from '../setup/controls.js';
import { byId } from '../../shared/dom.js';
import { aircraftAtFrame } from '../arena/arena.js';
import { layoutOf } from '../explain.js';

const SKIPPED = 'Some of the setup could not be used (defaults kept for these):';

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindSetup(root, session) {
  const box = byId(root, 'hash-error');
  const label = byId(root, 'setup-label');
  // A change the form made is already shown by the form: updating it would be a loop.
  let fromForm = false;
  const controls = renderControls(byId(root, 'controls'), session.setup, {
    model: session.model,
    // The core's verdict before a change is taken, so that a refusal is shown next to
    // its field rather than in the alert box.
    check: (setup) => session.verdict(setup),
    // The starts the seed drew, for the typed start fields while the setup gives none.
    drawnStarts: () => (session.frames?.length ? [aircraftAtFrame(session.frames, 0, 1, layoutOf(session.wasm).frames), aircraftAtFrame(session.frames, 0, 2, layoutOf(session.wasm).frames)] : null),
    onChange: (setup) => {
      fromForm = true;
      try {
        session.setSetup(setup);
      } finally {
        fromForm = false;
      }
    },
  });

  /**
   * @param {Array<{ key: string, message: string }>} errors
   * @param {string} title
   */
  const showErrors = (errors, title) => {
    box.replaceChildren();
    if (!errors.length) {
      box.hidden = true;
      return;
    }
    const head = document.createElement('strong');
    head.textContent = title;
    const list = document.createElement('ul');
    for (const e of errors) {
      const li = document.createElement('li');
      li.textContent = e.message;
      li.dataset.key = e.key;
      list.append(li);
    }
    box.append(head, list);
    box.hidden = false;
  };

  /** What could not be used of the last setup: also shown next to its fields. */
  let skipped = [];
  const offs = [
    session.on('setupchange', ({ setup }) => {
      if (!fromForm) controls.update(setup);
      controls.showErrors(skipped);
      label.textContent = session.model.describeSetup(setup);
    }),
    session.on('cleared', () => controls.refreshStarts()),
    session.on('setuperrors', ({ errors, title }) => {
      skipped = errors;
      controls.showErrors(errors);
      showErrors(errors, title ?? SKIPPED);
    }),
    session.on('error', ({ message }) => {
      box.replaceChildren();
      const p = document.createElement('strong');
      p.textContent = `Error: ${message}`;
      box.append(p);
      box.hidden = false;
    }),
  ];
  return {
    destroy() {
      for (const off of offs) off();
      controls.destroy();
    },
  };
}
