#include "asset_framing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/trigonometric.hpp>

#include "pace/scene/scene_evaluator.h"

namespace pace::scene {
namespace {

// Frames sampled over the range: enough to catch the extremes of a walk cycle.
constexpr int max_samples = 48;
constexpr double fov_y_degrees = 40;
constexpr double margin = 1.08;  // the bounding sphere a little inside the frame

struct Bounds {
  glm::dvec3 low{std::numeric_limits<double>::infinity()};
  glm::dvec3 high{-std::numeric_limits<double>::infinity()};
  void add(glm::dvec3 p) noexcept {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  bool empty() const noexcept { return !(low.x <= high.x); }
};

void add_mesh(Bounds& bounds, const std::vector<glm::vec3>& positions, const glm::dmat4& world) {
  Bounds local;
  for (const glm::vec3 p : positions) local.add(glm::dvec3(p));
  if (local.empty()) return;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p{corner & 1 ? local.high.x : local.low.x, corner & 2 ? local.high.y : local.low.y,
                       corner & 4 ? local.high.z : local.low.z};
    bounds.add(glm::dvec3(world * glm::dvec4(p, 1.0)));
  }
}

}  // namespace

SceneCamera framing_camera(const Scene& scene, double aspect) {
  Bounds bounds;
  const int frames = scene.frame_end - scene.frame_start;
  const int samples = std::min(max_samples, frames) + 1;
  for (int s = 0; s < samples; ++s) {
    const double t = samples == 1 ? scene.frame_start : scene.frame_start + frames * double(s) / (samples - 1);
    const std::vector<glm::dmat4> world = world_transforms(scene, t);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& object = scene.objects[i];
      if (object.shape.kind != ShapeSpec::Kind::asset_mesh) continue;
      if (deforms(object)) {
        const glm::dmat4 placement = object.deformer->skin ? glm::dmat4(1.0) : world[i];
        add_mesh(bounds, deformed_vertices(scene, i, world, t).positions, placement);
      } else {
        add_mesh(bounds, scene.meshes[object.shape.asset_mesh]->rest.mesh.positions, world[i]);
      }
    }
  }
  SceneCamera camera;
  camera.fov_y_degrees = fov_y_degrees;
  if (bounds.empty()) return camera;
  const glm::dvec3 centre = 0.5 * (bounds.low + bounds.high);
  const double radius = std::max(0.5 * glm::length(bounds.high - bounds.low), 1e-6);
  const double half_y = 0.5 * glm::radians(fov_y_degrees);
  const double half_x = std::atan(std::tan(half_y) * aspect);
  const double distance = margin * radius / std::sin(std::min(half_y, half_x));
  const glm::dvec3 from_front = glm::normalize(glm::dvec3(0.35, 0.3, 1.0));
  camera.position = centre + distance * from_front;
  camera.look_at = centre;
  camera.up = {0, 1, 0};
  return camera;
}

}  // namespace pace::scene
