// An asset's camera and lights as the scene's: poses from node world transforms, glTF's units, the
// first camera node depth first, a framing camera and a key light when the file has none; and
// assets placed by scene files.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "asset_test_support.h"
#include "pace/gltf/asset_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/world/camera.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;
using namespace pace::test;

namespace {

const float h = static_cast<float>(std::sqrt(0.5));
constexpr double pi = std::numbers::pi;

void check_near(glm::dvec3 actual, glm::dvec3 expected, double tolerance = 1e-9) {
  INFO("actual (" << actual.x << ", " << actual.y << ", " << actual.z << "), expected (" << expected.x << ", "
                  << expected.y << ", " << expected.z << ")");
  CHECK(glm::length(actual - expected) <= tolerance);
}

// A unit triangle at the origin, so there is something to frame.
void add_triangle_node(GltfBuilder& b, const std::string& name) {
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int mesh = b.add("meshes", {{"primitives", {{{"attributes", {{"POSITION", positions}}}}}}});
  add_node(b, {{"name", name}, {"mesh", mesh}});
}

}  // namespace

TEST_CASE("a camera node places the camera: its -Z is the view, +Y up, glTF's lens in pace's units",
          "[asset][camera]") {
  // Turned 90° about y, the node's -Z is world -X.
  GltfBuilder b;
  add_triangle_node(b, "shape");
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"aspectRatio", 2}, {"znear", 0.1}}}});
  add_node(b, {{"name", "cam"}, {"camera", 0}, {"translation", {0, 1, 5}}, {"rotation", {0, h, 0, h}}});
  const Scene scene = asset_scene(b);
  const CameraPose pose = camera_pose(scene, 0);
  check_near(pose.position, {0, 1, 5});
  check_near(glm::normalize(pose.look_at - pose.position), {-1, 0, 0});
  check_near(pose.up, {0, 1, 0});
  CHECK(pose.fov_y_degrees == Approx(0.6 * 180 / pi));
  CHECK(pose.near_clip == 0.1);
  CHECK(scene.image.width == 640);
  CHECK(scene.image.height == 320);  // aspect ratio 2
}

TEST_CASE("an orthographic camera: view height 2·ymag, aspect xmag/ymag", "[asset][camera]") {
  GltfBuilder b;
  add_triangle_node(b, "shape");
  b.add("cameras", {{"type", "orthographic"}, {"orthographic", {{"xmag", 3}, {"ymag", 2}, {"znear", 0}, {"zfar", 9}}}});
  add_node(b, {{"name", "cam"}, {"camera", 0}, {"translation", {0, 0, 5}}});
  const Scene scene = asset_scene(b);
  CHECK(camera_pose(scene, 0).projection == CameraPose::Projection::orthographic);
  CHECK(camera_pose(scene, 0).view_height == 4);
  CHECK(scene.image.height == 427);  // 640 / 1.5, rounded
}

TEST_CASE("the first camera node depth first, or the one --camera names", "[asset][camera]") {
  // Roots [2, 0]; node 2 has child 1. Depth first: 2, 1, 0 — camera node 1 ("inner", camera "A")
  // comes before node 0 ("outer", camera "B") although its index is higher.
  GltfBuilder b;
  b.add("cameras", {{"type", "perspective"}, {"name", "A"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}});
  b.add("cameras", {{"type", "perspective"}, {"name", "B"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}});
  b.document["nodes"] = {{{"name", "outer"}, {"camera", 1}, {"translation", {0, 0, 4}}},
                         {{"name", "inner"}, {"camera", 0}, {"translation", {0, 0, 6}}},
                         {{"name", "rig"}, {"children", {1}}}};
  b.document["scenes"] = {{{"nodes", {2, 0}}}};
  CHECK(camera_pose(asset_scene(b), 0).position.z == 6);
  AssetOptions by_node;
  by_node.camera = "outer";
  CHECK(camera_pose(asset_scene(b, by_node), 0).position.z == 4);
  AssetOptions by_camera;
  by_camera.camera = "B";
  CHECK(camera_pose(asset_scene(b, by_camera), 0).fov_y_degrees == Approx(0.7 * 180 / pi));
  AssetOptions unknown;
  unknown.camera = "C";
  CHECK_THROWS_WITH(asset_scene(b, unknown),
                    "test.gltf: --camera: no camera node or camera named \"C\" (its camera nodes: \"inner\", "
                    "\"outer\")");
}

TEST_CASE("an animated camera follows its node, a degenerate one is refused naming the frame", "[asset][camera]") {
  GltfBuilder b;
  add_triangle_node(b, "shape");
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.1}}}});
  const int cam = add_node(b, {{"name", "cam"}, {"camera", 0}});
  animate(b, cam, "translation", {0, 1}, {0, 0, 5, 0, 0, 9});
  CHECK(camera_pose(asset_scene(b), 12).position.z == Approx(7));
  // Scaled to nothing at t = 1 s: no view direction at frame 24.
  animate(b, cam, "scale", {0, 1}, {1, 1, 1, 0, 0, 0});
  CHECK_THROWS_WITH(asset_scene(b), Catch::StartsWith("test.gltf: camera node \"cam\": at frame 24: camera:"));
}

TEST_CASE("KHR lights are placed and aimed by their nodes each frame", "[asset][light]") {
  // A spot light 3 units up, turned -90° about x: its -Z points down, (0, -1, 0).
  GltfBuilder b;
  add_triangle_node(b, "shape");
  b.document["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"intensity", 10}, {"spot", {{"outerConeAngle", pi / 6}}}}};
  add_node(b, {{"name", "lamp"},
               {"translation", {0, 3, 0}},
               {"rotation", {-h, 0, 0, h}},
               {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  const Scene scene = asset_scene(b);
  CHECK(scene.lights.empty());  // no default lights beside the file's own
  const FrameDescription frame = describe_frame(scene, build_prototypes(scene), 0, 0);
  REQUIRE(frame.lights.size() == 1);
  CHECK(frame.lights[0].type == Light::Type::spot);
  check_near(frame.lights[0].position, {0, 3, 0});
  check_near(frame.lights[0].direction, {0, -1, 0});
  CHECK(frame.lights[0].intensity == Approx(10 / pi));
  CHECK(frame.lights[0].outer_cone_degrees == Approx(30));
}

TEST_CASE("without camera or lights: a camera framing the animated bounds, a key light and ambient",
          "[asset][camera]") {
  // A triangle moving from x = 0 to x = 10 over 1 s: both ends must be in the picture.
  GltfBuilder b;
  add_triangle_node(b, "shape");
  animate(b, 0, "translation", {0, 1}, {0, 0, 0, 10, 0, 0});
  const Scene scene = asset_scene(b);
  CHECK(scene.image.width == 640);
  CHECK(scene.image.height == 360);
  const Camera camera(camera_pose(scene, 0), scene.image.width, scene.image.height);
  for (const glm::dvec3 corner :
       {glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(10, 0, 0), glm::dvec3(11, 1, 0)}) {
    const auto p = camera.project(corner);
    REQUIRE(p);
    CHECK(p->x > 0);
    CHECK(p->x < 640);
    CHECK(p->y > 0);
    CHECK(p->y < 360);
  }
  REQUIRE(scene.lights.size() == 2);
  CHECK(scene.lights[0].type == Light::Type::directional);
  CHECK(scene.lights[1].type == Light::Type::ambient);
}

TEST_CASE("a scene file places an asset: its nodes as children hero/<node>, its own transform on top",
          "[asset][scene-file]") {
  const pace::test::ScratchDirectory scratch;
  GltfBuilder b;
  const int arm = add_node(b, {{"name", "arm"}, {"translation", {1, 0, 0}}});
  add_node(b, {{"name", "hand"}, {"translation", {0, 2, 0}}}, arm);
  animate(b, arm, "translation", {0, 1}, {1, 0, 0, 3, 0, 0}, "LINEAR", "VEC3", "Walk");
  b.write_gltf(scratch.file("hero.gltf"), "hero.bin");
  const std::string camera = R"("camera": {"projection": "perspective", "position": [0, 2, 20], "look_at": [0, 0, 0]})";
  pace::test::write_text(scratch.file("scene.json"),
                         "{" + camera + R"(, "objects": [{"name": "hero", "shape": "gltf", "file": "hero.gltf",
                            "animation": "Walk", "position": [10, 0, 0], "scale": 2}]})");
  const Scene scene = load_scene(scratch.file("scene.json"));
  const std::size_t hand = object_named(scene, "hero/hand");
  CHECK(scene.objects[object_named(scene, "hero/arm")].parent == object_named(scene, "hero"));
  // hero: T (10,0,0), S 2. arm at t = 0.5 s (frame 12 at the scene's 24 fps): (2,0,0); hand + (0,2,0).
  // World: (10,0,0) + 2·(2,2,0) = (14, 4, 0).
  check_near(glm::dvec3(world_transforms(scene, 12)[hand][3]), {14, 4, 0});
  CHECK(scene.objects[hand].animated);
  pace::test::write_text(scratch.file("bad.json"),
                         "{" + camera + R"(, "objects": [{"name": "hero", "shape": "gltf", "file": "hero.gltf",
                            "animation": "Run"}]})");
  CHECK_THROWS_WITH(load_scene(scratch.file("bad.json")),
                    Catch::Contains("bad.json: /objects/0/animation: no animation named \"Run\""));
  pace::test::write_text(scratch.file("missing.json"),
                         "{" + camera + R"(, "objects": [{"name": "hero", "shape": "gltf", "file": "nope.glb"}]})");
  CHECK_THROWS_WITH(load_scene(scratch.file("missing.json")), Catch::Contains("/objects/0/file: glTF file"));
  // Asset options are for assets.
  AssetOptions options;
  options.camera = "x";
  CHECK_THROWS_WITH(load_scene(scratch.file("scene.json"), options), Catch::Contains("are for glTF assets"));
  CHECK(load_scene(scratch.file("hero.gltf")).objects.size() == 2);
}
