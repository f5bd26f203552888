// FrameWriter: frames encoded and written on its own thread, each file atomically, in the order
// pushed; a failed write reported by finish() and the frames after it dropped.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

#include "pace/image/image.h"
#include "pace/sequence/frame_writer.h"
#include "scratch_directory.h"
#include "sequence_test_scene.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::scene;
using namespace pace::sequence;
using namespace pace::test;
using pace::test::ScratchDirectory;

namespace {

constexpr int width = 5, height = 3;

// Every pixel (0.125 * value, 0.25, 0.5) with alpha 1: exact in half float, different per value.
Image constant_image(int value) {
  Image image = make_image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.set_pixel(x, y, {0.125f * static_cast<float>(value), 0.25f, 0.5f});
  return image;
}

void check_constant_file(const std::string& path, int frame, int value) {
  INFO(path);
  const auto file = read_frame_file(path);
  REQUIRE(file);
  CHECK(file->width == width);
  CHECK(file->height == height);
  CHECK(file->frame == frame);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      CHECK(file->pixel(x, y) == glm::vec4(0.125f * static_cast<float>(value), 0.25f, 0.5f, 1));
}

}  // namespace

TEST_CASE("the frame writer writes each frame pushed, in order, and calls back once it is on disk",
          "[sequence][writer]") {
  const ScratchDirectory out;
  std::vector<int> called;  // the callback runs on the writer thread, read here after finish()
  std::vector<bool> on_disk_when_called;
  FrameWriter writer(OutputMetadata{24, 0, "test.json"}, ExrCompression::zip, [&](int frame, const std::string& path) {
    called.push_back(frame);
    on_disk_when_called.push_back(read_frame_file(path).has_value());
  });
  for (const int frame : {3, 1, 7, 4, 9})
    writer.push(frame, sequence_frame_file(out.path(), frame), constant_image(frame));
  CHECK_FALSE(writer.finish());
  CHECK_FALSE(writer.failed());
  CHECK(writer.written() == 5);
  CHECK(called == std::vector<int>{3, 1, 7, 4, 9});
  CHECK(on_disk_when_called == std::vector<bool>(5, true));
  for (const int frame : {3, 1, 7, 4, 9}) check_constant_file(sequence_frame_file(out.path(), frame), frame, frame);
  CHECK(directory_entries(out.path()).size() == 5);  // no temporaries left
  CHECK_FALSE(writer.finish());                      // a second finish() is harmless
}

TEST_CASE("the frame writer hands back written frames' memory, never a frame still to be written",
          "[sequence][writer]") {
  const ScratchDirectory out;
  FrameWriter writer(OutputMetadata{24, 0, "test.json"}, ExrCompression::zip);
  CHECK(writer.spare_image().rgba.empty());  // nothing written yet
  Image first = constant_image(1);
  const float* memory = first.rgba.data();
  writer.push(1, sequence_frame_file(out.path(), 1), std::move(first));
  CHECK_FALSE(writer.finish());
  const Image spare = writer.spare_image();
  CHECK(spare.rgba.data() == memory);                             // the frame's own pixels, not a copy
  CHECK(writer.spare_image().rgba.empty());                       // handed out once
  check_constant_file(sequence_frame_file(out.path(), 1), 1, 1);  // and written before it was handed back
  CHECK(writer.encode_seconds() > 0);
}

TEST_CASE("the frame writer replaces an existing file whole and leaves no temporary file", "[sequence][writer]") {
  const ScratchDirectory out;
  const std::string path = sequence_frame_file(out.path(), 2);
  const std::string old_text = "not an image";
  pace::test::write_text(path, old_text);
  // 1024 x 1024 uncompressed: 8 MiB of half floats, long enough to write that a reader looking
  // meanwhile would see a file being filled in if it were written in place.
  constexpr int side = 1024;
  Image image = make_image(side, side);
  std::set<std::uintmax_t> sizes_seen;
  {
    FrameWriter writer(OutputMetadata{}, ExrCompression::none);
    writer.push(2, path, std::move(image));
    while (writer.written() == 0) {
      std::error_code missing;
      sizes_seen.insert(std::filesystem::file_size(path, missing));  // (uintmax_t)-1 when missing
    }
  }  // the destructor waits for the queued frame (it is written already)
  const std::uintmax_t new_size = std::filesystem::file_size(path);
  for (const std::uintmax_t size : sizes_seen) {
    INFO("a reader saw " << size << " bytes");
    CHECK((size == old_text.size() || size == new_size));  // the old file, or the whole new one
  }
  const auto file = read_frame_file(path);
  REQUIRE(file);
  CHECK(file->width == side);
  CHECK(file->pixel(side - 1, side - 1) == glm::vec4(0, 0, 0, 1));  // make_image: opaque black
  CHECK(directory_entries(out.path()) == std::set<std::string>{"ball.0002.exr"});
}

TEST_CASE("the frame writer's destructor writes the frames still queued", "[sequence][writer]") {
  const ScratchDirectory out;
  {
    FrameWriter writer(OutputMetadata{}, ExrCompression::zip);
    for (const int frame : {1, 2, 3}) writer.push(frame, sequence_frame_file(out.path(), frame), constant_image(frame));
  }
  for (const int frame : {1, 2, 3}) check_constant_file(sequence_frame_file(out.path(), frame), frame, frame);
}

TEST_CASE("the frame writer reports the first failed write and drops the frames after it", "[sequence][writer]") {
  const ScratchDirectory out;
  // A regular file where a directory should be: the write fails, even for root.
  pace::test::write_text(out.file("not_a_directory"), "");
  const std::string unwritable = out.file("not_a_directory/ball.0002.exr");
  std::vector<int> called;
  FrameWriter writer(OutputMetadata{}, ExrCompression::zip,
                     [&](int frame, const std::string&) { called.push_back(frame); });
  writer.push(1, sequence_frame_file(out.path(), 1), constant_image(1));
  writer.push(2, unwritable, constant_image(2));
  writer.push(3, sequence_frame_file(out.path(), 3), constant_image(3));
  const std::optional<std::string> error = writer.finish();
  REQUIRE(error);
  INFO(*error);
  CHECK(error->find("not_a_directory") != std::string::npos);  // it names where
  CHECK(writer.failed());
  CHECK(writer.written() == 1);
  CHECK(called == std::vector<int>{1});
  check_constant_file(sequence_frame_file(out.path(), 1), 1, 1);
  CHECK_FALSE(std::filesystem::exists(sequence_frame_file(out.path(), 3)));
  CHECK(directory_entries(out.path()) == std::set<std::string>{"ball.0001.exr", "not_a_directory"});
}
