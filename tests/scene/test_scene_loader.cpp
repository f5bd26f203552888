// Scene files: the contract scenes load as written; errors name the place and the fix.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "pace/scene/scene_error.h"
#include "pace/scene/scene_loader.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;
using Catch::Matchers::Contains;

namespace {

const std::string scenes_dir = PACE_SOURCE_DIR "/scenes/";

// A minimal valid scene with `objects` spliced in.
std::string scene_with_objects(const std::string& objects) {
  return R"({"camera": {"projection": "perspective", "position": [0, 2, 6], "look_at": [0, 0, 0]},
             "objects": [)" +
         objects + "]}";
}

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "test.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the perspective contract scene loads every key as written", "[scene]") {
  const Scene scene = load_scene(scenes_dir + "ball_constant_speed.json");
  CHECK(scene.fps == 24);
  CHECK(scene.frame_start == 1);
  CHECK(scene.frame_end == 48);
  CHECK(scene.image.width == 640);
  CHECK(scene.image.height == 360);
  CHECK(scene.image.samples == 4);
  CHECK(scene.camera.projection == CameraPose::Projection::perspective);
  CHECK(scene.camera.fov_y_degrees == 40);
  REQUIRE(scene.lights.size() == 2);
  CHECK(scene.lights[0].type == Light::Type::directional);
  CHECK(scene.lights[0].intensity == 2.5);
  CHECK(scene.lights[1].type == Light::Type::ambient);
  CHECK(scene.lights[1].color == glm::dvec3(0.08, 0.08, 0.1));
  REQUIRE(scene.objects.size() == 2);
  CHECK(scene.objects[0].shape.kind == ShapeSpec::Kind::plane);
  CHECK(scene.objects[0].shape.plane_size == glm::dvec2(20, 20));
  CHECK(scene.objects[1].shape.kind == ShapeSpec::Kind::sphere);
  CHECK(scene.objects[1].shape.radius == 0.4);
  CHECK(std::holds_alternative<pace::anim::PositionMotion>(scene.objects[1].position));
}

TEST_CASE("the orthographic contract scene loads every key as written", "[scene]") {
  const Scene scene = load_scene(scenes_dir + "ball_parametric_top.json");
  CHECK(scene.camera.projection == CameraPose::Projection::orthographic);
  CHECK(scene.camera.view_height == 12);
  CHECK(scene.camera.up == glm::dvec3(0, 0, -1));
  CHECK(scene.frame_end == 25);
  CHECK(scene.image.samples == 1);
}

TEST_CASE("every scene shipped in scenes/ loads", "[scene]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_dir)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    CHECK_NOTHROW(load_scene(entry.path().string()));
    ++count;
  }
  CHECK(count >= 4);
}

TEST_CASE("scene errors give file, line:column, JSON pointer and what was expected", "[scene][errors]") {
  // Table: scene text -> the message it must produce.
  const std::pair<std::string, std::string> cases[] = {
      {"{\"fps\": 24,}", "test.json:1:12: invalid JSON"},
      {scene_with_objects(R"({"name": "b", "shape": "sphere",
  "radius": -1})"),
       "test.json:3:13: /objects/0/radius: expected a positive number, got -1"},
      {scene_with_objects(R"({"name": "b", "shape": "sphere", "raduis": 1})"),
       "/objects/0/raduis: unknown key \"raduis\" (did you mean \"radius\"?)"},
      {scene_with_objects(R"({"name": "b", "shape": "sphear"})"),
       "/objects/0/shape: unknown value \"sphear\" (did you mean \"sphere\"?)"},
      {scene_with_objects(
           R"({"name": "a", "shape": "box", "parent": "b"}, {"name": "b", "shape": "box", "parent": "a"})"),
       "parent cycle"},
      {R"({"objects": []})", "/: missing required key \"camera\""},
  };
  for (const auto& [text, expected] : cases) {
    INFO(text);
    CHECK_THAT(error_of(text), Contains(expected));
  }
}

TEST_CASE("objects are ordered parents first whatever their order in the file", "[scene]") {
  const Scene scene = parse_scene(scene_with_objects(R"(
      {"name": "hand", "shape": "box", "parent": "forearm"},
      {"name": "forearm", "shape": "box", "parent": "upper"},
      {"name": "upper", "shape": "box"})"),
                                  "test.json");
  REQUIRE(scene.evaluation_order.size() == 3);
  const std::vector<std::size_t> expected{2, 1, 0};
  CHECK(scene.evaluation_order == expected);
}

TEST_CASE("a scale may mix constant and curve components, constant ones must be positive", "[scene]") {
  const Scene scene =
      parse_scene(scene_with_objects(R"({"name": "b", "shape": "box", "scale": [2, {"knots": [[1, 1], [24, 0]]}, 3]})"),
                  "test.json");
  CHECK(scene.objects[0].scale.evaluate(24.0) == glm::dvec3(2, 0, 3));
  CHECK_THAT(error_of(scene_with_objects(R"({"name": "b", "shape": "box", "scale": [{"knots": [[1, 1]]}, 0, 1]})")),
             Contains("/objects/0/scale/1: expected a positive scale"));
}
