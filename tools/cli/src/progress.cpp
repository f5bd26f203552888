#include "pace/cli/progress.h"

#include <cstdio>

#include <fmt/core.h>

namespace pace::cli {

Progress::Progress(int frame_count, bool quiet, bool terminal)
    : total_(frame_count), quiet_(quiet), terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

void Progress::frame_done(int frame, const std::string& path) {
  ++done_;
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done_ / elapsed : 0;
  const double left = rate > 0 ? (total_ - done_) / rate : 0;
  if (terminal_) {
    constexpr int bar_width = 30;
    const int filled = total_ > 0 ? bar_width * done_ / total_ : bar_width;
    fmt::print(stderr, "\r[{}{}] {}/{} frames  {:.1f} fps  {:.0f}s left ", std::string(filled, '#'),
               std::string(bar_width - filled, '.'), done_, total_, rate, left);
    line_open_ = true;
  } else {
    fmt::print(stderr, "frame {} ({}/{}) -> {}\n", frame, done_, total_, path);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (line_open_) fmt::print(stderr, "\n");
  line_open_ = false;
}

}  // namespace pace::cli
