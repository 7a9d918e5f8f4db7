// @ts-check
/**
 * One playground inside a container element (the page's <main>, or a widget's shadow
 * root): the markup (markup.js), a session (session.js: the engagement, the play
 * loop, studies and replays, without a DOM) and the views that render it: the arena,
 * the toolbar and status line, human play, the setup form, the insight panel and the
 * study panel. The page (app.js) and the widget (widget.js) drive the session; the
 * widget also chooses which panels show (`layout`).
 */

import { Session } from './session.js';
import { renderInsight } from './insight/insight.js';
import { bindTreeViews } from './tree/tree-view.js';
import { bindStepPanels } from './tree/step-view.js';
import { playgroundFragment } from './markup.js';
import { bindArena } from './views/arena-view.js';
import { bindStatus } from './views/status-view.js';
import { bindReadout } from './views/readout-view.js';
import { bindOutcomeCard } from './views/outcome-view.js';
import { bindAnnouncer } from './views/announce-view.js';
import { bindToolbar } from './views/toolbar-view.js';
import { bindHuman } from './views/human-view.js';
import { bindSetup } from './views/setup-view.js';
import { bindStudy } from './views/study-view.js';
import { bindTimeline } from './views/timeline-view.js';
import { bindEvalChart } from './views/eval-chart-view.js';
import { bindMoveList } from './views/move-list-view.js';
import { bindTabs } from './views/tabs-view.js';
import { bindShare } from './views/share-view.js';
import { bindKeys } from './keys.js';
import { bindLook } from './views/look-view.js';
import { bindAbout } from './views/about-view.js';
import { scrollBehavior } from '../shared/motion.js';
import { byId } from '../shared/dom.js';
import { PANELS, applyLayout } from './layout.js';

export { PANELS, applyLayout };

export class Playground {
  #abort = new AbortController();
  /** @type {Array<{ destroy(): void }>} */
  #views = [];
  #destroyed = false;

  /**
   * @param {HTMLElement} container where the playground's markup goes
   * @param {object} o
   * @param {typeof import('../pkg/smcts_dogfight.js')} o.wasm the initialised wasm module
   * @param {import('../engine/pool.js').Pool} o.pool the worker pool (may be shared)
   * @param {string} [o.setup] a setup string (the URL-hash syntax)
   * @param {Record<string, (detail: any) => void>} [o.on] session listeners, subscribed
   *   before the setup is applied (so they hear its first `setupchange`)
   * @param {EventTarget} [o.keyTarget] where keyboard shortcuts are heard
   * @param {boolean} [o.globalKeys] shortcuts without focus inside (the page: true)
   * @param {import('../shared/clock.js').Clock} [o.clock]
   */
  constructor(container, { wasm, pool, setup = '', on = {}, keyTarget, globalKeys = false, clock }) {
    this.container = container;
    container.append(playgroundFragment(container.ownerDocument));
    const session = new Session({ wasm, pool, clock });
    /** The engagement, studies and replays: the playground's API. */
    this.session = session;
    for (const [type, fn] of Object.entries(on)) session.on(type, fn);
    const signal = this.#abort.signal;
    const arenaView = bindArena(byId(container, 'arena', HTMLCanvasElement), session);
    this.arena = arenaView.arena;
    this.insight = renderInsight(byId(container, 'insight'));
    const insight = this.insight;
    const offs = [
      session.on('decision', ({ player }) => insight.update(player, session.lastDecision[player - 1])),
      session.on('cleared', () => insight.clear()),
      // The arena is kept in view beside the panels; a narrow screen, where it heads the
      // page, scrolls back up to it.
      session.on('replaystart', () => byId(container, 'arena-section').scrollIntoView({ behavior: scrollBehavior(), block: 'nearest' })),
    ];
    const announcer = bindAnnouncer({ live: byId(container, 'announcer'), description: byId(container, 'arena-desc') }, session);
    this.#views = [
      arenaView,
      { destroy: () => { for (const off of offs) off(); insight.destroy(); } },
      bindTreeViews(insight.element, session),
      bindStepPanels(byId(container, 'step-panels'), session, { say: (text) => announcer.say(text) }),
      bindSetup(container, session),
      bindToolbar(container, session, { fit: () => this.arena.fit(), signal }),
      bindStatus(byId(container, 'status'), session),
      bindReadout(byId(container, 'readout'), session),
      bindOutcomeCard(byId(container, 'outcome-card'), session),
      announcer,
      bindHuman(container, session, { signal }),
      bindStudy(container, session, { signal }),
      bindTimeline(container, session, { arena: this.arena, signal }),
      bindEvalChart(container, session, { signal }),
      bindMoveList(container, session, { signal }),
      bindLook(container, session),
      bindShare(container, session, { signal }),
      bindAbout(container, session),
    ];
    /** The tabs beside the arena: `tabs.show('study')`. */
    this.tabs = bindTabs(container, session, { signal });
    this.#views.push(this.tabs);
    bindKeys({ target: keyTarget ?? container, container, globalKeys, session, signal });
    // In-page links (#about) scroll instead of replacing the setup in the URL hash.
    container.addEventListener('click', (ev) => {
      const a = ev.target instanceof Element ? ev.target.closest('a[href^="#"]') : null;
      const id = a?.getAttribute('href')?.slice(1);
      const target = id ? container.querySelector(`#${CSS.escape(id)}`) : null;
      if (target) {
        ev.preventDefault();
        target.scrollIntoView({ behavior: scrollBehavior(), block: 'start' });
      }
    }, { signal });
    session.applySetupString(setup);
  }

  /**
   * Which panels and controls show (the widget's attributes): see applyLayout.
   * @param {import('./layout.js').Layout} layout
   */
  layout(layout) {
    applyLayout(this.container, layout);
  }

  /** Stops everything this playground runs and frees what it holds. */
  destroy() {
    if (this.#destroyed) return;
    this.#destroyed = true;
    this.session.destroy();
    this.#abort.abort();
    for (const v of this.#views) v.destroy();
    this.container.replaceChildren();
  }
}
