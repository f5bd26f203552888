# Google Benchmark programs; speed targets are checked here, never in timed tests.

# curve_benchmark: ns per curve value (10 / 1,000 / 100,000 knots, random and increasing times with
# a cursor) beside one cubic segment alone; target: increasing times within 2x of the segment.
add_executable(curve_benchmark curve_benchmark.cpp)
target_link_libraries(curve_benchmark PRIVATE benchmark::benchmark pace_anim pace_warnings)

# arc_length_benchmark: ns per u(s) lookup and per x(u(s(t))) beside x(u) alone (target: <= 3x);
# table build evaluations, time and bytes per segment and max error, adaptive and chords side by side.
add_executable(arc_length_benchmark arc_length_benchmark.cpp)
target_link_libraries(arc_length_benchmark PRIVATE benchmark::benchmark pace_anim pace_warnings)

if(PACE_BUILD_RENDERER)
  # primary_rays_benchmark: pace's primary-ray throughput on an OBJ mesh beside the bare-Embree
  # ceiling on the same rays (target: >= 0.6x); primary_rays_benchmark.sh also compares it with
  # Embree's own `viewer --benchmark` on the same mesh, camera and resolution (target: >= 2x).
  add_executable(primary_rays_benchmark primary_rays.cpp embree_ceiling.cpp)
  target_link_libraries(primary_rays_benchmark PRIVATE pace_trace pace_scene embree TBB::tbb benchmark::benchmark
    pace_warnings)

  # top_level_alternatives: bare-Embree frames of N moving spheres with the top level built three
  # ways (top_level_alternatives.h), compiled once for the two benchmarks below that link it.
  add_library(top_level_alternatives STATIC top_level_alternatives.cpp)
  target_include_directories(top_level_alternatives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(top_level_alternatives PRIVATE pace_world embree TBB::tbb glm::glm pace_warnings)

  # frame_benchmark: whole frames of the preview with shadows (1 and 4 spp: Mrays/s, frames/s) and the
  # per-frame cost that is not rays for 10 / 1,000 / 10,000 animated instances (target: <= 10% of a
  # 640x360 preview frame at 1,000); preview_benchmark.sh adds the share of trace time in Embree.
  # top_level_alternatives: Embree alone moving as many instances, the floor under that cost.
  add_executable(frame_benchmark frame_benchmark.cpp)
  target_compile_definitions(frame_benchmark PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(frame_benchmark PRIVATE top_level_alternatives pace_trace pace_scene benchmark::benchmark
    fmt::fmt pace_warnings)

  # aov_frame_benchmark: the preview at 4 spp rendered in memory with no passes, each pass alone and all
  # four, frames described by the sequence pipeline's FrameSource (pace/sequence/frame_source.h): trace and
  # frame time over beauty's (issue 24's target: <= 1.3); aov_benchmark.sh measures the same as processes.
  add_executable(aov_frame_benchmark aov_frame_benchmark.cpp)
  target_compile_definitions(aov_frame_benchmark PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(aov_frame_benchmark PRIVATE pace_sequence pace_trace pace_scene benchmark::benchmark
    pace_warnings)

  # still_benchmark: frames with their still objects baked and traced without the instance level
  # (RenderSettings::bake_still, still_layer.h) against the same frames through instances,
  # alternating in one run: the preview, 1,000 still boxes and a moving ball, and all of them still
  # under a moving camera.
  add_executable(still_benchmark still_benchmark.cpp)
  target_compile_definitions(still_benchmark PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(still_benchmark PRIVATE pace_sequence pace_trace pace_scene fmt::fmt pace_warnings)

  # top_level_benchmark: those three top levels side by side: rebuilt instances (pace's), a refitted
  # user geometry over the instances, refitted world-space points; update and trace time, and each
  # frame over pace's way.
  add_executable(top_level_benchmark top_level_benchmark.cpp)
  target_link_libraries(top_level_benchmark PRIVATE top_level_alternatives benchmark::benchmark pace_warnings)
endif()

if(PACE_BUILD_RENDERER)
  # skinned_mesh_benchmark: a generated 100k-triangle skinned asset, 240 frames at 640x360 1 spp:
  # skinning + BVH refit as a share of frame time (target <= 25%), and the asset's load time.
  add_executable(skinned_mesh_benchmark skinned_mesh_benchmark.cpp)
  target_include_directories(skinned_mesh_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(skinned_mesh_benchmark PRIVATE pace_scene pace_trace nlohmann_json::nlohmann_json pace_warnings)
endif()
