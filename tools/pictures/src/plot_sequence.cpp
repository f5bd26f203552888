#include "pace/pictures/plot_sequence.h"

#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/image_input.h"
#include "pace/image/image_output.h"

namespace pace::pictures {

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
