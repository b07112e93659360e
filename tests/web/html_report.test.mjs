// The --html pages of tune, lod and rd: each must open from file:// in headless Chromium with no
// network request, no page or console error, and signal readiness (body.dataset.ready) once every
// viewer has drawn. The tune page draws at least two WebGL canvases, the pages draw something
// (screenshots are not mostly background), and moving the LOD slider changes the picture.
// Screenshots are kept in build/html-report-screenshots/.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { createRequire } from 'node:module';
import { chromiumPath, jodtune, missingWebTools, repoRoot, run, sharedAssetsDir, webTools } from './lib.mjs';

const require = createRequire(path.join(webTools, 'package.json'));
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-html-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const shots = path.join(process.env.JODTUNE_BINARY ? path.dirname(process.env.JODTUNE_BINARY) : path.join(repoRoot, 'build'),
  'html-report-screenshots');
fs.mkdirSync(shots, { recursive: true });

// Pages whose screenshot the README shows (half size).
const readmeNames = /^(tune|lod|rd)_(duck|spot)$/;

function requireTools() {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
}

let ownPaths = null;
async function ownAssets() {
  if (ownPaths) return ownPaths;
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const r = await run(maker, [path.join(tmp, 'own')]);
  assert.equal(r.code, 0, r.stderr);
  ownPaths = r.stdout.trim().split('\n');
  return ownPaths;
}

async function texturedGrid() {
  const grid = (await ownAssets()).find((f) => f.includes('textured_grid'));
  assert.ok(grid, 'make_test_assets wrote no textured grid');
  return grid;
}

// A bumpy sphere as OBJ (a bare mesh, not flat, so its QEM levels need growing swap distances).
function bumpySphere() {
  const file = path.join(tmp, 'bumpy_sphere.obj');
  const rows = 40, cols = 80;
  const lines = [];
  for (let i = 0; i <= rows; i++) {
    const t = Math.PI * i / rows;
    for (let j = 0; j < cols; j++) {
      const f = 2 * Math.PI * j / cols;
      const r = 1 + 0.08 * Math.sin(6 * t) * Math.sin(5 * f);
      lines.push(`v ${r * Math.sin(t) * Math.cos(f)} ${r * Math.cos(t)} ${r * Math.sin(t) * Math.sin(f)}`);
    }
  }
  const id = (i, j) => i * cols + (j % cols) + 1;
  for (let i = 0; i < rows; i++) {
    for (let j = 0; j < cols; j++) {
      if (i > 0) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i, j + 1)}`);
      if (i < rows - 1) lines.push(`f ${id(i, j + 1)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`);
    }
  }
  fs.writeFileSync(file, lines.join('\n') + '\n');
  return file;
}

// Share of pixels that differ from the top-left pixel (the page background) in a PNG screenshot.
async function coverage(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) n++;
    }
    return n / (d.length / 4);
  }, png.toString('base64'));
}

// Opens `file` and waits for readiness; returns {browser, page, errors, refused, canvases}.
async function openPage(file, timeoutMs = 120000) {
  const puppeteer = (await import(pathToFileURL(require.resolve('puppeteer-core')).href)).default;
  const browser = await puppeteer.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--headless=new'],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1000 });
  const errors = [];
  const refused = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  await page.setRequestInterception(true);
  // file: is the page; data: and blob: are the page's own bytes (modules, textures). Nothing else.
  page.on('request', (r) => {
    const u = r.url();
    if (/^(file|data|blob):/.test(u)) r.continue();
    else {
      refused.push(u);
      r.abort();
    }
  });
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: timeoutMs });
  try {
    await page.waitForFunction(() => document.body.dataset.ready === '1', { timeout: timeoutMs });
  } catch (e) {
    await browser.close();
    throw new Error(`${file}: not ready within ${timeoutMs} ms; errors: ${errors.join(' | ')}`);
  }
  const canvases = await page.evaluate(() => [...document.querySelectorAll('canvas')]
    .filter((c) => c.getContext('webgl2') || c.getContext('webgl')).length);
  return { browser, page, errors, refused, canvases };
}

async function checkPage(file, name, minCanvases) {
  const p = await openPage(file);
  try {
    assert.deepEqual(p.errors, [], `${name}: page errors`);
    assert.deepEqual(p.refused, [], `${name}: network requests`);
    assert.ok(p.canvases >= minCanvases, `${name}: ${p.canvases} WebGL canvases, want >= ${minCanvases}`);
    const png = await p.page.screenshot({ fullPage: false });
    fs.writeFileSync(path.join(shots, `${name}.png`), png);
    if (readmeNames.test(name)) {
      const vp = p.page.viewport();
      const small = await p.page.screenshot({ clip: { x: 0, y: 0, width: vp.width, height: vp.height, scale: 0.5 } });
      fs.writeFileSync(path.join(shots, `readme_${name}.png`), small);
    }
    const covered = await coverage(p.page, png);
    assert.ok(covered > 0.05, `${name}: only ${(covered * 100).toFixed(1)}% of the screenshot is not background`);
    return p;
  } catch (e) {
    await p.browser.close();
    throw e;
  }
}

async function tunePage(input, name) {
  const html = path.join(tmp, `${name}.html`);
  const r = await jodtune(['tune', input, '--html', html, '--qp', '10:12', '--ratios', '1,0.5', '--best-effort', '--quiet'],
    { timeoutMs: 600000 });
  assert.equal(r.code, 0, r.stderr);
  const p = await checkPage(html, name, 2);
  const rows = await p.page.evaluate(() => document.querySelectorAll('table tbody tr').length);
  const points = await p.page.evaluate(() => document.querySelectorAll('svg circle').length);
  const chosen = await p.page.evaluate(() => document.querySelectorAll('svg circle.chosen-point').length);
  // Linked cameras: dragging in the first viewer turns the second.
  const second = () => p.page.evaluate(() => document.querySelectorAll('canvas')[1].toDataURL());
  const secondBefore = await second();
  const box = await (await p.page.$('canvas')).boundingBox();
  await p.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await p.page.mouse.down();
  await p.page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 8 });
  await p.page.mouse.up();
  assert.notEqual(await second(), secondBefore, `${name}: a drag in one viewer moves the other`);
  await p.page.click('button');  // reset view
  // Hovering a chart point names it.
  await p.page.hover('svg circle.chosen-point');
  const readouts = await p.page.$$eval('.readout', (es) => es.map((e) => e.textContent).join(' | '));
  assert.match(readouts, /ratio [\d.]+, qp \d+, [\d,]+ B, JOD .*\(chosen\)/, `${name}: hover readout`);
  const toggle = await p.page.$('#heat-toggle');
  assert.ok(toggle, `${name}: a heat-map toggle`);
  const before = await p.page.screenshot();
  await toggle.click();
  await new Promise((res) => setTimeout(res, 300));
  const after = await p.page.screenshot();
  fs.writeFileSync(path.join(shots, `${name}_heat.png`), after);
  const errors = p.errors.slice();
  await p.browser.close();
  assert.ok(!before.equals(after), `${name}: the heat-map toggle changes the picture`);
  assert.deepEqual(errors, [], `${name}: page errors after the toggle`);
  assert.ok(rows >= 4, `${name}: ${rows} table rows`);
  assert.ok(points >= 2, `${name}: ${points} chart points`);
  assert.equal(chosen, 1, `${name}: the chosen point is marked`);
}

test('tune --html: viewers, chart and table of the textured grid', { timeout: 600000 }, async () => {
  requireTools();
  await tunePage(await texturedGrid(), 'tune');
});

async function lodPage(input, name, extra = []) {
  const html = path.join(tmp, `${name}.html`);
  const r = await jodtune(['lod', input, '--html', html, '--ratios', '1,0.25,0.0625', '--quiet', ...extra],
    { timeoutMs: 600000 });
  assert.equal(r.code, 0, r.stderr);
  const p = await checkPage(html, name, 1);
  try {
    const before = await p.page.screenshot();
    const readBefore = await p.page.$eval('#lod-readout', (e) => e.textContent);
    await p.page.$eval('#distance', (s) => {
      s.value = s.max;
      s.dispatchEvent(new Event('input'));
    });
    await new Promise((res) => setTimeout(res, 300));
    const after = await p.page.screenshot();
    fs.writeFileSync(path.join(shots, `${name}_far.png`), after);
    const readAfter = await p.page.$eval('#lod-readout', (e) => e.textContent);
    assert.ok(!before.equals(after), `${name}: moving the slider changes the picture`);
    assert.notEqual(readBefore, readAfter);
    assert.match(readAfter, /level [1-9]/, `${name}: at the far end a coarser level shows: ${readAfter}`);
    assert.deepEqual(p.errors, []);
  } finally {
    await p.browser.close();
  }
}

test('lod --html: the slider swaps levels', { timeout: 600000 }, async () => {
  requireTools();
  await lodPage(bumpySphere(), 'lod');
});

async function rdPage(input, name) {
  const html = path.join(tmp, `${name}.html`);
  const csv = path.join(tmp, `${name}.csv`);
  const r = await jodtune(['rd', input, '--html', html, '--csv', csv, '--qp', '10:12', '--ratios', '1,0.5', '--quiet'],
    { timeoutMs: 600000 });
  assert.equal(r.code, 0, r.stderr);
  const p = await checkPage(html, name, 0);
  try {
    const href = await p.page.$eval('#csv', (a) => a.href);
    assert.match(href, /^data:text\/csv;base64,/);
    assert.equal(Buffer.from(href.split(',')[1], 'base64').toString(), fs.readFileSync(csv, 'utf8'));
    const rows = await p.page.evaluate(() => document.querySelectorAll('table tbody tr').length);
    assert.equal(rows, fs.readFileSync(csv, 'utf8').trim().split('\n').length - 1);
  } finally {
    await p.browser.close();
  }
}

test('rd --html: chart, table and the CSV as a data: link', { timeout: 600000 }, async () => {
  requireTools();
  await rdPage(await texturedGrid(), 'rd');
});

// The done-when inputs: a textured shared asset and a shared OBJ mesh, each through all three pages.
// Their first screenshots are also kept at half size as readme_<page>_<input>.png: the README's
// pictures (docs/screenshots/) are copies of these.
const sharedInputs = [
  ['duck', path.join(sharedAssetsDir, 'Duck.glb')],
  ['spot', path.join(sharedAssetsDir, '..', 'meshes', 'spot.obj')],
];
for (const [label, input] of sharedInputs) {
  for (const [page, run] of [['tune', tunePage], ['lod', lodPage], ['rd', rdPage]]) {
    test(`${page} --html on ../shared ${path.basename(input)}`, { timeout: 900000 }, async (t) => {
      if (!fs.existsSync(input)) {
        t.skip(`${input} not present`);
        return;
      }
      requireTools();
      await run(input, `${page}_${label}`);
    });
  }
}

test('tune --html on every own asset tune accepts', { timeout: 900000 }, async () => {
  requireTools();
  let pages = 0;
  for (const input of await ownAssets()) {
    const name = `own_${path.basename(input).replace(/\W/g, '_')}`;
    const html = path.join(tmp, `${name}.html`);
    const r = await jodtune(['tune', input, '--html', html, '--qp', '10:12', '--ratios', '1,0.5', '--best-effort', '--quiet']);
    if (r.code !== 0) {
      assert.doesNotMatch(r.stderr, /--html|three\.js/, `${input}: ${r.stderr}`);
      continue;
    }
    const p = await checkPage(html, name, 2);
    await p.browser.close();
    pages++;
  }
  assert.ok(pages >= 4, `only ${pages} own assets made a page`);
});

test('a missing three.js fails before the work, naming what is missing', async () => {
  const html = path.join(tmp, 'nothree.html');
  const input = await texturedGrid();
  // The child inherits the environment when it is spawned (the tests of this file run one by one).
  process.env.JODTUNE_THREE_DIR = path.join(tmp, 'no-three');
  let r;
  try {
    r = await jodtune(['tune', input, '--html', html]);
  } finally {
    delete process.env.JODTUNE_THREE_DIR;
  }
  assert.notEqual(r.code, 0);
  assert.match(r.stderr, /three\.js not found .*no-three/);
  assert.equal(fs.existsSync(html), false);
});

test('--html is checked before the work', async () => {
  const r = await jodtune(['tune', path.join(tmp, 'missing.obj'), '--html', path.join(tmp, 'no', 'such', 'dir', 'x.html')]);
  assert.notEqual(r.code, 0);
  assert.match(r.stderr, /x\.html/);
});
