# The module's tests, in Python (pytest, Debian's python3-pytest), run by Debian's Python with the
# build tree's package first on its path (and no __pycache__ written into the sources). One ctest
# test per file; a missing reference (SciPy, Blender, the pace executable) exits 77, a skip.
set(pace_python_tests test_anim test_scene test_bad_input test_retime test_measure_positions test_time_warp test_blender
                      test_install test_speed_from_frames)
foreach(test ${pace_python_tests})
  add_test(NAME "python: ${test}"
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${CMAKE_CURRENT_SOURCE_DIR}/${test}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("python: ${test}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PACE_EXECUTABLE=$<TARGET_FILE:pace>;PACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PACE_BINARY_DIR=${PROJECT_BINARY_DIR}"
    SKIP_RETURN_CODE 77 LABELS python)
endforeach()
