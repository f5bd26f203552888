# Which frames of a scene are golden, shared by tests/golden/check_golden.sh and
# scripts/bless_golden.sh: the first, middle and last frame of the scene's "frames" range, as PNG
# and EXR, named tests/golden/<scene>.####.<png|exr>. Source it; needs python3 (scripts/setup.sh).

# golden_frames SCENE_FILE: prints "FIRST MIDDLE LAST". A scene without an explicit "frames" range
# is an error: its golden frames would silently follow the loader's default.
golden_frames() {
  python3 - "$1" <<'PY'
import json, sys
try:
    frames = json.load(open(sys.argv[1], encoding="utf-8"))["frames"]
    first, last = int(frames["start"]), int(frames["end"])
except (OSError, ValueError, KeyError, TypeError) as error:
    sys.exit(f"golden: {sys.argv[1]}: no \"frames\": {{\"start\", \"end\"}} ({error!r})")
print(first, (first + last) // 2, last)
PY
}

# golden_file SCENE_NAME FRAME EXTENSION: the file name of one golden frame.
golden_file() { printf '%s.%04d.%s' "$1" "$2" "$3"; }
