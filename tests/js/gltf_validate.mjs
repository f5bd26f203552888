// Validates glTF assets with the Khronos glTF Validator: node gltf_validate.mjs FILE...
// Prints one summary line per file (errors, warnings, infos) and every error and warning with its
// JSON pointer; exits 1 if any file has an error (or cannot be read), 0 otherwise. External
// resources (.bin, images) are loaded relative to the file, so a missing one is an error too.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node gltf_validate.mjs FILE.gltf|FILE.glb...');
  process.exit(2);
}

let failed = 0;
for (const file of files) {
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      maxIssues: 0,
      writeTimestamp: false,
      externalResourceFunction: async (uri) => {
        if (uri.startsWith('data:')) throw new Error('data: URIs are decoded by the validator itself');
        return new Uint8Array(fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri))));
      },
    });
  } catch (error) {
    console.error(`${file}: validator could not read the file: ${error}`);
    failed++;
    continue;
  }
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  const shown = messages.filter((m) => m.severity <= 1);
  for (const m of shown.slice(0, 20)) {
    console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  if (shown.length > 20) console.log(`  ... and ${shown.length - 20} more errors and warnings`);
  if (numErrors > 0) failed++;
}
process.exit(failed > 0 ? 1 : 0);
