#pragma once
// The frames that `pace sheet` and `pace gif` put together: a frame pattern (the renderer's
// placeholders, see compare_frame_pattern.h) and either a frame list or the frames on disk.

#include <string>
#include <vector>

#include "pace/renderer/image.h"

namespace pace::cli {

struct SequenceFrame {
  int frame = 0;
  std::string path;
  render::Image image;  // linear RGB, as read by render::read_image
};

// Reads the frames of `pattern`: those of `frame_list` ("1-48x2,60") when not empty, else every
// frame found on disk. Throws std::invalid_argument naming the pattern or the list when it is
// malformed, when no frame is found, when a frame is missing or unreadable, or when the frames
// differ in size (naming the frame).
std::vector<SequenceFrame> read_sequence(const std::string& pattern, const std::string& frame_list);

}  // namespace pace::cli
