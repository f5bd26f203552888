#!/usr/bin/env bash
# Installs what is missing, builds pace and renders the default preview scene to out/preview/.
# The README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs" --target pace
build/tools/pace render scenes/preview.json -o out/preview/preview.####.png "$@"
echo "preview: frames in out/preview/ (step through them with any image viewer)"
