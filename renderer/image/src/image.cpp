#include "pace/image/image.h"

#include <stdexcept>

#include <fmt/core.h>

namespace pace::render {

Image make_image(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(fmt::format("image size {}x{}: both sides must be positive", width, height));
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f);
  return image;
}

}  // namespace pace::render
