// Still objects baked and traced without the instance level (RenderSettings::bake_still,
// renderer/trace/src/still_layer.h) against the same frames traced through instances, in one run:
// each frame is described once, its still objects marked (world::Instance::still, as the sequence
// pipeline marks them), and rendered by two renderers in turn, one baking and one not (pace's
// default), so the load of a shared machine falls on both.
//
//   still_benchmark [--size W H] [--rounds R] [--threads N] [--scene FILE]... [--digest]
//
// Scenes: `preview` (scenes/preview.json, 4 spp: three still objects, five moving), `many_still`
// (1,000 still boxes, each turned and scaled, and one moving ball, 1 spp), `all_still` (the same
// boxes and ball, the ball still too, under a moving camera, 1 spp). Per scene and round: ms per
// frame of Renderer::render (setup, still scene or top level, trace; the first frame's baking
// included), Mrays/s by trace time, and baked/instanced of both; then the median ratio over rounds.
// `--scene` adds a scene file (its objects marked still as the pipeline marks them). `--digest`
// also prints, per scene and renderer, an FNV-1a hash of the first round's frames' pixel bytes, so
// that two builds' renders can be compared bit for bit (a change that must keep baked renders
// byte-identical: run both builds, compare the PACE_FRAMES_DIGEST lines).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/still_objects.h"
#include "pace/trace/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// 1,000 boxes on a grid, each turned and stretched its own way, and a ball on a closed path (or
// standing, with the camera circling instead).
std::string boxes_scene(bool ball_moves) {
  constexpr int side = 32;
  std::ostringstream json;
  json << R"({"fps": 24, "frames": {"start": 1, "end": 48}, "image": {"width": 640, "height": 360, "samples": 1},
    "camera": {"projection": "perspective", "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 50, )";
  json << (ball_moves ? R"("position": [0, 30, 30]},)"
                      : R"("position": {"knots": [[1, [0, 30, 30]], [48, [12, 28, 26]]]}},)");
  json << R"(
    "lights": [{"type": "directional", "direction": [-1, -2, -1]}, {"type": "ambient", "color": [0.1, 0.1, 0.1]}],
    "objects": [{"name": "floor", "shape": "plane", "size": [60, 60], "position": [0, -1, 0], "rotation": {"type": "hinge", "axis": [0, 1, 0], "angle": 15}})";
  for (int i = 0; i < side * side - 24; ++i) {
    const double x = -20 + 40.0 * (i % side) / side, z = -20 + 40.0 * (i / side) / side;
    json << fmt::format(
        R"(, {{"name": "b{}", "shape": "box", "size": [0.6, 0.6, 0.6], "position": [{}, 0, {}],
        "rotation": {{"type": "hinge", "axis": [0, 1, 0], "angle": {}}}, "scale": [1, {}, 1]}})",
        i, x, z, (i * 37) % 360, 1 + (i % 5) * 0.3);
  }
  json << R"(, {"name": "ball", "shape": "sphere", "radius": 1.5, "color": [0.9, 0.2, 0.1], "position": )";
  json
      << (ball_moves
              ? R"({"path": {"type": "catmull-rom", "points": [[-15, 1, -15], [15, 1, -10], [10, 1, 15], [-15, 1, 10]]}, "timing": {"type": "constant-speed"}}}]})"
              : R"([2, 1, 3]}]})");
  return json.str();
}

struct Totals {
  double seconds = 0, trace = 0;
  std::uint64_t rays = 0;
  std::uint64_t digest = 0xcbf29ce484222325ULL;  // FNV-1a's offset basis
};

// FNV-1a over the bytes of the image's pixels (beauty and passes), continuing `digest`.
std::uint64_t digest_of(const pace::image::Image& image, std::uint64_t digest) {
  for (const pace::image::PixelBuffer* buffer : {&image.rgba, &image.aovs}) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(buffer->data());
    for (std::size_t i = 0; i < buffer->size() * sizeof(float); ++i) digest = (digest ^ bytes[i]) * 0x100000001b3ULL;
  }
  return digest;
}

void measure(const std::string& name, const pace::scene::Scene& scene, int width, int height, int threads, int rounds,
             bool digest) {
  const pace::scene::ScenePrototypes prototypes = pace::scene::build_prototypes(scene);
  const std::vector<bool> still = pace::sequence::still_objects(scene);
  const pace::trace::RenderSettings settings{width, height, scene.image.samples, threads, 0.0, false};
  pace::trace::RenderSettings baking = settings;
  baking.bake_still = true;
  std::vector<double> ratios;
  std::uint64_t first_digests[2] = {0, 0};  // instanced, baked
  for (int round = 0; round < rounds; ++round) {
    // Fresh renderers each round, so each round pays the still scene's one build.
    pace::trace::Renderer instanced(prototypes.prototypes, settings);
    pace::trace::Renderer baked(prototypes.prototypes, baking);
    Totals through_instances, without;
    for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) {
      std::vector<std::size_t> objects;
      pace::world::FrameDescription description = pace::scene::describe_frame(scene, prototypes, frame, 0.0, &objects);
      pace::sequence::mark_still_instances(description, objects, still);
      const auto render = [&](pace::trace::Renderer& renderer, Totals& totals) {
        pace::trace::FrameStats stats;
        const auto start = Clock::now();
        const pace::image::Image image = renderer.render(description, &stats);
        totals.seconds += seconds_since(start);
        totals.trace += stats.trace_seconds;
        totals.rays += stats.rays;
        if (digest && round == 0) totals.digest = digest_of(image, totals.digest);
      };
      // Alternating which goes first, so neither always finds the caches warm.
      if (frame % 2 == 0) render(instanced, through_instances);
      render(baked, without);
      if (frame % 2 != 0) render(instanced, through_instances);
    }
    if (round == 0) first_digests[0] = through_instances.digest, first_digests[1] = without.digest;
    const int frames = scene.frame_end - scene.frame_start + 1;
    ratios.push_back(without.seconds / through_instances.seconds);
    std::printf(
        "%-11s round %d: instanced %7.3f ms/frame %6.1f Mrays/s | baked %7.3f ms/frame %6.1f Mrays/s | "
        "baked/instanced frame %.3f, Mrays/s %.3f\n",
        name.c_str(), round + 1, 1e3 * through_instances.seconds / frames,
        static_cast<double>(through_instances.rays) / through_instances.trace / 1e6, 1e3 * without.seconds / frames,
        static_cast<double>(without.rays) / without.trace / 1e6, ratios.back(),
        (static_cast<double>(without.rays) / without.trace) /
            (static_cast<double>(through_instances.rays) / through_instances.trace));
  }
  if (digest) {
    // Fresh renderers as in round 0, frames in order: the digests of that round's frames.
    std::printf("PACE_FRAMES_DIGEST %s instanced %016llx baked %016llx\n", name.c_str(),
                static_cast<unsigned long long>(first_digests[0]), static_cast<unsigned long long>(first_digests[1]));
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("PACE_BAKED_OVER_INSTANCED %s %.3f (median frame time ratio of %d rounds; < 1: faster)\n", name.c_str(),
              ratios[ratios.size() / 2], rounds);
}

}  // namespace

int main(int argc, char** argv) {
  int width = 640, height = 360, rounds = 3, threads = 0;
  bool digest = false;
  std::vector<std::string> scene_files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--size" && i + 2 < argc) {
      width = std::stoi(argv[++i]);
      height = std::stoi(argv[++i]);
    } else if (arg == "--rounds" && i + 1 < argc) {
      rounds = std::stoi(argv[++i]);
    } else if (arg == "--threads" && i + 1 < argc) {
      threads = std::stoi(argv[++i]);
    } else if (arg == "--scene" && i + 1 < argc) {
      scene_files.emplace_back(argv[++i]);
    } else if (arg == "--digest") {
      digest = true;
    } else {
      std::fprintf(stderr,
                   "usage: still_benchmark [--size W H] [--rounds R] [--threads N] [--scene FILE]... [--digest]\n");
      return 2;
    }
  }
  measure("preview", pace::scene::load_scene(PACE_SOURCE_DIR "/scenes/preview.json"), width, height, threads, rounds,
          digest);
  measure("many_still", pace::scene::parse_scene(boxes_scene(true), "many_still.json"), width, height, threads, rounds,
          digest);
  measure("all_still", pace::scene::parse_scene(boxes_scene(false), "all_still.json"), width, height, threads, rounds,
          digest);
  for (const std::string& file : scene_files)
    measure(file, pace::scene::load_scene(file), width, height, threads, rounds, digest);
  return 0;
}
