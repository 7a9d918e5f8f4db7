// The course page (www/course-example.html) and what is said of it: a count of its
// widgets, where one is given, is the count of its <smcts-dogfight> elements.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const read = (file) => readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8');
const WORDS = ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten'];

/** Every count of widgets a text states: "four live widgets", "3 widgets". */
function statedCounts(text) {
  const re = new RegExp(`\\b(${WORDS.join('|')}|\\d+)\\s+(?:live\\s+|embedded\\s+)?widgets\\b`, 'gi');
  return [...text.matchAll(re)].map((m) => (/^\d+$/.test(m[1]) ? Number(m[1]) : WORDS.indexOf(m[1].toLowerCase())));
}

test('the course page and the README count the course page\'s widgets right, if at all', () => {
  const page = read('www/course-example.html');
  const widgets = (page.match(/<smcts-dogfight\b/g) ?? []).length;
  assert.ok(widgets >= 1, 'the course page has widgets');
  for (const n of statedCounts(page.replace(/<[^>]*>/g, ' '))) assert.equal(n, widgets, 'the course page says how many widgets it has');
  // The README's sentences about the course page.
  const about = read('README.md').replace(/\s+/g, ' ').split(/(?<=\.)\s/).filter((s) => s.includes('course-example.html'));
  assert.ok(about.length > 0, 'the README names the course page');
  for (const n of about.flatMap(statedCounts)) assert.equal(n, widgets, `the README counts the course page's widgets: ${about.join(' ')}`);
});
