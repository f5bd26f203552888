// `pace speed` on glTF assets: which nodes are measured, world positions and rotations, and the arc
// length of the world trajectory against closed forms (a circular arc, a jump, a cubic that turns
// back); the JSON's extra "rotation" key.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gltf_builder.h"
#include "pace/base/input_error.h"
#include "pace/gltf/gltf_loader.h"
#include "pace/measure/node_speed.h"
#include "pace/measure/speed_report.h"
#include "pace/measure/speed_samples.h"
#include "pace/measure/trajectory_length.h"
#include "pace/scene/asset_scene.h"

using namespace pace;
using namespace pace::measure;
using pace::test::GltfBuilder;

namespace {

constexpr double pi = std::numbers::pi;
const float h = static_cast<float>(std::sqrt(0.5));

scene::Scene asset_scene(const GltfBuilder& b) {
  const std::string text = b.gltf_with_data_uri();
  gltf::LoadOptions options;
  options.read_external_files = false;
  return scene::scene_from_asset(
      gltf::parse_gltf(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), "asset.gltf",
                       options),
      {});
}

int add_node(GltfBuilder& b, const nlohmann::json& node, int parent = -1) {
  const int index = b.add("nodes", node);
  if (parent >= 0) b.document["nodes"][parent]["children"].push_back(index);
  if (parent < 0) b.document["scenes"][0]["nodes"].push_back(index);
  return index;
}

void animate(GltfBuilder& b, int node, const std::string& path, const std::vector<float>& times,
             const std::vector<float>& values, const std::string& interpolation, const std::string& type) {
  const int input = b.floats(times, "SCALAR");
  const int output = b.floats(values, type);
  b.add("animations", {{"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}},
                       {"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}}});
}

GltfBuilder with_scene() {
  GltfBuilder b;
  b.document["scenes"] = {{{"nodes", nlohmann::json::array()}}};
  return b;
}

std::vector<int> frames_between(int first, int last) {
  std::vector<int> frames;
  for (int f = first; f <= last; ++f) frames.push_back(f);
  return frames;
}

}  // namespace

TEST_CASE("a node swinging round its parent: a circular arc, and its world rotation", "[speed][asset]") {
  // The parent turns 0 → 90° about z (LINEAR) over 1 s; the child sits at (2, 0, 0). Its origin
  // travels a quarter circle of radius 2: length π, and π/2 by frame 12. Nodes in node order:
  // the unmoved sibling "still" is not measured.
  GltfBuilder b = with_scene();
  const int hinge = add_node(b, {{"name", "hinge"}});
  add_node(b, {{"name", "still"}});
  add_node(b, {{"name", "tip"}, {"translation", {2, 0, 0}}}, hinge);
  animate(b, hinge, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, "LINEAR", "VEC4");
  const scene::Scene scene = asset_scene(b);
  const std::vector<ObjectSpeed> measured = measure_speeds(scene, frames_between(0, 24));
  REQUIRE(measured.size() == 2);
  CHECK(measured[0].name == "hinge");
  CHECK(measured[1].name == "tip");
  const ObjectSpeed& tip = measured[1];
  CHECK(tip.length == Approx(pi).epsilon(1e-9));
  CHECK(tip.samples[12].s == Approx(pi / 2).epsilon(1e-9));
  CHECK(tip.samples[12].time == 0.5);
  CHECK(tip.samples[12].position.x == Approx(std::sqrt(2.0)).epsilon(1e-12));
  // 45° about z: (0, 0, sin 22.5°, cos 22.5°).
  REQUIRE(tip.samples[12].rotation);
  CHECK(tip.samples[12].rotation->z == Approx(std::sin(pi / 8)).epsilon(1e-12));
  CHECK(tip.samples[12].rotation->w == Approx(std::cos(pi / 8)).epsilon(1e-12));
  // Each step is the chord of 1/24 of the quarter turn: 2 · 2 sin(π/96).
  CHECK(tip.samples[3].step == Approx(4 * std::sin(pi / 96)).epsilon(1e-12));
  CHECK(tip.summary.cv == Approx(0).margin(1e-12));
  const nlohmann::json json = speed_json("asset.gltf", measured);
  const nlohmann::json& frame = json["objects"][1]["frames"][12];
  CHECK(frame["rotation"].size() == 4);
  CHECK(json["objects"][1]["timing"] == "asset");
  CHECK(json["objects"][1]["steps"] == "world-distance");
  CHECK(frame["u"] == 0.5);
}

TEST_CASE("a STEP jump counts as its straight distance", "[speed][asset]") {
  // STEP from (0,0,0) to (3,4,0) at t = 0.5 s: the trajectory is two points, 5 apart.
  GltfBuilder b = with_scene();
  const int node = add_node(b, {{"name", "jumper"}});
  animate(b, node, "translation", {0, 0.5f}, {0, 0, 0, 3, 4, 0}, "STEP", "VEC3");
  const scene::Scene scene = asset_scene(b);
  const ObjectSpeed speed = measure_speeds(scene, frames_between(0, 24))[0];
  CHECK(speed.length == Approx(5).epsilon(1e-12));
  CHECK(speed.samples[11].s == 0.0);
  CHECK(speed.samples[12].s == Approx(5).epsilon(1e-12));  // the jump shows at its own frame
}

TEST_CASE("a cubic that turns back: the length is the total distance, not the displacement", "[speed][asset]") {
  // CUBICSPLINE x from 0 to 1 over 1 s with tangents 6/s at both keys: x(s) = 10s³ − 15s² + 6s turns at
  // s = 1/2 ∓ 1/√20, where x = 1/2 ± 1/√20. Length = 1 + 4/√20 = 1 + 2/√5.
  GltfBuilder b = with_scene();
  const int node = add_node(b, {{"name", "wobble"}});
  animate(b, node, "translation", {0, 1}, {0, 0, 0, 0, 0, 0, 6, 0, 0, 6, 0, 0, 1, 0, 0, 0, 0, 0}, "CUBICSPLINE",
          "VEC3");
  const ObjectSpeed speed = measure_speeds(asset_scene(b), frames_between(0, 24))[0];
  CHECK(speed.length == Approx(1 + 2 / std::sqrt(5.0)).epsilon(1e-9));
}

TEST_CASE("trajectory_length: a helix against its closed form, with and without breakpoints", "[speed][asset]") {
  // (cos t, sin t, t/2) over [0, 4π]: length 4π √(1 + 1/4).
  const auto helix = [](double t) { return glm::dvec3(std::cos(t), std::sin(t), t / 2); };
  const double expected = 4 * pi * std::sqrt(1.25);
  CHECK(trajectory_length(helix, 0, 4 * pi, {}) == Approx(expected).epsilon(1e-9));
  const std::vector<double> breaks{1, 2, 3};
  CHECK(trajectory_length(helix, 0, 4 * pi, breaks) == Approx(expected).epsilon(1e-9));
  CHECK(trajectory_length(helix, 1, 1, {}) == 0.0);
}

TEST_CASE("world_rotation: scale removed, a mirror's first column negated, w ≥ 0", "[speed][asset]") {
  // 90° about z, scaled (2, 3, 4): the quaternion of the rotation alone.
  glm::dmat4 m(0.0);
  m[0] = {0, 2, 0, 0};
  m[1] = {-3, 0, 0, 0};
  m[2] = {0, 0, 4, 0};
  m[3] = {1, 2, 3, 1};
  const glm::dvec4 q = world_rotation(m);
  CHECK(q.z == Approx(std::sqrt(0.5)));
  CHECK(q.w == Approx(std::sqrt(0.5)));
  // A mirror in x: the negated first column is the identity's.
  glm::dmat4 mirror(1.0);
  mirror[0] = {-1, 0, 0, 0};
  CHECK(world_rotation(mirror) == glm::dvec4(0, 0, 0, 1));
}

TEST_CASE("pace speed --object picks animated nodes by name, a still one is refused", "[speed][asset]") {
  GltfBuilder b = with_scene();
  const int node = add_node(b, {{"name", "mover"}});
  add_node(b, {{"name", "still"}});
  animate(b, node, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "LINEAR", "VEC3");
  const scene::Scene scene = asset_scene(b);
  CHECK(measure_speeds(scene, {0, 12}, {"mover"}).size() == 1);
  CHECK_THROWS_AS(measure_speeds(scene, {0, 12}, {"still"}), base::InputError);
  CHECK_THROWS_WITH(measure_speeds(scene, {0, 12}, {"still"}),
                    Catch::Contains("neither follows a path nor is animated"));
}

TEST_CASE("morph weights are reported per frame for nodes with morph targets", "[speed][asset]") {
  // Two targets, weights keyed (0, 1) → (1, 0) over 1 s (LINEAR): at frame 6, (0.25, 0.75).
  GltfBuilder b = with_scene();
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int delta = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int mesh = b.add(
      "meshes",
      {{"primitives",
        {{{"attributes", {{"POSITION", positions}}}, {"targets", {{{"POSITION", delta}}, {{"POSITION", delta}}}}}}}});
  const int node = add_node(b, {{"name", "face"}, {"mesh", mesh}});
  animate(b, node, "weights", {0, 1}, {0, 1, 1, 0}, "LINEAR", "SCALAR");
  const ObjectSpeed face = measure_speeds(asset_scene(b), frames_between(0, 24))[0];
  CHECK(face.samples[6].weights == std::vector<double>{0.25, 0.75});
  CHECK(speed_json("a.gltf", {face})["objects"][0]["frames"][6]["weights"].size() == 2);
}
