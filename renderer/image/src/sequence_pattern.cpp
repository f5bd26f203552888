#include "pace/image/sequence_pattern.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/frame_pattern.h"

namespace pace::image {
namespace {

// Every integer written in `name` (maximal digit runs, with a '-' just before taken as a sign
// too): the frame numbers a pattern could have put there.
std::vector<int> numbers_in(std::string_view name) {
  std::vector<int> numbers;
  for (std::size_t i = 0; i < name.size();) {
    if (name[i] < '0' || name[i] > '9') {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
    int value = 0;
    if (std::from_chars(name.data() + i, name.data() + end, value).ec == std::errc{}) {
      numbers.push_back(value);
      if (i > 0 && name[i - 1] == '-') numbers.push_back(-value);
    }
    i = end;
  }
  return numbers;
}

}  // namespace

SequencePattern::SequencePattern(std::string pattern) : pattern_(std::move(pattern)) {
  if (!image::has_frame_placeholder(pattern_))
    throw base::InputError(
        fmt::format("frame pattern \"{}\" has no frame placeholder ('#', '@', %d or %0Nd)", pattern_));
  namespace fs = std::filesystem;
  if (fs::path(path_for(0)).parent_path() != fs::path(path_for(1)).parent_path())
    throw base::InputError(
        fmt::format("frame pattern \"{}\": the frame placeholder must be in the file name, not a directory", pattern_));
}

bool SequencePattern::has_frame_token(const std::string& text) { return image::has_frame_placeholder(text); }

std::string SequencePattern::path_for(int frame) const { return image::expand_frame_pattern(pattern_, frame); }

std::vector<int> SequencePattern::frames_on_disk() const {
  namespace fs = std::filesystem;
  const fs::path directory = fs::path(path_for(0)).parent_path();
  std::vector<int> frames;
  std::error_code error;
  fs::directory_iterator entries(directory.empty() ? fs::path(".") : directory, error);
  if (error) return frames;
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    for (const int frame : numbers_in(name)) {
      if (fs::path(path_for(frame)).filename() != name) continue;
      if (entry.is_regular_file(error)) frames.push_back(frame);
      break;
    }
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace pace::image
