// What the loader makes of nodes, names, cameras, lights, materials, skins and animations, against
// values worked out by hand from the spec.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "gltf_test_support.h"

using namespace pace::gltf;
using namespace pace::gltf::test;
using pace::test::u16;
using pace::test::u8;
namespace world = pace::world;

namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

TEST_CASE("objects are named after their nodes, name#index where names repeat or are empty", "[gltf][names]") {
  CHECK(object_names({"arm", "arm", "", "hand"}) == std::vector<std::string>{"arm#0", "arm#1", "#2", "hand"});
  // A node literally named like another's generated name gives way too.
  CHECK(object_names({"arm", "arm", "arm#1"}) == std::vector<std::string>{"arm#0", "arm#1", "arm#1#2"});
  GltfBuilder b;
  add_triangle(b);
  b.document["nodes"][0]["name"] = "";
  CHECK(load(b).nodes[0].object_name == "#0");
}

TEST_CASE("the scene shown: `scene`, else scene 0, else every root node", "[gltf][nodes]") {
  GltfBuilder b;
  b.document["nodes"] = {{{"name", "a"}, {"children", {1}}}, {{"name", "b"}}, {{"name", "c"}}};
  CHECK(load(b).scene_nodes == std::vector<std::size_t>{0, 2});
  b.document["scenes"] = {{{"nodes", {2}}}, {{"nodes", {0}}}};
  CHECK(load(b).scene_nodes == std::vector<std::size_t>{2});
  b.document["scene"] = 1;
  const Asset asset = load(b);
  CHECK(asset.scene_nodes == std::vector<std::size_t>{0});
  CHECK(asset.nodes[1].parent == std::optional<std::size_t>(0));
}

TEST_CASE("node transforms: TRS as given, a matrix column by column", "[gltf][nodes]") {
  GltfBuilder b;
  b.document["nodes"] = {{{"translation", {1, 2, 3}}, {"rotation", {0, 0, 2, 0}}, {"scale", {4, 5, 6}}},
                         {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1}}}};
  const Asset asset = load(b);
  CHECK(asset.nodes[0].translation == glm::dvec3(1, 2, 3));
  CHECK(asset.nodes[0].rotation == glm::dquat(0, 0, 0, 1));  // normalised; glm's order is (w, x, y, z)
  CHECK(asset.nodes[0].scale == glm::dvec3(4, 5, 6));
  REQUIRE(asset.nodes[1].matrix);
  CHECK((*asset.nodes[1].matrix)[3] == glm::dvec4(7, 8, 9, 1));  // the translation column
}

TEST_CASE("cameras: radians to degrees, aspect ratio, near plane, orthographic half sizes", "[gltf][camera]") {
  GltfBuilder b;
  b.document["cameras"] = {
      {{"type", "perspective"},
       {"name", "lens"},
       {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.1}}}},
      {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1.5}, {"znear", 0}, {"zfar", 10}}}}};
  const Asset asset = load(b);
  CHECK(asset.cameras[0].yfov_degrees == Approx(0.5 * 180 / pi));
  CHECK(asset.cameras[0].aspect_ratio == std::optional<double>(1.5));
  CHECK(asset.cameras[0].znear == 0.1);
  CHECK(asset.cameras[0].name == "lens");
  CHECK(asset.cameras[1].projection == world::CameraPose::Projection::orthographic);
  CHECK(asset.cameras[1].xmag == 2);
  CHECK(asset.cameras[1].ymag == 1.5);
}

TEST_CASE("KHR_lights_punctual: intensity over π, cone angles in degrees, colour and range", "[gltf][light]") {
  GltfBuilder b;
  b.document["extensionsUsed"] = {"KHR_lights_punctual"};
  b.document["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "directional"}, {"intensity", 3}, {"color", {1, 0.5, 0.25}}},
      {{"type", "point"}, {"intensity", 20}, {"range", 5}},
      {{"type", "spot"}, {"spot", {{"innerConeAngle", pi / 8}, {"outerConeAngle", pi / 4}}}}};
  b.document["nodes"] = {{{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}}};
  const Asset asset = load(b);
  REQUIRE(asset.lights.size() == 3);
  CHECK(asset.lights[0].light.type == world::Light::Type::directional);
  CHECK(asset.lights[0].light.intensity == Approx(3 / pi));
  CHECK(asset.lights[0].light.color == glm::dvec3(1, 0.5, 0.25));
  CHECK(asset.lights[1].light.intensity == Approx(20 / pi));
  CHECK(asset.lights[1].light.range == 5);
  CHECK(asset.lights[2].light.type == world::Light::Type::spot);
  CHECK(asset.lights[2].light.intensity == Approx(1 / pi));
  CHECK(asset.lights[2].light.inner_cone_degrees == Approx(22.5));
  CHECK(asset.lights[2].light.outer_cone_degrees == Approx(45));
  CHECK(asset.nodes[0].light == std::optional<std::size_t>(2));
}

TEST_CASE("materials: factors, a decoded texture with its sampler, alpha modes, sides", "[gltf][material]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  for (int m = 0; m < 3; ++m) add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}, {"material", m}});
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}});  // the default material
  b.document["images"] = {{{"uri", "data:image/png;base64," + tiny_png_base64}}};
  b.document["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}}};
  b.document["textures"] = {{{"source", 0}, {"sampler", 0}}};
  b.document["materials"] = {
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}},
       {"emissiveFactor", {0.1, 0.2, 0.3}},
       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 10}}}}},
       {"doubleSided", true}},
      {{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}},
      {{"alphaMode", "BLEND"}}};
  const Asset asset = load(b);
  const world::Material& textured = asset.meshes[0]->rest.materials.at(0);
  CHECK(textured.base_color == glm::vec4(0.5f, 0.25f, 1, 1));
  CHECK(textured.emissive.r == Approx(1));
  CHECK(textured.emissive.b == Approx(3));
  CHECK(textured.double_sided);
  REQUIRE(textured.base_color_texture);
  const world::Texture& texture = *textured.base_color_texture;
  CHECK(texture.width == 2);
  CHECK(texture.height == 2);
  CHECK(texture.rgba == std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 188, 188, 188, 0});
  CHECK(texture.wrap_s == world::Texture::Wrap::clamp);
  CHECK(texture.wrap_t == world::Texture::Wrap::mirror);
  CHECK(texture.nearest);
  CHECK(asset.meshes[0]->rest.mesh.triangle_materials == std::vector<std::uint32_t>{0});
  const world::Material& masked = asset.meshes[1]->rest.materials.at(0);
  CHECK(masked.alpha_mode == world::Material::AlphaMode::mask);
  CHECK(masked.alpha_cutoff == 0.3f);
  CHECK_FALSE(masked.double_sided);
  CHECK(asset.meshes[2]->rest.materials.at(0).alpha_mode == world::Material::AlphaMode::blend);
  CHECK(asset.warnings == std::vector<std::string>{"alphaMode BLEND is drawn opaque (pace draws no transparency)"});
  const world::Material& fallback = asset.meshes[3]->rest.materials.at(0);
  CHECK(fallback.base_color == glm::vec4(1));
  CHECK_FALSE(fallback.double_sided);
}

TEST_CASE("two primitives of one mesh: one prototype, a material each", "[gltf][mesh]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int more = b.floats({5, 0, 0, 6, 0, 0, 5, 1, 0}, "VEC3");
  b.add("meshes", {{"primitives",
                    {{{"attributes", {{"POSITION", positions}}}, {"material", 1}},
                     {{"attributes", {{"POSITION", more}}}, {"material", 0}}}}});
  b.document["materials"] = {{{"name", "zero"}}, {{"name", "one"}}};
  const Asset asset = load(b);
  const Mesh& mesh = *asset.meshes.at(0);
  CHECK(mesh.rest.mesh.positions.size() == 6);
  CHECK(mesh.rest.mesh.indices == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5});
  CHECK(mesh.rest.mesh.triangle_materials == std::vector<std::uint32_t>{0, 1});
  CHECK(mesh.rest.materials.at(0).name == "one");
  CHECK(mesh.rest.materials.at(1).name == "zero");
}

TEST_CASE("skins: joints, inverse bind matrices, every JOINTS_n/WEIGHTS_n set, weights summing to 1", "[gltf][skin]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int joints0 = b.accessor(b.view(std::vector<std::uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}), u8, 3, "VEC4");
  const int weights0 = b.floats({0.3f, 0.3f, 0, 0, 1, 0, 0, 0, 0.5f, 0, 0, 0}, "VEC4");
  const int joints1 =
      b.accessor(b.view(std::vector<std::uint16_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}), u16, 3, "VEC4");
  const int weights1 = b.accessor(b.view(std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 255, 0, 0, 0}), u8, 3,
                                  "VEC4", {{"normalized", true}});
  const int node = add_mesh_node(b, {{"attributes",
                                      {{"POSITION", positions},
                                       {"JOINTS_0", joints0},
                                       {"WEIGHTS_0", weights0},
                                       {"JOINTS_1", joints1},
                                       {"WEIGHTS_1", weights1}}}});
  b.add("nodes", {{"name", "root"}});
  b.add("nodes", {{"name", "tip"}, {"translation", {0, 1, 0}}});
  b.document["nodes"][1]["children"] = {2};
  b.document["scenes"][0]["nodes"].push_back(1);
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                           "MAT4");
  b.add("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", ibm}});
  b.document["nodes"][node]["skin"] = 0;
  const Asset asset = load(b);
  const SkinWeights& skin = asset.meshes[0]->skin;
  CHECK(skin.influences == 8);
  // Vertex 0: 0.3 and 0.3 rescaled to 0.5 each; vertex 2: 0.5 (set 0) and 1.0 (set 1) to 1/3, 2/3.
  CHECK(skin.joints ==
        std::vector<std::uint32_t>{0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0});
  CHECK(skin.weights[0] == 0.5f);
  CHECK(skin.weights[1] == 0.5f);
  CHECK(skin.weights[8] == 1.0f);
  CHECK(skin.weights[16] == Approx(1.0 / 3));
  CHECK(skin.weights[20] == Approx(2.0 / 3));
  REQUIRE(asset.skins.size() == 1);
  CHECK(asset.skins[0].joints == std::vector<std::size_t>{1, 2});
  CHECK(asset.skins[0].inverse_bind_matrices[1][3] == glm::dvec4(0, -1, 0, 1));
}

TEST_CASE("animation keys become frames, tangents are per second", "[gltf][animation]") {
  GltfBuilder b;
  add_triangle(b);
  // Translation x: CUBICSPLINE keys at t = 0 s (value 0, out-tangent 2 per second) and t = 1 s (value
  // 1, in-tangent 0). At t = 0.5 s the spec's cubic is h10·1 s·2 + h01·1 = 0.125·2 + 0.5 = 0.75.
  const int times = b.floats({0, 1}, "SCALAR");
  const int cubic = b.floats({0, 0, 0, 0, 0, 0, 2, 0, 0,  //
                              0, 0, 0, 1, 0, 0, 0, 0, 0},
                             "VEC3");
  // Rotation: LINEAR from the identity to 90 degrees about y over keys at 0.5 s and 1.5 s.
  const int later = b.floats({0.5f, 1.5f}, "SCALAR");
  const float h = static_cast<float>(std::sqrt(0.5));
  const int rotations = b.floats({0, 0, 0, 1, 0, h, 0, h}, "VEC4");
  // Scale: STEP.
  const int steps = b.floats({1, 1, 1, 3, 3, 3}, "VEC3");
  b.add("animations", {{"name", "Walk"},
                       {"channels",
                        {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                         {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}},
                         {{"sampler", 2}, {"target", {{"node", 0}, {"path", "scale"}}}}}},
                       {"samplers",
                        {{{"input", times}, {"output", cubic}, {"interpolation", "CUBICSPLINE"}},
                         {{"input", later}, {"output", rotations}},
                         {{"input", times}, {"output", steps}, {"interpolation", "STEP"}}}}});
  const Asset asset = load(b, 24);
  REQUIRE(asset.animations.size() == 1);
  const Animation& walk = asset.animations[0];
  CHECK(walk.name == "Walk");
  CHECK(walk.start_frame == 0);
  CHECK(walk.end_frame == 36);  // 1.5 s at 24 fps
  CHECK(walk.channels[0].vector->evaluate(12).x == Approx(0.75).epsilon(1e-12));
  CHECK(walk.channels[0].vector->evaluate(24).x == 1.0);
  // 0.25 of the way at t = 0.75 s = frame 18: 22.5 degrees about y.
  const glm::dquat q = walk.channels[1].rotation->value(18);
  CHECK(q.y == Approx(std::sin(22.5 * pi / 360)).epsilon(1e-6));
  CHECK(q.w == Approx(std::cos(22.5 * pi / 360)).epsilon(1e-6));
  CHECK(walk.channels[1].start_frame == 12);
  CHECK(walk.channels[2].vector->evaluate(23.999).x == 1.0);
  CHECK(walk.channels[2].vector->evaluate(24).x == 3.0);
  // At 30 fps the same keys are at other frames.
  CHECK(load(b, 30).animations[0].end_frame == 45);
}
