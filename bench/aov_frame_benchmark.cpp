// What each pass costs inside the tracer, without a writer competing for the cores: the default
// preview at its size (640 x 360) and 4 samples per pixel, frames 1..48 in order, described as the
// sequence pipeline describes them (sequence::FrameSource: the next frame for motion, the object
// IDs for Cryptomatte) and rendered in memory, nothing encoded or written:
//
//   aov_frame_benchmark [--scene scenes/preview.json] [--frames N] [--rounds R] [Google Benchmark flags]
//
// passes/beauty, passes/depth, passes/normal, passes/motion, passes/cryptomatte, passes/all, each
// R times (default 3) in random interleaved order, so that the machine's load falls on all alike.
// Counters per run: trace_ms per frame (Renderer's trace time), frame_ms (describing the frame and
// its successor + Renderer::render, wall clock) and cpu_ms (the same, CPU time of every thread of
// the process: what the other engineers' load moves least). At the end one line per pass: the
// medians over the rounds and their ratios to beauty's (issue 24's target: each pass <= 1.3).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "own_options.h"
#include "pace/image/aov.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/frame_source.h"
#include "pace/trace/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU seconds of every thread of the process so far.
double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Options {
  std::string scene = PACE_SOURCE_DIR "/scenes/preview.json";
  int frames = 48;  // timed frames per benchmark
  int rounds = 3;
};
Options g_options;

// Seconds per frame of one run.
struct PerFrame {
  double trace = 0, frame = 0, cpu = 0;
};
std::map<std::string, std::vector<PerFrame>> g_runs;  // by pass name, one per round

void passes(benchmark::State& state, const std::string& name, pace::image::AovSelection selection) {
  const pace::scene::Scene scene = pace::scene::load_scene(g_options.scene);
  pace::scene::ScenePrototypes prototypes = pace::scene::build_prototypes(scene);
  pace::sequence::FrameSource frames(scene, prototypes, scene.shutter, selection);
  pace::trace::Renderer renderer(
      prototypes.prototypes, {scene.image.width, scene.image.height, scene.image.samples, 0, scene.shutter}, selection);
  const int first = scene.frame_start, count = scene.frame_end - first + 1;
  double trace = 0, wall = 0, cpu = 0;
  int frame = 0;
  pace::image::Image spare;
  for (auto _ : state) {
    const auto start = Clock::now();
    const double cpu_start = process_cpu_seconds();
    frames.advance(first + frame % count);
    pace::trace::FrameStats stats;
    spare = renderer.render(frames.frame(), &stats, frames.passes(), std::move(spare));
    benchmark::DoNotOptimize(spare.rgba.data());
    cpu += process_cpu_seconds() - cpu_start;
    wall += seconds_since(start);
    trace += stats.trace_seconds;
    ++frame;
  }
  const PerFrame run{trace / frame, wall / frame, cpu / frame};
  g_runs[name].push_back(run);
  state.counters["trace_ms"] = 1e3 * run.trace;
  state.counters["frame_ms"] = 1e3 * run.frame;
  state.counters["cpu_ms"] = 1e3 * run.cpu;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

PerFrame median_run(const std::vector<PerFrame>& runs) {
  std::vector<double> trace, frame, cpu;
  for (const PerFrame& run : runs) {
    trace.push_back(run.trace);
    frame.push_back(run.frame);
    cpu.push_back(run.cpu);
  }
  return {median(trace), median(frame), median(cpu)};
}

}  // namespace

int main(int argc, char** argv) {
  using pace::bench::OptionValues;
  const std::optional<Options> options = pace::bench::read_own_options<Options>(
      "aov_frame_benchmark", argc, argv,
      {{"--scene", [](Options& o, const OptionValues& v) { o.scene = v.text(); }},
       {"--frames", [](Options& o, const OptionValues& v) { o.frames = v.integer(); }},
       {"--rounds", [](Options& o, const OptionValues& v) { o.rounds = v.integer(); }}});
  if (!options) return 2;
  g_options = *options;
  // Rounds interleaved unless the command line says otherwise.
  std::vector<char*> arguments(argv, argv + argc);
  char interleave[] = "--benchmark_enable_random_interleaving=true";
  arguments.insert(arguments.begin() + 1, interleave);
  int count = static_cast<int>(arguments.size());
  benchmark::Initialize(&count, arguments.data());
  const struct {
    const char* name;
    const char* list;
  } runs[] = {{"passes/beauty", ""},
              {"passes/depth", "depth"},
              {"passes/normal", "normal"},
              {"passes/motion", "motion"},
              {"passes/cryptomatte", "cryptomatte"},
              {"passes/all", "depth,normal,motion,cryptomatte"}};
  for (const auto& run : runs) {
    const pace::image::AovSelection selection =
        *run.list == '\0' ? pace::image::AovSelection{} : pace::image::parse_aov_list(run.list);
    benchmark::RegisterBenchmark(run.name, passes, std::string(run.name), selection)
        ->Iterations(g_options.frames)
        ->Repetitions(g_options.rounds)
        ->ReportAggregatesOnly(false)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto beauty_runs = g_runs.find(runs[0].name);
  if (beauty_runs == g_runs.end()) return 0;
  const PerFrame beauty = median_run(beauty_runs->second);
  std::printf("medians over %d rounds (ms per frame) and over beauty's (target <= 1.3):\n", g_options.rounds);
  for (const auto& run : runs) {
    const auto found = g_runs.find(run.name);
    if (found == g_runs.end()) continue;
    const PerFrame pass = median_run(found->second);
    std::printf("%-20s trace_ms=%.2f cpu_ms=%.2f trace_over_beauty=%.3f cpu_over_beauty=%.3f\n", run.name,
                1e3 * pass.trace, 1e3 * pass.cpu, pass.trace / beauty.trace, pass.cpu / beauty.cpu);
  }
  return 0;
}
