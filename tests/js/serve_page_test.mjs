// `pace serve` in Debian's Chromium (playwright-core): every check of serve_page_checks.mjs.
// Usage: node serve_page_test.mjs PACE SOURCE_DIR
import * as chromium from './chromium.mjs';
import { testServePage } from './serve_page_checks.mjs';

await testServePage(chromium, process.argv.slice(2));
