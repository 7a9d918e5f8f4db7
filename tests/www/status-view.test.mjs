// Tests of the text of www/dogfight/views/status-view.js and www/dogfight/views/study-view.js (their DOM is tested
// end to end): `node --test tests/www/`.

import test from 'node:test';
import assert from 'node:assert/strict';

import { statusText, shownOutcome } from '../../www/dogfight/views/status-view.js';
import { progressText, gamesPage, PAGE_ROWS, durationText, confirmText } from '../../www/dogfight/views/study-view.js';

const info = (o) => ({ outcome: 'ongoing', maneuvers: 0, shown: 0, time: 0, deciding: false, kGame: 70, replay: null, ...o });

test('the status line: time shown, maneuvers, and the outcome only once it is shown', () => {
  assert.equal(statusText(info({})), 't = 0.0 s · 0 maneuvers · ongoing');
  assert.equal(statusText(info({ maneuvers: 1, time: 1, shown: 0.42, deciding: true })), 't = 0.4 s · 1 maneuver · deciding…');
  assert.equal(statusText(info({ outcome: 'win2', maneuvers: 5, time: 4.35, shown: 4 })), 't = 4.0 s · 5 maneuvers · ongoing', 'not yet shown');
  assert.equal(statusText(info({ outcome: 'win2', maneuvers: 5, time: 4.35, shown: 4.35 })), 't = 4.3 s · 5 maneuvers · Red wins at 4.35 s');
  assert.equal(statusText(info({ shown: 9, time: 2 })), 't = 2.0 s · 0 maneuvers · ongoing', 'never past the flown time');
  const replay = { index: 7, outcome: 'draw', maneuvers: 3, text: 'Draw: no win in 3 maneuvers' };
  assert.equal(statusText(info({ shown: 1.25, time: 3, replay })), 'replay of study game 7 · t = 1.3 s · ongoing', 'a replay is known whole: not shown yet');
  assert.equal(statusText(info({ shown: 3, time: 3, replay })), 'replay of study game 7 · t = 3.0 s · Draw: no win in 3 maneuvers');
});

test('data-outcome: the outcome only once the animation has reached it', () => {
  assert.equal(shownOutcome(info({ outcome: 'win1', time: 4.35, shown: 4 })), 'ongoing', 'flown, not shown');
  assert.equal(shownOutcome(info({ outcome: 'win1', time: 4.35, shown: 4.35 })), 'win1');
  const replay = { index: 2, outcome: 'win2', maneuvers: 64, text: 'Red wins at 63.40 s' };
  assert.equal(shownOutcome(info({ time: 63.4, shown: 40, replay })), 'ongoing', 'a replay at t = 40 s of a win at 63.40 s');
  assert.equal(shownOutcome(info({ time: 63.4, shown: 63.4, replay })), 'win2');
});

test('the study progress line', () => {
  assert.equal(progressText({ done: 0, games: 10, elapsedMs: 0, caseName: null }), '0 / 10 games · 0.0 s');
  assert.equal(progressText({ done: 4, games: 10, elapsedMs: 2000, caseName: 'III' }), 'Case III: 4 / 10 games · 2.0 s · about 3 s left');
  assert.equal(progressText({ done: 10, games: 10, elapsedMs: 5000, caseName: null }), '10 / 10 games · 5.0 s');
  // Before the first game ends, the share flown of the games in play gives the time left.
  assert.equal(progressText({ done: 0, games: 100, worth: 0.05, elapsedMs: 3000, caseName: null }), '0 / 100 games · 3.0 s · about 100 min left');
  assert.equal(progressText({ done: 0, games: 100, worth: 0, elapsedMs: 3000, caseName: null }), '0 / 100 games · 3.0 s');
});

test('a long study\'s estimate in words', () => {
  assert.equal(durationText(59.2), '60 s');
  assert.equal(durationText(3500), '58 min');
  assert.equal(durationText(3 * 3600), '3.0 h');
  assert.equal(confirmText({ estimateMs: 3_500_000, workers: 2, kGame: 70 }), 'This study will take about 58 min on this machine\'s 2 workers.');
});

test('pages of the games table are clamped and hold PAGE_ROWS games', () => {
  assert.deepEqual(gamesPage(0, 3), { page: 0, pages: 1, from: 0, to: 0 });
  assert.deepEqual(gamesPage(250, 1), { page: 1, pages: 3, from: PAGE_ROWS, to: 2 * PAGE_ROWS });
  assert.deepEqual(gamesPage(250, Infinity), { page: 2, pages: 3, from: 200, to: 250 });
  assert.deepEqual(gamesPage(250, -4), { page: 0, pages: 3, from: 0, to: 100 });
  assert.deepEqual(gamesPage(250, NaN), gamesPage(250, 0));
});
