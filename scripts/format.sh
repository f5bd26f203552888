#!/usr/bin/env bash
# Applies .clang-format to every C++ source in the repository; --check only lists the files that
# differ and exits 1 if there are any (scripts/test.sh runs it so in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--check" ]; then
  drift=()
  for f in "${files[@]}"; do
    clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || drift+=("$f")
  done
  if [ ${#drift[@]} -gt 0 ]; then
    echo "format: ${#drift[@]} file(s) differ from .clang-format (run bash scripts/format.sh):"
    printf '  %s\n' "${drift[@]}"
    exit 1
  fi
  echo "format: ${#files[@]} files match .clang-format"
else
  clang-format -i "${files[@]}"
fi
