#include "pace/measure/speed_samples.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/measure/node_speed.h"
#include "pace/measure/still_objects.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/camera.h"
#include "speed_steps.h"

namespace pace::measure {
namespace {

const anim::PositionMotion* path_motion(const scene::SceneObject& object) noexcept {
  return std::get_if<anim::PositionMotion>(&object.position);
}

anim::FrameInterval scene_interval(const scene::Scene& scene) {
  return {static_cast<double>(scene.frame_start), static_cast<double>(scene.frame_end)};
}

}  // namespace

std::string comparable_timing_names() {
  std::string names;
  for (const std::string_view name : anim::distance_timing_kind_names)
    if (name != anim::distance_timing_kind_name(anim::DistanceTimingKind::distance_curve))
      names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

anim::DistanceTiming timing_for_mode(const std::string& mode, const scene::Scene& scene) {
  const anim::FrameInterval frames = scene_interval(scene);
  using Kind = anim::DistanceTimingKind;
  switch (anim::distance_timing_kind_from_name(mode).value_or(Kind::distance_curve)) {
    case Kind::parametric: return anim::DistanceTiming::parametric(frames);
    case Kind::constant_speed: return anim::DistanceTiming::constant_speed(frames);
    case Kind::sine_ease: return anim::DistanceTiming::sine_ease(frames);
    case Kind::acceleration_ease: return anim::DistanceTiming::acceleration_ease(frames);
    case Kind::distance_curve: break;  // needs knots: not a mode
  }
  throw base::InputError(
      fmt::format("--compare-timing \"{}\": unknown timing (expected one of {})", mode, comparable_timing_names()));
}

std::vector<std::size_t> measured_objects(const scene::Scene& scene, const std::vector<std::string>& names) {
  const auto moves = [&](std::size_t i) { return path_motion(scene.objects[i]) || scene.objects[i].animated; };
  std::vector<std::size_t> result;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (moves(i)) result.push_back(i);
  if (result.empty()) {
    throw base::InputError(fmt::format("{}: no object follows a path or is animated", scene.file));
  }
  if (names.empty()) return result;
  std::vector<std::size_t> picked;
  for (const std::string& name : names) {
    const auto found = std::find_if(scene.objects.begin(), scene.objects.end(),
                                    [&](const scene::SceneObject& object) { return object.name == name; });
    if (found == scene.objects.end())
      throw base::InputError(fmt::format("{}: --object \"{}\": no object of that name", scene.file, name));
    const auto index = static_cast<std::size_t>(found - scene.objects.begin());
    if (!moves(index)) {
      throw base::InputError(
          fmt::format("{}: --object \"{}\": it neither follows a path nor is animated", scene.file, name));
    }
    if (std::find(picked.begin(), picked.end(), index) == picked.end()) picked.push_back(index);
  }
  return picked;
}

ObjectSpeed measure_object_speed(const scene::Scene& scene, std::size_t index, const std::vector<int>& frames,
                                 const std::optional<anim::DistanceTiming>& timing) {
  if (index < scene.objects.size() && !path_motion(scene.objects[index]) && scene.objects[index].animated) {
    if (timing) {
      throw base::InputError(
          fmt::format("--compare-timing: \"{}\" is moved by its animation, not by a path", scene.objects[index].name));
    }
    return measure_node_speed(scene, index, frames);
  }
  if (index >= scene.objects.size() || !path_motion(scene.objects[index]))
    throw std::invalid_argument(fmt::format("object {} does not follow a path", index));
  if (frames.empty()) throw std::invalid_argument("no frames to measure");

  // A retimed copy keeps the original scene untouched; the arc-length table is shared by value.
  std::optional<scene::Scene> retimed;
  if (timing) {
    retimed = scene;
    std::get<anim::PositionMotion>(retimed->objects[index].position).set_timing(*timing);
  }
  const scene::Scene& measured = retimed ? *retimed : scene;
  const scene::SceneObject& object = measured.objects[index];
  const anim::PositionMotion& motion = *path_motion(object);

  ObjectSpeed result;
  result.name = object.name;
  result.object = index;
  result.timing = anim::distance_timing_kind_name(motion.timing().kind());
  result.has_parent = object.parent.has_value();
  result.length = motion.length();
  const auto color_at = [&](double t) {
    return object.color.evaluate(scene::timing_parameter(measured, object.color.timing, t));
  };
  result.color = color_at(frames.front());

  result.samples.reserve(frames.size());
  for (const int frame : frames) {
    const double t = frame;
    SpeedSample sample;
    sample.frame = frame;
    sample.time = (t - measured.frame_start) / measured.fps;
    sample.u = motion.u_at_time(t);
    sample.s = motion.s_at_time(t);
    const glm::dmat4 world = scene::world_transforms(measured, t)[index];
    sample.position = glm::dvec3(world * glm::dvec4(object.pivot, 1.0));
    const world::Camera camera(scene::camera_pose(measured, t), measured.image.width, measured.image.height);
    sample.screen = camera.project(sample.position);
    result.samples.push_back(sample);
  }
  complete_steps(result);
  return result;
}

std::vector<ObjectSpeed> measure_speeds(const scene::Scene& scene, const std::vector<int>& frames,
                                        const std::vector<std::string>& names) {
  std::vector<ObjectSpeed> measured;
  for (const std::size_t index : measured_objects(scene, names))
    measured.push_back(measure_object_speed(scene, index, frames));
  mark_still_objects(measured, scene_extent(scene, frames));
  return measured;
}

void complete_steps(ObjectSpeed& result) noexcept {
  for (std::size_t k = 0; k + 1 < result.samples.size(); ++k) {
    SpeedSample& here = result.samples[k];
    const SpeedSample& next = result.samples[k + 1];
    here.step = result.has_parent ? glm::distance(next.position, here.position) : next.s - here.s;
    here.speed = here.step / static_cast<double>(next.frame - here.frame);
    if (here.screen && next.screen) here.screen_step = glm::distance(*next.screen, *here.screen);
  }
  // The last frame has no step of its own: its speed is that of the step into it.
  if (result.samples.size() > 1) result.samples.back().speed = result.samples[result.samples.size() - 2].speed;
  result.summary = summarize_steps(result.samples);
}

SpeedSummary summarize_steps(const std::vector<SpeedSample>& samples) noexcept {
  SpeedSummary summary;
  if (samples.size() < 2) return summary;
  const std::size_t steps = samples.size() - 1;
  double sum = 0;
  for (std::size_t k = 0; k < steps; ++k) sum += samples[k].speed;
  const double mean = sum / static_cast<double>(steps);
  summary.mean_step = mean;
  summary.max_deviation_from = samples[0].frame;
  summary.max_deviation_to = samples[1].frame;
  if (!(std::abs(mean) > 0)) return summary;
  double squares = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const double deviation = samples[k].speed - mean;
    squares += deviation * deviation;
    const double relative = std::abs(deviation) / std::abs(mean);
    if (relative > summary.max_deviation) {
      summary.max_deviation = relative;
      summary.max_deviation_from = samples[k].frame;
      summary.max_deviation_to = samples[k + 1].frame;
    }
  }
  summary.cv = std::sqrt(squares / static_cast<double>(steps)) / std::abs(mean);
  return summary;
}

}  // namespace pace::measure
