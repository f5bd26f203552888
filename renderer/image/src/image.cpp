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
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.rgba.assign(Image::channels * pixels, 0.0f);
  for (std::size_t p = 0; p < pixels; ++p) image.rgba[Image::channels * p + 3] = 1.0f;
  return image;
}

}  // namespace pace::render
