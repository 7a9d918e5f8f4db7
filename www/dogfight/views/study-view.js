// @ts-check
/**
 * The study panel: the form (which setup, games, seed), Run and Cancel, the progress
 * line, and the results: a heading that takes the focus when they come, the chart of
 * the last few studies (the paper's Figures 2-3) with what the paper reports of each
 * case under its bars (the description's findings), for "Cases I-IV" a table with one
 * row per case, else the summary of the study; every game of the study (or of the
 * chosen case) in a paged table whose rows are replay buttons; and the exports.
 */

import { drawOutcomeBars } from '../charts/charts.js';
import { canvasToPNG } from '../../canvas/canvas.js';
import { downloadBlob } from '../../shared/download.js';
import { DASH, formatInteger } from '../../shared/format.js';
import { byId, elementMaker, listener } from '../../shared/dom.js';
import { caseMatchup } from '../setup/form-kit.js';
/** Rows of the games table at a time: a study of 100,000 games as rows would be
 * 700,000 DOM nodes. */
export const PAGE_ROWS = 100;
/** Least time between two redraws of the progress line, ms: a big study reports
 * thousands of times a second. */
const PROGRESS_MS = 100;
const OUTCOME_TEXT = { win1: 'blue wins', win2: 'red wins', draw: 'draw' };

/** @param {number} x a share in [0, 1] */
const pct = (x) => `${(100 * x).toFixed(1)} %`;
/** @param {number} p @param {[number, number]} ci */
const share = (p, ci) => `${pct(p)} (${pct(ci[0])} – ${pct(ci[1])})`;

/**
 * What a study plays, for its heading and its games list.
 * @param {import('../../pkg/smcts_dogfight.js').StudyConfig} config
 */
const studyName = (config) => (config.case ? `Case ${config.case}` : `${config.p1} vs ${config.p2}`);

/**
 * A long time in words: seconds up to two minutes, then minutes, then hours.
 * @param {number} seconds
 */
export function durationText(seconds) {
  if (seconds < 120) return `${Math.ceil(seconds)} s`;
  if (seconds < 120 * 60) return `${Math.round(seconds / 60)} min`;
  return `${(seconds / 3600).toFixed(1)} h`;
}

/**
 * The text of the progress line while a study runs: `worth` (games finished plus the
 * share flown of those in play, see study-runner.js gamesWorth) makes the time left
 * known from the first maneuver on.
 * @param {{ done: number, games: number, worth?: number, elapsedMs: number, caseName: string | null }} p
 * @returns {string}
 */
export function progressText({ done, games, worth = done, elapsedMs, caseName }) {
  const el = elapsedMs / 1000;
  const left = worth > 0 ? (el / worth) * (games - worth) : NaN;
  return `${caseName ? `Case ${caseName}: ` : ''}${done} / ${games} games · ${el.toFixed(1)} s${Number.isFinite(left) && done < games ? ` · about ${durationText(left)} left` : ''}`;
}

/**
 * What a study that waits for a yes says.
 * @param {import('../study-runner.js').LongStudy} long
 */
export function confirmText({ estimateMs, workers }) {
  return `This study will take about ${durationText(estimateMs / 1000)} on this machine's ${workers} workers.`;
}

/**
 * The paper's finding of a case beside what a study measured: the core's comparison,
 * its verdict in words with the reason and a link to where docs/results.md explains it.
 * @param {(tag: string, attrs?: Record<string, string>, text?: string) => HTMLElement} el
 * @param {import('../../pkg/smcts_dogfight.js').PaperComparison} c
 * @param {string} docsBase
 */
function paperVerdict(el, c, docsBase) {
  const box = el('div', { class: 'paper-verdict', 'data-testid': `study-verdict-${c.case}`, 'data-verdict': c.verdict });
  const head = el('p', { class: 'verdict-head' });
  head.append(el('strong', { class: 'verdict-word' }, c.verdict === 'agrees' ? 'Agrees with the paper' : 'Differs from the paper'), ' · the paper: ', el('q', {}, c.finding));
  const numbers = el('p', { class: 'verdict-numbers' });
  numbers.append(el('span', {}, `Checked: ${c.claim}. `), el('span', {}, `Measured: ${c.measured}.`));
  const why = el('p', { class: 'verdict-reason', 'data-testid': `study-verdict-reason-${c.case}` }, `${c.reason} `);
  const link = el('a', { href: new URL(c.doc, docsBase).href, 'data-testid': `study-verdict-link-${c.case}`, target: '_blank', rel: 'noopener' }, `See ${c.doc.split('#')[0]}`);
  why.append(link);
  box.append(head, numbers, why);
  return box;
}

/**
 * Which page of `total` games holds page number `page` (clamped), and its rows.
 * @param {number} total
 * @param {number} page
 * @returns {{ page: number, pages: number, from: number, to: number }}
 */
export function gamesPage(total, page) {
  const pages = Math.max(1, Math.ceil(total / PAGE_ROWS));
  const p = Math.max(0, Math.min(pages - 1, Math.floor(page) || 0));
  const from = p * PAGE_ROWS;
  return { page: p, pages, from, to: Math.min(total, from + PAGE_ROWS) };
}

/**
 * @param {ParentNode} root the playground's markup
 * @param {import('../session.js').Session} session
 * @param {{ signal: AbortSignal }} o
 * @returns {{ destroy(): void }}
 */
export function bindStudy(root, session, { signal }) {
  const study = session.study;
  const on = listener(signal);
  const $ = (/** @type {string} */ id) => byId(root, id);
  const caseSel = byId(root, 'study-case', HTMLSelectElement);
  const gamesIn = byId(root, 'study-games', HTMLInputElement);
  const seedIn = byId(root, 'study-seed', HTMLInputElement);
  const runBtn = byId(root, 'study-run', HTMLButtonElement);
  const cancelBtn = byId(root, 'study-cancel', HTMLButtonElement);
  const progress = byId(root, 'study-progress', HTMLProgressElement);
  const eta = $('study-eta');
  const err = $('study-error');
  const box = $('study-result');
  const chart = byId(root, 'study-chart', HTMLCanvasElement);
  const summaryTable = byId(root, 'study-summary', HTMLTableElement);
  const summaryBody = summaryTable.tBodies[0];
  const title = $('study-result-title');
  const findings = $('study-findings');
  const casesBox = $('study-cases-box');
  const casesBody = byId(root, 'study-cases', HTMLTableElement).tBodies[0];
  const paperBox = $('study-paper');
  const confirmBox = $('study-confirm');
  const confirmRun = byId(root, 'study-confirm-run', HTMLButtonElement);
  const gamesCaseBox = $('study-games-case-box');
  const gamesCase = byId(root, 'study-games-case', HTMLSelectElement);
  const gamesCaption = /** @type {HTMLTableCaptionElement} */ (byId(root, 'study-games-table', HTMLTableElement).caption);
  const description = session.model.description;
  // The paper's cases and the page's study limit are the core's.
  const names = description.cases.map((c) => c.name);
  const el = elementMaker(caseSel.ownerDocument);
  caseSel.replaceChildren(
    el('option', { value: 'current' }, 'the current setup'),
    ...description.cases.map((c) => el('option', { value: c.name }, c.label)),
    el('option', { value: 'all' }, `Cases ${names[0]}–${names.at(-1)} side by side (the paper's Figures 2–3)`),
  );
  caseSel.value = study.choice.which;
  gamesIn.max = String(description.studyGamesMax);
  gamesIn.value = study.choice.games;
  const gamesBody = byId(root, 'study-games-table', HTMLTableElement).tBodies[0];
  const pageBtns = {
    first: byId(root, 'study-page-first', HTMLButtonElement),
    prev: byId(root, 'study-page-prev', HTMLButtonElement),
    next: byId(root, 'study-page-next', HTMLButtonElement),
    last: byId(root, 'study-page-last', HTMLButtonElement),
  };
  const gotoIn = byId(root, 'study-goto', HTMLInputElement);
  let page = 0;
  let shownAt = -Infinity;
  /** @type {string | null} */
  let caseName = null;

  /** The study whose games the table lists: the chosen case of "Cases I-IV", else the last. */
  const listed = () => (study.cases.find((c) => c.config.case === gamesCase.value) ?? study.lastStudy);

  // The form is the choice: the runner reads it when a study starts.
  const pushForm = () => study.setChoice({ which: caseSel.value, games: gamesIn.value, seed: seedIn.value });
  for (const el of [caseSel, gamesIn, seedIn]) {
    on(el, 'input', pushForm);
    on(el, 'change', pushForm);
  }
  study.setChoice({ games: gamesIn.value, seed: seedIn.value });
  on(runBtn, 'click', () => {
    pushForm();
    study.run();
  });
  on(cancelBtn, 'click', () => {
    study.cancel();
    study.decline();
  });
  on(confirmRun, 'click', () => study.confirm());
  on($('study-confirm-cancel'), 'click', () => study.decline());

  const drawChart = () => {
    const h = study.history;
    if (!h.length) return;
    const last = h[h.length - 1];
    const title = h.length > 1 ? `The last ${h.length} studies (newest right)` : `${last.label}: ${last.games} games`;
    drawOutcomeBars(chart, h, { title });
    // The findings' columns sit under the bar groups: as wide as the chart.
    if (chart.clientWidth > 0) findings.style.width = `${chart.clientWidth}px`;
  };

  /** What the paper reports of each bar group, in a column under its bars. */
  const showFindings = () => {
    const h = study.history;
    findings.style.setProperty('--groups', String(Math.max(1, h.length)));
    findings.replaceChildren(...h.map((g, k) => {
      const li = document.createElement('li');
      const name = document.createElement('span');
      name.className = 'case-name';
      name.textContent = g.label;
      li.append(name);
      const c = description.cases.find((x) => x.name === g.caseName);
      if (!c) {
        li.append('A custom setup: the paper has no figure for it.');
        return li;
      }
      const q = document.createElement('q');
      q.textContent = c.finding;
      // One test id a case: the newest of its groups.
      if (!h.slice(k + 1).some((x) => x.caseName === c.name)) q.dataset.testid = `study-finding-${c.name}`;
      li.append('The paper: ', q);
      return li;
    }));
  };

  /** @param {string[]} texts @param {boolean} [rowHeader] the first cell heads its row @param {string[]} [labels] each cell's column, shown when the row is a card */
  const cellRow = (texts, rowHeader = false, labels = []) => {
    const tr = document.createElement('tr');
    texts.forEach((text, k) => {
      const td = document.createElement(rowHeader && k === 0 ? 'th' : 'td');
      if (rowHeader && k === 0) td.setAttribute('scope', 'row');
      if (labels[k]) td.dataset.label = labels[k];
      td.textContent = text;
      tr.append(td);
    });
    return tr;
  };
  const caseColumns = [...byId(root, 'study-cases', HTMLTableElement).tHead?.rows[0].cells ?? []].map((th) => th.textContent ?? '');

  /** The four cases, a row each with the paper's finding and the verdict in a row under it. */
  const showCases = () => {
    casesBody.replaceChildren(...study.cases.flatMap(({ config, summary, paper }) => {
      const c = description.cases.find((x) => x.name === config.case);
      const m = c ? caseMatchup(session.model, c) : null;
      const row = cellRow([String(config.case), m ? `${m.tactics}; ${m.roll}` : DASH, String(summary.games),
        share(summary.pW1, summary.ci.pW1), share(summary.pW2, summary.ci.pW2), share(summary.pD, summary.ci.pD)], true, ['', ...caseColumns.slice(1)]);
      row.dataset.case = String(config.case);
      if (!paper) return [row];
      const under = el('tr', { class: 'paper-row' });
      const cell = el('td', { colspan: String(caseColumns.length || 6) });
      cell.append(paperVerdict(el, paper, description.docsBase));
      under.append(cell);
      return [row, under];
    }));
    casesBox.hidden = study.cases.length === 0;
    summaryTable.hidden = study.cases.length > 0;
    gamesCase.replaceChildren(...study.cases.map(({ config }) => new Option(`Case ${config.case}`, String(config.case))));
    if (study.cases.length) gamesCase.value = String(study.cases[study.cases.length - 1].config.case);
    gamesCaseBox.hidden = study.cases.length === 0;
  };

  /** The result's heading: the four cases, or the last study. */
  const showTitle = () => {
    const cs = study.cases;
    const last = study.lastStudy;
    if (cs.length) title.textContent = `Cases ${cs[0].config.case}–${cs[cs.length - 1].config.case}: ${cs[0].config.games} games each`;
    else if (last) title.textContent = `${studyName(last.config)}: ${last.config.games} games`;
  };

  /** @param {number} wanted */
  const showPage = (wanted) => {
    const shown = listed();
    const results = shown?.results ?? [];
    const { page: p, pages, from, to } = gamesPage(results.length, wanted);
    page = p;
    const which = shown ? studyName(shown.config) : '';
    gamesCaption.textContent = shown ? `Games of ${which}` : 'Games of the study';
    $('study-games-which').textContent = shown ? ` of ${which}` : '';
    const rows = [];
    for (let k = from; k < to; k++) {
      const g = results[k];
      const tr = cellRow(['', `draw ${g.draw}`, g.swapped ? 'yes' : 'no', OUTCOME_TEXT[g.outcome],
        g.winTime == null ? DASH : `${g.winTime.toFixed(2)} s`, String(g.maneuvers)]);
      // The row is clickable; its button is what the keyboard and screen readers reach.
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'replay';
      button.textContent = `▶ ${g.index}`;
      button.setAttribute('aria-label', `Replay game ${g.index} of ${which}`);
      button.dataset.testid = `study-replay-${g.index}`;
      tr.cells[0].append(button);
      tr.dataset.index = String(g.index);
      tr.title = 'Replay this game in the arena';
      if (g.outcome !== 'draw') tr.cells[3].className = `outcome-${g.outcome === 'win1' ? 1 : 2}`;
      rows.push(tr);
    }
    gamesBody.replaceChildren(...rows);
    $('study-pager').hidden = pages <= 1;
    $('study-page').textContent = results.length
      ? `games ${formatInteger(from + 1)}–${formatInteger(to)} of ${formatInteger(results.length)} (page ${formatInteger(p + 1)} of ${formatInteger(pages)})`
      : '';
    pageBtns.first.disabled = p === 0;
    pageBtns.prev.disabled = p === 0;
    pageBtns.next.disabled = p >= pages - 1;
    pageBtns.last.disabled = p >= pages - 1;
  };

  /** Shows the page that holds game `index` and puts the focus on its row. @param {number} index */
  const goToGame = (index) => {
    const results = listed()?.results;
    if (!results?.length || !Number.isInteger(index)) return;
    // Results come in index order, one per game.
    const k = Math.max(0, Math.min(results.length - 1, index));
    showPage(Math.floor(k / PAGE_ROWS));
    /** @type {HTMLElement | null} */ (gamesBody.querySelector(`tr[data-index="${Number(results[k].index)}"] button`))?.focus();
  };

  /** Clicks and keys on the games table: one listener for every row of every page. @param {Event} ev */
  const onTable = (ev) => {
    const tr = ev.target instanceof Element ? ev.target.closest('tr[data-index]') : null;
    const shown = listed();
    if (!(tr instanceof HTMLElement) || !shown) return;
    const index = Number(tr.dataset.index);
    // Enter and Space on a row's button click it.
    if (!(ev instanceof KeyboardEvent)) {
      session.replay(shown.config, index);
      return;
    }
    const moves = { ArrowDown: 1, ArrowUp: -1, PageDown: PAGE_ROWS, PageUp: -PAGE_ROWS };
    if (Object.hasOwn(moves, ev.key)) {
      ev.preventDefault();
      goToGame(index + moves[/** @type {keyof typeof moves} */ (ev.key)]);
    }
  };
  on(gamesBody, 'click', onTable);
  on(gamesBody, 'keydown', onTable);
  on(pageBtns.first, 'click', () => showPage(0));
  on(pageBtns.prev, 'click', () => showPage(page - 1));
  on(pageBtns.next, 'click', () => showPage(page + 1));
  on(pageBtns.last, 'click', () => showPage(Infinity));
  on(gotoIn, 'change', () => goToGame(Number(gotoIn.value)));
  on(gamesCase, 'change', () => showPage(0));

  /** @param {'json' | 'csv' | 'png'} kind */
  const exportAs = (kind) => {
    if (!study.lastStudy) return;
    if (kind === 'png') {
      const stem = study.fileStem();
      canvasToPNG(chart).then((blob) => downloadBlob(blob, `${stem}.png`));
      return;
    }
    const f = study.file(kind);
    if (f) downloadBlob(new Blob([f.text], { type: f.type }), f.name);
  };
  on($('export-json'), 'click', () => exportAs('json'));
  on($('export-csv'), 'click', () => exportAs('csv'));
  on($('export-png'), 'click', () => exportAs('png'));

  const offs = [
    session.on('studychoice', ({ which }) => {
      // Only the case: the numbers are the person's, half-typed or not.
      if (caseSel.value !== which) caseSel.value = which;
    }),
    session.on('studystart', ({ config, caseName: c }) => {
      err.hidden = true;
      confirmBox.hidden = true;
      caseName = c;
      progress.max = config.games;
      progress.value = 0;
      runBtn.disabled = true;
      cancelBtn.disabled = false;
      shownAt = -Infinity;
    }),
    session.on('studyprogress', ({ done, games, worth, elapsedMs }) => {
      const now = performance.now();
      if (now - shownAt < PROGRESS_MS && done < games) return;
      shownAt = now;
      progress.value = worth ?? done;
      progress.dataset.done = String(done);
      eta.textContent = progressText({ done, games, worth, elapsedMs, caseName });
    }),
    session.on('studyconfirm', (/** @type {import('../study-runner.js').LongStudy} */ long) => {
      progress.value = 0;
      eta.textContent = '';
      $('study-confirm-text').textContent = confirmText(long);
      $('study-confirm-note').textContent = `Timed from its first maneuvers, every game counted at all ${long.kGame} maneuvers: a game won sooner takes less.`;
      confirmBox.dataset.estimateMs = String(Math.round(long.estimateMs));
      confirmBox.hidden = false;
      confirmRun.focus();
    }),
    session.on('studyfinished', ({ games, wallSeconds, workers }) => {
      eta.textContent = `${games} games in ${wallSeconds.toFixed(2)} s on ${workers} workers`;
    }),
    session.on('studycancelled', () => { eta.textContent = 'cancelled'; }),
    session.on('studyfailed', ({ message }) => {
      err.textContent = message;
      err.hidden = false;
    }),
    session.on('studyidle', () => {
      confirmBox.hidden = true;
      runBtn.disabled = false;
      cancelBtn.disabled = true;
    }),
    session.on('studyresults', (/** @type {import('../study-runner.js').Study} */ { summary, paper }) => {
      box.dataset.games = String(summary.games);
      box.dataset.wins1 = String(summary.wins1);
      box.dataset.wins2 = String(summary.wins2);
      box.dataset.draws = String(summary.draws);
      box.hidden = false;
      drawChart();
      showFindings();
      // A single study, or the first case of "Cases I-IV": the set of an older run goes.
      if (!caseName || study.cases.length === 0) showCases();
      const rows = /** @type {const} */ ([
        ['Blue (1) wins', summary.wins1, summary.pW1, summary.ci.pW1, summary.meanWinTime1],
        ['Red (2) wins', summary.wins2, summary.pW2, summary.ci.pW2, summary.meanWinTime2],
        ['Draws', summary.draws, summary.pD, summary.ci.pD, null],
      ]);
      summaryBody.replaceChildren(...rows.map(([name, n, p, ci, t]) => cellRow(
        [name, String(n), pct(p), `${pct(ci[0])} – ${pct(ci[1])}`, t == null ? DASH : `${t.toFixed(2)} s`],
      )));
      // One study's verdict under its table; the four cases have theirs in their rows.
      paperBox.replaceChildren(...(paper && !caseName ? [paperVerdict(el, paper, description.docsBase)] : []));
      paperBox.hidden = !paper || Boolean(caseName);
      showPage(0);
      showTitle();
      // Where a keyboard or screen-reader user goes on from (after the last case).
      if (!caseName) title.focus();
    }),
    session.on('studyset', () => {
      showCases();
      showPage(0);
      showTitle();
      title.focus();
    }),
  ];
  const resizer = new ResizeObserver(drawChart);
  resizer.observe(box);
  return {
    destroy() {
      for (const off of offs) off();
      resizer.disconnect();
    },
  };
}
