#include "pace/measure/position_speed.h"

#include <cmath>

#include <fmt/core.h>

#include "pace/anim/knot.h"
#include "pace/base/input_error.h"
#include "speed_steps.h"

namespace pace::measure {

ObjectSpeed measure_positions(const std::vector<int>& frames, const std::vector<glm::dvec3>& positions, double fps,
                              std::string name) {
  if (frames.empty()) throw base::InputError("frames: expected at least one frame");
  if (frames.size() != positions.size()) {
    throw base::InputError(
        fmt::format("positions: expected one per frame ({}), got {}", frames.size(), positions.size()));
  }
  if (!(fps > 0 && std::isfinite(fps))) throw base::InputError(fmt::format("fps {}: expected a positive rate", fps));
  ObjectSpeed result;
  result.name = std::move(name);
  result.timing = "sampled";
  result.has_parent = true;  // steps are world distances between the samples
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const glm::dvec3& p = positions[k];
    // Within anim's magnitude limit, so that no chord, sum or square of the summary overflows.
    const auto in_range = [](double v) { return std::abs(v) <= anim::max_magnitude; };
    if (!in_range(p.x) || !in_range(p.y) || !in_range(p.z)) {
      throw base::InputError(
          fmt::format("positions[{}]: expected finite coordinates of magnitude at most {:g}", k, anim::max_magnitude));
    }
    if (k > 0 && frames[k] <= frames[k - 1]) {
      throw base::InputError(fmt::format("frames[{}]: frame {} is not after frame {}", k, frames[k], frames[k - 1]));
    }
    SpeedSample sample;
    sample.frame = frames[k];
    sample.time = (frames[k] - frames.front()) / fps;
    sample.u = sample.time;
    sample.position = p;
    sample.s = k == 0 ? 0.0 : result.samples.back().s + glm::distance(p, result.samples.back().position);
    result.samples.push_back(sample);
  }
  result.length = result.samples.back().s;
  complete_steps(result);
  return result;
}

}  // namespace pace::measure
