// Every limit of a scene file is defined once (pace/scene/scene_limits.h, pace/world/render_limits.h):
// docs/scene-format.md's "## Limits" table states exactly those values, and the loader accepts a
// scene at each limit and rejects it just beyond; what a scene leaves out takes the documented defaults.
#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <variant>

#include <fmt/core.h>

#include "documented_limits.h"
#include "pace/scene/scene_error.h"
#include "pace/scene/scene_limits.h"
#include "pace/scene/scene_loader.h"
#include "pace/world/render_limits.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;
namespace limits = pace::scene::scene_limits;

namespace {

// A valid scene with `top` spliced into the top level and `object` as its only object's extra keys.
std::string scene_text(const std::string& top, const std::string& object = "") {
  return fmt::format(R"({{{}"camera": {{"projection": "perspective", "position": [0, 2, 6], "look_at": [0, 0, 0]}},
    "objects": [{{"name": "a", "shape": "sphere"{}}}]}})",
                     top.empty() ? "" : top + ", ", object.empty() ? "" : ", " + object);
}

bool loads(const std::string& text) {
  try {
    parse_scene(text, "limits.json");
    return true;
  } catch (const SceneError& e) {
    UNSCOPED_INFO(e.what());
    return false;
  }
}

// A path with a given arc-length setting.
std::string arc_length(const std::string& setting) {
  return fmt::format(R"("position": {{"path": {{"type": "catmull-rom", "points": [[0, 0, 0], [1, 0, 0]]}},
      "arc_length": {{{}}}}})",
                     setting);
}

// `count` objects, each the parent of the next: the last has count - 1 levels above it.
std::string parent_chain(int count) {
  std::string objects;
  for (int i = 0; i < count; ++i) {
    objects += fmt::format(R"({}{{"name": "o{}", "shape": "sphere"{}}})", i == 0 ? "" : ", ", i,
                           i == 0 ? "" : fmt::format(R"(, "parent": "o{}")", i - 1));
  }
  return R"({"camera": {"projection": "perspective", "position": [0, 2, 6], "look_at": [0, 0, 0]}, "objects": [)" +
         objects + "]}";
}

}  // namespace

TEST_CASE("docs/scene-format.md's limits are the code's", "[scene][limits][docs]") {
  const std::map<std::string, double> code = {
      {"max_number_magnitude", limits::max_number_magnitude},
      {"min_number_magnitude", limits::min_number_magnitude},
      {"min_knot_spacing", limits::min_knot_spacing},
      {"min_fps", limits::min_fps},
      {"max_fps", limits::max_fps},
      {"max_frame_number", limits::max_frame_number},
      {"max_image_side", max_image_side},
      {"max_samples", max_samples},
      {"max_shutter", max_shutter},
      {"max_fov_y_degrees", limits::max_fov_y_degrees},
      {"max_hierarchy_depth", limits::max_hierarchy_depth},
      {"max_nesting_depth", limits::max_nesting_depth},
      {"max_scene_bytes", static_cast<double>(limits::max_scene_bytes)},
      {"min_arc_length_tolerance", limits::min_arc_length_tolerance},
      {"max_arc_length_tolerance", limits::max_arc_length_tolerance},
      {"max_chords_per_segment", limits::max_chords_per_segment},
  };
  CHECK(pace::test::documented_limits(PACE_SOURCE_DIR "/docs/scene-format.md") == code);
}

TEST_CASE("the loader accepts each limit and rejects what lies beyond it", "[scene][limits]") {
  const double big = limits::max_number_magnitude, small = limits::min_number_magnitude;
  CHECK(loads(scene_text(fmt::format(R"("background": [{}, {}, 0])", big, small))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("background": [{}, 0, 0])", big * 1.01))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("background": [{}, 0, 0])", small * 0.99))));

  CHECK(loads(scene_text(fmt::format(R"("fps": {})", limits::min_fps))));
  CHECK(loads(scene_text(fmt::format(R"("fps": {})", limits::max_fps))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("fps": {})", limits::min_fps * 0.99))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("fps": {})", limits::max_fps * 1.01))));

  const int frame = limits::max_frame_number;
  CHECK(loads(scene_text(fmt::format(R"("frames": {{"start": {}, "end": {}}})", -frame, frame))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("frames": {{"start": {}, "end": {}}})", -frame - 1, 1))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("frames": {{"start": 1, "end": {}}})", frame + 1))));

  CHECK(loads(
      scene_text(fmt::format(R"("image": {{"width": {}, "height": 1, "samples": {}}})", max_image_side, max_samples))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("image": {{"height": {}}})", max_image_side + 1))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("image": {{"samples": {}}})", max_samples + 1))));
  CHECK(loads(scene_text(fmt::format(R"("shutter": {})", max_shutter))));
  CHECK_FALSE(loads(scene_text(fmt::format(R"("shutter": {})", max_shutter * 1.01))));

  const auto camera_fov = [](double fov) {
    return fmt::format(R"({{"camera": {{"projection": "perspective", "position": [0, 2, 6], "look_at": [0, 0, 0],
      "fov_y": {}}}, "objects": []}})",
                       fov);
  };
  CHECK(loads(camera_fov(limits::max_fov_y_degrees - 0.5)));
  CHECK_FALSE(loads(camera_fov(limits::max_fov_y_degrees)));

  // Knot times min_knot_spacing apart load; closer ones do not (0 and 1e-6, 0 and 0.99e-6).
  const auto knots = [](double second) {
    return fmt::format(
        R"("rotation": {{"type": "hinge", "axis": [0, 1, 0], "angle": {{"knots": [[0, 0], [{}, 90]]}}}})", second);
  };
  CHECK(loads(scene_text("", knots(limits::min_knot_spacing))));
  CHECK_FALSE(loads(scene_text("", knots(0.99 * limits::min_knot_spacing))));

  CHECK(loads(scene_text("", arc_length(fmt::format(R"("tolerance": {})", limits::min_arc_length_tolerance)))));
  CHECK(loads(scene_text("", arc_length(fmt::format(R"("tolerance": {})", limits::max_arc_length_tolerance)))));
  CHECK_FALSE(
      loads(scene_text("", arc_length(fmt::format(R"("tolerance": {})", limits::max_arc_length_tolerance * 1.01)))));
  CHECK(loads(
      scene_text("", arc_length(fmt::format(R"("method": "chords", "chords": {})", limits::max_chords_per_segment)))));
  CHECK_FALSE(loads(scene_text("", arc_length(fmt::format(R"("chords": {})", limits::max_chords_per_segment + 1)))));

  CHECK(loads(parent_chain(limits::max_hierarchy_depth + 1)));
  CHECK_FALSE(loads(parent_chain(limits::max_hierarchy_depth + 2)));

  const std::string nested_ok = std::string(static_cast<std::size_t>(limits::max_nesting_depth - 1), '[') +
                                std::string(static_cast<std::size_t>(limits::max_nesting_depth - 1), ']');
  const std::string nested_deep = "[" + nested_ok + "]";
  // The nesting check runs before parsing: the object {"x": value} nested to the limit passes it
  // (and then fails as an unknown key), one level deeper fails there.
  const auto nesting_error = [](const std::string& value) {
    try {
      parse_scene(R"({"x": )" + value + "}", "nest.json");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(nesting_error(nested_ok), !Catch::Contains("nesting deeper"));
  CHECK_THAT(nesting_error(nested_deep),
             Catch::Contains(fmt::format("nesting deeper than {} levels", limits::max_nesting_depth)));
}

TEST_CASE("what a scene leaves out takes the defaults docs/scene-format.md gives", "[scene][docs]") {
  // The "default" columns of docs/scene-format.md, typed from there.
  const Scene scene = parse_scene(R"({"camera": {"projection": "perspective", "position": [0, 2, 6],
    "look_at": [0, 0, 0]}, "objects": [{"name": "s", "shape": "sphere"}, {"name": "b", "shape": "box"},
    {"name": "p", "shape": "plane"}, {"name": "c", "shape": "cylinder"},
    {"name": "m", "shape": "sphere", "position": {"path": {"type": "catmull-rom", "points": [[0, 0, 0], [1, 0, 0]]}}}]})",
                                  "defaults.json");
  CHECK(scene.fps == 24);
  CHECK(scene.frame_start == 1);
  CHECK(scene.frame_end == 48);
  CHECK(scene.image.width == 640);
  CHECK(scene.image.height == 360);
  CHECK(scene.image.samples == 1);
  CHECK(scene.shutter == 0);
  CHECK(scene.background == glm::dvec3(0, 0, 0));
  CHECK(scene.camera.up == glm::dvec3(0, 1, 0));
  CHECK(scene.camera.fov_y_degrees == 40);
  REQUIRE(scene.lights.size() == 1);
  CHECK(scene.lights[0].type == Light::Type::ambient);
  CHECK(scene.lights[0].color == glm::dvec3(1, 1, 1));
  CHECK(scene.lights[0].intensity == 1);
  REQUIRE(scene.objects.size() == 5);
  CHECK(scene.objects[0].shape.radius == 0.5);
  CHECK(scene.objects[1].shape.box_size == glm::dvec3(1, 1, 1));
  CHECK(scene.objects[2].shape.plane_size == glm::dvec2(10, 10));
  CHECK(scene.objects[3].shape.radius == 0.5);
  CHECK(scene.objects[3].shape.height == 1);
  CHECK(scene.objects[0].color.evaluate(0) == glm::dvec3(0.8, 0.8, 0.8));
  CHECK(scene.objects[0].scale.evaluate(0) == glm::dvec3(1, 1, 1));
  CHECK(scene.objects[0].pivot == glm::dvec3(0, 0, 0));
  const auto& motion = std::get<pace::anim::PositionMotion>(scene.objects[4].position);
  CHECK(motion.timing().kind() == pace::anim::DistanceTimingKind::constant_speed);
  CHECK(motion.timing().frames().start == 1);
  CHECK(motion.timing().frames().end == 48);
  CHECK(motion.arc_length().options().method == pace::anim::ArcLengthMethod::adaptive);
  CHECK(motion.arc_length().options().relative_tolerance == 1e-9);
  CHECK(motion.arc_length().options().chords_per_segment == 50);
}
