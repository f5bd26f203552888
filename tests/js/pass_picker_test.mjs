// The review page's pass picker in Debian's Chromium (playwright-core): every check of
// pass_picker_checks.mjs. Usage: node pass_picker_test.mjs PACE SOURCE_DIR
import * as chromium from './chromium.mjs';
import { testPassPicker } from './pass_picker_checks.mjs';

await testPassPicker(chromium, process.argv.slice(2));
