// Frame rates as rationals: a scene's fps, --fps text, and the FramesPerSecond a frame records.
#include <array>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include "pace/base/input_error.h"
#include "pace/image/frame_rate.h"
#include "pace/image/image_input.h"
#include "pace/image/image_output.h"
#include "scratch_directory.h"

using namespace pace::base;
using namespace pace::image;
using pace::test::ScratchDirectory;

TEST_CASE("a scene's fps becomes an exact rational", "[frame_rate]") {
  struct Row {
    double fps;
    FrameRate expected;
  };
  const Row rows[] = {
      {24, {24, 1}},
      {25, {25, 1}},
      {24000.0 / 1001.0, {24000, 1001}},
      {30000.0 / 1001.0, {30000, 1001}},
      {60000.0 / 1001.0, {60000, 1001}},
      {12.5, {25, 2}},
      {0.5, {1, 2}},
      {23.976, {2997, 125}},  // a decimal is taken as written, not as NTSC film
  };
  for (const Row& row : rows) {
    INFO(row.fps);
    CHECK(frame_rate_from_fps(row.fps) == row.expected);
  }
}

TEST_CASE("frame rates given as text (--fps) parse to rationals in lowest terms", "[frame_rate]") {
  CHECK(parse_frame_rate("24") == FrameRate{24, 1});
  CHECK(parse_frame_rate("24000/1001") == FrameRate{24000, 1001});
  CHECK(parse_frame_rate("48/2") == FrameRate{24, 1});
  CHECK(parse_frame_rate("12.5") == FrameRate{25, 2});
  CHECK(parse_frame_rate("10000") == FrameRate{10000, 1});
  for (const char* bad : {"", "0", "-24", "24/0", "0/1", "1/-2", "abc", "24fps", "24/", "/1001", "10001", "1e400",
                          "nan", "99999999999/1"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_frame_rate(bad), InputError);
  }
  CHECK_THROWS_WITH(parse_frame_rate("24fps"), Catch::Contains("\"24fps\"") && Catch::Contains("24000/1001"));
}

TEST_CASE("format_frame_rate writes whole rates bare and others as N/D", "[frame_rate]") {
  CHECK(format_frame_rate({24, 1}) == "24");
  CHECK(format_frame_rate({24000, 1001}) == "24000/1001");
}

TEST_CASE("read_frame_rate finds what pace's frames record, and what other writers put there", "[frame_rate]") {
  const ScratchDirectory directory;
  const Image image = make_image(2, 2);
  write_image(image, directory.file("ntsc.exr"), {24000.0 / 1001.0, 1, "s.json"});
  write_image(image, directory.file("ntsc.png"), {30000.0 / 1001.0, 1, "s.json"});
  write_image(image, directory.file("whole.png"), {25, 1, "s.json"});
  CHECK(read_frame_rate(directory.file("ntsc.exr")) == FrameRate{24000, 1001});
  CHECK(read_frame_rate(directory.file("ntsc.png")) == FrameRate{30000, 1001});
  CHECK(read_frame_rate(directory.file("whole.png")) == FrameRate{25, 1});

  // A file written by another tool: no rate, or a float one.
  const auto write_with = [&](const std::string& name, const auto& add_attribute) {
    auto out = OIIO::ImageOutput::create(name);
    OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
    add_attribute(spec);
    const std::array<unsigned char, 12> pixels{};
    REQUIRE(out->open(name, spec));
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    REQUIRE(out->close());
  };
  write_with(directory.file("plain.png"), [](OIIO::ImageSpec&) {});
  write_with(directory.file("float.exr"), [](OIIO::ImageSpec& spec) { spec.attribute("FramesPerSecond", 12.5f); });
  write_with(directory.file("junk.png"), [](OIIO::ImageSpec& spec) { spec.attribute("FramesPerSecond", "fast"); });
  CHECK_FALSE(read_frame_rate(directory.file("plain.png")).has_value());
  CHECK(read_frame_rate(directory.file("float.exr")) == FrameRate{25, 2});
  CHECK_FALSE(read_frame_rate(directory.file("junk.png")).has_value());
  CHECK_THROWS_AS(read_frame_rate(directory.file("missing.png")), std::runtime_error);
}
