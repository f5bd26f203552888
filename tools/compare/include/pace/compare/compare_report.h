#pragma once
// The lines `pace compare` prints: one per frame, then a summary.

#include <string>

#include "pace/compare/compare_sequence.h"

namespace pace::compare {

// e.g. "frame 12: FAILURE  max error 0.05 @ (3, 5, R)  mean error 0.0167  3.12% of pixels over 0.004
// PSNR 30.79 dB" (one line); a frame that could not be compared gives its reason instead.
std::string format_frame_line(const FrameComparison& comparison, const CompareOptions& options);

// e.g. "12 frames compared: 10 passed, 1 warned, 1 failed (1 missing or unreadable)".
std::string format_summary(const SequenceReport& sequence);

}  // namespace pace::compare
