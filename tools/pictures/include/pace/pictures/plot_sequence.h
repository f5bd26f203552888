#pragma once
// The frames that `pace sheet` and `pace gif` put together: a frame pattern (the renderer's
// placeholders, see compare_frame_pattern.h) and either a frame list or the frames on disk.
// Frames are listed first and read one at a time, so a long sequence is never all in memory.

#include <string>
#include <vector>

#include "pace/image/image.h"
#include "pace/image/sequence_frames.h"

namespace pace::pictures {

// The frames of a pattern, listed (pace_image, where pace_measure lists them too).
using image::list_sequence;
using image::SequenceFrame;

// Reads one frame as linear RGB (image::read_image). With a positive width and height, the
// frame must have that size. Throws base::InputError naming the file when it is unreadable or
// of another size.
image::Image read_sequence_frame(const SequenceFrame& frame, int width = 0, int height = 0);

}  // namespace pace::pictures
