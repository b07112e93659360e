// What jodtune writes from glTF assets, checked by the Khronos validator and rendered by three.js
// against the original from the same camera: the project's own test assets (written by
// make_test_assets) and, when present, ../shared/assets. A Draco qp 16 copy (jodtune encode) and
// the tuner's choice of geometry (jodtune tune --images keep) must validate with 0 errors, stay
// textured where the original is, and differ from the original on at most 2% of the covered pixels
// by more than 32/255 (the tuned one: kMaxDifferingTuned). The whole tuned file, images included,
// is held to the budget itself by tuned_jod.test.mjs.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { jodtune, missingWebTools, newErrors, render, run, sharedAssets, validate } from './lib.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-assets-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const kMaxDiffering = 0.02;
// `tune` at defaults may simplify: the rendered JOD keeps its pick within 1 JOD of the original at
// the study's close view, and CesiumMan's ratio-0.5 pick moves 7% of three.js's pixels at this
// size. Its bar catches gross losses (a missing, misplaced or untextured part), not visible ones.
const kMaxDifferingTuned = 0.12;

function requireTools() {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
}

async function ownAssets() {
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const r = await run(maker, [path.join(tmp, 'own')]);
  assert.equal(r.code, 0, r.stderr);
  return r.stdout.trim().split('\n');
}

// Encodes at qp 16 and tunes `input`; returns the written files, after checking both commands.
// extra: more flags for both commands.
async function writeCopies(input, outDir, extra = []) {
  const ext = path.extname(input);
  const stem = path.basename(input, ext);
  // One folder each: a .gltf output writes its .bin and images beside it.
  for (const sub of ['qp16', 'tuned']) fs.mkdirSync(path.join(outDir, sub), { recursive: true });
  const encoded = path.join(outDir, 'qp16', `${stem}${ext}`);
  const tuned = path.join(outDir, 'tuned', `${stem}${ext}`);
  const e = await jodtune(['encode', input, '--qp', '16', '--out', encoded, '--json', ...extra]);
  assert.equal(e.code, 0, `encode ${input}: ${e.stderr}`);
  const t = await jodtune(['tune', input, '--out', tuned, '--best-effort', '--quiet', '--json', '--images', 'keep',
    ...extra]);
  assert.equal(t.code, 0, `tune ${input}: ${t.stderr}`);
  const report = JSON.parse(t.stdout);
  const written = fs.readdirSync(path.join(outDir, 'tuned'), { recursive: true });
  const bytes = written.reduce((sum, f) => sum + fs.statSync(path.join(outDir, 'tuned', f)).size, 0);
  assert.equal(report.asset.output_bytes, bytes, `${input}: asset.output_bytes is the written file's size`);
  return [encoded, tuned];
}

async function checkAsset(input, outDir, extra = []) {
  const copies = await writeCopies(input, outDir, extra);
  const v = await validate([input, ...copies]);
  const [inputReport, ...written] = v.files;
  for (const f of written) {
    const added = newErrors(inputReport, f);
    assert.deepEqual(added, [], `${f.file}: errors ${input} did not have: ${JSON.stringify(added)}`);
    // The validator counts every error, also those it lists beyond its message limit.
    assert.ok(f.errors <= inputReport.errors, `${f.file}: ${f.errors} errors, ${input} had ${inputReport.errors}`);
  }
  const r = await render(path.join(outDir, 'renders'), input, copies, { views: 2 });
  const original = r.files[0];
  for (const f of r.files.slice(1)) {
    assert.equal(f.meshes, original.meshes, `${f.file} draws as many meshes as the original`);
    assert.equal(f.textured_meshes, original.textured_meshes, `${f.file} stays textured`);
  }
  // A one-sided plane seen from behind covers nothing in that view; every file must cover some view.
  for (const f of copies)
    assert.ok(r.comparisons.some((c) => c.test === f && c.covered_pixels > 0), `${f} covers no pixel in any view`);
  for (const c of r.comparisons) {
    const bar = c.test === copies[1] ? kMaxDifferingTuned : kMaxDiffering;
    assert.ok(c.differing_fraction <= bar,
      `${c.test} view ${c.view}: ${(100 * c.differing_fraction).toFixed(2)}% of the pixels differ by more than 32/255`);
  }
  return r;
}

test('the project\'s own assets come out valid and looking as they went in', async () => {
  requireTools();
  const assets = await ownAssets();
  for (const input of assets) {
    const name = path.basename(path.dirname(input));
    if (name === 'morph_primitive') {
      // Its only primitive has a morph target, which Draco cannot carry: nothing to tune, and said so.
      const r = await jodtune(['tune', input, '--out', path.join(tmp, 'morph.glb')]);
      assert.equal(r.code, 1);
      assert.match(r.stderr, /morph target/);
      assert.ok(!fs.existsSync(path.join(tmp, 'morph.glb')));
      continue;
    }
    // The own assets magnify a 64x64 checker to about 8 screen pixels per texel, where the half-texel
    // rule of --qt auto (7 bits here) moves cell edges by up to 4 pixels (3.9% of the pixels): that
    // rule assumes at most a texel per pixel. Their texture coordinates keep 12 bits; the shared
    // assets below run at the defaults.
    await checkAsset(input, path.join(tmp, 'out', name), ['--qt', '12']);
  }
});

test('the shared assets come out valid and looking as they went in', async (t) => {
  const shared = sharedAssets();
  if (!shared) {
    t.skip('../shared/assets is absent: skipping the real-asset checks');
    return;
  }
  requireTools();
  for (const input of shared) await checkAsset(input, path.join(tmp, 'shared', path.basename(input, '.glb')));
});
