// Shared by the browser tests, whichever browser drives the page (chromium.mjs: Debian's Chromium
// through playwright-core; firefox.mjs: Debian's Firefox ESR through puppeteer-core over WebDriver
// BiDi; never a downloaded browser): the skip when a browser is not installed, a page's record of
// console errors, page errors and requests, named checks counted as tests/cli/cli_test_lib.sh
// counts them, and OpenImageIO's idiff.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';

// ctest's SKIP_RETURN_CODE for these tests: the browser is not installed.
export const skipCode = 77;

// Exits with skipCode, saying why on stderr, when the browser at `path` is not installed.
export function requireBrowser(path) {
  if (existsSync(path)) return;
  console.error(`SKIP: ${path} is not installed (scripts/setup.sh installs it)`);
  process.exit(skipCode);
}

// The viewport of every test page: wide enough for the picture beside the analysis, one CSS pixel
// per device pixel so that screenshots are the frames' own pixels.
export const viewport = { width: 1280, height: 900 };

// Records what a reviewer would not want: console errors, uncaught exceptions, and every request
// (playwright's and puppeteer's pages name these events and their methods alike). The browser
// module asks `admits(url)` of each request it intercepts and aborts it when false: a request
// `allowed` refuses is listed in `refused`, so nothing leaves the machine unseen.
export function recordPage(page, allowed) {
  const record = { consoleErrors: [], pageErrors: [], requests: [], refused: [] };
  record.admits = (url) => {
    if (allowed(url)) return true;
    record.refused.push(url);
    return false;
  };
  page.on('console', (message) => {
    if (message.type() === 'error') record.consoleErrors.push(message.text());
  });
  page.on('pageerror', (error) => record.pageErrors.push(String(error)));
  page.on('request', (request) => record.requests.push(request.url()));
  return record;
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
