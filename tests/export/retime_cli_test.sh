#!/usr/bin/env bash
# `pace retime` end to end: what it prints (before and after), the input opened once, the Khronos
# glTF Validator on its output (.glb and .gltf, from .glb, .gltf + .bin and .gltf with data: URIs),
# `pace speed` on its own output, everything outside the retimed animation kept (the JSON, the images), and bad input —
# an unknown node (with a "did you mean"), a node without animation, a timing that does not parse,
# an unwritable output, an output that is the input (by any name), a retime without --scope that
# cannot change the node's world speed (world_rig.glb: a fixed-offset hand under a turning forearm,
# a node sliding evenly under a turning shoulder): exit 2, one line naming the file and the place,
# the input untouched, no output (not even a partial one); --scope node writes the latter anyway.
#   retime_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$source_dir/tests/cli/cli_test_lib.sh"
assets=$source_dir/tests/gltf/assets
asset=$assets/retime.glb
before=$(sha256sum "$asset")

"$pace" retime "$asset" --node slider -o "$work/slider.glb" > "$work/stdout" 2> "$work/stderr"
check "prints what it did" grep -qE 'slider.glb: node "slider", frames 0-48: 1 channel\(s\) retimed, [0-9]+ keys' "$work/stdout"
check "prints before: length 3, cv of steps 0.9" grep -qE '^  before length 3, .* cv of steps 0\.9' "$work/stdout"
check "prints after: cv of steps below 1e-6" grep -qE '^  after  length 3, .* cv of steps [0-9.]+e-0[7-9]' "$work/stdout"
check "pace speed on the retimed file: cv <= 1e-4" \
  bash -c "'$pace' speed '$work/slider.glb' --object slider --check-uniform 1e-4 > /dev/null"
# One read of the input serves the retime and the "before" (strace counts the opens of the file).
cp "$asset" "$work/read_once.glb"
strace -f -e trace=openat -o "$work/opens" "$pace" retime "$work/read_once.glb" --node slider -o "$work/read_once_out.glb" > /dev/null
check "the input is opened once" test "$(grep -c 'read_once\.glb"' "$work/opens")" = 1
"$pace" retime "$assets/blender_rig.glb" --node ball -o "$work/ball.glb" --quiet
check "a Blender export made even: pace speed cv <= 1e-4" \
  bash -c "'$pace' speed '$work/ball.glb' --object ball --check-uniform 1e-4 > /dev/null"
"$pace" retime "$asset" --node mover --with-children -o "$work/mover.gltf" --quiet > "$work/stdout"
check "--quiet prints nothing" test ! -s "$work/stdout"
check ".gltf output is one file (data: URIs)" \
  bash -c "grep -q 'data:application/octet-stream;base64' '$work/mover.gltf' && ! compgen -G '$work/*.bin' > /dev/null"
"$pace" retime "$asset" --node mover --timing ease-in-out --ease constant-acceleration --ease-in 0.2 --ease-out 0.4 \
  -o "$work/eased.glb" --quiet
"$pace" retime "$asset" --node slider --timing distance-time 0:0,12:0.5,48:1 -o "$work/knots.glb" --quiet
"$pace" retime "$asset" --node rider -o "$work/rider.glb" > /dev/null 2> "$work/notes"
check "an animated ancestor: one line says so" bash -c "[ \$(wc -l < '$work/notes') = 1 ] && grep -q \"the warp is computed in the parent's space\" '$work/notes'"
"$pace" retime "$assets/morph.gltf" --node morph_linear -o "$work/morph.glb" --quiet
"$pace" retime "$assets/hierarchy.glb" --node root -o "$work/root.gltf" --quiet
mkdir "$work/unpacked"
python3 "$source_dir/tests/gltf/unpack_glb.py" "$assets/hierarchy.glb" "$work/unpacked/hierarchy.gltf"
"$pace" retime "$work/unpacked/hierarchy.gltf" --node root -o "$work/unpacked_root.glb" --quiet
"$pace" retime "$assets/shared_sampler.glb" --node lead -o "$work/lead.glb" --quiet
rig=$assets/world_rig.glb
"$pace" retime "$rig" --node hand --scope animation -o "$work/hand.glb" > "$work/stdout" 2> "$work/notes"
check "--scope animation: every channel of the clip that moves the hand (all 6 of swing's)" \
  grep -qE 'hand.glb: node "hand", frames 0-48: 6 channel\(s\) retimed' "$work/stdout"
check "--scope animation: one note names the animation that follows the warp" \
  bash -c "[ \$(wc -l < '$work/notes') = 1 ] && grep -qF 'every channel of animation(s) \"swing\" follows it' '$work/notes'"
check "--scope animation: the world cv of steps falls below 1e-3 (pace speed's chords between frames)" \
  bash -c "'$pace' speed '$work/hand.glb' --object hand --check-uniform 1e-3 > /dev/null"
"$pace" retime "$rig" --node nudged --scope node -o "$work/nudged.glb" > "$work/stdout" 2> "$work/notes"
check "--scope node, given: written though its world speed does not change" test -s "$work/nudged.glb"
check "--scope node: the parent's-space note" grep -qF "the warp is computed in the parent's space" "$work/notes"
check "validator: 0 errors" node "$source_dir/tests/js/gltf_validate.mjs" "$work/slider.glb" "$work/mover.gltf" \
  "$work/eased.glb" "$work/knots.glb" "$work/rider.glb" "$work/morph.glb" "$work/root.gltf" "$work/ball.glb" \
  "$work/unpacked_root.glb" "$work/lead.glb" "$work/hand.glb" "$work/nudged.glb"
check "kept: hierarchy.glb (GLB image, lights, cameras, matrix, two scenes)" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$assets/hierarchy.glb" "$work/root.gltf" --node root
check "kept: hierarchy as .gltf + .bin with a data: URI image, written as .glb" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$work/unpacked/hierarchy.gltf" "$work/unpacked_root.glb" --node root
check "kept: morph.gltf (external .bin, sparse accessors)" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$assets/morph.gltf" "$work/morph.glb" --node morph_linear
check "kept: blender_rig.glb (skin, armature, other actions)" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$assets/blender_rig.glb" "$work/ball.glb" --node ball
check "kept: retime.glb (extras, morph targets, other animation)" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$asset" "$work/mover.gltf" --node mover --with-children
check "kept: shared_sampler.glb (twin's sampler, shared with lead, and the shared time accessor)" \
  python3 "$source_dir/tests/gltf/check_retime_kept.py" "$assets/shared_sampler.glb" "$work/lead.glb" --node lead

# bad_case NAME EXPECTED_TEXT ARGS... (the output is $work/bad.glb)
bad_case() {
  local name=$1 expected=$2
  shift 2
  local code
  code=$(exit_code "$pace" retime "$@")
  check "$name: exit 2" test "$code" = 2
  check "$name: one line: $expected" bash -c "[ \$(wc -l < '$work/stderr') = 1 ] && grep -qF -- '$expected' '$work/stderr'"
  check "$name: no output" none_match "$work/bad*" "$work/.*pace-tmp*"
}
bad_case "unknown node" 'retime.glb: --node: no node named "movr" (did you mean "mover"?)' "$asset" --node movr -o "$work/bad.glb"
bad_case "node without animation" 'retime.glb: /nodes/2: node "stage" is not animated' "$asset" --node stage -o "$work/bad.glb"
bad_case "timing that does not parse" '--timing: unknown value "constant_speed" (did you mean "constant-speed"?)' \
  "$asset" --node mover --timing constant_speed -o "$work/bad.glb"
bad_case "knots that do not parse" '--timing distance-time: knot 1 "12"' "$asset" --node mover --timing distance-time 0:0,12 \
  -o "$work/bad.glb"
bad_case "node whose origin does not move" 'textured.gltf: /nodes/2: node "turntable" has no animated translation' \
  "$assets/textured.gltf" --node turntable -o "$work/bad.glb"
bad_case "no --scope, own keys a fixed offset under a turning parent" \
  'world_rig.glb: /nodes/3: retiming node "hand" alone cannot change its world speed: its origin does not move relative to its parent in frames 0-48' \
  "$rig" --node hand -o "$work/bad.glb"
check "  ... and points to --scope animation" grep -qF 'retime with --scope animation' "$work/stderr"
bad_case "no --scope, own motion even under a turning parent" \
  'world_rig.glb: /nodes/5: retiming node "nudged" alone does not change its world speed: its world steps' \
  "$rig" --node nudged -o "$work/bad.glb"
check "  ... with the cv before and after (0.37 each)" grep -qF "cv 0.37 before, 0.37 after" "$work/stderr"
check "  ... and points to --scope animation, or --scope node" \
  grep -qF 'retime with --scope animation (the warp from its world path, followed by every channel of the animations that move it), or --scope node to write it anyway' "$work/stderr"
bad_case "--scope node on a node whose origin does not move relative to its parent" \
  'world_rig.glb: /nodes/3: the origin of node "hand" does not move in frames 0-48 relative to its parent' \
  "$rig" --node hand --scope node -o "$work/bad.glb"
bad_case "an unknown --scope" '--scope: unknown value "world"' "$rig" --node hand --scope world -o "$work/bad.glb"
touch "$work/a_file"
bad_case "unwritable output" "cannot write the output: $work/a_file/bad.glb" "$asset" --node mover -o "$work/a_file/bad.glb"
check "the input is untouched" test "$before" = "$(sha256sum "$asset")"

# -o naming the input — by its own name, another spelling of it, a symlink, a hard link — is refused
# (exit 2, one line): the input's bytes are unchanged and nothing is written beside it.
cp "$asset" "$work/own.glb"
ln -s own.glb "$work/own_symlink.glb"
ln "$work/own.glb" "$work/own_hardlink.glb"
mkdir "$work/elsewhere"
own=$(sha256sum < "$work/own.glb")
for output in "$work/own.glb" "$work/elsewhere/../own.glb" "$work/own_symlink.glb" "$work/own_hardlink.glb"; do
  code=$(cd "$work" && exit_code "$pace" retime own.glb --node slider -o "$output")
  name="-o ${output#"$work/"} is the input"
  check "$name: exit 2" test "$code" = 2
  check "$name: one line naming both" bash -c "[ \$(wc -l < '$work/stderr') = 1 ] && grep -qF -- 'own.glb: -o $output is this file; pace retime does not write over its input' '$work/stderr'"
  check "$name: the input's bytes are unchanged" test "$own" = "$(sha256sum < "$work/own.glb")"
  check "$name: nothing written beside it" bash -c "! ls -a '$work' | grep -q pace-tmp"
done
check "the symlink is still a symlink to the input" test "$(readlink "$work/own_symlink.glb")" = own.glb
cp "$work/own.glb" "$work/copy.glb"
"$pace" retime "$work/own.glb" --node slider -o "$work/copy.glb" --quiet
check "-o naming another file with the same bytes is written" bash -c "! cmp -s '$work/own.glb' '$work/copy.glb'"
check "  ... and the input kept" test "$own" = "$(sha256sum < "$work/own.glb")"
finish
