#pragma once
// Speed measured from pixels: per frame the coverage-weighted screen centroid of an object's
// Cryptomatte matte (cryptomatte_coverage.h), then the steps between frames and their summary
// through the one step loop of pace_measure — the report of `pace speed`, from what was rendered,
// whoever rendered it. `pace speed --from-frames` measures through it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "pace/image/sequence_frames.h"
#include "pace/measure/cryptomatte_coverage.h"
#include "pace/measure/speed_samples.h"

namespace pace::measure {

// The timing an ObjectSpeed measured from frames names: its steps, speed, s and length are
// pixels on screen.
inline constexpr std::string_view from_frames_timing = "from-frames";

using MatteFrame = image::SequenceFrame;

// The coverage-weighted centroid of `image` in display-window pixels, x right, y down, pixel (i, j)
// spanning [i, i + 1] × [j, j + 1] (world::Camera::project's convention, so `pace speed`'s screen);
// none when the object covers nothing.
[[nodiscard]] std::optional<glm::dvec2> coverage_centroid(const CoverageImage& image) noexcept;

// Each of `objects` measured over `frames` (strictly increasing, at least one): per frame its
// centroid as screen (and as position, {x, y, 0}: the report's world columns then hold pixels too),
// steps, speed and length in pixels, the summary's cv that of the screen steps; fps gives each
// frame's time. Throws base::InputError naming the file (and frame) for what
// read_object_coverage() refuses, for frames of different sizes, and for a frame where an object
// covers no pixel (its position there is unknown: no step to or from it could be measured).
std::vector<ObjectSpeed> measure_frame_mattes(const std::vector<MatteFrame>& frames,
                                              const std::vector<std::string>& objects, double fps);

// What `pace speed --from-frames` and the module's pace.speed_from_frames report.
struct FramesSpeed {
  std::vector<ObjectSpeed> objects;
  double fps = 0;             // the frame rate the times use
  bool fps_recorded = false;  // false: neither given nor recorded by the first frame (FramesPerSecond): 24
};

// The frames of `pattern` (image::list_sequence: `frame_list`'s, else every frame on disk) measured
// by measure_frame_mattes() at `fps`, else at the first frame's FramesPerSecond, else at 24.
// Throws base::InputError as those do.
FramesSpeed measure_frames_speed(const std::string& pattern, const std::string& frame_list,
                                 const std::vector<std::string>& objects, std::optional<double> fps);

}  // namespace pace::measure
