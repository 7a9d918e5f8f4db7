// @ts-check
// What every playground on a page shares: the wasm (fetched and compiled once, then
// instantiated on the main thread and handed as a compiled module to each worker)
// and one worker pool, reference-counted: the first playground starts it, the last
// one to go terminates it. One pool rather than one per widget, because searches are
// CPU-bound: navigator.hardwareConcurrency workers keep every core busy, and more
// would only compete for them (and each worker holds its own wasm memory).

import init, * as wasm from '../pkg/smcts_dogfight.js';
import { Pool } from './pool.js';

const glueUrl = new URL('../pkg/smcts_dogfight.js', import.meta.url).href;
const wasmUrl = new URL('../pkg/smcts_dogfight_bg.wasm', import.meta.url);
let loading = null;
let pool = null;
let users = 0;
/** @type {(bytes: number | null) => void} */
let announceSize = () => {};
const size = new Promise((resolve) => { announceSize = resolve; });

async function compile() {
  const response = fetch(wasmUrl);
  response.then((r) => announceSize(Number(r.headers.get('content-length')) || null), () => announceSize(null));
  try {
    return await WebAssembly.compileStreaming(response);
  } catch {
    // A server that does not send application/wasm: compile from the bytes.
    const res = await fetch(wasmUrl);
    if (!res.ok) throw new Error(`cannot load ${wasmUrl.href}: HTTP ${res.status}`);
    return WebAssembly.compile(await res.arrayBuffer());
  }
}

/** The wasm module, initialised once per page: `{ wasm, module }`. */
export function loadWasm() {
  loading ??= (async () => {
    const module = await compile();
    await init({ module_or_path: module });
    return { wasm, module };
  })();
  return loading;
}

/** The wasm's size on the wire (its response's Content-Length, compressed when the
 * server compresses), once its response has started; null when not said. */
export function engineSize() {
  return size;
}

/** Pool options a test harness may set before the page loads, as
 * `globalThis.smctsDogfightPoolOptions` (short timeouts, test hooks); nothing else is
 * read from it. */
const PAGE_POOL_OPTIONS = ['testHooks', 'heartbeatMs', 'watchdogMs', 'pingMs', 'cancelGraceMs', 'startMs'];

function poolOptionsFromPage() {
  const given = globalThis.smctsDogfightPoolOptions;
  const o = {};
  if (!given || typeof given !== 'object') return o;
  for (const k of PAGE_POOL_OPTIONS) if (Object.hasOwn(given, k)) o[k] = given[k];
  return o;
}

/** The page's shared pool (started on first use); pair every call with releasePool. */
export async function acquirePool() {
  const { module } = await loadWasm();
  users += 1;
  pool ??= new Pool({ ...poolOptionsFromPage(), wasm, wasmModule: module, module: glueUrl });
  return pool;
}

/** One user fewer; the last one terminates the workers. */
export function releasePool() {
  users = Math.max(0, users - 1);
  if (users === 0 && pool) {
    pool.destroy();
    pool = null;
  }
}

/** How many playgrounds hold the pool, and the pool itself (for tests). */
export function poolState() {
  return { users, pool };
}
