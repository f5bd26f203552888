# The Blender add-on pace_timing (docs/blender.md), zipped as Blender installs add-ons:
# build/blender/pace_timing.zip holds pace_timing/ with the add-on's files and, inside it, a copy
# of the Python module this build made (pace_timing/pace/), so that the zip works on its own.
set(addon_sources __init__.py active_object.py settings.py pace_module.py world_samples.py speed_measure.py speed_graph.py
                  measure_operator.py retime_plan.py fcurve_warp.py retime_operator.py fraction_operator.py panel.py)
set(addon_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(python_package ${PROJECT_BINARY_DIR}/python/pace)  # the module as python/ builds it
set(PACE_BLENDER_ADDON_ZIP ${CMAKE_CURRENT_BINARY_DIR}/pace_timing.zip)
list(TRANSFORM addon_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/pace_timing/ OUTPUT_VARIABLE addon_paths)
add_custom_command(
  OUTPUT ${PACE_BLENDER_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_stage}/pace_timing/pace
  COMMAND ${CMAKE_COMMAND} -E copy ${addon_paths} ${addon_stage}/pace_timing/
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:_pace> ${python_package}/__init__.py
          ${python_package}/anim.py ${addon_stage}/pace_timing/pace/
  COMMAND ${CMAKE_COMMAND} -E rm -f ${PACE_BLENDER_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${addon_stage} ${CMAKE_COMMAND} -E tar cf ${PACE_BLENDER_ADDON_ZIP} --format=zip
          pace_timing
  DEPENDS ${addon_paths} _pace pace_python_files
  COMMENT "Zipping the Blender add-on pace_timing")
add_custom_target(pace_blender_addon ALL DEPENDS ${PACE_BLENDER_ADDON_ZIP})
install(FILES ${PACE_BLENDER_ADDON_ZIP} DESTINATION ${CMAKE_INSTALL_DATADIR}/pace/blender)

if(PACE_BUILD_TESTS)
  enable_testing()  # as python/: this folder comes before the top level's tests/ turns testing on
  add_subdirectory(tests)
endif()
