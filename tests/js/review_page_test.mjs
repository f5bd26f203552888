// `pace review` in Debian's Chromium (playwright-core), used as a person would: every check of
// review_page_checks.mjs. Usage: node review_page_test.mjs PACE SOURCE_DIR
import * as chromium from './chromium.mjs';
import { testReviewPage } from './review_page_checks.mjs';

await testReviewPage(chromium, process.argv.slice(2));
