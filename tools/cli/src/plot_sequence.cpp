#include "pace/cli/plot_sequence.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/image/frame_list.h"
#include "pace/image/image_output.h"
#include "pace/image/sequence_pattern.h"

namespace pace::cli {

std::vector<SequenceFrame> list_sequence(const std::string& pattern, const std::string& frame_list) {
  std::optional<render::SequencePattern> sequence;
  try {
    sequence.emplace(pattern);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", pattern, e.what()));
  }
  std::vector<int> frames;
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
    SequenceFrame entry{frame, sequence->path_for(frame)};
    if (!std::filesystem::exists(entry.path))
      throw std::invalid_argument(fmt::format("{}: frame {} does not exist", entry.path, frame));
    result.push_back(std::move(entry));
  }
  return result;
}

render::Image read_sequence_frame(const SequenceFrame& frame, int width, int height) {
  render::Image image;
  try {
    image = render::read_image(frame.path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  if (width > 0 && height > 0 && (image.width != width || image.height != height))
    throw std::invalid_argument(fmt::format("{}: frame {} is {}x{}, the sequence's first frame {}x{}", frame.path,
                                            frame.frame, image.width, image.height, width, height));
  return image;
}

}  // namespace pace::cli
