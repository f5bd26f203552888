// glTF assets rendered end to end through the file's camera: coverage (alpha) and where pixels
// land, worked out by hand; a skinned mesh's pixels follow its joint from frame to frame.
#include <cmath>

#include <catch2/catch.hpp>

#include "asset_test_support.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/renderer.h"
#include "scratch_directory.h"

using namespace pace::base;
using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::scene;
using namespace pace::test;
using pace::test::u8;

namespace {

// Pixels with any coverage: their count and centroid.
struct Coverage {
  double area = 0;
  glm::dvec2 centroid{0};
};

Coverage coverage_of(const Image& image) {
  Coverage c;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double a = image.alpha(x, y);
      c.area += a;
      c.centroid += a * glm::dvec2(x + 0.5, y + 0.5);
    }
  }
  if (c.area > 0) c.centroid /= c.area;
  return c;
}

Image render_frame(const Scene& scene, double frame, int side) {
  const ScenePrototypes prototypes = build_prototypes(scene);
  RenderSettings settings;
  settings.width = settings.height = side;
  settings.samples = 4;
  // The renderer takes a copy of the prototypes; describe_frame reads the object-to-prototype map.
  Renderer renderer(prototypes.prototypes, settings);
  return renderer.render(describe_frame(scene, prototypes, frame, 0));
}

// A unit square in z = 0 centred on its node, facing +Z; an orthographic camera 5 units up +Z
// seeing 4 x 4 units: 16 pixels per unit on a 64 x 64 image, the origin at pixel (32, 32).
GltfBuilder square_and_camera(bool skinned) {
  GltfBuilder b;
  const int positions = b.floats({-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0}, "VEC3");
  const int indices = b.accessor(b.view(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}), u8, 6, "SCALAR");
  nlohmann::json primitive = {{"attributes", {{"POSITION", positions}}}, {"indices", indices}};
  if (skinned) {
    primitive["attributes"]["JOINTS_0"] = b.accessor(b.view(std::vector<std::uint8_t>(16, 0)), u8, 4, "VEC4");
    primitive["attributes"]["WEIGHTS_0"] = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  }
  const int mesh = b.add("meshes", {{"primitives", {primitive}}});
  b.add("cameras",
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 2}, {"znear", 0.1}, {"zfar", 10}}}});
  add_node(b, {{"name", "camera"}, {"camera", 0}, {"translation", {0, 0, 5}}});
  if (!skinned) {
    add_node(b, {{"name", "square"}, {"mesh", mesh}, {"translation", {1, 0, 0}}});
    return b;
  }
  const int joint = add_node(b, {{"name", "joint"}, {"translation", {1, 0, 0}}});
  add_node(b, {{"name", "square"}, {"mesh", mesh}, {"skin", 0}});
  // Bind pose at (1, 0, 0): the inverse bind matrix undoes it.
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1}, "MAT4");
  b.add("skins", {{"joints", {joint}}, {"inverseBindMatrices", ibm}});
  animate(b, joint, "translation", {0, 1}, {1, 0, 0, 1, 1, 0});
  return b;
}

}  // namespace

TEST_CASE("an asset renders through its camera: the square covers 16² pixels where it stands", "[asset][render]") {
  const Scene scene = asset_scene(square_and_camera(false));
  REQUIRE(scene.image.width == 640);  // the camera's 1:1 aspect
  REQUIRE(scene.image.height == 640);
  const Coverage square = coverage_of(render_frame(scene, 0, 64));
  CHECK(square.area == Approx(256).margin(1));
  CHECK(square.centroid.x == Approx(48).margin(0.05));  // x = 1: 32 + 16
  CHECK(square.centroid.y == Approx(32).margin(0.05));
}

TEST_CASE("a skinned square follows its joint from frame to frame", "[asset][render][skin]") {
  // At frame 0 the joint is in its bind pose: joint (1, 0, 0) times its inverse bind matrix is the
  // identity, so the square stays as built, around the origin: pixel (32, 32). At t = 1 s the joint
  // has risen by 1: pixel (32, 16). And back again at frame 0 (the refitted BVH refits back).
  const Scene scene = asset_scene(square_and_camera(true));
  const ScenePrototypes prototypes = build_prototypes(scene);
  RenderSettings settings;
  settings.width = settings.height = 64;
  settings.samples = 4;
  Renderer renderer(prototypes.prototypes, settings);
  const Coverage first = coverage_of(renderer.render(describe_frame(scene, prototypes, 0, 0)));
  const Coverage last = coverage_of(renderer.render(describe_frame(scene, prototypes, 24, 0)));
  const Coverage back = coverage_of(renderer.render(describe_frame(scene, prototypes, 0, 0)));
  CHECK(first.area == Approx(256).margin(1));
  CHECK(first.centroid.x == Approx(32).margin(0.05));
  CHECK(first.centroid.y == Approx(32).margin(0.05));
  CHECK(last.area == Approx(256).margin(1));
  CHECK(last.centroid.x == Approx(32).margin(0.05));
  CHECK(last.centroid.y == Approx(16).margin(0.05));
  CHECK(back.centroid.y == Approx(32).margin(0.05));
}

TEST_CASE("a textured MASK square from a glTF file, placed by a scene file under ambient light 1",
          "[asset][render][material]") {
  // A 2 x 2 PNG (red, green at alpha 128, blue, grey at alpha 0), nearest sampling, on the square
  // [-1, 1]² facing +z with TEXCOORD_0 (0, 0) at its top-left corner; baseColorFactor
  // (0.5, 1, 1, 1), alphaMode MASK with cutoff 0.6, single-sided. Seen by an orthographic camera
  // on +z, 4 x 4 pixels: each texel covers 2 x 2 pixels. Red and blue are there (linear 1 x the
  // factor: the IEC formula gives 1 for code 255 and 0 for 0); green (alpha 0.502) and grey
  // (alpha 0) are masked out and show the background. From behind, the square is not there.
  const pace::test::ScratchDirectory scratch;
  GltfBuilder b;
  const int positions = b.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  const int texcoords = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int indices = b.accessor(b.view(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}), u8, 6, "SCALAR");
  b.document["images"] = {
      {{"uri",
        "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAGElEQVR4nGP4z8DwHwgbGID0"
        "/z179jAAAEF4B7Cj4GXBAAAAAElFTkSuQmCC"}}};
  b.document["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
  b.document["textures"] = {{{"source", 0}, {"sampler", 0}}};
  b.document["materials"] = {
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}},
       {"alphaMode", "MASK"},
       {"alphaCutoff", 0.6}}};
  const int mesh = b.add("meshes", {{"primitives",
                                     {{{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", texcoords}}},
                                       {"indices", indices},
                                       {"material", 0}}}}});
  add_node(b, {{"name", "square"}, {"mesh", mesh}});
  b.write_gltf(scratch.file("hero.gltf"), "hero.bin");
  const auto render_from = [&](double z) {
    pace::test::write_text(scratch.file("scene.json"),
                           R"({"image": {"width": 4, "height": 4}, "background": [0, 0, 0.25],
      "camera": {"projection": "orthographic", "position": [0, 0, )" +
                               std::to_string(z) +
                               R"(], "look_at": [0, 0, 0], "height": 2},
      "lights": [{"type": "ambient", "intensity": 1}],
      "objects": [{"name": "hero", "shape": "gltf", "file": "hero.gltf"}]})");
    const Scene scene = load_scene(scratch.file("scene.json"));
    const ScenePrototypes prototypes = build_prototypes(scene);
    Renderer renderer(prototypes.prototypes, {4, 4, 1, 1, 0});
    return renderer.render(describe_frame(scene, prototypes, 1, 0));
  };
  const Image front = render_from(5);
  const glm::vec3 red{0.5f, 0, 0}, blue{0, 0, 1}, background{0, 0, 0.25f};
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      INFO("pixel " << i << ", " << j);
      const bool top = j < 2, left = i < 2;
      const glm::vec3 expected = top ? (left ? red : background) : (left ? blue : background);
      const glm::vec3 got = front.pixel(i, j);
      CHECK(glm::length(got - expected) < 1e-6f);
      CHECK(front.alpha(i, j) == (expected == background ? 0.0f : 1.0f));
    }
  }
  const Image behind = render_from(-5);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) CHECK(behind.alpha(i, j) == 0.0f);
}
