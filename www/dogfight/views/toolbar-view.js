// @ts-check
/**
 * The engagement's toolbar: play / pause, step, reset, zoom to fit, the animation
 * speed and how many workers search each decision.
 */

import { byId, listener } from '../../shared/dom.js';

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ fit: () => void, signal: AbortSignal }} o `fit` zooms the arena
 * @returns {{ destroy(): void }}
 */
export function bindToolbar(root, session, { fit, signal }) {
  const on = listener(signal);
  const play = byId(root, 'play', HTMLButtonElement);
  const speed = byId(root, 'speed', HTMLSelectElement);
  const workers = byId(root, 'search-workers', HTMLSelectElement);
  const size = session.pool.size;
  for (let n = size; n >= 1; n--) {
    const o = document.createElement('option');
    o.value = String(n);
    o.textContent = n === size ? `${n} (all)` : String(n);
    workers.append(o);
  }
  on(play, 'click', () => session.toggle());
  on(byId(root, 'step'), 'click', () => session.step());
  on(byId(root, 'reset'), 'click', () => session.reset());
  on(byId(root, 'fit'), 'click', fit);
  on(speed, 'change', () => { session.speed = Number(speed.value); });
  on(workers, 'change', () => { session.searchWorkers = Number(workers.value); });
  const offs = [
    session.on('playing', ({ playing }) => {
      play.setAttribute('aria-pressed', String(playing));
      play.textContent = playing ? 'Pause' : 'Play';
    }),
    // A speed set by a script shows in the menu when the menu has it.
    session.on('speed', ({ speed: v }) => {
      if ([...speed.options].some((o) => Number(o.value) === v)) speed.value = String(v);
    }),
  ];
  return { destroy() { for (const off of offs) off(); } };
}
