# The Python module `import pace` (docs/python.md): pybind11 bindings of the capability libraries
# (anim, pace_sequence, pace_measure, pace_export), never the command line. Laid out as
# OpenImageIO's src/python: one binding file per wrapped type (src/py_*.cpp), one header of shared
# NumPy/GLM conversions (src/py_pace.h), the package's Python side and its stubs in pace/.
#
# Built for Debian's /usr/bin/python3 (3.11, the Python Blender 3.4 runs), never whichever python3
# is first on PATH: a module built for another interpreter would not load in Debian's or Blender's.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's)")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(_pace MODULE NO_EXTRAS
  src/py_module.cpp src/py_conversions.cpp src/py_errors.cpp src/py_path.cpp src/py_curve.cpp
  src/py_distance_timing.cpp src/py_scene.cpp src/py_measure_positions.cpp src/py_retime.cpp
  src/py_time_warp.cpp src/py_speed_from_frames.cpp)
target_link_libraries(_pace PRIVATE pace_anim pace_sequence pace_measure pace_export pace_version TBB::tbb
                                    fmt::fmt pace_warnings)
# The package as Python imports it, in the build tree: build/python/pace/ (PYTHONPATH=build/python).
set(PACE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/pace)
set_target_properties(_pace PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PACE_PYTHON_PACKAGE_DIR})
set(package_files __init__.py anim.py __init__.pyi anim.pyi py.typed)
set(copied_files "")
foreach(file ${package_files})
  add_custom_command(OUTPUT ${PACE_PYTHON_PACKAGE_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/pace/${file}
                             ${PACE_PYTHON_PACKAGE_DIR}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pace/${file})
  list(APPEND copied_files ${PACE_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(pace_python_files DEPENDS ${copied_files})
add_dependencies(_pace pace_python_files)

# `cmake --install build --prefix DIR`: DIR/lib/python3/dist-packages/pace/, Debian's layout for
# packages of any Python 3. A prefix's python3/dist-packages is on sys.path only for /usr, so a
# pace.pth beside Python 3.11's site directory of the prefix (on sys.path for /usr/local) points
# there (a .pth line is relative to its own directory).
set(PACE_PYTHON_INSTALL_DIR lib/python3/dist-packages/pace)
install(TARGETS _pace LIBRARY DESTINATION ${PACE_PYTHON_INSTALL_DIR})
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/pace/)
install(FILES ${package_files} DESTINATION ${PACE_PYTHON_INSTALL_DIR})
install(FILES pace.pth DESTINATION lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)

if(PACE_BUILD_TESTS)
  enable_testing()  # this folder comes before the top level's tests/ turns testing on
  add_subdirectory(tests)
endif()
