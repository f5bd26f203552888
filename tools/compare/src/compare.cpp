#include "pace/compare/compare.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

namespace pace::compare {
namespace {

// Reads a whole image as float, as idiff does (its ImageCache forces float).
bool read_as_float(const std::string& path, OIIO::ImageBuf& image, std::string& error) {
  image.reset(path);
  if (image.read(0, 0, /*force=*/true, OIIO::TypeFloat)) return true;
  error = fmt::format("could not read {}: {}", path, image.geterror());
  return false;
}

std::string channel_label(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, int channel) {
  const auto& names_a = a.spec().channelnames;
  const auto& names_b = b.spec().channelnames;
  if (channel >= 0 && channel < int(names_a.size())) return names_a[std::size_t(channel)];
  if (channel >= 0 && channel < int(names_b.size())) return names_b[std::size_t(channel)];
  return fmt::format("channel {}", channel);
}

bool same_size(const OIIO::ImageSpec& a, const OIIO::ImageSpec& b) noexcept {
  return a.width == b.width && a.height == b.height && a.depth == b.depth;
}

// |A - B| times the scale, written where the options say; false with OIIO's reason on failure.
bool write_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const CompareOptions& options, double max_error,
                      std::string& error) {
  OIIO::ImageBuf difference;
  if (!OIIO::ImageBufAlgo::absdiff(difference, a, b)) {
    error = fmt::format("could not compute the difference image: {}", difference.geterror());
    return false;
  }
  const float scale = options.difference_scale ? *options.difference_scale
                      : max_error > 0          ? float(1.0 / max_error)
                                               : 1.0f;
  if (scale != 1.0f && !OIIO::ImageBufAlgo::mul(difference, difference, scale)) {
    error = fmt::format("could not scale the difference image: {}", difference.geterror());
    return false;
  }
  // Like the renderer's outputs, a difference pattern may name a directory that does not exist yet.
  const std::filesystem::path parent = std::filesystem::path(options.difference_path).parent_path();
  std::error_code directory_error;
  if (!parent.empty()) std::filesystem::create_directories(parent, directory_error);
  if (!difference.write(options.difference_path)) {
    error = fmt::format("could not write difference image {}: {}", options.difference_path, difference.geterror());
    return false;
  }
  return true;
}

}  // namespace

const char* verdict_name(CompareResult result) noexcept {
  switch (result) {
    case CompareResult::pass: return "PASS";
    case CompareResult::warning: return "WARNING";
    default: return "FAILURE";
  }
}

CompareResult idiff_verdict(const CompareOptions& options, std::uint64_t fail_pixels, std::uint64_t warn_pixels,
                            double max_error, std::uint64_t perceptual_failures, std::uint64_t pixel_count) noexcept {
  // The same comparisons, in the same order and precision, as idiff 2.4's main().
  const double allowed_failures = options.fail_percent / 100.0 * double(pixel_count);
  const double allowed_warnings = options.warn_percent / 100.0 * double(pixel_count);
  if (fail_pixels <= std::uint64_t(std::max(options.allow_failures, 0))) return CompareResult::pass;
  if (double(fail_pixels) > allowed_failures || max_error > options.hard_fail ||
      double(perceptual_failures) > allowed_failures)
    return CompareResult::failure;
  if (double(warn_pixels) > allowed_warnings || max_error > options.hard_warn) return CompareResult::warning;
  return CompareResult::pass;
}

CompareReport compare_images(const std::string& path_a, const std::string& path_b, const CompareOptions& options) {
  CompareReport report;
  OIIO::ImageBuf a, b;
  if (!read_as_float(path_a, a, report.error) || !read_as_float(path_b, b, report.error)) {
    report.result = CompareResult::file_error;
    return report;
  }
  const OIIO::ImageSpec& spec_a = a.spec();
  const OIIO::ImageSpec& spec_b = b.spec();
  report.width_a = spec_a.width;
  report.height_a = spec_a.height;
  report.width_b = spec_b.width;
  report.height_b = spec_b.height;
  const auto pixels = std::uint64_t(spec_a.width) * std::uint64_t(spec_a.height) * std::uint64_t(spec_a.depth);
  report.pixel_count = pixels == 0 ? 1 : pixels;  // idiff's guard against 0x0 images

  const OIIO::ImageBufAlgo::CompareResults numeric = OIIO::ImageBufAlgo::compare(
      a, b, options.fail_threshold, options.warn_threshold, options.fail_relative, options.warn_relative);
  report.compared = true;
  report.mean_error = numeric.meanerror;
  report.rms_error = numeric.rms_error;
  report.psnr = numeric.PSNR;
  report.max_error = numeric.maxerror;
  report.max_x = numeric.maxx;
  report.max_y = numeric.maxy;
  report.max_z = numeric.maxz;
  report.max_channel = channel_label(a, b, numeric.maxc);
  report.warn_pixels = numeric.nwarn;
  report.fail_pixels = numeric.nfail;

  if (options.perceptual && !a.deep()) {
    // idiff 2.4 keeps the numeric statistics and adds only Yee's failing-pixel count.
    OIIO::ImageBufAlgo::CompareResults perceptual{};
    const int failures = OIIO::ImageBufAlgo::compare_Yee(a, b, perceptual);
    report.perceptual_failures = failures > 0 ? std::uint64_t(failures) : 0;
  }

  report.result = idiff_verdict(options, report.fail_pixels, report.warn_pixels, report.max_error,
                                report.perceptual_failures, report.pixel_count);
  if (a.deep() != b.deep()) {
    report.result = CompareResult::size_mismatch;
    report.error = fmt::format("{} and {}: one image holds deep data, the other does not", path_a, path_b);
  } else if (!same_size(spec_a, spec_b)) {
    report.result = CompareResult::size_mismatch;
    report.error = fmt::format("size mismatch: {} is {}x{}, {} is {}x{}", path_a, spec_a.width, spec_a.height, path_b,
                               spec_b.width, spec_b.height);
  }

  if (report.result != CompareResult::pass && !options.difference_path.empty()) {
    std::string write_error;
    if (write_difference(a, b, options, report.max_error, write_error)) {
      report.difference_written = options.difference_path;
    } else {
      report.result = CompareResult::file_error;
      report.error = report.error.empty() ? write_error : report.error + "; " + write_error;
    }
  }
  return report;
}

CompareOptions golden_compare_options() noexcept {
  CompareOptions options;
  options.fail_threshold = 0.004f;
  options.fail_percent = 0.02f;
  options.hard_fail = 0.012f;
  return options;
}

}  // namespace pace::compare
