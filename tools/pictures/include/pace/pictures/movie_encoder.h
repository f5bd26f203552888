#pragma once
// Movies of frame sequences: H.264 (libx264) in MP4 through Debian's libavcodec and libavformat.
// Pixels go through the one view transform (linear → clamp → sRGB, pace/image/srgb.h), then to
// yuv420p with libswscale (BT.709 matrix, limited range; tagged BT.709 primaries and the sRGB
// transfer, which is what the values are). The frame rate is exact (24000/1001 stays rational),
// every frame is written in order, none dropped or repeated.

#include <string>
#include <vector>

#include "pace/image/frame_rate.h"
#include "pace/pictures/plot_sequence.h"

namespace pace::pictures {

// x264's constant rate factor: 0 lossless, 18 visually lossless (the default), 51 worst.
inline constexpr int default_movie_crf = 18;
inline constexpr int max_movie_crf = 51;

struct MovieSettings {
  image::FrameRate rate;
  int crf = default_movie_crf;
};

// yuv420p needs even sides: odd ones grow by one, the frame's last column or row repeated.
constexpr int padded_side(int side) noexcept { return side + (side & 1); }

// Writes `frames` (read one at a time; each must have the first's size) to `path`, an MP4 written
// under a temporary name and renamed into place when complete. Throws std::invalid_argument naming
// an unreadable or mis-sized frame, std::runtime_error with libav's reason when encoding or writing
// fails (or libavcodec has no H.264 encoder).
void write_movie(const std::vector<SequenceFrame>& frames, const std::string& path, const MovieSettings& settings);

}  // namespace pace::pictures
