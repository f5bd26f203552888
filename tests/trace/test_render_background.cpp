// A pixel no sample hits shows the background, bit for bit: the tracer fills a packet all of whose
// rays missed without shading it (tile_tracer.cpp), and that must give what shading a miss gives.
// The backgrounds are chosen so that the mean of 1 or 3 samples of them is exact in float
// (0.25 * 3 * (1/3) and 0.75 * 3 * (1/3) round back to 0.25 and 0.75), and one is -0: shading
// a miss adds the miss's zero emission when the frame has emission, so -0 shows as +0 there and
// stays -0 without emission.
#include <bit>
#include <cstdint>

#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

std::uint32_t float_bits(float value) { return std::bit_cast<std::uint32_t>(value); }

// The square [-1, 1]² at z = 0 facing +z, emitting where `emissive` is not black.
Prototype background_square(glm::vec3 emissive) {
  Prototype prototype;
  prototype.name = "square";
  prototype.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  prototype.mesh.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  prototype.mesh.indices = {0, 1, 2, 0, 2, 3};
  Material material;
  material.emissive = emissive;
  prototype.materials = {material};
  return prototype;
}

// 8 units on 32 pixels: the 2-unit square, moved off the packet grid, covers about 8 x 8 pixels,
// so some 4 x 4 packets miss entirely and some are partly covered.
FrameDescription square_frame(glm::dvec3 background) {
  FrameDescription frame;
  frame.camera.projection = CameraPose::Projection::orthographic;
  frame.camera.position = {0, 0, 10};
  frame.camera.look_at = {0, 0, 0};
  frame.camera.view_height = 8;
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0.3, 0.1, 0})};
  frame.background = background;
  return frame;
}

}  // namespace

TEST_CASE("pixels that only miss hold the background bit for bit, with and without emission", "[render][background]") {
  const int side = 32;
  const int samples = GENERATE(1, 3);
  const bool emission = GENERATE(false, true);
  INFO("samples " << samples << (emission ? ", emissive square" : ", plain square"));
  const FrameDescription frame = square_frame({-0.0, 0.25, 0.75});
  const glm::vec3 emissive = emission ? glm::vec3(0.5f, 0.5f, 0.5f) : glm::vec3(0.0f);
  const Image image = Renderer({background_square(emissive)}, {side, side, samples, 0, 0.0}).render(frame);

  const float red = emission ? 0.0f : -0.0f;
  int missed = 0, covered = 0;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      if (image.alpha(x, y) != 0.0f) {
        ++covered;
        continue;
      }
      ++missed;
      INFO("pixel " << x << ", " << y);
      const glm::vec3 rgb = image.pixel(x, y);
      CHECK(float_bits(rgb.r) == float_bits(red));
      CHECK(float_bits(rgb.g) == float_bits(0.25f));
      CHECK(float_bits(rgb.b) == float_bits(0.75f));
      CHECK(float_bits(image.alpha(x, y)) == float_bits(0.0f));
    }
  }
  CHECK(missed > 16 * 30);  // more than 30 whole packets' worth
  CHECK(covered > 40);
}

// A packet no sample of which hits writes the background without summing samples
// (tile_tracer.cpp's MissPixel); a pixel that misses in a packet that hits elsewhere goes through
// the film's sums. Both must give the film's mean of the samples' background: summed in sample
// order in float, times 1 / samples. With 3 samples of 0.1 that is 0.10000001f, not 0.1f, so a
// shortcut that skipped the sums would show here; and both kinds of packet must agree.
TEST_CASE("pixels that only miss hold the film's float mean of the background, in whole and in partly hit packets",
          "[render][background]") {
  const int side = 32, samples = 3;
  const FrameDescription frame = square_frame({0.1, 0.2, 0.3});
  const Image image = Renderer({background_square(glm::vec3(0.0f))}, {side, side, samples, 0, 0.0}).render(frame);

  const auto film_mean = [](float value) {  // the sum in sample order, then the mean
    float sum = value;
    sum = sum + value;
    sum = sum + value;
    return sum * (1.0f / 3.0f);
  };
  REQUIRE(float_bits(film_mean(0.1f)) != float_bits(0.1f));  // the case this test is for
  const glm::vec3 expected{film_mean(0.1f), film_mean(0.2f), film_mean(0.3f)};
  const auto packet_hit = [&](int x, int y) {  // whether any pixel of (x, y)'s 4 x 4 packet is covered
    for (int py = y / 4 * 4; py < y / 4 * 4 + 4; ++py)
      for (int px = x / 4 * 4; px < x / 4 * 4 + 4; ++px)
        if (image.alpha(px, py) != 0.0f) return true;
    return false;
  };
  int in_hit_packets = 0, in_missed_packets = 0;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      if (image.alpha(x, y) != 0.0f) continue;
      (packet_hit(x, y) ? in_hit_packets : in_missed_packets) += 1;
      INFO("pixel " << x << ", " << y);
      const glm::vec3 rgb = image.pixel(x, y);
      CHECK(float_bits(rgb.r) == float_bits(expected.r));
      CHECK(float_bits(rgb.g) == float_bits(expected.g));
      CHECK(float_bits(rgb.b) == float_bits(expected.b));
      CHECK(float_bits(image.alpha(x, y)) == float_bits(0.0f));
    }
  }
  CHECK(in_hit_packets > 8);           // missed pixels beside covered ones, through the film's sums
  CHECK(in_missed_packets > 16 * 30);  // whole packets that missed
}
