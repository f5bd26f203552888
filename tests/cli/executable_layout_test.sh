#!/usr/bin/env bash
# The `pace` executable's layout (docs/executables.md): `pace render` — what every farm task and
# every preview runs — neither links nor loads OpenImageIO or libav*, even with --skip-existing
# checking frames on disk; the subcommands that need them come from the module pace_tools.so,
# loaded on demand, and work through `pace` as before; without the module, render still works
# and the others say so in one line, exit 1.
# Usage: executable_layout_test.sh PACE_BINARY SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
scene=$source_dir/scenes/ball_parametric_top.json
source "$(dirname "$0")/cli_test_lib.sh"

heavy='libOpenImageIO|libav(codec|format|util|filter|device)|libswscale|libswresample'

# Linked: the executable's own NEEDED entries, and everything the loader would map for it.
check "pace's NEEDED entries name no OpenImageIO or libav" bash -c "! readelf -d '$pace' | grep NEEDED | grep -Eq '$heavy'"
check "ldd pace (every library, transitively) has no OpenImageIO or libav" bash -c "! ldd '$pace' | grep -Eq '$heavy'"

# Loaded: what the dynamic loader maps while real renders run (LD_DEBUG=libs names every library
# it opens, dlopen()ed ones too).
loaded() { LD_DEBUG=libs "$@" 2>&1 >/dev/null | grep -E 'calling init: ' || true; }
render_png=$(loaded "$pace" render "$scene" --frames 1-2 -o "$work/png/b.####.png" --quiet)
check "a PNG render loads ISA-L, its deflate engine" grep -q libisal <<< "$render_png"
check "a PNG render loads no OpenImageIO or libav" bash -c "! grep -Eq '$heavy' <<< '$render_png'"
render_exr=$(loaded "$pace" render "$scene" --frames 1-2 -o "$work/exr/b.####.exr" --aov depth --quiet)
check "an EXR render loads OpenEXR" grep -q libOpenEXR <<< "$render_exr"
check "an EXR render loads no OpenImageIO or libav" bash -c "! grep -Eq '$heavy' <<< '$render_exr'"
rm "$work/exr/b.0002.exr"
skip_exr=$(loaded "$pace" render "$scene" --frames 1-2 -o "$work/exr/b.####.exr" --aov depth --skip-existing --quiet)
check "--skip-existing over EXR frames with passes loads no OpenImageIO or libav" \
  bash -c "! grep -Eq '$heavy' <<< '$skip_exr'"
check "  ... and renders the missing frame" test -f "$work/exr/b.0002.exr"
skip_png=$(loaded "$pace" render "$scene" --frames 1-3 -o "$work/png/b.####.png" --skip-existing --quiet)
check "--skip-existing over PNG frames loads no OpenImageIO or libav" bash -c "! grep -Eq '$heavy' <<< '$skip_png'"
check "pace --version loads no OpenImageIO or libav" bash -c "! LD_DEBUG=libs '$pace' --version 2>&1 | grep -Eq '$heavy'"
# The check above can see a load: a command that reads frames loads OpenImageIO.
compare_run=$(loaded "$pace" compare "$work/png/b.0001.png" "$work/png/b.0001.png")
check "pace compare loads OpenImageIO (through the module)" grep -q libOpenImageIO <<< "$compare_run"
check "  ... and the module" grep -q pace_tools.so <<< "$compare_run"

# The moved subcommands through `pace`: every one is listed, in the order it always had, and runs.
"$pace" --help > "$work/help.txt"
listed=$(sed -n '/^Subcommands:/,$p' "$work/help.txt" | awk 'NF > 1 && $1 !~ /:$/ {print $1}' | tr '\n' ' ')
check "pace --help lists every subcommand in order ($listed)" \
  test "$listed" = "render compare speed sheet gif review serve movie export retime farm "
for command in compare speed sheet gif review serve movie retime farm; do
  check "pace $command --help works through the module" bash -c "'$pace' $command --help | grep -q 'Usage: .*$command'"
done
check "pace compare runs: identical frames pass (exit 0)" \
  test "$(exit_code "$pace" compare "$work/png/b.0001.png" "$work/png/b.0001.png")" -eq 0
check "pace compare keeps its own bad-input code (5)" test "$(exit_code "$pace" compare only-one.png)" -eq 5
check "pace speed runs" bash -c "'$pace' speed '$scene' --json | grep -q '\"objects\"'"
check "an unknown subcommand is still a usage error (exit 2)" test "$(exit_code "$pace" no-such-command)" -eq 2
"$pace" render "$scene" --frames 1 -o "$work/speed/b.####.png" --shading speed --quiet
check "render --shading speed gets its colours from the module" test -f "$work/speed/b.0001.png"

# Without the module: render is whole on its own; a tool command fails in one line, exit 1.
mkdir -p "$work/alone/bin"
cp "$pace" "$work/alone/bin/pace"
"$work/alone/bin/pace" render "$scene" --frames 1 -o "$work/alone/f.####.exr" --quiet
check "pace render works without the module" test -f "$work/alone/f.0001.exr"
code=$(exit_code "$work/alone/bin/pace" compare a.png b.png)
check "a tool command without the module exits 1" test "$code" -eq 1
check "  ... in one line naming the module" bash -c \
  "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'pace: cannot load the tool commands: .*pace_tools.so' '$work/stderr'"

finish
