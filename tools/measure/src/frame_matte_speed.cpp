#include "pace/measure/frame_matte_speed.h"

#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/frame_rate.h"
#include "pace/image/image_input.h"
#include "pace/measure/position_speed.h"
#include "pace/scene/scene_limits.h"
#include "speed_steps.h"

namespace pace::measure {

std::optional<glm::dvec2> coverage_centroid(const CoverageImage& image) noexcept {
  double total = 0, x = 0, y = 0;
  for (int row = 0; row < image.data_height; ++row) {
    for (int column = 0; column < image.data_width; ++column) {
      const double coverage =
          image.coverage[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.data_width) +
                         static_cast<std::size_t>(column)];
      total += coverage;
      // The pixel's centre, in display-window pixels.
      x += coverage * (image.data_x + column + 0.5);
      y += coverage * (image.data_y + row + 0.5);
    }
  }
  if (!(total > 0)) return std::nullopt;
  return glm::dvec2{x / total, y / total};
}

std::vector<ObjectSpeed> measure_frame_mattes(const std::vector<MatteFrame>& frames,
                                              const std::vector<std::string>& objects, double fps) {
  if (frames.empty()) throw base::InputError("no frames to measure");
  if (objects.empty()) throw base::InputError("--from-frames: name the object to measure (--object NAME)");
  if (!(fps >= scene::scene_limits::min_fps && fps <= scene::scene_limits::max_fps)) {
    throw base::InputError(fmt::format("--fps {}: expected a frame rate from {} to {}", fps,
                                       scene::scene_limits::min_fps, scene::scene_limits::max_fps));
  }
  std::vector<int> numbers;
  std::vector<std::vector<glm::dvec2>> centroids(objects.size());
  int width = 0, height = 0;
  for (const MatteFrame& frame : frames) {
    const std::vector<CoverageImage> mattes = read_object_coverage(frame.path, objects);
    if (numbers.empty()) {
      width = mattes.front().width;
      height = mattes.front().height;
    } else if (mattes.front().width != width || mattes.front().height != height) {
      throw base::InputError(fmt::format("{}: frame {} is {}x{}, frame {} {}x{}: expected frames of one size",
                                         frame.path, frame.frame, mattes.front().width, mattes.front().height,
                                         frames.front().frame, width, height));
    }
    for (std::size_t o = 0; o < objects.size(); ++o) {
      const std::optional<glm::dvec2> centroid = coverage_centroid(mattes[o]);
      if (!centroid) {
        throw base::InputError(
            fmt::format("{}: frame {}: \"{}\" covers no pixel (off screen or hidden): no centre "
                        "to measure; leave the frame out with --frames",
                        frame.path, frame.frame, objects[o]));
      }
      centroids[o].push_back(*centroid);
    }
    numbers.push_back(frame.frame);
  }
  std::vector<ObjectSpeed> result;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    std::vector<glm::dvec3> positions;
    for (const glm::dvec2& centroid : centroids[o]) positions.emplace_back(centroid, 0.0);
    ObjectSpeed speed = measure_positions(numbers, positions, fps, objects[o]);
    speed.timing = from_frames_timing;
    for (std::size_t k = 0; k < speed.samples.size(); ++k) speed.samples[k].screen = centroids[o][k];
    complete_steps(speed);  // again, now with the screen positions: their steps are the steps measured
    result.push_back(std::move(speed));
  }
  return result;
}

FramesSpeed measure_frames_speed(const std::string& pattern, const std::string& frame_list,
                                 const std::vector<std::string>& objects, std::optional<double> fps) {
  const std::vector<image::SequenceFrame> frames = image::list_sequence(pattern, frame_list);
  FramesSpeed result;
  result.fps_recorded = fps.has_value();
  if (!fps) {
    try {
      if (const auto recorded = image::read_frame_rate(frames.front().path)) fps = recorded->fps();
    } catch (const std::runtime_error&) {  // unreadable: measure_frame_mattes() names the file's fault
    }
    result.fps_recorded = fps.has_value();
  }
  result.fps = fps.value_or(image::FrameRate{}.fps());
  result.objects = measure_frame_mattes(frames, objects, result.fps);
  return result;
}

}  // namespace pace::measure
