// @ts-check
/**
 * The arena's input: pointers (pan, drag a start, turn its heading), two-finger pinch,
 * the wheel's zoom and the keys that move and turn a start. The handlers read and
 * change the Arena's state through its host (accessors over its private fields).
 */

import { screenToWorld, worldToScreen, zoomAt, wrapAngle } from './geometry.js';
import { HANDLE_PX, HANDLE_HIT, BODY_HIT } from './paint.js';

/** @typedef {import('./geometry.js').Start} Start */
/** @typedef {import('./geometry.js').Gesture} Gesture */
/** @typedef {import('./geometry.js').View} View */
/** @typedef {import('./geometry.js').GhostMark} GhostMark */

/**
 * @param {PointerEvent | WheelEvent} e
 * @returns {[number, number]} CSS px in the canvas
 */
function pos(host, e) {
  const r = host.canvas.getBoundingClientRect();
  return [e.clientX - r.left - host.canvas.clientLeft, e.clientY - r.top - host.canvas.clientTop];
}

/**
 * Which edit handle is under a point: the nearest of both aircraft's nose handles
 * (within HANDLE_HIT) and bodies (within BODY_HIT).
 */
/**
 * @param {number} sx
 * @param {number} sy
 * @returns {{ player: 1 | 2, part: 'heading' | 'body', d: number } | null}
 */
function hit(host, sx, sy) {
  if (!host.editable) return null;
  const start = host.startState();
  if (!start) return null;
  /** @type {{ player: 1 | 2, part: 'heading' | 'body', d: number } | null} */
  let best = null;
  start.forEach((a, k) => {
    const player = /** @type {1 | 2} */ (k + 1);
    const [bx, by] = worldToScreen(host.view, a.x, a.y);
    const hx = bx + HANDLE_PX * Math.cos(a.heading);
    const hy = by + HANDLE_PX * Math.sin(a.heading);
    const dh = Math.hypot(sx - hx, sy - hy);
    const db = Math.hypot(sx - bx, sy - by);
    // Handles win ties with bodies: they are smaller and harder to grab.
    if (dh < HANDLE_HIT && (!best || dh - 2 < best.d)) best = { player, part: 'heading', d: dh - 2 };
    if (db < BODY_HIT && (!best || db < best.d)) best = { player, part: 'body', d: db };
  });
  return best;
}

export function onPointerDown(host, e) {
  if (e.pointerType === 'mouse' && e.button !== 0) return;
  const p = pos(host, e);
  host.pointers.set(e.pointerId, p);
  try {
    host.canvas.setPointerCapture(e.pointerId);
  } catch {
    // The pointer may already be gone (or be synthetic): dragging still works while
    // it stays over the canvas.
  }
  host.canvas.focus({ preventScroll: true });
  if (host.pointers.size === 2) {
    if (host.isEditing()) finishEdit(host);
    startPinch(host);
    return;
  }
  if (host.pointers.size > 2) return;
  // No text selection or compatibility mouse events while dragging on the canvas;
  // focus (for the keyboard) is given explicitly above.
  e.preventDefault();
  const h = hit(host, p[0], p[1]);
  const starts = host.startState();
  if (h && starts) {
    const start = starts[h.player - 1];
    const [wx, wy] = screenToWorld(host.view, p[0], p[1]);
    host.autoFit = false;
    host.gesture = {
      kind: h.part === 'body' ? 'move' : 'heading',
      id: e.pointerId,
      player: h.player,
      original: { ...start },
      offset: [start.x - wx, start.y - wy],
      moved: false,
    };
    host.canvas.style.cursor = h.part === 'body' ? 'move' : 'crosshair';
  } else {
    host.gesture = { kind: 'pan', id: e.pointerId, last: p };
    host.canvas.style.cursor = 'grabbing';
  }
}

function startPinch(host) {
  const [a, b] = [...host.pointers.entries()];
  host.gesture = { kind: 'pinch', ids: [a[0], b[0]], last: [a[1], b[1]] };
}

export function onPointerMove(host, e) {
  const g = host.gesture;
  if (!host.pointers.has(e.pointerId)) {
    // Hover: show what a press would do.
    if (!g && e.pointerType === 'mouse') {
      const [sx, sy] = pos(host, e);
      const h = hit(host, sx, sy);
      host.canvas.style.cursor = h ? (h.part === 'body' ? 'move' : 'crosshair') : 'grab';
    }
    return;
  }
  const p = pos(host, e);
  host.pointers.set(e.pointerId, p);
  if (!g) return;
  if (g.kind === 'pan' && g.id === e.pointerId) {
    host.autoFit = false;
    host.view = { ...host.view, ox: host.view.ox + p[0] - g.last[0], oy: host.view.oy + p[1] - g.last[1] };
    g.last = p;
    host.requestDraw();
  } else if (g.kind === 'pinch') {
    const q = g.ids.map((id) => host.pointers.get(id));
    if (!q[0] || !q[1]) return;
    const [o0, o1] = g.last;
    const d0 = Math.hypot(o1[0] - o0[0], o1[1] - o0[1]);
    const d1 = Math.hypot(q[1][0] - q[0][0], q[1][1] - q[0][1]);
    const m0 = [(o0[0] + o1[0]) / 2, (o0[1] + o1[1]) / 2];
    const m1 = [(q[0][0] + q[1][0]) / 2, (q[0][1] + q[1][1]) / 2];
    // Zoom about the old midpoint, then move it with the fingers.
    const z = zoomAt(host.view, m0[0], m0[1], d0 > 0 && d1 > 0 ? d1 / d0 : 1);
    host.view = { ...z, ox: z.ox + m1[0] - m0[0], oy: z.oy + m1[1] - m0[1] };
    g.last = [q[0], q[1]];
    host.autoFit = false;
    host.requestDraw();
  } else if ((g.kind === 'move' || g.kind === 'heading') && g.id === e.pointerId) {
    e.preventDefault();
    const starts = host.startState();
    if (!starts) return;
    const cur = starts[g.player - 1];
    const [wx, wy] = screenToWorld(host.view, p[0], p[1]);
    let next;
    if (g.kind === 'move') {
      next = { ...cur, x: wx + g.offset[0], y: wy + g.offset[1] };
    } else {
      const [bx, by] = worldToScreen(host.view, cur.x, cur.y);
      // Too close to the centre the direction is noise.
      if (Math.hypot(p[0] - bx, p[1] - by) < 4) return;
      next = { ...cur, heading: wrapAngle(Math.atan2(wy - cur.y, wx - cur.x)) };
    }
    g.moved = true;
    host.override[g.player - 1] = next;
    host.pendingStart = { player: g.player, start: next };
    host.requestDraw();
  }
}

export function onPointerUp(host, e) {
  if (!host.pointers.has(e.pointerId)) return;
  host.pointers.delete(e.pointerId);
  if (host.canvas.hasPointerCapture?.(e.pointerId)) host.canvas.releasePointerCapture(e.pointerId);
  const g = host.gesture;
  if (!g) return;
  if ((g.kind === 'move' || g.kind === 'heading') && g.id === e.pointerId) {
    finishEdit(host);
  } else if (g.kind === 'pinch') {
    // One finger left: keep panning with it.
    const rest = [...host.pointers.entries()][0];
    host.gesture = rest ? { kind: 'pan', id: rest[0], last: rest[1] } : null;
  } else if (g.kind === 'pan' && g.id === e.pointerId) {
    host.gesture = null;
  }
  if (!host.gesture) host.canvas.style.cursor = 'grab';
}

/** Ends an edit drag: the final start is reported now, not at the next frame. */
function finishEdit(host) {
  const g = host.gesture;
  host.gesture = null;
  host.pendingStart = null;
  if (g && (g.kind === 'move' || g.kind === 'heading') && g.moved) {
    const start = host.override[g.player - 1];
    if (start) host.emit(g.player, start);
  }
  host.requestDraw();
}

export function onWheel(host, e) {
  e.preventDefault();
  const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? host.cssH : 1;
  // Trackpad pinch arrives as ctrl+wheel with small deltas: make it stronger.
  const k = e.ctrlKey ? 0.01 : 0.0015;
  const [sx, sy] = pos(host, e);
  host.view = zoomAt(host.view, sx, sy, Math.exp(-e.deltaY * unit * k));
  host.autoFit = false;
  host.requestDraw();
}

export function onKey(host, e) {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const cx = host.cssW / 2;
  const cy = host.cssH / 2;
  const panX = Math.max(20, host.cssW * 0.1);
  const panY = Math.max(20, host.cssH * 0.1);
  const v = host.view;
  switch (e.key) {
    case '+': case '=': host.view = zoomAt(v, cx, cy, 1.25); break;
    case '-': case '_': host.view = zoomAt(v, cx, cy, 1 / 1.25); break;
    case '0': e.preventDefault(); host.fit(); return;
    // An arrow moves the viewpoint that way: the picture moves the other way.
    case 'ArrowLeft': host.view = { ...v, ox: v.ox + panX }; break;
    case 'ArrowRight': host.view = { ...v, ox: v.ox - panX }; break;
    case 'ArrowUp': host.view = { ...v, oy: v.oy + panY }; break;
    case 'ArrowDown': host.view = { ...v, oy: v.oy - panY }; break;
    case 'Escape':
      const g = host.gesture;
      if (g && (g.kind === 'move' || g.kind === 'heading')) {
        // Put the aircraft back where the drag started.
        host.override[g.player - 1] = g.original;
        g.moved = true;
        finishEdit(host);
        e.preventDefault();
      }
      return;
    default: return;
  }
  e.preventDefault();
  host.autoFit = false;
  host.requestDraw();
}
