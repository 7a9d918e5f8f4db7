#!/usr/bin/env node
/// A dependency-free static file server for the playground (Node 20+).
///
/// CLI: `node scripts/serve.mjs [--root www] [--port 8000] [--host 127.0.0.1]
/// [--mount /prefix/=dir ...]` prints the URL and serves until killed (each `--mount`
/// serves `dir` under `/prefix/`, as `mounts` below). Library: `startServer({ root, port, host,
/// mounts, headers })`, used by the end-to-end tests with port 0 (any free port).
///
/// It serves files only: GET and HEAD, no directory listings, no-store caching (so a
/// rebuilt wasm is never stale in a test), and it refuses every path that could leave
/// the served directories (`..` segments, encoded or not, backslashes, NUL, absolute
/// or drive paths), checked both on the decoded URL path and on the resolved file.

import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { stat, realpath } from 'node:fs/promises';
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
/// response headers on every response (e.g. a Content-Security-Policy); `port` 0 picks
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
      'Cache-Control': 'no-store',
      'X-Content-Type-Options': 'nosniff',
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
    res.writeHead(200, {
      'Content-Type': mimeType(file),
      'Content-Length': info.size,
      'Cache-Control': 'no-store',
      'X-Content-Type-Options': 'nosniff',
      ...extra,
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
