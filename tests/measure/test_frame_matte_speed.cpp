// Speed from pixels (frame_matte_speed.h, cryptomatte_coverage.h) on EXRs the test writes itself
// through OpenImageIO: Cryptomatte layers of any rank count and name (Blender's "<ViewLayer>.
// CryptoObject" with lower-case channels), IDs the test picks (the reader matches the manifest's
// bits, whatever hashed them), an object in every rank of a pixel, a data window inside the display
// window. Expected coverages, centres and steps are worked by hand in the comments.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/measure/frame_matte_speed.h"
#include "scratch_directory.h"

namespace {

using pace::measure::CoverageImage;
using pace::test::ScratchDirectory;

constexpr std::uint32_t ball_id = 0x3f8a1b2cu, wall_id = 0x40490fdbu, rock_id = 0xbe99999au;

// One pixel's (ID, coverage) ranks, most coverage first; missing ranks are (0, 0).
struct MattePixel {
  int x = 0, y = 0;
  std::vector<std::pair<std::uint32_t, float>> ranks;
};

struct MatteFile {
  std::string layer = "ViewLayer.CryptoObject";
  bool lower_case = true;  // Blender writes ".r", ".g", ".b", ".a"
  int groups = 2;          // RGBA groups of two ranks: level 4
  int display_width = 6, display_height = 4;
  int data_x = 0, data_y = 0, data_width = 6, data_height = 4;  // the data window, in display pixels
  std::vector<MattePixel> pixels;                               // in data-window pixels
};

void write_matte(const std::string& path, const MatteFile& file) {
  const int channels = 4 + 4 * file.groups;
  OIIO::ImageSpec spec(file.data_width, file.data_height, channels, OIIO::TypeFloat);
  spec.x = file.data_x;
  spec.y = file.data_y;
  spec.full_width = file.display_width;
  spec.full_height = file.display_height;
  spec.channelnames = {"R", "G", "B", "A"};
  for (int group = 0; group < file.groups; ++group)
    for (const char* component :
         file.lower_case ? std::vector<const char*>{"r", "g", "b", "a"} : std::vector<const char*>{"R", "G", "B", "A"})
      spec.channelnames.push_back(fmt::format("{}{:02d}.{}", file.layer, group, component));
  spec.alpha_channel = 3;
  spec.attribute("cryptomatte/0a1b2c3/name", file.layer);  // the key is not checked: the name finds the layer
  spec.attribute("cryptomatte/0a1b2c3/hash", "MurmurHash3_32");
  spec.attribute("cryptomatte/0a1b2c3/conversion", "uint32_to_float32");
  spec.attribute("cryptomatte/0a1b2c3/manifest",
                 fmt::format(R"({{"ball":"{:08x}","wall":"{:08x}","rock":"{:08x}"}})", ball_id, wall_id, rock_id));
  std::vector<float> values(static_cast<std::size_t>(file.data_width * file.data_height * channels), 0.0f);
  for (const MattePixel& pixel : file.pixels) {
    float* out = &values[static_cast<std::size_t>((pixel.y * file.data_width + pixel.x) * channels)];
    for (std::size_t rank = 0; rank < pixel.ranks.size(); ++rank) {
      out[4 + 2 * rank] = std::bit_cast<float>(pixel.ranks[rank].first);
      out[5 + 2 * rank] = pixel.ranks[rank].second;
    }
  }
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path);
  REQUIRE(output);
  REQUIRE(output->open(path, spec));
  REQUIRE(output->write_image(OIIO::TypeFloat, values.data()));
  REQUIRE(output->close());
}

// The ball in each of a level-4 layer's four ranks: coverage 1 (rank 0) at (1, 1), 0.4 (rank 1)
// at (2, 1), 0.2 (rank 2, the second group's R/G) at (4, 2), 0.1 (rank 3, its B/A) at (3, 3).
MatteFile ball_in_every_rank() {
  MatteFile file;
  file.pixels = {{1, 1, {{ball_id, 1.0f}}},
                 {2, 1, {{wall_id, 0.6f}, {ball_id, 0.4f}}},
                 {4, 2, {{wall_id, 0.5f}, {rock_id, 0.3f}, {ball_id, 0.2f}}},
                 {3, 3, {{wall_id, 0.5f}, {rock_id, 0.2f}, {0, 0.2f}, {ball_id, 0.1f}}}};
  return file;
}

}  // namespace

TEST_CASE("the object's coverage is summed from every rank of every channel group", "[frame_matte]") {
  ScratchDirectory scratch;
  const std::string path = scratch.file("ranks.exr");
  write_matte(path, ball_in_every_rank());
  const std::vector<CoverageImage> mattes = pace::measure::read_object_coverage(path, {"ball", "wall"});
  REQUIRE(mattes.size() == 2);
  const CoverageImage& ball = mattes[0];
  CHECK(ball.width == 6);
  CHECK(ball.height == 4);
  REQUIRE(ball.coverage.size() == 24);
  const auto at = [&](const CoverageImage& image, int x, int y) {
    return image.coverage[static_cast<std::size_t>(y * 6 + x)];
  };
  CHECK(at(ball, 1, 1) == 1.0f);
  CHECK(at(ball, 2, 1) == 0.4f);
  CHECK(at(ball, 4, 2) == 0.2f);
  CHECK(at(ball, 3, 3) == 0.1f);
  double total = 0;
  for (const float c : ball.coverage) total += c;
  CHECK(total == Approx(1.7).epsilon(1e-7));
  // The wall: rank 0 at three pixels, 0.6 + 0.5 + 0.5.
  double wall = 0;
  for (const float c : mattes[1].coverage) wall += c;
  CHECK(wall == Approx(1.6).epsilon(1e-7));

  // Centre: Σ c (x + 0.5) / Σ c = (1.5 + 0.4·2.5 + 0.2·4.5 + 0.1·3.5) / 1.7 = 3.75 / 1.7, and
  // Σ c (y + 0.5) / Σ c = (1.5 + 0.4·1.5 + 0.2·2.5 + 0.1·3.5) / 1.7 = 2.95 / 1.7.
  const auto centre = pace::measure::coverage_centroid(ball);
  REQUIRE(centre);
  CHECK(centre->x == Approx(3.75 / 1.7).epsilon(1e-7));
  CHECK(centre->y == Approx(2.95 / 1.7).epsilon(1e-7));
}

TEST_CASE("a centre is in display-window pixels, and pace's upper-case layer reads alike", "[frame_matte]") {
  ScratchDirectory scratch;
  MatteFile file = ball_in_every_rank();
  file.layer = "CryptoObject";
  file.lower_case = false;
  file.groups = 3;
  file.display_width = 10;
  file.display_height = 8;
  file.data_x = 3;
  file.data_y = 2;
  write_matte(scratch.file("window.exr"), file);
  const auto centre = pace::measure::coverage_centroid(
      pace::measure::read_object_coverage(scratch.file("window.exr"), {"ball"}).front());
  REQUIRE(centre);
  // The same matte 3 px right and 2 px down of the display window's corner.
  CHECK(centre->x == Approx(3 + 3.75 / 1.7).epsilon(1e-7));
  CHECK(centre->y == Approx(2 + 2.95 / 1.7).epsilon(1e-7));
}

TEST_CASE("a sequence's steps are those of its centres, through the report of pace speed", "[frame_matte]") {
  ScratchDirectory scratch;
  // Frame 3: the ball covers pixel (0, 0) fully, centre (0.5, 0.5); frame 5: pixel (3, 3)'s
  // three quarters and (4, 3)'s quarter, centre (0.75·3.5 + 0.25·4.5, 3.5) = (3.75, 3.5). Step
  // √(3.25² + 3²) = √19.5625 px over 2 frames.
  MatteFile first, second;
  first.pixels = {{0, 0, {{ball_id, 1.0f}}}};
  second.pixels = {{3, 3, {{ball_id, 0.75f}, {wall_id, 0.25f}}}, {4, 3, {{wall_id, 0.75f}, {ball_id, 0.25f}}}};
  write_matte(scratch.file("seq.0003.exr"), first);
  write_matte(scratch.file("seq.0005.exr"), second);
  const pace::measure::FramesSpeed measured =
      pace::measure::measure_frames_speed(scratch.file("seq.####.exr"), "", {"ball"}, 12.0);
  REQUIRE(measured.objects.size() == 1);
  const auto& samples = measured.objects[0].samples;
  REQUIRE(samples.size() == 2);
  CHECK(samples[0].frame == 3);
  CHECK(samples[1].frame == 5);
  CHECK(samples[1].time == Approx(2.0 / 12));
  CHECK(samples[1].screen->x == Approx(3.75));
  CHECK(samples[1].screen->y == Approx(3.5));
  CHECK(samples[0].screen_step == Approx(std::sqrt(19.5625)));
  CHECK(samples[0].speed == Approx(std::sqrt(19.5625) / 2));
  CHECK(measured.objects[0].length == Approx(std::sqrt(19.5625)));
}

TEST_CASE("an object the manifest lacks and a frame it does not cover are refused by name", "[frame_matte]") {
  ScratchDirectory scratch;
  write_matte(scratch.file("one.0001.exr"), ball_in_every_rank());
  CHECK_THROWS_AS(pace::measure::read_object_coverage(scratch.file("one.0001.exr"), {"bal"}), pace::base::InputError);
  CHECK_THROWS_WITH(pace::measure::read_object_coverage(scratch.file("one.0001.exr"), {"bal"}),
                    scratch.file("one.0001.exr") +
                        ": --object (Cryptomatte layer \"ViewLayer.CryptoObject\"): unknown value \"bal\" (did you "
                        "mean \"ball\"?); expected one of ball, rock, wall");
  MatteFile empty;  // the manifest names the ball; no pixel holds it
  write_matte(scratch.file("empty.0001.exr"), empty);
  CHECK_THROWS_WITH(pace::measure::measure_frames_speed(scratch.file("empty.####.exr"), "", {"ball"}, 24.0),
                    Catch::Matchers::Contains("empty.0001.exr: frame 1: \"ball\" covers no pixel"));
}
