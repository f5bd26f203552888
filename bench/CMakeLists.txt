# Google Benchmark programs; speed targets are checked here, never in timed tests.

# curve_benchmark: ns per curve value (10 / 1,000 / 100,000 knots, random and increasing times with
# a cursor) beside one cubic segment alone; target: increasing times within 2x of the segment.
add_executable(curve_benchmark curve_benchmark.cpp)
target_link_libraries(curve_benchmark PRIVATE benchmark::benchmark pace_anim pace_warnings)
