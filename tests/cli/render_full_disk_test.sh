#!/usr/bin/env bash
# `pace render` onto a full disk: a clear error, exit 1, only complete frames left, no temporary
# files. The disk is a 64 KiB tmpfs (about 16 frames); mounting one needs root, so elsewhere the
# test tells ctest it was skipped (exit 77, SKIP_RETURN_CODE). Usage: render_full_disk_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
scene=$2/scenes/ball_parametric_top.json
source "$(dirname "$0")/cli_test_lib.sh"

full=$work/full
mkdir -p "$full"
if ! mount -t tmpfs -o size=64k tmpfs "$full" 2>"$work/mount.err"; then
  echo "skipped: cannot mount a tmpfs here: $(cat "$work/mount.err")"
  exit 77
fi
trap 'umount "$full" 2>/dev/null; rm -rf "$work"' EXIT

code=$(exit_code "$pace" render "$scene" --frames 1-25 -o "$full/b.####.exr" --quiet)
check "a full disk exits with code 1" test "$code" -eq 1
check "a full disk is reported as such, in one line" \
  bash -c "grep -q 'No space left on device' '$work/stderr' && test \$(wc -l < '$work/stderr') -eq 1"
frames=$(find "$full" -name 'b.*.exr' | wc -l)
check "some frames were written before the disk filled ($frames)" test "$frames" -ge 1 -a "$frames" -lt 25
complete=true
for f in "$full"/b.*.exr; do [ -e "$f" ] || continue; oiiotool --info "$f" >/dev/null 2>&1 || complete=false; done
check "a full disk leaves only complete frames" $complete
check "a full disk leaves no temporary files" test -z "$(find "$full" -name '.*' -type f)"
finish
