#include "pace/compare/compare_sequence.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/sequence_pattern.h"

namespace pace::compare {
namespace {

// One side of the comparison: a pattern, or one file standing for every frame.
struct Side {
  std::string text;
  std::optional<image::SequencePattern> pattern;

  explicit Side(const std::string& argument) : text(argument) {
    if (image::SequencePattern::has_frame_token(argument)) pattern.emplace(argument);
  }
  std::string path_for(int frame) const { return pattern ? pattern->path_for(frame) : text; }
};

std::vector<int> frames_on_either_side(const Side& a, const Side& b) {
  std::vector<int> frames_a = a.pattern ? a.pattern->frames_on_disk() : std::vector<int>{};
  std::vector<int> frames_b = b.pattern ? b.pattern->frames_on_disk() : std::vector<int>{};
  std::vector<int> frames;
  std::set_union(frames_a.begin(), frames_a.end(), frames_b.begin(), frames_b.end(), std::back_inserter(frames));
  return frames;
}

bool file_exists(const std::string& path) {
  std::error_code error;
  return std::filesystem::exists(path, error);
}

void tally(SequenceReport& sequence, const FrameComparison& comparison) {
  const CompareResult result = comparison.report.result;
  if (result == CompareResult::pass)
    ++sequence.passed;
  else if (result == CompareResult::warning)
    ++sequence.warned;
  else
    ++sequence.failed;
  if (result == CompareResult::file_error) ++sequence.missing_or_unreadable;
  if (result == CompareResult::size_mismatch) ++sequence.size_mismatched;
  sequence.worst = std::max(sequence.worst, result);
}

}  // namespace

SequenceReport compare_sequences(const SequenceRequest& request,
                                 const std::function<void(const FrameComparison&)>& on_frame) {
  SequenceReport sequence;
  auto record = [&](FrameComparison comparison) {
    tally(sequence, comparison);
    if (on_frame) on_frame(comparison);
    sequence.frames.push_back(std::move(comparison));
  };

  const Side a(request.a), b(request.b);
  if (!a.pattern && !b.pattern) {
    if (request.frames)
      throw base::InputError(
          fmt::format("--frames needs a frame pattern, but \"{}\" and \"{}\" are single files", request.a, request.b));
    record(FrameComparison{std::nullopt, request.a, request.b, compare_images(request.a, request.b, request.options)});
    return sequence;
  }

  const std::string& difference_pattern = request.options.difference_path;
  std::optional<image::SequencePattern> difference;
  if (!difference_pattern.empty()) {
    if (!image::SequencePattern::has_frame_token(difference_pattern))
      throw base::InputError(fmt::format(
          "--diff \"{}\" needs a frame token ('#', '@' or %0Nd) when comparing sequences", difference_pattern));
    difference.emplace(difference_pattern);
  }

  const std::vector<int> frames = request.frames ? *request.frames : frames_on_either_side(a, b);
  if (frames.empty()) {
    sequence.worst = CompareResult::file_error;
    sequence.error = request.frames
                         ? std::string("--frames lists no frames")
                         : fmt::format("no frames found on disk matching \"{}\" or \"{}\"", request.a, request.b);
    return sequence;
  }

  for (const int frame : frames) {
    FrameComparison comparison{frame, a.path_for(frame), b.path_for(frame), {}};
    const bool missing_a = !file_exists(comparison.path_a);
    if (missing_a || !file_exists(comparison.path_b)) {
      comparison.report.result = CompareResult::file_error;
      comparison.report.error = fmt::format("frame {} is missing: {} does not exist", frame,
                                            missing_a ? comparison.path_a : comparison.path_b);
    } else {
      CompareOptions options = request.options;
      if (difference) options.difference_path = difference->path_for(frame);
      comparison.report = compare_images(comparison.path_a, comparison.path_b, options);
    }
    record(std::move(comparison));
  }
  return sequence;
}

}  // namespace pace::compare
