#include "pace/image/image.h"

#include <stdexcept>

#include <fmt/core.h>

namespace pace::image {

Image make_image_for_overwrite(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(fmt::format("image size {}x{}: both sides must be positive", width, height));
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(Image::channels * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return image;
}

Image make_image(int width, int height) {
  Image image = make_image_for_overwrite(width, height);
  for (std::size_t at = 0; at < image.rgba.size(); at += Image::channels) {
    image.rgba[at] = image.rgba[at + 1] = image.rgba[at + 2] = 0.0f;
    image.rgba[at + 3] = 1.0f;
  }
  return image;
}

}  // namespace pace::image
