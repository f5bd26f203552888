// Image files written through OpenImageIO, read back through OpenImageIO.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include "pace/image/image_input.h"
#include "pace/image/image_output.h"
#include "scratch_directory.h"

using namespace pace::image;
using namespace pace::test;

namespace {

// A horizontal ramp 0..1.5 in red, a vertical ramp in green, constant blue, alpha falling from 1
// at the top-left corner: every pixel differs.
Image gradient(int width, int height) {
  Image image = make_image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float alpha = 1.0f - 0.5f * (static_cast<float>(x) / (width - 1) + static_cast<float>(y) / (height - 1));
      image.set_pixel(x, y, {1.5f * x / (width - 1), static_cast<float>(y) / (height - 1), 0.25f}, alpha);
    }
  }
  return image;
}

std::unique_ptr<OIIO::ImageInput> open_file(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  REQUIRE(input != nullptr);
  return input;
}

float srgb_decoded(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

TEST_CASE("EXR files are RGBA half float with frame rate, frame and scene metadata", "[image_output]") {
  const ScratchDirectory directory;
  const std::string path = directory.file("nested/dir/frame.0012.exr");  // directories are created
  Image image = gradient(33, 17);
  image.background = {0.05f, 0.06f, 0.09f};
  write_image(image, path, {24.0, 12, "scenes/bounce.json"});

  auto input = open_file(path);
  const OIIO::ImageSpec& spec = input->spec();
  CHECK(spec.width == 33);
  CHECK(spec.height == 17);
  CHECK(spec.nchannels == 4);
  CHECK(spec.channelnames == std::vector<std::string>{"R", "G", "B", "A"});
  CHECK(spec.alpha_channel == 3);
  const OIIO::ParamValue* background = spec.find_attribute("pace:background");
  REQUIRE(background != nullptr);
  REQUIRE(background->type() == OIIO::TypeVector);  // OpenEXR's v3f
  CHECK(static_cast<const float*>(background->data())[2] == 0.09f);
  CHECK(spec.format == OIIO::TypeDesc::HALF);
  const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond");
  REQUIRE(fps != nullptr);
  REQUIRE(fps->type() == OIIO::TypeRational);
  CHECK(static_cast<const int*>(fps->data())[0] == 24);
  CHECK(static_cast<const int*>(fps->data())[1] == 1);
  CHECK(spec.get_int_attribute("pace:frame", -1) == 12);
  CHECK(spec.get_string_attribute("pace:scene_file") == "scenes/bounce.json");
  CHECK(spec.get_string_attribute("compression") == "zip");
  // Only the renamed file is left, no temporary.
  CHECK(std::distance(std::filesystem::directory_iterator(directory.path() / "nested/dir"),
                      std::filesystem::directory_iterator()) == 1);
}

TEST_CASE("NTSC frame rates are stored as exact rationals", "[image_output]") {
  const ScratchDirectory directory;
  write_image(gradient(4, 4), directory.file("a.exr"), {24000.0 / 1001.0, 1, "s.json"}, ExrCompression::piz);
  auto input = open_file(directory.file("a.exr"));
  const OIIO::ParamValue* fps = input->spec().find_attribute("FramesPerSecond");
  REQUIRE(fps != nullptr);
  CHECK(static_cast<const int*>(fps->data())[0] == 24000);
  CHECK(static_cast<const int*>(fps->data())[1] == 1001);
  CHECK(input->spec().get_string_attribute("compression") == "piz");
  write_image(gradient(4, 4), directory.file("a.png"), {30000.0 / 1001.0, 1, "s.json"});
  CHECK(open_file(directory.file("a.png"))->spec().get_string_attribute("FramesPerSecond") == "30000/1001");
}

TEST_CASE("EXR pixels, alpha included, read back equal to half precision", "[image_output]") {
  const ScratchDirectory directory;
  Image original = gradient(40, 20);
  original.background = {0.25f, 0.5f, 0.125f};
  write_image(original, directory.file("g.exr"), {25.0, 3, "s.json"}, ExrCompression::none);
  const Image back = read_image(directory.file("g.exr"));
  REQUIRE(back.width == 40);
  REQUIRE(back.height == 20);
  CHECK(back.background == original.background);
  for (std::size_t i = 0; i < original.rgba.size(); ++i) {
    REQUIRE(back.rgba[i] == Approx(original.rgba[i]).margin(1e-3));  // half: 11-bit mantissa
  }
}

TEST_CASE("an image file without alpha reads back opaque", "[image_output]") {
  const ScratchDirectory directory;
  const std::string path = directory.file("rgb.exr");
  auto output = OIIO::ImageOutput::create(path);
  REQUIRE(output != nullptr);
  const std::vector<float> pixels = {0.5f, 0.25f, 0.125f, 1.0f, 2.0f, 3.0f};
  REQUIRE(output->open(path, OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::FLOAT)));
  REQUIRE(output->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  REQUIRE(output->close());
  const Image image = read_image(path);
  CHECK(image.pixel(1, 0) == glm::vec3(1.0f, 2.0f, 3.0f));
  CHECK(image.alpha(0, 0) == 1.0f);
  CHECK(image.alpha(1, 0) == 1.0f);
}

// IEC 61966-2-1 in double, computed here: the reference 8-bit code of a linear value.
int expected_code(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return static_cast<int>(std::lround(encoded * 255));
}

// The file's bytes as stored: OpenImageIO told not to multiply colour by alpha on reading.
std::vector<std::uint8_t> stored_bytes(const std::string& path, OIIO::ImageSpec& spec) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path, &config);
  REQUIRE(input != nullptr);
  spec = input->spec();
  std::vector<std::uint8_t> codes(static_cast<std::size_t>(spec.width * spec.height * spec.nchannels));
  REQUIRE(input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, codes.data()));
  return codes;
}

}  // namespace

TEST_CASE("PNG files are RGBA 8-bit sRGB-encoded with the metadata as text", "[image_output]") {
  const ScratchDirectory directory;
  const Image original = gradient(30, 10);
  write_image(original, directory.file("f.png"), {30.0, 7, "scenes/x.json"});
  OIIO::ImageSpec spec;
  const std::vector<std::uint8_t> codes = stored_bytes(directory.file("f.png"), spec);
  CHECK(spec.width == 30);
  CHECK(spec.height == 10);
  CHECK(spec.nchannels == 4);
  CHECK(spec.alpha_channel == 3);
  CHECK(spec.format == OIIO::TypeDesc::UINT8);
  CHECK(spec.get_string_attribute("FramesPerSecond") == "30");
  CHECK(spec.get_string_attribute("pace:frame") == "7");
  CHECK(spec.get_string_attribute("pace:scene_file") == "scenes/x.json");
  CHECK(spec.get_string_attribute("pace:background") == "0 0 0");

  // Pixel (0, 0) is opaque: red 0, green 0, blue 0.25 linear. Over a black background straight
  // colour is RGB / A: pixel (15, 5) has A = 1 - (15/29 + 5/9) / 2.
  CHECK(static_cast<int>(codes[0]) == 0);
  CHECK(static_cast<int>(codes[2]) == expected_code(0.25));
  CHECK(static_cast<int>(codes[3]) == 255);
  const double alpha = 1.0 - 0.5 * (15.0 / 29 + 5.0 / 9);
  const std::size_t at = 4 * (5 * 30 + 15);
  CHECK(static_cast<int>(codes[at]) == expected_code(1.5 * 15 / 29 / alpha));
  CHECK(static_cast<int>(codes[at + 1]) == expected_code(5.0 / 9 / alpha));
  CHECK(static_cast<int>(codes[at + 2]) == expected_code(0.25 / alpha));
  CHECK(static_cast<int>(codes[at + 3]) == static_cast<int>(std::lround(alpha * 255)));  // alpha is linear
}

TEST_CASE("PNG alpha is straight: the foreground colour, uncomposited from the background", "[image_output]") {
  // Three pixels over a blue-grey background: nothing covered, a quarter covered by orange, fully
  // covered by orange. What a render holds is the mix RGB = A * F + (1 - A) * background.
  const glm::dvec3 background{0.05, 0.06, 0.09};
  const glm::dvec3 orange{0.8, 0.4, 0.2};
  Image image = make_image(3, 1);
  image.background = glm::vec3(background);
  image.set_pixel(0, 0, glm::vec3(background), 0.0f);
  image.set_pixel(1, 0, glm::vec3(0.25 * orange + 0.75 * background), 0.25f);
  image.set_pixel(2, 0, glm::vec3(orange), 1.0f);
  const ScratchDirectory directory;
  write_image(image, directory.file("edge.png"), {});

  OIIO::ImageSpec spec;
  const std::vector<std::uint8_t> codes = stored_bytes(directory.file("edge.png"), spec);
  CHECK(spec.get_string_attribute("pace:background") == "0.05 0.06 0.09");
  for (int c = 0; c < 3; ++c) {
    INFO("channel " << c);
    CHECK(static_cast<int>(codes[static_cast<std::size_t>(c)]) == expected_code(background[c]));
    CHECK(static_cast<int>(codes[4 + static_cast<std::size_t>(c)]) == expected_code(orange[c]));
    CHECK(static_cast<int>(codes[8 + static_cast<std::size_t>(c)]) == expected_code(orange[c]));
  }
  CHECK(static_cast<int>(codes[3]) == 0);
  CHECK(static_cast<int>(codes[7]) == 64);  // 0.25 * 255 = 63.75
  CHECK(static_cast<int>(codes[11]) == 255);

  // Read back, the straight colour goes over the background again: the mix the render held.
  const Image back = read_image(directory.file("edge.png"));
  CHECK(back.background == image.background);
  const double quarter = 64.0 / 255;
  for (int c = 0; c < 3; ++c) {
    INFO("channel " << c);
    const double foreground = srgb_decoded(expected_code(orange[c]) / 255.0f);
    CHECK(back.pixel(1, 0)[c] == Approx(quarter * foreground + (1 - quarter) * background[c]).margin(1e-6));
    CHECK(back.pixel(0, 0)[c] == Approx(background[c]).margin(1e-6));
  }
  CHECK(back.alpha(1, 0) == Approx(quarter));
}

TEST_CASE("PNG pixels that repeat their neighbour, or differ from it in one channel, each get their own codes",
          "[image_output]") {
  // Over black, straight colour is RGB / A. Runs of one pixel (the encoder copies a repeated
  // pixel's bytes), broken by pixels that differ in alpha only, in blue only, in red only.
  struct Pixel {
    glm::dvec3 rgb;
    double alpha;
  };
  const std::vector<Pixel> pixels = {
      {{0.25, 0.5, 0.75}, 1.0}, {{0.25, 0.5, 0.75}, 1.0}, {{0.25, 0.5, 0.75}, 1.0}, {{0.25, 0.5, 0.75}, 0.8},
      {{0.25, 0.5, 0.75}, 0.8}, {{0.25, 0.5, 0.7}, 0.8},  {{0.2, 0.5, 0.7}, 0.8},   {{0.2, 0.5, 0.7}, 0.8},
      {{0.0, 0.0, 0.0}, 0.0},   {{0.0, 0.0, 0.0}, 0.0},   {{0.25, 0.5, 0.75}, 1.0}, {{0.25, 0.5, 0.75}, 1.0},
  };
  Image image = make_image(static_cast<int>(pixels.size()), 1);
  for (std::size_t i = 0; i < pixels.size(); ++i)
    image.set_pixel(static_cast<int>(i), 0, glm::vec3(pixels[i].rgb), static_cast<float>(pixels[i].alpha));
  const ScratchDirectory directory;
  write_image(image, directory.file("runs.png"), {});
  OIIO::ImageSpec spec;
  const std::vector<std::uint8_t> codes = stored_bytes(directory.file("runs.png"), spec);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    INFO("pixel " << i);
    const double alpha = static_cast<float>(pixels[i].alpha);
    for (int c = 0; c < 3; ++c) {
      const double straight = alpha > 0 ? static_cast<float>(pixels[i].rgb[c]) / alpha : 0.0;
      CHECK(static_cast<int>(codes[4 * i + static_cast<std::size_t>(c)]) == expected_code(straight));
    }
    CHECK(static_cast<int>(codes[4 * i + 3]) == static_cast<int>(std::lround(alpha * 255)));
  }
}

TEST_CASE("PNG pixels decode back to linear", "[image_output]") {
  const ScratchDirectory directory;
  write_image(gradient(30, 10), directory.file("f.png"), {30.0, 7, "scenes/x.json"});
  const Image back = read_image(directory.file("f.png"));  // decoded back to linear
  CHECK(back.pixel(0, 0).b == Approx(srgb_decoded(expected_code(0.25) / 255.0f)));
  CHECK(back.alpha(0, 0) == 1.0f);
}

TEST_CASE("writing the same image twice gives byte-identical files", "[image_output]") {
  const ScratchDirectory directory;
  const Image image = gradient(64, 32);
  for (const char* extension : {".exr", ".png"}) {
    INFO(extension);
    const std::string first = directory.file(std::string("a") + extension);
    const std::string second = directory.file(std::string("b") + extension);
    write_image(image, first, {24.0, 5, "s.json"});
    write_image(image, second, {24.0, 5, "s.json"});
    const std::string bytes = file_bytes(first);
    CHECK(bytes.size() > 100);
    CHECK(bytes == file_bytes(second));
  }
}

TEST_CASE("a failed write throws OpenImageIO's reason and leaves nothing behind", "[image_output]") {
  const ScratchDirectory directory;
  write_text(directory.file("blocker"), "a file where a directory should be");
  CHECK_THROWS_AS(write_image(gradient(4, 4), directory.file("blocker/x.exr"), {}), std::runtime_error);
  CHECK_THROWS_WITH(write_image(gradient(4, 4), directory.file("x.tiff"), {}), Catch::Contains(".tiff"));
  Image bad = gradient(4, 4);
  bad.rgba.pop_back();
  CHECK_THROWS_AS(write_image(bad, directory.file("x.exr"), {}), std::invalid_argument);
  CHECK(std::distance(std::filesystem::directory_iterator(directory.path()), std::filesystem::directory_iterator()) ==
        1);
  CHECK_THROWS_WITH(read_image(directory.file("missing.exr")), Catch::Contains("missing.exr"));
}
