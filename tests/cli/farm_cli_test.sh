#!/usr/bin/env bash
# `pace farm` on a real one-node Slurm cluster (scripts/slurm_local.sh, started by the ctest fixture
# "farm: start slurm"): a sequence as an array of chunks, byte-identical to a local `pace render`;
# missing and truncated frames found and exactly their chunks re-run; a failing task; cancel; bad
# input that never reaches the queue. Expected values come from a local `pace render`, hand-written
# chunk lists and Slurm's own squeue/scontrol.
# Usage: farm_cli_test.sh PACE_BINARY SOURCE_DIR SLURM_ROOT
set -euo pipefail
pace=$1
source_dir=$2
export PACE_SLURM_ROOT=$3
command -v sbatch >/dev/null && command -v slurmctld >/dev/null || {
  echo "skip: slurm-wlm is not installed (bash scripts/setup.sh installs it)"
  exit 77
}
source "$(dirname "$0")/cli_test_lib.sh"
bash "$source_dir/scripts/slurm_local.sh" status >/dev/null || {
  echo "FAIL the cluster under $PACE_SLURM_ROOT is not running (the fixture starts it)"
  exit 1
}
eval "$(bash "$source_dir/scripts/slurm_local.sh" env)"
export SLURM_CONF
scene=$source_dir/scenes/ball_parametric_top.json
size=(--width 64 --height 36)
cd "$work"

# Waits until Slurm no longer lists job $1 as pending or running.
wait_for_job() {
  for _ in $(seq 1 600); do
    [ -z "$(squeue -h -j "$1" -t pending,running,completing -o %i 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  return 1
}
section() { echo "== $1 (${SECONDS}s)"; }
json_field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
frames_identical() {
  local f
  for f in $(seq -f '%04g' 1 20); do cmp -s "reference/ball.$f.png" "farm/ball.$f.png" || return 1; done
}

section "reference render"
# The reference: one local `pace render` of the same 20 frames.
"$pace" render "$scene" --frames 1-20 -o reference/ball.####.png "${size[@]}" --quiet

section "submit 20 frames in chunks of 3"
# 1. Submit 20 frames in chunks of 3 and wait: 7 tasks, the last one clamped to frames 19-20.
set +e
"$pace" farm submit "$scene" --frames 1-20 --chunk 3 -o farm/ball.####.png "${size[@]}" --max-running 2 \
  --sheet farm/sheet.png --wait --json >submit.json 2>submit.err
code=$?
set -e
check "submit --wait exits 0 when every frame is there" test "$code" -eq 0
check "submit --json lists the 7 chunks, the last clamped" test \
  "$(json_field submit.json '",".join(c["frames"] for c in d["chunks"])')" = "1-3,4-6,7-9,10-12,13-15,16-18,19-20"
check "submit --json numbers the chunks 0-6" test "$(json_field submit.json '[c["index"] for c in d["chunks"]]')" = \
  "[0, 1, 2, 3, 4, 5, 6]"
job_dir=$(json_field submit.json 'd["job_dir"]')
array_job=$(json_field submit.json 'd["array_job"]')
assemble_job=$(json_field submit.json 'd["assemble_job"]')
check "the job folder defaults to <output folder>/.pace-farm/<scene>-<time>" \
  bash -c "[[ '$job_dir' == '$work/farm/.pace-farm/ball_parametric_top-'2* ]]"
check "the job folder holds job.json and two scripts a shell can read" \
  bash -c "test -f '$job_dir/job.json' && bash -n '$job_dir/render.sbatch' && bash -n '$job_dir/assemble.sbatch'"
check "job.json records the job ids" test "$(json_field "$job_dir/job.json" 'd["array_job"] + " " + d["assemble_job"]')" = \
  "$array_job $assemble_job"
check "the frames are byte-identical to a local pace render" frames_identical
check "each task logged to JOB_DIR/logs/" test "$(ls "$job_dir"/logs/chunk-*-job"$array_job".log | wc -l)" -eq 7
check "Slurm ran all 7 array tasks" test "$(squeue -h -r -t all -j "$array_job" -o %K | sort -n | tr '\n' ' ')" = \
  "0 1 2 3 4 5 6 "
check "Slurm ran the assemble job after the array" bash -c \
  "scontrol show job -o '$assemble_job' | grep -q 'JobState=COMPLETED' && scontrol show job -o '$assemble_job' | grep -q 'Dependency=(null)'"
check "the assemble job checked the frames and made the contact sheet" bash -c \
  "grep -q 'all 20 frames' '$job_dir'/logs/assemble-job$assemble_job.log && oiiotool --info farm/sheet.png >/dev/null"
check "status of a complete job exits 0" test "$(exit_code "$pace" farm status "$job_dir")" -eq 0
check "each task runs this pace by absolute path, with --skip-existing" \
  grep -qE "^exec $pace render .*--frames \"\\\$frames\".* --skip-existing" "$job_dir/render.sbatch"
# The script a person can submit by hand: chunk 0 again, after its first frame is removed.
rm farm/ball.0001.png
sbatch --wait --quiet --array=0 "$job_dir/render.sbatch" >/dev/null
check "render.sbatch submitted by hand renders its chunk" cmp -s reference/ball.0001.png farm/ball.0001.png

section "status and resubmit"
# 2. Delete one frame and truncate another: status finds both, resubmit re-runs exactly their chunks.
rm farm/ball.0005.png
head -c 200 farm/ball.0017.png >truncated && mv truncated farm/ball.0017.png
for f in farm/ball.*.png; do echo "$f $(stat -c %i "$f")"; done | grep -v -e 0005 -e 0017 >inodes.before
set +e
"$pace" farm status "$job_dir" --json >status.json
code=$?
"$pace" farm status "$job_dir" >status.txt
set -e
check "status of an incomplete job exits 1" test "$code" -eq 1
check "status counts 18 of 20 frames done" test "$(json_field status.json '(d["frames_done"], d["frames_total"])')" = "(18, 20)"
check "status finds the deleted and the truncated frame" test "$(json_field status.json 'd["missing"]')" = "[5, 17]"
check "status names their chunks missing" test \
  "$(json_field status.json '[(c["index"], c["frames"]) for c in d["chunks"] if c["state"] == "missing"]')" = \
  "[(1, '4-6'), (5, '16-18')]"
check "status says the rest are done" test "$(json_field status.json 'sum(c["state"] == "done" for c in d["chunks"])')" = 5
check "status prints the missing frames" grep -q "18 of 20 frames done; missing 5,17" status.txt
set +e
"$pace" farm resubmit "$job_dir" --wait --json >resubmit.json 2>resubmit.err
code=$?
set -e
check "resubmit --wait exits 0 once the frames are back" test "$code" -eq 0
check "resubmit submits exactly chunks 1 and 5" test \
  "$(json_field resubmit.json '[(c["index"], c["frames"]) for c in d["chunks"]]')" = "[(1, '4-6'), (5, '16-18')]"
second=$(json_field resubmit.json 'd["array_job"]')
check "the new array ran exactly tasks 1 and 5" test "$(squeue -h -r -t all -j "$second" -o %K | sort -n | tr '\n' ' ')" = "1 5 "
check "exactly two new task logs" test "$(ls "$job_dir"/logs/chunk-*-job"$second".log | xargs -n1 basename | tr '\n' ' ')" = \
  "chunk-1-job$second.log chunk-5-job$second.log "
check "every other frame is the file it was (same inode)" bash -c \
  "diff inodes.before <(for f in farm/ball.*.png; do echo \"\$f \$(stat -c %i \"\$f\")\"; done | grep -v -e 0005 -e 0017)"
check "the re-run tasks rendered only the two missing frames" test \
  "$(grep -h '^frame ' "$job_dir"/logs/chunk-*-job"$second".log | sort | tr '\n' ' ')" = \
  "frame 17 (1/1) -> farm/ball.0017.png frame 5 (1/1) -> farm/ball.0005.png "
check "the frames are byte-identical again" frames_identical
check "resubmit with nothing missing says so and exits 0" bash -c \
  "'$pace' farm resubmit '$job_dir' | grep -q 'nothing missing'"

section "a failing task"
# 3. A task that fails: the output folder is made unwritable after submission (a read-only bind
# mount; root ignores permission bits). The jobs are held until then.
mkdir -p failing
"$pace" farm submit "$scene" --frames 1-4 --chunk 2 -o failing/ball.####.png "${size[@]}" --job-dir failing-job \
  --sbatch-arg=--hold --json >failing.json
held_array=$(json_field failing.json 'd["array_job"]')
held_assemble=$(json_field failing.json 'd["assemble_job"]')
if mount --bind failing failing 2>/dev/null && mount -o remount,ro,bind failing 2>/dev/null; then
  unwritable="a read-only mount"
  trap 'umount "$work/failing" 2>/dev/null || true; rm -rf "$work"' EXIT
else
  unwritable="a file in its place"
  rm -rf failing && echo "not a folder" >failing
fi
echo "     (output folder made unwritable by $unwritable)"
scontrol release "$held_array" "$held_assemble"
wait_for_job "$held_assemble"
set +e
"$pace" farm status failing-job --json >failing-status.json
code=$?
"$pace" farm status failing-job >failing-status.txt
set -e
check "status of a failed job exits 1" test "$code" -eq 1
check "status shows both chunks failed" test "$(json_field failing-status.json '[c["state"] for c in d["chunks"]]')" = \
  "['failed', 'failed']"
check "status shows the failed chunks' log tails" bash -c \
  "grep -q 'chunk 0 (frames 1-2): failed' failing-status.txt && grep -q '| pace render: output directory.*not writable' failing-status.txt"
check "the assemble job failed, listing the missing frames" bash -c \
  "grep -q '4 of 4 frames missing or unreadable: 1-4' failing-job/logs/assemble-job$held_assemble.log"
check "Slurm agrees that the tasks failed" test "$(squeue -h -r -t all -j "$held_array" -o %T | sort -u)" = FAILED
umount failing 2>/dev/null || true

section "cancel"
# 4. Cancel: a held job is cancelled, array and assemble job both.
"$pace" farm submit "$scene" --frames 1-6 --chunk 3 -o cancelled/ball.####.png "${size[@]}" --sbatch-arg=--hold \
  --job-dir cancelled-job --json >cancel.json
cancel_array=$(json_field cancel.json 'd["array_job"]')
cancel_assemble=$(json_field cancel.json 'd["assemble_job"]')
check "cancel exits 0 and names both jobs" bash -c \
  "'$pace' farm cancel cancelled-job | grep -qx 'cancelled jobs $cancel_array, $cancel_assemble'"
check "Slurm shows the array cancelled" test "$(squeue -h -r -t all -j "$cancel_array" -o %T | sort -u)" = CANCELLED
check "Slurm shows the assemble job cancelled" test "$(squeue -h -t all -j "$cancel_assemble" -o %T)" = CANCELLED
set +e
"$pace" farm status cancelled-job --json >cancel-status.json
set -e
check "status shows the chunks cancelled" test "$(json_field cancel-status.json '[c["state"] for c in d["chunks"]]')" = \
  "['cancelled', 'cancelled']"
check "a cancelled job rendered nothing" test -z "$(ls cancelled)"

section "passes"
# 5. --aov goes through the farm unchanged: every pass (CryptoMaterial too, on a glTF asset with two
# materials) in frames rendered as chunks of 2 — frame 2's motion reaches into chunk 3-4's frame 3 —
# equals a local `pace render --aov`: the same channel names in the same order, and idiff finds no
# pixel of any channel different.
asset=$source_dir/tests/gltf/assets/hierarchy.glb
passes=(--aov depth,normal,motion,cryptomatte --samples 2 --shutter 0.5)
"$pace" render "$asset" --frames 1-4 -o aov-reference/h.####.exr "${size[@]}" "${passes[@]}" --quiet
set +e
"$pace" farm submit "$asset" --frames 1-4 --chunk 2 -o aov-farm/h.####.exr "${size[@]}" "${passes[@]}" \
  --job-dir aov-job --wait --json >aov.json 2>aov.err
code=$?
set -e
check "submit --aov --wait exits 0" test "$code" -eq 0
check "each task renders with the same --aov" grep -q -- "--aov depth,normal,motion,cryptomatte" aov-job/render.sbatch
channels() { oiiotool --info -v "$1" | grep 'channel list:'; }
passes_identical() {
  local f
  for f in 0001 0002 0003 0004; do
    channels "aov-reference/h.$f.exr" | grep -q 'CryptoMaterial00.R (float)' || return 1
    [ "$(channels "aov-reference/h.$f.exr")" = "$(channels "aov-farm/h.$f.exr")" ] || return 1
    idiff -q -fail 0 -failpercent 0 "aov-reference/h.$f.exr" "aov-farm/h.$f.exr" >/dev/null || return 1
  done
}
check "the farm's passes are the local render's (channel names, every pixel of every channel)" passes_identical
check "  ... and so is their Cryptomatte header" bash -c \
  "diff <(oiiotool --info -v aov-reference/h.0002.exr | grep cryptomatte/) <(oiiotool --info -v aov-farm/h.0002.exr | grep cryptomatte/)"
check "  ... frame 2's motion is not zero (its next frame was another chunk's)" /usr/bin/python3 - aov-farm/h.0002.exr <<'PY'
import sys
import OpenImageIO as oiio
image = oiio.ImageBuf(sys.argv[1])
spec = image.spec()
x = spec.channelnames.index("motion.X")
pixels = image.get_pixels(oiio.FLOAT)
sys.exit(0 if abs(pixels[:, :, x]).max() > 0.01 else 1)
PY

section "bad input"
# 6. Bad input never reaches the queue: Slurm's next job id is the one after the last (a held
# probe job, cancelled at once).
probe() {
  local id
  id=$(sbatch --parsable --hold --output=/dev/null --wrap true)
  scancel "$id"
  echo "$id"
}
before=$(probe)
bad=$source_dir/tests/bad_input/scenes/knots_unsorted.json
check "a bad scene exits 2" test "$(exit_code "$pace" farm submit "$bad" --chunk 2 -o bad/b.####.png)" -eq 2
check "with one line naming the file" bash -c "test \$(wc -l <'$work/stderr') -eq 1 && grep -q 'knots_unsorted.json' '$work/stderr'"
check "a chunk of 0 frames exits 2" test "$(exit_code "$pace" farm submit "$scene" --chunk 0 -o bad/b.####.png)" -eq 2
check "a bad frame list exits 2" test "$(exit_code "$pace" farm submit "$scene" --chunk 2 --frames 9-1 -o bad/b.####.png)" -eq 2
check "a bad --sbatch-arg exits 2" test \
  "$(exit_code "$pace" farm submit "$scene" --chunk 2 -o bad/b.####.png --sbatch-arg=account)" -eq 2
check "a --sheet that is not PNG exits 2" test \
  "$(exit_code "$pace" farm submit "$scene" --chunk 2 -o bad/b.####.png --sheet bad/sheet.jpg)" -eq 2
check "sbatch not on PATH exits 2" test "$(PATH=/nonexistent exit_code "$pace" farm submit "$scene" --chunk 2 -o bad/b.####.png)" -eq 2
check "and says so" grep -q "sbatch is not on PATH" "$work/stderr"
check "a controller that does not answer exits 2" test \
  "$(SLURM_CONF=/nonexistent/slurm.conf exit_code "$pace" farm submit "$scene" --chunk 2 -o bad/b.####.png)" -eq 2
check "status of a folder without a job exits 2" test "$(exit_code "$pace" farm status "$work/bad")" -eq 2
after=$(probe)
check "none of them reached the queue" test "$after" -eq $((before + 1))
check "none of them left a job folder" test ! -e bad/.pace-farm

section "done"
finish
