# anim: the motion-curve library. Pure math: it knows nothing of Embree, OpenImageIO, JSON or files.
add_library(pace_anim STATIC)
# pace::anim, as another project's find_package(pace) names it, is also the name inside this build.
add_library(pace::anim ALIAS pace_anim)
set_target_properties(pace_anim PROPERTIES EXPORT_NAME anim)

# Curves, slopes, editing, B-splines, paths, channels.
set(pace_anim_curve_sources
  src/curve.cpp
  src/curve_editing.cpp
  src/slopes.cpp
  src/bspline.cpp
  src/path.cpp
  src/channels.cpp
  src/rotation.cpp
  src/quaternion_curve.cpp
  src/rotation_rate.cpp
)

# Arc length, timing curves, distance timing, position motion.
set(pace_anim_timing_sources
  src/arc_length.cpp
  src/path_arc_length.cpp
  src/timing.cpp
  src/distance_timing.cpp
  src/position_motion.cpp
  src/time_warp.cpp
)

target_sources(pace_anim PRIVATE ${pace_anim_curve_sources} ${pace_anim_timing_sources})
target_include_directories(pace_anim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The headers use C++20 (std::span) and glm: both are part of anim's interface, so a project that
# links pace::anim gets them without setting a standard of its own. The warning flags are this
# build's business only.
target_compile_features(pace_anim PUBLIC cxx_std_20)
target_link_libraries(pace_anim PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:pace_warnings>)

# Installed: the library and every public header, in the export set that the root CMakeLists.txt
# turns into the pace package (cmake/paceConfig.cmake.in).
install(TARGETS pace_anim EXPORT paceTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
