#include "pace/pictures/strobe_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/scene/scene_evaluator.h"
#include "pace/trace/renderer.h"
#include "pace/world/camera.h"

namespace pace::pictures {
namespace {

constexpr int path_subsamples = 8;      // path polyline points per frame
constexpr double tick_half_length = 6;  // pixels

// The path on screen, sampled between the frames of `object` (world positions through `camera`).
std::vector<glm::dvec2> path_on_screen(const scene::Scene& scene, const measure::ObjectSpeed& object,
                                       const world::Camera& camera) {
  std::vector<glm::dvec2> points;
  const glm::dvec3 pivot = scene.objects[object.object].pivot;
  const int first = object.samples.front().frame, last = object.samples.back().frame;
  const int count = std::max(1, (last - first) * path_subsamples);
  for (int i = 0; i <= count; ++i) {
    const double t = first + (last - first) * static_cast<double>(i) / count;
    const glm::dmat4 world = scene::world_transforms(scene, t)[object.object];
    if (const auto p = camera.project(glm::dvec3(world * glm::dvec4(pivot, 1.0)))) points.push_back(*p);
  }
  return points;
}

}  // namespace

std::vector<int> strobed_frames(const std::vector<int>& frames, int every) {
  if (every < 1) throw std::invalid_argument(fmt::format("--strobe-every {}: expected 1 or more", every));
  std::vector<int> result;
  for (std::size_t k = 0; k < frames.size(); k += static_cast<std::size_t>(every)) result.push_back(frames[k]);
  return result;
}

Canvas render_strobe(const scene::Scene& scene, const std::vector<measure::ObjectSpeed>& objects, int every) {
  if (objects.empty() || objects.front().samples.empty()) throw std::invalid_argument("strobe: nothing to draw");
  const std::vector<measure::SpeedSample>& ticks = objects.front().samples;
  std::vector<int> frames;
  for (const measure::SpeedSample& sample : ticks) frames.push_back(sample.frame);
  const std::vector<int> exposures = strobed_frames(frames, every);

  scene::ScenePrototypes prototypes = scene::build_prototypes(scene);
  const double first = frames.front();
  std::vector<std::size_t> instance_objects;
  world::FrameDescription description = scene::describe_frame(scene, prototypes, first, 0, &instance_objects);
  // Strobed objects, and whatever hangs from them, leave the base frame and come back once per
  // exposure (parents come before children in the evaluation order).
  std::vector<bool> strobed(scene.objects.size(), false);
  for (const measure::ObjectSpeed& object : objects) strobed[object.object] = true;
  for (const std::size_t i : scene.evaluation_order)
    if (const auto parent = scene.objects[i].parent) strobed[i] = strobed[i] || strobed[*parent];
  // Deforming meshes (skins, morphs) stay as they are at the first frame.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) strobed[i] = strobed[i] && !scene::deforms(scene.objects[i]);
  std::vector<world::Instance> instances;
  for (std::size_t i = 0; i < description.instances.size(); ++i)
    if (!strobed[instance_objects[i]]) instances.push_back(description.instances[i]);
  for (const int frame : exposures) {
    const std::vector<glm::dmat4> world = scene::world_transforms(scene, frame);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      if (!strobed[i] || prototypes.object_prototype[i] == scene::ScenePrototypes::no_prototype) continue;
      const scene::SceneObject& scene_object = scene.objects[i];
      world::Instance instance;
      instance.prototype = prototypes.object_prototype[i];
      instance.transform_open = instance.transform_close = world[i];
      instance.color = scene_object.color.evaluate(scene::timing_parameter(scene, scene_object.color.timing, frame));
      instances.push_back(instance);
    }
  }
  description.instances = std::move(instances);

  trace::RenderSettings settings;
  settings.width = scene.image.width;
  settings.height = scene.image.height;
  settings.samples = scene.image.samples;
  trace::Renderer renderer(std::move(prototypes.prototypes), settings);
  Canvas canvas = Canvas::from_linear(renderer.render(description));

  const world::Camera camera(description.camera, scene.image.width, scene.image.height);
  for (const measure::ObjectSpeed& object : objects) {
    // A light line on a dark edge reads on dark and light backgrounds alike.
    const std::vector<glm::dvec2> path = path_on_screen(scene, object, camera);
    canvas.polyline(path, glm::vec3(0.1f), 3);
    canvas.polyline(path, glm::vec3(0.92f), 1);
    const std::vector<measure::SpeedSample>& samples = object.samples;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto here = camera.project(samples[k].position);
      if (!here) continue;
      // Across the path's direction on screen, from the neighbouring frames.
      const auto before = camera.project(samples[k == 0 ? 0 : k - 1].position);
      const auto after = camera.project(samples[std::min(k + 1, samples.size() - 1)].position);
      glm::dvec2 along = (after && before) ? *after - *before : glm::dvec2(1, 0);
      if (!(glm::length(along) > 1e-9)) along = {1, 0};
      const glm::dvec2 across = glm::normalize(glm::dvec2(-along.y, along.x)) * tick_half_length;
      canvas.line(*here - across, *here + across, relative_speed_color(samples[k].speed, object.summary.mean_step), 2);
    }
  }
  // Key of the tick colours, bottom left.
  const int kx = 10, ky = canvas.height() - 34, kw = 150;
  canvas.fill_rect(kx - 6, ky - 20, kx + kw + 66, ky + 28, glm::vec3(0.08f));
  for (int i = 0; i < kw; ++i)
    canvas.fill_rect(kx + i, ky, kx + i + 1, ky + 8, speed_ramp(static_cast<double>(i) / (kw - 1)));
  canvas.text(kx, ky + 22, "-50%", 12, glm::vec3(1), TextAlign::left);
  canvas.text(kx + kw / 2, ky + 22, "mean speed", 12, glm::vec3(1), TextAlign::centre);
  canvas.text(kx + kw, ky + 22, "+50%", 12, glm::vec3(1), TextAlign::right);
  canvas.text(kx, ky - 6, fmt::format("every {} frames, ticks every frame", every), 12, glm::vec3(1));
  return canvas;
}

}  // namespace pace::pictures
