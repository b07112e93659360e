// EXT_meshopt_compression as jodtune writes and reads it, checked outside jodtune: the project's
// meshopt test assets (make_test_assets meshopt_grid, meshopt_skinned_strip: a primitive written by
// jodtune's meshopt writer, and a whole asset compressed as gltfpack lays it out) must pass the
// Khronos validator with 0 errors and render in three.js (GLTFLoader with its MeshoptDecoder) as
// their uncompressed sources do; `jodtune encode` must read them and write a valid Draco copy.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { gltfJson, jodtune, missingWebTools, newErrors, render, run, validate } from './lib.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-meshopt-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const kMaxDiffering = 0.02;

async function assets(names) {
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const r = await run(maker, [path.join(tmp, 'own'), ...names]);
  assert.equal(r.code, 0, r.stderr);
  return r.stdout.trim().split('\n');
}

test('meshopt assets validate and render as their sources', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const [grid, strip, gridSource, stripSource] =
    await assets(['meshopt_grid', 'meshopt_skinned_strip', 'textured_grid', 'skinned_strip']);
  for (const f of [grid, strip]) {
    const doc = gltfJson(f);
    assert.ok(doc.extensionsRequired.includes('EXT_meshopt_compression'), `${f} requires EXT_meshopt_compression`);
    assert.ok(doc.bufferViews.some((v) => v.extensions?.EXT_meshopt_compression), `${f} has compressed views`);
  }
  const v = await validate([grid, strip]);
  for (const f of v.files) assert.equal(f.errors, 0, `${f.file}: ${JSON.stringify(f.messages.filter((m) => m.severity === 'error'))}`);
  for (const [source, compressed] of [[gridSource, grid], [stripSource, strip]]) {
    const r = await render(path.join(tmp, 'renders', path.basename(compressed)), source, [compressed], { views: 2 });
    assert.equal(r.files[1].meshes, r.files[0].meshes, `${compressed} draws as many meshes`);
    assert.equal(r.files[1].textured_meshes, r.files[0].textured_meshes, `${compressed} stays textured`);
    // meshopt_grid's source is textured_grid(4), the square make_test_assets writes finer.
    if (compressed === strip) assert.equal(r.files[1].triangles, r.files[0].triangles, `${compressed} draws as many triangles`);
    for (const c of r.comparisons) {
      assert.ok(c.covered_pixels > 0 || c.view > 0, `${compressed} covers no pixel in view ${c.view}`);
      assert.ok(c.differing_fraction <= kMaxDiffering,
        `${compressed} view ${c.view}: ${(100 * c.differing_fraction).toFixed(2)}% of the pixels differ`);
    }
  }
});

test('jodtune reads meshopt assets and writes valid copies', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const [grid, strip] = await assets(['meshopt_grid', 'meshopt_skinned_strip']);
  const written = [];
  for (const input of [grid, strip]) {
    const out = path.join(tmp, 'encoded', path.basename(input));
    fs.mkdirSync(path.dirname(out), { recursive: true });
    const e = await jodtune(['encode', input, '--qp', '16', '--out', out, '--json']);
    assert.equal(e.code, 0, `encode ${input}: ${e.stderr}`);
    written.push(out);
  }
  const v = await validate(written);
  for (const f of v.files) assert.equal(f.errors, 0, `${f.file}: ${JSON.stringify(f.messages.filter((m) => m.severity === 'error'))}`);
  // The strip's animation stays in its compressed views: the encoded copy keeps the extension.
  assert.ok(gltfJson(written[1]).extensionsRequired.includes('EXT_meshopt_compression'));
  // The strip's attributes are floats (its views unfiltered); its Draco copy draws as it does.
  const r = await render(path.join(tmp, 'renders-encoded'), strip, [written[1]], { views: 2 });
  for (const c of r.comparisons)
    assert.ok(c.differing_fraction <= kMaxDiffering, `${c.test} view ${c.view}: ${(100 * c.differing_fraction).toFixed(2)}% differ`);
});

// A tune that writes one primitive with each codec (make_test_assets skinned_tube_and_box: the
// skinned tube is smaller as meshopt, the box as Draco): the file uses both extensions, adds no
// validator error to its input's, and three.js (DRACOLoader and MeshoptDecoder) draws it as it
// draws the input.
// The tube and the box tuned with meshopt forced: the tuner's meshopt output, read by three.js's
// MeshoptDecoder. (Under --codec auto both are Draco since weights take the bits their rule gives.)
test('a meshopt tuned file validates and renders as its input', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const [input] = await assets(['skinned_tube_and_box']);
  const out = path.join(tmp, 'tuned-meshopt', 'tube_and_box.glb');
  fs.mkdirSync(path.dirname(out), { recursive: true });
  const t = await jodtune(['tune', input, '--out', out, '--json', '--quiet', '--best-effort', '--images', 'keep',
    '--metric', 'msdm2,fmpd', '--ratios', '1', '--qp', '16', '--codec', 'meshopt']);
  assert.equal(t.code, 0, t.stderr);
  const report = JSON.parse(t.stdout);
  assert.deepEqual(report.asset.primitives.map((p) => p.codec), ['meshopt', 'meshopt']);
  const doc = gltfJson(out);
  assert.ok(doc.extensionsRequired.includes('EXT_meshopt_compression'), `${out} requires EXT_meshopt_compression`);
  const v = await validate([input, out]);
  const added = newErrors(v.files[0], v.files[1]);
  assert.deepEqual(added, [], `${out}: ${JSON.stringify(added)}`);
  const r = await render(path.join(tmp, 'renders-tuned-meshopt'), input, [out], { views: 2 });
  assert.equal(r.files[1].meshes, r.files[0].meshes, `${out} draws as many meshes`);
  assert.equal(r.files[1].triangles, r.files[0].triangles, `${out} draws as many triangles`);
  for (const c of r.comparisons) {
    assert.ok(c.covered_pixels > 0 || c.view > 0, `${out} covers no pixel in view ${c.view}`);
    assert.ok(c.differing_fraction <= kMaxDiffering,
      `${out} view ${c.view}: ${(100 * c.differing_fraction).toFixed(2)}% of the pixels differ`);
  }
});
