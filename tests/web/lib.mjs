// Helpers for the node tests under tests/web: run tools/web/validate.mjs and render.mjs, find the
// shared real assets, run the jodtune binary. Every runner is async and never throws for a child's
// non-zero exit unless it says so.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const webTools = path.join(repoRoot, 'tools', 'web');
export const chromiumPath = process.env.JODTUNE_CHROMIUM || '/usr/bin/chromium';
export const sharedAssetsDir = path.resolve(repoRoot, '../shared/assets');

// Absolute paths of the .glb files in ../shared/assets, sorted; null when the folder is absent.
export function sharedAssets() {
  if (!fs.existsSync(sharedAssetsDir)) return null;
  return fs.readdirSync(sharedAssetsDir)
    .filter((f) => f.toLowerCase().endsWith('.glb'))
    .sort()
    .map((f) => path.join(sharedAssetsDir, f));
}

// Why the browser checks cannot run here, or null when they can. Tests fail with this reason
// rather than skip: a machine without the tools must not pass the web tests by doing nothing.
export function missingWebTools() {
  const missing = [];
  if (!fs.existsSync(chromiumPath)) missing.push(`${chromiumPath} (Debian package chromium)`);
  for (const pkg of ['three', 'gltf-validator', 'puppeteer-core']) {
    if (!fs.existsSync(path.join(webTools, 'node_modules', pkg, 'package.json'))) {
      missing.push(`tools/web/node_modules/${pkg}`);
    }
  }
  return missing.length ? `missing ${missing.join(', ')}; run tools/web/install.sh` : null;
}

// Runs a program; resolves to {code, stdout, stderr}. code is null when it was killed on time.
export function run(program, args, { timeoutMs = 180000, cwd = repoRoot } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(program, args, { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
    const out = [];
    const err = [];
    child.stdout.on('data', (d) => out.push(d));
    child.stderr.on('data', (d) => err.push(d));
    const timer = setTimeout(() => child.kill('SIGKILL'), timeoutMs);
    child.on('error', (e) => {
      clearTimeout(timer);
      reject(new Error(`cannot run ${program}: ${e.message}`));
    });
    child.on('close', (code) => {
      clearTimeout(timer);
      resolve({ code, stdout: Buffer.concat(out).toString(), stderr: Buffer.concat(err).toString() });
    });
  });
}

function parseReport(what, r) {
  try {
    return JSON.parse(r.stdout);
  } catch {
    throw new Error(`${what} exited ${r.code} without a JSON report: ${r.stderr.trim() || r.stdout.slice(0, 200)}`);
  }
}

// The validator's report ({files:[{file,errors,warnings,infos,messages}]}). Exit 1 (some file has
// errors) still returns the report; a usage or internal error (exit 2) throws.
export async function validate(files) {
  const r = await runValidate(files);
  if (r.code !== 0 && r.code !== 1) throw new Error(`validate.mjs exited ${r.code}: ${r.stderr.trim()}`);
  return parseReport('validate.mjs', r);
}

// The JSON document of a .glb (its first chunk) or .gltf file.
export function gltfJson(file) {
  const bytes = fs.readFileSync(file);
  if (!file.toLowerCase().endsWith('.glb')) return JSON.parse(bytes.toString('utf8'));
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}

// The validator's error messages in `written` whose codes the `input` report does not have: a file
// jodtune writes may keep an error its input already had (the shared BrainStem's skinned node is not
// in a scene), never add one. Codes, not pointers, are compared, because writing renumbers.
export function newErrors(input, written) {
  const known = new Set(input.messages.filter((m) => m.severity === 'error').map((m) => m.code));
  return written.messages.filter((m) => m.severity === 'error' && !known.has(m.code));
}

export function runValidate(files) {
  return run(process.execPath, [path.join(webTools, 'validate.mjs'), ...files]);
}

function renderArgs(outDir, ref, tests, opts = {}) {
  const args = [path.join(webTools, 'render.mjs'), '--out-dir', outDir];
  for (const [key, flag] of [['size', '--size'], ['views', '--views'], ['tolerance', '--tolerance'], ['timeLimit', '--time-limit'], ['animTime', '--anim-time']]) {
    if (opts[key] !== undefined) args.push(flag, String(opts[key]));
  }
  return [...args, ref, ...tests];
}

// {code, stdout, stderr} of render.mjs, for tests that expect it to fail.
export function runRender(outDir, ref, tests = [], opts = {}) {
  return run(process.execPath, renderArgs(outDir, ref, tests, opts));
}

// The render report ({files, comparisons}); throws with render.mjs's reason when it fails.
// opts: size, views, tolerance, timeLimit (seconds), animTime (seconds into the first animation).
export async function render(outDir, ref, tests = [], opts = {}) {
  const r = await runRender(outDir, ref, tests, opts);
  if (r.code !== 0) throw new Error(`render.mjs exited ${r.code}: ${r.stderr.trim()}`);
  return parseReport('render.mjs', r);
}

export function jodtuneBinary() {
  return process.env.JODTUNE_BINARY || path.join(repoRoot, 'build', 'jodtune');
}

// Runs the jodtune program: {code, stdout, stderr}.
export function jodtune(args, opts = {}) {
  const bin = jodtuneBinary();
  if (!fs.existsSync(bin)) throw new Error(`${bin} not found: build jodtune first (scripts/setup) or set JODTUNE_BINARY`);
  return run(bin, args, opts);
}
