#!/usr/bin/env bash
# Re-renders the golden frames into tests/golden/ and says which changed.
#
# Golden frames: every scene in scenes/, its first, middle and last frame, 160x90, as PNG and EXR,
# named tests/golden/<scene>.####.<png|exr> (tests/golden/golden_frames.sh). Each new frame is
# compared with the one it would replace by `pace compare` (idiff's default thresholds: any
# difference over 1e-6 is a change); frames of a scene's old range, and of scenes that no longer
# exist, are removed.
#
# Usage: scripts/bless_golden.sh [--check] [PACE_EXECUTABLE]
#   --check  only report; write nothing, and exit 1 if any golden frame changed, is new or is stale.
#   PACE_EXECUTABLE defaults to $PACE, then build/tools/pace under the repository.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check_only=0
if [ "${1:-}" = --check ]; then check_only=1; shift; fi
pace=${1:-${PACE:-$root/build/tools/pace}}
[ -x "$pace" ] || { echo "bless_golden: no pace executable at $pace (build it, or pass its path)" >&2; exit 2; }

golden=$root/tests/golden
work=$(mktemp -d "${TMPDIR:-/tmp}/pace-golden-XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$golden"
source "$golden/golden_frames.sh"

changed=0 unchanged=0 added=0 stale=0
kept=" "
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  read -r first middle last <<< "$(golden_frames "$scene")"
  frames="$first,$middle,$last"
  for extension in png exr; do
    "$pace" render "$scene" --width 160 --height 90 --frames "$frames" --quiet \
      -o "$work/$name.####.$extension" > "$work/render.log" 2>&1 ||
      { echo "bless_golden: pace render $scene failed:" >&2; cat "$work/render.log" >&2; exit 2; }
    for frame in $first $middle $last; do
      file=$(golden_file "$name" "$frame" "$extension")
      kept+="$file "
      if [ ! -e "$golden/$file" ]; then
        echo "new:       tests/golden/$file"
        added=$((added + 1))
      elif "$pace" compare "$work/$file" "$golden/$file" > "$work/compare.log" 2>&1; then
        unchanged=$((unchanged + 1))
        continue
      else
        echo "changed:   tests/golden/$file  $(head -n 1 "$work/compare.log" | sed 's/^[^:]*: //')"
        changed=$((changed + 1))
      fi
      [ "$check_only" = 1 ] || cp "$work/$file" "$golden/$file"
    done
  done
done

# Frames of an old range or of a scene that is gone.
for file in "$golden"/*.png "$golden"/*.exr; do
  [ -e "$file" ] || continue
  base=$(basename "$file")
  [[ "$kept" == *" $base "* ]] && continue
  echo "stale:     tests/golden/$base"
  stale=$((stale + 1))
  [ "$check_only" = 1 ] || rm "$file"
done

verb=$([ "$check_only" = 1 ] && echo "would be written" || echo "written")
echo "golden frames: $changed changed, $added new ($verb), $stale stale, $unchanged unchanged"
[ "$check_only" = 1 ] && [ $((changed + added + stale)) -gt 0 ] && exit 1
exit 0
