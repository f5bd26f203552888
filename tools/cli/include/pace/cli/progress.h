#pragma once
// Progress of a sequence render on stderr: a bar redrawn in place on a terminal (frames done,
// frames/s, time left), one plain line per frame otherwise, nothing with --quiet.

#include <chrono>
#include <string>

namespace pace::cli {

class Progress {
 public:
  Progress(int frame_count, bool quiet, bool terminal);
  void frame_done(int frame, const std::string& path);
  void finish();  // ends the bar's line; safe to call more than once

 private:
  int total_;
  int done_ = 0;
  bool quiet_;
  bool terminal_;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pace::cli
