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
  # primary_rays_benchmark: pace's primary-ray throughput on an OBJ mesh; primary_rays_benchmark.sh
  # compares it with Embree's own `viewer --benchmark` on the same mesh, camera and resolution.
  add_executable(primary_rays_benchmark primary_rays.cpp)
  target_link_libraries(primary_rays_benchmark PRIVATE pace_trace pace_scene benchmark::benchmark pace_warnings)
endif()

if(PACE_BUILD_RENDERER)
  # skinned_mesh_benchmark: a generated 100k-triangle skinned asset, 240 frames at 640x360 1 spp:
  # skinning + BVH refit as a share of frame time (target <= 25%), and the asset's load time.
  add_executable(skinned_mesh_benchmark skinned_mesh_benchmark.cpp)
  target_include_directories(skinned_mesh_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(skinned_mesh_benchmark PRIVATE pace_scene pace_trace nlohmann_json::nlohmann_json pace_warnings)
endif()
