// Debian's Chromium driven by playwright-core (never a downloaded browser), with what a headless
// root container needs and a fresh profile each run (playwright makes and removes one).
import { chromium } from 'playwright-core';
import { recordPage, requireBrowser, viewport } from './browser.mjs';

export const chromiumPath = '/usr/bin/chromium';

const flags = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  // Screenshots compare pixels with PNG files: no display colour profile in between.
  '--force-color-profile=srgb',
];

export async function launchBrowser() {
  requireBrowser(chromiumPath);
  return chromium.launch({ executablePath: chromiumPath, headless: true, args: flags, timeout: 60000 });
}

// A recorded page (browser.mjs recordPage) on which every request `allowed` refuses is aborted,
// and `shoot(selector, file)` saves a screenshot of one element.
export async function watchedPage(browser, allowed) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const record = recordPage(page, allowed);
  await context.route('**/*', (route) => (record.admits(route.request().url()) ? route.continue() : route.abort()));
  const shoot = (selector, file) => page.locator(selector).screenshot({ path: file });
  return { page, record, shoot, seesFileRequests: true };
}
