// The timing editor of `pace serve` in Debian's Firefox ESR (puppeteer-core over WebDriver BiDi):
// timing_page_checks.mjs. Usage: node timing_firefox_test.mjs PACE SOURCE_DIR
import * as firefox from './firefox.mjs';
import { testTimingPage } from './timing_page_checks.mjs';

await testTimingPage(firefox, process.argv.slice(2));
