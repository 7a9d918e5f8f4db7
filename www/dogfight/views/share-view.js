// @ts-check
/**
 * "Copy link" and "Copy embed code": the playground's address for the current setup,
 * and the widget's embed code for it (links.js). The text goes to the clipboard and
 * also shows, selected, in a box next to the buttons: where the clipboard is refused
 * (no permission, an insecure page) the user copies it from there.
 */

import { byId, listener } from '../../shared/dom.js';
import { playgroundLink, embedCode } from '../../shared/links.js';

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindShare(root, session, { signal }) {
  const on = listener(signal);
  const box = byId(root, 'share-text', HTMLTextAreaElement);
  const note = byId(root, 'share-note');
  const show = async (/** @type {string} */ text, /** @type {string} */ what) => {
    box.hidden = false;
    box.value = text;
    box.rows = Math.min(4, text.split('\n').length + 1);
    try {
      await navigator.clipboard.writeText(text);
      note.textContent = `${what} copied.`;
    } catch {
      box.focus();
      box.select();
      note.textContent = `Copy the ${what.toLowerCase()} from the box (Ctrl+C or ⌘C).`;
    }
  };
  on(byId(root, 'copy-link'), 'click', () => show(playgroundLink(session.setupString()), 'Link'));
  on(byId(root, 'copy-embed'), 'click', () => show(embedCode(session.setupString()), 'Embed code'));
  // What the box shows is for the setup it was made for: a new setup hides it.
  const off = session.on('setupchange', () => {
    box.hidden = true;
    note.textContent = '';
  });
  return { destroy: off };
}
