# glTF assets (tests/gltf/assets/README.md) checked against independent implementations:
# the Khronos glTF Validator, three.js (world motion of every animated node) and Blender (coverage
# masks). The comparisons run the pace executable by docs/gltf.md's conventions. Each reference is
# itself checked first (closed forms, an own rasterizer, a fake pace that must be caught).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(gltf_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(gltf_assets ${gltf_dir}/assets)
set(js_dir ${PROJECT_SOURCE_DIR}/tests/js)
set(blender_dir ${PROJECT_SOURCE_DIR}/tests/blender)

# Every test here runs programs end to end (Node, Python, Blender, the pace executable):
# pace_add_end_to_end_test (label end_to_end, exit 77 = skipped), left out of the sanitizer pass.
# Those that run Node need the npm packages (FIXTURES_REQUIRED js).

# ---- the assets and the references themselves ----
pace_add_end_to_end_test("gltf: assets valid (Khronos validator)"
  COMMAND node ${js_dir}/gltf_validate.mjs ${gltf_assets}/samplers.glb ${gltf_assets}/hierarchy.glb
    ${gltf_assets}/skin.glb ${gltf_assets}/blender_rig.glb ${gltf_assets}/morph.gltf ${gltf_assets}/textured.gltf
    ${gltf_assets}/retime.glb ${gltf_assets}/shared_sampler.glb ${gltf_assets}/world_rig.glb)
pace_add_end_to_end_test("gltf: the validator names the pointers pace names for files from the wild"
  COMMAND node ${js_dir}/validator_pointers_test.mjs ${PROJECT_SOURCE_DIR})
pace_add_end_to_end_test("gltf: assets match their generators" COMMAND bash ${gltf_dir}/check_assets_current.sh)
pace_add_end_to_end_test("gltf: three.js sampler against closed forms" COMMAND node ${js_dir}/gltf_sample_test.mjs)
pace_add_end_to_end_test("gltf: compare_three catches differences"
  COMMAND ${Python3_EXECUTABLE} ${gltf_dir}/selftest/compare_three_selftest.py)
pace_add_end_to_end_test("gltf: Blender coverage masks against a rasterizer"
  COMMAND ${Python3_EXECUTABLE} ${blender_dir}/coverage_mask_selftest.py)
if(PACE_END_TO_END_TESTS)
  set_tests_properties("gltf: assets valid (Khronos validator)" "gltf: assets match their generators"
    "gltf: the validator names the pointers pace names for files from the wild"
    "gltf: three.js sampler against closed forms" "gltf: compare_three catches differences"
    PROPERTIES FIXTURES_REQUIRED js)
endif()

# ---- pace against three.js: one test per asset; each --case runs pace speed and the sampler ----
function(pace_gltf_three asset)
  get_filename_component(name ${asset} NAME_WE)
  set(cases)
  foreach(case IN LISTS ARGN)
    list(APPEND cases "--case=${case}")  # one argument, so an empty case survives
  endforeach()
  pace_add_end_to_end_test("gltf three.js: ${name}"
    COMMAND ${Python3_EXECUTABLE} ${gltf_dir}/compare_three.py $<TARGET_FILE:pace> ${gltf_assets}/${asset} ${cases})
  if(PACE_END_TO_END_TESTS)
    set_tests_properties("gltf three.js: ${name}" PROPERTIES FIXTURES_REQUIRED js)
  endif()
endfunction()
# "" is the default frame range (compared too); negative frames and frames past the end clamp.
pace_gltf_three(samplers.glb "" "--frames -6-54" "--fps 30" "--fps 48 --frames 0-100x3")
pace_gltf_three(hierarchy.glb "" "--animation limb" "--animation 0 --fps 30 --frames -3-70")
pace_gltf_three(skin.glb "" "--fps 60")
pace_gltf_three(morph.gltf "" "--fps 30")
pace_gltf_three(textured.gltf "" "--frames 0-80x4")
pace_gltf_three(blender_rig.glb "" "--animation Breathe" "--animation 2")

# ---- pace's alpha against Blender's coverage masks (skinned and morphed assets) ----
# Frames between keys. Optional: a camera (the test is then named after it too).
function(pace_gltf_blender asset frames)
  get_filename_component(name ${asset} NAME_WE)
  set(options)
  if(ARGN)
    set(options --camera ${ARGN})
    set(name "${name} (${ARGN})")
  endif()
  pace_add_end_to_end_test("gltf blender: ${name}"
    COMMAND bash ${gltf_dir}/check_coverage.sh $<TARGET_FILE:pace> ${gltf_assets}/${asset} ${frames} ${options})
endfunction()
pace_gltf_blender(skin.glb 4,10,15,21)
pace_gltf_blender(morph.gltf 3,9,15,20)
pace_gltf_blender(morph.gltf 3,9,15,20 close_up)  # the animated weights fill this one; 15: a weight > 1
pace_gltf_blender(blender_rig.glb 0,7,13,24)

# ---- `pace retime` played by three.js against the original file (both sampled by three.js) ----
function(pace_retime_three name asset node)
  pace_add_end_to_end_test("gltf three.js: retime ${name}"
    COMMAND ${Python3_EXECUTABLE} ${gltf_dir}/check_retime_three.py $<TARGET_FILE:pace> ${gltf_assets}/${asset}
            --node ${node} ${ARGN})
  if(PACE_END_TO_END_TESTS)
    set_tests_properties("gltf three.js: retime ${name}" PROPERTIES FIXTURES_REQUIRED js)
  endif()
endfunction()
# A curved path at constant speed; its child, not retimed, is caught out of pose; the other animation untouched.
pace_retime_three("curved path" retime.glb mover --child mover_child --child-moves --untouched bystander
  --untouched rider)
pace_retime_three("curved path with children" retime.glb mover --retime=--with-children --child mover_child)
# ... eased: one key per frame left the length 1.5e-5 off; keys added where the cubic strays hold it.
pace_retime_three("curved path, sine ease" retime.glb mover "--retime=--timing ease-in-out")
# ... and a constant-acceleration ease (Parent §3.2's closed form, ease-in 0.2, ease-out 0.4).
pace_retime_three("curved path, constant-acceleration ease" retime.glb mover
  "--retime=--timing ease-in-out --ease constant-acceleration --ease-in 0.2 --ease-out 0.4")
# Distance-time knots: half the length by frame 12 of 48, the monotone Hermite through the knots.
pace_retime_three("straight line, distance-time knots" retime.glb slider "--retime=--timing distance-time 0:0,12:0.5,48:1")
# One sampler on two nodes and one time accessor on three samplers: the retimed node's channels are
# split off; twin, sharing them, moves exactly as before.
pace_retime_three("shared sampler" shared_sampler.glb lead --untouched twin)
# A straight line: chords are arcs, so the world steps themselves are checked (cv ≤ 1e-6 at frames).
pace_retime_three("straight line" retime.glb slider --straight)
pace_retime_three("straight line, sine ease" retime.glb slider "--retime=--timing ease-in-out")
# As Blender writes motion: LINEAR keys at every frame (the velocity jumps at each key). Not --straight:
# its steps (0.025) against coordinates near 1.5 leave float32 keys a cv floor of ~2e-6 between frames.
pace_retime_three("Blender export" blender_rig.glb ball)
# Motion from a parent's rotation (a fixed-offset hand under a turning shoulder and forearm),
# retimed in world space: the hand's world arc-length steps even, and every other node of the clip
# (its ancestors, its child, a node beside them) at the clip's warped time; the other animation kept.
pace_retime_three("world path, --scope animation" world_rig.glb hand "--retime=--scope animation" --follows shoulder
  --follows forearm --follows finger --follows nudged --follows tail --untouched bystander)
