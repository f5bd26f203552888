#!/usr/bin/env bash
# Installs the Debian 12 packages pace builds, tests and benchmarks with.
# Safe to run again: it asks apt only for what is missing, and does nothing when all is there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libembree-dev libopenimageio-dev libglm-dev catch2 nlohmann-json3-dev
  libcli11-dev libfmt-dev libtinyobjloader-dev libbenchmark-dev libtbb-dev
  openimageio-tools openexr embree-tools fonts-dejavu-core
  clang libclang-rt-14-dev clang-format ccache time python3
  # glTF (tinygltf), the live server (cpp-httplib), movies (libav*), their checks (ffprobe)
  libtinygltf-dev libcpp-httplib-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  # independent references and services the tests start themselves: Blender (glTF import, Cycles),
  # Chromium (review pages, driven by playwright-core), a one-node Slurm cluster with munge
  blender chromium slurm-wlm munge
  firefox-esr  # the review page in Firefox too (tests/js/review_firefox_test.mjs, driven by puppeteer-core)
  python3-numpy  # Blender 3.4's glTF importer needs numpy; --no-install-recommends leaves it out
  linux-perf  # bench/preview_benchmark.sh: the share of trace time inside Embree
  strace  # tests/export/retime_cli_test.sh: pace retime opens its input once
)
# Node.js and npm run the JavaScript references (tests/js, scripts/js_setup.sh); machines of this kind
# come with Node 20, elsewhere Debian's own is enough.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
