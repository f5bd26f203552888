#!/usr/bin/env bash
# Installs the npm packages of tests/js/ (three.js, glTF-Transform, the Khronos glTF Validator,
# playwright-core, puppeteer-core) exactly as tests/js/package-lock.json pins them, with `npm ci`.
# Does nothing when they are already installed from the same lockfile. Never downloads a browser:
# playwright-core drives Debian's /usr/bin/chromium, puppeteer-core Debian's /usr/bin/firefox-esr
# (puppeteer-core has no download step; PUPPETEER_SKIP_DOWNLOAD says so should a package want one).
# ctest runs this as the "setup: npm ci" fixture.
set -euo pipefail
cd "$(dirname "$0")/../tests/js"
if ! command -v npm >/dev/null 2>&1; then
  echo "js_setup: npm not found (scripts/setup.sh installs Node.js)" >&2
  exit 1
fi
stamp=node_modules/.pace-lock-stamp
if [ -f "$stamp" ] && cmp -s package-lock.json "$stamp"; then
  echo "js_setup: node_modules up to date"
  exit 0
fi
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 PUPPETEER_SKIP_DOWNLOAD=1 npm_config_audit=false npm_config_fund=false
npm ci --no-progress --loglevel=error
cp package-lock.json "$stamp"
echo "js_setup: installed $(ls node_modules | wc -l) packages"
