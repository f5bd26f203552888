// Baked motion: the keys pace writes reproduce pace's own motion. At frame times every object's
// world matrix (composed here from the file's nodes, hierarchy and pivots) is pace's; between
// frames each channel — evaluated here by the glTF specification's Hermite, not the writer's code —
// stays within the Hermite interpolation bound M h²/4 of pace's own channel (M: the largest second
// derivative on the interval, estimated here from pace's values); and each in-/out-tangent is the
// one-sided difference quotient of pace's channel.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>

#include <fmt/core.h>
#include <glm/gtc/quaternion.hpp>

#include "export_test_scenes.h"
#include "gltf_reading.h"
#include "pace/export/gltf_export.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"

using namespace pace;
using pace::test::ChannelKeys;

namespace {

// The look-at basis by hand: columns right, up, −forward (glTF cameras look down −Z).
glm::dmat3 camera_basis(const world::CameraPose& pose) {
  const glm::dvec3 forward = glm::normalize(pose.look_at - pose.position);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, pose.up));
  return {right, glm::cross(right, forward), -forward};
}

double largest_difference(const glm::dmat4& a, const glm::dmat4& b) {
  double worst = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

double largest_component(glm::dvec4 v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), std::abs(v.w)});
}

// pace's own value of what a channel animates, at t in frames.
using Channel = std::function<glm::dvec4(double t)>;

glm::dvec4 quaternion4(const glm::dmat3& r) {
  const glm::dquat q = glm::quat_cast(r);
  return {q.x, q.y, q.z, q.w};
}

Channel pace_channel(const scene::Scene& scene, const std::string& node, const std::string& path) {
  if (node == "camera") {
    if (path == "translation")
      return [&scene](double t) { return glm::dvec4(scene::camera_pose(scene, t).position, 0); };
    return [&scene](double t) { return quaternion4(camera_basis(scene::camera_pose(scene, t))); };
  }
  for (const scene::SceneObject& object : scene.objects) {
    if (object.name != node) continue;
    if (path == "translation")
      return [&scene, &object](double t) { return glm::dvec4(scene::evaluate_point(scene, object.position, t), 0); };
    if (path == "scale")
      return [&scene, &object](double t) {
        return glm::dvec4(object.scale.evaluate(scene::timing_parameter(scene, object.scale.timing, t)), 0);
      };
    return [&scene, &object](double t) {
      const anim::RotationChannel& rotation = *object.rotation;
      return quaternion4(anim::evaluate(rotation, scene::timing_parameter(scene, anim::timing_of(rotation), t)));
    };
  }
  throw std::runtime_error("no object " + node);
}

// q and −q are one rotation: pace's quaternion on the file's side.
glm::dvec4 aligned(glm::dvec4 pace_value, glm::dvec4 file_value, int width) {
  return width == 4 && glm::dot(pace_value, file_value) < 0.0 ? -pace_value : pace_value;
}

// max |f''| on [a, b] from second differences of 16 steps inside it.
double second_derivative_bound(const Channel& f, double a, double b, glm::dvec4 side_of, int width) {
  const double step = (b - a) / 16.0;
  double worst = 0.0;
  for (int i = 1; i < 16; ++i) {
    const double x = a + i * step;
    const glm::dvec4 d = aligned(f(x + step), side_of, width) - 2.0 * aligned(f(x), side_of, width) +
                         aligned(f(x - step), side_of, width);
    worst = std::max(worst, largest_component(d) / (step * step));
  }
  return worst;
}

struct Exported {
  scene::Scene scene;
  tinygltf::Model model;
};

Exported export_scene(scene::Scene scene, exporter::GltfContainer container) {
  const exporter::GltfExport exported = exporter::export_gltf(scene, container);
  return {std::move(scene), test::read_gltf(exported.bytes)};
}

void check_world_matrices_at_frames(const Exported& e) {
  const scene::Scene& scene = e.scene;
  for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) {
    const std::vector<glm::dmat4> world = scene::world_transforms(scene, frame);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const glm::dmat4 file =
          test::node_world(e.model, test::mesh_node(e.model, scene.objects[i].name), frame / scene.fps);
      const double scale = 1.0 + largest_difference(world[i], glm::dmat4(0.0));
      INFO(scene.objects[i].name << " at frame " << frame);
      CHECK(largest_difference(file, world[i]) <= 2e-6 * scale);
    }
    const world::CameraPose pose = scene::camera_pose(scene, frame);
    const glm::dmat4 camera = test::node_world(e.model, test::node_named(e.model, "camera"), frame / scene.fps);
    glm::dmat4 expected(camera_basis(pose));
    expected[3] = glm::dvec4(pose.position, 1.0);
    INFO("camera at frame " << frame);
    CHECK(largest_difference(camera, expected) <= 2e-6 * (1.0 + glm::length(pose.position)));
  }
}

// Between frames: |file − pace| ≤ M h² / 4 (+ float storage); tangents: one-sided differences.
void check_channels_between_frames(const Exported& e) {
  const scene::Scene& scene = e.scene;
  const double fps = scene.fps;
  for (const tinygltf::Animation& animation : e.model.animations) {
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      const std::string& node = e.model.nodes[static_cast<std::size_t>(channel.target_node)].name;
      const ChannelKeys keys = test::channel_keys(e.model, animation, channel);
      const Channel pace_value = pace_channel(scene, node, channel.target_path);
      REQUIRE(keys.times.size() == static_cast<std::size_t>(scene.frame_end - scene.frame_start + 1));
      for (std::size_t k = 0; k < keys.times.size(); ++k) {
        const double t = scene.frame_start + static_cast<double>(k);
        INFO(node << " " << channel.target_path << " " << keys.interpolation << " at frame " << t);
        // Frame n at the largest float at or below n / fps (key_track.h's one rule, export's and retime's).
        CHECK(test::float_at_or_below(keys.times[k], t / fps));
        const glm::dvec4 value = aligned(pace_value(t), keys.value[k], keys.width);
        const double floor = 2e-6 * (1.0 + largest_component(value));  // float storage
        CHECK(largest_component(keys.value[k] - value) <= floor);
        if (k + 1 == keys.times.size()) continue;
        const double bound = second_derivative_bound(pace_value, t, t + 1.0, keys.value[k], keys.width);
        for (const double fraction : {0.25, 0.5, 0.75}) {
          const glm::dvec4 file = test::sample_channel(keys, (t + fraction) / fps);
          const glm::dvec4 expected = aligned(pace_value(t + fraction), file, keys.width);
          // STEP holds exactly; a cubic within M h²/4 (h = 1 frame), twice that once normalised.
          const double allowed =
              keys.interpolation == "STEP" ? floor : (keys.width == 4 ? 2.0 : 1.0) * bound / 4.0 + floor;
          INFO("at +" << fraction << ": second-derivative bound " << bound);
          CHECK(largest_component(file - expected) <= allowed);
        }
        if (keys.interpolation != "CUBICSPLINE") continue;
        // Tangents per second against one-sided difference quotients over δ = 1e-4 frames.
        const double delta = 1e-4;
        const glm::dvec4 here = aligned(pace_value(t), keys.value[k], keys.width);
        const glm::dvec4 ahead = aligned(pace_value(t + delta), keys.value[k], keys.width);
        const double slack = fps * (delta * bound + 1e-9 * (1.0 + largest_component(here)) / delta);
        CHECK(largest_component(keys.out[k] - (ahead - here) / delta * fps) <=
              slack + 1e-6 * largest_component(keys.out[k]));
        if (k == 0) continue;
        const glm::dvec4 behind = aligned(pace_value(t - delta), keys.value[k], keys.width);
        const double bound_before = second_derivative_bound(pace_value, t - 1.0, t, keys.value[k], keys.width);
        const double slack_before = fps * (delta * bound_before + 1e-9 * (1.0 + largest_component(here)) / delta);
        CHECK(largest_component(keys.in[k] - (here - behind) / delta * fps) <=
              slack_before + 1e-6 * largest_component(keys.in[k]));
      }
    }
  }
}

}  // namespace

TEST_CASE("every kind of motion, baked, reproduces pace's world matrices at every frame", "[export]") {
  for (const auto container : {exporter::GltfContainer::binary, exporter::GltfContainer::text}) {
    const Exported e = export_scene(test::export_test_scene("features.json"), container);
    check_world_matrices_at_frames(e);
  }
}

TEST_CASE("every kind of motion, baked, stays with pace's motion between frames", "[export]") {
  const Exported e = export_scene(test::export_test_scene("features.json"), exporter::GltfContainer::binary);
  // Every animated property has its channel, and the step channel is STEP.
  CHECK(e.model.animations.size() == 1);
  CHECK(e.model.animations[0].channels.size() == 9);
  for (const tinygltf::AnimationChannel& channel : e.model.animations[0].channels) {
    const std::string& node = e.model.nodes[static_cast<std::size_t>(channel.target_node)].name;
    const std::string& interpolation =
        e.model.animations[0].samplers[static_cast<std::size_t>(channel.sampler)].interpolation;
    CHECK(interpolation == (node == "blinker" ? "STEP" : "CUBICSPLINE"));
  }
  check_channels_between_frames(e);
}

TEST_CASE("the shipped scenes, baked, reproduce pace's motion", "[export]") {
  for (const char* name : {"preview", "mesh_turntable", "ease_in_out", "ball_parametric_top"}) {
    INFO(name);
    const Exported e = export_scene(scene::load_scene(fmt::format("{}/scenes/{}.json", PACE_SOURCE_DIR, name)),
                                    exporter::GltfContainer::binary);
    check_world_matrices_at_frames(e);
    check_channels_between_frames(e);
  }
}
