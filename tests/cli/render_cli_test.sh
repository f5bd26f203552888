#!/usr/bin/env bash
# `pace render` end to end, through the real executable: formats and metadata, byte-identical
# reruns, thread counts, --skip-existing, chunked frame ranges, a render killed mid-sequence,
# the default scene, and the --stats line (a full disk: render_full_disk_test.sh).
# Usage: render_cli_test.sh PACE_BINARY SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
scene=$source_dir/scenes/ball_parametric_top.json
source "$(dirname "$0")/cli_test_lib.sh"

# Help and version.
check "--version prints the version" bash -c "'$pace' --version | grep -q '^pace [0-9]'"
check "render --help lists the options" bash -c "'$pace' render --help | grep -q -- '--skip-existing'"

# PNG: size, channels, 8-bit; EXR: half float, zip, metadata.
"$pace" render "$scene" --frames 1-3 -o "$work/png/ball.####.png" --quiet
check "three PNG frames are written" test "$(ls "$work/png" | wc -l)" -eq 3
check "PNG frames are 320x320 RGBA uint8" bash -c "oiiotool --info '$work/png/ball.0002.png' | grep -Eq '320 x +320, 4 channel, uint8'"
check "PNG frames name their alpha channel" bash -c "oiiotool --info -v '$work/png/ball.0002.png' | grep -q 'channel list: R, G, B, A'"
"$pace" render "$scene" --frames 5 -o "$work/exr/ball.%04d.exr" --quiet
exr=$work/exr/ball.0005.exr
check "EXR frames are RGBA half float" bash -c "oiiotool --info '$exr' | grep -q '4 channel, half'"
check "EXR frames name their alpha channel" bash -c "exrheader '$exr' | grep -A5 channels | grep -q '^ *A, 16-bit floating-point'"
check "EXR frames are zip-compressed" bash -c "exrheader '$exr' | grep -q 'compression.*zip'"
check "EXR frames record FramesPerSecond" bash -c "exrheader '$exr' | grep -q 'FramesPerSecond'"
check "EXR frames record the frame number" bash -c "oiiotool --info -v '$exr' | grep -q 'pace:frame: 5'"
check "EXR frames record the scene file" bash -c "oiiotool --info -v '$exr' | grep -q 'ball_parametric_top.json'"

# Byte-identical reruns, and the same bytes whatever the thread count.
"$pace" render "$scene" --frames 5 -o "$work/again/ball.####.exr" --quiet
"$pace" render "$scene" --frames 5 -o "$work/one_thread/ball.####.exr" --threads 1 --quiet
check "two renders are byte-identical" cmp -s "$exr" "$work/again/ball.0005.exr"
check "one thread and all threads are byte-identical" cmp -s "$exr" "$work/one_thread/ball.0005.exr"

# --skip-existing renders only what is missing or unreadable.
rm "$work/png/ball.0002.png"
head -c 100 "$work/png/ball.0003.png" > "$work/truncated" && mv "$work/truncated" "$work/png/ball.0003.png"
# Inode and modification time to the nanosecond: a frame written again is a new file renamed into
# place, so even a rewrite within the same second shows.
identity() { stat -c '%i %.9Y' "$1"; }
before=$(identity "$work/png/ball.0001.png")
stats=$("$pace" render "$scene" --frames 1-3 -o "$work/png/ball.####.png" --skip-existing --stats --quiet)
check "--skip-existing renders the missing and the truncated frame only" bash -c "echo '$stats' | grep -q 'frames=2 '"
check "--skip-existing leaves complete frames alone" test "$before" = "$(identity "$work/png/ball.0001.png")"
"$pace" render "$scene" --frames 1-3 -o "$work/png_fresh/ball.####.png" --quiet
check "the resumed sequence equals a fresh one" diff -r "$work/png" "$work/png_fresh"

# Chunks of a range give the same frames as the whole range.
"$pace" render "$scene" --frames 1-6 -o "$work/whole/b.####.png" --quiet
"$pace" render "$scene" --frames 1-3 -o "$work/chunks/b.####.png" --quiet
"$pace" render "$scene" --frames 4-6 -o "$work/chunks/b.####.png" --quiet
check "chunked frame ranges give identical frames" diff -r "$work/whole" "$work/chunks"

# A render killed with SIGKILL leaves only complete frames; a rerun completes the sequence.
frame_count=25  # the scene's range, 1-25
"$pace" render "$scene" -o "$work/killed/b.####.exr" --samples 16 --quiet &
victim=$!
for _ in $(seq 1 400); do
  [ "$(find "$work/killed" -name 'b.*.exr' 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.05
done
kill -9 "$victim" 2>/dev/null || true
set +e
wait "$victim" 2>/dev/null
status=$?
set -e
written=$(find "$work/killed" -name 'b.*.exr' | wc -l)
check "the render was killed mid-sequence (status $status, $written of $frame_count frames)" \
  test "$status" -eq 137 -a "$written" -ge 2 -a "$written" -lt "$frame_count"
all_complete=true
for f in "$work"/killed/b.*.exr; do oiiotool --info "$f" >/dev/null 2>&1 || all_complete=false; done
check "a killed render leaves only complete frames" $all_complete
"$pace" render "$scene" -o "$work/killed/b.####.exr" --samples 16 --skip-existing --quiet
"$pace" render "$scene" -o "$work/single/b.####.exr" --samples 16 --quiet
check "a resumed killed render equals a single run" diff -r "$work/killed" "$work/single"

# Bad input through the real binary: exit 2, one line, nothing written (the whole catalogue runs in
# process, tests/bad_input/test_catalogue.cpp; exit 1 is render_full_disk_test.sh's).
code=$(exit_code "$pace" render "$source_dir/tests/bad_input/scenes/number_negative_radius.json" \
  -o "$work/bad/f.####.png" --quiet)
check "a bad scene exits 2" test "$code" -eq 2
check "  ... with one line naming file:line:column, pointer and what was expected" bash -c \
  "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'number_negative_radius.json:3:57: /objects/0/radius: expected a positive number, got -0.4' '$work/stderr'"
check "  ... and writes nothing" test ! -e "$work/bad"

# The default scene, from outside the source tree; the --stats line.
(cd "$work" && "$pace" render --frames 1 -o "$work/default/p.####.png" --width 160 --height 90 --stats --quiet) > "$work/stats.txt"
check "without a scene the default preview renders" test -f "$work/default/p.0001.png"
check "--stats prints its one line" grep -Eq '^stats: frames=1 pixels=14400 rays=[0-9]+ trace_s=[0-9.]+ total_s=[0-9.]+ mrays_per_s=[0-9.]+ evaluate_s=[0-9.]+ encode_s=[0-9.]+ wait_s=[0-9.]+$' "$work/stats.txt"

finish
