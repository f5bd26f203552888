// Curve evaluation cost: ns per value for 10, 1,000 and 100,000 knots at random times (binary
// search) and at increasing times with a cursor, beside one cubic Hermite segment evaluated alone.
// Target: increasing-time evaluation within 2x of the single segment.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "pace/anim/curve.h"
#include "pace/anim/hermite.h"

namespace {

using namespace pace::anim;

Curve random_curve(std::size_t knot_count) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> gap(0.5, 1.5), value(-10.0, 10.0);
  std::vector<double> times, values;
  double t = 0.0;
  for (std::size_t i = 0; i < knot_count; ++i) {
    times.push_back(t);
    values.push_back(value(random));
    t += gap(random);
  }
  return Curve::from_values(times, values, SlopeRule::catmull_rom);
}

// The baseline: one segment's cubic and slope at t, including the t -> s mapping.
void single_cubic_segment(benchmark::State& state) {
  const double t0 = 2.0, t1 = 3.0;
  double t = t0;
  const double step = 1.0 / 8.0;  // eight samples per segment, as in the cursor benchmark
  for (auto _ : state) {
    const HermiteSample h = hermite(t, t0, t1, 1.0, 0.5, -2.0, 0.25);
    benchmark::DoNotOptimize(h.value);
    benchmark::DoNotOptimize(h.first);
    t += step;
    if (t > t1) t = t0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// The same, with the segment's data read from memory every time as the curve must (the
// compiler cannot fold the cubic's coefficients into constants).
void single_cubic_segment_from_memory(benchmark::State& state) {
  struct Segment {
    double t0, t1, p0, m0, p1, m1;
  } segment{2.0, 3.0, 1.0, 0.5, -2.0, 0.25};
  double t = segment.t0;
  const double step = 1.0 / 8.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(segment);  // may have changed: reload it
    const HermiteSample h = hermite(t, segment.t0, segment.t1, segment.p0, segment.m0, segment.p1, segment.m1);
    benchmark::DoNotOptimize(h.value);
    benchmark::DoNotOptimize(h.first);
    t += step;
    if (t > segment.t1) t = segment.t0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void curve_random_times(benchmark::State& state) {
  const Curve curve = random_curve(static_cast<std::size_t>(state.range(0)));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> time(curve.start_time(), curve.end_time());
  std::vector<double> times(1 << 16);
  for (double& t : times) t = time(random);
  std::size_t i = 0;
  for (auto _ : state) {
    const CurveSample s = curve.evaluate(times[i]);
    benchmark::DoNotOptimize(s.value);
    benchmark::DoNotOptimize(s.slope);
    i = (i + 1) & (times.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// Increasing times sweeping the whole curve, state.range(1) samples per segment on average.
void curve_increasing_times(benchmark::State& state) {
  const Curve curve = random_curve(static_cast<std::size_t>(state.range(0)));
  const double mean_segment = (curve.end_time() - curve.start_time()) / static_cast<double>(curve.segment_count());
  const double step = mean_segment / static_cast<double>(state.range(1));
  CurveCursor cursor;
  double t = curve.start_time();
  for (auto _ : state) {
    const CurveSample s = curve.evaluate(t, cursor);
    benchmark::DoNotOptimize(s.value);
    benchmark::DoNotOptimize(s.slope);
    t += step;
    if (t > curve.end_time()) t = curve.start_time();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(single_cubic_segment);
BENCHMARK(single_cubic_segment_from_memory);
BENCHMARK(curve_random_times)->Arg(10)->Arg(1000)->Arg(100000);
BENCHMARK(curve_increasing_times)
    ->ArgNames({"knots", "samples_per_segment"})
    ->Args({10, 8})
    ->Args({1000, 8})
    ->Args({100000, 8})
    ->Args({100000, 1});

BENCHMARK_MAIN();
