/// Tests of scripts/serve.mjs: MIME types, caching, index files, 404, path traversal,
/// methods, mounts, extra headers, the bound host and the CLI; compression by
/// Accept-Encoding, validators (ETag, Last-Modified, 304), byte ranges and CORS.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import zlib from 'node:zlib';
import { readFileSync, existsSync } from 'node:fs';
import net from 'node:net';
import { spawn } from 'node:child_process';
import { mkdtemp, mkdir, writeFile, rm, symlink, utimes } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { startServer, safeSegments, chooseEncoding, parseRange } from '../../scripts/serve.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const SECRET = 'top-secret-outside-the-root';

let tmp;
let server;

/// A raw HTTP request: the target is sent byte for byte (fetch would normalise `..`).
function raw(port, target, { method = 'GET', host = '127.0.0.1', headers = {} } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host, port, method, path: target, headers, timeout: 5000 }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on('timeout', () => req.destroy(new Error(`timeout: ${method} ${target}`)));
    req.on('error', reject);
    req.end();
  });
}

/// Some targets (NUL, raw spaces) are refused by Node's client, so send them over a socket.
function rawSocket(port, target) {
  return new Promise((resolve, reject) => {
    const sock = net.connect({ host: '127.0.0.1', port }, () => {
      sock.write(`GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n`);
    });
    const chunks = [];
    sock.setTimeout(5000, () => sock.destroy(new Error('socket timeout')));
    sock.on('data', (c) => chunks.push(c));
    sock.on('end', () => {
      const text = Buffer.concat(chunks).toString('latin1');
      const status = Number(/^HTTP\/1\.1 (\d{3})/.exec(text)?.[1] ?? 0);
      resolve({ status, text });
    });
    sock.on('error', reject);
  });
}

const FILES = {
  'index.html': '<!doctype html><title>root</title>',
  'app.js': 'export const x = 1;',
  'mod.mjs': 'export default 2;',
  'style.css': 'body{}',
  'data.json': '{"a":1}',
  'icon.svg': '<svg xmlns="http://www.w3.org/2000/svg"/>',
  'pic.png': Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
  'table.csv': 'a,b\n1,2\n',
  'engine.wasm': Buffer.from([0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00]),
  'blob.bin': Buffer.from([1, 2, 3]),
  'sub/index.html': '<!doctype html><title>sub</title>',
  'sub/deeper/file.txt': 'deep',
};

before(async () => {
  tmp = await mkdtemp(path.join(tmpdir(), 'serve-test-'));
  const root = path.join(tmp, 'www');
  for (const [name, content] of Object.entries(FILES)) {
    await mkdir(path.dirname(path.join(root, name)), { recursive: true });
    await writeFile(path.join(root, name), content);
  }
  await writeFile(path.join(tmp, 'secret.txt'), SECRET);
  await mkdir(path.join(tmp, 'extra'), { recursive: true });
  await writeFile(path.join(tmp, 'extra', 'lib.js'), 'export const mounted = true;');
  await symlink(path.join(tmp, 'secret.txt'), path.join(root, 'escape.txt'));
  await symlink(path.join(root, 'app.js'), path.join(root, 'inside-link.js'));
  server = await startServer({
    root,
    mounts: { '/pkg/': path.join(tmp, 'extra'), '/missing/': path.join(tmp, 'does-not-exist') },
    headers: { 'Content-Security-Policy': "default-src 'self'" },
  });
});

after(async () => {
  await server?.close();
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

test('url and port: bound to 127.0.0.1 on the chosen free port', () => {
  assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
  assert.ok(server.port > 0);
  assert.equal(server.url, `http://127.0.0.1:${server.port}/`);
});

test('MIME types, bodies and no-cache caching with validators', async () => {
  const expected = {
    '/index.html': 'text/html',
    '/app.js': 'text/javascript',
    '/mod.mjs': 'text/javascript',
    '/style.css': 'text/css',
    '/data.json': 'application/json',
    '/icon.svg': 'image/svg+xml',
    '/pic.png': 'image/png',
    '/table.csv': 'text/csv',
    '/engine.wasm': 'application/wasm',
    '/blob.bin': 'application/octet-stream',
  };
  for (const [target, mime] of Object.entries(expected)) {
    const r = await raw(server.port, target);
    assert.equal(r.status, 200, target);
    assert.equal(r.headers['content-type'].split(';')[0], mime, target);
    // Kept, but revalidated on every use: a rebuilt wasm is never stale.
    assert.equal(r.headers['cache-control'], 'no-cache', target);
    assert.match(r.headers.etag ?? '', /^"[^"]+"$/, target);
    assert.ok(Number.isFinite(Date.parse(r.headers['last-modified'])), target);
    assert.equal(r.headers['content-security-policy'], "default-src 'self'", target);
    const content = FILES[target.slice(1)];
    assert.deepEqual(r.body, Buffer.from(content), target);
  }
  // wasm must be exactly application/wasm for WebAssembly.instantiateStreaming.
  assert.equal((await raw(server.port, '/engine.wasm')).headers['content-type'], 'application/wasm');
});

test('directories serve index.html; a directory without a slash redirects', async () => {
  const rootIndex = await raw(server.port, '/');
  assert.equal(rootIndex.status, 200);
  assert.match(rootIndex.body.toString(), /<title>root<\/title>/);
  assert.match(rootIndex.headers['content-type'], /^text\/html/);
  const sub = await raw(server.port, '/sub/');
  assert.equal(sub.status, 200);
  assert.match(sub.body.toString(), /<title>sub<\/title>/);
  const redirect = await raw(server.port, '/sub');
  assert.equal(redirect.status, 301);
  assert.equal(redirect.headers.location, '/sub/');
  // A directory without index.html is not listed.
  assert.equal((await raw(server.port, '/sub/deeper/')).status, 404);
  // Query strings and fragments are not part of the file name.
  assert.equal((await raw(server.port, '/app.js?v=3')).status, 200);
  assert.equal((await raw(server.port, '/sub/deeper/file.txt')).body.toString(), 'deep');
});

test('404 for missing files, with no-store', async () => {
  for (const target of ['/nope.html', '/sub/nope', '/pkg/nope.js', '/missing/x.js', '/app.js/extra']) {
    const r = await raw(server.port, target);
    assert.equal(r.status, 404, target);
    assert.equal(r.headers['cache-control'], 'no-store', target);
  }
});

test('path traversal attempts are refused and never leak the file outside the root', async () => {
  const attempts = [
    '/../secret.txt',
    '/sub/../../secret.txt',
    '/%2e%2e/secret.txt',
    '/%2E%2E/secret.txt',
    '/.%2e/secret.txt',
    '/%2e%2e%2fsecret.txt',
    '/sub/..%2f..%2fsecret.txt',
    '/..%5csecret.txt',
    '/%5c..%5csecret.txt',
    '/..\\secret.txt',
    `/%2f${encodeURIComponent(path.join(tmp, 'secret.txt').slice(1))}`,
    `/${encodeURIComponent(path.join(tmp, 'secret.txt'))}`,
    `//${path.join(tmp, 'secret.txt').slice(1)}`,
    '/C:/secret.txt',
    '/app.js%00.html',
    '/%00',
    '/%2',
    '/%zz',
    '/pkg/../secret.txt',
    '/pkg/%2e%2e/secret.txt',
    '/escape.txt',
    `http://127.0.0.1/../secret.txt`,
    '*',
  ];
  for (const target of attempts) {
    const r = await raw(server.port, target);
    assert.ok([400, 404].includes(r.status), `${target}: status ${r.status}`);
    assert.ok(!r.body.toString().includes(SECRET), `${target}: leaked the secret`);
  }
  // A literal NUL cannot be sent by Node's client; send it over a socket.
  const nul = await rawSocket(server.port, '/app.js\0');
  assert.ok([400, 404].includes(nul.status), `raw NUL: status ${nul.status}`);
  assert.ok(!nul.text.includes(SECRET));
  // A symlink that stays inside the root is fine.
  assert.equal((await raw(server.port, '/inside-link.js')).status, 200);
});

test('safeSegments: the path checks on their own', () => {
  assert.deepEqual(safeSegments('/a/b.js?x=1#y'), ['a', 'b.js']);
  assert.deepEqual(safeSegments('/a//b/'), ['a', 'b']);
  assert.deepEqual(safeSegments('/a%20b.txt'), ['a b.txt']);
  for (const bad of ['a', '', '/..', '/a/../b', '/%2e%2e', '/a%2fb', '/a%5cb', '/a%00', '//x', '/C:', '/%e0%a4%a']) {
    assert.equal(safeSegments(bad), null, bad);
  }
});

test('HEAD: headers with the length, no body', async () => {
  const get = await raw(server.port, '/engine.wasm');
  const head = await raw(server.port, '/engine.wasm', { method: 'HEAD' });
  assert.equal(head.status, 200);
  assert.equal(head.headers['content-type'], 'application/wasm');
  assert.equal(head.headers['content-length'], String(get.body.length));
  assert.equal(head.body.length, 0);
  const missing = await raw(server.port, '/nope', { method: 'HEAD' });
  assert.equal(missing.status, 404);
  assert.equal(missing.body.length, 0);
});

test('only GET and HEAD', async () => {
  for (const method of ['POST', 'PUT', 'DELETE', 'OPTIONS', 'PATCH']) {
    const r = await raw(server.port, '/index.html', { method });
    assert.equal(r.status, 405, method);
    assert.equal(r.headers.allow, 'GET, HEAD', method);
  }
});

test('mounts: a URL prefix served from another directory', async () => {
  const r = await raw(server.port, '/pkg/lib.js');
  assert.equal(r.status, 200);
  assert.equal(r.body.toString(), 'export const mounted = true;');
  assert.match(r.headers['content-type'], /^text\/javascript/);
});

test('binds only to the host given (127.0.0.2 is refused)', async () => {
  // 127.0.0.2 is another loopback address: a server bound to 127.0.0.1 must not answer.
  await assert.rejects(raw(server.port, '/index.html', { host: '127.0.0.2' }), (e) =>
    ['ECONNREFUSED', 'EADDRNOTAVAIL', 'ENETUNREACH'].includes(e.code),
  );
});

test('CLI: prints the URL and serves until killed', async () => {
  const root = path.join(tmp, 'www');
  const child = spawn(process.execPath, [path.join(REPO, 'scripts/serve.mjs'), '--root', root, '--port', '0', '--mount', `/also/=${root}`], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  try {
    const url = await new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error('serve.mjs printed no URL in 10 s')), 10000);
      let out = '';
      child.stdout.on('data', (c) => {
        out += c;
        const line = out.split('\n')[0];
        if (out.includes('\n')) {
          clearTimeout(timer);
          resolve(line.trim());
        }
      });
      child.on('exit', (code) => reject(new Error(`serve.mjs exited with ${code}`)));
    });
    assert.match(url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
    const port = Number(new URL(url).port);
    const r = await raw(port, '/data.json');
    assert.equal(r.status, 200);
    assert.equal(r.body.toString(), '{"a":1}');
    const mounted = await raw(port, '/also/data.json');
    assert.equal(mounted.status, 200, '--mount serves the directory under its prefix');
    assert.equal(mounted.body.toString(), '{"a":1}');
  } finally {
    child.kill('SIGTERM');
    await new Promise((resolve) => (child.exitCode !== null ? resolve() : child.once('exit', resolve)));
  }
  // A bad argument is an error with a non-zero exit code.
  for (const args of [['--port', 'x'], ['--mount', 'no-equals-sign']]) {
    const bad = spawn(process.execPath, [path.join(REPO, 'scripts/serve.mjs'), ...args], { stdio: 'ignore' });
    const code = await new Promise((resolve) => bad.once('exit', resolve));
    assert.notEqual(code, 0, args.join(' '));
  }
});

/// The wasm of the real build when there is one (so the sizes are real), else a stand-in.
const REAL_WASM = path.join(REPO, 'www', 'pkg', 'smcts_dogfight_bg.wasm');

test('compression follows Accept-Encoding; the bytes are the same after decompression', async () => {
  assert.equal(chooseEncoding('gzip, deflate, br'), 'br');
  assert.equal(chooseEncoding('gzip, deflate'), 'gzip');
  assert.equal(chooseEncoding('br;q=0, gzip;q=0.5'), 'gzip');
  assert.equal(chooseEncoding('*'), 'br');
  assert.equal(chooseEncoding('*, br;q=0'), 'gzip');
  assert.equal(chooseEncoding('identity'), 'identity');
  assert.equal(chooseEncoding(undefined), 'identity');
  const big = path.join(tmp, 'www', 'big.js');
  const text = `// ${'the same line again and again\n'.repeat(2000)}export const n = 1;\n`;
  await writeFile(big, text);
  const decode = { br: zlib.brotliDecompressSync, gzip: zlib.gunzipSync };
  for (const [accept, coding] of [['gzip, deflate, br', 'br'], ['gzip, deflate', 'gzip'], ['', undefined], ['br;q=0, gzip;q=0', undefined]]) {
    for (const target of ['/big.js', '/engine.wasm', '/style.css', '/index.html', '/data.json', '/icon.svg']) {
      const r = await raw(server.port, target, { headers: { 'Accept-Encoding': accept } });
      assert.equal(r.status, 200, `${target} ${accept}`);
      assert.equal(r.headers['content-encoding'], coding, `${target} with Accept-Encoding "${accept}"`);
      assert.equal(r.headers.vary, 'Accept-Encoding', target);
      assert.equal(r.headers['content-length'], String(r.body.length), target);
      const body = coding ? decode[coding](r.body) : r.body;
      const want = target === '/big.js' ? Buffer.from(text) : Buffer.from(FILES[target.slice(1)]);
      assert.deepEqual(body, want, `${target} ${accept}: the bytes after decompression`);
    }
  }
  const small = (await raw(server.port, '/big.js', { headers: { 'Accept-Encoding': 'br' } })).body.length;
  assert.ok(small < text.length / 10, `compressed ${small} bytes of ${text.length}`);
  // Already-compressed formats go as they are, and do not vary.
  const png = await raw(server.port, '/pic.png', { headers: { 'Accept-Encoding': 'gzip, br' } });
  assert.equal(png.headers['content-encoding'], undefined);
  assert.equal(png.headers.vary, undefined);
  // A compressed representation has its own tag.
  const tags = new Set();
  for (const accept of ['br', 'gzip', '']) tags.add((await raw(server.port, '/engine.wasm', { headers: { 'Accept-Encoding': accept } })).headers.etag);
  assert.equal(tags.size, 3, `one ETag per coding: ${[...tags]}`);
  // HEAD gives the length of what GET would send, in the same coding.
  const head = await raw(server.port, '/big.js', { method: 'HEAD', headers: { 'Accept-Encoding': 'gzip' } });
  assert.equal(head.headers['content-encoding'], 'gzip');
  assert.equal(head.headers['content-length'], String((await raw(server.port, '/big.js', { headers: { 'Accept-Encoding': 'gzip' } })).body.length));
  assert.equal(head.body.length, 0);
});

test('a changed file is compressed again (the cache follows the mtime)', async () => {
  const file = path.join(tmp, 'www', 'changing.js');
  await writeFile(file, 'export const v = "first";\n'.repeat(50));
  const first = await raw(server.port, '/changing.js', { headers: { 'Accept-Encoding': 'gzip' } });
  await writeFile(file, 'export const v = "second";\n'.repeat(50));
  await utimes(file, new Date(), new Date(Date.now() + 5000));
  const second = await raw(server.port, '/changing.js', { headers: { 'Accept-Encoding': 'gzip' } });
  assert.match(zlib.gunzipSync(second.body).toString(), /second/);
  assert.notEqual(first.headers.etag, second.headers.etag);
});

test('validators: If-None-Match and If-Modified-Since give 304 without a body', async () => {
  for (const accept of ['gzip', '']) {
    const r = await raw(server.port, '/app.js', { headers: { 'Accept-Encoding': accept } });
    const again = await raw(server.port, '/app.js', { headers: { 'Accept-Encoding': accept, 'If-None-Match': r.headers.etag } });
    assert.equal(again.status, 304, accept);
    assert.equal(again.body.length, 0);
    assert.equal(again.headers.etag, r.headers.etag);
    assert.equal(again.headers['cache-control'], 'no-cache');
    assert.equal(again.headers['access-control-allow-origin'], '*');
    // Weak comparison, lists and `*`.
    assert.equal((await raw(server.port, '/app.js', { headers: { 'Accept-Encoding': accept, 'If-None-Match': `"x", W/${r.headers.etag}` } })).status, 304);
    assert.equal((await raw(server.port, '/app.js', { headers: { 'If-None-Match': '*' } })).status, 304);
    // Another tag (another file version, or another coding) gets the file.
    const other = await raw(server.port, '/app.js', { headers: { 'Accept-Encoding': accept, 'If-None-Match': '"stale"' } });
    assert.equal(other.status, 200);
    assert.equal(other.body.length > 0, true);
    const since = await raw(server.port, '/app.js', { headers: { 'If-Modified-Since': r.headers['last-modified'] } });
    assert.equal(since.status, 304);
    const before = new Date(Date.parse(r.headers['last-modified']) - 60_000).toUTCString();
    assert.equal((await raw(server.port, '/app.js', { headers: { 'If-Modified-Since': before } })).status, 200);
  }
  const gz = await raw(server.port, '/app.js', { headers: { 'Accept-Encoding': 'gzip' } });
  const plainWithGzTag = await raw(server.port, '/app.js', { headers: { 'If-None-Match': gz.headers.etag } });
  assert.equal(plainWithGzTag.status, 200, 'the tag of the gzip body does not validate the plain one');
  // Errors are never kept.
  assert.equal((await raw(server.port, '/nope.js')).headers['cache-control'], 'no-store');
});

test('Range: one byte range of the uncompressed file, 416 past the end', async () => {
  assert.deepEqual(parseRange('bytes=0-3', 10), { start: 0, end: 3 });
  assert.deepEqual(parseRange('bytes=4-', 10), { start: 4, end: 9 });
  assert.deepEqual(parseRange('bytes=-3', 10), { start: 7, end: 9 });
  assert.deepEqual(parseRange('bytes=5-100', 10), { start: 5, end: 9 });
  assert.equal(parseRange('bytes=10-', 10), 'unsatisfiable');
  assert.equal(parseRange('bytes=0-1,4-5', 10), null);
  assert.equal(parseRange('items=0-1', 10), null);
  assert.equal(parseRange(undefined, 10), null);
  const whole = FILES['engine.wasm'];
  const r = await raw(server.port, '/engine.wasm', { headers: { Range: 'bytes=2-5', 'Accept-Encoding': 'gzip, br' } });
  assert.equal(r.status, 206);
  assert.equal(r.headers['content-range'], `bytes 2-5/${whole.length}`);
  assert.equal(r.headers['content-encoding'], undefined);
  assert.deepEqual(r.body, whole.subarray(2, 6));
  const head = await raw(server.port, '/engine.wasm', { method: 'HEAD', headers: { Range: 'bytes=-2' } });
  assert.equal(head.status, 206);
  assert.equal(head.headers['content-length'], '2');
  assert.equal(head.body.length, 0);
  const past = await raw(server.port, '/engine.wasm', { headers: { Range: 'bytes=100-' } });
  assert.equal(past.status, 416);
  assert.equal(past.headers['content-range'], `bytes */${whole.length}`);
  // If-Range with an old tag: the whole (current) file.
  const stale = await raw(server.port, '/engine.wasm', { headers: { Range: 'bytes=2-5', 'If-Range': '"old"' } });
  assert.equal(stale.status, 200);
  assert.deepEqual(stale.body, whole);
  const png = await raw(server.port, '/pic.png', { headers: { Range: 'bytes=1-3' } });
  assert.equal(png.status, 206);
  assert.deepEqual(png.body, FILES['pic.png'].subarray(1, 4));
});

test('CORS: every file and error may be read from another origin', async () => {
  for (const target of ['/app.js', '/engine.wasm', '/style.css', '/index.html', '/pic.png', '/nope.js']) {
    const r = await raw(server.port, target, { headers: { Origin: 'http://127.0.0.1:1' } });
    assert.equal(r.headers['access-control-allow-origin'], '*', target);
    assert.equal(r.headers['access-control-allow-credentials'], undefined, target);
  }
  // A server given its own policy sends that one instead.
  const strict = await startServer({ root: path.join(tmp, 'www'), headers: { 'Access-Control-Allow-Origin': 'https://course.example' } });
  try {
    assert.equal((await raw(strict.port, '/app.js')).headers['access-control-allow-origin'], 'https://course.example');
  } finally {
    await strict.close();
  }
});

test('the real wasm: application/wasm, compressed to well under half', { skip: !existsSync(REAL_WASM) && 'no www/pkg build' }, async () => {
  const pkg = await startServer({ root: path.join(REPO, 'www') });
  try {
    const bytes = readFileSync(REAL_WASM);
    for (const [accept, decode] of [['br', zlib.brotliDecompressSync], ['gzip', zlib.gunzipSync]]) {
      const r = await raw(pkg.port, '/pkg/smcts_dogfight_bg.wasm', { headers: { 'Accept-Encoding': accept } });
      assert.equal(r.headers['content-type'], 'application/wasm');
      assert.equal(r.headers['content-encoding'], accept);
      assert.ok(r.body.length < bytes.length / 2, `${accept}: ${r.body.length} of ${bytes.length} bytes`);
      assert.ok(decode(r.body).equals(bytes), accept);
      process.stdout.write(`FIGURE: wasm ${accept} = ${r.body.length} bytes (of ${bytes.length})\n`);
    }
  } finally {
    await pkg.close();
  }
});
