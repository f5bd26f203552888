// Arc length and timing cost, both methods side by side:
//  - ns per u(s) table lookup, per x(u(s(t))) PositionMotion evaluation and per x(u) Path
//    evaluation alone, at random arguments (target: x(u(s(t))) <= 3x x(u)), and the two timed in
//    alternating blocks with their ratio as a counter (robust to machine load);
//  - table build: curve evaluations per segment, time per segment, bytes per segment, and the
//    table's max error |s(u(s)) - s| / L against a 1e-13 reference table, as counters.
// Paths: a 5-segment unevenly spaced Catmull-Rom (the tests' shape) and a 50-segment random one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <random>
#include <vector>

#include <glm/vec3.hpp>

#include "pace/anim/arc_length.h"
#include "pace/anim/path_arc_length.h"
#include "pace/anim/position_motion.h"

namespace {

using namespace pace::anim;

Path benchmark_path(int segments) {
  if (segments == 5)
    return Path::catmull_rom(
        {{0, 0, 0}, {0.01, 0.002, 0}, {0.03, 0.0, 0.01}, {4.0, 1.0, -0.5}, {4.2, 1.3, -0.4}, {40.0, -3.0, 2.0}});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-3.0, 3.0);
  std::vector<glm::dvec3> points;
  glm::dvec3 point(0.0);
  for (int i = 0; i <= segments; ++i) {
    points.push_back(point);
    point += glm::dvec3(offset(random), offset(random), offset(random));
  }
  return Path::catmull_rom(points);
}

ArcLengthOptions options_for(int method) {
  ArcLengthOptions options;
  options.method = method == 0 ? ArcLengthMethod::adaptive : ArcLengthMethod::chords;
  return options;
}

// 4096 uniform random numbers in [low, high), fixed seed, cycled through by the lookups.
std::vector<double> random_arguments(double low, double high) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(low, high);
  std::vector<double> values(4096);
  for (double& v : values) v = uniform(random);
  return values;
}

constexpr std::size_t argument_mask = 4095;

// Baseline: x(u) alone.
void path_position(benchmark::State& state) {
  const Path path = benchmark_path(static_cast<int>(state.range(0)));
  const std::vector<double> us = random_arguments(path.u_begin(), path.u_end());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.position(us[i++ & argument_mask]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// u(s) alone.
void table_lookup(benchmark::State& state) {
  const Path path = benchmark_path(static_cast<int>(state.range(0)));
  const ArcLengthTable table = measure_arc_length(path, options_for(static_cast<int>(state.range(1))));
  const std::vector<double> ss = random_arguments(0.0, table.length());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.parameter_at_length(ss[i++ & argument_mask]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["nodes"] = static_cast<double>(table.node_count());
}

// x(u(s(t))) through PositionMotion, constant speed or a 6-knot distance-time curve.
void motion_position(benchmark::State& state) {
  const Path path = benchmark_path(static_cast<int>(state.range(0)));
  const DistanceTiming timing =
      state.range(2) == 0
          ? DistanceTiming::constant_speed({0.0, 100.0})
          : DistanceTiming::distance_curve({{0, 0}, {20, 0.1}, {40, 0.15}, {60, 0.5}, {80, 0.9}, {100, 1}});
  const PositionMotion motion(path, timing, options_for(static_cast<int>(state.range(1))));
  const std::vector<double> ts = random_arguments(0.0, 100.0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(motion.position(ts[i++ & argument_mask]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// x(u) and x(u(s(t))) timed in alternating blocks of 4096 calls within one benchmark, so both see
// the same machine load; counters give each one's ns per call and their ratio (target <= 3).
void motion_to_path_ratio(benchmark::State& state) {
  const Path path = benchmark_path(static_cast<int>(state.range(0)));
  const DistanceTiming timing =
      state.range(2) == 0
          ? DistanceTiming::constant_speed({0.0, 100.0})
          : DistanceTiming::distance_curve({{0, 0}, {20, 0.1}, {40, 0.15}, {60, 0.5}, {80, 0.9}, {100, 1}});
  const PositionMotion motion(path, timing, options_for(static_cast<int>(state.range(1))));
  const std::vector<double> us = random_arguments(path.u_begin(), path.u_end());
  const std::vector<double> ts = random_arguments(0.0, 100.0);
  // This thread's CPU time: other processes' time slices on a loaded machine do not count.
  auto thread_ns = [] {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e9 + static_cast<double>(now.tv_nsec);
  };
  double path_time = 0.0, motion_time = 0.0;
  for (auto _ : state) {
    const double start = thread_ns();
    for (double u : us) benchmark::DoNotOptimize(path.position(u));
    const double middle = thread_ns();
    for (double t : ts) benchmark::DoNotOptimize(motion.position(t));
    const double end = thread_ns();
    path_time += middle - start;
    motion_time += end - middle;
  }
  const double calls = static_cast<double>(state.iterations()) * static_cast<double>(us.size());
  const double path_ns = path_time / calls;
  const double motion_ns = motion_time / calls;
  state.counters["path_ns"] = path_ns;
  state.counters["motion_ns"] = motion_ns;
  state.counters["ratio"] = motion_ns / path_ns;
}

// Max |s_ref(u(s)) − s| / L over 10,000 distances, s_ref from a 1e-13 adaptive table.
double max_relative_error(const ArcLengthTable& table, const ArcLengthTable& reference) {
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double fraction = (i + 0.5) / 10000.0;
    // Compare at the same fraction of each table's own length: the chords table's shorter
    // length is part of its error, so measure s against the reference length.
    const double s = fraction * reference.length();
    const double u = table.parameter_at_length(fraction * table.length());
    worst = std::max(worst, std::abs(reference.length_at_parameter(u) - s));
  }
  return worst / reference.length();
}

void table_build(benchmark::State& state) {
  const Path path = benchmark_path(static_cast<int>(state.range(0)));
  const ArcLengthOptions options = options_for(static_cast<int>(state.range(1)));
  std::size_t evaluations = 0, bytes = 0;
  for (auto _ : state) {
    const ArcLengthTable table = measure_arc_length(path, options);
    evaluations = table.curve_evaluations();
    bytes = table.table_bytes();
    benchmark::DoNotOptimize(table.length());
  }
  const auto segments = static_cast<double>(path.segment_count());
  ArcLengthOptions reference_options;
  reference_options.relative_tolerance = 1e-13;
  reference_options.inverse_relative_tolerance = 1e-13;
  const ArcLengthTable reference = measure_arc_length(path, reference_options);
  const ArcLengthTable table = measure_arc_length(path, options);
  state.counters["evals_per_segment"] = static_cast<double>(evaluations) / segments;
  state.counters["bytes_per_segment"] = static_cast<double>(bytes) / segments;
  state.counters["time_per_segment"] =
      benchmark::Counter(segments, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["max_err_over_L"] = max_relative_error(table, reference);
  state.counters["length_err_over_L"] = std::abs(table.length() - reference.length()) / reference.length();
}

// Arguments: {segments}, {segments, method 0 adaptive / 1 chords}, {..., timing 0 constant / 1 curve}.
BENCHMARK(path_position)->Arg(5)->Arg(50);
BENCHMARK(table_lookup)->ArgsProduct({{5, 50}, {0, 1}});
BENCHMARK(motion_position)->ArgsProduct({{5, 50}, {0, 1}, {0, 1}});
BENCHMARK(motion_to_path_ratio)->ArgsProduct({{5, 50}, {0, 1}, {0, 1}});
BENCHMARK(table_build)->ArgsProduct({{5, 50}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
