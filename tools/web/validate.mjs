#!/usr/bin/env node
// Usage: node tools/web/validate.mjs FILE...
// Runs the Khronos glTF validator on each .glb/.gltf and prints one JSON object:
//   {"files":[{"file","errors","warnings","infos","messages":[{code,message,severity,pointer}]}]}
// where messages holds errors and warnings only. Exit 0 iff no file has errors, 1 if any has,
// 2 on a usage or internal error (one line on stderr).
import fs from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const SEVERITY = ['error', 'warning', 'info', 'hint'];

function usage(msg) {
  process.stderr.write(`validate.mjs: ${msg}\n`);
  process.exit(2);
}

// External buffers and images resolve inside the asset's own folder; a URI that climbs out of it
// (or is absolute) is refused, so a crafted file cannot make the checker read elsewhere.
function resourceLoader(assetPath) {
  const root = path.dirname(path.resolve(assetPath));
  return async (uri) => {
    let rel;
    try {
      rel = decodeURIComponent(uri);
    } catch {
      throw new Error(`bad URI ${uri}`);
    }
    if (/^[a-z][a-z0-9+.-]*:/i.test(rel) || path.isAbsolute(rel)) {
      throw new Error(`refusing non-relative URI ${uri}`);
    }
    const full = path.resolve(root, rel);
    const back = path.relative(root, full);
    if (back.startsWith('..') || path.isAbsolute(back)) {
      throw new Error(`refusing URI ${uri} outside ${root}`);
    }
    return new Uint8Array(await fs.readFile(full));
  };
}

async function validateFile(file) {
  const ext = path.extname(file).toLowerCase();
  if (ext !== '.glb' && ext !== '.gltf') usage(`${file}: not a .glb or .gltf file`);
  let bytes;
  try {
    bytes = new Uint8Array(await fs.readFile(file));
  } catch (e) {
    usage(`${file}: cannot read (${e.code || e.message})`);
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      format: ext === '.glb' ? 'glb' : 'gltf',
      maxIssues: 0,
      externalResourceFunction: resourceLoader(file),
    });
  } catch (e) {
    // The validator rejects only input it cannot even start on; that is the file's fault.
    const message = String(e && e.message ? e.message : e).split('\n')[0];
    return {
      file, errors: 1, warnings: 0, infos: 0,
      messages: [{ code: 'VALIDATOR_REJECTED', message, severity: 'error', pointer: '' }],
    };
  }
  const issues = report.issues || {};
  const messages = (issues.messages || [])
    .filter((m) => m.severity === 0 || m.severity === 1)
    .map((m) => ({
      code: m.code,
      message: m.message,
      severity: SEVERITY[m.severity] ?? String(m.severity),
      pointer: m.pointer ?? '',
    }));
  return {
    file,
    errors: issues.numErrors ?? 0,
    warnings: issues.numWarnings ?? 0,
    infos: issues.numInfos ?? 0,
    messages,
  };
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0 || files.some((f) => f.startsWith('-'))) {
    usage('usage: validate.mjs FILE.glb|FILE.gltf...');
  }
  const results = [];
  for (const f of files) results.push(await validateFile(f));
  process.stdout.write(JSON.stringify({ files: results }) + '\n');
  process.exitCode = results.every((r) => r.errors === 0) ? 0 : 1;
}

main().catch((e) => {
  process.stderr.write(`validate.mjs: internal error: ${String(e && e.stack ? e.message : e).split('\n')[0]}\n`);
  process.exit(2);
});
