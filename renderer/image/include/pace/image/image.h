#pragma once
// A rendered frame in memory: linear RGBA floats, row-major, top row first.
//
// RGB is the frame as seen: what every sample saw, averaged, so uncovered samples contribute the
// scene's background colour. A is the coverage: the fraction of the pixel's samples that hit
// geometry. Read that way the pixel is associated (premultiplied) alpha in which the background
// is a layer of light with zero alpha; with a black background it is exactly the premultiplied
// foreground. docs/images.md says how the files carry it.

#include <cstddef>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "pace/image/pixel_memory.h"

namespace pace::image {

// An allocator whose vectors grow without zeroing: make_image_for_overwrite() uses it for images
// that are written whole (a render), which then skip a pass over memory. Its memory is
// pixel_memory.h's: frame-sized buffers on huge pages, reused from frame to frame.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  using value_type = T;
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() noexcept = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)
  [[nodiscard]] T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_pixel_memory(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_pixel_memory(p, n * sizeof(T)); }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using PixelBuffer = std::vector<float, DefaultInitAllocator<float>>;

struct Image {
  static constexpr std::size_t channels = 4;  // R, G, B, A

  int width = 0;
  int height = 0;
  PixelBuffer rgba;            // channels * width * height
  glm::vec3 background{0.0f};  // linear RGB that uncovered samples saw (already inside RGB)
  // Passes beside the beauty (aov.h), EXR only: aov_names.size() floats per pixel, interleaved,
  // row-major like rgba; both empty for a beauty-only frame.
  std::vector<std::string> aov_names;
  PixelBuffer aovs;
  std::vector<std::pair<std::string, std::string>>
      aov_attributes;  // the passes' string header attributes (Cryptomatte's)

  [[nodiscard]] std::size_t offset(int x, int y) const noexcept {
    return channels * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
  // Pixel (x, y) with x right and y down from the top-left corner; no bounds check.
  [[nodiscard]] glm::vec3 pixel(int x, int y) const noexcept {
    const std::size_t at = offset(x, y);
    return {rgba[at], rgba[at + 1], rgba[at + 2]};
  }
  [[nodiscard]] float alpha(int x, int y) const noexcept { return rgba[offset(x, y) + 3]; }
  void set_pixel(int x, int y, glm::vec3 rgb, float coverage = 1.0f) noexcept {
    const std::size_t at = offset(x, y);
    rgba[at] = rgb.r;
    rgba[at + 1] = rgb.g;
    rgba[at + 2] = rgb.b;
    rgba[at + 3] = coverage;
  }
};

// An opaque black image (RGB 0, A 1) of the given size; throws std::invalid_argument unless both
// sides are positive.
Image make_image(int width, int height);

// The same size checks, but the pixels are left unset: for a writer that sets every one of them.
Image make_image_for_overwrite(int width, int height);

}  // namespace pace::image
