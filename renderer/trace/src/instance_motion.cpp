#include "instance_motion.h"

#include "pace/world/camera.h"
#include "vertex_interpolation.h"

namespace pace::trace {
namespace {

const std::vector<glm::vec3>* deformed_vertices(const world::FrameDescription& frame, std::uint32_t prototype) {
  for (const world::DeformedMesh& mesh : frame.deformed)
    if (mesh.prototype == prototype) return &mesh.positions;
  return nullptr;
}

// The inverse of an affine transform, its last row exactly (0, 0, 0, 1) as the transform's is.
glm::dmat4 affine_inverse(const glm::dmat4& transform) noexcept {
  glm::dmat4 inverse = glm::inverse(transform);
  inverse[0][3] = inverse[1][3] = inverse[2][3] = 0.0;
  inverse[3][3] = 1.0;
  return inverse;
}

}  // namespace

FrameMotion make_frame_motion(const world::FrameDescription& frame, const FramePasses* next,
                              const std::vector<world::Prototype>& prototypes, int width, int height) {
  FrameMotion motion;
  motion.here = PixelProjection::of(world::Camera(frame.camera, width, height));
  motion.instances.resize(frame.instances.size());
  const bool has_next = next != nullptr && next->next != nullptr;
  if (!has_next) return motion;
  const PixelProjection next_camera = PixelProjection::of(world::Camera(next->next->camera, width, height));
  for (std::size_t i = 0; i < frame.instances.size(); ++i) {
    const world::Instance& instance = frame.instances[i];
    const int target = i < next->next_instance.size() ? next->next_instance[i] : -1;
    if (target < 0 || static_cast<std::size_t>(target) >= next->next->instances.size()) continue;
    const world::Instance& following = next->next->instances[static_cast<std::size_t>(target)];
    if (following.prototype != instance.prototype) continue;
    InstanceMotion& moved = motion.instances[i];
    const world::Prototype& prototype = prototypes[instance.prototype];
    moved.mesh = prototype.kind == world::Prototype::Kind::mesh ? &prototype.mesh : nullptr;
    moved.next_vertices = prototype.deforming ? deformed_vertices(*next->next, instance.prototype) : nullptr;
    moved.open = instance.transform_open;
    moved.close = instance.transform_close;
    moved.moving = instance.transform_open != instance.transform_close;
    moved.inverse_open = affine_inverse(instance.transform_open);
    const bool rigid = !moved.moving && moved.next_vertices == nullptr;
    const bool kept = following.transform_open == instance.transform_open;
    if (rigid && kept && next_camera == motion.here) continue;  // every step exactly 0: still
    if (rigid) {
      moved.kind = InstanceMotion::Kind::rigid;
      // A kept transform maps the world point to itself: composed, open · open⁻¹ would round.
      moved.there = kept ? next_camera : next_camera.after(following.transform_open * moved.inverse_open);
      continue;
    }
    moved.kind = InstanceMotion::Kind::other;
    moved.here_from_object = motion.here.after(instance.transform_open);
    moved.there_from_object = next_camera.after(following.transform_open);
  }
  return motion;
}

glm::dvec2 motion_of_other(const InstanceMotion& motion, glm::dvec3 world, std::uint32_t triangle, float u, float v,
                           float time) noexcept {
  // Embree interpolates instance matrices linearly over the shutter.
  const glm::dmat4 inverse = motion.moving
                                 ? glm::inverse(motion.open * (1.0 - time) + motion.close * static_cast<double>(time))
                                 : motion.inverse_open;
  const glm::dvec4 local(glm::dvec3(inverse * glm::dvec4(world, 1.0)), 1.0);
  const glm::dvec4 local_next =
      motion.next_vertices != nullptr
          ? glm::dvec4(glm::dvec3(at_barycentric(*motion.next_vertices, motion.mesh->indices, triangle, u, v)), 1.0)
          : local;
  glm::dvec2 here, there;
  if (!motion.here_from_object.project(local, here) || !motion.there_from_object.project(local_next, there)) {
    return glm::dvec2(0.0);
  }
  return there - here;
}

}  // namespace pace::trace
