#include "plot_sequence.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "compare_frame_pattern.h"
#include "pace/renderer/frame_list.h"
#include "pace/renderer/image_output.h"

namespace pace::cli {

std::vector<SequenceFrame> read_sequence(const std::string& pattern, const std::string& frame_list) {
  std::vector<int> frames;
  std::optional<FramePattern> sequence;
  try {
    sequence.emplace(pattern);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", pattern, e.what()));
  }
  if (frame_list.empty()) {
    frames = sequence->frames_on_disk();
    if (frames.empty()) throw std::invalid_argument(fmt::format("{}: no frames found on disk", pattern));
  } else {
    try {
      frames = render::parse_frame_list(frame_list);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--frames \"{}\": {}", frame_list, e.what()));
    }
  }
  std::vector<SequenceFrame> result;
  for (const int frame : frames) {
    SequenceFrame entry;
    entry.frame = frame;
    entry.path = sequence->path_for(frame);
    if (!std::filesystem::exists(entry.path))
      throw std::invalid_argument(fmt::format("{}: frame {} does not exist", entry.path, frame));
    try {
      entry.image = render::read_image(entry.path);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    if (!result.empty() &&
        (entry.image.width != result.front().image.width || entry.image.height != result.front().image.height))
      throw std::invalid_argument(fmt::format("{}: frame {} is {}x{}, frame {} is {}x{}", entry.path, frame,
                                              entry.image.width, entry.image.height, result.front().frame,
                                              result.front().image.width, result.front().image.height));
    result.push_back(std::move(entry));
  }
  return result;
}

}  // namespace pace::cli
