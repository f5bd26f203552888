#pragma once
// How a point or spot light dims with distance and angle: the inverse square law, the range
// window and the spot cone of KHR_lights_punctual (its "Range Property" and "Spot" sections).

#include <algorithm>

#include <glm/glm.hpp>

#include "frame_context.h"

namespace pace::render {

// The factor on a placed light's radiance at a surface point: `towards_light` is the unit vector
// from the point to the light, `squared_distance` > 0 the squared distance between them.
inline float punctual_falloff(const ShadowLight& light, glm::vec3 towards_light, float squared_distance) noexcept {
  float falloff = 1.0f / squared_distance;
  if (light.inverse_range > 0.0f) {
    const float ratio_squared = squared_distance * light.inverse_range * light.inverse_range;
    falloff *= std::clamp(1.0f - ratio_squared * ratio_squared, 0.0f, 1.0f);
  }
  if (light.is_spot) {
    const float along = glm::dot(light.spot_direction, -towards_light);
    const float cone = std::clamp(along * light.cone_scale + light.cone_offset, 0.0f, 1.0f);
    falloff *= cone * cone;
  }
  return falloff;
}

}  // namespace pace::render
