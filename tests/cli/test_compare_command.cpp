// `pace compare` through the whole command line, in process (run_command_line: the code the `pace`
// binary runs), so usage errors and exit codes are the binary's own.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "compare_test_support.h"
#include "pace/cli/app.h"
#include "pace/cli/command.h"
#include "pace/compare/compare.h"

using namespace pace::cli;
using pace::cli::test::gradient;
using pace::cli::test::idiff_exit_code;
using pace::cli::test::write_test_image;
using pace::test::ScratchDirectory;

namespace {

// The exit code of `pace compare ARGUMENTS...`.
int run_pace_compare(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "compare");
  return run_command_line(arguments);
}

// A 32x32 pair whose B has three red values off by 3/255 (as in test_compare_images.cpp).
struct ThreePixelsOff {
  ScratchDirectory scratch;
  std::string a = scratch.file("a.png"), b = scratch.file("b.png");
  ThreePixelsOff() {
    write_test_image(a, 32, 32, gradient);
    write_test_image(b, 32, 32, [](int x, int y, int c) {
      const bool off = c == 0 && y == 9 && (x == 3 || x == 14 || x == 27);
      return gradient(x, y, c) + (off ? 3.0f / 255.0f : 0.0f);
    });
  }
};

}  // namespace

TEST_CASE("pace compare exits with idiff's code for the same thresholds", "[compare][command][idiff]") {
  ThreePixelsOff images;
  // Every threshold flag at least once, each set giving another verdict (the full table of pairs and
  // thresholds is test_compare_images.cpp's).
  const std::vector<std::vector<std::string>> threshold_flags = {
      {},                                                                                // 2: three pixels fail
      {"fail", "0.004", "failpercent", "0.5", "hardfail", "0.01"},                       // 2: over --hardfail
      {"fail", "0.004", "failpercent", "0.5", "hardwarn", "0.005", "warnpercent", "1"},  // 1
      {"fail", "0.004", "failpercent", "0.5", "allowfailures", "3"},                     // 0: three allowed
      {"failrelative", "0.01", "warn", "0.5"},                                           // relative thresholds
  };
  for (const auto& flags : threshold_flags) {
    std::string idiff_arguments;
    std::vector<std::string> pace_arguments{images.a, images.b};
    for (std::size_t i = 0; i < flags.size(); i += 2) {
      idiff_arguments += " -" + flags[i] + " " + flags[i + 1];
      pace_arguments.push_back("--" + flags[i]);
      pace_arguments.push_back(flags[i + 1]);
    }
    INFO("thresholds:" << idiff_arguments);
    CHECK(run_pace_compare(pace_arguments) == idiff_exit_code(idiff_arguments, images.a, images.b));
  }
}

TEST_CASE("pace compare runs sequences with --frames and --diff", "[compare][command][sequence]") {
  ScratchDirectory scratch;
  for (int frame = 1; frame <= 3; ++frame) {
    const std::string number = std::to_string(frame);
    write_test_image(scratch.file("a.000" + number + ".png"), 8, 8, gradient);
    write_test_image(scratch.file("b.000" + number + ".png"), 8, 8,
                     [frame](int x, int y, int c) { return gradient(x, y, c) + (frame == 3 ? 0.1f : 0.0f); });
  }
  const std::string a = scratch.file("a.####.png"), b = scratch.file("b.####.png");
  CHECK(run_pace_compare({a, b, "--frames", "1-2"}) == int(CompareResult::pass));
  CHECK(run_pace_compare({a, b, "--frames", "1-3", "-q", "--diff", scratch.file("d.####.exr")}) ==
        int(CompareResult::failure));
  CHECK(std::filesystem::exists(scratch.file("d.0003.exr")));
  CHECK_FALSE(std::filesystem::exists(scratch.file("d.0001.exr")));
  CHECK(run_pace_compare({a, b, "--frames", "1-3x2"}) == int(CompareResult::failure));  // frames 1 and 3
  CHECK(run_pace_compare({a, b, "--frames", "2-4"}) == int(CompareResult::file_error));
  // A plain --diff for a sequence is bad input: 5, not idiff's 2 ("failure"), which the same
  // sequence earns with a frame pattern as --diff (above).
  CHECK(run_pace_compare({a, b, "--diff", scratch.file("d.exr")}) == exit_compare_bad_input);
  CHECK_FALSE(std::filesystem::exists(scratch.file("d.exr")));
}

TEST_CASE("pace compare's usage errors and bad input exit 5, apart from idiff's verdicts 0-4", "[compare][command]") {
  ThreePixelsOff images;
  static_assert(exit_compare_bad_input > static_cast<int>(CompareResult::file_error));
  CHECK(run_pace_compare({images.a, images.b, "--frames", "5-1"}) == exit_compare_bad_input);
  CHECK(run_pace_compare({images.a}) == exit_compare_bad_input);
  CHECK(run_pace_compare({images.a, images.b, "--allowfailures", "-1"}) == exit_compare_bad_input);
  CHECK(run_pace_compare({images.a, images.b, "--no-such-option"}) == exit_compare_bad_input);
  CHECK(run_pace_compare({images.a, images.b, "--frames", "1-3"}) == exit_compare_bad_input);  // two plain files
  CHECK(run_pace_compare({images.a, images.b, "--help"}) == exit_ok);
}

TEST_CASE("pace compare reports size mismatch and unreadable files with idiff's codes 3 and 4", "[compare][command]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png"), small = scratch.file("small.png");
  write_test_image(a, 8, 8, gradient);
  write_test_image(small, 8, 6, gradient);
  CHECK(run_pace_compare({a, small}) == int(CompareResult::size_mismatch));
  CHECK(run_pace_compare({a, scratch.file("missing.png")}) == int(CompareResult::file_error));
}
