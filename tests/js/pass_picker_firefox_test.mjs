// The review page's pass picker in Debian's Firefox ESR (puppeteer-core, WebDriver BiDi): every check of
// pass_picker_checks.mjs. Usage: node pass_picker_firefox_test.mjs PACE SOURCE_DIR
import * as firefox from './firefox.mjs';
import { testPassPicker } from './pass_picker_checks.mjs';

await testPassPicker(firefox, process.argv.slice(2));
