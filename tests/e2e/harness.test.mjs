/// The harness against its own fixture page (tests/e2e/fixtures/): that it loads a
/// page cleanly, that each kind of problem is caught (so `assertClean` can fail), that
/// screenshots are written, that waits are bounded, that the wasm package runs in a
/// module worker, and that the main-thread probe tells a busy worker from a busy page.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, stat } from 'node:fs/promises';
import path from 'node:path';

import { useBrowser, REPO, withTimeout, digest, BROWSER, chromiumOnly } from './harness.mjs';

const env = useBrowser({
  root: path.join(REPO, 'tests', 'e2e', 'fixtures'),
  mounts: { '/pkg/': path.join(REPO, 'www', 'pkg') },
});

/// The fixture's version from Cargo.toml, to check the worker really ran the package.
async function crateVersion() {
  const toml = await readFile(path.join(REPO, 'Cargo.toml'), 'utf8');
  return /^version\s*=\s*"([^"]+)"/m.exec(toml)[1];
}

/// Opens the fixture and waits for its worker's wasm.
async function openFixture() {
  const s = await env.open('');
  await s.evaluate(() => window.fixture.ready, undefined, 20_000, 'fixture.ready');
  return s;
}

test('the fixture loads cleanly; the wasm package runs in a module worker', async () => {
  const s = await openFixture();
  assert.equal(await s.evaluate(() => window.fixture.version()), await crateVersion());
  assert.ok(['left', 'hold', 'right'].includes(await s.evaluate(() => window.fixture.decide())));
  // The wasm file was fetched from our server (served as application/wasm, else
  // instantiateStreaming would have failed and the decision above with it).
  assert.ok(s.requests.some((u) => u.endsWith('/pkg/smcts_dogfight_bg.wasm')), s.requests.join('\n'));
  s.assertClean();
});

test('a screenshot is written to tests/artifacts/', async () => {
  const s = await openFixture();
  const file = await s.screenshot('harness-fixture');
  // Firefox's screenshots are told apart from Chromium's by their name.
  const name = BROWSER === 'chromium' ? 'harness-fixture.png' : `harness-fixture-${BROWSER}.png`;
  assert.equal(file, path.join(REPO, 'tests', 'artifacts', name));
  const bytes = await readFile(file);
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  assert.ok((await stat(file)).size > 1000);
});

test('console errors and warnings of the page are caught', async () => {
  const s = await openFixture();
  await s.evaluate(() => {
    window.fixture.warn('fixture warning 1');
    window.fixture.error('fixture error 2');
  });
  await s.waitFor(() => true, undefined, { what: 'a frame' });
  assert.throws(() => s.assertClean(), (e) => /fixture warning 1/.test(e.message) && /fixture error 2/.test(e.message));
  // Allowing exactly those messages makes it pass: the filter is by message.
  s.assertClean({ allowConsole: ['fixture warning 1', /fixture error \d/] });
});

test('console errors of a worker are caught', async () => {
  const s = await openFixture();
  await s.evaluate(() => window.fixture.workerError('worker says error 7'));
  await s.waitFor(() => true, undefined, { what: 'a frame' });
  assert.throws(() => s.assertClean(), /worker says error 7/);
});

test('uncaught exceptions of the page and of a worker are caught', async () => {
  const s = await openFixture();
  await s.evaluate(() => window.fixture.throwLater('page boom 3'));
  await s.evaluate(() => window.fixture.workerThrow('worker boom 4'));
  const t0 = Date.now();
  while (s.pageErrors.length < 2 && Date.now() - t0 < 5000) await new Promise((r) => setTimeout(r, 50));
  const messages = s.pageErrors.map((e) => e.message).join(' | ');
  assert.match(messages, /page boom 3/);
  assert.match(messages, /worker boom 4/);
  assert.throws(() => s.assertClean(), /uncaught: .*boom/);
});

test('failed requests (404) are caught', async () => {
  const s = await openFixture();
  assert.equal(await s.evaluate(() => window.fixture.fetchMissing()), 404);
  assert.throws(() => s.assertClean(), /no-such-file\.json \(HTTP 404\)/);
});

test('requests to other origins are blocked and reported', chromiumOnly('request routing blocks other origins'), async () => {
  const s = await openFixture();
  const outcome = await s.evaluate(() =>
    fetch('http://127.0.0.1:9/elsewhere').then(
      () => 'fetched',
      () => 'blocked',
    ),
  );
  assert.equal(outcome, 'blocked');
  assert.throws(() => s.assertClean(), /elsewhere/);
});

test('dialogs are dismissed and reported', async () => {
  const s = await openFixture();
  await s.evaluate(() => alert('fixture alert 5'));
  assert.deepEqual(s.dialogs, [{ type: 'alert', message: 'fixture alert 5' }]);
  assert.throws(() => s.assertClean(), /fixture alert 5/);
});

test('every wait is bounded', async () => {
  const s = await openFixture();
  const t0 = Date.now();
  await assert.rejects(s.evaluate(() => window.fixture.hang(), undefined, 300, 'hang'), /timed out after 300 ms: hang/);
  await assert.rejects(s.waitFor(() => false, undefined, { timeout: 300, what: 'never' }), /waiting for never/);
  await assert.rejects(withTimeout(new Promise(() => {}), 100, 'never'), /timed out/);
  // No window.dogfight on the fixture: ready() must give up, not hang.
  await assert.rejects(s.ready(500), /window\.dogfight/);
  assert.ok(Date.now() - t0 < 5000, `the bounded waits took ${Date.now() - t0} ms`);
});

test('canvas pixels and a data attribute change on a click', async () => {
  const s = await openFixture();
  const canvasHash = async () => digest(await s.evaluate(() => document.querySelector('[data-testid="arena"]').toDataURL()));
  const before = await canvasHash();
  await s.byTestId('step').click();
  await s.byTestId('step').click();
  assert.equal(await s.byTestId('status').getAttribute('data-maneuvers'), '2');
  assert.notEqual(await canvasHash(), before);
  s.assertClean();
});

test('the probe: a busy worker leaves the main thread free; a busy main thread is seen', async () => {
  const s = await openFixture();
  // The machine's other load (other test files, the other browser) can stall the main
  // thread on its own: the free case is measured again, up to 3 times, until it is clean.
  let free;
  let freeProbe;
  for (let attempt = 1; attempt <= 3; attempt++) {
    await s.startProbe();
    free = await s.evaluate(async () => {
      const t0 = performance.now();
      await window.fixture.workerBusy(600);
      return { t0, t1: performance.now() };
    });
    freeProbe = await s.stopProbe(free.t0, free.t1);
    if (freeProbe.maxTimeoutGapMs < 50 && freeProbe.longTasks.length === 0) break;
  }
  assert.ok(free.t1 - free.t0 >= 590, `worker busy for ${free.t1 - free.t0} ms`);
  // Firefox has no longtask entries: there the heartbeat gaps alone tell.
  if (BROWSER === 'chromium') {
    assert.equal(freeProbe.longTaskUnsupported, false, 'longtask entries are observable');
    assert.deepEqual(freeProbe.longTasks, [], 'no long task while only the worker works');
  }
  assert.ok(freeProbe.maxTimeoutGapMs < 50, `timeout gap ${freeProbe.maxTimeoutGapMs} ms`);
  assert.ok(freeProbe.timeoutTicks > 20, `only ${freeProbe.timeoutTicks} heartbeats`);

  await s.startProbe();
  const busy = await s.evaluate(async () => {
    // Let the heartbeat tick first, then block: the gap and the long task must show.
    await new Promise((r) => setTimeout(r, 50));
    const t0 = performance.now();
    window.fixture.mainBusy(200);
    await new Promise((r) => setTimeout(r, 50));
    return { t0, t1: performance.now() };
  });
  const busyProbe = await s.stopProbe(busy.t0, busy.t1);
  assert.ok(busyProbe.maxTimeoutGapMs >= 190, `timeout gap ${busyProbe.maxTimeoutGapMs} ms`);
  if (BROWSER === 'chromium') assert.ok(busyProbe.longTasks.some((lt) => lt.duration >= 190), JSON.stringify(busyProbe.longTasks));
  s.assertClean();
});
