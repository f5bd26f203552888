#include "pace/pictures/plot_sequence.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/frame_list.h"
#include "pace/image/image_output.h"
#include "pace/image/sequence_pattern.h"

namespace pace::pictures {

std::vector<SequenceFrame> list_sequence(const std::string& pattern, const std::string& frame_list) {
  std::optional<image::SequencePattern> sequence;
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
      frames = image::parse_frame_list(frame_list);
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

image::Image read_sequence_frame(const SequenceFrame& frame, int width, int height) {
  image::Image image;
  try {
    image = image::read_image(frame.path);
  } catch (const std::runtime_error& e) {
    throw base::InputError(e.what());  // the user's file: unreadable or not an image
  }
  if (width > 0 && height > 0 && (image.width != width || image.height != height))
    throw base::InputError(fmt::format("{}: frame {} is {}x{}, the sequence's first frame {}x{}", frame.path,
                                       frame.frame, image.width, image.height, width, height));
  return image;
}

}  // namespace pace::pictures
