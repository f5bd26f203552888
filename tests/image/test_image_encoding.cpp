// pace writes EXR through OpenEXR (its own chunks for none, zip and zips) and PNG's chunks itself. The reference is
// OpenImageIO's writer given the settings pace gave it before (issue 25): EXR files of OpenEXR's compressors must be
// the same bytes; pace's zip chunks are a different deflate stream of the same data, so every EXR is also decoded, by
// OpenEXR's reader and by OpenImageIO's, and must give the reference's channels bit for bit and its attributes. A PNG's
// IDAT is pace's own deflate stream too: its other chunks must be libpng's bytes, its rows libpng's.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <OpenEXR/ImfThreading.h>
#include <OpenImageIO/imageio.h>
#include <zlib.h>
#include <catch2/catch.hpp>

#include "exr_decoded.h"
#include "pace/image/cryptomatte.h"
#include "pace/image/image_input.h"
#include "pace/image/image_output.h"
#include "scratch_directory.h"
#include "unrounded_value.h"

using namespace pace::image;
using namespace pace::test;

namespace {

constexpr std::array<std::pair<ExrCompression, const char*>, 8> compressions{{
    {ExrCompression::none, "none"},
    {ExrCompression::zip, "zip"},
    {ExrCompression::zips, "zips"},
    {ExrCompression::piz, "piz"},
    {ExrCompression::rle, "rle"},
    {ExrCompression::pxr24, "pxr24"},
    {ExrCompression::b44, "b44"},
    {ExrCompression::dwaa, "dwaa"},
}};

// Every value a multiple of 1/64 below 4: exact in half, so what reads back must equal it. The
// passes hold values no half could: a depth of 1/3, a pixel-unique float.
Image frame_with_passes(int width, int height) {
  Image image = make_image(width, height);
  image.background = {0.05f, 0.06f, 0.09f};
  image.aov_names = {"Z", "motion.X", "motion.Y"};
  image.aovs.resize(image.aov_names.size() * static_cast<std::size_t>(width * height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set_pixel(x, y, {x / 64.0f, y / 64.0f, (x + y) / 64.0f}, ((x * 7 + y) % 65) / 64.0f);
      const std::size_t at = 3 * static_cast<std::size_t>(y * width + x);
      image.aovs[at] = 1.0f / 3.0f + static_cast<float>(x);
      image.aovs[at + 1] = -0.1f * static_cast<float>(y);
      image.aovs[at + 2] = 1e-7f * static_cast<float>(x * y + 1);
    }
  }
  image.aov_attributes = cryptomatte_attributes(cryptomatte_object_layer, {"ball", "floor"});
  return image;
}

// Colours half cannot hold (unrounded_value.h), each rounded by the writer; the reference rounds
// them through OpenImageIO.
Image with_unrounded_colours(Image image) {
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = unrounded_value(i);
  return image;
}

// OpenImageIO's writer with the spec pace gave it before its own writers: the reference file.
std::string oiio_written(const Image& image, const std::string& path, const OutputMetadata& metadata,
                         const char* compression) {
  const bool exr = has_extension(path, ".exr");
  OIIO::ImageSpec spec(image.width, image.height, 4, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  spec.alpha_channel = 3;
  std::vector<float> all = {image.rgba.begin(), image.rgba.end()};
  if (!image.aov_names.empty()) {
    spec.channelformats.assign(4, spec.format);
    for (const std::string& name : image.aov_names) {
      spec.channelnames.push_back(name);
      spec.channelformats.push_back(OIIO::TypeDesc::FLOAT);
    }
    spec.nchannels = static_cast<int>(spec.channelnames.size());
    const std::size_t passes = image.aov_names.size();
    all.clear();
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
      all.insert(all.end(), &image.rgba[4 * p], &image.rgba[4 * p] + 4);
      all.insert(all.end(), &image.aovs[passes * p], &image.aovs[passes * p] + passes);
    }
    for (const auto& [name, value] : image.aov_attributes) spec.attribute(name, value);
  }
  spec.attribute("DateTime", "2000:01:01 00:00:00");
  spec.attribute("pace:scene_file", metadata.scene_file);
  if (exr) {
    const std::array<int, 2> fps = {static_cast<int>(metadata.fps), 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, fps.data());
    spec.attribute("pace:frame", metadata.frame);
    spec.attribute("compression", compression);
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("pace:background", OIIO::TypeVector, &image.background[0]);
  } else {
    spec.attribute("FramesPerSecond", std::to_string(static_cast<int>(metadata.fps)));
    spec.attribute("pace:frame", std::to_string(metadata.frame));
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("pace:background", "0.05 0.06 0.09");
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("png:compressionLevel", 3);
    spec.attribute("png:filter", 0x08);  // PNG_FILTER_NONE
    // Straight alpha, sRGB: pace's own encoding (tested in test_image_output.cpp), read back from
    // pace's file, so that only the file format is compared here.
    const Image back = read_image(path);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    REQUIRE(input != nullptr);
    std::vector<std::uint8_t> codes(image.rgba.size());
    REQUIRE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, codes.data()));
    const std::string reference = path + ".oiio.png";
    auto output = OIIO::ImageOutput::create(reference);
    REQUIRE(output != nullptr);
    REQUIRE(output->open(reference, spec));
    REQUIRE(output->write_image(OIIO::TypeDesc::UINT8, codes.data()));
    REQUIRE(output->close());
    return file_bytes(reference);
  }
  const std::string reference = path + ".oiio.exr";
  auto output = OIIO::ImageOutput::create(reference);
  REQUIRE(output != nullptr);
  REQUIRE(output->open(reference, spec));
  REQUIRE(output->write_image(OIIO::TypeDesc::FLOAT, all.data()));
  REQUIRE(output->close());
  return file_bytes(reference);
}

// CRC-32 as PNG defines it (ISO 3309, reflected polynomial 0xedb88320), bit by bit: a reference of
// its own, not zlib's table-driven crc32 that pace calls.
std::uint32_t reference_crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char byte : bytes) {
    crc ^= static_cast<unsigned char>(byte);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

struct PngChunk {
  std::string type, data;
  bool operator==(const PngChunk&) const = default;
};

// A PNG file's chunks, read by the specification's layout; each CRC must be the reference's.
std::vector<PngChunk> png_chunks(const std::string& file) {
  const std::string signature = "\x89PNG\r\n\x1a\n";
  REQUIRE(file.compare(0, signature.size(), signature) == 0);
  const auto big_endian = [&](std::size_t at) {
    REQUIRE(at + 4 <= file.size());
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(file[at + i]);
    return value;
  };
  std::vector<PngChunk> chunks;
  std::size_t at = signature.size();
  while (chunks.empty() || chunks.back().type != "IEND") {
    const std::uint32_t length = big_endian(at);
    REQUIRE(at + 12 + length <= file.size());
    const std::string typed = file.substr(at + 4, 4 + length);
    INFO("chunk " << typed.substr(0, 4) << " at byte " << at);
    CHECK(big_endian(at + 8 + length) == reference_crc32(typed));
    chunks.push_back({typed.substr(0, 4), typed.substr(4)});
    at += 12 + length;
  }
  CHECK(at == file.size());
  return chunks;
}

std::vector<PngChunk> chunks_other_than_idat(std::vector<PngChunk> chunks) {
  std::erase_if(chunks, [](const PngChunk& chunk) { return chunk.type == "IDAT"; });
  return chunks;
}

// The IDAT chunks' zlib stream, inflated by zlib: `raw_size` bytes, all of the stream.
std::vector<unsigned char> inflated_idat(const std::vector<PngChunk>& chunks, std::size_t raw_size) {
  std::string stream;
  for (const PngChunk& chunk : chunks)
    if (chunk.type == "IDAT") stream += chunk.data;
  std::vector<unsigned char> raw(raw_size + 1);  // one byte more: a longer stream shows
  uLongf inflated = raw.size();
  REQUIRE(uncompress(raw.data(), &inflated, reinterpret_cast<const Bytef*>(stream.data()),
                     static_cast<uLong>(stream.size())) == Z_OK);
  REQUIRE(inflated == raw_size);
  raw.resize(raw_size);
  return raw;
}

}  // namespace

TEST_CASE("EXR files decode to OpenImageIO's, with passes and Cryptomatte attributes, in every compression",
          "[image_encoding]") {
  const ScratchDirectory directory;
  // 35 rows: line blocks of 1, 16 and 32 end part-full
  const Image image = with_unrounded_colours(frame_with_passes(67, 35));
  const OutputMetadata metadata{24.0, 17, "scenes/preview.json"};
  for (const auto& [compression, name] : compressions) {
    INFO("compression " << name);
    Image written = image;
    if (compression == ExrCompression::pxr24 || compression == ExrCompression::b44 ||
        compression == ExrCompression::dwaa) {
      written.aov_names.clear();  // lossy: pace writes passes only losslessly
      written.aovs.clear();
      written.aov_attributes.clear();
    }
    const std::string path = directory.file(std::string("f.") + name + ".exr");
    write_image(written, path, metadata, compression);
    const std::string reference_bytes = oiio_written(written, path, metadata, name);
    const std::string reference = path + ".oiio.exr";
    for (const auto decoded : {decoded_by_openexr, decoded_by_openimageio}) {
      const DecodedExr mine = decoded(path);
      const DecodedExr theirs = decoded(reference);
      CHECK(mine.attributes == theirs.attributes);
      REQUIRE(mine.channels.size() == theirs.channels.size());
      for (const auto& [channel, pixels] : theirs.channels) {
        INFO("channel " << channel);
        CHECK(mine.channels.at(channel) == pixels);
      }
    }
    // No compression (pace's chunks, nothing deflated) and OpenEXR's own compressors: the same bytes.
    if (compression != ExrCompression::zip && compression != ExrCompression::zips)
      CHECK(file_bytes(path) == reference_bytes);
  }
}

TEST_CASE("a directly written EXR reads back through OpenImageIO with its channels, pixels and attributes",
          "[image_encoding]") {
  const ScratchDirectory directory;
  const Image image = frame_with_passes(20, 9);
  const std::string path = directory.file("f.exr");
  write_image(image, path, {24000.0 / 1001.0, 5, "s.json"}, ExrCompression::zip);
  auto input = OIIO::ImageInput::open(path);
  REQUIRE(input != nullptr);
  const OIIO::ImageSpec& spec = input->spec();
  CHECK(spec.channelnames == std::vector<std::string>{"R", "G", "B", "A", "Z", "motion.X", "motion.Y"});
  CHECK(spec.channelformat(0) == OIIO::TypeDesc::HALF);
  CHECK(spec.channelformat(3) == OIIO::TypeDesc::HALF);
  CHECK(spec.channelformat(4) == OIIO::TypeDesc::FLOAT);
  CHECK(spec.channelformat(6) == OIIO::TypeDesc::FLOAT);
  CHECK(spec.get_string_attribute("compression") == "zip");
  CHECK(spec.get_string_attribute("DateTime") == "2000:01:01 00:00:00");
  CHECK(spec.get_int_attribute("pace:frame", -1) == 5);
  CHECK(spec.get_string_attribute("pace:scene_file") == "s.json");
  const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond");
  REQUIRE(fps != nullptr);
  REQUIRE(fps->type() == OIIO::TypeRational);
  CHECK(static_cast<const int*>(fps->data())[0] == 24000);
  CHECK(static_cast<const int*>(fps->data())[1] == 1001);
  const OIIO::ParamValue* background = spec.find_attribute("pace:background");
  REQUIRE(background != nullptr);
  REQUIRE(background->type() == OIIO::TypeVector);
  CHECK(static_cast<const float*>(background->data())[1] == 0.06f);
  for (const auto& [name, value] : image.aov_attributes) CHECK(spec.get_string_attribute(name) == value);

  std::vector<float> all(7 * 20 * 9);
  REQUIRE(input->read_image(0, 0, 0, 7, OIIO::TypeDesc::FLOAT, all.data()));
  for (std::size_t p = 0; p < 20 * 9; ++p) {
    for (std::size_t c = 0; c < 4; ++c) REQUIRE(all[7 * p + c] == image.rgba[4 * p + c]);  // exact in half
    for (std::size_t c = 0; c < 3; ++c) REQUIRE(all[7 * p + 4 + c] == image.aovs[3 * p + c]);
  }
}

TEST_CASE("PNG files hold OpenImageIO's chunks, each CRC right, and an IDAT that inflates to its rows",
          "[image_encoding]") {
  const ScratchDirectory directory;
  Image image = frame_with_passes(67, 35);
  image.aov_names.clear();
  image.aovs.clear();
  image.aov_attributes.clear();
  for (const char* scene_file : {"scenes/x.json", ""}) {
    INFO("scene file '" << scene_file << "'");
    const OutputMetadata metadata{30.0, 3, scene_file};
    const std::string path = directory.file("f.png");
    write_image(image, path, metadata);
    const std::vector<PngChunk> mine = png_chunks(file_bytes(path));
    const std::vector<PngChunk> theirs = png_chunks(oiio_written(image, path, metadata, ""));
    // Every chunk but IDAT is libpng's, byte for byte, in libpng's order (pace wrote through it before).
    CHECK(chunks_other_than_idat(mine) == chunks_other_than_idat(theirs));
    // Both deflate the same unfiltered rows (a filter type byte of 0, then the pixels' bytes).
    const std::size_t raw_size = 35 * (1 + 4 * 67);
    CHECK(inflated_idat(mine, raw_size) == inflated_idat(theirs, raw_size));
  }
}

TEST_CASE("a PNG whose rows do not compress still decodes to its pixels", "[image_encoding]") {
  const ScratchDirectory directory;
  Image image = make_image(257, 19);
  std::uint32_t state = 12345;  // a linear congruential generator: bytes deflate cannot shrink
  for (float& value : image.rgba) {
    state = state * 1664525u + 1013904223u;
    value = static_cast<float>(state >> 24) / 255.0f;
  }
  const std::string path = directory.file("noise.png");
  write_image(image, path, {});
  const std::vector<PngChunk> chunks = png_chunks(file_bytes(path));
  const std::size_t raw_size = 19 * (1 + 4 * 257);
  const std::vector<unsigned char> rows = inflated_idat(chunks, raw_size);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the file's codes, not multiplied by alpha
  auto input = OIIO::ImageInput::open(path, &config);
  REQUIRE(input != nullptr);
  std::vector<std::uint8_t> codes(image.rgba.size());
  REQUIRE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, codes.data()));
  for (std::size_t y = 0; y < 19; ++y) {
    CHECK(rows[y * (1 + 4 * 257)] == 0);
    CHECK(std::equal(codes.begin() + static_cast<std::ptrdiff_t>(y * 4 * 257),
                     codes.begin() + static_cast<std::ptrdiff_t>((y + 1) * 4 * 257),
                     rows.begin() + static_cast<std::ptrdiff_t>(y * (1 + 4 * 257) + 1)));
  }
  // Alpha is the one byte straight alpha keeps as it is: the generator's, rounded.
  for (std::size_t i = 3; i < codes.size(); i += 4) REQUIRE(codes[i] == std::lround(image.rgba[i] * 255.0f));
}

TEST_CASE("EXR bytes do not depend on OpenEXR's thread count", "[image_encoding]") {
  const ScratchDirectory directory;
  const Image image = frame_with_passes(64, 80);
  for (const ExrCompression compression : {ExrCompression::zip, ExrCompression::zips, ExrCompression::piz}) {
    INFO("compression " << static_cast<int>(compression));
    write_image(image, directory.file("a.exr"), {}, compression);
    const int threads = Imf::globalThreadCount();
    Imf::setGlobalThreadCount(0);  // every line block on the calling thread
    write_image(image, directory.file("b.exr"), {}, compression);
    Imf::setGlobalThreadCount(3);  // runs of chunks split another way
    write_image(image, directory.file("c.exr"), {}, compression);
    Imf::setGlobalThreadCount(threads);
    CHECK(file_bytes(directory.file("a.exr")) == file_bytes(directory.file("b.exr")));
    CHECK(file_bytes(directory.file("a.exr")) == file_bytes(directory.file("c.exr")));
  }
}
