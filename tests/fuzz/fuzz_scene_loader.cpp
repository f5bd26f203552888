// libFuzzer target: parse_scene on arbitrary bytes, then every object evaluated at a few frames.
// A SceneError is the loader doing its job; any other exception escaping is a bug, and so is a NaN
// or an infinity in a transform, a colour, the camera or a light of a scene that loaded.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "pace/scene/scene.h"
#include "pace/scene/scene_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/world/frame_description.h"

namespace {

namespace world = pace::world;
namespace scene = pace::scene;

[[noreturn]] void fail(const std::string& what, double frame) {
  std::fprintf(stderr, "fuzz property violated: %s at frame %.17g\n", what.c_str(), frame);
  std::abort();
}

void require_finite(const glm::dvec3& v, const std::string& what, double frame) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) fail(what + " is not finite", frame);
}

void require_finite(const glm::dmat4& m, const std::string& what, double frame) {
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row)
      if (!std::isfinite(m[column][row])) fail(what + " is not finite", frame);
}

// The frames a render of this scene could ask for, and a few it should survive anyway.
std::vector<double> probe_frames(const scene::Scene& scene) {
  const double start = scene.frame_start;
  const double end = scene.frame_end;
  return {start, end, 0.5 * (start + end), start - 1.0, end + 1.0, start + 0.25, end - 0.5};
}

bool has_mesh(const scene::Scene& scene) {
  for (const scene::SceneObject& object : scene.objects)
    if (object.shape.kind == scene::ShapeSpec::Kind::mesh) return true;
  return false;
}

void check_frame(const world::FrameDescription& frame, double t) {
  require_finite(frame.camera.position, "camera position", t);
  require_finite(frame.camera.look_at, "camera look_at", t);
  require_finite(frame.camera.up, "camera up", t);
  if (!std::isfinite(frame.camera.fov_y_degrees) || !std::isfinite(frame.camera.view_height))
    fail("camera field of view is not finite", t);
  require_finite(frame.background, "background", t);
  for (std::size_t i = 0; i < frame.lights.size(); ++i) {
    const world::Light& light = frame.lights[i];
    const std::string name = "light " + std::to_string(i);
    require_finite(light.direction, name + " direction", t);
    require_finite(light.position, name + " position", t);
    require_finite(light.color, name + " colour", t);
    if (!std::isfinite(light.intensity)) fail(name + " intensity is not finite", t);
  }
  for (std::size_t i = 0; i < frame.instances.size(); ++i) {
    const world::Instance& instance = frame.instances[i];
    const std::string name = "object " + std::to_string(i);
    require_finite(instance.transform_open, name + " transform (shutter open)", t);
    require_finite(instance.transform_close, name + " transform (shutter close)", t);
    require_finite(instance.color, name + " colour", t);
  }
}

void evaluate_scene(const scene::Scene& scene) {
  const std::vector<double> frames = probe_frames(scene);
  for (double t : frames) {
    const std::vector<glm::dmat4> world = scene::world_transforms(scene, t);
    if (world.size() != scene.objects.size()) fail("world_transforms returned the wrong count", t);
    for (std::size_t i = 0; i < world.size(); ++i)
      require_finite(world[i], "object " + std::to_string(i) + " world transform", t);
    const world::CameraPose camera = scene::camera_pose(scene, t);
    require_finite(camera.position, "camera position", t);
    require_finite(camera.look_at, "camera look_at", t);
  }
  // Meshes would be read from disk: the geometry is fuzzed only for the built-in shapes.
  if (has_mesh(scene)) return;
  const scene::ScenePrototypes prototypes = scene::build_prototypes(scene);
  for (const world::Prototype& prototype : prototypes.prototypes)
    for (const glm::vec3& p : prototype.mesh.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail("a shape vertex is not finite", 0);
  for (double t : frames) check_frame(scene::describe_frame(scene, prototypes, t, scene.shutter), t);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  scene::Scene scene;
  try {
    scene = scene::parse_scene(text, "fuzz.json");
  } catch (const scene::SceneError& error) {
    // PACE_FUZZ_DUMP=1: say why an input was rejected, to check what the corpus reaches.
    if (std::getenv("PACE_FUZZ_DUMP")) std::fprintf(stderr, "rejected: %s\n", error.what());
    return 0;
  }
  if (std::getenv("PACE_FUZZ_DUMP")) std::fprintf(stderr, "loaded: %zu objects\n", scene.objects.size());
  evaluate_scene(scene);
  return 0;
}
