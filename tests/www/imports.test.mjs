// The architecture of www/ as a test: every module's imports (static, dynamic `import()`,
// JSDoc `import('...')` types and `new URL('...', import.meta.url)` assets) point down
// the layers, never sideways between products, and never round in a cycle; no module
// grows past MAX_LINES; the top of www/ stays a short list of entry points.
// `node --test tests/www/`. The self-test plants each breach in a temporary tree and
// checks that it is caught.
//
//   4  entry points: the files directly in www/ (index.html, app.js, widget.js, ...)
//   3  products: dogfight/, matrix/, goofspiel/ (never one another)
//   2  engine/ (workers, wasm loading) and canvas/ (drawing helpers), never one another
//   1  shared/ (DOM, text, formats, downloads, links, motion, clock)
//   0  pkg/ (the wasm build) and styles/ (stylesheets)

import test from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const WWW = fileURLToPath(new URL('../../www/', import.meta.url));
export const MAX_LINES = 600;
export const MAX_TOP_FILES = 12;
/**
 * Modules not yet split along their seams, each held to its length today: they may
 * shrink, never grow, and one that fits MAX_LINES must leave this list.
 */
export const NOT_YET_SPLIT = Object.freeze({});
const LAYERS = { dogfight: 3, matrix: 3, goofspiel: 3, engine: 2, canvas: 2, shared: 1, pkg: 0, styles: 0 };

/** A file's layer and group (its first folder, or 'top'), or null for an unknown folder. */
export function layerOf(rel) {
  const parts = rel.split('/');
  if (parts.length === 1) return { layer: 4, group: 'top' };
  const layer = LAYERS[parts[0]];
  return layer === undefined ? null : { layer, group: parts[0] };
}

/** The JS modules under `root` (its pkg/ excluded), as paths relative to it. */
function modules(root, dir = '') {
  const out = [];
  for (const e of readdirSync(path.join(root, dir), { withFileTypes: true })) {
    const rel = dir ? `${dir}/${e.name}` : e.name;
    if (e.isDirectory()) {
      if (rel !== 'pkg' && e.name !== 'node_modules') out.push(...modules(root, rel));
    } else if (e.name.endsWith('.js')) out.push(rel);
  }
  return out;
}

/** Every specifier a module names: static imports and re-exports, `import()` (code or JSDoc type), and `new URL(..., import.meta.url)`. */
export function specifiers(text) {
  const found = [];
  const patterns = [
    /^\s*(?:import|export)\b[^;'"]*?\bfrom\s*['"]([^'"]+)['"]/gm,
    /^\s*import\s*['"]([^'"]+)['"]/gm,
    /\bimport\(\s*['"]([^'"]+)['"]\s*\)/g,
    /new URL\(\s*['"]([^'"]+)['"]\s*,\s*import\.meta\.url\s*\)/g,
  ];
  for (const re of patterns) for (const m of text.matchAll(re)) found.push(m[1]);
  return found;
}

/**
 * The breaches of the rules in the tree at `root`, one line each (empty when it keeps them).
 * @param {string} root
 */
export function breaches(root, allowed = NOT_YET_SPLIT) {
  const out = [];
  const top = readdirSync(root, { withFileTypes: true }).filter((e) => e.isFile()).map((e) => e.name);
  if (top.length > MAX_TOP_FILES) out.push(`www/ holds ${top.length} files directly (at most ${MAX_TOP_FILES}): ${top.join(', ')}`);
  const files = modules(root);
  /** @type {Map<string, string[]>} */
  const graph = new Map();
  for (const file of files) {
    const text = readFileSync(path.join(root, file), 'utf8');
    const lines = text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
    const most = Object.hasOwn(allowed, file) ? allowed[file] : MAX_LINES;
    if (lines > most) out.push(`${file}: ${lines} lines (at most ${most})`);
    else if (most > MAX_LINES && lines <= MAX_LINES) out.push(`${file}: ${lines} lines, so it leaves NOT_YET_SPLIT`);
    const from = layerOf(file);
    if (!from) { out.push(`${file}: in a folder with no layer`); continue; }
    const edges = [];
    for (const spec of specifiers(text)) {
      // A URL or a bare name is no module of www/; a folder (links.js's base) is no import.
      if (!spec.startsWith('.') || spec.endsWith('/')) continue;
      const target = path.posix.normalize(path.posix.join(path.posix.dirname(file), spec.split(/[?#]/)[0]));
      if (target.startsWith('..')) { out.push(`${file} -> ${spec}: outside www/`); continue; }
      const to = layerOf(target);
      if (!to) { out.push(`${file} -> ${target}: a folder with no layer`); continue; }
      if (to.group !== 'pkg' && !existsSync(path.join(root, target))) out.push(`${file} -> ${target}: no such file`);
      if (to.layer > from.layer) out.push(`${file} -> ${target}: imports up (layer ${from.layer} -> ${to.layer})`);
      else if (to.layer === from.layer && to.group !== from.group) out.push(`${file} -> ${target}: imports sideways (${from.group} -> ${to.group})`);
      if (target.endsWith('.js') && to.group !== 'pkg') edges.push(target);
    }
    graph.set(file, edges);
  }
  // Cycles: a depth-first walk; a grey node reached again closes one.
  const state = new Map();
  const stack = [];
  const visit = (f) => {
    state.set(f, 'grey');
    stack.push(f);
    for (const g of graph.get(f) ?? []) {
      if (state.get(g) === 'grey') out.push(`cycle: ${[...stack.slice(stack.indexOf(g)), g].join(' -> ')}`);
      else if (!state.has(g)) visit(g);
    }
    stack.pop();
    state.set(f, 'black');
  };
  for (const f of [...graph.keys()].sort()) if (!state.has(f)) visit(f);
  return out;
}

test('www/ keeps its layers: no import up or sideways, no cycle, no module over 600 lines, a short top', () => {
  const files = modules(WWW);
  assert.ok(files.length > 40, `the modules of www/ are found (${files.length})`);
  assert.deepEqual(breaches(WWW), []);
});

test('the reader finds every kind of import', () => {
  const text = [
    "import { a } from './a.js';",
    "export { b } from '../b.js';",
    "import './side.js';",
    "const m = await import('./lazy.js');",
    "/** @type {import('./typed.js').T} */",
    "const u = new URL('./worker.js', import.meta.url);",
  ].join('\n');
  assert.deepEqual(specifiers(text).sort(), ['../b.js', './a.js', './lazy.js', './side.js', './typed.js', './worker.js']);
});

test('each planted breach is caught', () => {
  const root = mkdtempSync(path.join(os.tmpdir(), 'www-imports-'));
  const put = (rel, text) => {
    mkdirSync(path.dirname(path.join(root, rel)), { recursive: true });
    writeFileSync(path.join(root, rel), text);
  };
  try {
    // A tree that keeps the rules: nothing to report.
    put('app.js', "import { x } from './dogfight/a.js';\nimport init from './pkg/smcts_dogfight.js';\n");
    put('dogfight/a.js', "import { y } from '../engine/pool.js';\nimport { z } from '../canvas/draw.js';\nimport { b } from './views/b.js';\n");
    put('dogfight/views/b.js', "import { f } from '../../shared/format.js';\n");
    put('engine/pool.js', "const w = new URL('./worker.js', import.meta.url);\nimport { f } from '../shared/format.js';\n");
    put('engine/worker.js', "const m = await import('../pkg/smcts_dogfight.js');\n");
    put('canvas/draw.js', "import { f } from '../shared/format.js';\n");
    put('shared/format.js', 'export const f = 1;\n');
    put('matrix/m.js', "import { f } from '../shared/format.js';\n");
    assert.deepEqual(breaches(root, {}), [], 'the clean tree passes');

    const caught = (rel, text, pattern) => {
      const before = existsSync(path.join(root, rel)) ? readFileSync(path.join(root, rel), 'utf8') : null;
      put(rel, text);
      const found = breaches(root, {});
      if (before === null) rmSync(path.join(root, rel)); else put(rel, before);
      assert.ok(found.some((b) => pattern.test(b)), `${rel}: ${pattern} in ${JSON.stringify(found)}`);
    };
    caught('shared/up.js', "import { a } from '../dogfight/a.js';\n", /shared\/up\.js -> dogfight\/a\.js: imports up/);
    caught('engine/typed.js', "/** @param {import('../dogfight/a.js').A} a */\nexport function g(a) {}\n", /engine\/typed\.js -> dogfight\/a\.js: imports up/);
    caught('canvas/lazy.js', "const p = import('../engine/pool.js');\n", /canvas\/lazy\.js -> engine\/pool\.js: imports sideways/);
    caught('matrix/side.js', "import { a } from '../dogfight/a.js';\n", /matrix\/side\.js -> dogfight\/a\.js: imports sideways/);
    caught('dogfight/top.js', "import { w } from '../widget.js';\n", /imports up \(layer 3 -> 4\)/);
    caught('shared/format.js', "import { g } from './loop.js';\nexport const f = 1;\n", /no such file/);
    put('shared/loop.js', "import { f } from './format.js';\nexport const g = 2;\n");
    caught('shared/format.js', "import { g } from './loop.js';\nexport const f = 1;\n", /cycle: shared\/format\.js -> shared\/loop\.js -> shared\/format\.js/);
    caught('dogfight/long.js', 'export const a = 1;\n'.repeat(MAX_LINES + 1), /dogfight\/long\.js: 601 lines/);
    // A module not yet split may not grow, and leaves the list once it fits.
    put('dogfight/long.js', 'export const a = 1;\n'.repeat(MAX_LINES + 2));
    const grown = breaches(root, { 'dogfight/long.js': MAX_LINES + 1, 'shared/format.js': 700 });
    rmSync(path.join(root, 'dogfight/long.js'));
    assert.ok(grown.some((b) => /dogfight\/long\.js: 602 lines \(at most 601\)/.test(b)), JSON.stringify(grown));
    assert.ok(grown.some((b) => /shared\/format\.js: 1 lines, so it leaves NOT_YET_SPLIT/.test(b)), JSON.stringify(grown));
    caught('other/x.js', 'export const a = 1;\n', /other\/x\.js: in a folder with no layer/);
    for (let i = 0; i < MAX_TOP_FILES - 1; i++) put(`f${i}.html`, '');
    assert.deepEqual(breaches(root, {}), [], `${MAX_TOP_FILES} files at the top pass`);
    caught('one-more.html', '', /www\/ holds 13 files directly/);
  } finally {
    rmSync(root, { recursive: true, force: true });
  }
});

/**
 * The folders of www/ (pkg/'s own excepted) that the README's Layout section does not
 * name as `name/`.
 * @param {string} root
 * @param {string} readme
 */
export function unnamedFolders(root, readme) {
  const start = readme.indexOf('\n## Layout');
  const end = readme.indexOf('\n## ', start + 1);
  const layout = readme.slice(start, end < 0 ? undefined : end);
  const out = [];
  const walk = (dir) => {
    for (const e of readdirSync(path.join(root, dir), { withFileTypes: true })) {
      if (!e.isDirectory() || e.name === 'node_modules') continue;
      const rel = dir ? `${dir}/${e.name}` : e.name;
      if (!layout.includes(`\`${e.name}/\``)) out.push(rel);
      if (rel !== 'pkg') walk(rel);
    }
  };
  walk('');
  return out;
}

test('the README\'s Layout section names every folder of www/', () => {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
  assert.deepEqual(unnamedFolders(WWW, readme), []);
  // And it can fail: a folder the Layout does not name is caught.
  const root = mkdtempSync(path.join(os.tmpdir(), 'www-folders-'));
  try {
    mkdirSync(path.join(root, 'dogfight', 'unnamed-folder'), { recursive: true });
    assert.deepEqual(unnamedFolders(root, readme), ['dogfight/unnamed-folder']);
  } finally {
    rmSync(path.join(root), { recursive: true, force: true });
  }
});
