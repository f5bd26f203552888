#pragma once
// A file name pattern naming one image per frame, as the renderer writes them:
//   '#' runs pad to their length ("ball.####.png" -> "ball.0001.png"); a lone '#' means 4 digits;
//   '@' runs pad one digit each ("@@" -> "01", "@" -> "1");
//   printf tokens "%d" and "%0Nd" ("%04d" -> "0001").
// Negative frames keep printf's sign rule ("####" and -3 -> "-003").

#include <string>
#include <string_view>
#include <vector>

namespace pace::cli {

class FramePattern {
 public:
  // Throws std::invalid_argument when the pattern has no frame token, more than one,
  // or one inside a directory name (frames are found by listing one directory).
  explicit FramePattern(std::string pattern);

  // True when `text` holds a frame token, i.e. it names a sequence rather than one file.
  static bool has_frame_token(std::string_view text) noexcept;

  const std::string& pattern() const noexcept { return pattern_; }
  // Zero-padded digit count the frame number is written with (0 for "%d": no padding).
  int pad_width() const noexcept { return pad_width_; }

  std::string path_for(int frame) const;

  // Frames whose file exists on disk, ascending. A file matches only if writing its frame
  // number back through the pattern gives the same name ("ball.01.png" is not frame 1 of
  // "ball.####.png"). A missing directory yields no frames.
  std::vector<int> frames_on_disk() const;

 private:
  std::string pattern_;
  std::string prefix_;  // everything before the token
  std::string suffix_;  // everything after it
  int pad_width_ = 0;
};

}  // namespace pace::cli
