// @ts-check
/**
 * The move list beside the arena, like a chess site's: one row per maneuver with its
 * time, blue's and red's maneuver, the core's evaluation after it and its key moments
 * (a win cone entered or left, a swing of the evaluation, the win). Clicking a row, or
 * Enter or Space on it, seeks the timeline to the end of that maneuver; the row of the
 * shown time is highlighted (`aria-current`) and kept in view while the game plays.
 * Only the rows that show are in the DOM (a game may have 100,000 maneuvers); each
 * carries `data-testid="move-row"`, `data-k` and `data-time` (s, its end). As with the
 * chart, a replay's rows appear as the animation reaches them.
 */

import { byId, frameDrawer, listener } from '../../shared/dom.js';
import { formatValue } from '../../shared/format.js';
import { rowAt, visibleRows, markLabel } from '../moves.js';
import { leaderAt } from '../charts/eval-chart.js';

/** One row's height, px (the CSS gives `.move-row` this height). */
const ROW = 30;

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindMoveList(root, session, { signal }) {
  const on = listener(signal);
  const box = byId(root, 'move-list');
  const list = byId(root, 'move-rows');
  const empty = byId(root, 'move-empty');
  const doc = box.ownerDocument;
  /** The furthest time shown since the rows began (no spoilers in a replay). */
  let revealed = 0;
  let current = -1;
  /** The key of what was drawn: rows, window, current. */
  let drawn = '';
  /** The row last scrolled into view. */
  let followed = -1;

  const revealedCount = () => {
    const rows = session.record.rows;
    if (!session.replayed) return rows.length;
    const i = rowAt(rows, revealed + 1e-9);
    return i + 1;
  };

  /** @param {import('../moves.js').MoveRow} r @param {number} i */
  const rowElement = (r, i) => {
    const li = doc.createElement('li');
    li.className = 'move-row';
    li.dataset.testid = 'move-row';
    li.dataset.k = String(r.k);
    li.dataset.time = String(r.end);
    li.dataset.index = String(i);
    li.dataset.ownKeys = '';
    li.tabIndex = i === Math.max(0, current) ? 0 : -1;
    li.style.top = `${i * ROW}px`;
    const lead = leaderAt(r.evaluation);
    const cells = [
      ['move-k', `${r.k}.`],
      ['move-time', `${formatValue(r.end, 1)} s`],
      ['move-m move-blue', r.maneuvers[0]],
      ['move-m move-red', r.maneuvers[1]],
      [`move-eval lead-${lead.leader}`, formatValue(r.evaluation, 3)],
    ];
    for (const [cls, text] of cells) {
      const span = doc.createElement('span');
      span.className = cls;
      span.textContent = text;
      li.append(span);
    }
    const marks = doc.createElement('span');
    marks.className = 'move-marks';
    for (const m of r.marks) {
      const b = doc.createElement('span');
      b.className = `mark mark-${m.kind} mark-p${m.player}`;
      b.textContent = markLabel(m, r.change, session.model.description.evaluation.swing);
      b.title = m.text;
      marks.append(b);
    }
    li.append(marks);
    const words = r.marks.map((m) => m.text).join('; ');
    li.setAttribute('aria-label', `Maneuver ${r.k}, to ${formatValue(r.end, 1)} s: blue ${r.maneuvers[0]}, red ${r.maneuvers[1]}; evaluation ${formatValue(r.evaluation, 3)}, ${lead.text}${words ? `; ${words}` : ''}`);
    if (i === current) li.setAttribute('aria-current', 'true');
    return li;
  };

  const draw = () => {
    if (box.closest('[hidden]')) return;
    const count = revealedCount();
    // The list's height first: scrolling to the current row is bounded by it.
    list.style.height = `${count * ROW}px`;
    current = Math.min(rowAt(session.record.rows, session.shownTime), count - 1);
    const [from, to] = visibleRows(count, box.scrollTop, box.clientHeight || 240, ROW);
    if (current !== followed) {
      followed = current;
      follow();
      return draw();
    }
    const key = `${session.record.rows.length}:${count}:${from}:${to}:${current}`;
    if (key === drawn) return;
    drawn = key;
    const focused = doc.activeElement instanceof HTMLElement && list.contains(doc.activeElement) ? Number(doc.activeElement.dataset.index) : -1;
    const rows = [];
    for (let i = from; i < to; i++) rows.push(rowElement(session.record.rows[i], i));
    list.replaceChildren(...rows);
    empty.hidden = count > 0;
    box.dataset.rows = String(count);
    if (focused >= 0) /** @type {HTMLElement | null} */ (list.querySelector(`[data-index="${focused}"]`))?.focus({ preventScroll: true });
  };
  const { schedule, stop } = frameDrawer(() => draw(), box);
  /** Keeps the current row in view without moving the page. */
  const follow = () => {
    if (current < 0) return;
    const top = current * ROW;
    if (top < box.scrollTop) box.scrollTop = top;
    else if (top + ROW > box.scrollTop + box.clientHeight) box.scrollTop = top + ROW - box.clientHeight;
  };

  /** @param {Element | null} target */
  const seekTo = (target) => {
    const li = target?.closest('.move-row');
    if (!(li instanceof HTMLElement)) return;
    session.seek(Number(li.dataset.time));
  };
  on(list, 'click', (/** @type {MouseEvent} */ e) => seekTo(/** @type {Element} */ (e.target)));
  on(list, 'keydown', (/** @type {KeyboardEvent} */ e) => {
    const li = /** @type {HTMLElement} */ (e.target);
    if (!li.classList?.contains('move-row')) return;
    const i = Number(li.dataset.index);
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      e.stopPropagation();
      seekTo(li);
      return;
    }
    const next = e.key === 'ArrowDown' ? i + 1 : e.key === 'ArrowUp' ? i - 1 : e.key === 'Home' ? 0 : e.key === 'End' ? revealedCount() - 1 : null;
    if (next === null) return;
    e.preventDefault();
    e.stopPropagation();
    const k = Math.max(0, Math.min(revealedCount() - 1, next));
    box.scrollTop = Math.max(0, Math.min(box.scrollTop, k * ROW), k * ROW + ROW - box.clientHeight);
    draw();
    const target = /** @type {HTMLElement | null} */ (list.querySelector(`[data-index="${k}"]`));
    if (target) {
      for (const r of list.querySelectorAll('.move-row')) /** @type {HTMLElement} */ (r).tabIndex = -1;
      target.tabIndex = 0;
      target.focus({ preventScroll: true });
    }
  });
  on(box, 'scroll', schedule);

  const offs = [
    session.on('moves', ({ added }) => {
      if (added < 0) {
        revealed = session.shownTime;
        box.scrollTop = 0;
      }
      drawn = '';
      schedule();
    }),
    session.on('time', ({ t }) => {
      revealed = Math.max(revealed, t);
      schedule();
    }),
    session.on('cleared', () => {
      revealed = session.shownTime;
      drawn = '';
      schedule();
    }),
  ];
  schedule();
  return { destroy: () => [stop, ...offs].forEach((f) => f()) };
}
