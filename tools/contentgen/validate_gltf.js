#!/usr/bin/env node
// Validates glTF files with the Khronos glTF validator (npm `gltf-validator`),
// loading external resources (.bin, images) relative to each file.
// Usage: node validate_gltf.js [--triangles] FILE... ; exits 1 if any file has an error.
// --triangles also prints "triangles: N", the scene's triangle count (every
// node's mesh counted once per node that instances it).
// The package is found through NODE_PATH or, by default, <repo>/build/node
// (tools/contentgen/install_validator.sh installs it there).
'use strict';
const fs = require('fs');
const path = require('path');

function loadValidator() {
  const prefixes = [process.env.GLTF_VALIDATOR_PREFIX, path.join(__dirname, '..', '..', 'build', 'node')];
  for (const prefix of prefixes) {
    if (!prefix) continue;
    const dir = path.join(prefix, 'node_modules', 'gltf-validator');
    if (fs.existsSync(dir)) return require(dir);
  }
  return require('gltf-validator');  // NODE_PATH or a global install
}

// The JSON of a .gltf or .glb file.
function readJson(bytes) {
  const buf = Buffer.from(bytes);
  if (buf.length >= 20 && buf.toString('latin1', 0, 4) === 'glTF') {
    const length = buf.readUInt32LE(12);
    return JSON.parse(buf.toString('utf8', 20, 20 + length));
  }
  return JSON.parse(buf.toString('utf8'));
}

function countTriangles(gltf) {
  const meshTriangles = (gltf.meshes || []).map((mesh) => mesh.primitives.reduce((sum, p) => {
    const mode = p.mode === undefined ? 4 : p.mode;
    if (mode !== 4) return sum;
    const count = p.indices !== undefined ? gltf.accessors[p.indices].count
                                          : gltf.accessors[p.attributes.POSITION].count;
    return sum + Math.floor(count / 3);
  }, 0));
  return (gltf.nodes || []).reduce((sum, n) => sum + (n.mesh !== undefined ? meshTriangles[n.mesh] : 0), 0);
}

let printTriangles = false;

async function validate(file) {
  const validator = loadValidator();
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // no limit
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(dir, decodeURIComponent(uri)), (err, data) => {
        if (err) reject(err.toString()); else resolve(new Uint8Array(data));
      });
    }),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ` +
              `${i.numHints} hints (validator ${report.validatorVersion})`);
  // Errors and warnings: the first few of each code, then a count.
  const shown = {};
  for (const m of i.messages) {
    if (m.severity > 1) continue;
    shown[m.code] = (shown[m.code] || 0) + 1;
    const severity = m.severity === 0 ? 'error' : 'warning';
    if (shown[m.code] <= 3) console.log(`  ${severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  for (const code of Object.keys(shown).sort()) {
    if (shown[code] > 3) console.log(`  ... ${code}: ${shown[code]} in all`);
  }
  if (printTriangles) console.log(`triangles: ${countTriangles(readJson(bytes))}`);
  return i.numErrors;
}

(async () => {
  let files = process.argv.slice(2);
  printTriangles = files.includes('--triangles');
  files = files.filter((f) => f !== '--triangles');
  if (files.length === 0) {
    console.error('usage: node validate_gltf.js FILE.gltf|FILE.glb ...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.log(`${f}: validation failed: ${e}`);
      errors += 1;
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
