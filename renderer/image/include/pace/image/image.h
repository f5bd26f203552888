#pragma once
// A rendered frame in memory: linear RGB floats, row-major, top row first.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace pace::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // 3 * width * height, linear (scene-referred) RGB

  // Pixel (x, y) with x right and y down from the top-left corner; no bounds check.
  [[nodiscard]] glm::vec3 pixel(int x, int y) const noexcept {
    const std::size_t at =
        3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[at], rgb[at + 1], rgb[at + 2]};
  }
};

// A black image of the given size; throws std::invalid_argument unless both sides are positive.
Image make_image(int width, int height);

}  // namespace pace::render
