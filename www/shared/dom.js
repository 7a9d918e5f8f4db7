// @ts-check
/** Finding the playground's elements in its markup (markup.js), typed. */

/**
 * The element `#id` inside `root`, which must be a `type` (default HTMLElement).
 * Throws when it is missing: the markup and the views are out of step.
 * @template {Element} [T=HTMLElement]
 * @param {ParentNode} root
 * @param {string} id
 * @param {{ new (): T, prototype: T }} [type]
 * @returns {T}
 */
export function byId(root, id, type) {
  const el = root.querySelector(`#${id}`);
  const want = type ?? /** @type {{ new (): T, prototype: T }} */ (/** @type {unknown} */ (HTMLElement));
  if (!(el instanceof want)) throw new Error(`the playground's markup has no ${want.name} #${id}`);
  return el;
}

/**
 * The element `[data-part="name"]` inside `root` (a panel or bar the widget shows or
 * hides), or null.
 * @param {ParentNode} root
 * @param {string} name
 * @returns {HTMLElement | null}
 */
export function partOf(root, name) {
  const el = root.querySelector(`[data-part="${name}"]`);
  return el instanceof HTMLElement ? el : null;
}

/**
 * `on(el, type, fn, opts)`: addEventListener with `signal`, so that one abort removes
 * every listener a view added.
 * @param {AbortSignal} signal
 * @returns {(el: EventTarget, type: string, fn: (ev: any) => void, opts?: AddEventListenerOptions) => void}
 */
export function listener(signal) {
  return (el, type, fn, opts) => el.addEventListener(type, fn, { ...opts, signal });
}

/**
 * The panels' element factory: `el(tag, { class, ...attributes }, text)`, text by
 * `textContent` only (so no markup is ever parsed, as the CSP wants).
 * @param {Document} doc
 * @returns {(tag: string, attrs?: Record<string, string>, text?: string | null) => any}
 */
export function elementMaker(doc) {
  return (tag, attrs = {}, text) => {
    const e = doc.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === 'class') e.className = v;
      else e.setAttribute(k, v);
    }
    if (text != null) e.textContent = text;
    return e;
  };
}

/**
 * A view drawn at most once a frame: `schedule()` asks for `draw` at the next animation
 * frame (asking again before it runs changes nothing), and `watched` changing size asks
 * too; `stop()` ends both.
 * @param {() => void} draw
 * @param {Element} watched
 * @returns {{ schedule(): void, stop(): void }}
 */
export function frameDrawer(draw, watched) {
  let raf = 0;
  const run = () => {
    raf = 0;
    draw();
  };
  const schedule = () => {
    if (!raf) raf = requestAnimationFrame(run);
  };
  const observer = typeof ResizeObserver === 'function' ? new ResizeObserver(schedule) : null;
  observer?.observe(watched);
  return {
    schedule,
    stop() {
      observer?.disconnect();
      if (raf) cancelAnimationFrame(raf);
      raf = 0;
    },
  };
}
