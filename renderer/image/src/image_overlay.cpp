#include "pace/image/image_overlay.h"

#include <algorithm>

namespace pace::image {

void overlay(Image& frame, const Image& picture, int x, int y) noexcept {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(frame.width, x + picture.width), y1 = std::min(frame.height, y + picture.height);
  for (int j = y0; j < y1; ++j) {
    for (int i = x0; i < x1; ++i) {
      const float a = picture.alpha(i - x, j - y);
      const glm::vec3 rgb = picture.pixel(i - x, j - y) * a + frame.pixel(i, j) * (1.0f - a);
      frame.set_pixel(i, j, rgb, a + frame.alpha(i, j) * (1.0f - a));
    }
  }
}

}  // namespace pace::image
