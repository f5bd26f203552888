// `pace serve` in Debian's Firefox ESR (puppeteer-core over WebDriver BiDi): every check of
// serve_page_checks.mjs. Usage: node serve_firefox_test.mjs PACE SOURCE_DIR
import * as firefox from './firefox.mjs';
import { testServePage } from './serve_page_checks.mjs';

await testServePage(firefox, process.argv.slice(2));
