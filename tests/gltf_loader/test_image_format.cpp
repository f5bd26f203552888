// The one image detector (pace/gltf/image_format.h) against the formats' published signatures:
// PNG's eight bytes (PNG specification, 5.2) and JPEG's start-of-image marker followed by a marker.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "pace/gltf/image_format.h"

using pace::gltf::is_jpeg;
using pace::gltf::is_png;

TEST_CASE("PNG and JPEG are told by their first bytes, a cut or altered signature is neither", "[image_format]") {
  const std::vector<std::uint8_t> png = {137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13};
  const std::vector<std::uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0};
  CHECK(is_png(png));
  CHECK_FALSE(is_jpeg(png));
  CHECK(is_jpeg(jpeg));
  CHECK_FALSE(is_png(jpeg));
  // The first four bytes alone ("\x89PNG") are not the signature: export once took them for one.
  CHECK_FALSE(is_png(std::vector<std::uint8_t>{137, 80, 78, 71}));
  CHECK_FALSE(is_png(std::vector<std::uint8_t>{137, 80, 78, 71, 13, 10, 26, 0}));  // last byte altered
  CHECK_FALSE(is_png(std::vector<std::uint8_t>{137, 80}));
  CHECK_FALSE(is_jpeg(std::vector<std::uint8_t>{0xFF, 0xD8}));
  CHECK_FALSE(is_png(std::vector<std::uint8_t>{}));
  CHECK_FALSE(is_jpeg(std::vector<std::uint8_t>{}));
}
