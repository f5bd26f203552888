// Materials (glTF's, as a Lambert preview sees them): base colour factor × texture (sRGB) × vertex
// colour, emission, texture transforms, alpha MASK and single-sided faces, against values worked
// out by hand. The camera is orthographic and placed so that pixel centres fall on chosen texture
// coordinates; sRGB is decoded by the IEC 61966-2-1 formula written out below, not by pace's own
// function.
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "material_shading.h"
#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

// IEC 61966-2-1: an 8-bit sRGB code to linear light.
double srgb_to_linear(std::uint8_t code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The square [-1, 1]² at z = 0, front (counter-clockwise) towards +z, texture coordinates (0, 0)
// at its top-left corner (-1, 1) and (1, 1) at its bottom-right (1, -1).
Prototype textured_square(Material material) {
  Prototype prototype;
  prototype.name = "square";
  prototype.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  prototype.mesh.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  prototype.mesh.indices = {0, 1, 2, 0, 2, 3};
  prototype.materials = {std::move(material)};
  return prototype;
}

// An orthographic camera on +z (or −z) looking at the origin, showing [-1, 1]² in `side` pixels:
// pixel (i, j) has its centre at x = -1 + (2i + 1) / side, y = 1 - (2j + 1) / side.
CameraPose square_view(double z = 10) {
  CameraPose pose;
  pose.projection = CameraPose::Projection::orthographic;
  pose.position = {0, 0, z};
  pose.look_at = {0, 0, 0};
  pose.view_height = 2;
  return pose;
}

// A 4 x 4 texture with codes chosen to cover both branches of the sRGB curve.
std::shared_ptr<Texture> test_texture() {
  auto texture = std::make_shared<Texture>();
  texture->width = 4;
  texture->height = 4;
  texture->name = "test";
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const int k = 4 * j + i;
      texture->rgba.push_back(static_cast<std::uint8_t>(k * 17));        // 0 .. 255
      texture->rgba.push_back(static_cast<std::uint8_t>(255 - k * 13));  // 255 .. 60
      texture->rgba.push_back(static_cast<std::uint8_t>((k * 37) % 256));
      texture->rgba.push_back(255);
    }
  }
  return texture;
}

std::uint8_t code(const Texture& texture, int i, int j, int channel) {
  return texture.rgba[static_cast<std::size_t>(4 * (4 * j + i) + channel)];
}

Image render_square(const Prototype& prototype, int side, const std::vector<Light>& lights,
                    glm::dvec3 color = {1, 1, 1}, double camera_z = 10) {
  Renderer renderer({prototype}, {side, side, 1, 1, 0});
  FrameDescription frame;
  frame.camera = square_view(camera_z);
  frame.instances = {instance_at(0, {0, 0, 0}, color)};
  frame.lights = lights;
  return renderer.render(frame);
}

void check_rgb(glm::vec3 actual, glm::dvec3 expected, double tolerance = 2e-6) {
  CHECK(actual.r == Approx(expected.r).margin(tolerance));
  CHECK(actual.g == Approx(expected.g).margin(tolerance));
  CHECK(actual.b == Approx(expected.b).margin(tolerance));
}

}  // namespace

TEST_CASE("a textured square under ambient light 1: pixel = sRGB texel x factor x vertex colour",
          "[render][material]") {
  Material material;
  material.base_color = {0.5f, 0.8f, 1.0f, 1.0f};
  material.base_color_texture = test_texture();
  const Texture& texture = *material.base_color_texture;
  Prototype square = textured_square(material);

  SECTION("pixel centres on texel centres: each pixel is one texel") {
    const Image image = render_square(square, 4, {ambient_light(1)});
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) {
        INFO("pixel " << i << ", " << j);
        check_rgb(image.pixel(i, j),
                  {srgb_to_linear(code(texture, i, j, 0)) * 0.5, srgb_to_linear(code(texture, i, j, 1)) * 0.8,
                   srgb_to_linear(code(texture, i, j, 2))});
        CHECK(image.alpha(i, j) == 1.0f);
      }
    }
  }
  SECTION("twice the resolution: bilinear between texel centres, wrapping round at the edges (repeat)") {
    // Pixel i of 8 is at u = (2i + 1) / 16, texel coordinate 4u - 1/2 = (2i - 1) / 4: pixel 0 sits a
    // quarter texel left of texel 0's centre, so it mixes 3/4 of texel 0 with 1/4 of texel 3 (repeat).
    const Image image = render_square(square, 8, {ambient_light(1)});
    const auto linear = [&](int i, int j, int c) { return srgb_to_linear(code(texture, (i + 4) % 4, (j + 4) % 4, c)); };
    const auto expected = [&](int px, int py, int c) {
      const double x = (2 * px - 1) / 4.0, y = (2 * py - 1) / 4.0;
      const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
      const double wx = x - i, wy = y - j;
      return (1 - wy) * ((1 - wx) * linear(i, j, c) + wx * linear(i + 1, j, c)) +
             wy * ((1 - wx) * linear(i, j + 1, c) + wx * linear(i + 1, j + 1, c));
    };
    for (const glm::ivec2 p :
         {glm::ivec2{0, 0}, glm::ivec2{1, 0}, glm::ivec2{7, 3}, glm::ivec2{4, 7}, glm::ivec2{3, 5}}) {
      INFO("pixel " << p.x << ", " << p.y);
      check_rgb(image.pixel(p.x, p.y),
                {expected(p.x, p.y, 0) * 0.5, expected(p.x, p.y, 1) * 0.8, expected(p.x, p.y, 2)});
    }
    // Pixel (0, 0) by hand: 9/16 texel (0,0) + 3/16 (3,0) + 3/16 (0,3) + 1/16 (3,3).
    const double red = (9 * linear(0, 0, 0) + 3 * linear(3, 0, 0) + 3 * linear(0, 3, 0) + linear(3, 3, 0)) / 16;
    CHECK(image.pixel(0, 0).r == Approx(red * 0.5).margin(2e-6));
  }
  SECTION("vertex colours and the instance colour multiply") {
    square.mesh.colors.assign(4, glm::vec4(0.25f, 0.5f, 1.0f, 1.0f));
    const Image image = render_square(square, 4, {ambient_light(1)}, {0.5, 1, 1});
    check_rgb(image.pixel(2, 1),
              {srgb_to_linear(code(texture, 2, 1, 0)) * 0.5 * 0.25 * 0.5,
               srgb_to_linear(code(texture, 2, 1, 1)) * 0.8 * 0.5, srgb_to_linear(code(texture, 2, 1, 2))});
  }
  SECTION("a linear (non-colour) texture is read as stored") {
    auto linear_texture = std::make_shared<Texture>(texture);
    linear_texture->srgb = false;
    square.materials[0].base_color_texture = linear_texture;
    const Image image = render_square(square, 4, {ambient_light(1)});
    CHECK(image.pixel(3, 2).r == Approx(code(texture, 3, 2, 0) / 255.0 * 0.5).margin(2e-6));
  }
}

TEST_CASE("emission is added to reflected light: factor x emissive texture", "[render][material]") {
  Material material;
  material.base_color = {0.5f, 0.5f, 0.5f, 1.0f};
  material.emissive = {0.2f, 0.4f, 1.0f};
  SECTION("without a texture, in the dark: the factor") {
    const Image image = render_square(textured_square(material), 4, {});
    check_rgb(image.pixel(1, 1), {0.2, 0.4, 1.0});
  }
  SECTION("with a texture, under ambient 0.5: albedo x 0.5 + factor x sRGB texel") {
    material.emissive_texture = test_texture();
    const Texture& texture = *material.emissive_texture;
    const Image image = render_square(textured_square(material), 4, {ambient_light(0.5)});
    for (const glm::ivec2 p : {glm::ivec2{0, 0}, glm::ivec2{3, 1}, glm::ivec2{2, 3}}) {
      check_rgb(image.pixel(p.x, p.y), {0.25 + 0.2 * srgb_to_linear(code(texture, p.x, p.y, 0)),
                                        0.25 + 0.4 * srgb_to_linear(code(texture, p.x, p.y, 1)),
                                        0.25 + 1.0 * srgb_to_linear(code(texture, p.x, p.y, 2))});
    }
  }
}

TEST_CASE("uv_matrix is KHR_texture_transform's T * R * S: hand-worked coordinates", "[render][material]") {
  const auto at = [](const UvTransform& transform, glm::vec2 uv) { return uv_matrix(transform) * glm::vec3(uv, 1); };
  const auto check_uv = [](glm::vec2 actual, double u, double v) {
    CHECK(actual.x == Approx(u).margin(1e-6));
    CHECK(actual.y == Approx(v).margin(1e-6));
  };
  const float pi = static_cast<float>(std::acos(-1.0));
  SECTION("the identity by default") { check_uv(at({}, {0.3f, 0.7f}), 0.3, 0.7); }
  SECTION("the spec's example: offset [0, 1], rotation pi/2, scale [0.5, 0.5] show the lower left quadrant") {
    // "only the lower left quadrant of the source image, rotated clockwise 90°" ((0, 0) is the
    // image's top-left corner): the corners of the unit square go to u in [0, 0.5], v in [0.5, 1],
    // the top-left one to the bottom-left corner and the top-right one to the top-left (clockwise).
    const UvTransform example{{0, 1}, pi / 2, {0.5f, 0.5f}};
    check_uv(at(example, {0, 0}), 0, 1);
    check_uv(at(example, {1, 0}), 0, 0.5);
    check_uv(at(example, {1, 1}), 0.5, 0.5);
    check_uv(at(example, {0, 1}), 0.5, 1);
  }
  SECTION("rotation pi/2 takes (1, 0) to (0, -1) and (0, 1) to (1, 0) (R's rows: cos, sin; -sin, cos)") {
    const UvTransform quarter{{0, 0}, pi / 2, {1, 1}};
    check_uv(at(quarter, {1, 0}), 0, -1);
    check_uv(at(quarter, {0, 1}), 1, 0);
  }
  SECTION("rotation pi/6: (1, 0) to (cos 30°, -sin 30°) = (sqrt(3)/2, -1/2)") {
    check_uv(at({{0, 0}, pi / 6, {1, 1}}, {1, 0}), std::sqrt(3.0) / 2, -0.5);
  }
  SECTION("scale first, then rotate, then offset: (1, 1) scaled (2, 3), turned pi/2, moved (0.5, 0.25)") {
    // S: (2, 3); R(pi/2): (x, y) -> (y, -x) = (3, -2); T: (3 + 0.5, -2 + 0.25).
    check_uv(at({{0.5f, 0.25f}, pi / 2, {2, 3}}, {1, 1}), 3.5, -1.75);
  }
}

TEST_CASE("a texture transform moves where the base colour and emissive textures are read", "[render][material]") {
  // Pixel (i, j) of 4 sits at uv ((2i + 1) / 8, (2j + 1) / 8), the centre of texel (i, j).
  Material material;
  material.base_color_texture = test_texture();
  const Texture& texture = *material.base_color_texture;
  SECTION("rotation pi/2 and offset (0, 1): uv' = (v, 1 - u), so pixel (i, j) shows texel (j, 3 - i)") {
    // u' = (2j + 1) / 8, v' = 1 - (2i + 1) / 8 = (2 (3 - i) + 1) / 8.
    material.base_color_uv = {{0, 1}, static_cast<float>(std::acos(-1.0) / 2), {1, 1}};
    const Image image = render_square(textured_square(material), 4, {ambient_light(1)});
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) {
        INFO("pixel " << i << ", " << j);
        check_rgb(image.pixel(i, j),
                  {srgb_to_linear(code(texture, j, 3 - i, 0)), srgb_to_linear(code(texture, j, 3 - i, 1)),
                   srgb_to_linear(code(texture, j, 3 - i, 2))},
                  1e-5);
      }
    }
  }
  SECTION("the emissive texture has its own: scale (-1, 1), offset (1, 0) mirrors u, in the dark") {
    // u' = 1 - u = (2 (3 - i) + 1) / 8: pixel (i, j) shows texel (3 - i, j); the base colour is not lit.
    material.emissive = {1, 0.5f, 0.25f};
    material.emissive_texture = material.base_color_texture;
    material.emissive_uv = {{1, 0}, 0, {-1, 1}};
    const Image image = render_square(textured_square(material), 4, {});
    for (const glm::ivec2 p : {glm::ivec2{0, 0}, glm::ivec2{1, 2}, glm::ivec2{3, 3}}) {
      INFO("pixel " << p.x << ", " << p.y);
      check_rgb(image.pixel(p.x, p.y),
                {srgb_to_linear(code(texture, 3 - p.x, p.y, 0)), 0.5 * srgb_to_linear(code(texture, 3 - p.x, p.y, 1)),
                 0.25 * srgb_to_linear(code(texture, 3 - p.x, p.y, 2))},
                1e-5);
    }
  }
}

namespace {

// A MASK material whose texture is opaque in its left column and transparent in its right one
// (nearest sampling): the square's x < 0 half is there, its x > 0 half is not.
Material half_masked(float cutoff = 0.5f) {
  auto texture = std::make_shared<Texture>();
  texture->width = 2;
  texture->height = 1;
  texture->nearest = true;
  texture->rgba = {255, 255, 255, 255, 255, 255, 255, 0};
  Material material;
  material.base_color = {1, 1, 1, 0.8f};  // alpha: 0.8 on the left, 0 on the right
  material.base_color_texture = texture;
  material.alpha_mode = Material::AlphaMode::mask;
  material.alpha_cutoff = cutoff;
  return material;
}

}  // namespace

TEST_CASE("alpha MASK: below the cutoff the surface is not there, for camera and shadow rays", "[render][material]") {
  SECTION("the background shows through the masked half, with alpha 0") {
    const Image image = render_square(textured_square(half_masked()), 4, {ambient_light(1)}, {0.5, 0.5, 0.5});
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 2; ++i) {
        check_rgb(image.pixel(i, j), {0.5, 0.5, 0.5});
        CHECK(image.alpha(i, j) == 1.0f);
        CHECK(image.pixel(i + 2, j) == glm::vec3(0.0f));
        CHECK(image.alpha(i + 2, j) == 0.0f);
      }
    }
  }
  SECTION("a cutoff above the opaque half's alpha (0.8) masks it too") {
    const Image image = render_square(textured_square(half_masked(0.9f)), 4, {ambient_light(1)});
    for (int i = 0; i < 4; ++i) CHECK(image.alpha(i, 2) == 0.0f);
  }
  SECTION("an object behind shows through the masked half") {
    Renderer renderer({textured_square(half_masked()), make_plane({10, 10})}, {4, 4, 1, 1, 0});
    FrameDescription frame;
    frame.camera = square_view();
    glm::dmat4 behind = glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0, -1}), M_PI / 2, {1, 0, 0});  // faces +z
    Instance back = instance_at(1, {0, 0, 0}, {0.3, 0.6, 0.9});
    back.transform_open = back.transform_close = behind;
    frame.instances = {instance_at(0, {0, 0, 0}, {0.5, 0.5, 0.5}), back};
    frame.lights = {ambient_light(1)};
    const Image image = renderer.render(frame);
    check_rgb(image.pixel(0, 1), {0.5, 0.5, 0.5});
    check_rgb(image.pixel(3, 1), {0.3, 0.6, 0.9});
    CHECK(image.alpha(3, 1) == 1.0f);
  }
  SECTION("light passes through the masked half to the floor") {
    // The square lies flat at height 1 (its +z front turned up), over a white floor; a directional
    // light comes down at 45° travelling +x. The opaque half (x in [-1, 0]) casts its shadow on the
    // floor at x in [0, 1], which the camera above sees through the masked half; the floor at
    // x in [1, 2] would be shadowed by the masked half, were it there. Expected by hand: ambient 0.1
    // everywhere, plus cos 45° where the light arrives.
    Renderer renderer({textured_square(half_masked()), make_plane({20, 20})}, {40, 40, 1, 1, 0});
    FrameDescription frame;
    frame.camera = top_view(4);  // 10 pixels per unit, x from -2 to 2
    Instance square = instance_at(0, {0, 0, 0}, {1, 1, 1});
    square.transform_open = square.transform_close =
        glm::rotate(glm::translate(glm::dmat4(1.0), {0, 1, 0}), -M_PI / 2, {1, 0, 0});
    frame.instances = {square, instance_at(1, {0, 0, 0}, {1, 1, 1})};
    Light sun;
    sun.type = Light::Type::directional;
    sun.direction = {1, -1, 0};
    frame.lights = {ambient_light(0.1), sun};
    const Image image = renderer.render(frame);
    const double lit = 0.1 + std::sqrt(0.5);
    // Columns: x = -2 + (i + 0.5) / 10. Row 20 is z = -0.05, inside the square (z in [-1, 1]).
    CHECK(image.pixel(25, 20).r == Approx(0.1).margin(1e-5));                  // x = 0.55: through the mask, in shadow
    CHECK(image.pixel(35, 20).r == Approx(lit).margin(1e-5));                  // x = 1.55: the masked half casts none
    CHECK(image.pixel(5, 20).r == Approx(0.1 + std::sqrt(0.5)).margin(1e-5));  // x = -1.45: open floor
    check_rgb(image.pixel(12, 20), {0.1 + std::sqrt(0.5), 0.1 + std::sqrt(0.5), 0.1 + std::sqrt(0.5)},
              1e-5);  // the square
  }
  SECTION("the same image on 1 and 2 threads, byte for byte") {
    Prototype square = textured_square(half_masked());
    Renderer one({square}, {64, 64, 4, 1, 0});
    Renderer two({square}, {64, 64, 4, 2, 0});
    FrameDescription frame;
    frame.camera = square_view();
    frame.camera.projection = CameraPose::Projection::perspective;
    frame.instances = {instance_at(0, {0.1, 0.2, 0}, {1, 1, 1})};
    frame.lights = {ambient_light(1)};
    CHECK(one.render(frame).rgba == two.render(frame).rgba);
  }
}

TEST_CASE("single-sided faces: the back is not there, double-sided ones show both sides", "[render][material]") {
  Material one_side;
  one_side.base_color = {0.5f, 0.5f, 0.5f, 1.0f};
  one_side.double_sided = false;
  Material both_sides = one_side;
  both_sides.double_sided = true;
  SECTION("seen from the front, both are there") {
    CHECK(render_square(textured_square(one_side), 4, {ambient_light(1)}).alpha(1, 1) == 1.0f);
    CHECK(render_square(textured_square(both_sides), 4, {ambient_light(1)}).alpha(1, 1) == 1.0f);
  }
  SECTION("seen from behind, only the double-sided one") {
    const Image culled = render_square(textured_square(one_side), 4, {ambient_light(1)}, {1, 1, 1}, -10);
    const Image shown = render_square(textured_square(both_sides), 4, {ambient_light(1)}, {1, 1, 1}, -10);
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) {
        CHECK(culled.alpha(i, j) == 0.0f);
        CHECK(shown.alpha(i, j) == 1.0f);
        check_rgb(shown.pixel(i, j), {0.5, 0.5, 0.5});
      }
    }
  }
  SECTION("turned round by its instance, the back faces the camera on +z and is not there") {
    Renderer renderer({textured_square(one_side)}, {4, 4, 1, 1, 0});
    FrameDescription frame;
    frame.camera = square_view();
    Instance turned = instance_at(0, {0, 0, 0});
    turned.transform_open = turned.transform_close = glm::rotate(glm::dmat4(1.0), M_PI, {0, 1, 0});
    frame.instances = {turned};
    frame.lights = {ambient_light(1)};
    CHECK(renderer.render(frame).alpha(1, 1) == 0.0f);
  }
  SECTION("a single-sided face still casts its shadow, whichever side the light meets (as in Blender)") {
    // The square at height 1 facing down (its back up) over a floor, light from straight above:
    // the camera above sees the floor through the square, in the square's shadow.
    Renderer renderer({textured_square(one_side), make_plane({20, 20})}, {40, 40, 1, 1, 0});
    FrameDescription frame;
    frame.camera = top_view(4);
    Instance square = instance_at(0, {0, 0, 0}, {1, 1, 1});
    square.transform_open = square.transform_close =
        glm::rotate(glm::translate(glm::dmat4(1.0), {0, 1, 0}), M_PI / 2, {1, 0, 0});
    frame.instances = {square, instance_at(1, {0, 0, 0}, {1, 1, 1})};
    Light sun;
    sun.type = Light::Type::directional;
    sun.direction = {0, -1, 0};
    frame.lights = {sun};
    const Image image = renderer.render(frame);
    CHECK(image.alpha(20, 20) == 1.0f);                        // the floor
    CHECK(image.pixel(20, 20) == glm::vec3(0.0f));             // in the shadow
    CHECK(image.pixel(35, 20).r == Approx(1.0).margin(1e-5));  // x = 1.55: the floor beyond it, lit
  }
}

TEST_CASE("one untextured opaque material: its colour times the instance colour", "[render][material]") {
  Material material;
  material.base_color = {0.5f, 0.25f, 1.0f, 1.0f};
  const Image image = render_square(textured_square(material), 4, {ambient_light(1)}, {0.5, 1, 0.5});
  check_rgb(image.pixel(2, 2), {0.25, 0.25, 0.5});
}
