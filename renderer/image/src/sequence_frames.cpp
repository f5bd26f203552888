#include "pace/image/sequence_frames.h"

#include <filesystem>
#include <optional>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/frame_list.h"
#include "pace/image/sequence_pattern.h"

namespace pace::image {

std::vector<SequenceFrame> list_sequence(const std::string& pattern, const std::string& frame_list) {
  std::optional<SequencePattern> sequence;
  try {
    sequence.emplace(pattern);
  } catch (const base::InputError& e) {
    throw base::InputError(fmt::format("{}: {}", pattern, e.what()));
  }
  std::vector<int> frames;
  if (frame_list.empty()) {
    frames = sequence->frames_on_disk();
    if (frames.empty()) throw base::InputError(fmt::format("{}: no frames found on disk", pattern));
  } else {
    try {
      frames = parse_frame_list(frame_list);
    } catch (const base::InputError& e) {
      throw base::InputError(fmt::format("--frames \"{}\": {}", frame_list, e.what()));
    }
  }
  std::vector<SequenceFrame> result;
  for (const int frame : frames) {
    SequenceFrame entry{frame, sequence->path_for(frame)};
    if (!std::filesystem::exists(entry.path))
      throw base::InputError(fmt::format("{}: frame {} does not exist", entry.path, frame));
    result.push_back(std::move(entry));
  }
  return result;
}

}  // namespace pace::image
