// Accessors as pace reads them: every component type and normalisation (values worked out from the
// spec's formulas by hand), byteStride, sparse substitution, and the three ways a buffer reaches the
// loader (data: URI, .bin beside the .gltf, .glb).
#include <catch2/catch.hpp>

#include <cstdint>

#include "gltf_test_support.h"

using namespace pace::gltf;
using namespace pace::gltf::test;
namespace world = pace::world;
using pace::test::f32;
using pace::test::i16;
using pace::test::i8;
using pace::test::u16;
using pace::test::u32;
using pace::test::u8;

namespace {

world::TriangleMesh mesh_of(const Asset& asset, std::size_t mesh = 0) {
  REQUIRE(asset.meshes.size() > mesh);
  REQUIRE(asset.meshes[mesh] != nullptr);
  return asset.meshes[mesh]->rest.mesh;
}

}  // namespace

TEST_CASE("every component type, normalised or not, reads as the spec says", "[gltf][accessor]") {
  GltfBuilder b;
  // KHR_mesh_quantization positions: unsigned shorts as they are.
  const int positions = b.accessor(b.view(std::vector<std::uint16_t>{0, 0, 0, 300, 0, 0, 0, 65535, 7}), u16, 3, "VEC3");
  // Normals as normalised signed bytes, 4 bytes apart (vertex attributes are 4-byte aligned):
  // c / 127, and -128 clamps to -1.
  const int normals = b.accessor(b.view(std::vector<std::int8_t>{127, 0, 0, 0, 0, -128, 0, 0, 0, 0, 127, 0}, 4), i8, 3,
                                 "VEC3", {{"normalized", true}});
  // Texture coordinates as normalised unsigned bytes (c / 255) and colours as normalised unsigned
  // shorts (c / 65535, RGB: alpha 1).
  const int texcoords =
      b.accessor(b.view(std::vector<std::uint8_t>{0, 255, 51, 102, 255, 0}), u8, 3, "VEC2", {{"normalized", true}});
  const int colors = b.accessor(b.view(std::vector<std::uint16_t>{65535, 0, 13107, 0, 65535, 0, 0, 0, 65535}), u16, 3,
                                "VEC3", {{"normalized", true}});
  // Indices as unsigned bytes.
  const int indices = b.accessor(b.view(std::vector<std::uint8_t>{0, 1, 2}), u8, 3, "SCALAR");
  add_mesh_node(b, {{"attributes",
                     {{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", texcoords}, {"COLOR_0", colors}}},
                    {"indices", indices}});
  const world::TriangleMesh mesh = mesh_of(load(b));
  REQUIRE(mesh.positions.size() == 3);
  CHECK(mesh.positions[1] == glm::vec3(300, 0, 0));
  CHECK(mesh.positions[2] == glm::vec3(0, 65535, 7));
  CHECK(mesh.normals[0] == glm::vec3(1, 0, 0));
  CHECK(mesh.normals[1] == glm::vec3(0, -1, 0));  // -128 / 127 clamped to -1
  CHECK(mesh.normals[2] == glm::vec3(0, 0, 1));
  CHECK(mesh.texcoords[0].x == 0.0f);
  CHECK(mesh.texcoords[0].y == 1.0f);
  CHECK(mesh.texcoords[1].x == Approx(0.2f));
  CHECK(mesh.texcoords[1].y == Approx(0.4f));
  CHECK(mesh.colors[0].r == 1.0f);
  CHECK(mesh.colors[0].b == Approx(0.2f));
  CHECK(mesh.colors[0].a == 1.0f);
  CHECK(mesh.indices == std::vector<std::uint32_t>{0, 1, 2});
}

TEST_CASE("signed shorts, unsigned ints and normalised signed shorts", "[gltf][accessor]") {
  GltfBuilder b;
  const int positions = b.accessor(b.view(std::vector<std::int16_t>{-2, 0, 0, 5, 0, 0, 0, 9, 0, 0}), i16, 3, "VEC3");
  const int normals = b.accessor(b.view(std::vector<std::int16_t>{0, 32767, 0, 0, -32768, 0, -32767, 0, 0, 0}), i16, 3,
                                 "VEC3", {{"normalized", true}});
  const int indices = b.accessor(b.view(std::vector<std::uint32_t>{2, 1, 0}), u32, 3, "SCALAR");
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}, {"indices", indices}});
  const world::TriangleMesh mesh = mesh_of(load(b));
  CHECK(mesh.positions[0] == glm::vec3(-2, 0, 0));
  CHECK(mesh.normals[0] == glm::vec3(0, 1, 0));
  CHECK(mesh.normals[1] == glm::vec3(0, -1, 0));
  CHECK(mesh.normals[2] == glm::vec3(-1, 0, 0));
  CHECK(mesh.indices == std::vector<std::uint32_t>{2, 1, 0});
}

TEST_CASE("byteStride interleaves attributes in one view", "[gltf][accessor]") {
  // Per vertex: position (3 floats) then normal (3 floats), 24 bytes apart.
  GltfBuilder b;
  const int view = b.view(std::vector<float>{0, 0, 0, 0, 0, 1,  //
                                             2, 0, 0, 0, 1, 0,  //
                                             0, 3, 0, 1, 0, 0},
                          24);
  const int positions = b.accessor(view, f32, 3, "VEC3");
  const int normals = b.accessor(view, f32, 3, "VEC3", {{"byteOffset", 12}});
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}});
  const world::TriangleMesh mesh = mesh_of(load(b));
  CHECK(mesh.positions == std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {0, 3, 0}});
  CHECK(mesh.normals == std::vector<glm::vec3>{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}});
}

TEST_CASE("sparse accessors substitute their values, with or without a base view", "[gltf][accessor]") {
  GltfBuilder b;
  const int base = b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const int sparse_indices = b.view(std::vector<std::uint16_t>{1, 3});
  const int sparse_values = b.view(std::vector<float>{5, 0, 0, 7, 7, 0});
  const nlohmann::json sparse = {{"count", 2},
                                 {"indices", {{"bufferView", sparse_indices}, {"componentType", u16}}},
                                 {"values", {{"bufferView", sparse_values}}}};
  const int positions = b.accessor(base, f32, 4, "VEC3", {{"sparse", sparse}});
  // Morph target deltas with no view: zeros but for vertex 1 and 3.
  const int deltas = b.accessor(-1, f32, 4, "VEC3", {{"sparse", sparse}});
  const int indices = b.accessor(b.view(std::vector<std::uint16_t>{0, 1, 2, 1, 3, 2}), u16, 6, "SCALAR");
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}},
                    {"indices", indices},
                    {"targets", nlohmann::json::array({{{"POSITION", deltas}}})}});
  const Asset asset = load(b);
  const world::TriangleMesh mesh = mesh_of(asset);
  CHECK(mesh.positions == std::vector<glm::vec3>{{0, 0, 0}, {5, 0, 0}, {0, 1, 0}, {7, 7, 0}});
  REQUIRE(asset.meshes[0]->targets.size() == 1);
  CHECK(asset.meshes[0]->targets[0].positions == std::vector<glm::vec3>{{0, 0, 0}, {5, 0, 0}, {0, 0, 0}, {7, 7, 0}});
  CHECK(asset.meshes[0]->default_weights == std::vector<double>{0});
}

TEST_CASE("triangle strips and fans become triangles of the same winding", "[gltf][mesh]") {
  // Five vertices. The spec (3.7.2.1) makes strip triangle i {v_i, v_i+(1+i%2), v_i+(2-i%2)}:
  // (0 1 2), (1 3 2), (2 3 4); fan triangle i {v_i+1, v_i+2, v_0}: (1 2 0), (2 3 0), (3 4 0).
  for (const int mode : {5, 6}) {
    GltfBuilder b;
    const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, "VEC3");
    add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}, {"mode", mode}});
    const world::TriangleMesh mesh = mesh_of(load(b));
    INFO("mode " << mode);
    CHECK(mesh.indices == (mode == 5 ? std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}
                                     : std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  }
}

TEST_CASE("points and lines are skipped with one warning, a mesh of them draws nothing", "[gltf][mesh]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}, {"mode", 0}});
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}, {"mode", 1}});
  const Asset asset = load(b);
  CHECK(asset.meshes[0] == nullptr);
  CHECK(asset.meshes[1] == nullptr);
  CHECK(asset.warnings == std::vector<std::string>{"points and lines are not drawn (pace draws triangles)"});
}

TEST_CASE("a buffer in a data: URI, in a .bin beside the .gltf, and in a .glb read the same", "[gltf][buffer]") {
  GltfBuilder b;
  add_triangle(b);
  const pace::test::ScratchDirectory scratch;
  b.write_gltf(scratch.file("beside.gltf"), "beside data.bin");  // a space, written %20 in the URI below
  nlohmann::json with_escape = b.finished("beside%20data.bin");
  pace::test::write_text(scratch.file("beside.gltf"), with_escape.dump());
  GltfBuilder::write_bytes(scratch.file("binary.glb"), b.glb());
  const std::vector<glm::vec3> expected{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK(mesh_of(load(b)).positions == expected);
  CHECK(mesh_of(load_gltf(scratch.file("beside.gltf"))).positions == expected);
  CHECK(mesh_of(load_gltf(scratch.file("binary.glb"))).positions == expected);
}

TEST_CASE("a mesh without normals is shaded flat: it keeps none", "[gltf][mesh]") {
  GltfBuilder b;
  add_triangle(b);
  CHECK(mesh_of(load(b)).normals.empty());
}
