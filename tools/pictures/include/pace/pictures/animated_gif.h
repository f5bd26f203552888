#pragma once
// A frame sequence as one animated GIF (OpenImageIO's GIF writer, one subimage per frame), for a
// preview that plays anywhere. `pace gif` and `pace farm check --gif` make it.

#include <string>
#include <vector>

#include "pace/pictures/plot_sequence.h"

namespace pace::pictures {

// Playback rates a GIF can hold (it stores delays in 1/100 s): more than 0, at most max_gif_fps (100) frames per
// second. Throws base::InputError naming the rate otherwise.
void check_gif_fps(double fps);

// Writes `frames` to `path` at `fps`, looping for ever. Frames are read one at a time while the GIF
// is written to a temporary name, renamed into place when complete. Throws base::InputError
// for a bad frame (naming it) or a format that cannot animate, std::runtime_error for a failed
// write; either way no partial GIF is left.
void write_animated_gif(const std::vector<SequenceFrame>& frames, const std::string& path, double fps);

}  // namespace pace::pictures
