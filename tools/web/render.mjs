#!/usr/bin/env node
// Usage: node tools/web/render.mjs --out-dir DIR [--size 512] [--views 2] [--tolerance 32]
//                                  [--time-limit 120] [--anim-time T] REF [TEST...]
// Renders REF and every TEST with three.js in headless Chromium (Debian's /usr/bin/chromium),
// the camera framed on REF and reused unchanged for each TEST, writes DIR/<name>_view<k>.png and
// prints one JSON object:
//   {"files":[{"file","meshes","textured_meshes","triangles","animation_tracks","bbox","views":[png...]}],
//    "comparisons":[{"ref","test","view","covered_pixels","differing_pixels","differing_fraction"}]}
// A covered pixel is one drawn on in REF or TEST; it differs when any RGB channel differs by more
// than --tolerance (0..255). --anim-time T (seconds) poses every file at time T of its first
// animation (three's AnimationMixer) before framing and rendering. A page error, console error, failed load, HTTP error or any request
// not to 127.0.0.1 makes it exit 1 with one line on stderr; 2 on a usage error.
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const THREE_DIR = path.join(HERE, 'node_modules', 'three');
const CHROMIUM = process.env.JODTUNE_CHROMIUM || '/usr/bin/chromium';

class Failure extends Error {}

function oneLine(s) {
  return String(s).replace(/\s+/g, ' ').replace(/[^\x20-\x7e]/g, '?').trim().slice(0, 500);
}

// Chromium runs as its own process group (puppeteer starts it detached); kill the whole group so
// no renderer or GPU process outlives us.
function killChromium(state) {
  const proc = state.browser && state.browser.process();
  if (!proc || proc.exitCode !== null || proc.signalCode !== null) return;
  try {
    process.kill(-proc.pid, 'SIGKILL');
  } catch {
    proc.kill('SIGKILL');
  }
}

function parseArgs(argv) {
  const opts = { size: 512, views: 2, tolerance: 32, timeLimit: 120, outDir: null, files: [], animTime: null };
  const ints = { '--size': ['size', 16, 4096], '--views': ['views', 1, 6], '--tolerance': ['tolerance', 0, 255], '--time-limit': ['timeLimit', 1, 3600] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--out-dir') {
      if (i + 1 >= argv.length) throw new Error('--out-dir needs a value');
      opts.outDir = argv[++i];
    } else if (a === '--anim-time') {
      const v = argv[++i];
      if (v === undefined || !Number.isFinite(+v) || +v < 0) throw new Error('--anim-time needs a time >= 0 in seconds');
      opts.animTime = +v;
    } else if (a in ints) {
      const [key, lo, hi] = ints[a];
      const v = argv[++i];
      if (v === undefined || !/^\d+$/.test(v) || +v < lo || +v > hi) {
        throw new Error(`${a} needs an integer in [${lo}, ${hi}]`);
      }
      opts[key] = +v;
    } else if (a.startsWith('-')) {
      throw new Error(`unknown option ${a}`);
    } else {
      opts.files.push(a);
    }
  }
  if (!opts.outDir) throw new Error('--out-dir DIR is required');
  if (opts.files.length === 0) throw new Error('need a REF file (and TEST files to compare)');
  for (const f of opts.files) {
    const ext = path.extname(f).toLowerCase();
    if (ext !== '.glb' && ext !== '.gltf') throw new Error(`${f}: not a .glb or .gltf file`);
    if (!fs.statSync(f, { throwIfNoEntry: false })?.isFile()) throw new Error(`${f}: no such file`);
  }
  return opts;
}

const TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp', '.ktx2': 'image/ktx2',
};

function pageHtml() {
  const importMap = { imports: { three: '/three/build/three.module.js', 'three/addons/': '/three/examples/jsm/' } };
  return `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<style>html,body{margin:0;background:#000}</style>
<script type="importmap">${JSON.stringify(importMap)}</script>
<script type="module" src="/render-page.mjs"></script></head><body></body></html>`;
}

// Serves the page, three's files and each input file's folder (file i under /asset/i/), never a
// path outside those roots.
function startServer(files) {
  const roots = files.map((f) => path.dirname(path.resolve(f)));
  const server = http.createServer(async (req, res) => {
    const send = (code, body, type = 'text/plain') => {
      // No Cache-Control: no-store here: with request interception on, Chromium reports such a
      // fetched GLB as aborted (net::ERR_ABORTED) after a complete 200 response.
      res.writeHead(code, { 'Content-Type': type, 'Content-Length': Buffer.byteLength(body) });
      res.end(body);
    };
    try {
      const url = new URL(req.url, 'http://127.0.0.1');
      const p = decodeURIComponent(url.pathname);
      let root;
      let rel;
      if (p === '/') return send(200, pageHtml(), 'text/html');
      if (p === '/render-page.mjs') {
        root = HERE;
        rel = 'render-page.mjs';
      } else if (p.startsWith('/three/')) {
        root = THREE_DIR;
        rel = p.slice('/three/'.length);
      } else {
        const m = /^\/asset\/(\d+)\/(.+)$/.exec(p);
        if (!m || +m[1] >= roots.length) return send(404, 'not found');
        root = roots[+m[1]];
        rel = m[2];
      }
      const full = path.resolve(root, rel);
      const back = path.relative(root, full);
      if (back.startsWith('..') || path.isAbsolute(back)) return send(403, 'outside the served folder');
      const body = await fsp.readFile(full).catch(() => null);
      if (!body) return send(404, 'not found');
      send(200, body, TYPES[path.extname(full).toLowerCase()] || 'application/octet-stream');
    } catch (e) {
      send(500, oneLine(e.message));
    }
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

function isLocal(u) {
  if (u.startsWith('data:') || u.startsWith('blob:')) return true;
  try {
    const url = new URL(u);
    return url.protocol === 'http:' && url.hostname === '127.0.0.1';
  } catch {
    return false;
  }
}

function outNames(files) {
  const used = new Set();
  return files.map((f) => {
    const base = path.basename(f).replace(/\.(glb|gltf)$/i, '');
    let name = base;
    for (let n = 2; used.has(name); n++) name = `${base}-${n}`;
    used.add(name);
    return name;
  });
}

function compare(refPx, testPx, tolerance) {
  let covered = 0;
  let differing = 0;
  for (let i = 0; i < refPx.length; i += 4) {
    if (refPx[i + 3] === 0 && testPx[i + 3] === 0) continue;
    covered += 1;
    if (Math.abs(refPx[i] - testPx[i]) > tolerance || Math.abs(refPx[i + 1] - testPx[i + 1]) > tolerance ||
        Math.abs(refPx[i + 2] - testPx[i + 2]) > tolerance) {
      differing += 1;
    }
  }
  return { covered, differing };
}

async function run(opts, state) {
  await fsp.mkdir(opts.outDir, { recursive: true });
  state.server = await startServer(opts.files);
  const port = state.server.address().port;
  state.userDataDir = await fsp.mkdtemp(path.join(os.tmpdir(), 'jodtune-chromium-'));
  if (!fs.existsSync(CHROMIUM)) throw new Failure(`${CHROMIUM} not found (run tools/web/install.sh)`);
  state.browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    userDataDir: state.userDataDir,
    protocolTimeout: opts.timeLimit * 1000,
    args: [
      '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--headless=new',
      '--disable-gpu-sandbox', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--no-default-browser-check', '--disable-extensions',
      '--disable-breakpad', '--disable-crash-reporter',
      // Anything the browser itself tries to fetch off this machine goes to a dead local port.
      '--proxy-server=http://127.0.0.1:9', '--proxy-bypass-list=127.0.0.1',
    ],
  });
  const page = await state.browser.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`page error: ${oneLine(e.message)}`));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console error: ${oneLine(m.text())}`);
  });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 200)} (${r.failure()?.errorText})`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()} for ${r.url().slice(0, 200)}`);
  });
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    if (isLocal(r.url())) return r.continue();
    problems.push(`blocked request to ${r.url().slice(0, 200)}`);
    return r.abort('blockedbyclient');
  });
  const check = () => {
    if (problems.length) throw new Failure(problems[0]);
  };

  await page.goto(`http://127.0.0.1:${port}/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.renderPageReady === true, { timeout: 30000 });
  check();

  const names = outNames(opts.files);
  const files = [];
  const pixels = [];
  let frame = null;
  for (let i = 0; i < opts.files.length; i++) {
    const file = opts.files[i];
    const url = `/asset/${i}/${encodeURIComponent(path.basename(file))}`;
    let r;
    try {
      r = await page.evaluate((u, fr, size, views, t) => window.renderModel(u, fr, size, views, t), url, frame, opts.size, opts.views, opts.animTime);
    } catch (e) {
      check();
      throw new Failure(`${file}: ${oneLine(e.message)}`);
    }
    check();
    if (!frame) frame = r.frame;
    const views = [];
    pixels.push([]);
    for (let k = 0; k < r.images.length; k++) {
      const png = path.join(opts.outDir, `${names[i]}_view${k}.png`);
      await fsp.writeFile(png, Buffer.from(r.images[k].png, 'base64'));
      views.push(png);
      pixels[i].push(Buffer.from(r.images[k].pixels, 'base64'));
    }
    files.push({ file, meshes: r.meshes, textured_meshes: r.textured_meshes, triangles: r.triangles, animation_tracks: r.animation_tracks, bbox: r.bbox, views });
  }

  const comparisons = [];
  for (let i = 1; i < opts.files.length; i++) {
    for (let k = 0; k < pixels[i].length; k++) {
      const { covered, differing } = compare(pixels[0][k], pixels[i][k], opts.tolerance);
      comparisons.push({
        ref: opts.files[0], test: opts.files[i], view: k,
        covered_pixels: covered, differing_pixels: differing,
        differing_fraction: covered ? differing / covered : 0,
      });
    }
  }
  return { files, comparisons };
}

async function cleanup(state) {
  if (state.browser) {
    await Promise.race([state.browser.close(), new Promise((r) => setTimeout(r, 5000))]).catch(() => {});
    killChromium(state);
  }
  if (state.server) {
    state.server.closeAllConnections?.();
    state.server.close();
  }
  if (state.userDataDir) await fsp.rm(state.userDataDir, { recursive: true, force: true }).catch(() => {});
}

async function main() {
  let opts;
  try {
    opts = parseArgs(process.argv.slice(2));
  } catch (e) {
    process.stderr.write(`render.mjs: ${oneLine(e.message)}\n`);
    process.exit(2);
  }
  const state = {};
  const limit = setTimeout(() => {
    process.stderr.write(`render.mjs: time limit of ${opts.timeLimit} s reached\n`);
    killChromium(state);
    if (state.server) state.server.close();
    // The killed processes may still be closing files in the profile; retry, then give up quietly.
    if (state.userDataDir) {
      try {
        fs.rmSync(state.userDataDir, { recursive: true, force: true, maxRetries: 5, retryDelay: 100 });
      } catch {}
    }
    process.exit(1);
  }, opts.timeLimit * 1000);
  let code = 0;
  try {
    const result = await run(opts, state);
    process.stdout.write(JSON.stringify(result) + '\n');
  } catch (e) {
    const msg = e instanceof Failure ? e.message : `error: ${e.message}`;
    process.stderr.write(`render.mjs: ${oneLine(msg)}\n`);
    code = 1;
  } finally {
    await cleanup(state);
    clearTimeout(limit);
  }
  process.exit(code);
}

main();
