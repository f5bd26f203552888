// The timing editor of `pace serve` in Debian's Chromium (playwright-core): timing_page_checks.mjs.
// Usage: node timing_page_test.mjs PACE SOURCE_DIR
import * as chromium from './chromium.mjs';
import { testTimingPage } from './timing_page_checks.mjs';

await testTimingPage(chromium, process.argv.slice(2));
