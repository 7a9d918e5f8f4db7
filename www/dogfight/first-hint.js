// @ts-check
/**
 * The first-visit hint over the arena: what to watch, until the person dismisses it
 * or presses Play; remembered in localStorage where there is one (a sandboxed iframe,
 * or storage turned off, has none: then it shows on every visit, dismissable).
 */

import { byId } from '../shared/dom.js';

const KEY = 'smcts-dogfight.first-visit-hint';
const TEXT = 'New here? Press Play and watch: can blue get behind red? An aircraft wins when the other sits in its shaded win cone, flying away from it.';

/** localStorage, or null where reading it throws or it does not exist. */
function storage() {
  try {
    const s = globalThis.localStorage;
    s?.getItem(KEY);
    return s ?? null;
  } catch {
    return null;
  }
}

/**
 * Shows the hint at the top of the side beside the arena unless it was dismissed before.
 * @param {ParentNode} root the playground's markup
 * @param {import('./session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindFirstVisitHint(root, session) {
  const store = storage();
  let seen = false;
  try {
    seen = store?.getItem(KEY) === 'seen';
  } catch {
    seen = false;
  }
  if (seen) return { destroy() {} };
  const doc = root.ownerDocument ?? document;
  const box = doc.createElement('p');
  box.className = 'first-hint';
  box.dataset.testid = 'first-hint';
  const text = doc.createElement('span');
  text.textContent = TEXT;
  const close = doc.createElement('button');
  close.type = 'button';
  close.dataset.testid = 'first-hint-dismiss';
  close.textContent = 'Got it';
  box.append(text, close);
  // Above the move list and the panels: the arena's column keeps its room.
  byId(root, 'side').prepend(box);
  const dismiss = () => {
    box.remove();
    off();
    try {
      store?.setItem(KEY, 'seen');
    } catch {
      // Storage full or refused: the hint comes back next time, which is harmless.
    }
  };
  close.addEventListener('click', dismiss);
  const off = session.on('playing', ({ playing }) => { if (playing) dismiss(); });
  return { destroy() { off(); box.remove(); } };
}
