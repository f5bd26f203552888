// The Khronos glTF Validator as the reference for where pace says a file from the wild is wrong:
// for every gltf/wild_*.gltf case of tests/bad_input/catalogue.txt (refused) and warnings.txt (drawn
// with a warning), the JSON pointer in pace's expected line must be one the validator names, and
// the validator must find an error in the file. extensionsUsed warnings are left out: an extension
// pace does not read is no error to the validator.
//   node validator_pointers_test.mjs [SOURCE_DIR]
// Exit 0: all agree; 1: a pointer the validator does not name; 77: the validator is not installed.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

let validator;
try {
  validator = (await import('gltf-validator')).default;
} catch (error) {
  console.log(`SKIP: gltf-validator is not installed (bash scripts/js_setup.sh): ${error.message}`);
  process.exit(77);
}

const source = process.argv[2] ?? path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const bad = path.join(source, 'tests/bad_input');

// [file, pointer] of each wild_ case: the first column, and the pointer after "file: ".
const cases = [];
for (const list of ['catalogue.txt', 'warnings.txt']) {
  for (const line of fs.readFileSync(path.join(bad, list), 'utf8').split('\n')) {
    const columns = line.split('|').map((column) => column.trim());
    if (line.startsWith('#') || !/^gltf\/wild_.*\.gltf$/.test(columns[0])) continue;
    const expected = columns[columns.length - 1];
    const match = expected.match(new RegExp(`^${columns[0].replace(/[.]/g, '\\.')}: (/[^:]*):`));
    if (!match) {
      console.log(`FAIL ${list}: ${columns[0]}: no JSON pointer after the file name in "${expected}"`);
      process.exit(1);
    }
    if (!match[1].startsWith('/extensionsUsed')) cases.push([columns[0], match[1]]);
  }
}

let failed = 0;
for (const [file, pointer] of cases) {
  const bytes = new Uint8Array(fs.readFileSync(path.join(bad, 'scenes', file)));
  const report = await validator.validateBytes(bytes, { uri: path.basename(file), maxIssues: 0 });
  const named = report.issues.messages.map((message) => message.pointer);
  const errors = report.issues.messages.filter((message) => message.severity === 0);
  const ok = errors.length > 0 && named.includes(pointer);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${file}: pace names ${pointer}; the validator names ` +
              `${errors.map((message) => `${message.code} ${message.pointer}`).join(', ') || 'no error'}`);
  if (!ok) failed++;
}
if (cases.length < 7) {
  console.log(`FAIL: only ${cases.length} wild_ cases found`);
  failed++;
}
process.exit(failed > 0 ? 1 : 0);
