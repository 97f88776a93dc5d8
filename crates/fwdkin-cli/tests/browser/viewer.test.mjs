// `fwdkin view` in a real browser: headless Chromium (Debian's `chromium`)
// driven by playwright-core, against `fwdkin view --port 0 --no-open`.
//
//   FWDKIN=target/debug/fwdkin CHROMIUM=/usr/bin/chromium npm test
//
// Poses are checked against `fwdkin fk` run separately for the same q.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import http from 'node:http';
import { chromium } from 'playwright-core';
import { startViewer, launchBrowser, repoRoot, fwdkinBinary } from './harness.mjs';

const MESH_URDF = `${repoRoot}/crates/fwdkin-cli/tests/data/viewer/viewer_test/urdf/meshes.urdf`;
const HOSTILE = '<img src=x onerror="window.pwned=1">';

let browser;
const servers = [];

before(async () => {
  browser = await launchBrowser(chromium);
});

after(async () => {
  await browser?.close();
  servers.forEach((s) => s.stop());
});

async function viewer(model, args = []) {
  const s = await startViewer(model, args);
  servers.push(s);
  return s;
}

// Opens the page, collecting console errors; resolves when drawn and all meshes are in.
async function open(b, url) {
  const page = await b.newPage({ viewport: { width: 1200, height: 800 } });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 15000 });
  await page.waitForFunction(() => (document.body.dataset.meshesPending || '0') === '0');
  await settle(page);
  return { page, errors };
}

// Waits for the newest pose to be fetched and drawn.
async function settle(page) {
  await page.waitForFunction(
    () => document.body.dataset.busy === '0' && document.body.dataset.drawn === document.body.dataset.updates,
  );
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

// Counts canvas pixels per colour class, with their mean screen row.
function countColours(page) {
  return page.evaluate(() => {
    const src = document.getElementById('canvas');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const out = { red: [0, 0], green: [0, 0], blue: [0, 0], yellow: [0, 0] };
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      const row = Math.floor(i / 4 / c.width);
      let k = null;
      if (r > 60 && r > 3 * g && r > 3 * b) k = 'red';
      else if (g > 60 && g > 3 * r && g > 3 * b) k = 'green';
      else if (b > 60 && b > 2.5 * r && b > 2 * g) k = 'blue';
      else if (r > 90 && g > 80 && r > 3 * b && g > 3 * b) k = 'yellow';
      if (k) {
        out[k][0] += 1;
        out[k][1] += row;
      }
    }
    for (const k in out) out[k] = { pixels: out[k][0], row: out[k][0] ? out[k][1] / out[k][0] : null };
    return out;
  });
}

function fk(model, q, extra = []) {
  const text = execFileSync(
    fwdkinBinary,
    ['fk', model, '--q', q.join(','), '--format', 'json', ...extra],
    { encoding: 'utf8' },
  );
  return JSON.parse(text);
}

function readout(page, id) {
  return page.$$eval(`#${id} td`, (cells) => cells.map((c) => Number(c.dataset.value)));
}

function closeTo(actual, expected, tol, what) {
  assert.equal(actual.length, expected.length, what);
  actual.forEach((v, i) => assert.ok(Math.abs(v - expected[i]) <= tol, `${what}[${i}]: ${v} vs ${expected[i]}`));
}

test('the mesh robot loads without console errors and draws STL, OBJ and DAE meshes', async () => {
  const s = await viewer(MESH_URDF);
  const { page, errors } = await open(browser, s.url);
  assert.equal(await page.getAttribute('body', 'data-renderer'), 'webgl');
  // Triads off: their red/green/blue would count as mesh colours.
  await page.uncheck('#all-triads');
  await settle(page);
  const c = await countColours(page);
  for (const k of ['red', 'green', 'yellow', 'blue']) assert.ok(c[k].pixels > 300, `${k} mesh pixels: ${JSON.stringify(c)}`);
  // The chain stands upright: binary STL (red) below ASCII STL (green) below OBJ below DAE (blue).
  assert.ok(c.red.row > c.green.row && c.green.row > c.yellow.row && c.yellow.row > c.blue.row, JSON.stringify(c));
  // The other frame controls: skeleton, one triad with its name, names, fit.
  const canvas = () => page.evaluate(() => document.getElementById('canvas').toDataURL());
  const plain = await canvas();
  await page.check('#skeleton');
  await settle(page);
  assert.notEqual(await canvas(), plain, 'the skeleton box draws nothing');
  await page.uncheck('#skeleton');
  await page.check('#frames input[data-frame="2"]');
  await settle(page);
  const visibleLabels = () =>
    page.$$eval('#labels-layer div', (ls) => ls.filter((l) => l.style.display !== 'none').map((l) => l.textContent));
  assert.ok((await visibleLabels()).includes('stl_ascii'), String(await visibleLabels()));
  await page.uncheck('#names');
  await settle(page);
  assert.ok(!(await visibleLabels()).includes('stl_ascii'));
  await page.uncheck('#frames input[data-frame="2"]');
  await page.mouse.move(800, 400);
  await page.mouse.wheel(0, 2000); // zoom out
  await settle(page);
  const zoomed = await canvas();
  await page.click('#fit');
  await settle(page);
  assert.notEqual(await canvas(), zoomed, 'fit does not move the camera');
  assert.equal(await canvas(), plain, 'fit does not return to the fitted view');
  assert.deepEqual(errors, []);
  // The missing mesh is listed in the page.
  const warnings = await page.textContent('#warnings');
  assert.match(warnings, /does_not_exist\.stl/);
  // ... and on the terminal.
  assert.match(s.stderr(), /does_not_exist\.stl/);
  // A hostile link name is shown as text, never run as HTML.
  const names = await page.$$eval('#frames label', (ls) => ls.map((l) => l.textContent.trim()));
  assert.ok(names.includes(HOSTILE), names.join('|'));
  assert.equal(await page.evaluate(() => window.pwned), undefined);
  assert.equal(await page.$$eval('#panel img, #labels-layer img', (x) => x.length), 0);
  await page.close();
});

test('a slider moves the robot; the readout equals fwdkin fk to 1e-9; the URL keeps q', async () => {
  const model = 'builtin:puma560';
  const s = await viewer(model);
  const { page, errors } = await open(browser, s.url);
  const before = await page.evaluate(() => document.getElementById('canvas').toDataURL());
  const readBefore = await readout(page, 'readout-quat');
  // Keyboard: focus the second joint's slider and step it.
  await page.focus('#q1');
  for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
  await page.focus('#q2');
  for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowLeft');
  await page.fill('[aria-label="q5 value"]', '0.7');
  await page.press('[aria-label="q5 value"]', 'Enter');
  await settle(page);
  const after = await page.evaluate(() => document.getElementById('canvas').toDataURL());
  assert.notEqual(after, before, 'the drawn robot did not change');
  const q = (await page.evaluate(() => new URLSearchParams(location.search).get('q'))).split(',').map(Number);
  assert.ok(q[1] > 0 && q[2] < 0 && q[4] === 0.7, `q = ${q}`);
  const quat = await readout(page, 'readout-quat');
  assert.notDeepEqual(quat, readBefore);
  const ref = fk(model, q, ['--repr', 'quat']).frames.tool;
  closeTo(quat, [...ref.p, ...ref.quat], 1e-9, 'p + quaternion');
  const matrix = await readout(page, 'readout-matrix');
  closeTo(matrix, fk(model, q).frames.tool.flat(), 1e-9, 'matrix');
  const rpy = await readout(page, 'readout-rpy');
  closeTo(rpy, fk(model, q, ['--repr', 'rpy']).frames.tool.rpy, 1e-9, 'rpy');
  // Relative to another frame.
  await page.selectOption('#relative', { label: 'link2' });
  await settle(page);
  const rel = fk(model, q, ['--repr', 'quat', '--relative-to', 'link2']).frames.tool;
  closeTo(await readout(page, 'readout-quat'), [...rel.p, ...rel.quat], 1e-9, 'link2_T_tool');
  // The URL reproduces the view.
  const link = page.url();
  const { page: again } = await open(browser, link);
  assert.deepEqual(await readout(again, 'readout-quat'), await readout(page, 'readout-quat'));
  assert.equal(await again.inputValue('[aria-label="q5 value"]'), '0.7');
  // Degrees: the fields show degrees, q stays the same.
  await again.check('#deg');
  await settle(again);
  assert.equal(Number(await again.inputValue('[aria-label="q5 value"]')).toFixed(6), ((0.7 * 180) / Math.PI).toFixed(6));
  // Reset to zero.
  await again.click('#reset');
  await settle(again);
  const zero = fk(model, [0, 0, 0, 0, 0, 0], ['--repr', 'quat', '--relative-to', 'link2']).frames.tool;
  closeTo(await readout(again, 'readout-quat'), [...zero.p, ...zero.quat], 1e-9, 'q = 0');
  // The workspace cloud of the selected frame.
  await again.click('#workspace');
  await again.waitForFunction(() => /samples of tool/.test(document.getElementById('ws-status').textContent));
  assert.deepEqual(errors, []);
  await page.close();
  await again.close();
});

function rawGet(url, path) {
  const u = new URL(url);
  return new Promise((resolve, reject) => {
    http
      .get({ host: u.hostname, port: u.port, path }, (r) => {
        r.resume();
        resolve(r.statusCode);
      })
      .on('error', reject);
  });
}

test('requests outside the served files get 404', async () => {
  const s = await viewer(MESH_URDF);
  for (const path of [
    '/Cargo.toml',
    '/../Cargo.toml',
    '/%2e%2e/%2e%2e/Cargo.toml',
    '/mesh/0/..%2F..%2Fpackage.xml',
    '/mesh/0/../../package.xml',
    '/mesh/0/%2Fetc%2Fpasswd',
    '/mesh/99/cube.obj',
    '/assets/../viewer.js',
  ]) {
    assert.equal(await rawGet(s.url, path), 404, path);
  }
  assert.equal(await rawGet(s.url, '/mesh/0/cube_binary.stl'), 200);
  const page = await browser.newPage();
  const r = await page.goto(`${s.url}etc/passwd`);
  assert.equal(r.status(), 404);
  await page.close();
});

test('without WebGL the page says it shows the 2-D fallback', async () => {
  const s = await viewer('builtin:puma560');
  const noGl = await launchBrowser(chromium, ['--disable-webgl', '--disable-3d-apis']);
  try {
    const { page, errors } = await open(noGl, s.url);
    assert.equal(await page.getAttribute('body', 'data-renderer'), '2d');
    assert.ok(await page.isVisible('#fallback'));
    assert.match(await page.textContent('#fallback'), /WebGL is not available.*2-D fallback/);
    await page.focus('#q0');
    await page.keyboard.press('PageUp');
    await settle(page);
    const q = (await page.evaluate(() => new URLSearchParams(location.search).get('q'))).split(',').map(Number);
    const ref = fk('builtin:puma560', q, ['--repr', 'quat']).frames.tool;
    closeTo(await readout(page, 'readout-quat'), [...ref.p, ...ref.quat], 1e-9, 'fallback readout');
    assert.deepEqual(errors, []);
  } finally {
    await noGl.close();
  }
});
