// Deforming prototypes: each frame's vertices replace the mesh's (Embree buffer update and BVH
// refit), rigid prototypes stay as they were, and malformed deformations are refused.
#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int side = 64;  // pixels; the top view shows 4 x 4 world units: 16 pixels per unit
const glm::vec3 black(0.0f);

// A unit square in y = 0 centred on (cx, 0, cz), as two triangles.
std::vector<glm::vec3> square_at(float cx, float cz) {
  return {{cx - 0.5f, 0, cz - 0.5f}, {cx + 0.5f, 0, cz - 0.5f}, {cx + 0.5f, 0, cz + 0.5f}, {cx - 0.5f, 0, cz + 0.5f}};
}

Prototype deforming_square() {
  Prototype square;
  square.mesh.positions = square_at(-1, 0);
  square.mesh.indices = {0, 1, 2, 0, 2, 3};
  square.deforming = true;
  square.name = "square";
  return square;
}

FrameDescription top_frame() {
  FrameDescription frame;
  frame.camera = top_view(4);
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, 0}), instance_at(1, {0, 0, 1.2})};
  return frame;
}

// Pixels of rows [y0, y1) whose colour is not black: their count and centroid.
Footprint footprint_in_rows(const Image& image, int y0, int y1) {
  Footprint f;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.pixel(x, y) == black) continue;
      f.area += 1;
      f.centroid += glm::dvec2(x + 0.5, y + 0.5);
    }
  }
  if (f.area > 0) f.centroid /= f.area;
  return f;
}

}  // namespace

TEST_CASE("a deforming mesh shows each frame's vertices, a rigid one stays put", "[render][deform]") {
  // Pixel = 32 + 16 · world (x, z). The square starts centred on (-1, 0, -1): pixel (16, 16); the
  // sphere of radius 0.25 sits at (0, 0, 1.2): pixel (32, 51.2), 4 pixels in radius.
  Prototype square = deforming_square();
  square.mesh.positions = square_at(-1, -1);
  Renderer renderer({square, make_sphere(0.25)}, {side, side, 1, 1, 0});
  FrameDescription frame = top_frame();
  const Image built = renderer.render(frame);
  // The next frame moves the vertices to centre (1, 0, -1): pixel (48, 16) — a refitted BVH, not
  // the one built first.
  frame.deformed = {{0, square_at(1, -1), {}}};
  FrameStats stats;
  const Image moved = renderer.render(frame, &stats);
  // A frame without an entry keeps the last vertices.
  frame.deformed.clear();
  const Image kept = renderer.render(frame);

  const Footprint first = footprint_in_rows(built, 0, 32);
  CHECK(first.area == Approx(256).margin(1));
  CHECK(first.centroid.x == Approx(16).margin(0.5));
  for (const Image* image : {&moved, &kept}) {
    const Footprint square_now = footprint_in_rows(*image, 0, 32);
    CHECK(square_now.area == Approx(256).margin(1));
    CHECK(square_now.centroid.x == Approx(48).margin(0.5));
    CHECK(square_now.centroid.y == Approx(16).margin(0.5));
  }
  CHECK(stats.deform_seconds >= 0.0);
  // The rigid sphere is where it was in every frame: area π 4² ≈ 50.3 pixels around (32, 51.2).
  for (const Image* image : {&built, &moved, &kept}) {
    const Footprint sphere = footprint_in_rows(*image, 32, side);
    CHECK(sphere.area == Approx(50.3).margin(6));
    CHECK(sphere.centroid.x == Approx(32).margin(0.3));
    CHECK(sphere.centroid.y == Approx(51.2).margin(0.3));
  }
}

TEST_CASE("the first frame of a deforming mesh can replace its built vertices", "[render][deform]") {
  Renderer renderer({deforming_square()}, {side, side, 1, 1, 0});
  FrameDescription frame = top_frame();
  frame.instances.pop_back();
  frame.deformed = {{0, square_at(0, 1), {}}};
  const Footprint f = footprint(renderer.render(frame), black);
  CHECK(f.area == Approx(256).margin(1));
  CHECK(f.centroid.x == Approx(32).margin(0.5));
  CHECK(f.centroid.y == Approx(48).margin(0.5));
}

TEST_CASE("malformed deformations are refused before anything changes", "[render][deform]") {
  Prototype rigid = deforming_square();
  rigid.deforming = false;
  Renderer renderer({deforming_square(), rigid}, {side, side, 1, 1, 0});
  FrameDescription frame = top_frame();
  frame.instances = {instance_at(0, {0, 0, 0})};
  frame.deformed = {{1, square_at(0, 0), {}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("prototype 1 (\"square\") is not deforming"));
  frame.deformed = {{0, {{0, 0, 0}}, {}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("1 positions for the 4 vertices"));
  frame.deformed = {{0, square_at(0, 0), {glm::vec3(0, 1, 0)}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("1 normals where \"square\" has 0"));
  frame.deformed = {{0, square_at(0, 0), {}}, {0, square_at(0, 0), {}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("deformed twice"));
  std::vector<glm::vec3> bad = square_at(0, 0);
  bad[2].x = std::numeric_limits<float>::infinity();
  frame.deformed = {{0, bad, {}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("vertex 2 is not finite"));
  frame.deformed = {{7, square_at(0, 0), {}}};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("prototype 7 does not exist"));
}
