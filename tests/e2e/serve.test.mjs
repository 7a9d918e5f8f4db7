/// Tests of scripts/serve.mjs: MIME types, caching, index files, 404, path traversal,
/// methods, mounts, extra headers, the bound host and the CLI.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import net from 'node:net';
import { spawn } from 'node:child_process';
import { mkdtemp, mkdir, writeFile, rm, symlink } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { startServer, safeSegments } from '../../scripts/serve.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const SECRET = 'top-secret-outside-the-root';

let tmp;
let server;

/// A raw HTTP request: the target is sent byte for byte (fetch would normalise `..`).
function raw(port, target, { method = 'GET', host = '127.0.0.1' } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host, port, method, path: target, timeout: 5000 }, (res) => {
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

test('MIME types, bodies and no-store caching', async () => {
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
    assert.equal(r.headers['cache-control'], 'no-store', target);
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
