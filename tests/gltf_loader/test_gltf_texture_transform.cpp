// KHR_texture_transform and KHR_materials_emissive_strength from a glTF file to a rendered pixel:
// what the loader reads, and the colour pace draws, against values worked out by hand from the
// extensions' specifications and the 2x2 test image (sRGB decoded by the IEC 61966-2-1 formula
// written out here, not by pace's).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "gltf_test_support.h"
#include "pace/trace/renderer.h"
#include "render_test_support.h"

using namespace pace::gltf;
using namespace pace::gltf::test;
namespace image = pace::image;
namespace world = pace::world;
namespace trace = pace::trace;

namespace {

constexpr double pi = std::numbers::pi;

double srgb_to_linear(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The square [-1, 1]² at z = 0 facing +z, uv (0, 0) at its top-left corner (-1, 1) and (1, 1) at
// its bottom-right, with `material` (a textureInfo on the 2x2 image is `{"index": 0}`).
GltfBuilder textured_square(const nlohmann::json& material) {
  GltfBuilder b;
  const int positions = b.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  const int texcoords = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int indices = b.accessor(b.view(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}), pace::test::u16, 6, "SCALAR");
  add_mesh_node(
      b, {{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", texcoords}}}, {"indices", indices}, {"material", 0}});
  b.document["images"] = {{{"uri", "data:image/png;base64," + tiny_png_base64}}};
  b.document["samplers"] = {{{"magFilter", 9728}}};  // NEAREST: each pixel one texel
  b.document["textures"] = {{{"source", 0}, {"sampler", 0}}};
  b.document["materials"] = {material};
  return b;
}

// The asset's one mesh drawn 2x2 through an orthographic camera showing the square: pixel (i, j)
// has its centre at uv ((2i + 1) / 4, (2j + 1) / 4), the centre of texel (i, j).
image::Image render_asset(const Asset& asset, const std::vector<world::Light>& lights) {
  trace::Renderer renderer({asset.meshes.at(0)->rest}, {2, 2, 1, 1, 0});
  world::FrameDescription frame;
  frame.camera.projection = world::CameraPose::Projection::orthographic;
  frame.camera.position = {0, 0, 10};
  frame.camera.view_height = 2;
  frame.instances = {pace::test::instance_at(0, {0, 0, 0}, {1, 1, 1})};
  frame.lights = lights;
  return renderer.render(frame);
}

void check_rgb(glm::vec3 actual, glm::dvec3 expected) {
  CHECK(actual.r == Approx(expected.r).margin(1e-5));
  CHECK(actual.g == Approx(expected.g).margin(1e-5));
  CHECK(actual.b == Approx(expected.b).margin(1e-5));
}

nlohmann::json transformed(const nlohmann::json& transform) {
  return {{"index", 0}, {"extensions", {{"KHR_texture_transform", transform}}}};
}

}  // namespace

TEST_CASE("KHR_texture_transform: offset, rotation and scale of each textureInfo are read", "[gltf][material]") {
  const Asset asset = load(textured_square(
      {{"pbrMetallicRoughness",
        {{"baseColorTexture", transformed({{"offset", {0.5, -0.25}}, {"rotation", 0.75}, {"scale", {2, 3}}})}}},
       {"emissiveTexture", transformed({{"rotation", -1}})}}));
  const world::Material& material = asset.meshes.at(0)->rest.materials.at(0);
  CHECK(material.base_color_uv == world::UvTransform{{0.5f, -0.25f}, 0.75f, {2, 3}});
  CHECK(material.emissive_uv == world::UvTransform{{0, 0}, -1, {1, 1}});
  CHECK(asset.warnings.empty());
}

TEST_CASE("KHR_texture_transform's texCoord replaces the textureInfo's, and a set other than 0 warns at its pointer",
          "[gltf][material]") {
  nlohmann::json info = transformed({{"texCoord", 0}});
  info["texCoord"] = 1;
  CHECK(load(textured_square({{"pbrMetallicRoughness", {{"baseColorTexture", info}}}})).warnings.empty());
  info = transformed({{"texCoord", 1}});
  CHECK(load(textured_square({{"emissiveTexture", info}})).warnings ==
        std::vector<std::string>{"/materials/0/emissiveTexture/extensions/KHR_texture_transform/texCoord: TEXCOORD_1 "
                                 "is not read (pace reads TEXCOORD_0 only); the texture is read at TEXCOORD_0"});
}

TEST_CASE("KHR_texture_transform: an offset or scale not of 2 numbers is refused by JSON pointer", "[gltf][errors]") {
  GltfBuilder b = textured_square({{"emissiveTexture", transformed({{"scale", {1, 2, 3}}})}});
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /materials/0/emissiveTexture/extensions/KHR_texture_transform/scale: expected 2 numbers, got 3");
  b = textured_square({{"emissiveTexture", transformed({{"offset", {1, "2"}}})}});
  CHECK(error_of([&] { load(b); }) ==
        "memory.gltf: /materials/0/emissiveTexture/extensions/KHR_texture_transform/offset/1: expected a number, got "
        "the string \"2\"");
}

TEST_CASE("a rendered texture transform: rotation pi/2 and offset (0, 1) show texel (j, 1 - i) at pixel (i, j)",
          "[gltf][material][render]") {
  // uv' = (0, 1) + R(pi/2) (u, v) = (v, 1 - u) (R's rows: cos, sin; -sin, cos, as the extension's
  // example reads): pixel (i, j) at ((2i + 1) / 4, (2j + 1) / 4) reads u' = (2j + 1) / 4,
  // v' = (2 (1 - i) + 1) / 4, the centre of texel (j, 1 - i). The image's texels: (0, 0) red,
  // (1, 0) green, (0, 1) blue, (1, 1) grey 188 (alpha is not read: OPAQUE).
  const Asset asset =
      load(textured_square({{"pbrMetallicRoughness",
                             {{"baseColorFactor", {0.5, 1, 1, 1}},
                              {"baseColorTexture", transformed({{"offset", {0, 1}}, {"rotation", pi / 2}})}}}}));
  const image::Image image = render_asset(asset, {pace::test::ambient_light(1)});
  const double grey = srgb_to_linear(188);
  check_rgb(image.pixel(0, 0), {0, 0, 1});                 // texel (0, 1): blue
  check_rgb(image.pixel(1, 0), {0.5, 0, 0});               // texel (0, 0): red x 0.5
  check_rgb(image.pixel(0, 1), {0.5 * grey, grey, grey});  // texel (1, 1): grey
  check_rgb(image.pixel(1, 1), {0, 1, 0});                 // texel (1, 0): green
}

TEST_CASE("KHR_materials_emissive_strength multiplies the emission drawn: factor x strength x texel",
          "[gltf][material][render]") {
  // In the dark only emission is drawn. Scale (-1, 1) and offset (1, 0) mirror u: pixel (i, j) reads
  // texel (1 - i, j); pixel (1, 1) reads texel (0, 1), blue: (0.1, 0.2, 0.3) x 4 x (0, 0, 1).
  const Asset asset =
      load(textured_square({{"emissiveFactor", {0.1, 0.2, 0.3}},
                            {"emissiveTexture", transformed({{"offset", {1, 0}}, {"scale", {-1, 1}}})},
                            {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}));
  const image::Image image = render_asset(asset, {});
  check_rgb(image.pixel(0, 0), {0, 0.2 * 4, 0});  // texel (1, 0): green
  check_rgb(image.pixel(1, 0), {0.4, 0, 0});      // texel (0, 0): red
  check_rgb(image.pixel(1, 1), {0, 0, 0.3 * 4});  // texel (0, 1): blue
  const double grey = srgb_to_linear(188);
  check_rgb(image.pixel(0, 1), {0.4 * grey, 0.8 * grey, 1.2 * grey});  // texel (1, 1)
}
