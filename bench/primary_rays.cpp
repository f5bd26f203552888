// Primary-ray throughput of pace's Renderer on an OBJ mesh, to compare with Embree's own viewer
// (see primary_rays_benchmark.sh, which runs both on the same mesh, camera and resolution).
//
//   primary_rays_benchmark --obj mesh.obj [--size W H] [--vp X Y Z] [--vi X Y Z] [--vu X Y Z]
//                          [--fov DEGREES] [--skip N] [--frames N] [--write image.png]
//                          [Google Benchmark flags]
//
// Camera options mean what they mean to `viewer`. Each frame is one Renderer::render call with
// one sample per pixel and only an ambient light, so no shadow rays: width x height rays per
// frame, the count `viewer --benchmark` uses for its Mrays/s. Prints PACE_MRAYS_PER_S_AVG.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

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
};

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

pace::render::FrameDescription frame_for(const Options& options) {
  pace::render::FrameDescription frame;
  frame.camera.position = options.position;
  frame.camera.look_at = options.look_at;
  frame.camera.up = options.up;
  frame.camera.fov_y_degrees = options.fov;
  frame.lights = {pace::render::Light{}};  // ambient only: primary rays, no shadow rays
  frame.instances = {pace::render::Instance{}};
  return frame;
}

double g_average_mrays = 0;

void primary_rays(benchmark::State& state, const Options& options, const pace::render::Prototype& mesh) {
  pace::render::Renderer renderer({mesh}, {options.width, options.height, 1, 0, 0.0});
  const pace::render::FrameDescription frame = frame_for(options);
  for (int i = 0; i < options.skip; ++i) benchmark::DoNotOptimize(renderer.render(frame));
  double seconds = 0;
  std::uint64_t rays = 0;
  for (auto _ : state) {
    pace::render::FrameStats stats;
    const auto start = std::chrono::steady_clock::now();
    pace::render::Image image = renderer.render(frame, &stats);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(image.rgba.data());
    rays += stats.primary_rays;
  }
  g_average_mrays = static_cast<double>(rays) / seconds / 1e6;
  state.counters["Mrays/s"] = g_average_mrays;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  pace::render::Prototype mesh;
  try {
    options = take_options(argc, argv);
    mesh = pace::render::load_obj_mesh(options.obj);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "primary_rays_benchmark: %s\n", e.what());
    return 2;
  }
  if (!options.image.empty()) {
    // Shaded with a headlight-like directional light so the terrain's relief is visible.
    pace::render::FrameDescription frame = frame_for(options);
    pace::render::Light light;
    light.type = pace::render::Light::Type::directional;
    light.direction = options.look_at - options.position;
    frame.lights = {light};
    pace::render::Renderer renderer({mesh}, {options.width, options.height, 1, 0, 0.0});
    pace::render::write_image(renderer.render(frame), options.image, {});
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("primary_rays", primary_rays, options, mesh)
      ->Iterations(options.frames)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("PACE_MRAYS_PER_S_AVG %.4f\n", g_average_mrays);
  return 0;
}
