// @ts-check
/**
 * The evaluation chart (eval-chart.js) showing a session: the core's evaluation of the
 * position after every maneuver shown so far (the move list's), its geometry of every
 * frame shown (`frameGeometry` under the game's win set), the root values of the
 * search decisions, a cursor at the shown time (the `time` event).
 * Only what has been shown is drawn, so a replay does not give its end away; clicking
 * or dragging on the chart seeks there. The canvas carries `data-points` (frames
 * drawn), `data-values` (root values drawn), `data-evaluations` (evaluations drawn),
 * `data-leader` (0 even, 1 or 2: who leads at the shown time) and `data-limits` (the win set's range,
 * bearing and angle-off limits, m and degrees) for scripts and tests.
 */

import { byId, frameDrawer, listener } from '../../shared/dom.js';
import { frameIndexAt } from '../arena/arena.js';
import { drawEvalChart, describeEval, timeAtX, evaluationAt, leaderAt } from '../charts/eval-chart.js';
import { geometryOf as sharedGeometry, rulesShown } from '../explain.js';

/** Maneuvers the time axis of a game still on grows by. */
const AXIS_STEP = 10;

/**
 * The time axis' end (s): the whole game once it is over (or replayed), else the
 * flown time rounded up to the next ten maneuvers, so the axis does not rescale at
 * every maneuver.
 * @param {number} flown s
 * @param {boolean} over
 * @param {number} maneuver seconds of one maneuver
 * @returns {number}
 */
export function axisEnd(flown, over, maneuver) {
  if (over && flown > 0) return flown;
  const step = AXIS_STEP * (maneuver > 0 ? maneuver : 1);
  return Math.max(step, Math.ceil((flown + 1e-9) / step) * step);
}

/** The legend's entries: a swatch class and its words. */
const LEGEND = [
  ['blue', 'blue (1)'],
  ['red', 'red (2)'],
  ['label', 'range d'],
  ['label', 'bearing ψ: the other off my nose'],
  ['label dashed', 'angle-off φ: my heading off the other\'s'],
  ['limit dashed', 'win set limits (shaded, marked ▼: a side has the other in its win set)'],
];

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindEvalChart(root, session, { signal }) {
  const on = listener(signal);
  const canvas = byId(root, 'eval-chart', HTMLCanvasElement);
  const legend = byId(root, 'eval-legend');
  /** @param {string} cls @param {string} words */
  const key = (cls, words) => {
    const k = document.createElement('span');
    k.className = `key ${cls.split(' ')[0]}`;
    const swatch = document.createElement('span');
    swatch.className = `swatch ${cls.split(' ').slice(1).join(' ')}`;
    const text = document.createElement('span');
    text.textContent = words;
    k.append(swatch, text);
    return k;
  };
  const evaluationKey = key('label', session.model.description.evaluation.label);
  legend.replaceChildren(evaluationKey, ...LEGEND.map(([cls, words]) => key(cls, words)));
  const valueKey = key('label dot', 'a search\'s own root value for blue (its budget\'s view, only for a searching side)');
  legend.append(valueKey);

  let winSet = { ...session.setup.winSet };
  /** The furthest time shown since the game began. */
  let revealed = 0;
  /** @type {import('../charts/eval-chart.js').RootValue[]} */
  let values = [];
  /** @type {import('../charts/eval-chart.js').EvalLayout | null} */
  let layout = null;
  let duration = 1;
  let label = '';
  let labelled = -1;

  const stride = () => Number(session.model.description.geometryStride);
  // The same cached geometry as the readout's and the arena's (explain.js): one core
  // call per new maneuver for all of them.
  const frameGeometry = () => sharedGeometry(session.wasm, session.frames, rulesShown(session).winSet);
  const over = () => session.replayed !== null || (session.status()?.outcome ?? 'ongoing') !== 'ongoing';

  const draw = () => {
    if (canvas.closest('[hidden]')) return;
    const frames = session.frames;
    if (!frames.length) return;
    const g = frameGeometry();
    const count = frameIndexAt(frames, revealed, session.stride) + 1;
    const shownValues = values.filter((v) => v.t <= revealed + 1e-9);
    const evaluations = session.record.evaluations.filter((e) => e.t <= revealed + 1e-9);
    duration = axisEnd(session.flownTime, over(), session.maneuverSeconds);
    /** @type {import('../charts/eval-chart.js').EvalData} */
    const data = { geometry: g, stride: stride(), count, duration, winSet, values: shownValues, evaluations, cursor: session.shownTime };
    layout = drawEvalChart(canvas, data);
    canvas.dataset.points = String(count);
    canvas.dataset.values = String(shownValues.length);
    canvas.dataset.evaluations = String(evaluations.length);
    const now = evaluationAt(evaluations, session.shownTime);
    canvas.dataset.leader = now ? String(leaderAt(now.value).leader) : '0';
    const deg = (/** @type {number} */ r) => Number((r * 180 / Math.PI).toFixed(6));
    canvas.dataset.limits = [winSet.dMax, deg(winSet.bearingMax), deg(winSet.angleOffMax)].join(',');
    valueKey.hidden = shownValues.length === 0;
    // While playing, the text alternative follows once a maneuver, not every frame.
    const maneuver = Math.floor(revealed / session.maneuverSeconds);
    if (!session.isPlaying || maneuver !== labelled) {
      labelled = maneuver;
      const text = describeEval(data);
      if (text !== label) {
        label = text;
        canvas.setAttribute('aria-label', text);
      }
    }
  };
  const { schedule, stop } = frameDrawer(() => draw(), canvas);

  /** @param {PointerEvent} e */
  const seekAt = (e) => {
    if (!layout) return;
    const r = canvas.getBoundingClientRect();
    session.seek(timeAtX(layout, e.clientX - r.left, duration));
  };
  let dragging = false;
  on(canvas, 'pointerdown', (/** @type {PointerEvent} */ e) => {
    if (e.button !== 0) return;
    dragging = true;
    canvas.setPointerCapture?.(e.pointerId);
    seekAt(e);
  });
  on(canvas, 'pointermove', (/** @type {PointerEvent} */ e) => { if (dragging) seekAt(e); });
  for (const type of ['pointerup', 'pointercancel']) on(canvas, type, () => { dragging = false; });

  const offs = [
    session.on('frames', schedule),
    session.on('moves', schedule),
    // Stopped: the text alternative catches up.
    session.on('playing', schedule),
    session.on('time', ({ t }) => {
      revealed = Math.max(revealed, t);
      schedule();
    }),
    session.on('rules', ({ winSet: w }) => {
      winSet = { ...w };
      schedule();
    }),
    session.on('cleared', () => {
      revealed = session.shownTime;
      values = [];
      schedule();
    }),
    session.on('decision', ({ player, report, maneuver }) => {
      const v = report?.nash?.value;
      if (typeof v === 'number' && Number.isFinite(v)) values.push({ t: (maneuver - 1) * session.maneuverSeconds, value: v, player });
      schedule();
    }),
  ];
  schedule();
  return {
    destroy() {
      for (const off of offs) off();
      stop();
    },
  };
}
