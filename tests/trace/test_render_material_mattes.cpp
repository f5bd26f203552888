// CryptoMaterial against a hand-worked layout: three unit-aligned quads seen from straight above,
// two of one material and one of another, each edge on a pixel boundary, so that every pixel is
// wholly one material's or the background's, known before rendering. The IDs come from the tests'
// own MurmurHash3 and uint32_to_float32 (reference_murmur3.h), not from pace's.
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/image/aov.h"
#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "reference_murmur3.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int matte_side = 40;      // pixels, square
constexpr double matte_view = 4.0;  // world units across: 0.1 per pixel, x = -2 + 0.1 i
constexpr AovSelection crypto_only{false, false, false, true};

// A quad in the y = 0 plane over x in [x0, x1], z in [z0, z1], two triangles of `material`.
void add_quad(TriangleMesh& mesh, double x0, double x1, double z0, double z1, std::uint32_t material) {
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const auto& [x, z] : {std::pair{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}})
    mesh.positions.emplace_back(static_cast<float>(x), 0.0f, static_cast<float>(z));
  mesh.indices.insert(mesh.indices.end(), {first, first + 2, first + 1, first, first + 3, first + 2});
  mesh.triangle_materials.insert(mesh.triangle_materials.end(), {material, material});
}

Material named(const std::string& name) {
  Material material;
  material.name = name;
  return material;
}

// Quads: "painted wood" over x in [-1.5, -0.5] and x in [1.0, 1.8], "brushed steel" over
// x in [-0.2, 0.6]; all over z in [-1, 1].
Prototype two_material_board() {
  Prototype board;
  add_quad(board.mesh, -1.5, -0.5, -1.0, 1.0, 0);
  add_quad(board.mesh, -0.2, 0.6, -1.0, 1.0, 1);
  add_quad(board.mesh, 1.0, 1.8, -1.0, 1.0, 0);
  board.materials = {named("painted wood"), named("brushed steel")};
  return board;
}

// Whether pixel column (or row) `pixel`'s centre lies in the world interval (from, to).
bool inside(int pixel, double from, double to) {
  const double centre = -matte_view / 2 + (pixel + 0.5) * matte_view / matte_side;
  return centre > from && centre < to;
}

std::size_t channel_of(const Image& image, const std::string& name) {
  for (std::size_t c = 0; c < image.aov_names.size(); ++c)
    if (image.aov_names[c] == name) return c;
  FAIL("no channel " << name);
  return 0;
}

// The coverage of `id` at pixel (x, y) in `layer`'s ranks.
float matte(const Image& image, const std::string& layer, int x, int y, float id) {
  const std::size_t first = channel_of(image, layer + "00.R");
  const float* pixel = &image.aovs[(static_cast<std::size_t>(y) * image.width + x) * image.aov_names.size()];
  float coverage = 0;
  for (int rank = 0; rank < 6; ++rank)
    if (std::memcmp(&pixel[first + 2 * rank], &id, sizeof id) == 0) coverage += pixel[first + 2 * rank + 1];
  return coverage;
}

FrameDescription board_frame(std::uint32_t prototype, glm::dvec3 at) {
  FrameDescription frame;
  frame.camera = top_view(matte_view);
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(prototype, at)};
  return frame;
}

}  // namespace

TEST_CASE("each material's matte is the pixels of the triangles that use it", "[render][aov][cryptomatte]") {
  Renderer renderer({two_material_board()}, {matte_side, matte_side, 4, 0, 0}, crypto_only);
  FramePasses passes;
  passes.object_ids = {reference_cryptomatte_id("board")};
  const Image image = renderer.render(board_frame(0, {0, 0, 0}), nullptr, &passes);
  REQUIRE(image.aov_names.size() == 24);
  CHECK(image.aov_names[12] == "CryptoMaterial00.R");
  const float wood = reference_cryptomatte_id("painted wood"), steel = reference_cryptomatte_id("brushed steel");
  int wood_pixels = 0, steel_pixels = 0;
  for (int y = 0; y < matte_side; ++y) {
    for (int x = 0; x < matte_side; ++x) {
      const bool rows = inside(y, -1.0, 1.0);  // image y is world z
      const bool is_wood = rows && (inside(x, -1.5, -0.5) || inside(x, 1.0, 1.8));
      const bool is_steel = rows && inside(x, -0.2, 0.6);
      CHECK(matte(image, "CryptoMaterial", x, y, wood) == (is_wood ? 1.0f : 0.0f));
      CHECK(matte(image, "CryptoMaterial", x, y, steel) == (is_steel ? 1.0f : 0.0f));
      CHECK(matte(image, "CryptoObject", x, y, passes.object_ids[0]) == (is_wood || is_steel ? 1.0f : 0.0f));
      wood_pixels += is_wood;
      steel_pixels += is_steel;
    }
  }
  CHECK(wood_pixels == 18 * 20);  // 10 + 8 columns of 20 rows
  CHECK(steel_pixels == 8 * 20);
}

TEST_CASE("material mattes sum to alpha with motion blur, and are the same on 1 and 4 threads",
          "[render][aov][cryptomatte]") {
  // The board turned 30 degrees and blurred by a shift: edges cross pixels at every fraction.
  FrameDescription frame = board_frame(0, {0.05, 0, 0.03});
  frame.instances[0].transform_open =
      glm::rotate(frame.instances[0].transform_open, glm::radians(30.0), glm::dvec3(0, 1, 0));
  frame.instances[0].transform_close = glm::translate(frame.instances[0].transform_open, glm::dvec3(0.17, 0, 0.05));
  FramePasses passes;
  passes.object_ids = {reference_cryptomatte_id("board")};
  std::vector<Image> images;
  for (const int threads : {1, 4}) {
    Renderer renderer({two_material_board()}, {matte_side, matte_side, 16, threads, 0.5}, crypto_only);
    images.push_back(renderer.render(frame, nullptr, &passes));
  }
  const Image& image = images[0];
  const std::size_t first = channel_of(image, "CryptoMaterial00.R");
  int partial = 0;
  for (int y = 0; y < matte_side; ++y) {
    for (int x = 0; x < matte_side; ++x) {
      const float* pixel = &image.aovs[(static_cast<std::size_t>(y) * image.width + x) * image.aov_names.size()];
      float sum = 0;
      for (int rank = 0; rank < 6; ++rank) sum += pixel[first + 2 * rank + 1];
      CHECK(sum == Approx(image.alpha(x, y)).margin(1e-6));
      partial += image.alpha(x, y) > 0 && image.alpha(x, y) < 1;
    }
  }
  CHECK(partial > 40);
  REQUIRE(images[1].aovs.size() == image.aovs.size());
  CHECK(std::memcmp(images[1].aovs.data(), image.aovs.data(), image.aovs.size() * sizeof(float)) == 0);
}

TEST_CASE("a shape without materials is in no material matte, and without any there is no layer",
          "[render][aov][cryptomatte]") {
  // The board beside a sphere without materials (a scene file's shape): the sphere's pixels are
  // in CryptoObject only.
  FrameDescription frame = board_frame(0, {0, 0, 0});
  frame.instances.push_back(instance_at(1, {0, 0.5, 1.5}));
  FramePasses passes;
  passes.object_ids = {reference_cryptomatte_id("board"), reference_cryptomatte_id("ball")};
  Renderer renderer({two_material_board(), make_sphere(0.3)}, {matte_side, matte_side, 1, 0, 0}, crypto_only);
  const Image image = renderer.render(frame, nullptr, &passes);
  const int x = matte_side / 2, y = 35;  // the sphere's centre: world (0, 1.5)
  CHECK(matte(image, "CryptoObject", x, y, passes.object_ids[1]) == 1.0f);
  CHECK(image.aovs[(static_cast<std::size_t>(y) * image.width + x) * image.aov_names.size() +
                   channel_of(image, "CryptoMaterial00.G")] == 0.0f);

  Renderer spheres({make_sphere(0.3)}, {matte_side, matte_side, 1, 0, 0}, crypto_only);
  FramePasses ball;
  ball.object_ids = {reference_cryptomatte_id("ball")};
  const Image plain = spheres.render(board_frame(0, {0, 0, 0}), nullptr, &ball);
  CHECK(plain.aov_names == aov_channel_names(crypto_only));
}
