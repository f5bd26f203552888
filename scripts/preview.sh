#!/usr/bin/env bash
# Installs what is missing, builds pace, renders the default preview scene and writes its review
# page to out/preview/: the README's first command. Its last line is the page's file:// URL, to
# open in a browser. Extra arguments go to `pace review` (e.g. --width 320 --height 180).
# It needs only what building and running pace need (scripts/setup.sh without --test): the tests and
# benchmarks are not configured here (scripts/test.sh turns them on again in the same build/).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPACE_BUILD_TESTS=OFF -DPACE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build -j"$jobs" --target pace _pace  # _pace: the Python module, build/python/pace
build/tools/pace review scenes/preview.json -o out/preview "$@"
