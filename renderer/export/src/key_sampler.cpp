#include "key_sampler.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace pace::exporter {

void write_key_sampler(const KeyTrack& track, double fps, GltfBuffer& buffer, tinygltf::AnimationSampler& sampler,
                       int times_accessor) {
  const auto width = static_cast<std::size_t>(track.width);
  const std::size_t keys = track.size();
  if (keys == 0 || track.values.size() != keys * width ||
      (!track.step && (track.in_tangents.size() != keys * width || track.out_tangents.size() != keys * width)))
    throw std::logic_error("key sampler: a track's values or tangents do not match its key times");
  if (times_accessor < 0) {
    std::vector<float> seconds;
    seconds.reserve(keys);
    for (const double t : track.times) seconds.push_back(key_seconds(t, fps));
    times_accessor = buffer.add_times(seconds);
  }
  const bool rotation = track.path == KeyedPath::rotation;
  std::vector<float> output;
  output.reserve(keys * width * (track.step ? 1 : 3));
  // `scale`: fps turns tangents per frame into per second.
  const auto append = [&](const std::vector<double>& numbers, std::size_t k, double scale) {
    for (std::size_t c = 0; c < width; ++c) output.push_back(static_cast<float>(numbers[k * width + c] * scale));
  };
  for (std::size_t k = 0; k < keys; ++k) {
    if (!track.step) append(track.in_tangents, k, fps);
    double norm = 1;
    if (rotation) {
      double squares = 0;
      for (std::size_t c = 0; c < width; ++c) squares += track.values[k * width + c] * track.values[k * width + c];
      norm = std::sqrt(squares);
    }
    append(track.values, k, norm > 0 ? 1 / norm : 1);  // written quaternions are unit in float too
    if (!track.step) append(track.out_tangents, k, fps);
  }
  sampler.input = times_accessor;
  sampler.output = buffer.add_outputs(output, track.path == KeyedPath::weights ? 1 : track.width);
  sampler.interpolation = track.step ? "STEP" : "CUBICSPLINE";
}

}  // namespace pace::exporter
