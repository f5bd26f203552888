// check_frame_file: whole frames (written by OpenImageIO, an independent writer, and by pace) are
// complete with the channels their writer was given; every truncation, a flipped byte in a PNG,
// a tiled EXR and files that are not images are not.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include "pace/image/frame_file_check.h"
#include "pace/image/image_output.h"
#include "scratch_directory.h"

using namespace pace::image;
using namespace pace::test;

namespace {

// Written by OpenImageIO with the channel names given here: the expected names come from the
// test, not from the code under test.
void write_with_oiio(const std::string& path, const std::vector<std::string>& channels, OIIO::TypeDesc type,
                     int tile = 0) {
  constexpr int width = 37;
  constexpr int height = 53;  // several of zip's 16-line blocks, the last one short
  OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), type);
  spec.channelnames = channels;
  if (tile > 0) spec.tile_width = spec.tile_height = tile;
  std::vector<float> pixels(static_cast<std::size_t>(width * height) * channels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<float>(i % 97) / 97.0f;
  auto output = OIIO::ImageOutput::create(path);
  REQUIRE(output);
  REQUIRE(output->open(path, spec));
  REQUIRE(output->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  REQUIRE(output->close());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Strict prefix lengths of a file of `size` bytes: inside the header, every 1/40 of the way, and
// just short of the end.
std::vector<std::size_t> truncations(std::size_t size) {
  std::vector<std::size_t> lengths{0, 1, 4, 8, 33, size / 3, size / 2, size - 13, size - 4, size - 1};
  for (std::size_t length = 0; length < size; length += std::max<std::size_t>(1, size / 40)) lengths.push_back(length);
  return lengths;
}

void check_every_truncation_fails(const ScratchDirectory& directory, const std::string& path) {
  const std::string bytes = file_bytes(path);
  for (const std::size_t length : truncations(bytes.size())) {
    INFO(path << " cut to " << length << " of " << bytes.size() << " bytes");
    const std::string cut = directory.file("cut" + std::filesystem::path(path).extension().string());
    write_bytes(cut, bytes.substr(0, length));
    CHECK_FALSE(check_frame_file(cut).complete);
  }
}

}  // namespace

TEST_CASE("check_frame_file: whole EXR and PNG files are complete, with their channels", "[frame_file_check]") {
  const ScratchDirectory directory;
  write_with_oiio(directory.file("rgba.exr"), {"R", "G", "B", "A"}, OIIO::TypeDesc::HALF);
  write_with_oiio(directory.file("passes.exr"), {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"}, OIIO::TypeDesc::FLOAT);
  write_with_oiio(directory.file("rgba.png"), {"R", "G", "B", "A"}, OIIO::TypeDesc::UINT8);
  write_with_oiio(directory.file("grey.png"), {"Y"}, OIIO::TypeDesc::UINT8);
  write_with_oiio(directory.file("rgb16.png"), {"R", "G", "B"}, OIIO::TypeDesc::UINT16);
  const auto check = [&](const std::string& name) { return check_frame_file(directory.file(name)); };
  CHECK(check("rgba.exr").complete);
  // OpenEXR stores channels sorted by name (the file order; OpenImageIO puts R, G, B, A first).
  CHECK(check("rgba.exr").channels == std::vector<std::string>{"A", "B", "G", "R"});
  CHECK(check("passes.exr").complete);
  CHECK(check("passes.exr").channels == std::vector<std::string>{"A", "B", "G", "N.X", "N.Y", "N.Z", "R", "Z"});
  CHECK(check("rgba.png").channels == std::vector<std::string>{"R", "G", "B", "A"});
  CHECK(check("grey.png").channels == std::vector<std::string>{"Y"});
  CHECK(check("rgb16.png").channels == std::vector<std::string>{"R", "G", "B"});

  // pace's own writers, for every EXR compression they offer.
  const Image image = make_image(40, 70);
  write_image(image, directory.file("pace.png"), {});
  CHECK(check("pace.png").complete);
  for (const ExrCompression compression :
       {ExrCompression::none, ExrCompression::zip, ExrCompression::zips, ExrCompression::piz, ExrCompression::rle,
        ExrCompression::pxr24, ExrCompression::b44, ExrCompression::dwaa}) {
    INFO("compression " << static_cast<int>(compression));
    write_image(image, directory.file("pace.exr"), {}, compression);
    CHECK(check("pace.exr").complete);
  }
}

TEST_CASE("check_frame_file: every truncated frame is incomplete", "[frame_file_check]") {
  const ScratchDirectory directory;
  write_with_oiio(directory.file("oiio.exr"), {"R", "G", "B", "A", "Z"}, OIIO::TypeDesc::FLOAT);
  write_with_oiio(directory.file("oiio.png"), {"R", "G", "B", "A"}, OIIO::TypeDesc::UINT8);
  Image image = make_image(40, 70);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<float>(i % 13) / 13.0f;
  write_image(image, directory.file("pace.exr"), {});
  write_image(image, directory.file("pace.png"), {});
  for (const char* name : {"oiio.exr", "oiio.png", "pace.exr", "pace.png"})
    check_every_truncation_fails(directory, directory.file(name));
}

TEST_CASE("check_frame_file: damaged, tiled, foreign and missing files are incomplete", "[frame_file_check]") {
  const ScratchDirectory directory;
  Image image = make_image(40, 70);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<float>(i % 13) / 13.0f;
  write_image(image, directory.file("f.png"), {});
  const std::string png = file_bytes(directory.file("f.png"));
  // One bit flipped in the middle of the pixel data: its chunk's CRC no longer matches.
  std::string flipped = png;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  write_bytes(directory.file("flipped.png"), flipped);
  CHECK_FALSE(check_frame_file(directory.file("flipped.png")).complete);
  // Bytes after IEND: not the file pace wrote.
  write_bytes(directory.file("trailing.png"), png + "x");
  CHECK_FALSE(check_frame_file(directory.file("trailing.png")).complete);

  write_with_oiio(directory.file("tiled.exr"), {"R", "G", "B", "A"}, OIIO::TypeDesc::HALF, 16);
  CHECK_FALSE(check_frame_file(directory.file("tiled.exr")).complete);
  write_bytes(directory.file("text.exr"), "not an image at all, though long enough to have a header");
  CHECK_FALSE(check_frame_file(directory.file("text.exr")).complete);
  CHECK_FALSE(check_frame_file(directory.file("missing.exr")).complete);
  CHECK_FALSE(check_frame_file(directory.path().string()).complete);
}
