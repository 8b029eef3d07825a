// Runs the Khronos glTF validator (npm gltf-validator, a library) over every .gltf/.glb in a
// folder. Exit 0 when every file has 0 errors and 0 warnings, except files named
// expect-error-*, which must have at least one error (proof that the check can fail).
// usage: node validate_gltf.mjs VALIDATOR_PREFIX FOLDER MIN_FILES
//   VALIDATOR_PREFIX: the folder `npm ci --prefix` installed into (holds node_modules/)
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const [prefix, folder, minFiles] = process.argv.slice(2);
if (!prefix || !folder) {
  console.error('usage: node validate_gltf.mjs VALIDATOR_PREFIX FOLDER MIN_FILES');
  process.exit(2);
}
const require = createRequire(path.join(path.resolve(prefix), 'package.json'));
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  // Only when install_validator.sh skipped (no npm); a failed install stops ctest before this.
  console.error(`gltf-validator is not installed under ${prefix}: ${e.message}`);
  process.exit(77);
}

const files = fs.readdirSync(folder).filter((f) => /\.(gltf|glb)$/i.test(f)).sort();
if (files.length < Number(minFiles || 1)) {
  console.error(`found ${files.length} glTF files in ${folder}, expected at least ${minFiles}`);
  process.exit(1);
}

let failed = 0;
for (const name of files) {
  const full = path.join(folder, name);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(full)), {
    uri: name,
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(folder, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const i = report.issues;
  const expectError = name.startsWith('expect-error-');
  const ok = expectError ? i.numErrors > 0 : i.numErrors === 0 && i.numWarnings === 0;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}: ${i.numErrors} errors, ${i.numWarnings} warnings, ` +
              `${i.numInfos} infos, ${i.numHints} hints` + (expectError ? ' (errors expected)' : ''));
  for (const m of i.messages) console.log(`       [${m.severity}] ${m.code} ${m.pointer || ''}: ${m.message}`);
  if (!ok) failed++;
}
console.log(`validator ${validator.version()}: ${files.length - failed} of ${files.length} files as expected`);
process.exit(failed ? 1 : 0);
