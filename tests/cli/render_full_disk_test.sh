#!/usr/bin/env bash
# `pace render` onto a full disk: a clear error, exit 1, only complete frames left (every pixel of
# each read back), no temporary files. The disk is a 64 KiB tmpfs (about 16 frames), mounted here
# and unmounted at the end. Mounting one needs root: as another user the test runs itself again in
# a user and mount namespace of its own (unshare -rm), where it is root; where neither is possible
# it tells ctest it was skipped (exit 77, SKIP_RETURN_CODE), which fails a CI run
# (tests/allowed_skips.txt). Usage: render_full_disk_test.sh PACE SOURCE_DIR
set -euo pipefail
if [ "$(id -u)" -ne 0 ] && [ -z "${PACE_FULL_DISK_NAMESPACE:-}" ] && unshare -rm true 2>/dev/null; then
  exec env PACE_FULL_DISK_NAMESPACE=1 unshare -rm bash "$0" "$@"
fi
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
# A frame is complete when all its pixels can be read: oiiotool --printstats decodes every one.
# (oiiotool --info reads only the header, and passes an EXR cut off in its pixel data.)
pixels_readable() { oiiotool "$1" --printstats >/dev/null 2>&1; }
complete=true
for f in "$full"/b.*.exr; do [ -e "$f" ] || continue; pixels_readable "$f" || complete=false; done
check "a full disk leaves only complete frames (every pixel read back)" $complete
# The reading itself can fail: a copy of the first frame cut to 90 % of its size (its header whole,
# its last pixel blocks gone) is refused, the whole copy is not.
first=$(find "$full" -name 'b.*.exr' | sort | head -n 1)
if [ -n "$first" ]; then
  cp "$first" "$work/whole.exr"
  head -c $(($(stat -c %s "$first") * 9 / 10)) "$first" >"$work/cut.exr"
fi
check "  (a whole frame reads back, one cut to 90 % does not)" \
  bash -c "$(declare -f pixels_readable); pixels_readable '$work/whole.exr' && ! pixels_readable '$work/cut.exr'"
check "a full disk leaves no temporary files" test -z "$(find "$full" -name '.*' -type f)"
finish
