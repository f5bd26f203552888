#pragma once
// Small scenes and pixel measurements shared by the renderer tests.

#include <cmath>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/image/image.h"
#include "pace/world/frame_description.h"

namespace pace::test {

inline glm::dmat4 translation(glm::dvec3 offset) { return glm::translate(glm::dmat4(1.0), offset); }

inline world::Instance instance_at(std::uint32_t prototype, glm::dvec3 position, glm::dvec3 color = {0.8, 0.8, 0.8}) {
  world::Instance instance;
  instance.prototype = prototype;
  instance.transform_open = translation(position);
  instance.transform_close = instance.transform_open;
  instance.color = color;
  return instance;
}

inline world::Light ambient_light(double intensity = 1.0) {
  world::Light light;
  light.type = world::Light::Type::ambient;
  light.intensity = intensity;
  return light;
}

// Orthographic camera on the +y axis looking straight down, image x = world x, image y = world z.
inline world::CameraPose top_view(double view_height) {
  world::CameraPose pose;
  pose.projection = world::CameraPose::Projection::orthographic;
  pose.position = {0, 10, 0};
  pose.look_at = {0, 0, 0};
  pose.up = {0, 0, -1};
  pose.view_height = view_height;
  return pose;
}

// Pixels whose colour differs from `background`, with their centroid and extent.
struct Footprint {
  double area = 0;  // pixels
  glm::dvec2 centroid{0};
  glm::dvec2 min{1e300}, max{-1e300};  // pixel-centre coordinates of covered pixels
  [[nodiscard]] glm::dvec2 extent() const { return max - min + 1.0; }
};

// The pixels (x, y) of a width x height image for which `covered(x, y)` holds.
template <class Covered>
Footprint footprint_where(int width, int height, Covered covered) {
  Footprint f;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!covered(x, y)) continue;
      const glm::dvec2 centre{x + 0.5, y + 0.5};
      f.area += 1;
      f.centroid += centre;
      f.min = glm::min(f.min, centre);
      f.max = glm::max(f.max, centre);
    }
  }
  if (f.area > 0) f.centroid /= f.area;
  return f;
}

inline Footprint footprint(const image::Image& image, glm::vec3 background) {
  return footprint_where(image.width, image.height, [&](int x, int y) { return image.pixel(x, y) != background; });
}

}  // namespace pace::test
