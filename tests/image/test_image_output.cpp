// Image files written through OpenImageIO, read back through OpenImageIO.
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include "pace/image/image_output.h"
#include "scratch_directory.h"

using namespace pace::render;
using namespace pace::test;

namespace {

// A horizontal ramp 0..1.5 in red, a vertical ramp in green, constant blue: every pixel differs.
Image gradient(int width, int height) {
  Image image = make_image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * width + x);
      image.rgb[at] = 1.5f * x / (width - 1);
      image.rgb[at + 1] = static_cast<float>(y) / (height - 1);
      image.rgb[at + 2] = 0.25f;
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

}  // namespace

TEST_CASE("EXR files are RGB half float with frame rate, frame and scene metadata", "[image_output]") {
  const ScratchDirectory directory;
  const std::string path = directory.file("nested/dir/frame.0012.exr");  // directories are created
  write_image(gradient(33, 17), path, {24.0, 12, "scenes/bounce.json"});

  auto input = open_file(path);
  const OIIO::ImageSpec& spec = input->spec();
  CHECK(spec.width == 33);
  CHECK(spec.height == 17);
  CHECK(spec.nchannels == 3);
  CHECK(spec.channelnames == std::vector<std::string>{"R", "G", "B"});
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

TEST_CASE("EXR pixels read back equal to half precision", "[image_output]") {
  const ScratchDirectory directory;
  const Image original = gradient(40, 20);
  write_image(original, directory.file("g.exr"), {25.0, 3, "s.json"}, ExrCompression::none);
  const Image back = read_image(directory.file("g.exr"));
  REQUIRE(back.width == 40);
  REQUIRE(back.height == 20);
  for (std::size_t i = 0; i < original.rgb.size(); ++i) {
    REQUIRE(back.rgb[i] == Approx(original.rgb[i]).margin(1e-3));  // half: 11-bit mantissa
  }
}

TEST_CASE("PNG files are RGB 8-bit sRGB-encoded with the metadata as text", "[image_output]") {
  const ScratchDirectory directory;
  const Image original = gradient(30, 10);
  write_image(original, directory.file("f.png"), {30.0, 7, "scenes/x.json"});
  auto input = open_file(directory.file("f.png"));
  const OIIO::ImageSpec& spec = input->spec();
  CHECK(spec.width == 30);
  CHECK(spec.height == 10);
  CHECK(spec.nchannels == 3);
  CHECK(spec.format == OIIO::TypeDesc::UINT8);
  CHECK(spec.get_string_attribute("FramesPerSecond") == "30");
  CHECK(spec.get_string_attribute("pace:frame") == "7");
  CHECK(spec.get_string_attribute("pace:scene_file") == "scenes/x.json");

  std::vector<std::uint8_t> codes(30 * 10 * 3);
  REQUIRE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, codes.data()));
  // Pixel (15, 5): red 1.5 * 15 / 29 linear, green 5/9, blue 0.25; reference sRGB codes from
  // the IEC 61966-2-1 formula computed here in double.
  const auto expected_code = [](double linear) {
    const double v = std::clamp(linear, 0.0, 1.0);
    const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    return static_cast<int>(std::lround(encoded * 255));
  };
  const std::size_t at = 3 * (5 * 30 + 15);
  CHECK(static_cast<int>(codes[at]) == expected_code(1.5 * 15 / 29));
  CHECK(static_cast<int>(codes[at + 1]) == expected_code(5.0 / 9));
  CHECK(static_cast<int>(codes[at + 2]) == expected_code(0.25));
  CHECK(static_cast<int>(codes[3 * (5 * 30 + 29)]) == 255);  // 1.5 clamps to white

  const Image back = read_image(directory.file("f.png"));  // decoded back to linear
  CHECK(back.pixel(15, 5).b == Approx(srgb_decoded(expected_code(0.25) / 255.0f)));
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
  bad.rgb.pop_back();
  CHECK_THROWS_AS(write_image(bad, directory.file("x.exr"), {}), std::invalid_argument);
  CHECK(std::distance(std::filesystem::directory_iterator(directory.path()), std::filesystem::directory_iterator()) ==
        1);
  CHECK_THROWS_WITH(read_image(directory.file("missing.exr")), Catch::Contains("missing.exr"));
}
