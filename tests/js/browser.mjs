// Shared by the browser tests: Debian's Chromium driven by playwright-core (never a downloaded
// browser), with what a headless root container needs, a fresh profile each run (playwright makes
// and removes one), every console error, page error and request recorded, and named checks
// counted as tests/cli/cli_test_lib.sh counts them.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

export const chromiumPath = '/usr/bin/chromium';
// ctest's SKIP_RETURN_CODE for these tests: the browser is not installed.
export const skipCode = 77;

const flags = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  // Screenshots compare pixels with PNG files: no display colour profile in between.
  '--force-color-profile=srgb',
];

export async function launchBrowser() {
  if (!existsSync(chromiumPath)) {
    console.log(`SKIP: ${chromiumPath} is not installed (tools/setup.sh installs it)`);
    process.exit(skipCode);
  }
  return chromium.launch({ executablePath: chromiumPath, headless: true, args: flags, timeout: 60000 });
}

// A page that records what a reviewer would not want: console errors, uncaught exceptions, and
// any request to a URL `allowed` refuses (those are aborted, so nothing leaves the machine).
export async function watchedPage(browser, allowed) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const record = { consoleErrors: [], pageErrors: [], requests: [], refused: [] };
  page.on('console', (message) => {
    if (message.type() === 'error') record.consoleErrors.push(message.text());
  });
  page.on('pageerror', (error) => record.pageErrors.push(String(error)));
  page.on('request', (request) => record.requests.push(request.url()));
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (allowed(url)) return route.continue();
    record.refused.push(url);
    return route.abort();
  });
  return { context, page, record };
}

// Named checks, counted; `finish()` prints the tally and sets the exit code.
export function checks() {
  let passed = 0;
  let failed = 0;
  return {
    check(name, condition, detail = '') {
      if (condition) {
        passed += 1;
        console.log(`ok   ${name}`);
      } else {
        failed += 1;
        console.log(`FAIL ${name}${detail ? `: ${detail}` : ''}`);
      }
      return condition;
    },
    finish() {
      console.log(`${passed} passed, ${failed} failed`);
      process.exitCode = failed === 0 ? 0 : 1;
    },
  };
}

// OpenImageIO's idiff (not pace) on two image files: its exit code (0 pass, 1 warn, 2 fail, ...)
// and its report. `thresholds` are idiff's own flags.
export function idiff(a, b, thresholds = ['-fail', '0.004', '-failpercent', '0.1']) {
  try {
    const out = execFileSync('idiff', [...thresholds, a, b], { encoding: 'utf8' });
    return { code: 0, out };
  } catch (error) {
    return { code: error.status, out: `${error.stdout}${error.stderr}` };
  }
}

export function run(command, args, options = {}) {
  return execFileSync(command, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], ...options });
}
