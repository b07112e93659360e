// Animations as `jodtune tune --animations auto` writes them, checked outside jodtune: the project's
// animated_tube (make_test_assets) tuned with its samplers reduced and stored as
// EXT_meshopt_compression views must add no Khronos validator error, load in three.js (GLTFLoader
// with MeshoptDecoder, the clip's tracks all bound) and, posed by three's AnimationMixer at each
// time the tune judged, draw as the file with its animations kept does (same geometry and images:
// only the animation differs between the two). With ../shared, BrainStem the same way.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { gltfJson, jodtune, missingWebTools, newErrors, render, run, sharedAssets, validate } from './lib.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-animations-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

// How much more of the picture may differ from the input than the kept-animation file's does.
const kExtraDiffering = 0.02;

async function tuned(input, mode) {
  const out = path.join(tmp, `${path.basename(input, '.glb')}_${mode}.glb`);
  const r = await jodtune(['tune', input, '--animations', mode, '--out', out, '--json'], { timeoutMs: 600000 });
  assert.equal(r.code, 0, r.stderr);
  return { out, report: JSON.parse(r.stdout) };
}

async function checkAnimated(input) {
  const auto = await tuned(input, 'auto');
  const keep = await tuned(input, 'keep');
  const a = auto.report.asset.animations[0];
  assert.ok(a.keys_out < a.keys_in, `${input}: keys ${a.keys_in} -> ${a.keys_out}`);
  assert.equal(a.encoding, 'meshopt');
  assert.ok(gltfJson(auto.out).extensionsRequired.includes('EXT_meshopt_compression'));
  assert.equal(keep.report.asset.animations[0].keys_out, a.keys_in);

  const v = await validate([input, auto.out, keep.out]);
  for (const f of v.files.slice(1)) {
    const added = newErrors(v.files[0], f);
    assert.equal(added.length, 0, `${f.file}: ${JSON.stringify(added)}`);
  }
  const tracks = gltfJson(input).animations[0].channels.length;
  for (const t of a.judged_times) {
    const r = await render(path.join(tmp, `renders-${path.basename(input)}-${t}`), input, [auto.out, keep.out],
      { views: 2, animTime: t, timeLimit: 600 });
    for (const f of r.files) assert.equal(f.animation_tracks, tracks, `${f.file}: the clip's tracks`);
    for (let k = 0; k < 2; k++) {
      const ofAuto = r.comparisons.find((c) => c.test.endsWith(path.basename(auto.out)) && c.view === k);
      const ofKeep = r.comparisons.find((c) => c.test.endsWith(path.basename(keep.out)) && c.view === k);
      assert.ok(ofAuto.covered_pixels > 0, `t=${t} view ${k}: nothing drawn`);
      assert.ok(ofAuto.differing_fraction <= ofKeep.differing_fraction + kExtraDiffering,
        `t=${t} view ${k}: ${(100 * ofAuto.differing_fraction).toFixed(2)}% differ with the reduced animation, ` +
        `${(100 * ofKeep.differing_fraction).toFixed(2)}% with it kept`);
    }
  }
}

test('tuned animations validate and pose in three.js as the kept ones', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const made = await run(maker, [path.join(tmp, 'own'), 'animated_tube']);
  assert.equal(made.code, 0, made.stderr);
  await checkAnimated(made.stdout.trim());
});

test('BrainStem animations validate and pose in three.js as the kept ones', async (t) => {
  const shared = sharedAssets();
  const brainstem = shared && shared.find((f) => path.basename(f) === 'BrainStem.glb');
  if (!brainstem) {
    t.skip('../shared/assets/BrainStem.glb is absent');
    return;
  }
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  await checkAnimated(brainstem);
});
