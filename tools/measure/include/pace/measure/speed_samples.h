#pragma once
// How evenly objects travel along their paths: per frame where each path object is (on its path,
// in the world and on screen) and how far it moves to the next frame, plus a summary of how
// uneven those steps are. Pure measurement of a loaded scene; speed_report.h formats it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pace/anim/distance_timing.h"
#include "pace/scene/scene.h"

namespace pace::measure {

struct SpeedSample {
  int frame = 0;
  double time = 0;                     // seconds since the scene's first frame (frame_start)
  double u = 0;                        // path parameter
  double s = 0;                        // arc length from the path's start, scene units
  glm::dvec3 position{0};              // world position of the object's pivot
  double step = 0;                     // distance travelled to the next listed frame, scene units (0 on the last)
  double speed = 0;                    // step / frames to the next listed frame: scene units per frame; on the
                                       // last frame that of the step into it (0 for a single frame)
  std::optional<glm::dvec2> screen;    // pixels through the scene camera; none when behind it
  double screen_step = 0;              // pixels moved on screen to the next listed frame (0 on the last or unknown)
  std::optional<glm::dvec4> rotation;  // glTF nodes: world rotation, unit quaternion [x, y, z, w], w >= 0
  std::vector<double> weights;         // glTF nodes with morph targets: the weights at this frame
};

struct SpeedSummary {
  double mean_step = 0;        // mean speed over the steps, scene units per frame
  double cv = 0;               // coefficient of variation of the steps' speeds (population std / mean)
  double max_deviation = 0;    // largest |speed − mean| / mean
  int max_deviation_from = 0;  // the step where it happens: from this frame ...
  int max_deviation_to = 0;    // ... to this one
  bool still = false;          // the path is too short to measure (still_objects.h): cv and deviations 0
};

struct ObjectSpeed {
  std::string name;
  std::size_t object = 0;   // index into Scene::objects
  std::string timing;       // the timing kind measured: anim::distance_timing_kind_names
  bool has_parent = false;  // steps are then world distances, not arc length differences
  double length = 0;        // path length, scene units
  glm::dvec3 color{0.8};    // linear RGB albedo at the first frame
  std::vector<SpeedSample> samples;
  SpeedSummary summary;
};

// The timing names `pace speed --compare-timing` takes, as one line: every kind of
// anim::distance_timing_kind_names but "distance-time" (which needs knots).
std::string comparable_timing_names();

// A path object's timing replaced by `mode` over the scene's frame range: "parametric",
// "constant-speed", "sine" or "constant-acceleration" (its default fractions: a quarter each way).
// Throws base::InputError naming the mode when it is unknown.
anim::DistanceTiming timing_for_mode(const std::string& mode, const scene::Scene& scene);

// The objects pace speed measures, in scene order: those whose position follows a path and the
// glTF nodes an animation moves (SceneObject::animated); `names` (when not empty) picks among them.
// Throws base::InputError naming an object that does not exist or does not move so, or when
// the scene has no such object at all.
std::vector<std::size_t> measured_objects(const scene::Scene& scene, const std::vector<std::string>& names);

// Measures object `index` (which must follow a path, or be an animated glTF node: then see
// node_speed.h) at `frames` (ascending, at least one).
// With `timing` set, the object's path is measured under that timing instead of its own.
// Objects without a parent step by differences of s; children by world distance between
// successive positions, as their parents move them too.
ObjectSpeed measure_object_speed(const scene::Scene& scene, std::size_t index, const std::vector<int>& frames,
                                 const std::optional<anim::DistanceTiming>& timing = std::nullopt);

// What `pace speed` measures, and `pace review` graphs: every moving object of the scene that it
// measures (those named in `names`, when not empty) at `frames`, still ones marked so
// (still_objects.h). Throws like measured_objects().
std::vector<ObjectSpeed> measure_speeds(const scene::Scene& scene, const std::vector<int>& frames,
                                        const std::vector<std::string>& names = {});

// Mean, coefficient of variation and largest relative deviation of `samples`' speeds, over every
// sample but the last (whose speed repeats the step into it). All zero for fewer than two samples or no motion.
SpeedSummary summarize_steps(const std::vector<SpeedSample>& samples) noexcept;

}  // namespace pace::measure
