// @ts-check
/**
 * What a playground shows before the engine is up: its markup at once (an empty
 * arena, every control off) and a status line saying that the engine is loading, so
 * that a page on a slow link is not blank and does not jump when the engine arrives.
 * The size is the wasm response's Content-Length (the bytes on the wire, compressed
 * when the server compresses), shown once the response headers have come.
 */

import { playgroundFragment } from './markup.js';

/** The status line while loading; `bytes` the size on the wire, when known. */
export function loadingText(bytes) {
  return Number.isFinite(bytes) && bytes > 0 ? `Loading the engine (${(bytes / 1e6).toFixed(1)} MB)…` : 'Loading the engine…';
}

/**
 * Puts the playground's markup into `container`, controls disabled, status "Loading
 * the engine…". The caller replaces it with the real playground when the engine is
 * up (the same markup, so nothing moves).
 * @param {HTMLElement} container
 * @returns {{ size(bytes: number | null): void, failed(): void }}
 */
export function showLoading(container) {
  container.append(playgroundFragment(container.ownerDocument));
  for (const el of container.querySelectorAll('button, select, input')) {
    if (el instanceof HTMLButtonElement || el instanceof HTMLSelectElement || el instanceof HTMLInputElement) el.disabled = true;
  }
  const status = container.querySelector('#status');
  const say = (/** @type {string} */ text) => {
    if (status) status.textContent = text;
  };
  if (status instanceof HTMLElement) status.dataset.loading = 'true';
  say(loadingText(null));
  return {
    size(bytes) { if (status instanceof HTMLElement && status.dataset.loading) say(loadingText(bytes ?? NaN)); },
    failed() { say('The engine could not be loaded.'); },
  };
}
