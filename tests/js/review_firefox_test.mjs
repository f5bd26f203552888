// `pace review` in Debian's Firefox ESR (puppeteer-core over WebDriver BiDi), used as a person
// would: every check of review_page_checks.mjs. Usage: node review_firefox_test.mjs PACE SOURCE_DIR
import * as firefox from './firefox.mjs';
import { testReviewPage } from './review_page_checks.mjs';

await testReviewPage(firefox, process.argv.slice(2));
