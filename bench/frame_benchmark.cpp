// Whole frames through pace's Renderer, as the sequence pipeline renders them (evaluate the scene,
// update the instances, trace), minus the file writing:
//
//   frame_benchmark [--scene scenes/preview.json] [--size W H] [--frames N] [--perf-control CTL ACK]
//                   [Google Benchmark flags]
//
// preview/spp:S     the scene (default: the preview) at W x H (default 640 x 360) with its lights
//                   (shadow rays), S = 1 and 4 samples per pixel, frames in scene order. Counters:
//                   Mrays/s (all rays over trace time), frames/s (wall time of evaluate + render),
//                   trace_ms per frame.
// instances/N       N = 10, 1000, 10000 animated spheres (each on its own Catmull-Rom path at
//                   constant speed, turning about a hinge), frames in order. Counters: the per-frame
//                   cost that is not rays: evaluate_ms (describe_frame: every motion evaluated),
//                   setup_ms (Renderer::render before tracing: checks, instance transforms, the
//                   top-level BVH, per-instance shading data), trace_ms, and evaluate + setup as a
//                   share of the preview's 640x360 1 spp frame (its trace time, measured in the same
//                   run: share_of_preview_frame) and of this scene's own frame (share_of_frame);
//                   instances_ms is setup's part in Embree (moved instances committed, top-level BVH
//                   rebuilt), and embree_floor_ms the same work by Embree alone (below).
// embree_instances/N  Embree alone moving N instances (bench/top_level_alternatives.h, rebuilt_instances): commit_ms
// per
//                   frame and its share of the preview's frame, the floor under instances_ms.
//
// With --perf-control, `perf record -D -1 --control fifo:CTL,ACK` is told to sample only inside the
// timed loops (bench/preview_benchmark.sh uses this for the share of time in Embree).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include "own_options.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/renderer.h"
#include "top_level_alternatives.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Options {
  std::string scene = PACE_SOURCE_DIR "/scenes/preview.json";
  int width = 640;
  int height = 360;
  int frames = 48;  // timed frames per benchmark
  std::string perf_control, perf_ack;
};
Options g_options;
double g_preview_1spp_trace_seconds = 0;           // per frame, from preview/spp:1
std::map<int, double> g_embree_top_level_seconds;  // per frame, by instance count, from embree_instances/N

// Tells a `perf record --control` listening on the fifos to start or stop sampling.
void perf_command(const char* command) {
  if (g_options.perf_control.empty()) return;
  std::ofstream(g_options.perf_control) << command << '\n' << std::flush;
  std::string ack;
  std::ifstream(g_options.perf_ack) >> ack;
}

struct LoadedScene {
  pace::scene::Scene scene;
  pace::scene::ScenePrototypes prototypes;
};

LoadedScene load(const std::string& text, const std::string& file) {
  LoadedScene loaded{text.empty() ? pace::scene::load_scene(file) : pace::scene::parse_scene(text, file), {}};
  loaded.prototypes = pace::scene::build_prototypes(loaded.scene);
  return loaded;
}

void preview(benchmark::State& state) {
  const LoadedScene loaded = load("", g_options.scene);
  const int samples = static_cast<int>(state.range(0));
  pace::trace::Renderer renderer(loaded.prototypes.prototypes, {g_options.width, g_options.height, samples, 0, 0.0});
  const int first = loaded.scene.frame_start, count = loaded.scene.frame_end - first + 1;
  std::uint64_t rays = 0;
  double trace = 0, wall = 0;
  int frame = 0;
  perf_command("enable");
  for (auto _ : state) {
    const auto start = Clock::now();
    const pace::world::FrameDescription description =
        pace::scene::describe_frame(loaded.scene, loaded.prototypes, first + frame % count, 0.0);
    pace::trace::FrameStats stats;
    benchmark::DoNotOptimize(renderer.render(description, &stats));
    wall += seconds_since(start);
    rays += stats.rays;
    trace += stats.trace_seconds;
    ++frame;
  }
  perf_command("disable");
  if (samples == 1) g_preview_1spp_trace_seconds = trace / frame;
  state.counters["Mrays/s"] = static_cast<double>(rays) / trace / 1e6;
  state.counters["frames/s"] = frame / wall;
  state.counters["trace_ms"] = 1e3 * trace / frame;
}

// N spheres on a grid, each circling on its own four-point closed path and spinning.
std::string animated_instances_scene(int count) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::ostringstream json;
  json << R"({"fps": 24, "frames": {"start": 1, "end": 48}, "image": {"width": 640, "height": 360},
    "camera": {"projection": "perspective", "position": [0, 30, 30], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 50},
    "lights": [{"type": "directional", "direction": [-1, -2, -1]}, {"type": "ambient", "color": [0.1, 0.1, 0.1]}],
    "objects": [)";
  for (int i = 0; i < count; ++i) {
    const double x = -20 + 40.0 * (i % side) / side, z = -20 + 40.0 * (i / side) / side, r = 10.0 / side;
    json << (i ? "," : "")
         << fmt::format(
                R"({{"name": "s{}", "shape": "sphere", "radius": {},
        "position": {{"path": {{"type": "catmull-rom", "points": [[{},0,{}],[{},0,{}],[{},0,{}],[{},0,{}],[{},0,{}]]}},
                     "timing": {{"type": "constant-speed"}}}},
        "rotation": {{"type": "hinge", "axis": [0, 1, 0], "angle": {{"knots": [[1, 0], [48, 360]]}}}}}})",
                i, 0.4 * r, x, z, x + r, z, x + r, z + r, x, z + r, x, z);
  }
  json << "]}";
  return json.str();
}

void instances(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const LoadedScene loaded = load(animated_instances_scene(count), "instances.json");
  pace::trace::Renderer renderer(loaded.prototypes.prototypes, {g_options.width, g_options.height, 1, 0, 0.0});
  double evaluate = 0, setup = 0, top_level = 0, trace = 0;
  int frame = 0;
  perf_command("enable");
  for (auto _ : state) {
    const auto start = Clock::now();
    const pace::world::FrameDescription description =
        pace::scene::describe_frame(loaded.scene, loaded.prototypes, 1 + frame % 48, 0.0);
    evaluate += seconds_since(start);
    pace::trace::FrameStats stats;
    benchmark::DoNotOptimize(renderer.render(description, &stats));
    setup += stats.setup_seconds;
    top_level += stats.instance_seconds;
    trace += stats.trace_seconds;
    ++frame;
  }
  perf_command("disable");
  state.counters["evaluate_ms"] = 1e3 * evaluate / frame;
  state.counters["setup_ms"] = 1e3 * setup / frame;
  state.counters["instances_ms"] = 1e3 * top_level / frame;
  if (const auto floor = g_embree_top_level_seconds.find(count); floor != g_embree_top_level_seconds.end())
    state.counters["embree_floor_ms"] = 1e3 * floor->second;
  state.counters["trace_ms"] = 1e3 * trace / frame;
  state.counters["share_of_frame"] = (evaluate + setup) / (evaluate + setup + trace);
  if (g_preview_1spp_trace_seconds > 0)
    state.counters["share_of_preview_frame"] = (evaluate + setup) / frame / g_preview_1spp_trace_seconds;
}

void embree_instances(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  pace::bench::MovingSpheres top_level(pace::bench::TopLevelKind::rebuilt_instances, count);
  double commit = 0;
  int frame = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    top_level.move_to(++frame);
    commit += seconds_since(start);
  }
  g_embree_top_level_seconds[count] = commit / frame;
  state.counters["commit_ms"] = 1e3 * commit / frame;
  if (g_preview_1spp_trace_seconds > 0)
    state.counters["share_of_preview_frame"] = commit / frame / g_preview_1spp_trace_seconds;
}

}  // namespace

int main(int argc, char** argv) {
  using pace::bench::OptionValues;
  const std::optional<Options> options = pace::bench::read_own_options<Options>(
      "frame_benchmark", argc, argv,
      {{"--scene", [](Options& o, const OptionValues& v) { o.scene = v.text(); }},
       {"--size",
        [](Options& o, const OptionValues& v) {
          o.width = v.integer();
          o.height = v.integer();
        }},
       {"--frames", [](Options& o, const OptionValues& v) { o.frames = v.integer(); }},
       {"--perf-control", [](Options& o, const OptionValues& v) {
          o.perf_control = v.text();
          o.perf_ack = v.text();
        }}});
  if (!options) return 2;
  g_options = *options;
  benchmark::Initialize(&argc, argv);
  // Registered in this order so that embree_instances/N and instances/N can relate to the preview's
  // 1 spp frame, and instances/N to embree_instances/N.
  benchmark::RegisterBenchmark("preview/spp", preview)->Arg(1)->Arg(4)->Iterations(g_options.frames)->UseRealTime();
  using Function = void (*)(benchmark::State&);
  for (const auto& [name, function] : {std::pair<const char*, Function>{"embree_instances", embree_instances},
                                       std::pair<const char*, Function>{"instances", instances}})
    benchmark::RegisterBenchmark(name, function)
        ->Arg(10)
        ->Arg(1000)
        ->Arg(10000)
        ->Iterations(g_options.frames)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
