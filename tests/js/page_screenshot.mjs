// Saves a screenshot of a review page, as docs/review.png was made:
//   node tests/js/page_screenshot.mjs file://$PWD/out/preview/index.html docs/review.png [KEY ...]
// KEYs are pressed first, in order (playwright key names: ArrowRight, End, o, g, ...).
import { launchBrowser, watchedPage } from './chromium.mjs';

const [url, output, ...keys] = process.argv.slice(2);
const browser = await launchBrowser();
try {
  const { page } = await watchedPage(browser, () => true);
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('status').textContent === 'ready', null, { timeout: 60000 });
  for (const key of keys) await page.keyboard.press(key);
  await page.screenshot({ path: output });
} finally {
  await browser.close();
}
