// compare_images against hand-derived statistics and against /usr/bin/idiff's exit code.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "compare_test_support.h"
#include "pace/compare/compare.h"

using namespace pace::compare;
using pace::cli::test::gradient;
using pace::cli::test::idiff_exit_code;
using pace::cli::test::write_test_image;
using pace::test::ScratchDirectory;

namespace {

// A threshold set as idiff's flags ("-fail 0.004") and as the options pace takes for them.
struct ThresholdSet {
  std::vector<std::pair<std::string, std::string>> flags;  // idiff flag name without '-', value

  std::string idiff_arguments() const {
    std::string arguments;
    for (const auto& [name, value] : flags) arguments += " -" + name + (value.empty() ? "" : " " + value);
    return arguments;
  }
  CompareOptions options() const {
    CompareOptions options;
    for (const auto& [name, value] : flags) {
      const float number = value.empty() ? 0.0f : std::stof(value);
      if (name == "fail")
        options.fail_threshold = number;
      else if (name == "failpercent")
        options.fail_percent = number;
      else if (name == "hardfail")
        options.hard_fail = number;
      else if (name == "warn")
        options.warn_threshold = number;
      else if (name == "warnpercent")
        options.warn_percent = number;
      else if (name == "hardwarn")
        options.hard_warn = number;
      else if (name == "allowfailures")
        options.allow_failures = int(number);
      else if (name == "p")
        options.perceptual = true;
      else
        FAIL("unknown idiff flag " << name);
    }
    return options;
  }
};

const std::vector<ThresholdSet>& threshold_sets() {
  static const std::vector<ThresholdSet> sets = {
      {{}},                                                                   // idiff's defaults
      {{{"fail", "0.004"}, {"failpercent", "0.02"}, {"hardfail", "0.012"}}},  // OIIO's test suite
      {{{"fail", "0.004"}, {"failpercent", "0.5"}, {"hardfail", "0.012"}}},
      {{{"fail", "0.004"}, {"failpercent", "0.5"}, {"hardfail", "0.012"}, {"warnpercent", "1"}}},
      {{{"fail", "0.004"}, {"failpercent", "0.5"}, {"hardwarn", "0.005"}, {"warnpercent", "5"}}},
      {{{"fail", "0.05"}, {"warn", "0.001"}, {"hardwarn", "0.002"}}},
      {{{"fail", "0.004"}, {"failpercent", "0.5"}, {"allowfailures", "4"}}},
      {{{"fail", "0.004"}, {"failpercent", "0.5"}, {"p", ""}}},
  };
  return sets;
}

constexpr int side = 32;  // test images are side x side pixels (1024)

// Deterministic +-1 in roughly two thirds of the channels.
int dither(int x, int y, int c) { return (x * 31 + y * 17 + c * 7) % 3 - 1; }

struct ImagePair {
  std::string name, a, b;
  bool sizes_differ = false;
};

std::vector<ImagePair> make_image_pairs(const ScratchDirectory& scratch) {
  using OIIO::TypeFloat;
  std::vector<ImagePair> pairs;
  auto add = [&](const std::string& name, const std::string& extension, OIIO::TypeDesc type,
                 const test::PixelFunction& b_value, int b_height = side, int channels = 3) {
    const std::string a = scratch.file(name + "_a." + extension);
    const std::string b = scratch.file(name + "_b." + extension);
    write_test_image(a, side, side, gradient, type, channels);
    write_test_image(b, side, b_height, b_value, type, channels);
    pairs.push_back({name, a, b, b_height != side});
  };
  add("identical", "png", OIIO::TypeUInt8, gradient);
  add("identical_exr", "exr", TypeFloat, gradient);
  // One 8-bit step (1/255 = 0.00392) in most channels: under 0.004, over 1e-6.
  add("noise_png", "png", OIIO::TypeUInt8,
      [](int x, int y, int c) { return gradient(x, y, c) + float(dither(x, y, c)) / 255.0f; });
  add("noise_exr", "exr", TypeFloat,
      [](int x, int y, int c) { return gradient(x, y, c) + 0.002f * float(dither(x, y, c)); });
  // Three pixels' red off by three 8-bit steps (0.0118): over 0.004, under hardfail 0.012.
  add("three_pixels_off", "png", OIIO::TypeUInt8, [](int x, int y, int c) {
    const bool off = c == 0 && y == 9 && (x == 3 || x == 14 || x == 27);
    return gradient(x, y, c) + (off ? 3.0f / 255.0f : 0.0f);
  });
  // One pixel off by 0.1: over any hardfail here.
  add("one_pixel_far_off", "exr", TypeFloat,
      [](int x, int y, int c) { return gradient(x, y, c) + (x == 20 && y == 11 && c == 2 ? 0.1f : 0.0f); });
  add("shifted_one_pixel", "png", OIIO::TypeUInt8,
      [](int x, int y, int c) { return gradient(std::min(x + 1, side - 1), y, c); });
  add("different_size", "png", OIIO::TypeUInt8, gradient, side - 2);
  // RGBA frames whose colour agrees and whose alpha (channel 3) differs in a few pixels: every
  // channel counts, alpha too.
  const auto alpha_off = [](int x, int y, int c) {
    return gradient(x, y, c) - (c == 3 && y == 4 && x < 6 ? 0.05f : 0.0f);
  };
  add("alpha_off_exr", "exr", TypeFloat, alpha_off, side, 4);
  add("identical_rgba", "exr", TypeFloat, gradient, side, 4);

  const std::string garbage = scratch.file("garbage.png");
  std::ofstream(garbage) << "not a PNG file\n";
  pairs.push_back({"unreadable", pairs.front().a, garbage});
  pairs.push_back({"missing", pairs.front().a, scratch.file("no_such_file.png")});
  return pairs;
}

}  // namespace

TEST_CASE("compare_images gives idiff's exit code for every image pair and threshold set", "[compare][idiff]") {
  ScratchDirectory scratch;
  const std::vector<ImagePair> pairs = make_image_pairs(scratch);
  std::set<int> idiff_codes_seen;
  for (const ImagePair& pair : pairs) {
    // Identical images pass, unreadable ones give 4 and images of different sizes fail whatever the
    // thresholds: two sets suffice for them (each idiff run costs ~0.3 s).
    const bool verdict_fixed = pair.name == "unreadable" || pair.name == "missing" || pair.sizes_differ ||
                               pair.name.rfind("identical", 0) == 0;
    const std::size_t set_count = verdict_fixed ? 2 : threshold_sets().size();
    for (std::size_t set = 0; set < set_count; ++set) {
      const ThresholdSet& thresholds = threshold_sets()[set];
      const int idiff_code = idiff_exit_code(thresholds.idiff_arguments(), pair.a, pair.b);
      const CompareReport report = compare_images(pair.a, pair.b, thresholds.options());
      idiff_codes_seen.insert(idiff_code);
      INFO("pair " << pair.name << ", idiff" << thresholds.idiff_arguments() << ": idiff exits " << idiff_code
                   << ", pace " << int(report.result) << " " << report.error);
      if (pair.sizes_differ) {
        // idiff 2.4 compares over the union of both windows (missing pixels as black) and
        // fails; pace names the cause with idiff's own ErrDifferentSize code instead.
        CHECK(idiff_code == 2);
        CHECK(report.result == CompareResult::size_mismatch);
      } else {
        CHECK(int(report.result) == idiff_code);
      }
    }
  }
  // The table exercises every verdict idiff can give for two flat images.
  CHECK(idiff_codes_seen == std::set<int>{0, 1, 2, 4});
}

TEST_CASE("verdicts for the three-pixels-off pair follow from idiff's rule by hand", "[compare]") {
  // 3 failing pixels of 1024, error 3/255 = 0.01176.
  ScratchDirectory scratch;
  const auto pairs = make_image_pairs(scratch);
  const ImagePair& pair = pairs[4];
  REQUIRE(pair.name == "three_pixels_off");
  const auto& sets = threshold_sets();
  CHECK(compare_images(pair.a, pair.b, sets[1].options()).result == CompareResult::failure);  // 3 > 0.2048 pixels
  CHECK(compare_images(pair.a, pair.b, sets[2].options()).result == CompareResult::warning);  // 3 <= 5.12, 3 warn > 0
  CHECK(compare_images(pair.a, pair.b, sets[3].options()).result == CompareResult::pass);     // 3 <= 10.24 warnings
  CHECK(compare_images(pair.a, pair.b, sets[4].options()).result == CompareResult::warning);  // 0.0118 > hardwarn
  CHECK(compare_images(pair.a, pair.b, sets[6].options()).result == CompareResult::pass);     // 3 <= allowfailures 4
}

TEST_CASE("compare_images reports the statistics of a hand-made difference", "[compare]") {
  // A is 0.5 everywhere (16x16 RGB); B adds 0.25 to G at (5, 7) and 0.125 to R at (1, 2).
  ScratchDirectory scratch;
  const std::string a = scratch.file("flat.exr"), b = scratch.file("two_off.exr");
  write_test_image(
      a, 16, 16, [](int, int, int) { return 0.5f; }, OIIO::TypeFloat);
  write_test_image(
      b, 16, 16,
      [](int x, int y, int c) {
        if (x == 5 && y == 7 && c == 1) return 0.75f;
        if (x == 1 && y == 2 && c == 0) return 0.625f;
        return 0.5f;
      },
      OIIO::TypeFloat);
  CompareOptions options;
  options.fail_threshold = 0.1f;
  options.warn_threshold = 0.2f;
  const CompareReport report = compare_images(a, b, options);

  const double values = 16 * 16 * 3;
  const double rms = std::sqrt((0.25 * 0.25 + 0.125 * 0.125) / values);
  REQUIRE(report.compared);
  CHECK(report.max_error == Approx(0.25));
  CHECK(report.max_x == 5);
  CHECK(report.max_y == 7);
  CHECK(report.max_channel == "G");
  CHECK(report.mean_error == Approx((0.25 + 0.125) / values));
  CHECK(report.rms_error == Approx(rms));
  CHECK(report.psnr == Approx(20 * std::log10(1 / rms)));
  CHECK(report.fail_pixels == 2);
  CHECK(report.warn_pixels == 1);
  CHECK(report.pixel_count == 256);
  CHECK(report.fail_percent_observed() == Approx(100.0 * 2 / 256));
  CHECK(report.result == CompareResult::failure);  // 2 failing pixels > 0% of 256
}

TEST_CASE("an alpha-only difference fails on channel A", "[compare]") {
  // Colour equal, alpha 0.5 against 0.25 in one pixel of 8x8 RGBA.
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.exr"), b = scratch.file("b.exr");
  write_test_image(
      a, 8, 8, [](int, int, int c) { return c == 3 ? 0.5f : 0.25f; }, OIIO::TypeFloat, 4);
  write_test_image(
      b, 8, 8, [](int x, int y, int c) { return c == 3 && x == 2 && y == 3 ? 0.25f
                                                : c == 3                   ? 0.5f
                                                                           : 0.25f; },
      OIIO::TypeFloat, 4);
  const CompareReport report = compare_images(a, b, CompareOptions{});
  CHECK(report.result == CompareResult::failure);
  CHECK(report.max_error == Approx(0.25));
  CHECK(report.max_channel == "A");
  CHECK(report.max_x == 2);
  CHECK(report.max_y == 3);
  CHECK(report.mean_error == Approx(0.25 / (8 * 8 * 4)));
}

TEST_CASE("identical images pass with zero error and infinite PSNR", "[compare]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png"), b = scratch.file("b.png");
  write_test_image(a, 8, 8, gradient);
  write_test_image(b, 8, 8, gradient);
  const CompareReport report = compare_images(a, b, CompareOptions{});
  CHECK(report.result == CompareResult::pass);
  CHECK(report.max_error == 0);
  CHECK(report.fail_pixels == 0);
  CHECK(std::isinf(report.psnr));
}

TEST_CASE("the difference image is |A-B| scaled so the max error is 1, or by the given scale", "[compare][diff]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("flat.exr"), b = scratch.file("two_off.exr");
  write_test_image(
      a, 16, 16, [](int, int, int) { return 0.5f; }, OIIO::TypeFloat);
  write_test_image(
      b, 16, 16,
      [](int x, int y, int c) {
        if (x == 5 && y == 7 && c == 1) return 0.75f;
        if (x == 1 && y == 2 && c == 0) return 0.375f;  // below A: the image holds |A-B|
        return 0.5f;
      },
      OIIO::TypeFloat);

  CompareOptions options;
  options.difference_path = scratch.file("diff_auto.exr");
  const CompareReport automatic = compare_images(a, b, options);
  REQUIRE(automatic.difference_written == options.difference_path);
  OIIO::ImageBuf automatic_image(options.difference_path);
  CHECK(automatic_image.getchannel(5, 7, 0, 1) == Approx(1.0));
  CHECK(automatic_image.getchannel(1, 2, 0, 0) == Approx(0.5));
  CHECK(automatic_image.getchannel(0, 0, 0, 0) == 0.0f);

  options.difference_path = scratch.file("diff_scaled.exr");
  options.difference_scale = 2.0f;
  REQUIRE(compare_images(a, b, options).difference_written == options.difference_path);
  OIIO::ImageBuf scaled_image(options.difference_path);
  CHECK(scaled_image.getchannel(5, 7, 0, 1) == Approx(0.5));
  CHECK(scaled_image.getchannel(1, 2, 0, 0) == Approx(0.25));
}

TEST_CASE("no difference image is written for images that pass", "[compare][diff]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png");
  write_test_image(a, 8, 8, gradient);
  CompareOptions options;
  options.difference_path = scratch.file("diff.png");
  const CompareReport report = compare_images(a, a, options);
  CHECK(report.result == CompareResult::pass);
  CHECK(report.difference_written.empty());
  CHECK_FALSE(std::filesystem::exists(options.difference_path));
}

TEST_CASE("file errors name the file and carry OIIO's reason", "[compare]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png"), garbage = scratch.file("garbage.png");
  write_test_image(a, 8, 8, gradient);
  std::ofstream(garbage) << "not a PNG file\n";

  const CompareReport unreadable = compare_images(a, garbage, CompareOptions{});
  CHECK(unreadable.result == CompareResult::file_error);
  CHECK_THAT(unreadable.error, Catch::Contains(garbage) && Catch::Contains("Not a PNG file"));

  const CompareReport missing = compare_images(scratch.file("nowhere.png"), a, CompareOptions{});
  CHECK(missing.result == CompareResult::file_error);
  CHECK_THAT(missing.error, Catch::Contains("nowhere.png") && Catch::Contains("Could not open file"));
}

TEST_CASE("a size mismatch names both sizes", "[compare]") {
  ScratchDirectory scratch;
  const std::string a = scratch.file("a.png"), b = scratch.file("b.png");
  write_test_image(a, 8, 8, gradient);
  write_test_image(b, 8, 6, gradient);
  const CompareReport report = compare_images(a, b, CompareOptions{});
  CHECK(report.result == CompareResult::size_mismatch);
  CHECK_THAT(report.error, Catch::Contains("8x8") && Catch::Contains("8x6"));
}

TEST_CASE("pace's default thresholds are the ones idiff --help prints", "[compare][idiff]") {
  const std::string command = std::string(PACE_IDIFF) + " --help 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string help;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) help.append(buffer, n);
  pclose(pipe);
  auto default_of = [&](const std::string& flag) {
    const std::size_t at = help.find("    -" + flag + " ");
    REQUIRE(at != std::string::npos);
    const std::size_t open = help.find("(default: ", at);
    REQUIRE(open != std::string::npos);
    const std::size_t begin = open + 10;
    return help.substr(begin, help.find(')', begin) - begin);
  };
  const CompareOptions defaults;
  CHECK(std::stof(default_of("fail")) == defaults.fail_threshold);
  CHECK(std::stof(default_of("failpercent")) == defaults.fail_percent);
  CHECK(std::stof(default_of("hardfail")) == defaults.hard_fail);
  CHECK(std::stof(default_of("warn")) == defaults.warn_threshold);
  CHECK(std::stof(default_of("warnpercent")) == defaults.warn_percent);
  CHECK(std::stof(default_of("hardwarn")) == defaults.hard_warn);
  CHECK(std::stof(default_of("failrelative")) == defaults.fail_relative);
  CHECK(std::stoi(default_of("allowfailures")) == defaults.allow_failures);
}
