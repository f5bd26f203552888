#include "pace/compare/compare_report.h"

#include <cmath>

#include <fmt/core.h>

namespace pace::compare {
namespace {

std::string format_psnr(double psnr) {
  if (std::isinf(psnr)) return "inf";  // identical images
  if (std::isnan(psnr)) return "nan";
  return fmt::format("{:.2f} dB", psnr);
}

std::string plural(int count, const char* noun) { return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s"); }

}  // namespace

std::string format_frame_line(const FrameComparison& comparison, const CompareOptions& options) {
  const CompareReport& report = comparison.report;
  std::string line = comparison.frame ? fmt::format("frame {}: ", *comparison.frame)
                                      : fmt::format("{} vs {}: ", comparison.path_a, comparison.path_b);
  line += verdict_name(report.result);
  if (report.compared) {
    line += fmt::format("  max error {:.6g}", report.max_error);
    if (report.max_error != 0) line += fmt::format(" @ ({}, {}, {})", report.max_x, report.max_y, report.max_channel);
    line += fmt::format("  mean error {:.6g}  {:.3g}% of pixels over {:g}  PSNR {}", report.mean_error,
                        report.fail_percent_observed(), options.fail_threshold, format_psnr(report.psnr));
    if (options.perceptual) line += fmt::format("  {} pixels fail the perceptual test", report.perceptual_failures);
  }
  if (!report.error.empty()) line += "  (" + report.error + ")";
  if (!report.difference_written.empty()) line += "  difference: " + report.difference_written;
  return line;
}

std::string format_summary(const SequenceReport& sequence) {
  std::string summary =
      fmt::format("{} compared: {} passed, {} warned, {} failed", plural(int(sequence.frames.size()), "frame"),
                  sequence.passed, sequence.warned, sequence.failed);
  std::string details;
  if (sequence.missing_or_unreadable > 0)
    details += fmt::format("{} missing or unreadable", sequence.missing_or_unreadable);
  if (sequence.size_mismatched > 0)
    details += fmt::format("{}{} of a different size", details.empty() ? "" : ", ", sequence.size_mismatched);
  if (!details.empty()) summary += " (" + details + ")";
  return summary;
}

}  // namespace pace::compare
