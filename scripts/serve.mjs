#!/usr/bin/env node
/// A dependency-free static file server for the playground (Node 20+).
///
/// CLI: `node scripts/serve.mjs [--root www] [--port 8000] [--host 127.0.0.1]
/// [--mount /prefix/=dir ...]` prints the URL and serves until killed (each `--mount`
/// serves `dir` under `/prefix/`, as `mounts` below). Library: `startServer({ root, port, host,
/// mounts, headers })`, used by the end-to-end tests with port 0 (any free port).
///
/// It serves files only: GET and HEAD, no directory listings, and it refuses every
/// path that could leave the served directories (`..` segments, encoded or not,
/// backslashes, NUL, absolute or drive paths), checked both on the decoded URL path and
/// on the resolved file. What a static host of the playground should send, and so what
/// this server sends (docs/embedding.md, "What a static host must send"):
///
/// * text and wasm compressed as the request accepts (brotli, else gzip, else none),
///   with `Vary: Accept-Encoding`; the compressed bytes are kept per file and mtime;
/// * validators (`ETag`, `Last-Modified`; `If-None-Match` / `If-Modified-Since` give
///   304) and `Cache-Control: no-cache`: the browser keeps the file but asks each time,
///   so a rebuilt wasm is never stale and an unchanged one costs a 304;
/// * `Access-Control-Allow-Origin: *`, so a page on another origin can load the widget
///   (module scripts, the wasm fetch and the workers' imports are CORS requests);
/// * single byte ranges (`Range: bytes=a-b`, uncompressed), as a static host does.

import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { stat, realpath, readFile } from 'node:fs/promises';
import { promisify } from 'node:util';
import zlib from 'node:zlib';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

/// MIME types by lower-case extension; anything else is `application/octet-stream`.
export const MIME_TYPES = Object.freeze({
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.ico': 'image/x-icon',
  '.webp': 'image/webp',
  '.csv': 'text/csv; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
  '.woff2': 'font/woff2',
});

/// Extensions served compressed when the request accepts it (text, and wasm: 590 kB
/// of wasm is about 200 kB compressed). Images and fonts are compressed already.
export const COMPRESSIBLE = Object.freeze(new Set(['.html', '.htm', '.js', '.mjs', '.css', '.json', '.map', '.wasm', '.svg', '.csv', '.txt', '.md', '.ts']));
/// Larger files are streamed as they are (no compressed copy kept in memory).
const MAX_COMPRESSED_FILE = 32 << 20;
/// Brotli quality 9, not the maximum 11: the server compresses on the first request,
/// and 11 takes about 1.5 s on the wasm for 10% fewer bytes (184 kB against 205 kB;
/// gzip 232 kB). A static host that compresses ahead of time should use 11.
const BROTLI_QUALITY = 9;
/// Every response of a file: the browser may keep it but revalidates it each time.
const FILE_CACHE_CONTROL = 'no-cache';
/// Errors and redirects are never kept.
const ERROR_CACHE_CONTROL = 'no-store';
/// Files may be used from any origin (a course page embedding the widget).
const CORS = Object.freeze({ 'Access-Control-Allow-Origin': '*' });

const brotli = promisify(zlib.brotliCompress);
const gzip = promisify(zlib.gzip);
const ENCODERS = {
  br: (buf) => brotli(buf, { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: BROTLI_QUALITY, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: buf.length } }),
  gzip: (buf) => gzip(buf, { level: 9 }),
};

/// The content coding for an `Accept-Encoding` header: 'br' or 'gzip' when accepted
/// (q > 0, `*` counts for both; brotli first, it is smaller), else 'identity'.
export function chooseEncoding(header) {
  const q = new Map();
  for (const part of String(header ?? '').split(',')) {
    const [name, ...params] = part.trim().toLowerCase().split(';');
    if (!name) continue;
    const qp = params.map((p) => p.trim()).find((p) => p.startsWith('q='));
    const v = qp ? Number(qp.slice(2)) : 1;
    q.set(name, Number.isFinite(v) ? v : 0);
  }
  const accepted = (name) => (q.has(name) ? q.get(name) > 0 : (q.get('*') ?? 0) > 0);
  for (const name of ['br', 'gzip']) if (accepted(name)) return name;
  return 'identity';
}

/// One byte range of a file of `size` bytes from a `Range` header: `{ start, end }`
/// (inclusive), 'unsatisfiable', or null to serve the whole file (no header, another
/// unit, several ranges, or a malformed one: all of which a server may ignore).
export function parseRange(header, size) {
  if (typeof header !== 'string') return null;
  const m = /^bytes=(\d*)-(\d*)$/.exec(header.trim());
  if (!m || (m[1] === '' && m[2] === '')) return null;
  let start;
  let end;
  if (m[1] === '') {
    const n = Number(m[2]);
    if (n === 0) return 'unsatisfiable';
    start = Math.max(0, size - n);
    end = size - 1;
  } else {
    start = Number(m[1]);
    end = m[2] === '' ? size - 1 : Math.min(Number(m[2]), size - 1);
    if (m[2] !== '' && Number(m[2]) < start) return null;
  }
  if (start >= size) return 'unsatisfiable';
  return { start, end };
}

/// Compressed copies by file: path -> { key (mtime and size), bytes, encoded: { coding -> Promise<Buffer> } }.
/// Shared by every server of the process (the e2e tests start several).
const compressedCache = new Map();

/// The file's bytes in `coding` ('identity', 'br' or 'gzip'), from the cache when the
/// file has not changed since.
async function representation(file, info, coding) {
  const key = `${info.mtimeMs}:${info.size}`;
  let entry = compressedCache.get(file);
  if (!entry || entry.key !== key) {
    entry = { key, bytes: readFile(file), encoded: {} };
    compressedCache.set(file, entry);
    // A failed read is not kept: the next request tries again.
    entry.bytes.catch(() => compressedCache.get(file) === entry && compressedCache.delete(file));
  }
  if (coding === 'identity') return entry.bytes;
  entry.encoded[coding] ??= entry.bytes.then(ENCODERS[coding]);
  return entry.encoded[coding];
}

/// The validator of one representation: size and mtime of the file, and the coding
/// (a compressed body is another representation, so it has its own tag).
function etagOf(info, coding) {
  const base = `${info.size.toString(36)}-${Math.floor(info.mtimeMs).toString(36)}`;
  return `"${base}${coding === 'identity' ? '' : `-${coding}`}"`;
}

/// True when the request's validators say the client's copy is current: any tag of
/// `If-None-Match` (weak comparison, or `*`), else `If-Modified-Since` not before the
/// file's mtime (in whole seconds, as Last-Modified has them).
function notModified(req, etag, mtimeMs) {
  const inm = req.headers['if-none-match'];
  if (inm !== undefined) {
    if (inm.trim() === '*') return true;
    return inm.split(',').some((t) => t.trim().replace(/^W\//, '') === etag);
  }
  const ims = Date.parse(req.headers['if-modified-since'] ?? '');
  return Number.isFinite(ims) && Math.floor(mtimeMs / 1000) * 1000 <= ims;
}

/// The MIME type served for `file` (by its extension).
export function mimeType(file) {
  return MIME_TYPES[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
}

/// Splits a request target into safe path segments, or returns null when the target is
/// not acceptable. Each segment is percent-decoded on its own, so an encoded slash
/// (`%2f`) cannot smuggle a separator, and the decoded segment is then checked again.
export function safeSegments(target) {
  if (typeof target !== 'string' || !target.startsWith('/')) return null;
  const pathname = target.split(/[?#]/, 1)[0];
  // `//x` would be an authority-relative target; backslashes are separators on Windows.
  if (pathname.startsWith('//') || pathname.includes('\\')) return null;
  const segments = [];
  for (const raw of pathname.slice(1).split('/')) {
    let seg;
    try {
      seg = decodeURIComponent(raw);
    } catch {
      return null; // malformed escapes
    }
    if (seg === '') continue; // `a//b` and a trailing slash
    if (seg === '.' || seg === '..') return null;
    if (seg.includes('/') || seg.includes('\\') || seg.includes('\0')) return null;
    if (/^[a-zA-Z]:/.test(seg)) return null; // drive letters
    // Control characters never name a file of ours; refusing them keeps logs clean.
    if (/[\u0000-\u001f\u007f]/.test(seg)) return null;
    segments.push(seg);
  }
  return segments;
}

/// True when `child` is `parent` or inside it (both absolute, resolved).
function isInside(parent, child) {
  const rel = path.relative(parent, child);
  return rel === '' || (!rel.startsWith('..') && !path.isAbsolute(rel));
}

/// Starts the server. `root`: the directory served at `/`; `mounts`: URL prefix ->
/// directory (e.g. `{ '/pkg/': 'www/pkg' }`, longest prefix wins); `headers`: extra
/// response headers on every response (e.g. a Content-Security-Policy, or an
/// `Access-Control-Allow-Origin` other than `*`); `port` 0 picks
/// a free port. Resolves to `{ url, port, close() }` once listening; `close()` resolves
/// when the server has stopped (open keep-alive connections are closed too).
export async function startServer({ root, port = 0, host = '127.0.0.1', mounts = {}, headers = {} } = {}) {
  if (!root) throw new Error('startServer: root is required');
  const rootDir = await realpath(path.resolve(root));
  const mountList = [];
  for (const [prefix, dir] of Object.entries(mounts)) {
    const p = prefix.startsWith('/') ? prefix : `/${prefix}`;
    const segs = safeSegments(p);
    if (!segs) throw new Error(`startServer: bad mount prefix ${prefix}`);
    // A mount directory may not exist yet (www/pkg before a build): resolve lazily.
    mountList.push({ segs, dir: path.resolve(dir) });
  }
  mountList.sort((a, b) => b.segs.length - a.segs.length);
  const extra = { ...headers };

  const server = createServer((req, res) => {
    handle(req, res).catch(() => {
      if (!res.headersSent) send(res, 500, 'internal error\n', req.method === 'HEAD');
      else res.destroy();
    });
  });

  function send(res, status, body, head, more = {}) {
    res.writeHead(status, {
      'Content-Type': 'text/plain; charset=utf-8',
      'Content-Length': Buffer.byteLength(body),
      'Cache-Control': ERROR_CACHE_CONTROL,
      'X-Content-Type-Options': 'nosniff',
      ...CORS,
      ...extra,
      ...more,
    });
    res.end(head ? undefined : body);
  }

  async function handle(req, res) {
    const head = req.method === 'HEAD';
    if (req.method !== 'GET' && !head) {
      send(res, 405, 'method not allowed\n', false, { Allow: 'GET, HEAD' });
      return;
    }
    const segs = safeSegments(req.url);
    if (!segs) {
      send(res, 400, 'bad request path\n', head);
      return;
    }
    let base = rootDir;
    let rest = segs;
    for (const m of mountList) {
      if (m.segs.length <= segs.length && m.segs.every((s, i) => s === segs[i])) {
        base = m.dir;
        rest = segs.slice(m.segs.length);
        break;
      }
    }
    let baseReal;
    try {
      baseReal = await realpath(base);
    } catch {
      send(res, 404, 'not found\n', head);
      return;
    }
    let file = path.join(baseReal, ...rest);
    let info;
    try {
      // Symlinks are followed but must stay inside the served directory.
      file = await realpath(file);
      if (!isInside(baseReal, file)) throw new Error('outside');
      info = await stat(file);
      if (info.isDirectory()) {
        // A directory without a trailing slash would resolve relative URLs wrongly.
        const pathname = req.url.split(/[?#]/, 1)[0];
        if (!pathname.endsWith('/')) {
          send(res, 301, 'moved\n', head, { Location: `${pathname}/` });
          return;
        }
        file = path.join(file, 'index.html');
        info = await stat(file);
      }
      if (!info.isFile()) throw new Error('not a file');
    } catch {
      send(res, 404, 'not found\n', head);
      return;
    }
    const ext = path.extname(file).toLowerCase();
    const compressible = COMPRESSIBLE.has(ext) && info.size <= MAX_COMPRESSED_FILE;
    const range = parseRange(req.headers.range, info.size);
    const ifRange = req.headers['if-range'];
    // A range applies to the file's own bytes, and only while the client's copy is current.
    const useRange = range !== null && (ifRange === undefined || ifRange === etagOf(info, 'identity') || ifRange === info.mtime.toUTCString());
    const coding = compressible && !useRange ? chooseEncoding(req.headers['accept-encoding']) : 'identity';
    const etag = etagOf(info, coding);
    const common = {
      'Cache-Control': FILE_CACHE_CONTROL,
      ETag: etag,
      'Last-Modified': info.mtime.toUTCString(),
      'Accept-Ranges': 'bytes',
      'X-Content-Type-Options': 'nosniff',
      ...(compressible ? { Vary: 'Accept-Encoding' } : {}),
      ...CORS,
      ...extra,
    };
    if (notModified(req, etag, info.mtimeMs)) {
      res.writeHead(304, common);
      res.end();
      return;
    }
    if (useRange && range === 'unsatisfiable') {
      send(res, 416, 'range not satisfiable\n', head, { 'Content-Range': `bytes */${info.size}` });
      return;
    }
    if (useRange) {
      const { start, end } = range;
      res.writeHead(206, {
        'Content-Type': mimeType(file),
        'Content-Length': end - start + 1,
        'Content-Range': `bytes ${start}-${end}/${info.size}`,
        ...common,
      });
      if (head) {
        res.end();
        return;
      }
      const part = createReadStream(file, { start, end });
      part.on('error', () => res.destroy());
      part.pipe(res);
      return;
    }
    if (compressible) {
      const body = await representation(file, info, coding);
      res.writeHead(200, {
        'Content-Type': mimeType(file),
        'Content-Length': body.length,
        ...(coding === 'identity' ? {} : { 'Content-Encoding': coding }),
        ...common,
      });
      res.end(head ? undefined : body);
      return;
    }
    res.writeHead(200, {
      'Content-Type': mimeType(file),
      'Content-Length': info.size,
      ...common,
    });
    if (head) {
      res.end();
      return;
    }
    const stream = createReadStream(file);
    stream.on('error', () => res.destroy());
    stream.pipe(res);
  }

  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      resolve();
    });
  });
  const actual = server.address().port;
  const shownHost = host.includes(':') ? `[${host}]` : host;
  return {
    url: `http://${shownHost}:${actual}/`,
    port: actual,
    close() {
      return new Promise((resolve) => {
        server.close(() => resolve());
        server.closeAllConnections?.();
      });
    },
  };
}

/// Parses `--root DIR --port N --host H --mount PREFIX=DIR` (also `--name=value`).
export function parseArgs(argv) {
  const opts = { root: 'www', port: 8000, host: '127.0.0.1', mounts: {} };
  for (let i = 0; i < argv.length; i++) {
    let [key, value] = argv[i].split(/=(.*)/s, 2);
    if (value === undefined && ['--root', '--port', '--host', '--mount'].includes(key)) value = argv[++i];
    if (value === undefined) throw new Error(`unknown or incomplete argument: ${argv[i]}`);
    if (key === '--root') opts.root = value;
    else if (key === '--mount') {
      const [prefix, dir] = value.split(/=(.*)/s, 2);
      if (!prefix || !dir) throw new Error(`--mount: not PREFIX=DIR: ${value}`);
      opts.mounts[prefix] = dir;
    }
    else if (key === '--host') opts.host = value;
    else if (key === '--port') {
      const n = Number(value);
      if (!Number.isInteger(n) || n < 0 || n > 65535) throw new Error(`--port: not a port: ${value}`);
      opts.port = n;
    } else throw new Error(`unknown argument: ${key}`);
  }
  return opts;
}

const isMain = process.argv[1] && pathToFileURL(path.resolve(process.argv[1])).href === import.meta.url;
if (isMain) {
  try {
    const opts = parseArgs(process.argv.slice(2));
    const root = path.resolve(process.cwd(), opts.root);
    const mounts = Object.fromEntries(Object.entries(opts.mounts).map(([p, d]) => [p, path.resolve(process.cwd(), d)]));
    const { url, close } = await startServer({ ...opts, root, mounts });
    console.log(url);
    const stop = () => close().then(() => process.exit(0));
    process.on('SIGINT', stop);
    process.on('SIGTERM', stop);
  } catch (e) {
    console.error(`serve.mjs: ${e.message}`);
    process.exit(2);
  }
}
