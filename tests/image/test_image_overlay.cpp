// image::overlay against "over" worked by hand: a half-transparent picture on an opaque and on an
// empty pixel, clipping at the frame's edges, and the passes left as they were.
#include <catch2/catch.hpp>

#include "pace/image/image.h"
#include "pace/image/image_overlay.h"

using namespace pace::image;

TEST_CASE("a picture goes over the frame by its alpha, clipped to the frame", "[image][overlay]") {
  Image frame = make_image(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) frame.set_pixel(x, y, {0.2f, 0.4f, 0.6f}, x == 3 ? 0.0f : 1.0f);
  frame.aov_names = {"Z"};
  frame.aovs.resize(12);
  frame.aovs[11] = 7.0f;
  Image picture = make_image(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) picture.set_pixel(x, y, {1.0f, 0.0f, 0.5f}, 0.5f);
  overlay(frame, picture, 2, 2);  // covers (2, 2) and (3, 2); its lower row falls outside
  // Opaque pixel: 0.5 x (1, 0, 0.5) + 0.5 x (0.2, 0.4, 0.6) = (0.6, 0.2, 0.55), A = 0.5 + 1 x 0.5.
  CHECK(frame.pixel(2, 2).r == Approx(0.6f));
  CHECK(frame.pixel(2, 2).g == Approx(0.2f));
  CHECK(frame.pixel(2, 2).b == Approx(0.55f));
  CHECK(frame.alpha(2, 2) == Approx(1.0f));
  // Empty pixel (A = 0, RGB as stored): A becomes 0.5.
  CHECK(frame.alpha(3, 2) == Approx(0.5f));
  CHECK(frame.pixel(3, 2).r == Approx(0.6f));
  // Untouched: outside the picture, and the passes.
  CHECK(frame.pixel(1, 2).r == 0.2f);
  CHECK(frame.pixel(2, 1).r == 0.2f);
  CHECK(frame.aovs[11] == 7.0f);
  overlay(frame, picture, -5, -5);  // wholly outside: nothing
  CHECK(frame.pixel(0, 0).r == 0.2f);
}
