# anim: the motion-curve library. Pure math: it knows nothing of Embree, OpenImageIO, JSON or files.
add_library(pace_anim STATIC)

# Curves, slopes, editing, B-splines, paths, channels.
set(pace_anim_curve_sources
  src/curve.cpp
  src/curve_editing.cpp
  src/slopes.cpp
  src/bspline.cpp
  src/path.cpp
  src/channels.cpp
  src/rotation.cpp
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
target_include_directories(pace_anim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_anim PUBLIC glm::glm PRIVATE pace_warnings)
