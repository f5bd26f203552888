// Debian's Firefox ESR driven by puppeteer-core over WebDriver BiDi (playwright-core drives only
// its own patched Firefox; puppeteer-core downloads nothing). puppeteer makes a fresh profile each
// run, with its automation preferences (no updates, telemetry or other background traffic), and
// removes it when the browser closes.
import puppeteer from 'puppeteer-core';
import { recordPage, requireBrowser, run, viewport } from './browser.mjs';

export const firefoxPath = '/usr/bin/firefox-esr';

// puppeteer's profile loosens one default that matters to a page opened from file://: Firefox
// gives every file its own origin. The test keeps Firefox's default, so the page meets what a
// reviewer's Firefox does.
const preferences = { 'security.fileuri.strict_origin_policy': true };

export async function launchBrowser() {
  requireBrowser(firefoxPath);
  const browser = await puppeteer.launch({
    browser: 'firefox', protocol: 'webDriverBiDi', executablePath: firefoxPath, headless: true,
    extraPrefsFirefox: preferences, timeout: 60000,
  });
  // Should the test die before it closes the browser, Firefox goes with it.
  process.on('exit', () => browser.process()?.kill('SIGKILL'));
  return browser;
}

// A recorded page (browser.mjs recordPage) on which every request `allowed` refuses is aborted,
// and `shoot(selector, file)` saves a screenshot of one element. Firefox's WebDriver BiDi reports
// http(s) requests but not file:// ones, so the record cannot list the frames a page
// loads from its folder (seesFileRequests); whatever leaves file:// is still seen and refused.
export async function watchedPage(browser, allowed) {
  const page = await browser.newPage();
  await page.setViewport({ ...viewport, deviceScaleFactor: 1 });
  const record = recordPage(page, allowed);
  await page.setRequestInterception(true);
  page.on('request', (request) => (record.admits(request.url()) ? request.continue() : request.abort()));
  const shoot = async (selector, file) => {
    await (await page.$(selector)).screenshot({ path: file });
    // WebDriver BiDi's screenshots carry an alpha channel, all opaque (a page is): keep the RGB,
    // as playwright's screenshots have it, to compare with frames shown as seen.
    run('oiiotool', [file, '--ch', 'R,G,B', '-o', file]);
  };
  return { page, record, shoot, seesFileRequests: false };
}
