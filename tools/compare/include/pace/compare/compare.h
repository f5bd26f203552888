#pragma once
// Comparing two images the way OpenImageIO's idiff does: ImageBufAlgo::compare with idiff's
// thresholds, idiff's verdict rule and idiff's exit codes. The sequence level lives in
// compare_sequence.h, the printed lines in compare_report.h.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace pace::compare {

// idiff's exit codes (its enum idiffErrors), in order of severity: a sequence reports its worst frame.
enum class CompareResult : int {
  pass = 0,           // within the thresholds
  warning = 1,        // over the warning thresholds only
  failure = 2,        // over the failure thresholds
  size_mismatch = 3,  // the images differ in resolution (or one is deep and the other not)
  file_error = 4,     // a file is missing, unreadable, or the difference image could not be written
};

// "PASS", "WARNING" or "FAILURE" (both size_mismatch and file_error print as FAILURE, as idiff's).
const char* verdict_name(CompareResult result) noexcept;

// Thresholds with idiff's names, meanings and defaults (OIIO 2.4.7 `idiff --help`). Errors are
// absolute per-channel differences of the images read as float (8-bit 255 -> 1.0). Percentages
// are of the first image's pixel count. Kept as float because idiff parses them as float, so
// that a threshold on the edge decides the same way.
struct CompareOptions {
  float fail_threshold = 1e-6f;  // a channel differing by more is a failing pixel
  float fail_relative = 0;       // alternative failure threshold relative to the mean of the two values
  float fail_percent = 0;        // fail when more than this percent of pixels fail
  float hard_fail = std::numeric_limits<float>::infinity();  // fail when any error exceeds this
  int allow_failures = 0;                                    // pass outright when at most this many pixels fail
  float warn_threshold = 1e-6f;
  float warn_relative = 0;
  float warn_percent = 0;
  float hard_warn = std::numeric_limits<float>::infinity();
  bool perceptual = false;  // also run Yee's perceptual metric (ImageBufAlgo::compare_Yee)

  // Written for each comparison that does not pass, when not empty: |A - B| times the scale.
  std::string difference_path;
  // Factor applied to the difference image; unset means 1 / max error, so the largest error is 1.
  std::optional<float> difference_scale;
};

// The thresholds of pace's golden-image tests (tests/golden/) and of `pace review --golden`:
// OpenImageIO's own test suite's, --fail 0.004 --failpercent 0.02 --hardfail 0.012.
CompareOptions golden_compare_options() noexcept;

// The outcome of comparing two images; the statistics are ImageBufAlgo::CompareResults'.
struct CompareReport {
  CompareResult result = CompareResult::pass;
  std::string error;  // why, for size_mismatch and file_error: names the file and OIIO's reason

  // Filled whenever both images were read (also on size_mismatch: compared over the union).
  bool compared = false;
  double mean_error = 0;
  double rms_error = 0;
  double psnr = 0;  // dB; inf for identical images
  double max_error = 0;
  int max_x = 0, max_y = 0, max_z = 0;
  std::string max_channel;                // the channel's name ("R"), or its index when unnamed
  std::uint64_t warn_pixels = 0;          // pixels over warn_threshold
  std::uint64_t fail_pixels = 0;          // pixels over fail_threshold
  std::uint64_t perceptual_failures = 0;  // pixels failing Yee's test (0 unless perceptual)
  std::uint64_t pixel_count = 1;          // of the first image (at least 1, as idiff's)
  int width_a = 0, height_a = 0, width_b = 0, height_b = 0;

  std::string difference_written;  // path of the difference image, when one was written

  double fail_percent_observed() const noexcept { return 100.0 * double(fail_pixels) / double(pixel_count); }
};

// Reads both files (any format OIIO reads) and compares them. Never throws for bad files:
// a missing or unreadable file is a report with result file_error and OIIO's message.
CompareReport compare_images(const std::string& path_a, const std::string& path_b, const CompareOptions& options);

// idiff's verdict from the statistics. Note idiff 2.4's first test: when no more than
// allow_failures pixels fail (by default: none), the images pass, whatever the warning
// thresholds, hard_fail, hard_warn or the perceptual metric say.
CompareResult idiff_verdict(const CompareOptions& options, std::uint64_t fail_pixels, std::uint64_t warn_pixels,
                            double max_error, std::uint64_t perceptual_failures, std::uint64_t pixel_count) noexcept;

}  // namespace pace::compare
