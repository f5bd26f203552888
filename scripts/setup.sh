#!/usr/bin/env bash
# Installs the Debian 12 packages pace needs. Two sets:
#   setup.sh          building the `pace` executable and running it (scripts/preview.sh): the
#                     compiler, CMake and the libraries pace links, and the font its plots use
#   setup.sh --test   also what the tests and benchmarks build with and the references they check
#                     pace against (scripts/test.sh): Catch2, idiff, Blender, browsers, Slurm, ...
#   --list            prints the set's packages, one a line, and installs nothing (to measure a set:
#                     apt-get install -s $(bash scripts/setup.sh --list))
# Safe to run again: it asks apt only for what is missing, and does nothing when all is there.
set -euo pipefail

with_tests=false
list_only=false
for argument in "$@"; do
  case "$argument" in
    --test) with_tests=true ;;
    --list) list_only=true ;;
    *) echo "setup: unknown option '$argument' (usage: setup.sh [--test] [--list])" >&2; exit 2 ;;
  esac
done

# Building and running pace (cmake/Dependencies.cmake, tools/cli/CMakeLists.txt).
packages=(
  build-essential cmake pkg-config
  libembree-dev libopenimageio-dev libglm-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libtinyobjloader-dev libtbb-dev
  zlib1g-dev  # the review page's inline pass previews (tools/review/src/pass_previews.cpp)
  libopenexr-dev  # EXR frames written through OpenEXR (renderer/image)
  libisal-dev  # every zlib stream pace writes (EXR zip chunks, PNG's IDAT) deflated by ISA-L (renderer/image/src/zlib_stream.h)
  # glTF (tinygltf), the live server (cpp-httplib), movies (libav*)
  libtinygltf-dev libcpp-httplib-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  fonts-dejavu-core  # the labels of pace's plots (tools/pictures/include/pace/pictures/plot_canvas.h)
  # the Python module `import pace` (python/, built by default for Debian's /usr/bin/python3)
  pybind11-dev python3-dev python3-numpy
)
if $with_tests; then
  packages+=(
    catch2 libbenchmark-dev  # the unit tests and the benchmarks (PACE_BUILD_TESTS, PACE_BUILD_BENCHMARKS)
    git clang-format  # scripts/format.sh --check (CI): git lists the sources, clang-format checks them
    ccache  # scripts/test.sh's four build trees share their objects
    python3  # the glTF, Blender and ctest-skip checks (tests/gltf, tests/blender, tests/check_skips.py)
    # independent references: OpenImageIO's idiff and oiiotool, OpenEXR's exrheader, ffprobe and
    # ffmpeg (pace movie's files)
    openimageio-tools openexr ffmpeg
    # Blender (glTF import, Cycles); 3.4's glTF importer needs numpy (python3-numpy, in the first set)
    blender
    # the Python module's tests (python/tests): pytest, SciPy (curves, arc length), OpenImageIO's
    # Python binding (reads the EXR pace render writes)
    python3-pytest python3-scipy python3-openimageio
    chromium      # review pages, driven by playwright-core (tests/js)
    firefox-esr   # the review page in Firefox too (tests/js/review_firefox_test.mjs, puppeteer-core)
    slurm-wlm munge  # the one-node Slurm cluster the farm: tests start (scripts/slurm_local.sh)
    strace  # tests/export/retime_cli_test.sh: pace retime opens its input once
    clang libclang-rt-14-dev  # the libFuzzer targets (tests/fuzz, PACE_TEST_FUZZ)
    # benchmarks: Embree's own viewer (bench/primary_rays_benchmark.sh), peak memory
    # (/usr/bin/time, bench/sequence_benchmark.sh), the share of time in Embree (perf)
    embree-tools time linux-perf
  )
  # Node.js and npm run the JavaScript references (tests/js, scripts/js_setup.sh); machines of this
  # kind come with Node 20, elsewhere Debian's own is enough.
  command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
fi

if $list_only; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

set_name=$($with_tests && echo "build, run and test" || echo "build and run")
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages to $set_name present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
