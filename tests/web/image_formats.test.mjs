// Textures jodtune re-encodes (codecs/image_candidates, written by core/gltf_writer): a (lossless)
// WebP base colour texture with EXT_texture_webp required, one with a PNG fallback, and an AVIF one
// (quality 90, which libvips codes without chroma subsampling). The
// Khronos validator must find 0 errors (it does not know EXT_texture_avif, so the AVIF file's image
// may draw warnings), and three.js must draw each textured and, from the original's camera, differ
// from it on at most 2% of the covered pixels by more than 32/255.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { gltfJson, missingWebTools, render, run, validate } from './lib.mjs';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'jodtune-image-formats-test-'));
test.after(() => fs.rmSync(tmp, { recursive: true, force: true }));

test('WebP and AVIF textures validate and render as the PNG did', async () => {
  const why = missingWebTools();
  assert.equal(why, null, why ?? '');
  const maker = process.env.JODTUNE_MAKE_TEST_ASSETS;
  assert.ok(maker && fs.existsSync(maker), `make_test_assets not found (${maker}): build the tests first`);
  const r = await run(maker, [tmp, 'textured_grid', 'webp_textured', 'webp_fallback', 'avif_textured']);
  assert.equal(r.code, 0, r.stderr);
  const [original, webp, fallback, avif] = r.stdout.trim().split('\n');

  const required = (f) => gltfJson(f).extensionsRequired ?? [];
  assert.ok(required(webp).includes('EXT_texture_webp'));
  assert.ok(!required(fallback).includes('EXT_texture_webp'));
  assert.ok((gltfJson(fallback).extensionsUsed ?? []).includes('EXT_texture_webp'));
  assert.ok(required(avif).includes('EXT_texture_avif'));

  const v = await validate([webp, fallback, avif]);
  for (const f of v.files) assert.equal(f.errors, 0, `${f.file}: ${JSON.stringify(f.messages)}`);
  for (const f of v.files.slice(0, 2)) assert.equal(f.warnings, 0, `${f.file}: ${JSON.stringify(f.messages)}`);

  const shots = await render(path.join(tmp, 'renders'), original, [webp, fallback, avif], { views: 2 });
  for (const f of shots.files) assert.equal(f.textured_meshes, 1, `${f.file} is drawn textured`);
  for (const c of shots.comparisons)
    assert.ok(c.differing_fraction <= 0.02,
      `${c.test} view ${c.view}: ${(100 * c.differing_fraction).toFixed(2)}% of the pixels differ by more than 32/255`);
});
