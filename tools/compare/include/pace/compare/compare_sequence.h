#pragma once
// Comparing two frame sequences frame by frame (or two single images, as a sequence of one).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pace/compare/compare.h"

namespace pace::compare {

struct FrameComparison {
  std::optional<int> frame;  // unset when two single images were compared
  std::string path_a, path_b;
  CompareReport report;
};

struct SequenceReport {
  std::vector<FrameComparison> frames;
  int passed = 0, warned = 0, failed = 0;     // failed counts every result worse than a warning
  int missing_or_unreadable = 0;              // of the failed: result file_error
  int size_mismatched = 0;                    // of the failed: result size_mismatch
  CompareResult worst = CompareResult::pass;  // the exit code: the worst frame's
  std::string error;                          // set when nothing could be compared at all (e.g. no frames found)
};

// What `pace compare A B` compares. A and B are image files or frame patterns (see
// compare_frame_pattern.h). With a pattern on either side, frames are `frames` when given,
// otherwise every frame found on disk on either side; a frame missing on one side fails with
// file_error. A plain file facing a pattern is compared with every frame. With a pattern,
// options.difference_path must be a pattern too and gets one difference image per frame that
// does not pass. Throws base::InputError for contradictory arguments (frames for two
// plain files, a plain difference path for a sequence, a malformed pattern).
struct SequenceRequest {
  std::string a, b;
  std::optional<std::vector<int>> frames;
  CompareOptions options;
};

// Compares every frame; on_frame, when set, sees each result as soon as it is known
// (so that long sequences print as they go).
SequenceReport compare_sequences(const SequenceRequest& request,
                                 const std::function<void(const FrameComparison&)>& on_frame = {});

}  // namespace pace::compare
