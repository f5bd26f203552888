// A 100k-triangle skinned limb, 240 frames at 640x360, 1 sample per pixel: how much of each frame
// goes to deformation — skinning the vertices (in the scene evaluator) and refitting the BVH (in the
// renderer) — against the target of at most 25%, and how long the asset takes to load.
//
//   skinned_mesh_benchmark [--frames N] [--threads N] [--keep asset.glb]
//
// The asset is generated here (a capped tube on three joints, bending), written as a .glb and read
// back through scene::load_scene like any asset. Prints one line per quantity and PACE_SKIN_SHARE.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "gltf_builder.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
using pace::test::GltfBuilder;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A tube of radius 0.3 from y = 0 to y = 3: `segments` around, `rings` along, two triangles per
// quad — 2 · segments · (rings − 1) triangles. Each vertex is weighted between the two joints
// nearest its height (joints at y = 0, 1, 2).
GltfBuilder skinned_tube(int segments, int rings) {
  GltfBuilder b;
  std::vector<float> positions, normals, weights;
  std::vector<std::uint8_t> joints;
  std::vector<std::uint32_t> indices;
  for (int r = 0; r < rings; ++r) {
    const float y = 3.0f * static_cast<float>(r) / static_cast<float>(rings - 1);
    const float along = std::clamp(y, 0.0f, 2.0f);
    const int lower = std::min(static_cast<int>(along), 1);
    const float blend = std::clamp(along - static_cast<float>(lower), 0.0f, 1.0f);
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      positions.insert(positions.end(), {0.3f * std::cos(a), y, 0.3f * std::sin(a)});
      normals.insert(normals.end(), {std::cos(a), 0.0f, std::sin(a)});
      joints.insert(joints.end(), {static_cast<std::uint8_t>(lower), static_cast<std::uint8_t>(lower + 1), 0, 0});
      weights.insert(weights.end(), {1.0f - blend, blend, 0.0f, 0.0f});
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto v = [&](int ring, int seg) { return static_cast<std::uint32_t>(ring * segments + (seg % segments)); };
      indices.insert(indices.end(), {v(r, s), v(r + 1, s), v(r, s + 1), v(r, s + 1), v(r + 1, s), v(r + 1, s + 1)});
    }
  }
  const std::size_t vertices = positions.size() / 3;
  const int position = b.floats(positions, "VEC3");
  const int normal = b.floats(normals, "VEC3");
  const int joint = b.accessor(b.view(joints), pace::test::u8, vertices, "VEC4");
  const int weight = b.floats(weights, "VEC4");
  const int index = b.accessor(b.view(indices), pace::test::u32, indices.size(), "SCALAR");
  const nlohmann::json attributes = {
      {"POSITION", position}, {"NORMAL", normal}, {"JOINTS_0", joint}, {"WEIGHTS_0", weight}};
  const nlohmann::json primitive = {{"attributes", attributes}, {"indices", index}};
  b.add("meshes", {{"primitives", nlohmann::json::array({primitive})}});
  // Nodes: 0 tube (skinned), 1-3 joints (a chain, 1 unit apart), 4 camera.
  b.document["nodes"] = {{{"name", "tube"}, {"mesh", 0}, {"skin", 0}},
                         {{"name", "upper"}, {"children", {2}}},
                         {{"name", "lower"}, {"translation", {0, 1, 0}}, {"children", {3}}},
                         {{"name", "tip"}, {"translation", {0, 1, 0}}},
                         {{"name", "camera"}, {"camera", 0}, {"translation", {0, 1.5, 7}}}};
  b.document["scenes"] = {{{"nodes", {0, 1, 4}}}};
  b.document["cameras"] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"aspectRatio", 16.0 / 9}, {"znear", 0.1}}}}};
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1},
                           "MAT4");
  b.document["skins"] = {{{"joints", {1, 2, 3}}, {"inverseBindMatrices", ibm}}};
  // The lower and tip joints bend back and forth about z over 10 s (keys every second).
  std::vector<float> times, bend;
  for (int k = 0; k <= 10; ++k) {
    times.push_back(static_cast<float>(k));
    const float half = 0.35f * std::sin(static_cast<float>(k) * 0.9f);
    bend.insert(bend.end(), {0, 0, std::sin(half), std::cos(half)});
  }
  const int input = b.floats(times, "SCALAR");
  const int output = b.floats(bend, "VEC4");
  b.add("animations", {{"name", "bend"},
                       {"channels",
                        {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}},
                         {{"sampler", 0}, {"target", {{"node", 3}, {"path", "rotation"}}}}}},
                       {"samplers", {{{"input", input}, {"output", output}}}}});
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 240;
  int threads = 0;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--frames" && i + 1 < argc)
      frames = std::stoi(argv[++i]);
    else if (arg == "--threads" && i + 1 < argc)
      threads = std::stoi(argv[++i]);
    else if (arg == "--keep" && i + 1 < argc)
      keep = argv[++i];
    else {
      std::fprintf(stderr, "usage: skinned_mesh_benchmark [--frames N] [--threads N] [--keep asset.glb]\n");
      return 2;
    }
  }
  const GltfBuilder asset = skinned_tube(128, 392);  // 2 · 128 · 391 = 100,096 triangles
  const std::string path =
      keep.empty() ? (std::filesystem::temp_directory_path() / "pace_skinned_100k.glb").string() : keep;
  GltfBuilder::write_bytes(path, asset.glb());

  const Clock::time_point load_start = Clock::now();
  const pace::scene::Scene scene = pace::scene::load_scene(path);
  const double load_seconds = seconds_since(load_start);
  const Clock::time_point build_start = Clock::now();
  pace::scene::ScenePrototypes prototypes = pace::scene::build_prototypes(scene);
  const pace::scene::ScenePrototypes objects = prototypes;  // the object-to-prototype map, for describe_frame
  pace::trace::RenderSettings settings;
  settings.width = 640;
  settings.height = 360;
  settings.samples = 1;
  settings.threads = threads;
  pace::trace::Renderer renderer(std::move(prototypes.prototypes), settings);
  const double build_seconds = seconds_since(build_start);

  double evaluate = 0, deform = 0, setup = 0, trace = 0, total = 0;
  std::size_t triangles = 0;
  for (const auto& prototype : objects.prototypes) triangles += prototype.mesh.indices.size() / 3;
  for (int frame = 0; frame < frames; ++frame) {
    const Clock::time_point start = Clock::now();
    const pace::world::FrameDescription description = pace::scene::describe_frame(scene, objects, frame, 0);
    evaluate += seconds_since(start);
    pace::trace::FrameStats stats;
    const pace::image::Image image = renderer.render(description, &stats);
    total += seconds_since(start);
    deform += stats.deform_seconds;
    setup += stats.setup_seconds - stats.deform_seconds;
    trace += stats.trace_seconds;
    if (image.width != 640) return 1;
  }
  if (keep.empty()) std::filesystem::remove(path);
  const double share = (evaluate + deform) / total;
  std::printf("asset: %zu triangles skinned on 3 joints, %d frames at 640x360, 1 spp\n", triangles, frames);
  std::printf("load_s=%.3f (read and build the scene)  prototypes_and_bvh_s=%.3f\n", load_seconds, build_seconds);
  std::printf("per frame, ms: evaluate_and_skin=%.2f bvh_refit=%.2f other_setup=%.2f trace=%.2f total=%.2f\n",
              1e3 * evaluate / frames, 1e3 * deform / frames, 1e3 * setup / frames, 1e3 * trace / frames,
              1e3 * total / frames);
  std::printf("PACE_SKIN_SHARE=%.3f (skinning + BVH refit of frame time; target <= 0.25) %s\n", share,
              share <= 0.25 ? "ok" : "OVER TARGET");
  return 0;
}
