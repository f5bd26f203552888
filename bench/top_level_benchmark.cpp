// top_level_benchmark: whole bare-Embree frames (update + trace) of N moving spheres for each way
// of building the top level (top_level_alternatives.h), N = 10, 1,000, 10,000, in one run:
// update_ms, trace_ms, frame_ms and frame_vs_rebuilt, the frame time over that of pace's way
// (rebuilt instances) at the same N. hits = camera rays that hit + shadow rays blocked per frame;
// every kind traces the same spheres, so hits must agree to within a few rays (float rounding of
// the transformed rays at silhouettes).

#include <chrono>
#include <map>
#include <utility>

#include <benchmark/benchmark.h>

#include "top_level_alternatives.h"

namespace {

using Clock = std::chrono::steady_clock;
using pace::bench::MovingSpheres;
using pace::bench::TopLevelKind;

constexpr int width = 640, height = 360;  // the preview's frame
constexpr int frames = 48;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::map<int, double> g_rebuilt_frame_seconds;  // by N, from rebuilt_instances/N

void frame(benchmark::State& state, TopLevelKind kind) {
  const int count = static_cast<int>(state.range(0));
  MovingSpheres spheres(kind, count);
  double update = 0, trace = 0;
  std::uint64_t hits = 0;
  int frame = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    spheres.move_to(++frame);
    update += seconds_since(start);
    const auto traced = Clock::now();
    hits += spheres.trace(width, height);
    trace += seconds_since(traced);
  }
  const double frame_seconds = (update + trace) / frame;
  if (kind == TopLevelKind::rebuilt_instances) g_rebuilt_frame_seconds[count] = frame_seconds;
  state.counters["update_ms"] = 1e3 * update / frame;
  state.counters["trace_ms"] = 1e3 * trace / frame;
  state.counters["frame_ms"] = 1e3 * frame_seconds;
  state.counters["hits"] = static_cast<double>(hits) / frame;
  if (const auto rebuilt = g_rebuilt_frame_seconds.find(count); rebuilt != g_rebuilt_frame_seconds.end())
    state.counters["frame_vs_rebuilt"] = frame_seconds / rebuilt->second;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // rebuilt_instances first: the others relate their frames to it.
  for (const auto& [name, kind] : {std::pair{"rebuilt_instances", TopLevelKind::rebuilt_instances},
                                   std::pair{"refitted_user_instances", TopLevelKind::refitted_user_instances},
                                   std::pair{"refitted_points", TopLevelKind::refitted_points}})
    benchmark::RegisterBenchmark(name, frame, kind)
        ->Arg(10)
        ->Arg(1000)
        ->Arg(10000)
        ->Iterations(frames)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
