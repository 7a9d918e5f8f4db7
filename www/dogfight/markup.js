// @ts-check
// The playground's markup, shared by the page (index.html) and the widget
// (widget.js): one static template, no data in it (everything dynamic is set through
// textContent and attributes by playground.js and the views), so it is safe to parse.
// What the core knows (the paper's cases, a study's default size and the page's
// limit, the numbers of "How it works") is not written here: the views fill it in
// from the core's description.

/** The static markup of one playground (ids are unique within its root). */
export const PLAYGROUND_HTML = `
<div role="alert" class="banner error" data-testid="hash-error" id="hash-error" hidden></div>
<div class="layout">
  <section class="stage" id="arena-section" data-part="arena" aria-labelledby="arena-title">
    <h2 id="arena-title" class="visually-hidden">Arena</h2>
    <div class="board-top">
    <div class="toolbar" data-part="toolbar" role="toolbar" aria-label="Engagement">
      <button type="button" id="play" data-testid="play" aria-pressed="false" title="Play / pause (space)">Play</button>
      <button type="button" id="step" data-testid="step" title="One maneuver of both aircraft (n)">Step</button>
      <button type="button" id="reset" data-testid="reset" title="Back to the start (r)">Reset</button>
      <label class="inline"><span class="tool-label">Speed</span>
        <select id="speed" data-testid="speed">
          <option value="0.5">0.5×</option>
          <option value="1" selected>1×</option>
          <option value="2">2×</option>
          <option value="4">4×</option>
          <option value="16">16×</option>
        </select>
      </label>
      <label class="inline" title="Workers that search each decision in parallel (root-parallel search, statistics merged)"><span class="tool-label">Search workers</span>
        <select id="search-workers" data-testid="search-workers"></select>
      </label>
      <button type="button" id="fit" title="Zoom to fit (0)">Fit</button>
      <span class="status" id="status" data-testid="status" data-outcome="ongoing" data-maneuvers="0">loading…</span>
    </div>
    <div class="arena-wrap">
      <canvas id="arena" data-testid="arena" tabindex="0" aria-describedby="arena-desc" aria-label="The arena: blue is aircraft 1, red is aircraft 2. Drag an aircraft or its nose handle to set the start while the engagement is at its start."></canvas>
    </div>
    <p class="visually-hidden" id="arena-desc" data-testid="arena-desc"></p>
    <div class="visually-hidden" id="announcer" data-testid="announcer" aria-live="polite"></div>
    <div class="timeline" data-part="timeline">
      <label for="timeline">Time</label>
      <input type="range" id="timeline" data-testid="timeline" min="0" max="0" step="any" value="0" aria-describedby="timeline-keys">
      <span class="timeline-time" id="timeline-time" data-testid="timeline-time" aria-hidden="true">0.0 s</span>
      <label class="inline">Trail
        <select id="trail" data-testid="trail">
          <option value="10">last 10 s</option>
          <option value="all" selected>all</option>
        </select>
      </label>
      <span class="visually-hidden" id="timeline-keys">Arrow keys: one maneuver back or on; Play goes on from the time shown.</span>
    </div>
    </div>
    <div class="readout" id="readout" data-testid="readout"></div>
    <figure class="eval" data-part="eval">
      <canvas id="eval-chart" data-testid="eval-chart" role="img" aria-label="Range, bearing and angle-off over time"></canvas>
      <figcaption class="eval-legend" id="eval-legend"></figcaption>
    </figure>
    <p class="setup-label" id="setup-label" aria-live="polite"></p>
    <details class="legends">
      <summary>What the arena and the chart show</summary>
      <div class="legend" id="arena-legend" data-testid="arena-legend" role="group" aria-label="What the arena shows"></div>
    </details>
  </section>

  <div class="side" id="side">
    <div class="outcome-card" id="outcome-card" data-testid="outcome-card" hidden></div>
    <section class="moves" data-part="moves" aria-labelledby="moves-title">
      <h2 id="moves-title">Moves</h2>
      <div class="move-list" id="move-list" data-testid="move-list">
        <p class="hint move-empty" id="move-empty">No maneuver flown yet: press Play or Step.</p>
        <ol class="move-rows" id="move-rows" aria-labelledby="moves-title"></ol>
      </div>
    </section>
    <div class="panel-tabs" role="tablist" aria-label="Panels" id="panel-tabs">
      <button type="button" role="tab" id="ptab-setup" data-panel-tab="setup" data-testid="panel-tab-setup" aria-controls="ppanel-setup" aria-selected="true">Setup</button>
      <button type="button" role="tab" id="ptab-insight" data-panel-tab="insight" data-testid="panel-tab-insight" aria-controls="ppanel-insight" aria-selected="false" tabindex="-1">Insight</button>
      <button type="button" role="tab" id="ptab-step" data-panel-tab="step" data-testid="panel-tab-step" aria-controls="ppanel-step" aria-selected="false" tabindex="-1">Step</button>
      <button type="button" role="tab" id="ptab-study" data-panel-tab="study" data-testid="panel-tab-study" aria-controls="ppanel-study" aria-selected="false" tabindex="-1">Study</button>
      <button type="button" role="tab" id="ptab-play" data-panel-tab="play" data-testid="panel-tab-play" aria-controls="ppanel-play" aria-selected="false" tabindex="-1">Play</button>
    </div>
    <div class="tab-panel" role="tabpanel" id="ppanel-setup" aria-labelledby="ptab-setup" data-tab-panel="setup">

  <section class="panel setup-panel" data-part="setup" aria-labelledby="setup-title">
    <h2 id="setup-title">Setup</h2>
    <div id="controls"></div>
    <p class="hint">The whole setup is in the page address: copy the link to share it.</p>
    <div class="share" data-part="share">
      <button type="button" id="copy-link" data-testid="copy-link">Copy link</button>
      <button type="button" id="copy-embed" data-testid="copy-embed" title="The &lt;smcts-dogfight&gt; tag of this setup, with its script tag, for a course page">Copy embed code</button>
      <span class="hint" id="share-note" data-testid="share-note" aria-live="polite"></span>
      <textarea id="share-text" data-testid="share-text" readonly hidden aria-label="The link or embed code to copy" spellcheck="false"></textarea>
    </div>
  </section>

  </div>
    <div class="tab-panel" role="tabpanel" id="ppanel-insight" aria-labelledby="ptab-insight" data-tab-panel="insight" hidden>
  <section class="panel insight-panel" data-part="insight" aria-labelledby="insight-title">
    <h2 id="insight-title">Search insight: the last decision</h2>
    <div id="insight"></div>
  </section>

  </div>
    <div class="tab-panel" role="tabpanel" id="ppanel-step" aria-labelledby="ptab-step" data-tab-panel="step" hidden>
  <section class="panel step-panel" data-part="step" aria-labelledby="step-title">
    <h2 id="step-title">One iteration at a time</h2>
    <p class="hint">Run a searching side's search yourself from the position shown, one iteration per click, and watch the four phases of the paper's Algorithm 1: selection, expansion, the playout (its ghost track flies in the arena) and the backup.</p>
    <div class="step-sides" id="step-panels"></div>
  </section>
    </div>
    <div class="tab-panel" role="tabpanel" id="ppanel-study" aria-labelledby="ptab-study" data-tab-panel="study" hidden>
  <section class="panel study-panel" data-part="study" aria-labelledby="study-title">
    <h2 id="study-title">Monte Carlo study</h2>
    <p class="hint">Many games from random starts (each start is played twice, the second time with the aircraft swapped), spread over the worker pool: the paper's Figures 2–3.</p>
    <div class="study-form">
      <label class="inline">Setup
        <select id="study-case" data-testid="study-case"></select>
      </label>
      <label class="inline">Games <input id="study-games" data-testid="study-games" type="number" min="1" step="1" inputmode="numeric"></label>
      <label class="inline">Seed <input id="study-seed" data-testid="study-seed" type="number" min="0" step="1" value="1" inputmode="numeric"></label>
      <button type="button" id="study-run" data-testid="study-run">Run study</button>
      <button type="button" id="study-cancel" data-testid="study-cancel" disabled>Cancel</button>
    </div>
    <div class="study-progress">
      <progress id="study-progress" data-testid="study-progress" value="0" max="100" aria-label="Study progress"></progress>
      <span id="study-eta" aria-live="polite"></span>
    </div>
    <div class="study-confirm" id="study-confirm" data-testid="study-confirm" role="group" aria-labelledby="study-confirm-text" hidden>
      <p id="study-confirm-text" data-testid="study-confirm-text" aria-live="polite"></p>
      <p class="hint" id="study-confirm-note"></p>
      <button type="button" id="study-confirm-run" data-testid="study-confirm-run">Run it</button>
      <button type="button" id="study-confirm-cancel" data-testid="study-confirm-cancel">Cancel</button>
    </div>
    <p class="error-text" id="study-error" role="alert" hidden></p>
    <div id="study-result" data-testid="study-result" hidden>
      <h3 class="study-result-title" id="study-result-title" data-testid="study-result-title" tabindex="-1"></h3>
      <canvas id="study-chart" class="chart" role="img" aria-label="Win, loss and draw shares with 95% intervals"></canvas>
      <ol class="study-findings" id="study-findings" data-testid="study-findings" aria-label="What the paper reports, under each study's bars"></ol>
      <div class="table-scroll" id="study-cases-box" hidden>
        <table class="summary cases" id="study-cases" data-testid="study-cases">
          <caption>The four cases side by side (shares with Wilson 95% intervals)</caption>
          <thead><tr><th scope="col">Case</th><th scope="col">tactics and roll rates</th><th scope="col">games</th><th scope="col">blue (1) wins</th><th scope="col">red (2) wins</th><th scope="col">draws</th></tr></thead>
          <tbody></tbody>
        </table>
      </div>
      <table class="summary" id="study-summary">
        <caption>Outcomes (Wilson 95% intervals)</caption>
        <thead><tr><th scope="col">outcome</th><th scope="col">games</th><th scope="col">share</th><th scope="col">95% interval</th><th scope="col">mean time to win</th></tr></thead>
        <tbody></tbody>
      </table>
      <div class="study-paper" id="study-paper" data-testid="study-paper" hidden></div>
      <div class="exports">
        <button type="button" id="export-json" data-testid="export-json">Export JSON</button>
        <button type="button" id="export-csv" data-testid="export-csv">Export CSV</button>
        <button type="button" id="export-png" data-testid="export-png">Chart as PNG</button>
      </div>
      <details class="games-list" id="study-games-list" data-testid="study-games-list">
        <summary>Every game<span id="study-games-which"></span> (click one, or press Enter on it, to replay it in the arena)</summary>
        <label class="inline games-case" id="study-games-case-box" hidden>Games of
          <select id="study-games-case" data-testid="study-games-case"></select>
        </label>
        <nav class="games-pager" id="study-pager" data-testid="study-pager" aria-label="Pages of games" hidden>
          <button type="button" id="study-page-first" data-testid="study-page-first" aria-label="First page">«</button>
          <button type="button" id="study-page-prev" data-testid="study-page-prev" aria-label="Previous page">‹ Previous</button>
          <span id="study-page" data-testid="study-page" aria-live="polite"></span>
          <button type="button" id="study-page-next" data-testid="study-page-next" aria-label="Next page">Next ›</button>
          <button type="button" id="study-page-last" data-testid="study-page-last" aria-label="Last page">»</button>
          <label class="inline">Game <input id="study-goto" data-testid="study-goto" type="number" min="0" step="1" inputmode="numeric"></label>
        </nav>
        <table class="games" id="study-games-table">
          <caption>Games of the study</caption>
          <thead><tr><th scope="col">game</th><th scope="col">start</th><th scope="col">swapped</th><th scope="col">outcome</th><th scope="col">win time</th><th scope="col">maneuvers</th></tr></thead>
          <tbody></tbody>
        </table>
      </details>
    </div>
  </section>

  </div>
    <div class="tab-panel" role="tabpanel" id="ppanel-play" aria-labelledby="ptab-play" data-tab-panel="play" hidden>
    <section class="panel human" data-part="human" aria-labelledby="human-title">
      <div class="human-row">
        <h2 id="human-title">You vs the AI</h2>
        <label class="inline">Fly
          <select id="human-side" data-testid="human-side">
            <option value="none" selected>nobody (watch)</option>
            <option value="1">blue (1)</option>
            <option value="2">red (2)</option>
          </select>
        </label>
        <label class="inline">Timing
          <select id="human-mode" data-testid="human-mode">
            <option value="turn" selected>turn by turn</option>
            <option value="realtime">real time (1 maneuver / s)</option>
          </select>
        </label>
        <span class="score" id="score" data-testid="score" data-you="0" data-ai="0" data-draws="0">You 0 – AI 0 – draws 0</span>
      </div>
      <div class="human-moves" id="human-moves" hidden>
        <div class="human-buttons" role="group" aria-label="Your maneuver">
          <button type="button" id="human-left" data-testid="human-left" aria-keyshortcuts="ArrowLeft a" disabled>◀ Left <kbd>A</kbd></button>
          <button type="button" id="human-hold" data-testid="human-hold" aria-keyshortcuts="ArrowDown s" disabled>Hold <kbd>S</kbd></button>
          <button type="button" id="human-right" data-testid="human-right" aria-keyshortcuts="ArrowRight d" disabled>Right ▶ <kbd>D</kbd></button>
        </div>
        <p class="human-prompt" id="human-prompt" data-testid="human-prompt" hidden></p>
        <p class="human-result" id="human-result" data-testid="human-result" hidden></p>
        <p class="human-advice" id="human-advice" data-testid="human-advice" aria-live="polite" hidden></p>
      </div>
      <p class="hint" id="human-hint">Pick a side to fly it with ← ↓ → or A S D. Both choices are committed at the same time: the AI decides without seeing yours.</p>
    </section>
    </div>
  </div>

  <section class="panel about" id="about" data-part="about" aria-labelledby="about-title">
    <h2 id="about-title">How it works</h2>
    <p>This is the game of Srivastava &amp; Surana, <cite>Monte Carlo Tree Search Based Tactical Maneuvering</cite>. Two aircraft fly at a constant <span data-fact="speed"></span> in a plane.
      Every <span data-fact="maneuver"></span> each one picks a <strong>maneuver</strong>: roll <em>left</em>, <em>hold</em> the bank, or roll <em>right</em> (<span data-fact="rollRate"></span>, up to <span data-fact="bankMax"></span> of bank; §4, Algorithm 2).
      Both choose <strong>at the same time</strong>, without seeing the other's choice: a simultaneous-move game.</p>
    <p>An aircraft <strong>wins</strong> when the other is in its <em>win set</em> (§4, Table 1): between <span data-fact="dMin"></span> and <span data-fact="dMax"></span> away, within <span data-fact="bearingMax"></span> of its nose (the <em>bearing</em> ψ),
      and flying away from it (the <em>angle-off</em> φ under <span data-fact="angleOffMax"></span>): behind the other's tail, pointing at it. The shaded sectors in the arena are the win cones. After <span data-fact="kGame"></span> maneuvers with no win the game is a draw.</p>
    <p><strong>MG</strong> (§3) looks one maneuver ahead: it scores the 3 × 3 joint maneuvers with a shaped reward (range and angles, Eqs. 8–9), solves that matrix game and plays its mixed Nash strategy.
      <strong>SMCTS</strong> (§5, Algorithm 1) grows a tree whose children are joint maneuvers; each aircraft keeps its own statistics per maneuver (decoupled UCT) and picks by UCB1; leaves are scored by <em>playouts</em> of <span data-fact="playout"></span> (random, greedy or MG moves: SMCTS-M uses MG).
      The Insight tab shows those statistics, the root's 3 × 3 value matrix with its Nash strategy and the principal line (ghost tracks in the arena);
      the Step tab runs a searching side's search one iteration at a time, phase by phase (selection, expansion, playout, backup).</p>
    <p>The <strong>evaluation</strong> on top of the chart says who leads, the same way at every maneuver whoever flies (<span data-fact="evaluation"></span>); above the middle line blue leads, below it red.
      The move list beside the arena has a row per maneuver with that evaluation and its key moments (an aircraft entering or leaving the other's win cone, the evaluation moving by more than <span data-fact="swing"></span>, the win); click a row to see the position after it.</p>
    <p>The paper's <strong>Cases I–IV</strong> (§6, Table 3) compare MG against itself and SMCTS-M against MG, with equal or unequal roll rates; the Study tab reproduces them.
      Wins are checked after every <span data-fact="substep"></span> substep by default (the aircraft close at up to <span data-fact="closing"></span> and could otherwise fly through the win set between two checks); the paper's check between maneuvers is an option.
      Every modelling choice is argued in <a href="https://github.com/smcts-dogfight/smcts-dogfight/blob/main/docs/model.md">docs/model.md</a>, the reproduced cases in <a href="https://github.com/smcts-dogfight/smcts-dogfight/blob/main/docs/results.md">docs/results.md</a>.</p>
    <p class="hint">Keys: space play/pause, n step, r reset, 0 fit; when flying: ← ↓ → or A S D. Frame: x north to the right, y east downwards, so a right turn looks right.</p>
  </section>
</div>
`;

/** A fresh copy of the playground's markup as a DocumentFragment. */
export function playgroundFragment(doc = document) {
  const t = doc.createElement('template');
  t.innerHTML = PLAYGROUND_HTML;
  return t.content;
}
