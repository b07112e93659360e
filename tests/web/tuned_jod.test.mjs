// The budget holds where the viewer is: the file `jodtune tune` writes at its defaults (geometry and
// images tuned) is drawn by three.js from the tune's own cameras (`jodtune render --json`, the
// default 18 degrees on standard_fhd, six views) next to three.js's drawing of the input, and
// ColorVideoVDP (`jodtune metric --metric cvvdp`) scores each pair. The worst view must be within the
// tune's budget, less kRendererSlack: the tuner judged its own renders (2x2 samples per pixel), and
// three.js here draws one sample per pixel, so edges alias a little differently on both sides.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { jodtune, missingWebTools, sharedAssets } from './lib.mjs';
import { withBrowser, writeRgbPng } from './three_views.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-tuned-jod-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const kRendererSlack = 0.25;
const kTextured = ['BoxTextured.glb', 'Duck.glb', 'CesiumMan.glb', 'Avocado.glb'];

// three.js's RGBA readout over the white background the judge uses.
function overWhite(rgba) {
  const out = Buffer.from(rgba);
  for (let p = 0; p < out.length; p += 4) {
    const a = out[p + 3] / 255;
    for (let c = 0; c < 3; c++) out[p + c] = Math.round(a * out[p + c] + (1 - a) * 255);
  }
  return out;
}

async function tuneAndScore(input, name, page, served) {
  const inCopy = path.join(served, 'in', `${name}.glb`);
  const outFile = path.join(served, 'out', `${name}.glb`);
  fs.mkdirSync(path.dirname(inCopy), { recursive: true });
  fs.mkdirSync(path.dirname(outFile), { recursive: true });
  fs.copyFileSync(input, inCopy);
  const t = await jodtune(['tune', inCopy, '--out', outFile, '--best-effort', '--quiet', '--json']);
  assert.equal(t.code, 0, `tune ${input}: ${t.stderr}`);
  const report = JSON.parse(t.stdout);
  const cams = await jodtune(['render', inCopy, '--out-dir', path.join(tmp, 'cams', name), '--samples', '1', '--json']);
  assert.equal(cams.code, 0, `render ${input}: ${cams.stderr}`);
  const views = JSON.parse(cams.stdout).views.map((v) => ({ width: v.width, height: v.height, camera: v.camera }));
  const original = await page.evaluate((u, vs) => window.renderViews(u, vs), `/asset/in/${name}.glb`, views);
  const tuned = await page.evaluate((u, vs) => window.renderViews(u, vs), `/asset/out/${name}.glb`, views);
  const scores = [];
  for (let k = 0; k < views.length; k++) {
    const a = path.join(tmp, 'png', `${name}_in_${k}.png`);
    const b = path.join(tmp, 'png', `${name}_out_${k}.png`);
    fs.mkdirSync(path.dirname(a), { recursive: true });
    writeRgbPng(a, views[k].width, views[k].height, overWhite(Buffer.from(original[k], 'base64')));
    writeRgbPng(b, views[k].width, views[k].height, overWhite(Buffer.from(tuned[k], 'base64')));
    const r = await jodtune(['metric', a, b, '--metric', 'cvvdp', '--json']);
    assert.equal(r.code, 0, `metric ${a} ${b}: ${r.stderr}`);
    scores.push(JSON.parse(r.stdout));
  }
  return { report, scores };
}

test('tuned files stay within the budget as three.js draws them and ColorVideoVDP scores them', async (t) => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const shared = sharedAssets();
  if (!shared) {
    t.skip('../shared/assets is absent: skipping the real-asset checks');
    return;
  }
  const inputs = shared.filter((f) => kTextured.includes(path.basename(f)));
  const served = path.join(tmp, 'served');
  fs.mkdirSync(served, { recursive: true });
  const lines = [];
  const failures = [];
  await withBrowser(served, async (page, problems) => {
    for (const input of inputs) {
      const name = path.basename(input, '.glb');
      const { report, scores } = await tuneAndScore(input, name, page, served);
      assert.deepEqual(problems, [], `${name}: ${problems.join('; ')}`);
      const jods = scores.map((s) => s.jod);
      assert.ok(jods.every((j) => typeof j === 'number'), `${name}: metric printed ${JSON.stringify(scores[0])}`);
      const worst = Math.min(...jods) - 10;
      const bytes = fs.statSync(path.join(served, 'out', `${name}.glb`)).size;
      lines.push(`${name}: ${fs.statSync(input).size} -> ${bytes} bytes; tuner's JOD ` +
        `${report.asset?.image_search?.rendered_jod ?? report.chosen.rendered_jod}; three.js + ColorVideoVDP worst view ` +
        `${worst.toFixed(3)} (views ${jods.map((j) => (j - 10).toFixed(2)).join(', ')})`);
      if (worst < -(report.threshold + kRendererSlack)) {
        failures.push(`${name}: worst view ${worst.toFixed(3)} JOD, budget ${report.threshold} (+${kRendererSlack} slack)`);
      }
    }
  });
  process.stdout.write(lines.map((l) => `# ${l}`).join('\n') + '\n');
  assert.deepEqual(failures, []);
});
