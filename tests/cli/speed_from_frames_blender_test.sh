#!/usr/bin/env bash
# `pace speed --from-frames` on another renderer's frames: Blender Cycles renders a small ball keyed
# along an uneven path (tests/blender/cycles_moving_ball.py: multilayer EXR, the view layer's
# Cryptomatte object pass, <ViewLayer>.CryptoObject00.r...), and the centres pace measures from its
# matte agree with the ball's projected centre computed in Blender (world_to_camera_view) within
# 0.05 px on every frame. The tolerance: the sphere's outline is off its projected centre by about
# f·tan(θ)·(r/d)² < 0.01 px under this long lens; Cycles' 32 samples per pixel (its fixed seed: the
# same frames every run) leave the edge coverage's noise at about 0.02 px of the centre (0.023 px
# at worst, measured); its pixel filter is symmetric and shifts no centre. A centre unweighted by
# coverage is off by up to 0.095 px here and fails. Exits 77 when Blender is not installed.
# Usage: speed_from_frames_blender_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$(dirname "$0")/cli_test_lib.sh"
command -v blender > /dev/null || { echo "SKIP: blender not found (scripts/setup.sh --test installs it)"; exit 77; }

bash "$source_dir/tests/blender/blender.sh" --python "$source_dir/tests/blender/cycles_moving_ball.py" -- \
  "$work" 1 16 32 > "$work/blender.log" 2>&1 || { cat "$work/blender.log"; exit 1; }
"$pace" speed --from-frames "$work/ball.####.exr" --object ball --fps 24 --json > "$work/pixels.json"

check "the matte's centres are Blender's projected centres (0.05 px) on every frame" /usr/bin/python3 - \
  "$work/centres.json" "$work/pixels.json" <<'PY'
import json, sys
centres = {int(frame): centre for frame, centre in json.load(open(sys.argv[1])).items()}
measured = json.load(open(sys.argv[2]))["objects"][0]
frames = measured["frames"]
assert [f["frame"] for f in frames] == sorted(centres) == list(range(1, 17)), "frames"
worst = 0.0
for f in frames:
    error = max(abs(a - b) for a, b in zip(f["screen"], centres[f["frame"]]))
    worst = max(worst, error)
    if error > 0.05:
        sys.exit(f"frame {f['frame']}: centre {f['screen']} from the pixels, {centres[f['frame']]} in Blender")
steps = [f["screen_step"] for f in frames[:-1]]
print(f"worst {worst:.4f} px over 16 frames; steps {min(steps):.2f} to {max(steps):.2f} px, "
      f"cv {measured['summary']['cv']:.3f}")
assert min(steps) > 3 and max(steps) > 2 * min(steps), "the path is uneven and every step is measurable"
PY
finish
