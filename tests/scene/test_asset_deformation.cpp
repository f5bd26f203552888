// Skins and morph targets: closed forms of linear blend skinning and of morphing, through the pure
// functions and through a scene's frames (only deforming meshes get vertices per frame).
#include <catch2/catch.hpp>

#include <cmath>

#include "asset_test_support.h"
#include "pace/scene/mesh_deformation.h"
#include "pace/scene/scene_evaluator.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;
using namespace pace::test;
using pace::test::u8;

namespace {

const float h = static_cast<float>(std::sqrt(0.5));

void check_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
  INFO("actual (" << actual.x << ", " << actual.y << ", " << actual.z << "), expected (" << expected.x << ", "
                  << expected.y << ", " << expected.z << ")");
  CHECK(glm::length(actual - expected) <= tolerance);
}

// One triangle (1,0,0), (0,1,0), (0,0,0); vertex 0 weighted 0.5/0.5 between joints 0 and 1, the others
// on joint 0 alone. Joints: "a" at the origin, "b" at (0,2,0) (its inverse bind matrix undoes that,
// so the bind pose is the rest pose). "b" turns 90° about z over 1 s.
GltfBuilder skinned_triangle() {
  GltfBuilder b;
  const int positions = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3");
  const int normals = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int joints = b.accessor(b.view(std::vector<std::uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}), u8, 3, "VEC4");
  const int weights = b.floats({0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int mesh = b.add(
      "meshes", {{"primitives",
                  {{{"attributes",
                     {{"POSITION", positions}, {"NORMAL", normals}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}}}});
  const int a = add_node(b, {{"name", "a"}});
  const int joint_b = add_node(b, {{"name", "b"}, {"translation", {0, 2, 0}}}, a);
  // The mesh node's own transform must be ignored: it is far away.
  add_node(b, {{"name", "skin"}, {"mesh", mesh}, {"skin", 0}, {"translation", {100, 0, 0}}});
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1},
                           "MAT4");
  b.add("skins", {{"joints", {a, joint_b}}, {"inverseBindMatrices", ibm}});
  animate(b, joint_b, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, "LINEAR", "VEC4");
  return b;
}

}  // namespace

TEST_CASE("a vertex weighted 0.5/0.5 between two joints goes half way", "[asset][skin]") {
  // Joint matrices: identity, and a translation by (0, 2, 0). Vertex (1, 0, 0) → 0.5·(1,0,0) +
  // 0.5·(1,2,0) = (1, 1, 0). With joint 1 a 90° turn about z instead: 0.5·(1,0,0) + 0.5·(0,1,0).
  pace::gltf::SkinWeights skin;
  skin.influences = 4;
  skin.joints = {0, 1, 0, 0};
  skin.weights = {0.5f, 0.5f, 0, 0};
  MeshVertices vertices{{{1, 0, 0}}, {{0, 0, 1}}};
  const glm::mat4 translated = glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0));
  const std::vector<glm::mat4> moved{glm::mat4(1.0f), translated};
  skin_vertices(skin, moved, vertices);
  check_near(vertices.positions[0], {1, 1, 0});
  check_near(vertices.normals[0], {0, 0, 1});
  MeshVertices turning{{{1, 0, 0}}, {{1, 0, 0}}};
  const std::vector<glm::mat4> turned{glm::mat4(1.0f), glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1})};
  skin_vertices(skin, turned, turning);
  check_near(turning.positions[0], {0.5f, 0.5f, 0});
  check_near(turning.normals[0], {h, h, 0});  // the normal half way round too, normalised
}

TEST_CASE("tens of thousands of vertices moved in parallel tasks: each by its own weights", "[asset][skin][morph]") {
  // Vertex v at (v, 0, 0) with normal (0, 0, 1), weighted w = (v mod 4) / 4 on joint 0, a translation
  // by (0, 1, 0), and 1 − w on joint 1, a translation by (0, 0, 2): it goes to (v, w, 2 (1 − w)), and
  // its normal stays. Every number is exact in float, so the check is equality. A morph target
  // adding (0, 0, v mod 3) at weight 0.5 comes first: (v, 0, (v mod 3) / 2) before skinning.
  constexpr std::size_t count = 50'000;
  pace::gltf::Mesh mesh;
  pace::gltf::MorphTarget target;
  pace::gltf::SkinWeights skin;
  skin.influences = 4;
  for (std::size_t v = 0; v < count; ++v) {
    mesh.rest.mesh.positions.emplace_back(static_cast<float>(v), 0.0f, 0.0f);
    mesh.rest.mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
    target.positions.emplace_back(0.0f, 0.0f, static_cast<float>(v % 3));
    const float w = static_cast<float>(v % 4) / 4.0f;
    skin.joints.insert(skin.joints.end(), {0, 1, 0, 0});
    skin.weights.insert(skin.weights.end(), {w, 1.0f - w, 0.0f, 0.0f});
  }
  mesh.targets.push_back(target);
  const std::vector<double> weights{0.5};
  MeshVertices vertices = morphed(mesh, weights);
  const std::vector<glm::mat4> joints{glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)),
                                      glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2))};
  skin_vertices(skin, joints, vertices);
  REQUIRE(vertices.positions.size() == count);
  std::size_t wrong = 0;
  for (std::size_t v = 0; v < count; ++v) {
    const float w = static_cast<float>(v % 4) / 4.0f;
    const glm::vec3 expected(static_cast<float>(v), w, static_cast<float>(v % 3) / 2.0f + 2.0f * (1.0f - w));
    if (vertices.positions[v] != expected || vertices.normals[v] != glm::vec3(0, 0, 1)) ++wrong;
  }
  CHECK(wrong == 0);
}

TEST_CASE("a skinned mesh in a scene: world-space vertices per frame, placed by its joints alone", "[asset][skin]") {
  const Scene scene = asset_scene(skinned_triangle());
  const ScenePrototypes prototypes = build_prototypes(scene);
  const std::size_t skin = object_named(scene, "skin");
  REQUIRE(prototypes.object_prototype[skin] != ScenePrototypes::no_prototype);
  CHECK(prototypes.prototypes[prototypes.object_prototype[skin]].deforming);
  CHECK(prototypes.object_prototype[object_named(scene, "a")] == ScenePrototypes::no_prototype);
  // At t = 1 s joint b has turned 90° about z about its origin (0, 2, 0): vertex 0 bound to it sees
  // (1,0,0) → relative (1,-2,0) → turned (2,1,0) → (2,3,0); half of that and half of (1,0,0): (1.5, 1.5, 0).
  const FrameDescription frame = describe_frame(scene, prototypes, 24, 0);
  REQUIRE(frame.deformed.size() == 1);
  CHECK(frame.deformed[0].prototype == prototypes.object_prototype[skin]);
  check_near(frame.deformed[0].positions[0], {1.5f, 1.5f, 0});
  check_near(frame.deformed[0].positions[1], {0, 1, 0});
  REQUIRE(frame.instances.size() == 1);
  CHECK(frame.instances[0].transform_open == glm::dmat4(1.0));  // not the mesh node's (100, 0, 0)
  // At t = 0 the bind pose: the rest vertices.
  check_near(describe_frame(scene, prototypes, 0, 0).deformed[0].positions[0], {1, 0, 0});
}

TEST_CASE("morph targets: rest + Σ w·Δ, fixed weights baked, keyed weights per frame", "[asset][morph]") {
  // Target 0 moves vertex 1 by (0, 4, 0) and turns its normal; target 1 moves vertex 2 by (3, 0, 0).
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int normals = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int up = b.floats({0, 0, 0, 0, 4, 0, 0, 0, 0}, "VEC3");
  const int up_normals = b.floats({0, 0, 0, 1, 0, -1, 0, 0, 0}, "VEC3");
  const int right = b.floats({0, 0, 0, 0, 0, 0, 3, 0, 0}, "VEC3");
  const int mesh =
      b.add("meshes", {{"primitives",
                        {{{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}},
                          {"targets", {{{"POSITION", up}, {"NORMAL", up_normals}}, {{"POSITION", right}}}}}}},
                       {"weights", {0.25, 0}}});
  add_node(b, {{"name", "fixed"}, {"mesh", mesh}});
  const int keyed = add_node(b, {{"name", "keyed"}, {"mesh", mesh}});
  // Weights over 1 s: (0, 0) to (1, 2) — one scalar per target per key.
  animate(b, keyed, "weights", {0, 1}, {0, 0, 1, 2}, "LINEAR", "SCALAR");
  const Scene scene = asset_scene(b);
  const ScenePrototypes prototypes = build_prototypes(scene);
  const Prototype& baked = prototypes.prototypes[prototypes.object_prototype[object_named(scene, "fixed")]];
  CHECK_FALSE(baked.deforming);
  check_near(baked.mesh.positions[1], {1, 1, 0});  // 0.25 · 4
  check_near(baked.mesh.normals[1], glm::normalize(glm::vec3(0.25f, 0, 0.75f)));
  const FrameDescription frame = describe_frame(scene, prototypes, 12, 0);  // weights (0.5, 1)
  REQUIRE(frame.deformed.size() == 1);
  check_near(frame.deformed[0].positions[1], {1, 2, 0});
  check_near(frame.deformed[0].positions[2], {3, 1, 0});
  // A morphed mesh without a skin stays an instance placed by its node.
  CHECK(frame.instances.size() == 2);
}

TEST_CASE("rigid meshes share one prototype and get no vertices per frame", "[asset][deform]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int mesh = b.add("meshes", {{"primitives", {{{"attributes", {{"POSITION", positions}}}}}}});
  const int first = add_node(b, {{"name", "one"}, {"mesh", mesh}});
  add_node(b, {{"name", "two"}, {"mesh", mesh}, {"translation", {3, 0, 0}}});
  animate(b, first, "translation", {0, 1}, {0, 0, 0, 1, 0, 0});
  const Scene scene = asset_scene(b);
  const ScenePrototypes prototypes = build_prototypes(scene);
  CHECK(prototypes.prototypes.size() == 1);
  const FrameDescription frame = describe_frame(scene, prototypes, 12, 0);
  CHECK(frame.deformed.empty());
  CHECK(frame.instances.size() == 2);
}
