#include "pace/sequence/still_objects.h"

#include <algorithm>
#include <variant>

#include "pace/scene/scene_evaluator.h"

namespace pace::sequence {
namespace {

bool is_fixed_point(const scene::PointMotion& motion) noexcept {
  if (std::holds_alternative<glm::dvec3>(motion)) return true;
  if (const auto* keyed = std::get_if<anim::Vec3Channel>(&motion)) return keyed->is_constant();
  return false;  // a path: it exists to move
}

bool is_fixed_rotation(const anim::RotationChannel& rotation) noexcept {
  if (const auto* hinge = std::get_if<anim::HingeRotation>(&rotation)) return hinge->angle_degrees().is_constant();
  if (const auto* euler = std::get_if<anim::EulerRotation>(&rotation)) {
    const std::vector<anim::ScalarChannel>& angles = euler->angles_degrees();
    return std::all_of(angles.begin(), angles.end(), [](const anim::ScalarChannel& a) { return a.is_constant(); });
  }
  return std::get<anim::QuaternionRotation>(rotation).curve() == nullptr;
}

// The object's own transform, its parents aside.
bool has_fixed_local_transform(const scene::SceneObject& object) noexcept {
  if (object.matrix) return true;
  return is_fixed_point(object.position) && (!object.rotation || is_fixed_rotation(*object.rotation)) &&
         object.scale.is_constant();
}

}  // namespace

std::vector<bool> still_objects(const scene::Scene& scene) {
  std::vector<bool> still(scene.objects.size(), false);
  // Parents before their children, so each parent's answer is known when its children ask.
  for (const std::size_t i : scene.evaluation_order) {
    const scene::SceneObject& object = scene.objects[i];
    still[i] =
        has_fixed_local_transform(object) && !scene::deforms(object) && (!object.parent || still[*object.parent]);
  }
  return still;
}

void mark_still_instances(world::FrameDescription& frame, const std::vector<std::size_t>& instance_objects,
                          const std::vector<bool>& still) {
  for (std::size_t i = 0; i < frame.instances.size(); ++i) frame.instances[i].still = still[instance_objects[i]];
}

}  // namespace pace::sequence
