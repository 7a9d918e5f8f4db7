// @ts-check
/**
 * What the playground adds to explain itself and to stay usable for everyone: the
 * arena's legend and, under `prefers-reduced-motion`, play without animation.
 */

import { fillLegend } from '../arena/legend.js';
import { applyReducedMotion } from '../../shared/motion.js';

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @returns {{ destroy(): void }}
 */
export function bindLook(root, session) {
  fillLegend(root);
  applyReducedMotion(root, session);
  return { destroy() {} };
}

/** Labels already given to widgets' landmarks on this page, with their counts. */
const used = new Map();

/**
 * Names the landmarks (sections) of one playground after `label` (a widget's own
 * label), so that several widgets on one page do not each have an "Arena" region: the
 * visible headings stay, the accessible names become "Arena (label)".
 * @param {ParentNode} root the playground's markup
 * @param {string} label
 */
export function nameLandmarks(root, label) {
  const n = (used.get(label) ?? 0) + 1;
  used.set(label, n);
  const name = n > 1 ? `${label}, ${n}` : label;
  for (const section of root.querySelectorAll('section[aria-labelledby]')) {
    const heading = root.querySelector(`#${CSS.escape(section.getAttribute('aria-labelledby') ?? '')}`);
    section.setAttribute('aria-label', `${heading?.textContent?.trim() ?? ''} (${name})`);
    section.removeAttribute('aria-labelledby');
  }
}
