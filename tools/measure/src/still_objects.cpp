#include "pace/measure/still_objects.h"

#include <limits>

#include <glm/glm.hpp>

#include "pace/scene/scene_evaluator.h"

namespace pace::measure {

double scene_extent(const scene::Scene& scene, const std::vector<int>& frames) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  glm::dvec3 low(infinity), high(-infinity);
  bool any = false;
  for (const int frame : frames) {
    for (const glm::dmat4& world : scene::world_transforms(scene, frame)) {
      const glm::dvec3 origin(world[3]);
      low = glm::min(low, origin);
      high = glm::max(high, origin);
      any = true;
    }
  }
  return any ? glm::distance(low, high) : 0.0;
}

bool is_still(double length, double extent) noexcept {
  return !(length > 0) || length < still_length_fraction * extent;
}

void mark_still_objects(std::vector<ObjectSpeed>& objects, double extent) noexcept {
  for (ObjectSpeed& object : objects) {
    if (!is_still(object.length, extent)) continue;
    SpeedSummary& summary = object.summary;
    summary.still = true;
    summary.cv = 0;
    summary.max_deviation = 0;
  }
}

}  // namespace pace::measure
