#!/usr/bin/env bash
# Runs Blender in the background for the tests: blender.sh ARGS... → blender -b --factory-startup
# --python-exit-code 1 ARGS... (a Python error in a script is then a failure, not exit 0).
# Blender's embedded Python takes its prefix from the first python3.11 on PATH, so under a pyenv or
# virtualenv python (ctest started from one) it would lose Debian's numpy: run it with the
# system's PATH. Exits 77 (ctest's skip code) when Blender is not installed.
set -euo pipefail
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
if ! command -v blender >/dev/null 2>&1; then
  echo "blender.sh: SKIP: blender not found (scripts/setup.sh installs Debian's blender)" >&2
  exit 77
fi
exec blender -b --factory-startup --python-exit-code 1 "$@"
