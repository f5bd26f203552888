#pragma once
// The motion pass's screen-space step of a surface point, from this frame to the next: the point
// in object space (for a deforming mesh, the same barycentric point on next frame's vertices)
// placed by each frame's transform and projected by each frame's camera. What can be composed is
// composed once per frame (pixel_projection.h), so a sample of a rigid instance costs two affine
// maps and two divisions.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pace/trace/frame_passes.h"
#include "pace/world/frame_description.h"
#include "pixel_projection.h"

namespace pace::trace {

// Where one instance's surface points go by the next frame.
struct InstanceMotion {
  enum class Kind {
    still,  // motion 0: not in the next frame (or no next frame), or it and the camera keep still
    rigid,  // the same transform over the shutter, no deformation: `there` maps the world point
    other,  // moving over the shutter (motion blur) or deforming: per sample, from the transforms
  };
  Kind kind = Kind::still;
  // rigid: this frame's world point -> next frame's pixel (next camera · next transform · open⁻¹).
  PixelProjection there;
  // other: object space -> this frame's pixel (camera · open) and -> next frame's (next camera · next).
  PixelProjection here_from_object, there_from_object;
  bool moving = false;  // transform_close differs from transform_open (motion blur)
  glm::dmat4 open{1.0}, close{1.0}, inverse_open{1.0};
  const world::TriangleMesh* mesh = nullptr;              // for its indices; null for spheres
  const std::vector<glm::vec3>* next_vertices = nullptr;  // a deforming mesh's vertices next frame
};

struct FrameMotion {
  PixelProjection here;                   // this frame's camera
  std::vector<InstanceMotion> instances;  // by instance geometry ID
};

// The motion of `frame`'s instances at `width` x `height` pixels; `next` null (or without a next
// frame): every instance still.
FrameMotion make_frame_motion(const world::FrameDescription& frame, const FramePasses* next,
                              const std::vector<world::Prototype>& prototypes, int width, int height);

// The step of a point of an instance of Kind::other (instance_motion.cpp): its object-space point
// at the sample's shutter time, through each frame's transform and camera.
[[nodiscard]] glm::dvec2 motion_of_other(const InstanceMotion& motion, glm::dvec3 world, std::uint32_t triangle,
                                         float u, float v, float time) noexcept;

// The step, in pixels (x right, y down), of the point `world` of instance `motion` hit on
// `triangle` at barycentric (u, v) and shutter fraction `time`; 0 where the point is behind
// either camera. Inline: the motion pass calls it for every sample that hits.
[[nodiscard]] inline glm::dvec2 motion_of(const FrameMotion& frame, const InstanceMotion& motion, glm::dvec3 world,
                                          std::uint32_t triangle, float u, float v, float time) noexcept {
  glm::dvec2 here, there;
  switch (motion.kind) {
    case InstanceMotion::Kind::still: return glm::dvec2(0.0);
    case InstanceMotion::Kind::rigid: {
      const glm::dvec4 point(world, 1.0);
      if (!frame.here.project(point, here) || !motion.there.project(point, there)) return glm::dvec2(0.0);
      return there - here;
    }
    case InstanceMotion::Kind::other: break;
  }
  return motion_of_other(motion, world, triangle, u, v, time);
}

}  // namespace pace::trace
