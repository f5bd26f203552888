// Still objects traced without an instance level (renderer/trace/src/still_layer.h): instances
// marked still (world::Instance::still) have their geometry baked into world space when the
// renderer is asked to (RenderSettings::bake_still). Two references,
// neither from the code under test: the same frame with nothing marked, which the renderer traces
// through instances (checked against closed forms by the rest of trace_tests), compared within
// float rounding; and hits placed, oriented and named by hand.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "pace/image/aov.h"
#include "pace/image/cryptomatte.h"
#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int still_width = 96;
constexpr int still_height = 64;
const AovSelection every_pass{true, true, true, true};

glm::dmat4 placed(glm::dvec3 position, double degrees, glm::dvec3 axis, glm::dvec3 scale) {
  return glm::scale(glm::rotate(translation(position), glm::radians(degrees), axis), scale);
}

Instance still_instance(std::uint32_t prototype, const glm::dmat4& transform, glm::dvec3 color) {
  Instance instance;
  instance.prototype = prototype;
  instance.transform_open = instance.transform_close = transform;
  instance.color = color;
  instance.still = true;
  return instance;
}

// A box whose faces are seen from the front only: a wrong object-space ray direction in a baked
// copy's filter would hide its front faces.
Prototype single_sided_box() {
  Prototype box = make_box({0.5, 0.4, 0.6});
  Material material;
  material.double_sided = false;
  box.materials = {material};
  return box;
}

std::vector<Prototype> still_prototypes() {
  return {make_plane({1, 1}), make_sphere_mesh(0.5, 24), make_sphere(0.3), single_sided_box(),
          make_box({0.4, 0.4, 0.4})};
}

// A floor, a smooth mesh sphere squashed and turned, an analytic sphere turned and scaled evenly
// (which stays instanced), a mirrored single-sided box (all still), and a box that moves (unmarked),
// in the sun.
FrameDescription mixed_frame(double time) {
  FrameDescription frame;
  frame.camera.position = {0.3 + 0.2 * time, 1.8, 3.2};
  frame.camera.look_at = {0, 0, 0};
  frame.camera.fov_y_degrees = 50;
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = {-0.4, -1.0, -0.3};
  frame.lights = {ambient_light(0.25), sun};
  frame.background = {0.1, 0.2, 0.3};
  Instance moving = instance_at(4, {-0.2 + 0.3 * time, 0.7, -0.9}, {0.2, 0.3, 0.9});
  moving.transform_close = translation({0.1 + 0.3 * time, 0.7, -0.9});
  frame.instances = {
      moving,
      still_instance(0, placed({0, -0.5, 0}, 10, {0, 1, 0}, {4, 1, 3}), {0.6, 0.6, 0.55}),
      still_instance(1, placed({-0.9, 0, 0}, 30, {0, 0, 1}, {1.4, 0.7, 1.0}), {0.9, 0.2, 0.1}),
      still_instance(2, placed({0.9, 0.1, -0.3}, 40, {1, 1, 0}, {1.5, 1.5, 1.5}), {0.1, 0.8, 0.3}),
      still_instance(3, placed({0.2, -0.1, 0.8}, 90, {0, 1, 0}, {-1, 1, 1}), {0.9, 0.8, 0.2}),
  };
  return frame;
}

FrameDescription unmarked(FrameDescription frame) {
  for (Instance& instance : frame.instances) instance.still = false;
  return frame;
}

// The fraction of pixels in which some value of `a` and `b` differs by more than `tolerance`
// (relative to 1 + |b|), and every difference bounded: pixels where an edge falls on the other side
// of a sample may differ by any amount, all others only by rounding.
double differing_share(const PixelBuffer& a, const PixelBuffer& b, std::size_t per_pixel, float tolerance) {
  REQUIRE(a.size() == b.size());
  std::size_t differing = 0;
  for (std::size_t p = 0; p < a.size(); p += per_pixel) {
    bool differs = false;
    for (std::size_t c = p; c < p + per_pixel; ++c) {
      const bool both_infinite = std::isinf(a[c]) && a[c] == b[c];
      differs = differs || (!both_infinite && !(std::abs(a[c] - b[c]) <= tolerance * (1.0f + std::abs(b[c]))));
    }
    differing += differs ? 1 : 0;
  }
  return static_cast<double>(differing) / static_cast<double>(a.size() / per_pixel);
}

FramePasses passes_to(const FrameDescription& next) {
  FramePasses passes;
  passes.next = &next;
  for (std::size_t i = 0; i < next.instances.size(); ++i) {
    passes.next_instance.push_back(static_cast<int>(i));
    passes.object_ids.push_back(cryptomatte_id("object " + std::to_string(i)));
  }
  return passes;
}

}  // namespace

TEST_CASE("still objects baked into world space give the instanced frame within rounding", "[render][still]") {
  // 1 sample a pixel: a pixel differs only where its one ray grazes an edge.
  const double shutter = GENERATE(0.0, 0.5);
  Renderer renderer(still_prototypes(), {still_width, still_height, 1, 0, shutter, true}, every_pass);
  const FrameDescription next = mixed_frame(1);
  const FramePasses passes = passes_to(next);
  FrameDescription frame = mixed_frame(0);
  SECTION("still and moving: the still scene as one instance of the top level") {}
  SECTION("nothing moves: the still scene traced directly") { frame.instances.erase(frame.instances.begin()); }
  INFO("shutter " << shutter << ", " << frame.instances.size() << " instances");
  FramePasses frame_passes = passes;
  frame_passes.next_instance.resize(frame.instances.size());
  frame_passes.object_ids.resize(frame.instances.size());
  if (frame.instances.size() < next.instances.size()) {  // the moving box was left out: shift by one
    for (int& target : frame_passes.next_instance) ++target;
    for (std::size_t i = 0; i < frame.instances.size(); ++i) frame_passes.object_ids[i] = passes.object_ids[i + 1];
  }

  const Image baked = renderer.render(frame, nullptr, &frame_passes);
  const Image instanced = renderer.render(unmarked(frame), nullptr, &frame_passes);
  CHECK(footprint(instanced, glm::vec3(0.1f, 0.2f, 0.3f)).area > 0.4 * still_width * still_height);
  // Rounding moves a float by a few ulps of the coordinates (about 1e-6 here); shading and passes
  // then differ by about as much (measured: 0.5 % of the pixels differ by more than 1e-6, none by
  // more than 1e-4). An edge could land on the other side of a pixel's ray: at most 0.2 % of the
  // pixels may differ more (the silhouettes here cross about 10 %).
  CHECK(differing_share(baked.rgba, instanced.rgba, Image::channels, 1e-4f) <= 0.002);
  REQUIRE(baked.aov_names == instanced.aov_names);
  CHECK(differing_share(baked.aovs, instanced.aovs, baked.aov_names.size(), 1e-4f) <= 0.002);
  CHECK(baked.rgba != instanced.rgba);  // baked indeed: rounding shows somewhere
  // Byte-identical from run to run: the still scene is kept, and built the same again.
  CHECK(renderer.render(frame, nullptr, &frame_passes).rgba == baked.rgba);
  Renderer fresh(still_prototypes(), {still_width, still_height, 1, 1, shutter, true}, every_pass);
  CHECK(fresh.render(frame, nullptr, &frame_passes).aovs == baked.aovs);
  // Not asked to bake (the default), marked objects stay instanced: the bytes of the unmarked frame.
  Renderer instancing(still_prototypes(), {still_width, still_height, 1, 0, shutter}, every_pass);
  const Image kept = instancing.render(frame, nullptr, &frame_passes);
  CHECK(kept.rgba == instanced.rgba);
  CHECK(kept.aovs == instanced.aovs);
}

TEST_CASE("a baked still object is hit where its transform puts it, with its normal and its own ID",
          "[render][still]") {
  // A quad in y = 0 whose vertex normals all lean towards +x, (1, 1, 0): squashed along x by the
  // transform M = diag(1.5, 1, 0.5), its normal becomes M⁻ᵀ (1, 1, 0) = (1/1.5, 1, 0), normalised.
  Prototype leaning = make_plane({1, 1});
  for (glm::vec3& n : leaning.mesh.normals) n = glm::vec3(1, 1, 0);
  const std::vector<Prototype> prototypes = {leaning, make_sphere(0.25), make_box({0.5, 0.5, 0.5})};
  // Orthographic from y = 10 down: image x = 16 (world x + 2), image y = 16 (world z + 2).
  constexpr int side = 64;
  Renderer renderer(prototypes, {side, side, 1, 0, 0, true}, AovSelection{true, true, false, true});
  FrameDescription frame;
  frame.camera = top_view(4);
  frame.lights = {ambient_light()};  // unlit: each pixel is its object's colour
  // Listed moving first, so still geometry g is instance g + 1: a mapping that forgot it shows.
  frame.instances = {
      instance_at(2, {0, 0, 1}, {0.1, 0.2, 0.9}),
      still_instance(0, placed({-1, 0.25, 0}, 0, {0, 1, 0}, {1.5, 1, 0.5}), {0.9, 0.1, 0.1}),
      still_instance(1, placed({1, 0, 0}, 0, {0, 1, 0}, {2, 2, 2}), {0.1, 0.9, 0.1}),
  };
  FramePasses passes;
  passes.object_ids = {cryptomatte_id("box"), cryptomatte_id("quad"), cryptomatte_id("ball")};
  const Image image = renderer.render(frame, nullptr, &passes);
  const auto channel = [&](const char* name) {
    const auto found = std::find(image.aov_names.begin(), image.aov_names.end(), name);
    REQUIRE(found != image.aov_names.end());
    return static_cast<std::size_t>(found - image.aov_names.begin());
  };
  const auto pass = [&](int x, int y, std::size_t c) {
    return image.aovs[(static_cast<std::size_t>(y) * side + static_cast<std::size_t>(x)) * image.aov_names.size() + c];
  };
  const std::size_t z = channel("Z"), nx = channel("N.X"), ny = channel("N.Y"), nz = channel("N.Z");
  const std::size_t id = channel("CryptoObject00.R");
  // Pixel centres (x + ½, y + ½) / 16 − 2 in world x and z.
  const auto world_x = [](int x) { return (x + 0.5) / 16.0 - 2.0; };
  const auto world_z = [](int y) { return (y + 0.5) / 16.0 - 2.0; };

  // The quad spans x −1 ± 0.75, z ± 0.25 at y = 0.25: depth 10 − 0.25.
  const glm::dvec3 lean = glm::normalize(glm::dvec3(1 / 1.5, 1, 0));
  for (const auto& [x, y] : {std::pair{16, 32}, std::pair{5, 29}, std::pair{27, 35}}) {
    INFO("quad pixel " << x << ", " << y);
    CHECK(image.pixel(x, y) == glm::vec3(0.9f, 0.1f, 0.1f));
    CHECK(pass(x, y, z) == Approx(9.75).margin(1e-5));
    CHECK(pass(x, y, nx) == Approx(lean.x).margin(1e-5));
    CHECK(pass(x, y, ny) == Approx(lean.y).margin(1e-5));
    CHECK(pass(x, y, nz) == Approx(0).margin(1e-5));
    CHECK(pass(x, y, id) == cryptomatte_id("quad"));
  }
  CHECK(image.pixel(3, 32) == glm::vec3(0.0f));   // x = −1.78: past the quad's scaled end
  CHECK(image.pixel(16, 27) == glm::vec3(0.0f));  // z = −0.28: past its squashed side

  // The sphere, radius 0.25 scaled by 2, centred at (1, 0, 0), marked still but instanced (spheres
  // are not baked, still_layer.h): its top at depth 10 − √(0.5² − r²), r the pixel's distance from
  // the centre in x and z; its normal points from the centre.
  for (const auto& [x, y] : {std::pair{48, 32}, std::pair{54, 33}, std::pair{44, 26}}) {
    INFO("sphere pixel " << x << ", " << y);
    const glm::dvec2 r(world_x(x) - 1, world_z(y));
    REQUIRE(glm::length(r) < 0.45);
    const double height = std::sqrt(0.25 - glm::dot(r, r));
    CHECK(image.pixel(x, y) == glm::vec3(0.1f, 0.9f, 0.1f));
    CHECK(pass(x, y, z) == Approx(10 - height).margin(1e-4));
    CHECK(pass(x, y, nx) == Approx(r.x / 0.5).margin(1e-4));
    CHECK(pass(x, y, ny) == Approx(height / 0.5).margin(1e-4));
    CHECK(pass(x, y, nz) == Approx(r.y / 0.5).margin(1e-4));
    CHECK(pass(x, y, id) == cryptomatte_id("ball"));
  }
  CHECK(image.pixel(57, 32) == glm::vec3(0.0f));  // x = 1.59: past the scaled radius

  // The moving box, still instanced, at (0, 0, 1): its top at depth 10 − 0.25.
  CHECK(image.pixel(32, 48) == glm::vec3(0.1f, 0.2f, 0.9f));
  CHECK(pass(32, 48, z) == Approx(9.75).margin(1e-5));
  CHECK(pass(32, 48, id) == cryptomatte_id("box"));
}
