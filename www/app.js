// The playground: wires the setup (URL hash), the arena, the worker pool, the insight
// panel, the study view and human play. Every decision and every study game runs in
// the workers (pool.js); the main thread only steps the engagement (cheap physics),
// draws and merges the workers' root statistics.

import init, * as wasm from './pkg/smcts_dogfight.js';
import { Pool, Cancelled, mixSeed } from './pool.js';
import { Arena } from './arena.js';
import { decodeHash, encodeHash, toEngagementConfig, toStudyConfig, cloneSetup, describeSetup, DEFAULT_SETUP } from './setup.js';
import { renderControls } from './controls.js';
import { renderInsight } from './insight.js';
import { drawOutcomeBars, canvasToPNG, downloadBlob } from './charts.js';

const $ = (id) => document.getElementById(id);
const MANEUVERS = ['left', 'hold', 'right'];
const CLAIMS = {
  I: 'The paper (Table 3, Fig. 2): similar win rates for both aircraft.',
  II: 'The paper: aircraft 2\'s wins mostly become draws; aircraft 1 wins slightly less than in Case I.',
  III: 'The paper: aircraft 1 wins about 70 %.',
  IV: 'The paper: aircraft 1 turns most of its losses into draws despite the slower roll.',
};

const app = {
  setup: cloneSetup(DEFAULT_SETUP),
  hashErrors: [],
  engagement: null,
  config: null,
  frames: new Float64Array(0),
  moves: [],
  token: 0, // bumps on every reset: work for an older engagement is dropped
  playing: false,
  cycle: null, // the decision cycle in flight
  shownT: 0,
  speed: 1,
  lastDecision: [null, null],
  human: { side: 0, mode: 'turn', pending: null, choice: null, deadline: null },
  score: { you: 0, ai: 0, draws: 0 },
  replay: null,
  study: null,
  lastStudy: null,
  searchWorkers: undefined,
};

let pool;
let arena;
let controls;
let insight;

// ---------------------------------------------------------------- setup and hash

function showErrors(errors) {
  const box = $('hash-error');
  box.replaceChildren();
  if (!errors.length) {
    box.hidden = true;
    return;
  }
  const head = document.createElement('strong');
  head.textContent = 'Some of the setup could not be used (defaults kept for these):';
  const list = document.createElement('ul');
  for (const e of errors) {
    const li = document.createElement('li');
    li.textContent = e.message;
    li.dataset.key = e.key;
    list.append(li);
  }
  box.append(head, list);
  box.hidden = false;
}

/** Checks the tactics with the core too (the page's own checks come first). */
function coreErrors(setup) {
  const errors = [];
  for (const p of ['p1', 'p2']) {
    try {
      wasm.checkTactic(setup[p]);
    } catch (e) {
      errors.push({ key: p, value: setup[p], message: `${p}: ${e.message}` });
      setup[p] = DEFAULT_SETUP[p];
    }
  }
  try {
    new wasm.Engagement(toEngagementConfig(setup)).free();
  } catch (e) {
    errors.push({ key: 'setup', value: '', message: e.message });
  }
  return errors;
}

function applyHash() {
  const { setup, errors } = decodeHash(location.hash);
  const more = coreErrors(setup);
  app.hashErrors = [...errors, ...more];
  if (more.some((e) => e.key === 'setup')) {
    app.setup = cloneSetup(DEFAULT_SETUP);
  } else {
    app.setup = setup;
  }
  showErrors(app.hashErrors);
  controls?.update(app.setup);
  writeHash();
  newEngagement();
}

function writeHash() {
  const h = encodeHash(app.setup);
  const url = `${location.pathname}${location.search}${h ? `#${h}` : ''}`;
  if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
  $('setup-label').textContent = describeSetup(app.setup);
}

function setSetup(setup) {
  const errors = coreErrors(setup);
  if (errors.length) {
    showErrors(errors);
    return;
  }
  app.setup = setup;
  app.hashErrors = [];
  showErrors([]);
  writeHash();
  newEngagement();
}

// ---------------------------------------------------------------- the engagement

function newEngagement() {
  app.token += 1;
  pool?.cancel('game');
  app.cycle = null;
  app.replay = null;
  app.engagement?.free();
  app.config = toEngagementConfig(app.setup);
  app.engagement = new wasm.Engagement(app.config);
  app.frames = app.engagement.snapshot();
  app.moves = [];
  app.shownT = 0;
  app.lastDecision = [null, null];
  insight?.clear();
  app.human.pending = null;
  arena.setRules(app.setup.winSet);
  arena.setFrames(app.frames);
  arena.setGhosts([]);
  arena.setTime(0);
  arena.setHighlight(null);
  arena.setEditable(true);
  arena.fit();
  updateStatus();
  updateHumanButtons();
}

function appendFrames(chunk) {
  const all = new Float64Array(app.frames.length + chunk.length);
  all.set(app.frames);
  all.set(chunk, app.frames.length);
  app.frames = all;
  arena.setFrames(all);
}

function outcomeText(outcome, time) {
  switch (outcome) {
    case 'win1': return `Blue wins at ${time.toFixed(2)} s`;
    case 'win2': return `Red wins at ${time.toFixed(2)} s`;
    case 'draw': return `Draw: no win in ${app.setup.kGame} maneuvers`;
    default: return null;
  }
}

function updateStatus() {
  const el = $('status');
  if (app.replay) {
    el.dataset.outcome = app.replay.outcome;
    el.dataset.maneuvers = String(app.replay.maneuvers);
    el.textContent = `replay of study game ${app.replay.index} · t = ${app.shownT.toFixed(1)} s · ${app.replay.text}`;
    return;
  }
  const s = app.engagement.state();
  el.dataset.outcome = s.outcome;
  el.dataset.maneuvers = String(s.maneuvers);
  const shownAll = app.shownT >= s.time - 1e-9;
  const what = s.outcome === 'ongoing' ? (app.cycle ? 'deciding…' : 'ongoing') : (shownAll ? outcomeText(s.outcome, s.time) : 'ongoing');
  el.textContent = `t = ${Math.min(app.shownT, s.time).toFixed(1)} s · ${s.maneuvers} maneuvers · ${what}`;
}

function request(player) {
  return {
    config: app.config,
    moves: app.moves,
    player,
    tactic: app.setup[`p${player}`],
    seed: mixSeed(app.setup.seed, app.moves.length, player),
    workers: app.searchWorkers,
  };
}

/** One decision of both sides, then the step. Resolves false when nothing moved. */
function cycle() {
  if (app.cycle) return app.cycle;
  if (app.replay || app.engagement.outcome() !== 'ongoing') return Promise.resolve(false);
  const token = app.token;
  arena.setEditable(false);
  const run = (async () => {
    const choices = [1, 2].map((p) => (p === app.human.side ? humanChoice(token) : pool.decide(request(p), { group: 'game' }).then((d) => ({ ...d, tactic: app.setup[`p${p}`] }))));
    let d1;
    let d2;
    try {
      [d1, d2] = await Promise.all(choices);
    } catch (err) {
      if (err instanceof Cancelled || token !== app.token) return false;
      throw err;
    }
    if (token !== app.token) return false;
    const ghosts = [];
    for (const d of [d1, d2]) {
      const line = d.report?.principalLine;
      if (line && line.length) ghosts.push(app.engagement.preview(line));
    }
    app.engagement.step(d1.action, d2.action);
    app.moves = [...app.moves, [d1.action, d2.action]];
    appendFrames(app.engagement.snapshot());
    arena.setGhosts(ghosts);
    app.lastDecision = [d1, d2];
    if (app.speed >= 1000) app.shownT = app.engagement.state().time;
    for (const [p, d] of [[1, d1], [2, d2]]) insight.update(p, d);
    const outcome = app.engagement.outcome();
    if (outcome !== 'ongoing') finishGame(outcome);
    return true;
  })();
  app.cycle = run;
  run.finally(() => {
    if (app.cycle === run) app.cycle = null;
    updateStatus();
    updateHumanButtons();
  }).catch(() => {});
  updateStatus();
  return run;
}

function finishGame(outcome) {
  const side = app.human.side;
  if (!side) return;
  if (outcome === 'draw') app.score.draws += 1;
  else if (outcome === `win${side}`) app.score.you += 1;
  else app.score.ai += 1;
  const el = $('score');
  el.dataset.you = String(app.score.you);
  el.dataset.ai = String(app.score.ai);
  el.dataset.draws = String(app.score.draws);
  el.textContent = `You ${app.score.you} – AI ${app.score.ai} – draws ${app.score.draws}`;
}

function reportError(err) {
  const box = $('hash-error');
  box.replaceChildren();
  const p = document.createElement('strong');
  p.textContent = `Error: ${err?.message ?? err}`;
  box.append(p);
  box.hidden = false;
}

async function playLoop() {
  const token = app.token;
  while (app.playing && token === app.token) {
    // Keep at most one maneuver decided ahead of what is shown.
    const s = app.engagement.state();
    if (s.outcome !== 'ongoing' || app.replay) {
      if (app.shownT >= s.time - 1e-9 || app.replay) break;
      await frame();
      continue;
    }
    if (app.shownT < s.time - 1e-9) {
      await frame();
      continue;
    }
    try {
      await cycle();
    } catch (err) {
      reportError(err);
      break;
    }
  }
  if (token === app.token && app.playing) {
    const done = app.replay ? app.shownT >= arena.duration - 1e-9 : app.engagement.outcome() !== 'ongoing';
    if (done) setPlaying(false);
  }
}

function frame() {
  return new Promise((r) => requestAnimationFrame(() => r()));
}

function setPlaying(on) {
  app.playing = on;
  const b = $('play');
  b.setAttribute('aria-pressed', String(on));
  b.textContent = on ? 'Pause' : 'Play';
  if (on) {
    animate();
    playLoop();
  }
}

// The animation clock: shown time runs at `speed` toward the flown time.
let lastTick = null;
let animating = false;
function animate() {
  if (animating) return;
  animating = true;
  lastTick = null;
  const tick = (now) => {
    const end = app.replay ? arena.duration : app.engagement.state().time;
    if (lastTick !== null && app.shownT < end) {
      app.shownT = Math.min(end, app.shownT + ((now - lastTick) / 1000) * app.speed);
      arena.setTime(app.shownT);
      if (app.shownT >= end) {
        const s = app.replay ? null : app.engagement.state();
        if (s && s.outcome !== 'ongoing') arena.setHighlight(outcomeText(s.outcome, s.time));
        if (app.replay) arena.setHighlight(app.replay.text);
      }
      updateStatus();
    }
    lastTick = now;
    if (app.playing || app.shownT < end) requestAnimationFrame(tick);
    else animating = false;
  };
  requestAnimationFrame(tick);
}

async function stepOnce() {
  if (app.replay) return;
  try {
    const moved = await cycle();
    if (moved) animate();
  } catch (err) {
    reportError(err);
  }
}

// ---------------------------------------------------------------- human play

function humanChoice(token) {
  return new Promise((resolve, reject) => {
    const h = app.human;
    const done = (action) => {
      if (h.pending?.resolve !== resolve) return;
      clearTimeout(h.deadline);
      h.pending = null;
      h.choice = null;
      markChoice(null);
      $('human-hint').textContent = `You flew ${action}.`;
      resolve({ action, report: null, tactic: 'human', elapsedMs: 0, workers: 0 });
    };
    h.pending = { resolve, reject, token, done };
    if (h.preset) {
      const a = h.preset;
      h.preset = null;
      done(a);
      return;
    }
    if (h.mode === 'realtime') {
      $('human-hint').textContent = 'Choose within the second (hold if you do not).';
      h.deadline = setTimeout(() => done(h.choice ?? 'hold'), 1000 / Math.min(4, Math.max(0.5, app.speed)));
    } else {
      $('human-hint').textContent = 'Your move: ← ↓ → or A S D (the AI has already decided, without seeing yours).';
    }
    updateHumanButtons();
  });
}

function markChoice(action) {
  for (const m of MANEUVERS) $(`human-${m}`).classList.toggle('chosen', m === action);
}

function humanInput(action) {
  const h = app.human;
  if (!h.side || app.replay) return;
  if (h.pending) {
    if (h.mode === 'realtime') {
      h.choice = action;
      markChoice(action);
    } else h.pending.done(action);
    return;
  }
  if (h.mode === 'turn' && app.engagement.outcome() === 'ongoing' && !app.cycle) {
    // Idle in turn-by-turn play: the key itself starts the next maneuver.
    h.preset = action;
    stepOnce();
  }
}

function updateHumanButtons() {
  const on = app.human.side !== 0 && !app.replay && app.engagement?.outcome() === 'ongoing';
  for (const m of MANEUVERS) $(`human-${m}`).disabled = !on;
}

function onKey(ev) {
  const t = ev.target;
  if (t instanceof HTMLElement && (t.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA'].includes(t.tagName))) return;
  if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
  const map = { ArrowLeft: 'left', a: 'left', A: 'left', ArrowDown: 'hold', s: 'hold', S: 'hold', ArrowRight: 'right', d: 'right', D: 'right' };
  if (app.human.side && map[ev.key]) {
    ev.preventDefault();
    ev.stopPropagation();
    humanInput(map[ev.key]);
    return;
  }
  if (t instanceof HTMLElement && t.tagName === 'BUTTON' && (ev.key === ' ' || ev.key === 'Enter')) return;
  if (ev.key === ' ') {
    ev.preventDefault();
    setPlaying(!app.playing);
  } else if (ev.key === 'n') stepOnce();
  else if (ev.key === 'r') doReset();
}

// ---------------------------------------------------------------- study

function studyConfig() {
  const which = $('study-case').value;
  const games = Number($('study-games').value);
  const seed = Number($('study-seed').value);
  if (!Number.isInteger(games) || games < 1 || games > 100000) throw new Error(`games = ${$('study-games').value} is not allowed: must be a whole number in [1, 100000]`);
  if (!Number.isSafeInteger(seed) || seed < 0) throw new Error(`seed = ${$('study-seed').value} is not allowed: must be a whole number >= 0`);
  if (which === 'current') return { ...toStudyConfig(app.setup, games), seed };
  return { case: which, games, seed, check: app.setup.check };
}

async function runStudy() {
  const err = $('study-error');
  err.hidden = true;
  let config;
  try {
    config = studyConfig();
    wasm.runGames(config, 0, 0); // validates the whole config on the main thread, plays nothing
  } catch (e) {
    err.textContent = e.message;
    err.hidden = false;
    return;
  }
  const progress = $('study-progress');
  const eta = $('study-eta');
  progress.max = config.games;
  progress.value = 0;
  $('study-run').disabled = true;
  $('study-cancel').disabled = false;
  $('study-result').hidden = true;
  const t0 = performance.now();
  app.study = { config };
  try {
    const results = await pool.study(config, {
      group: 'study',
      onProgress: ({ done, games }) => {
        progress.value = done;
        const el = (performance.now() - t0) / 1000;
        const left = done > 0 ? (el / done) * (games - done) : NaN;
        eta.textContent = `${done} / ${games} games · ${el.toFixed(1)} s${Number.isFinite(left) && done < games ? ` · about ${left.toFixed(0)} s left` : ''}`;
      },
    });
    const wall = (performance.now() - t0) / 1000;
    const summary = wasm.summarize(results);
    app.lastStudy = { config, summary, results, wallSeconds: wall };
    eta.textContent = `${config.games} games in ${wall.toFixed(2)} s on ${pool.size} workers`;
    showStudy(app.lastStudy);
  } catch (e) {
    if (e instanceof Cancelled) eta.textContent = 'cancelled';
    else {
      err.textContent = e.message;
      err.hidden = false;
    }
  } finally {
    $('study-run').disabled = false;
    $('study-cancel').disabled = true;
    app.study = null;
  }
}

const pct = (x) => `${(100 * x).toFixed(1)} %`;

function showStudy({ config, summary, results }) {
  const box = $('study-result');
  box.dataset.games = String(summary.games);
  box.dataset.wins1 = String(summary.wins1);
  box.dataset.wins2 = String(summary.wins2);
  box.dataset.draws = String(summary.draws);
  box.hidden = false;
  const label = config.case ? `Case ${config.case}` : 'current setup';
  drawStudyChart(label, summary);
  $('study-claim').textContent = config.case ? CLAIMS[config.case] : `${config.p1} vs ${config.p2}`;
  const rows = [
    ['Blue (1) wins', summary.wins1, summary.p_w1, summary.ci.p_w1, summary.mean_win_time1],
    ['Red (2) wins', summary.wins2, summary.p_w2, summary.ci.p_w2, summary.mean_win_time2],
    ['Draws', summary.draws, summary.p_d, summary.ci.p_d, null],
  ];
  const body = $('study-summary').tBodies[0];
  body.replaceChildren(...rows.map(([name, n, p, ci, t]) => {
    const tr = document.createElement('tr');
    for (const text of [name, String(n), pct(p), `${pct(ci[0])} – ${pct(ci[1])}`, t == null ? '–' : `${t.toFixed(2)} s`]) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  }));
  const games = $('study-games-table').tBodies[0];
  games.replaceChildren(...results.map((g) => {
    const tr = document.createElement('tr');
    tr.tabIndex = 0;
    tr.dataset.testid = `study-replay-${g.index}`;
    tr.setAttribute('data-testid', `study-replay-${g.index}`);
    tr.title = 'Replay this game in the arena';
    const outcome = g.outcome === 'draw' ? 'draw' : g.outcome.win === '1' ? 'blue wins' : 'red wins';
    const cells = [String(g.index), `draw ${g.draw}`, g.swapped ? 'yes' : 'no', outcome, g.winTime == null ? '–' : `${g.winTime.toFixed(2)} s`, String(g.maneuvers)];
    for (const text of cells) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    if (g.outcome !== 'draw') tr.cells[3].className = `outcome-${g.outcome.win}`;
    const go = () => replayGame(config, g.index);
    tr.addEventListener('click', go);
    tr.addEventListener('keydown', (ev) => { if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); go(); } });
    return tr;
  }));
}

function drawStudyChart(label, summary) {
  drawOutcomeBars($('study-chart'), [{ label, ...summary }], { title: `${label}: ${summary.games} games` });
}

async function replayGame(config, index) {
  try {
    const r = await pool.replay(config, index);
    setPlaying(false);
    app.token += 1;
    pool.cancel('game');
    app.cycle = null;
    const outcome = r.outcome === 'draw' ? 'draw' : `win${r.outcome.win}`;
    const end = r.frames[r.frames.length - 9];
    app.replay = { index, outcome, maneuvers: r.maneuvers.length, text: outcomeText(outcome, r.winTime ?? end) };
    app.frames = r.frames;
    arena.setFrames(r.frames);
    arena.setGhosts([]);
    arena.setHighlight(null);
    arena.setEditable(false);
    arena.fit();
    app.shownT = 0;
    arena.setTime(0);
    insight.clear();
    updateStatus();
    updateHumanButtons();
    $('arena-section').scrollIntoView({ behavior: 'smooth', block: 'start' });
    setPlaying(true);
  } catch (e) {
    reportError(e);
  }
}

function exportStudy(kind) {
  const s = app.lastStudy;
  if (!s) return;
  const name = s.config.case ? `case-${s.config.case}` : 'study';
  if (kind === 'json') {
    downloadBlob(new Blob([JSON.stringify({ config: s.config, summary: s.summary, results: s.results }, null, 2)], { type: 'application/json' }), `${name}-${s.config.games}.json`);
  } else if (kind === 'csv') {
    const head = 'index,draw,swapped,outcome,win_time,maneuvers,x1,y1,heading1,bank1,x2,y2,heading2,bank2';
    const lines = s.results.map((g) => {
      const o = g.outcome === 'draw' ? 'draw' : `win${g.outcome.win}`;
      const [a, b] = g.initial;
      return [g.index, g.draw, g.swapped, o, g.winTime ?? '', g.maneuvers, a.x, a.y, a.heading, a.bank, b.x, b.y, b.heading, b.bank].join(',');
    });
    downloadBlob(new Blob([`${head}\n${lines.join('\n')}\n`], { type: 'text/csv' }), `${name}-${s.config.games}.csv`);
  } else {
    canvasToPNG($('study-chart')).then((blob) => downloadBlob(blob, `${name}-${s.config.games}.png`));
  }
}

// ---------------------------------------------------------------- wiring

function doReset() {
  setPlaying(false);
  newEngagement();
}

function onStartChange(player, start) {
  if (app.moves.length || app.replay) return;
  const s = cloneSetup(app.setup);
  const now = app.engagement.state().aircraft;
  const other = player === 1 ? 2 : 1;
  s[`start${player}`] = { x: start.x, y: start.y, heading: start.heading, bank: start.bank ?? 0 };
  if (!s[`start${other}`]) {
    const a = now[other - 1];
    s[`start${other}`] = { x: a.x, y: a.y, heading: a.heading, bank: a.bank };
  }
  s.case = null;
  app.setup = s;
  controls.update(s);
  writeHash();
  // Move the aircraft without a full reset, so that the drag stays live.
  app.engagement.free();
  app.config = toEngagementConfig(s);
  app.engagement = new wasm.Engagement(app.config);
  app.frames = app.engagement.snapshot();
  arena.setFrames(app.frames);
  arena.setTime(0);
  updateStatus();
}

async function main() {
  await init();
  $('version').textContent = `smcts-dogfight ${wasm.version()}`;
  arena = new Arena($('arena'), { onStartChange });
  insight = renderInsight($('insight'));
  pool = new Pool({
    wasm,
    onChange: (p) => { $('pool-info').textContent = `${p.alive()} of ${p.size} workers up${p.replaced ? `, ${p.replaced} replaced` : ''}`; },
  });
  const sw = $('search-workers');
  for (let n = pool.size; n >= 1; n--) {
    const o = document.createElement('option');
    o.value = String(n);
    o.textContent = n === pool.size ? `${n} (all)` : String(n);
    sw.append(o);
  }
  sw.addEventListener('change', () => { app.searchWorkers = Number(sw.value); });
  const { setup } = decodeHash(location.hash);
  controls = renderControls($('controls'), setup, { onChange: (s) => setSetup(s) });
  applyHash();
  window.addEventListener('hashchange', applyHash);
  $('play').addEventListener('click', () => setPlaying(!app.playing));
  $('step').addEventListener('click', stepOnce);
  $('reset').addEventListener('click', doReset);
  $('fit').addEventListener('click', () => arena.fit());
  $('speed').addEventListener('change', () => { app.speed = Number($('speed').value); });
  $('human-side').addEventListener('change', () => {
    const v = $('human-side').value;
    app.human.side = v === 'none' ? 0 : Number(v);
    doReset();
  });
  $('human-mode').addEventListener('change', () => {
    app.human.mode = $('human-mode').value;
    doReset();
  });
  for (const m of MANEUVERS) $(`human-${m}`).addEventListener('click', () => humanInput(m));
  window.addEventListener('keydown', onKey, true);
  $('study-run').addEventListener('click', runStudy);
  $('study-cancel').addEventListener('click', () => pool.cancel('study'));
  $('export-json').addEventListener('click', () => exportStudy('json'));
  $('export-csv').addEventListener('click', () => exportStudy('csv'));
  $('export-png').addEventListener('click', () => exportStudy('png'));
  new ResizeObserver(() => { if (app.lastStudy) drawStudyChart(app.lastStudy.config.case ? `Case ${app.lastStudy.config.case}` : 'current setup', app.lastStudy.summary); }).observe($('study-result'));
  await pool.ready;
}

/** The page's scripting and test hooks (see tests/e2e). */
const ready = main();
window.dogfight = {
  ready,
  setup: () => cloneSetup(app.setup),
  state: () => app.engagement.state(),
  decide: (player) => pool.decide(request(player)).then((d) => ({ ...d, tactic: app.setup[`p${player}`] })),
  lastDecision: (player) => app.lastDecision[player - 1],
  get pool() { return pool; },
  lastStudy: () => app.lastStudy,
  hashErrors: () => app.hashErrors.slice(),
};
ready.catch((err) => reportError(err));
