// Bad glTF input: each case must throw one AssetError naming the file and the JSON pointer (or the
// GLB place), and never read past a buffer (these run under AddressSanitizer in CI).
#include <catch2/catch.hpp>

#include "gltf_test_support.h"

using namespace pace::gltf;
using namespace pace::gltf::test;
using Catch::Contains;
using Catch::StartsWith;
using pace::test::f32;
using pace::test::u16;
using pace::test::u8;

namespace {

// A valid triangle asset to break.
GltfBuilder triangle() {
  GltfBuilder b;
  add_triangle(b);
  return b;
}

std::string error_of_document(const nlohmann::json& document) {
  return error_of([&] { load_text(document.dump()); });
}

std::string error_of_bytes(const std::vector<std::uint8_t>& bytes, const std::string& file = "memory.glb") {
  return error_of([&] { parse_gltf(bytes, file, {24, false}); });
}

}  // namespace

TEST_CASE("broken JSON names line and column", "[gltf][bad]") {
  CHECK_THAT(error_of([] { load_text("{\"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [}", "broken.gltf"); }),
             StartsWith("broken.gltf: 2:13: invalid JSON: syntax error"));
  CHECK_THAT(error_of([] { load_text("", "empty.gltf"); }), StartsWith("empty.gltf: 1:1: invalid JSON"));
  CHECK(error_of([] { load_text("[1, 2]"); }) == "memory.gltf: /: expected an object, got an array of 2");
  CHECK(error_of([] { load_text("{}"); }) == "memory.gltf: /: missing required key \"asset\" (not a glTF 2.0 file?)");
  CHECK(error_of([] { load_text(R"({"asset": {"version": "1.0"}})"); }) ==
        "memory.gltf: /asset/version: glTF version \"1.0\"; pace reads glTF 2.x");
}

TEST_CASE("truncated and malformed GLB containers are refused at their place", "[gltf][bad]") {
  const std::vector<std::uint8_t> glb = triangle().glb();
  const std::vector<std::uint8_t> cut(glb.begin(), glb.end() - 10);
  CHECK(error_of_bytes(cut) == "memory.glb: GLB header: truncated: the header declares " + std::to_string(glb.size()) +
                                   " bytes but the file has " + std::to_string(cut.size()));
  CHECK_THAT(error_of_bytes({'g', 'l', 'T', 'F', 2, 0}), Contains("GLB header: truncated: 6 bytes"));
  std::vector<std::uint8_t> version = glb;
  version[4] = 1;
  CHECK_THAT(error_of_bytes(version), Contains("GLB header: version 1; pace reads binary glTF version 2"));
  // The JSON chunk claiming more bytes than there are (and the header agreeing with the file).
  std::vector<std::uint8_t> long_json = glb;
  long_json[12] = 0xFF, long_json[13] = 0xFF;
  CHECK_THAT(error_of_bytes(long_json), Contains("GLB chunk 0 (byte 12): truncated: the JSON chunk declares"));
  // The BIN chunk claiming more.
  std::vector<std::uint8_t> long_bin = glb;
  const std::size_t json_length = glb[12] | glb[13] << 8;
  long_bin[20 + json_length + 1] = 0x7F;
  CHECK_THAT(error_of_bytes(long_bin), Contains("truncated: the BIN chunk declares"));
}

TEST_CASE("accessors and buffer views out of range are refused before any read", "[gltf][bad]") {
  GltfBuilder b = triangle();  // accessor 0: 3 VEC3 floats = 36 bytes in buffer view 0
  nlohmann::json d = nlohmann::json::parse(b.gltf_with_data_uri());
  nlohmann::json bad = d;
  bad["accessors"][0]["count"] = 4;
  CHECK(error_of_document(bad) ==
        "memory.gltf: /accessors/0: 4 elements of 12 bytes, 12 apart from byte 0, do not fit in buffer view 0 (36 "
        "bytes)");
  bad = d;
  bad["accessors"][0]["byteOffset"] = 4;
  CHECK_THAT(error_of_document(bad),
             Contains("/accessors/0: 3 elements of 12 bytes, 12 apart from byte 4, do not fit"));
  bad = d;
  bad["bufferViews"][0]["byteLength"] = 40;
  CHECK(error_of_document(bad) == "memory.gltf: /bufferViews/0: bytes 0 to 40 are past the end of buffer 0 (36 bytes)");
  bad = d;
  bad["bufferViews"][0]["buffer"] = 3;
  CHECK(error_of_document(bad) == "memory.gltf: /bufferViews/0/buffer: expected a whole number from 0 to 0, got 3");
  bad = d;
  // Beyond 2^64: found by fuzz_gltf_loader (casting it to an integer was undefined behaviour).
  bad["bufferViews"][0]["byteLength"] = 5.55556e+48;
  CHECK_THAT(error_of_document(bad), Contains("/bufferViews/0/byteLength: expected a whole number from"));
  bad = d;
  bad["accessors"][0]["bufferView"] = 9;
  CHECK(error_of_document(bad) == "memory.gltf: /accessors/0/bufferView: buffer view 9 does not exist (there are 1)");
  bad = d;
  bad["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 5;
  CHECK_THAT(error_of_document(bad), Contains("/meshes/0/primitives/0/attributes/POSITION: accessor 5 does not exist"));
  bad = d;
  bad["accessors"][0]["componentType"] = 5124;
  CHECK_THAT(error_of_document(bad), Contains("/accessors/0/componentType: 5124 is not a glTF 2.0 accessor component"));
  bad = d;
  bad["accessors"][0]["type"] = "VEC2";
  CHECK(error_of_document(bad) ==
        "memory.gltf: /accessors/0: used at /meshes/0/primitives/0/attributes/POSITION as VEC3, but it is VEC2");
  bad = d;
  bad["bufferViews"][0]["byteStride"] = 8;
  CHECK_THAT(error_of_document(bad), Contains("/accessors/0: its buffer view's byteStride 8 is less than its 12-byte"));
  bad = d;
  bad["buffers"][0]["byteLength"] = 40;
  CHECK(error_of_document(bad) == "memory.gltf: /buffers/0: the data: URI holds 36 bytes but byteLength is 40");
}

TEST_CASE("an index past the vertex count names the index accessor", "[gltf][bad]") {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int indices = b.accessor(b.view(std::vector<std::uint16_t>{0, 1, 3}), u16, 3, "SCALAR");
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}, {"indices", indices}});
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /accessors/1: index 2 is 3, past the 3 vertices of /meshes/0/primitives/0");
}

TEST_CASE("sparse accessors out of order or out of range are refused", "[gltf][bad]") {
  GltfBuilder b;
  const int base = b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int sparse_indices = b.view(std::vector<std::uint16_t>{2, 1});
  const int sparse_values = b.view(std::vector<float>{5, 0, 0, 7, 7, 0});
  const int positions = b.accessor(base, f32, 3, "VEC3",
                                   {{"sparse",
                                     {{"count", 2},
                                      {"indices", {{"bufferView", sparse_indices}, {"componentType", u16}}},
                                      {"values", {{"bufferView", sparse_values}}}}}});
  add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}});
  CHECK_THAT(error_of([&] { load(b); }),
             Contains("/accessors/0/sparse/indices: index 1 is 1: sparse indices must increase"));
  b.document["accessors"][0]["sparse"]["count"] = 3;
  CHECK_THAT(error_of([&] { load(b); }), Contains("/accessors/0/sparse/indices: 3 indices from byte 0 do not fit"));
}

TEST_CASE("a missing .bin or image names the buffer or image and the file looked for", "[gltf][bad]") {
  const pace::test::ScratchDirectory scratch;
  GltfBuilder b = triangle();
  pace::test::write_text(scratch.file("a.gltf"), b.finished("a.bin").dump());
  CHECK(error_of([&] { load_gltf(scratch.file("a.gltf")); }) ==
        scratch.file("a.gltf") + ": /buffers/0/uri: file \"" + scratch.file("a.bin") + "\" not found");
  b.write_gltf(scratch.file("a.gltf"), "a.bin");
  nlohmann::json d = b.finished("a.bin");
  d["images"] = {{{"uri", "missing%20texture.png"}}};
  pace::test::write_text(scratch.file("a.gltf"), d.dump());
  CHECK(error_of([&] { load_gltf(scratch.file("a.gltf")); }) ==
        scratch.file("a.gltf") + ": /images/0/uri: file \"" + scratch.file("missing texture.png") + "\" not found");
  // A .bin shorter than its byteLength.
  GltfBuilder::write_bytes(scratch.file("a.bin"), {1, 2, 3});
  pace::test::write_text(scratch.file("a.gltf"), b.finished("a.bin").dump());
  CHECK_THAT(error_of([&] { load_gltf(scratch.file("a.gltf")); }),
             Contains("/buffers/0: \"" + scratch.file("a.bin") + "\" has 3 bytes, fewer than its byteLength 36"));
  CHECK_THAT(error_of([&] { load_gltf(scratch.file("none.glb")); }), Contains("none.glb: no such file"));
  // URLs are not fetched; in memory (the fuzzer) no file is read at all.
  d = b.finished("https://example.com/a.bin");
  CHECK_THAT(error_of_document(d),
             Contains("/buffers/0/uri: \"https://example.com/a.bin\": pace reads files beside the "
                      "asset, not URLs"));
  CHECK_THAT(error_of_document(b.finished("a.bin")),
             Contains("/buffers/0/uri: \"a.bin\": external files are not read"));
}

TEST_CASE("a required extension pace lacks is refused by name", "[gltf][bad]") {
  nlohmann::json d = nlohmann::json::parse(triangle().gltf_with_data_uri());
  for (const std::string name : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_texture_basisu"}) {
    d["extensionsRequired"] = {"KHR_lights_punctual", name};
    CHECK_THAT(error_of_document(d),
               StartsWith("memory.gltf: /extensionsRequired/1: the file requires extension \"" + name + "\""));
  }
  d["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_materials_emissive_strength"};
  CHECK(error_of_document(d).empty());
}

TEST_CASE("broken hierarchies are refused at the node", "[gltf][bad]") {
  GltfBuilder b = triangle();
  b.add("nodes", {{"name", "a"}, {"children", {2}}});
  b.add("nodes", {{"name", "b"}, {"children", {1}}});
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /nodes/1: its chain of parents comes back to it (a cycle)");
  b.document["nodes"][2]["children"] = {0};
  b.document["nodes"][1]["children"] = {0};
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /nodes/2/children/0: node 0 is already a child of node 1 (a node has one parent)");
  b.document["nodes"][2]["children"] = nlohmann::json::array();
  b.document["scenes"][0]["nodes"] = {0};
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /scenes/0/nodes/0: node 0 is not a root node: it is a child of node 1");
  b.document["nodes"][1]["children"] = {7};
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /nodes/1/children/0: node 7 does not exist (there are 3)");
  b.document["nodes"][1]["children"] = nlohmann::json::array();
  b.document["nodes"][0]["rotation"] = {0, 0, 0, 0};
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /nodes/0/rotation: expected a unit quaternion, got one of length 0");
}

TEST_CASE("bad animation samplers are refused at the sampler or its accessor", "[gltf][bad]") {
  GltfBuilder b = triangle();
  const int times = b.floats({0, 1, 1}, "SCALAR");
  const int values = b.floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
  b.add("animations", {{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
                       {"samplers", {{{"input", times}, {"output", values}}}}});
  CHECK_THAT(error_of([&] { load(b); }),
             StartsWith("memory.gltf: /accessors/1: key 2 at 1 s is not after key 1 at 1 s"));
  b.document["accessors"][1]["count"] = 2;
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /animations/0/samplers/0/output: accessor 2 holds 9 numbers; 2 keys of VEC3 need 6");
  b.document["animations"][0]["samplers"][0]["interpolation"] = "CUBIC";
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /animations/0/samplers/0/interpolation: unknown value \"CUBIC\" "
        "(expected LINEAR, STEP or CUBICSPLINE)");
  b.document["animations"][0]["samplers"][0]["interpolation"] = "LINEAR";
  b.document["animations"][0]["channels"][0]["target"]["path"] = "weights";
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /animations/0/channels/0/target: animates the morph weights of node "
        "0, whose mesh has no morph targets");
  b.document["animations"][0]["channels"][0]["target"]["path"] = "translation";
  b.document["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  CHECK_THAT(error_of([&] { load(b); }), Contains("/animations/0/channels/0/target/node: node 0 has a matrix"));
}

TEST_CASE("bad cameras, lights and skins are refused", "[gltf][bad]") {
  GltfBuilder b = triangle();
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0}, {"znear", 0.1}}}});
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /cameras/0/perspective/yfov: expected a positive number, got 0");
  b.document["cameras"][0] = {{"type", "fisheye"}};
  CHECK_THAT(error_of([&] { load(b); }), Contains("/cameras/0/type: unknown camera type \"fisheye\""));
  b.document.erase("cameras");
  b.document["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.5}, {"outerConeAngle", 0.4}}}}};
  CHECK_THAT(error_of([&] { load(b); }), Contains("/extensions/KHR_lights_punctual/lights/0/spot: expected 0 ≤ "
                                                  "innerConeAngle < outerConeAngle ≤ π/2"));
  b.document["extensions"].erase("KHR_lights_punctual");
  b.document["nodes"][0]["skin"] = 0;
  b.add("skins", {{"joints", {0}}});
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /nodes/0/skin: mesh 0 has no JOINTS_0 and WEIGHTS_0 to skin");
}

TEST_CASE("images that do not decode name the image", "[gltf][bad]") {
  GltfBuilder b = triangle();
  b.document["images"] = {{{"uri", "data:image/png;base64,iVBORw0KGgoAAAA="}}};
  b.document["textures"] = {{{"source", 0}}};
  b.document["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.document["meshes"][0]["primitives"][0]["material"] = 0;
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /images/0: not a PNG or JPEG image (the image formats of glTF 2.0)");
  // A 2x2 PNG cut after its header (the first 36 bytes of tiny_png_base64).
  b.document["images"][0]["uri"] = "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAGEl=";
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /images/0: cannot decode the image (broken or truncated)");
  // A PNG header claiming 100000 x 100000 pixels is refused before anything is allocated.
  b.document["images"][0]["uri"] = "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgABhqAAAYagCAYAAAA=";
  CHECK_THAT(error_of([&] { load(b); }), Contains("/images/0: the image is 100000x100000, more than"));
  b.document["images"][0]["uri"] = "data:image/png;base64,not base64!";
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /images/0/uri: the data: URI is not well-formed base64");
}

TEST_CASE("numbers beyond a double and deep nesting are refused at their place", "[gltf][bad]") {
  // Found by fuzz_gltf_loader: nlohmann throws out_of_range, not parse_error, for 1e2022.
  CHECK(error_of([] { load_text("{\"asset\": {\"version\": \"2.0\"},\n \"x\": 222222e2022}"); }) ==
        "memory.gltf: 2:7: invalid JSON: number overflow parsing '222222e2022'; expected a finite number");
  const std::string deep =
      "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + std::string(100, '[') + std::string(100, ']') + "}";
  CHECK(error_of([&] { load_text(deep); }) == "memory.gltf: 1:104: invalid JSON: nesting deeper than 64 levels");
  // Brackets in strings do not nest.
  CHECK_THAT(error_of([] {
               load_text("{\"asset\": {\"version\": \"2.0\", \"generator\": \"" + std::string(100, '[') + "\"}}");
             }),
             Catch::Equals(""));
}

TEST_CASE("a wrong JSON type is refused where pace reads it and warned about where it does not", "[gltf][bad]") {
  // Pointers as the Khronos validator names them (TYPE_MISMATCH, INVALID_INDEX, UNRESOLVED_REFERENCE).
  GltfBuilder b = triangle();
  b.document["nodes"][0]["translation"] = {0, "1", 0};
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /nodes/0/translation/1: expected a number, got the string \"1\"");
  b = triangle();
  b.document["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = -1;
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /meshes/0/primitives/0/attributes/POSITION: expected an index (a whole number ≥ 0), got -1");
  b = triangle();
  b.document["materials"] = {{{"doubleSided", "yes"}}};
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /materials/0/doubleSided: expected true or false, got the string \"yes\"");
  b = triangle();
  b.document["materials"] = {{{"emissiveTexture", {{"index", 0}, {"texCoord", -1}}}}};
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /materials/0/emissiveTexture/texCoord: expected an index (a whole number ≥ 0), got -1");
  b = triangle();
  b.document.erase("scenes");
  b.document["scene"] = 0;
  CHECK(error_of([&] { load(b); }) == "memory.gltf: /scene: scene 0 does not exist (the file has no scenes)");

  b = triangle();
  b.document["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", "1"}}}}};
  b.document["samplers"] = {{{"minFilter", nullptr}}};
  b.document["asset"]["generator"] = 3;
  const Asset asset = load(b);
  CHECK(asset.warnings ==
        std::vector<std::string>{
            "/asset/generator: expected a string, got 3; pace does not read it, so it is ignored",
            "/materials/0/pbrMetallicRoughness/metallicFactor: expected a number, got the string \"1\"; pace does not "
            "read it, so it is ignored",
            "/samplers/0/minFilter: expected a whole number, got null; pace does not read it, so it is ignored"});
}
