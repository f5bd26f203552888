#pragma once
// The folder `pace review -o DIR` writes: DIR/index.html, the frames as the page shows them
// (DIR/frames/frame.####.png), golden frames and difference images beside them when comparing,
// and the strobe image. Every name is relative to DIR inside the page, so the folder can move.

#include <filesystem>
#include <string>

#include "pace/review/review_page.h"

namespace pace::review {

class ReviewFolder {
 public:
  explicit ReviewFolder(std::filesystem::path directory) : directory_(std::move(directory)) {}

  [[nodiscard]] const std::filesystem::path& directory() const noexcept { return directory_; }
  [[nodiscard]] std::filesystem::path page() const { return directory_ / "index.html"; }
  [[nodiscard]] std::filesystem::path strobe() const { return directory_ / "strobe.png"; }
  // Patterns (pace/image/frame_pattern.h) of the frames the page shows, inside frames/.
  [[nodiscard]] std::string frame_pattern(const std::string& name = "frame",
                                          const std::string& extension = "png") const;
  // The frame files of frame_pattern(name) for `frame`, and its URL relative to the page.
  [[nodiscard]] std::string frame_path(const std::string& name, int frame) const;
  [[nodiscard]] std::string url_of(const std::filesystem::path& path) const;

 private:
  std::filesystem::path directory_;
};

// Makes `target` (a PNG) show frame `source` (any format read_image reads) as pace shows frames
// everywhere: RGB as seen (a PNG's straight colour put back over its background), through the one
// view transform (linear → clamp → sRGB, pace/image/srgb.h), opaque — as `pace sheet` and `pace gif`
// show them. Throws std::invalid_argument naming an unreadable source or one whose size is not
// width × height (when they are positive).
void write_display_frame(const std::string& source, const std::string& target, int width, int height);

// |a − b| × review_difference_scale of two display frames (8-bit sRGB PNGs), as the reviewer sees
// them, written to `target` as an RGB PNG. False when either cannot be read or their sizes differ.
bool write_display_difference(const std::string& a, const std::string& b, const std::string& target);

// Frame `frame` (its file `source`) against its golden frame `golden` with `options`' thresholds:
// the verdict (pace compare's: every channel, alpha included), and in `folder` the golden frame's
// display copy and the difference of the two display frames (the folder's frame_path("frame") must
// exist). A missing or unreadable golden frame is a file_error verdict, not an exception.
GoldenComparison compare_with_golden(const ReviewFolder& folder, int frame, const std::string& source,
                                     const std::string& golden, const compare::CompareOptions& options);

// Writes review_page_html(page) to the folder's index.html, atomically.
void write_review_page(const ReviewFolder& folder, const ReviewPage& page);

// "file:///abs/path" with characters outside RFC 3986's unreserved set and '/' percent-encoded.
std::string file_url(const std::filesystem::path& path);

}  // namespace pace::review
