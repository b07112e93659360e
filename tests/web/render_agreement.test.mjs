// The rendered JOD judges what jodtune's renderer (render/) draws, so it must draw what a glTF viewer
// shows. On the project's own test assets (make_test_assets), `jodtune render --samples 1
// --material-ids --json` and three.js (GLTFLoader, pinned in tools/web) drawing the same cameras
// (eye, direction, up, field of view, image size) with the lights render/renderer.h documents, white
// background, no tone mapping and sRGB output, must agree in every view:
//  - coverage: the pixels one draws on and the other does not are at most 1% of the image;
//  - colour: per material, the mean of each sRGB channel over the pixels that material covers
//    (jodtune's material id image; pixels at least 2 pixels inside the material's region, so both
//    renderers' silhouette rules stay out of it) differs by at most 5/255, where it has at least 50
//    such pixels.
// One ray through each pixel centre is what three.js's rasteriser samples without antialiasing.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { jodtune, missingWebTools, run } from './lib.mjs';
import { decodePng, withBrowser } from './three_views.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-agreement-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const kMaxCoverageMismatch = 0.01;
const kMaxMeanDifference = 5;
const kMinMaterialPixels = 50;
const kInteriorMargin = 2;
// 6 degrees on standard_fhd: 250 x 250 pixels, the object about 227 across.
const kVisualAngle = 6;
const kAssets = ['textured_grid', 'two_mesh_scene', 'morph_primitive', 'texture_transform', 'emissive',
  'occlusion', 'alpha_mask', 'alpha_blend', 'skinned_strip', 'skinned_tube_and_box', 'gpu_instanced_boxes'];

// The material names of a GLB, by index (the JSON chunk).
function materialNames(glb) {
  const bytes = fs.readFileSync(glb);
  const doc = JSON.parse(bytes.toString('utf8', 20, 20 + bytes.readUInt32LE(12)));
  return (doc.materials || []).map((m, i) => m.name || `material ${i}`);
}

// Compares one view; returns {mismatch, materials: [{id, name, pixels, jodtune, three, worst}]}.
function compareView(jt, ids, three, names) {
  const n = jt.width * jt.height;
  const id = new Int32Array(n);
  for (let p = 0; p < n; p++) id[p] = (ids.data[3 * p] << 16 | ids.data[3 * p + 1] << 8 | ids.data[3 * p + 2]) - 1;
  let mismatch = 0;
  const sums = new Map();
  for (let y = 0; y < jt.height; y++) {
    for (let x = 0; x < jt.width; x++) {
      const p = y * jt.width + x;
      const covered = three[4 * p + 3] > 0;
      if (covered !== (id[p] >= 0)) mismatch++;
      const m = kInteriorMargin;
      if (id[p] < 0 || !covered || x < m || y < m || x >= jt.width - m || y >= jt.height - m) continue;
      let interior = true;
      for (let dy = -m; dy <= m && interior; dy++) {
        for (let dx = -m; dx <= m; dx++) if (id[p + dy * jt.width + dx] !== id[p]) interior = false;
      }
      if (!interior) continue;
      if (!sums.has(id[p])) sums.set(id[p], { pixels: 0, jodtune: [0, 0, 0], three: [0, 0, 0] });
      const s = sums.get(id[p]);
      s.pixels++;
      for (let k = 0; k < 3; k++) {
        s.jodtune[k] += jt.data[3 * p + k];
        s.three[k] += three[4 * p + k];
      }
    }
  }
  const materials = [...sums].sort((a, b) => a[0] - b[0]).map(([m, s]) => {
    const jodtuneMean = s.jodtune.map((v) => v / s.pixels);
    const threeMean = s.three.map((v) => v / s.pixels);
    const worst = Math.max(...jodtuneMean.map((v, k) => Math.abs(v - threeMean[k])));
    return { id: m, name: names[m] ?? 'default material', pixels: s.pixels, jodtune: jodtuneMean, three: threeMean, worst };
  });
  return { mismatch: mismatch / n, materials };
}

test('jodtune\'s renderer draws the own test assets as three.js does', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const made = await run(maker, [path.join(tmp, 'own'), ...kAssets]);
  assert.equal(made.code, 0, made.stderr);
  const byName = new Map(made.stdout.trim().split('\n').map((f) => [path.basename(path.dirname(f)), f]));

  const rendered = [];
  for (const name of kAssets) {
    const asset = byName.get(name);
    assert.ok(asset, `make_test_assets wrote no ${name}`);
    const out = path.join(tmp, 'jodtune', name);
    const r = await jodtune(['render', asset, '--out-dir', out, '--samples', '1', '--material-ids', '--json',
      '--visual-angle', String(kVisualAngle)]);
    assert.equal(r.code, 0, `render ${asset}: ${r.stderr}`);
    const report = JSON.parse(r.stdout);
    assert.deepEqual(report.warnings, [], `${name}: ${report.warnings.join('; ')}`);
    rendered.push({ name, asset, report });
  }

  const lines = [];
  const failures = [];
  await withBrowser(path.join(tmp, 'own'), async (page, problems) => {
    for (const { name, asset, report } of rendered) {
      const url = `/asset/${path.relative(path.join(tmp, 'own'), asset).split(path.sep).join('/')}`;
      const views = report.views.map((v) => ({ width: v.width, height: v.height, camera: v.camera }));
      const images = await page.evaluate((u, vs) => window.renderViews(u, vs), url, views);
      assert.deepEqual(problems, [], `${name}: ${problems.join('; ')}`);
      const names = materialNames(asset);
      report.views.forEach((v, k) => {
        const jt = decodePng(fs.readFileSync(v.png));
        const ids = decodePng(fs.readFileSync(v.material_ids));
        const three = Buffer.from(images[k], 'base64');
        fs.writeFileSync(path.join(path.dirname(v.png), `three_view${k}.rgba`), three);
        const c = compareView(jt, ids, three, names);
        const where = `${name} view ${k} (azimuth ${v.azimuth}, elevation ${v.elevation})`;
        lines.push(`${where}: coverage mismatch ${(100 * c.mismatch).toFixed(2)}%; ` +
          c.materials.map((m) => `${m.name} ${m.pixels} px, worst ${m.worst.toFixed(2)}/255`).join('; '));
        if (c.mismatch > kMaxCoverageMismatch) {
          failures.push(`${where}: ${(100 * c.mismatch).toFixed(2)}% of the pixels are covered by one renderer only`);
        }
        for (const m of c.materials) {
          if (m.pixels >= kMinMaterialPixels && m.worst > kMaxMeanDifference) {
            failures.push(`${where}: ${m.name} mean colour jodtune ${m.jodtune.map((x) => x.toFixed(1))} vs three.js ` +
              `${m.three.map((x) => x.toFixed(1))} over ${m.pixels} pixels`);
          }
        }
      });
    }
  });
  process.stdout.write(lines.map((l) => `# ${l}`).join('\n') + '\n');
  assert.deepEqual(failures, []);
});

// Minification: a checker repeated 128 squares across a plane, seen from the documented views
// (grazing ones among them) at 6 degrees, so far parts shrink many squares into a pixel. three.js
// averages them through its mipmaps (LINEAR_MIPMAP_LINEAR); so must jodtune's renderer
// (render/texture.h), or its render of the original would show aliasing a viewer never sees. The
// check is pixel by pixel over the plane's interior (per material means would hide aliasing): the
// mean absolute difference of the sRGB channels is at most kMaxMinifiedDifference.
const kMaxMinifiedDifference = 6;

test('jodtune\'s renderer minifies textures through mipmaps as three.js does', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const made = await run(maker, [path.join(tmp, 'grazing'), 'grazing_checker']);
  assert.equal(made.code, 0, made.stderr);
  const asset = made.stdout.trim().split('\n')[0];
  const out = path.join(tmp, 'jodtune', 'grazing_checker');
  const r = await jodtune(['render', asset, '--out-dir', out, '--samples', '1', '--material-ids', '--json',
    '--visual-angle', String(kVisualAngle), '--views', '14']);
  assert.equal(r.code, 0, `render ${asset}: ${r.stderr}`);
  const report = JSON.parse(r.stdout);
  const lines = [];
  const failures = [];
  await withBrowser(path.join(tmp, 'grazing'), async (page, problems) => {
    const url = `/asset/${path.relative(path.join(tmp, 'grazing'), asset).split(path.sep).join('/')}`;
    const views = report.views.map((v) => ({ width: v.width, height: v.height, camera: v.camera }));
    const images = await page.evaluate((u, vs) => window.renderViews(u, vs), url, views);
    assert.deepEqual(problems, [], problems.join('; '));
    report.views.forEach((v, k) => {
      const jt = decodePng(fs.readFileSync(v.png));
      const ids = decodePng(fs.readFileSync(v.material_ids));
      const three = Buffer.from(images[k], 'base64');
      let sum = 0;
      let pixels = 0;
      const m = kInteriorMargin;
      for (let y = m; y < jt.height - m; y++) {
        for (let x = m; x < jt.width - m; x++) {
          let interior = true;
          for (let dy = -m; dy <= m && interior; dy++) {
            for (let dx = -m; dx <= m; dx++) {
              const q = (y + dy) * jt.width + x + dx;
              if (ids.data[3 * q + 2] === 0 && ids.data[3 * q + 1] === 0 && ids.data[3 * q] === 0) interior = false;
            }
          }
          if (!interior || three[4 * (y * jt.width + x) + 3] === 0) continue;
          const p = y * jt.width + x;
          for (let c = 0; c < 3; c++) sum += Math.abs(jt.data[3 * p + c] - three[4 * p + c]);
          pixels++;
        }
      }
      if (pixels < kMinMaterialPixels) return;
      const mean = sum / (3 * pixels);
      const where = `view ${k} (azimuth ${v.azimuth}, elevation ${v.elevation})`;
      lines.push(`${where}: ${pixels} px, mean |jodtune - three.js| ${mean.toFixed(2)}/255`);
      if (mean > kMaxMinifiedDifference) failures.push(`${where}: mean difference ${mean.toFixed(2)}/255 over ${pixels} px`);
    });
  });
  process.stdout.write(lines.map((l) => `# ${l}`).join('\n') + '\n');
  assert.ok(lines.length > 0, 'no view shows the plane');
  assert.deepEqual(failures, []);
});
