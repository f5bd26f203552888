#pragma once
// The frames that `pace sheet` and `pace gif` put together: a frame pattern (the renderer's
// placeholders, see compare_frame_pattern.h) and either a frame list or the frames on disk.
// Frames are listed first and read one at a time, so a long sequence is never all in memory.

#include <string>
#include <vector>

#include "pace/image/image.h"

namespace pace::pictures {

struct SequenceFrame {
  int frame = 0;
  std::string path;
};

// The frames of `pattern`: those of `frame_list` ("1-48x2,60") when not empty, else every frame
// found on disk. Throws base::InputError naming the pattern or the list when it is malformed,
// when no frame is found, or when a listed frame's file does not exist (naming it).
std::vector<SequenceFrame> list_sequence(const std::string& pattern, const std::string& frame_list);

// Reads one frame as linear RGB (image::read_image). With a positive width and height, the
// frame must have that size. Throws base::InputError naming the file when it is unreadable or
// of another size.
image::Image read_sequence_frame(const SequenceFrame& frame, int width = 0, int height = 0);

}  // namespace pace::pictures
