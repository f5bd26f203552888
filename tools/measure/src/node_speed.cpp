#include "pace/measure/node_speed.h"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "pace/measure/trajectory_length.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/camera.h"
#include "speed_steps.h"

namespace pace::measure {

glm::dvec4 world_rotation(const glm::dmat4& world) noexcept {
  glm::dmat3 m(world);
  const double lengths[] = {glm::length(m[0]), glm::length(m[1]), glm::length(m[2])};
  for (int c = 0; c < 3; ++c) {
    if (!(lengths[c] > 0) || !std::isfinite(lengths[c])) return {0, 0, 0, 1};
    m[c] /= lengths[c];
  }
  if (glm::determinant(m) < 0) m[0] = -m[0];
  glm::dquat q = glm::normalize(glm::quat_cast(m));
  if (q.w < 0) q = -q;
  return {q.x, q.y, q.z, q.w};
}

ObjectSpeed measure_node_speed(const scene::Scene& scene, std::size_t index, const std::vector<int>& frames) {
  if (index >= scene.objects.size()) throw std::invalid_argument("measure_node_speed: no such object");
  if (frames.empty()) throw std::invalid_argument("measure_node_speed: no frames to measure");
  const scene::SceneObject& object = scene.objects[index];
  const auto position = [&](double t) {
    return glm::dvec3(scene::world_transform(scene, index, t) * glm::dvec4(object.pivot, 1.0));
  };
  const std::vector<double> breakpoints = scene::motion_breakpoints(scene, index);

  ObjectSpeed result;
  result.name = object.name;
  result.object = index;
  result.timing = "asset";
  result.has_parent = true;  // steps are world distances
  result.color = object.color.evaluate(scene::timing_parameter(scene, object.color.timing, frames.front()));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double t = frames[k];
    SpeedSample sample;
    sample.frame = frames[k];
    sample.time = scene::seconds_at(scene, t);
    sample.u = sample.time;
    const glm::dmat4 world = scene::world_transform(scene, index, t);
    sample.position = glm::dvec3(world * glm::dvec4(object.pivot, 1.0));
    sample.rotation = world_rotation(world);
    sample.weights = scene::morph_weights(scene, index, t);
    sample.s = k == 0 ? 0.0 : result.samples.back().s + trajectory_length(position, frames[k - 1], t, breakpoints);
    const world::Camera camera(scene::camera_pose(scene, t), scene.image.width, scene.image.height);
    sample.screen = camera.project(sample.position);
    result.samples.push_back(sample);
  }
  result.length = result.samples.back().s;
  complete_steps(result);
  return result;
}

}  // namespace pace::measure
