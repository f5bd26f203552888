// Primary-ray throughput of pace's Renderer on an OBJ mesh beside the bare-Embree ceiling on the
// same rays (embree_ceiling.h), measured in pairs within one run; primary_rays_benchmark.sh also
// runs Embree's own viewer on the same mesh, camera and resolution.
//
//   primary_rays_benchmark --obj mesh.obj [--size W H] [--vp X Y Z] [--vi X Y Z] [--vu X Y Z]
//                          [--fov DEGREES] [--skip N] [--frames N] [--write image.png]
//                          [--only pace|ceiling|instanced] [Google Benchmark flags]
//
// Camera options mean what they mean to `viewer`. Each timed iteration renders one frame with pace
// (one Renderer::render call, one sample per pixel, only an ambient light, so no shadow rays:
// width x height rays, the count `viewer --benchmark` uses for its Mrays/s), one with the ceiling
// and one with the ceiling through one instance level (as pace traces), in rotating order, each
// timed on its own. Prints PACE_MRAYS_PER_S_AVG, CEILING_MRAYS_PER_S_AVG,
// INSTANCED_CEILING_MRAYS_PER_S_AVG, PACE_OVER_CEILING and PACE_OVER_INSTANCED_CEILING (medians of
// the per-round ratios: robust to load from other processes that hits one frame of a round).
// `--only` renders that contender alone, for a profiler (perf record) to see one at a time; the
// others' figures and the ratios are then 0.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "embree_ceiling.h"
#include "pace/image/image_output.h"
#include "pace/scene/mesh_loader.h"
#include "pace/trace/renderer.h"

namespace {

struct Options {
  std::string obj;
  int width = 1280;
  int height = 720;
  glm::dvec3 position{0, 0, 3};
  glm::dvec3 look_at{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov = 40;
  int skip = 2;       // frames rendered before timing, like viewer --benchmark's first number
  int frames = 10;    // timed frames
  std::string image;  // --write: also save one frame here, to check the view matches viewer's
  int only = -1;      // --only: the one contender timed (0 pace, 1 ceiling, 2 instanced); -1 all three
};

int contender_named(const std::string& name) {
  if (name == "pace") return 0;
  if (name == "ceiling") return 1;
  if (name == "instanced") return 2;
  throw std::invalid_argument("--only takes pace, ceiling or instanced, not " + name);
}

// Removes this program's options from argv, leaving Google Benchmark's.
Options take_options(int& argc, char** argv) {
  Options options;
  std::vector<char*> rest{argv[0]};
  const auto number = [&](int& i) {
    if (i + 1 >= argc) throw std::invalid_argument(std::string("missing value after ") + argv[i]);
    return std::stod(argv[++i]);
  };
  const auto vector3 = [&](int& i) {
    const double x = number(i);
    const double y = number(i);
    return glm::dvec3{x, y, number(i)};
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--obj" && i + 1 < argc) {
      options.obj = argv[++i];
    } else if (arg == "--size") {
      options.width = static_cast<int>(number(i));
      options.height = static_cast<int>(number(i));
    } else if (arg == "--vp") {
      options.position = vector3(i);
    } else if (arg == "--vi") {
      options.look_at = vector3(i);
    } else if (arg == "--vu") {
      options.up = vector3(i);
    } else if (arg == "--fov") {
      options.fov = number(i);
    } else if (arg == "--skip") {
      options.skip = static_cast<int>(number(i));
    } else if (arg == "--write" && i + 1 < argc) {
      options.image = argv[++i];
    } else if (arg == "--only" && i + 1 < argc) {
      options.only = contender_named(argv[++i]);
    } else if (arg == "--frames") {
      options.frames = static_cast<int>(number(i));
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (options.obj.empty()) throw std::invalid_argument("--obj mesh.obj is required");
  argc = static_cast<int>(rest.size());
  for (int i = 0; i < argc; ++i) argv[i] = rest[static_cast<std::size_t>(i)];
  return options;
}

pace::world::FrameDescription frame_for(const Options& options) {
  pace::world::FrameDescription frame;
  frame.camera.position = options.position;
  frame.camera.look_at = options.look_at;
  frame.camera.up = options.up;
  frame.camera.fov_y_degrees = options.fov;
  frame.lights = {pace::world::Light{}};  // ambient only: primary rays, no shadow rays
  frame.instances = {pace::world::Instance{}};
  return frame;
}

struct PairedResult {
  double pace_mrays = 0;
  double ceiling_mrays = 0;
  double instanced_ceiling_mrays = 0;
  double median_ratio = 0;            // pace / ceiling
  double median_instanced_ratio = 0;  // pace / ceiling through one instance level
};
PairedResult g_result;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void primary_rays(benchmark::State& state, const Options& options, const pace::world::Prototype& mesh) {
  pace::trace::Renderer renderer({mesh}, {options.width, options.height, 1, 0, 0.0});
  const pace::bench::EmbreeCeiling ceiling(mesh.mesh);
  const pace::bench::EmbreeCeiling instanced_ceiling(mesh.mesh, true);
  const pace::world::FrameDescription frame = frame_for(options);
  const auto rays_per_frame = static_cast<std::uint64_t>(options.width) * static_cast<std::uint64_t>(options.height);
  // Contender 0 is pace, 1 the ceiling, 2 the ceiling through an instance; seconds for one frame.
  const auto run = [&](int contender) {
    const auto start = Clock::now();
    if (contender == 0) {
      pace::trace::FrameStats stats;
      pace::image::Image image = renderer.render(frame, &stats);
      benchmark::DoNotOptimize(image.rgba.data());
      if (stats.primary_rays != rays_per_frame) state.SkipWithError("pace traced an unexpected number of rays");
    } else {
      const pace::bench::EmbreeCeiling& which = contender == 1 ? ceiling : instanced_ceiling;
      benchmark::DoNotOptimize(which.trace_frame(frame.camera, options.width, options.height));
    }
    return seconds_since(start);
  };
  const auto timed = [&](int contender) { return options.only < 0 || options.only == contender; };
  for (int i = 0; i < options.skip; ++i)
    for (int contender = 0; contender < 3; ++contender)
      if (timed(contender)) run(contender);
  double total[3] = {0, 0, 0};
  std::vector<double> ratios, instanced_ratios;
  int round = 0;
  for (auto _ : state) {
    double seconds[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {  // rotate the order, so no contender always runs first
      const int contender = (round + k) % 3;
      if (timed(contender)) seconds[contender] = run(contender);
    }
    ++round;
    for (int c = 0; c < 3; ++c) total[c] += seconds[c];
    if (options.only < 0) {
      ratios.push_back(seconds[1] / seconds[0]);  // same rays: the ratio of rates
      instanced_ratios.push_back(seconds[2] / seconds[0]);
    }
  }
  const double rays = static_cast<double>(rays_per_frame) * round;
  const auto rate = [&](int c) { return total[c] > 0 ? rays / total[c] / 1e6 : 0.0; };
  g_result = {rate(0), rate(1), rate(2), median(ratios), median(instanced_ratios)};
  state.counters["pace_Mrays/s"] = g_result.pace_mrays;
  state.counters["ceiling_Mrays/s"] = g_result.ceiling_mrays;
  state.counters["pace/ceiling"] = g_result.median_ratio;
  state.counters["pace/instanced_ceiling"] = g_result.median_instanced_ratio;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  pace::world::Prototype mesh;
  try {
    options = take_options(argc, argv);
    mesh = pace::scene::load_obj_mesh(options.obj);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "primary_rays_benchmark: %s\n", e.what());
    return 2;
  }
  if (!options.image.empty()) {
    // Shaded with a headlight-like directional light so the terrain's relief is visible.
    pace::world::FrameDescription frame = frame_for(options);
    pace::world::Light light;
    light.type = pace::world::Light::Type::directional;
    light.direction = options.look_at - options.position;
    frame.lights = {light};
    pace::trace::Renderer renderer({mesh}, {options.width, options.height, 1, 0, 0.0});
    pace::image::write_image(renderer.render(frame), options.image, {});
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("primary_rays", primary_rays, options, mesh)
      ->Iterations(options.frames)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("PACE_MRAYS_PER_S_AVG %.4f\n", g_result.pace_mrays);
  std::printf("CEILING_MRAYS_PER_S_AVG %.4f\n", g_result.ceiling_mrays);
  std::printf("INSTANCED_CEILING_MRAYS_PER_S_AVG %.4f\n", g_result.instanced_ceiling_mrays);
  std::printf("PACE_OVER_CEILING %.4f\n", g_result.median_ratio);
  std::printf("PACE_OVER_INSTANCED_CEILING %.4f\n", g_result.median_instanced_ratio);
  return 0;
}
