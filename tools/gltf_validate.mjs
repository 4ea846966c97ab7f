// Runs the Khronos glTF validator (npm package gltf-validator, a JS library without a CLI) on
// each file given and prints its issues. Exit code: 0 = no error-severity issue, 1 = errors,
// 2 = usage / unreadable file, 77 = the gltf-validator package cannot be found.
// The package is looked up (in order) in $FURROW_GLTF_VALIDATOR_DIR (the package directory or a
// node_modules directory holding it), the usual Node resolution from this file and the current
// directory, every node_modules/.bin directory on PATH (as `npx -p` provides), and `npm root -g`.
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

function loadValidator() {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const candidates = [];
  const env = process.env.FURROW_GLTF_VALIDATOR_DIR;
  if (env) candidates.push(env, path.join(env, 'gltf-validator'), path.join(env, 'node_modules', 'gltf-validator'));
  for (const base of [here, process.cwd()]) candidates.push({ from: base });
  for (const dir of (process.env.PATH || '').split(path.delimiter)) {
    if (dir.endsWith(path.join('node_modules', '.bin'))) candidates.push(path.join(dir, '..', 'gltf-validator'));
  }
  try {
    const root = execFileSync('npm', ['root', '-g'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    if (root) candidates.push(path.join(root, 'gltf-validator'));
  } catch { /* npm missing: skip */ }
  for (const c of candidates) {
    try {
      if (typeof c === 'object') return createRequire(path.join(c.from, 'noop.js'))('gltf-validator');
      if (fs.existsSync(path.join(c, 'package.json'))) return createRequire(path.join(c, 'noop.js'))(c);
    } catch { /* try the next one */ }
  }
  return null;
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node gltf_validate.mjs FILE.glb|FILE.gltf ...');
  process.exit(2);
}
const validator = loadValidator();
if (!validator) {
  if (!process.env.FURROW_GLTF_VALIDATOR_QUIET_MISSING) console.error('gltf_validate: the gltf-validator package was not found (npm install gltf-validator@2.0.0-dev.3.10)');
  process.exit(77);
}
const severities = ['error', 'warning', 'info', 'hint'];
let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    process.exit(2);
  }
  const dir = path.dirname(path.resolve(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(dir, decodeURIComponent(uri)), (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      }),
  });
  const issues = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    console.log(`  ${severities[m.severity] ?? m.severity}: ${m.code} ${m.pointer ?? ''} ${m.message}`);
  }
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
