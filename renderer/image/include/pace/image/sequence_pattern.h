#pragma once
// A file name pattern naming one image per frame. Names come from the renderer's own rules
// (pace/image/frame_pattern.h: "####" pads to the run, a lone '#' to 4 digits, '@' one digit
// each, "%04d", "%d"), so `pace compare` finds exactly the files `pace render` writes.

#include <string>
#include <vector>

namespace pace::image {

class SequencePattern {
 public:
  // Throws InputError when the pattern has no frame placeholder, a malformed '%'
  // sequence, or a placeholder in a directory name (frames are found by listing one directory).
  explicit SequencePattern(std::string pattern);

  // True when `text` holds a frame placeholder, i.e. names a sequence rather than one file.
  // Throws InputError for a malformed '%' sequence, as the renderer does.
  static bool has_frame_token(const std::string& text);

  const std::string& pattern() const noexcept { return pattern_; }

  std::string path_for(int frame) const;

  // Frames whose file exists on disk, ascending: a file is frame f exactly when the pattern
  // names frame f so ("ball.01.png" is not frame 1 of "ball.####.png"). A missing directory
  // yields no frames.
  std::vector<int> frames_on_disk() const;

 private:
  std::string pattern_;
};

}  // namespace pace::image
