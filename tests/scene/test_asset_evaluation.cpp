// glTF assets as scenes, evaluated by the scene evaluator: hierarchy, sampler values at and
// between keys, frame ranges, skins and morph targets, cameras and lights — against transforms and
// values worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "asset_test_support.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/camera.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;
using namespace pace::test;

namespace {

const float h = static_cast<float>(std::sqrt(0.5));  // sin 45° = cos 45°

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

void check_near(glm::dvec3 actual, glm::dvec3 expected, double tolerance = 1e-6) {
  INFO("actual (" << actual.x << ", " << actual.y << ", " << actual.z << "), expected (" << expected.x << ", "
                  << expected.y << ", " << expected.z << ")");
  CHECK(glm::length(actual - expected) <= tolerance);
}

glm::dvec3 origin_at(const Scene& scene, const std::string& name, double frame) {
  return apply(world_transforms(scene, frame)[object_named(scene, name)], {0, 0, 0});
}

}  // namespace

TEST_CASE("a 3-level hierarchy with rotation and scale: world transforms by hand", "[asset][hierarchy]") {
  // root: T (1,0,0), R 90° about z, S 2. mid: T (1,0,0). leaf: T (0,1,0), R 90° about x, S (1,3,1).
  // mid's origin: (1,0,0) + Rz·2·(1,0,0) = (1,2,0). leaf's origin: (1,2,0) + Rz·2·(0,1,0) = (-1,2,0).
  // leaf's (0,0,1): S → (0,0,1), Rx → (0,-1,0), ·2 → (0,-2,0), Rz → (2,0,0), + (-1,2,0) = (1,2,0).
  GltfBuilder b;
  const int root =
      add_node(b, {{"name", "root"}, {"translation", {1, 0, 0}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}});
  const int mid = add_node(b, {{"name", "mid"}, {"translation", {1, 0, 0}}}, root);
  add_node(b, {{"name", "leaf"}, {"translation", {0, 1, 0}}, {"rotation", {h, 0, 0, h}}, {"scale", {1, 3, 1}}}, mid);
  const Scene scene = asset_scene(b);
  check_near(origin_at(scene, "mid", 0), {1, 2, 0});
  check_near(origin_at(scene, "leaf", 0), {-1, 2, 0});
  check_near(apply(world_transforms(scene, 0)[object_named(scene, "leaf")], {0, 0, 1}), {1, 2, 0});
  // The same through world_transform(), which evaluates one chain.
  check_near(apply(world_transform(scene, object_named(scene, "leaf"), 0), {0, 0, 1}), {1, 2, 0});
  CHECK(scene.objects[object_named(scene, "leaf")].parent == object_named(scene, "mid"));
}

TEST_CASE("a node matrix is its local transform", "[asset][hierarchy]") {
  GltfBuilder b;
  // Column-major: x → (0,1,0), y → (-1,0,0), z → z, translation (5,0,0).
  const int root = add_node(b, {{"name", "m"}, {"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}}});
  add_node(b, {{"name", "c"}, {"translation", {2, 0, 0}}}, root);
  check_near(origin_at(asset_scene(b), "c", 0), {5, 2, 0});
}

TEST_CASE("LINEAR, STEP and CUBICSPLINE at and between keys, keys starting after t = 0", "[asset][sampling]") {
  // Keys at t = 1 s and 2 s (frames 24 and 48 at 24 fps), x from 2 to 6.
  GltfBuilder b;
  const int linear = add_node(b, {{"name", "linear"}});
  const int step = add_node(b, {{"name", "step"}});
  const int cubic = add_node(b, {{"name", "cubic"}});
  animate(b, linear, "translation", {1, 2}, {2, 0, 0, 6, 0, 0});
  animate(b, step, "translation", {1, 2}, {2, 0, 0, 6, 0, 0}, "STEP");
  // CUBICSPLINE keys (in-tangent, value, out-tangent), tangents per second: value 2 with out-tangent
  // (8, 0, 0); value 6 with in-tangent (0, 0, 0). Over the 1 s interval at s = 1/4: h00 = 27/32,
  // h10 = 9/64, h01 = 5/32, h11 = -3/64: x = 27/32·2 + 9/64·8 + 5/32·6 = 54/32 + 36/32 + 30/32 = 3.75.
  animate(b, cubic, "translation", {1, 2}, {0, 0, 0, 2, 0, 0, 8, 0, 0, 0, 0, 0, 6, 0, 0, 0, 0, 0}, "CUBICSPLINE");
  const Scene scene = asset_scene(b);
  CHECK(scene.frame_start == 24);
  CHECK(scene.frame_end == 48);
  // Before the first key: held.
  CHECK(origin_at(scene, "linear", 0).x == 2.0);
  CHECK(origin_at(scene, "step", 10).x == 2.0);
  // At the keys: exactly.
  for (const char* name : {"linear", "step", "cubic"}) {
    CHECK(origin_at(scene, name, 24).x == 2.0);
    CHECK(origin_at(scene, name, 48).x == 6.0);
  }
  // A quarter of the way (frame 30).
  CHECK(origin_at(scene, "linear", 30).x == Approx(3.0).epsilon(1e-12));
  CHECK(origin_at(scene, "step", 30).x == 2.0);
  CHECK(origin_at(scene, "step", 47.999).x == 2.0);
  CHECK(origin_at(scene, "cubic", 30).x == Approx(3.75).epsilon(1e-12));
  // After the last key: held.
  CHECK(origin_at(scene, "cubic", 100).x == 6.0);
}

TEST_CASE("rotation channels slerp the short way, the child swings round its parent", "[asset][sampling]") {
  // The parent turns from identity to 90° about z over 1 s (the second key written negated: the
  // short way all the same). The child sits at (2, 0, 0): at t = 0.5 s, 45°: (√2, √2, 0).
  GltfBuilder b;
  const int parent = add_node(b, {{"name", "hinge"}});
  add_node(b, {{"name", "tip"}, {"translation", {2, 0, 0}}}, parent);
  animate(b, parent, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, -h, -h}, "LINEAR", "VEC4");
  const Scene scene = asset_scene(b);
  check_near(origin_at(scene, "tip", 12), {std::sqrt(2.0), std::sqrt(2.0), 0});
  check_near(origin_at(scene, "tip", 24), {0, 2, 0});
  CHECK(scene.objects[object_named(scene, "tip")].animated);
  CHECK(scene.objects[object_named(scene, "hinge")].animated);
}

TEST_CASE("the frame range rounds t_min·fps and t_max·fps of the animations played", "[asset][frames]") {
  GltfBuilder b;
  const int a = add_node(b, {{"name", "a"}});
  animate(b, a, "translation", {0.26f, 1.0f}, {0, 0, 0, 1, 0, 0}, "LINEAR", "VEC3", "Walk");
  animate(b, a, "scale", {0.5f, 3.01f}, {1, 1, 1, 2, 2, 2}, "LINEAR", "VEC3", "Grow");
  const Scene all = asset_scene(b);
  CHECK(all.frame_start == 6);  // round(0.26 · 24 = 6.24)
  CHECK(all.frame_end == 72);   // round(3.01 · 24 = 72.24)
  AssetOptions walk;
  walk.animation = "Walk";
  CHECK(asset_scene(b, walk).frame_end == 24);
  AssetOptions by_index;
  by_index.animation = "1";
  CHECK(asset_scene(b, by_index).frame_start == 12);
  AssetOptions at_30;
  at_30.fps = 30;
  CHECK(asset_scene(b, at_30).frame_end == 90);  // round(90.3)
  AssetOptions unknown;
  unknown.animation = "Wlak";
  CHECK_THROWS_WITH(asset_scene(b, unknown),
                    "test.gltf: --animation: no animation named \"Wlak\" (the asset has 0 \"Walk\", 1 \"Grow\")");
  unknown.animation = "7";
  CHECK_THROWS_WITH(asset_scene(b, unknown), Catch::Contains("no animation named \"7\" nor of that index"));
  // Without animation: frame 0 alone.
  GltfBuilder still;
  add_node(still, {{"name", "x"}});
  const Scene single = asset_scene(still);
  CHECK(single.frame_start == 0);
  CHECK(single.frame_end == 0);
  CHECK(single.from_asset);
  CHECK(seconds_at(all, 48) == 2.0);
}
