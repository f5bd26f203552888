# The add-on in Blender's background mode, one ctest test per case of addon_cases.py: installed from
# build/blender/pace_timing.zip into a temporary user folder, run on scenes built by script, checked
# against references computed in the test from Blender's own matrix_world (plain Python and NumPy).
# Skipped (77) without Blender.
set(addon_cases measure constant_speed ease_in_out distance_time fcurve animation_scope refusals module_from_sys_path)
foreach(case ${addon_cases})
  add_test(NAME "blender addon: ${case}"
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_case.py ${PACE_BLENDER_ADDON_ZIP} ${case}
                   ${PROJECT_BINARY_DIR}/python)
  set_tests_properties("blender addon: ${case}" PROPERTIES SKIP_RETURN_CODE 77 LABELS blender TIMEOUT 300)
endforeach()
