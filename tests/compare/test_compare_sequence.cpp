// Sequences compared frame by frame: matching, missing, restricted and with difference images.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "compare_test_support.h"
#include "pace/compare/compare_report.h"
#include "pace/compare/compare_sequence.h"

using namespace pace::compare;
using pace::cli::test::gradient;
using pace::cli::test::write_test_image;
using pace::test::ScratchDirectory;

namespace {

// Frame f of a 16x16 "render": the gradient moved f pixels right.
test::PixelFunction frame_image(int frame) {
  return [frame](int x, int y, int c) { return gradient(x + frame, y, c); };
}

// Writes frames `frames` of `pattern` (a "{:04d}" fmt pattern); `broken` frames get one pixel off.
void write_sequence(const std::string& pattern, const std::vector<int>& frames, const std::vector<int>& broken = {}) {
  for (const int frame : frames) {
    const bool is_broken = std::find(broken.begin(), broken.end(), frame) != broken.end();
    const auto clean = frame_image(frame);
    write_test_image(fmt::format(fmt::runtime(pattern), frame), 16, 16, [&](int x, int y, int c) {
      return clean(x, y, c) + (is_broken && x == 4 && y == 4 && c == 0 ? 0.2f : 0.0f);
    });
  }
}

std::vector<int> frames_with(const SequenceReport& report, CompareResult result) {
  std::vector<int> frames;
  for (const auto& frame : report.frames)
    if (frame.report.result == result) frames.push_back(*frame.frame);
  return frames;
}

}  // namespace

TEST_CASE("matching sequences pass frame by frame", "[compare][sequence]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {1, 2, 3, 4});
  write_sequence(scratch.file("b.{:04d}.png"), {1, 2, 3, 4});
  std::vector<int> seen;
  const SequenceReport report =
      compare_sequences({scratch.file("a.####.png"), scratch.file("b.%04d.png"), std::nullopt, {}},
                        [&](const FrameComparison& frame) { seen.push_back(*frame.frame); });
  CHECK(report.worst == CompareResult::pass);
  CHECK(report.passed == 4);
  CHECK(report.failed == 0);
  CHECK(seen == std::vector<int>{1, 2, 3, 4});
  CHECK(report.frames[2].path_a == scratch.file("a.0003.png"));
  CHECK(report.frames[2].path_b == scratch.file("b.0003.png"));
  CHECK(format_summary(report) == "4 frames compared: 4 passed, 0 warned, 0 failed");
}

TEST_CASE("a frame missing on either side fails with exit code 4", "[compare][sequence]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {1, 2, 3, 5});
  write_sequence(scratch.file("b.{:04d}.png"), {1, 2, 3, 4});
  const SequenceReport report =
      compare_sequences({scratch.file("a.####.png"), scratch.file("b.####.png"), std::nullopt, {}});
  CHECK(frames_with(report, CompareResult::pass) == std::vector<int>{1, 2, 3});
  CHECK(frames_with(report, CompareResult::file_error) == std::vector<int>{4, 5});
  CHECK(report.worst == CompareResult::file_error);
  CHECK(report.failed == 2);
  CHECK(report.missing_or_unreadable == 2);
  CHECK_THAT(report.frames[3].report.error, Catch::Contains(scratch.file("a.0004.png")));
  CHECK_THAT(report.frames[4].report.error, Catch::Contains(scratch.file("b.0005.png")));
  CHECK(format_summary(report) == "5 frames compared: 3 passed, 0 warned, 2 failed (2 missing or unreadable)");
}

TEST_CASE("a frame list restricts the comparison, and a listed frame absent on disk fails", "[compare][sequence]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {1, 2, 3, 4, 5, 6});
  write_sequence(scratch.file("b.{:04d}.png"), {1, 2, 3, 4, 5, 6}, {4});
  SequenceRequest request{scratch.file("a.####.png"), scratch.file("b.####.png"), std::vector<int>{1, 3, 5}, {}};
  const SequenceReport odd = compare_sequences(request);
  CHECK(frames_with(odd, CompareResult::pass) == std::vector<int>{1, 3, 5});
  CHECK(odd.worst == CompareResult::pass);

  request.frames = std::vector<int>{2, 4};
  const SequenceReport with_broken = compare_sequences(request);
  CHECK(frames_with(with_broken, CompareResult::failure) == std::vector<int>{4});
  CHECK(with_broken.worst == CompareResult::failure);

  request.frames = std::vector<int>{6, 7};
  const SequenceReport beyond = compare_sequences(request);
  CHECK(frames_with(beyond, CompareResult::file_error) == std::vector<int>{7});
  CHECK(beyond.worst == CompareResult::file_error);
}

TEST_CASE("the sequence's result is its worst frame's", "[compare][sequence]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {1, 2, 3});
  write_sequence(scratch.file("b.{:04d}.png"), {1, 2, 3}, {2});
  SequenceRequest request{scratch.file("a.####.png"), scratch.file("b.####.png"), std::nullopt, {}};
  request.options.fail_threshold = 0.1f;  // the broken pixel (0.2) fails, but 1 pixel is under
  request.options.fail_percent = 1.0f;    // 1% of 256, so frame 2 only warns
  const SequenceReport report = compare_sequences(request);
  CHECK(frames_with(report, CompareResult::warning) == std::vector<int>{2});
  CHECK(report.worst == CompareResult::warning);
  CHECK(report.warned == 1);
}

TEST_CASE("difference images are written only for the frames that do not pass", "[compare][sequence][diff]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {1, 2, 3});
  write_sequence(scratch.file("b.{:04d}.png"), {1, 2, 3}, {2});
  SequenceRequest request{scratch.file("a.####.png"), scratch.file("b.####.png"), std::nullopt, {}};
  request.options.difference_path = scratch.file("diffs/diff.@@@@.exr");  // a directory not yet made
  const SequenceReport report = compare_sequences(request);
  CHECK(report.worst == CompareResult::failure);
  CHECK_FALSE(std::filesystem::exists(scratch.file("diffs/diff.0001.exr")));
  CHECK(std::filesystem::exists(scratch.file("diffs/diff.0002.exr")));
  CHECK_FALSE(std::filesystem::exists(scratch.file("diffs/diff.0003.exr")));
  CHECK(report.frames[1].report.difference_written == scratch.file("diffs/diff.0002.exr"));
}

TEST_CASE("a plain file facing a pattern is compared with every frame", "[compare][sequence]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("a.{:04d}.png"), {0, 1});
  const std::string reference = scratch.file("reference.png");
  write_test_image(reference, 16, 16, frame_image(0));
  const SequenceReport report = compare_sequences({scratch.file("a.####.png"), reference, std::nullopt, {}});
  CHECK(frames_with(report, CompareResult::pass) == std::vector<int>{0});
  CHECK(frames_with(report, CompareResult::failure) == std::vector<int>{1});
}

TEST_CASE("two single files compare as one unnamed frame", "[compare][sequence]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png"), b = scratch.file("b.png");
  write_test_image(a, 16, 16, frame_image(0));
  write_test_image(b, 16, 16, frame_image(1));
  const SequenceReport report = compare_sequences({a, b, std::nullopt, {}});
  REQUIRE(report.frames.size() == 1);
  CHECK_FALSE(report.frames[0].frame.has_value());
  CHECK(report.worst == CompareResult::failure);
  CHECK_THAT(format_frame_line(report.frames[0], CompareOptions{}), Catch::StartsWith(a + " vs " + b + ": FAILURE"));
}

TEST_CASE("contradictory sequence arguments are rejected", "[compare][sequence]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png");
  write_test_image(a, 4, 4, gradient);
  CHECK_THROWS_WITH(compare_sequences({a, a, std::vector<int>{1}, {}}),
                    Catch::Contains("--frames needs a frame pattern"));
  SequenceRequest plain_diff{scratch.file("a.####.png"), scratch.file("b.####.png"), std::nullopt, {}};
  plain_diff.options.difference_path = scratch.file("diff.png");
  CHECK_THROWS_WITH(compare_sequences(plain_diff), Catch::Contains("--diff"));
}

TEST_CASE("patterns with no frames on disk fail as missing files", "[compare][sequence]") {
  ScratchDirectory scratch;
  const SequenceReport report =
      compare_sequences({scratch.file("a.####.png"), scratch.file("b.####.png"), std::nullopt, {}});
  CHECK(report.frames.empty());
  CHECK(report.worst == CompareResult::file_error);
  CHECK_THAT(report.error, Catch::Contains("no frames found"));
}

TEST_CASE("a frame line gives verdict, max error and where, mean, percent over and PSNR", "[compare][report]") {
  FrameComparison comparison;
  comparison.frame = 12;
  CompareReport& report = comparison.report;
  report.result = CompareResult::failure;
  report.compared = true;
  report.max_error = 0.05;
  report.max_x = 3;
  report.max_y = 5;
  report.max_channel = "R";
  report.mean_error = 0.0125;
  report.psnr = 30.79181;
  report.fail_pixels = 32;
  report.pixel_count = 1024;
  CompareOptions options;
  options.fail_threshold = 0.004f;
  CHECK(format_frame_line(comparison, options) ==
        "frame 12: FAILURE  max error 0.05 @ (3, 5, R)  mean error 0.0125  3.12% of pixels over 0.004  PSNR 30.79 dB");
}
