// pace packs and compresses the chunks of none, zip and zips EXR files itself (exr_scanline_chunks.h,
// exr_zip.h). The references are OpenEXR's own writer and reader and Imath's half rounding.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <zlib.h>
#include <catch2/catch.hpp>

#include "pace/image/image_output.h"
#include "scratch_directory.h"
#include "unrounded_value.h"

using namespace pace::image;
using namespace pace::test;

namespace {

// Smooth (compressible) values, or the unrounded ones.
Image edge_image(int width, int height, bool smooth) {
  Image image = make_image(width, height);
  image.aov_names = {"Z", "motion.X"};
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.aovs.resize(2 * pixels);
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = smooth ? static_cast<float>(i / 8 % 64) / 64.0f : unrounded_value(i);
  for (std::size_t i = 0; i < image.aovs.size(); ++i)
    image.aovs[i] = smooth ? 2.0f + static_cast<float>(i % 32) * 0.25f : unrounded_value(i) * 3.7f;
  return image;
}

// The same pixels written by OpenEXR's OutputFile: halves rounded by Imath, floats as they are.
void write_by_openexr(const Image& image, const std::string& path, Imf::Compression compression) {
  Imf::Header header(image.width, image.height);
  header.compression() = compression;
  for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
  for (const std::string& name : image.aov_names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  std::vector<Imath::half> halves(image.rgba.begin(), image.rgba.end());
  const std::size_t width = static_cast<std::size_t>(image.width);
  const std::size_t passes = image.aov_names.size();
  Imf::FrameBuffer frame;
  const char* const names[] = {"R", "G", "B", "A"};
  for (std::size_t c = 0; c < 4; ++c)
    frame.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.data() + c), 4 * 2, 4 * 2 * width));
  for (std::size_t c = 0; c < passes; ++c) {
    frame.insert(image.aov_names[c],
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.aovs.data() + c)), passes * 4,
                            passes * 4 * width));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(image.height);
}

// A chunk's data as stored, and inflated by zlib when it is compressed (smaller than `raw_size`).
std::vector<unsigned char> inflated_chunk(Imf::InputFile& file, int y, std::size_t raw_size) {
  const char* data = nullptr;
  int size = 0;
  file.rawPixelData(y, data, size);
  std::vector<unsigned char> bytes(raw_size);
  if (static_cast<std::size_t>(size) == raw_size) {
    std::memcpy(bytes.data(), data, raw_size);
    return bytes;
  }
  uLongf inflated = raw_size;
  REQUIRE(uncompress(bytes.data(), &inflated, reinterpret_cast<const Bytef*>(data), static_cast<uLong>(size)) == Z_OK);
  REQUIRE(inflated == raw_size);
  return bytes;
}

// The offset table of a single-part scanline file with `chunks` chunks of `lines` lines: found as the
// one place whose first entry points just past the table; each entry must point at its chunk (its
// first line's y), the chunks back to back up to the end of the file.
void check_offset_table(const std::string& bytes, int chunks, int lines) {
  const auto read = [&](std::size_t at, auto value) {
    REQUIRE(at + sizeof(value) <= bytes.size());
    std::memcpy(&value, bytes.data() + at, sizeof(value));
    return value;
  };
  const std::size_t table_size = 8 * static_cast<std::size_t>(chunks);
  std::size_t table = 8;
  while (table + table_size < bytes.size() && read(table, std::uint64_t{}) != table + table_size) ++table;
  REQUIRE(table + table_size < bytes.size());
  std::uint64_t expected = table + table_size;
  for (int chunk = 0; chunk < chunks; ++chunk) {
    INFO("chunk " << chunk);
    const auto offset = read(table + 8 * static_cast<std::size_t>(chunk), std::uint64_t{});
    REQUIRE(offset == expected);
    CHECK(read(offset, std::int32_t{}) == chunk * lines);
    expected = offset + 8 + static_cast<std::uint64_t>(read(offset + 4, std::int32_t{}));
  }
  CHECK(expected == bytes.size());
}

}  // namespace

TEST_CASE("pace's zip and zips chunks inflate to OpenEXR's, line block by line block", "[exr_chunks]") {
  const ScratchDirectory directory;
  for (const bool smooth : {true, false}) {
    const Image image = edge_image(67, 35, smooth);  // 35 rows: the last zip block part-full
    for (const auto& [compression, openexr, lines] : {std::tuple{ExrCompression::zip, Imf::ZIP_COMPRESSION, 16},
                                                      {ExrCompression::zips, Imf::ZIPS_COMPRESSION, 1}}) {
      INFO("smooth " << smooth << ", lines a chunk " << lines);
      write_image(image, directory.file("pace.exr"), {}, compression);
      write_by_openexr(image, directory.file("openexr.exr"), openexr);
      check_offset_table(file_bytes(directory.file("pace.exr")), (35 + lines - 1) / lines, lines);
      Imf::InputFile mine(directory.file("pace.exr").c_str());
      Imf::InputFile theirs(directory.file("openexr.exr").c_str());
      const std::size_t line_bytes = 67 * (4 * 2 + 2 * 4);
      for (int y = 0; y < 35; y += lines) {
        INFO("chunk at y " << y);
        const std::size_t raw_size = line_bytes * static_cast<std::size_t>(std::min(lines, 35 - y));
        CHECK(inflated_chunk(mine, y, raw_size) == inflated_chunk(theirs, y, raw_size));
      }
    }
  }
}

TEST_CASE("pace's own EXR chunks read back through OpenEXR at every width, Imath's halves and the exact floats",
          "[exr_chunks]") {
  const ScratchDirectory directory;
  // Widths around the 8-float (F16C) and 16-byte (predictor) steps, one and several line blocks.
  for (const int width : {1, 2, 3, 7, 8, 9, 15, 16, 17, 31, 33, 67}) {
    for (const int height : {1, 17}) {
      for (const ExrCompression compression : {ExrCompression::none, ExrCompression::zip, ExrCompression::zips}) {
        INFO("width " << width << ", height " << height << ", compression " << static_cast<int>(compression));
        const Image image = edge_image(width, height, false);
        const std::string path = directory.file("f.exr");
        write_image(image, path, {}, compression);
        Imf::InputFile file(path.c_str());
        const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        std::vector<std::uint16_t> halves(4 * pixels);
        std::vector<float> floats(2 * pixels);
        Imf::FrameBuffer frame;
        const char* const names[] = {"R", "G", "B", "A"};
        const std::size_t w = static_cast<std::size_t>(width);
        for (std::size_t c = 0; c < 4; ++c)
          frame.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.data() + c), 8, 8 * w));
        frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(floats.data()), 8, 8 * w));
        frame.insert("motion.X", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(floats.data() + 1), 8, 8 * w));
        file.setFrameBuffer(frame);
        file.readPixels(0, height - 1);
        for (std::size_t i = 0; i < halves.size(); ++i) REQUIRE(halves[i] == Imath::half(image.rgba[i]).bits());
        for (std::size_t i = 0; i < floats.size(); ++i)
          REQUIRE(std::memcmp(&floats[i], &image.aovs[i], sizeof(float)) == 0);
      }
    }
  }
}

TEST_CASE("zip and zips chunks that deflate cannot shrink are stored raw and read back", "[exr_chunks]") {
  const ScratchDirectory directory;
  Image image = edge_image(61, 20, true);
  std::uint32_t state = 2024;  // a linear congruential generator's top bits: nothing for deflate
  const auto noise = [&state] {
    state = state * 1664525u + 1013904223u;
    return state >> 16;
  };
  for (float& value : image.rgba) {  // any finite half: every one of its 16 bits noise
    Imath::half half;
    do half.setBits(static_cast<std::uint16_t>(noise()));
    while (!half.isFinite());
    value = half;
  }
  for (float& value : image.aovs) value = static_cast<float>(noise()) * 1e-5f;
  const std::size_t line_bytes = 61 * (4 * 2 + 2 * 4);
  for (const auto& [compression, lines] : {std::pair{ExrCompression::zip, 16}, {ExrCompression::zips, 1}}) {
    INFO("lines a chunk " << lines);
    const std::string path = directory.file("noise.exr");
    write_image(image, path, {}, compression);
    Imf::InputFile file(path.c_str());
    for (int y = 0; y < 20; y += lines) {
      INFO("chunk at y " << y);
      const char* data = nullptr;
      int size = 0;
      file.rawPixelData(y, data, size);
      // Stored: exactly the raw chunk's size (a zlib stream of it would be larger).
      CHECK(static_cast<std::size_t>(size) == line_bytes * static_cast<std::size_t>(std::min(lines, 20 - y)));
    }
    std::vector<float> floats(2 * 61 * 20);
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(floats.data()), 8, 8 * 61));
    frame.insert("motion.X", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(floats.data() + 1), 8, 8 * 61));
    std::vector<Imath::half> alpha(61 * 20);
    frame.insert("A", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(alpha.data()), 2, 2 * 61));
    file.setFrameBuffer(frame);
    file.readPixels(0, 19);
    for (std::size_t i = 0; i < floats.size(); ++i) REQUIRE(floats[i] == image.aovs[i]);
    for (std::size_t i = 0; i < alpha.size(); ++i) REQUIRE(static_cast<float>(alpha[i]) == image.rgba[4 * i + 3]);
  }
}
