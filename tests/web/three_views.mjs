// three.js drawing jodtune's cameras in headless Chromium: a page (agreement_page.mjs) served with
// three's files and an asset folder from 127.0.0.1, nothing else reachable; PNG reading and writing
// for the images on both sides.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { chromiumPath, webTools } from './lib.mjs';

const require = createRequire(path.join(webTools, 'package.json'));
const here = path.dirname(fileURLToPath(import.meta.url));

// An 8-bit RGB or RGBA, non-interlaced PNG (what libpng writes for jodtune) -> {width, height, channels, data}.
export function decodePng(bytes) {
  let pos = 8;
  let width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < bytes.length) {
    const len = bytes.readUInt32BE(pos);
    const type = bytes.toString('latin1', pos + 4, pos + 8);
    const body = bytes.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      assert.equal(body[8], 8, 'PNG bit depth 8');
      channels = { 2: 3, 6: 4, 0: 1 }[body[9]];
      assert.ok(channels, `PNG colour type ${body[9]}`);
      assert.equal(body[12], 0, 'PNG not interlaced');
    } else if (type === 'IDAT') {
      idat.push(body);
    }
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const data = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? data[y * stride + x - channels] : 0;
      const b = y > 0 ? data[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? data[(y - 1) * stride + x - channels] : 0;
      let p = src[x];
      if (filter === 1) p += a;
      else if (filter === 2) p += b;
      else if (filter === 3) p += (a + b) >> 1;
      else if (filter === 4) {
        const q = a + b - c;
        const pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
        p += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      data[y * stride + x] = p & 0xff;
    }
  }
  return { width, height, channels, data };
}

const types = { '.html': 'text/html', '.mjs': 'text/javascript', '.js': 'text/javascript', '.glb': 'model/gltf-binary',
  '.wasm': 'application/wasm' };

// Serves the page, three's files and the asset folder on 127.0.0.1, nothing outside those roots.
function startServer(assetDir) {
  const three = path.join(webTools, 'node_modules', 'three');
  const importMap = { imports: { three: '/three/build/three.module.js', 'three/addons/': '/three/examples/jsm/' } };
  const html = `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="importmap">${JSON.stringify(importMap)}</script>
<script type="module" src="/agreement_page.mjs"></script></head><body></body></html>`;
  const server = http.createServer(async (req, res) => {
    const p = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    let root = null;
    let rel = null;
    if (p === '/') {
      res.writeHead(200, { 'Content-Type': 'text/html' });
      return res.end(html);
    }
    if (p === '/agreement_page.mjs') [root, rel] = [here, 'agreement_page.mjs'];
    else if (p.startsWith('/three/')) [root, rel] = [three, p.slice(7)];
    else if (p.startsWith('/asset/')) [root, rel] = [assetDir, p.slice(7)];
    const full = root && path.resolve(root, rel);
    const back = full && path.relative(root, full);
    const body = back && !back.startsWith('..') && !path.isAbsolute(back) ? await fsp.readFile(full).catch(() => null) : null;
    if (!body) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(full)] || 'application/octet-stream' });
    res.end(body);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Runs fn(page, problems) with the page loaded: page.evaluate((u, views) => window.renderViews(u, views))
// draws an asset of assetDir (served at /asset/...) from each view's camera and returns base64 RGBA.
export async function withBrowser(assetDir, fn) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-three-'));
  const puppeteer = require('puppeteer-core');
  const server = await startServer(assetDir);
  const userDataDir = fs.mkdtempSync(path.join(tmp, 'chromium-'));
  const browser = await puppeteer.launch({
    executablePath: chromiumPath, headless: true, userDataDir,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--headless=new',
      '--disable-gpu-sandbox', '--no-first-run', '--disable-extensions', '--disable-background-networking',
      '--proxy-server=http://127.0.0.1:9', '--proxy-bypass-list=127.0.0.1'],
  });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    await page.setRequestInterception(true);
    page.on('request', (r) => {
      const u = r.url();
      if (u.startsWith('data:') || u.startsWith('blob:') || new URL(u).hostname === '127.0.0.1') return r.continue();
      problems.push(`blocked request to ${u}`);
      return r.abort('blockedbyclient');
    });
    await page.goto(`http://127.0.0.1:${server.address().port}/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.agreementPageReady === true, { timeout: 30000 });
    return await fn(page, problems);
  } finally {
    await browser.close().catch(() => {});
    server.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}


// RGBA rows (three.js's readout) -> an 8-bit RGB PNG file, for `jodtune metric`.
export function writeRgbPng(file, width, height, rgba) {
  const raw = Buffer.alloc(height * (3 * width + 1));
  for (let y = 0; y < height; y++) {
    raw[y * (3 * width + 1)] = 0;
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < 3; c++) raw[y * (3 * width + 1) + 1 + 3 * x + c] = rgba[4 * (y * width + x) + c];
    }
  }
  const chunk = (type, body) => {
    const head = Buffer.alloc(8);
    head.writeUInt32BE(body.length, 0);
    head.write(type, 4, 'latin1');
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(zlib.crc32(Buffer.concat([head.subarray(4), body])) >>> 0, 0);
    return Buffer.concat([head, body, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;
  ihdr[9] = 2;
  fs.writeFileSync(file, Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr), chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]));
}
