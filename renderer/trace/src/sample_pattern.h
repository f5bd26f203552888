#pragma once
// Where in a pixel, and when in the shutter interval, each sample is taken. Pure functions of
// the pixel coordinates and the sample index, so images do not depend on thread scheduling.

#include <cmath>
#include <cstdint>

namespace pace::render {

struct PixelSample {
  float dx;    // offset from the pixel's left edge, in pixels, [0, 1)
  float dy;    // offset from the pixel's top edge, in pixels, [0, 1)
  float time;  // fraction of the shutter interval, [0, 1)
};

// A well-mixed 64-bit hash (splitmix64 finaliser).
constexpr std::uint64_t mix_bits(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t pixel_key(int x, int y) noexcept {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

// A number in [0, 1) from a hash of the pixel, the sample and which dimension it is for.
constexpr float hashed_unit(std::uint64_t pixel, std::uint64_t sample, std::uint64_t dimension) noexcept {
  const std::uint64_t h = mix_bits(pixel * 0x9e3779b97f4a7c15ULL ^ mix_bits(sample * 4 + dimension));
  return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);  // top 24 bits: exact in float
}

// Columns of the stratification grid for `count` samples: the grid is columns x rows with
// rows = ceil(count / columns), sample i in column i % columns, row i / columns.
inline int strata_columns(int count) noexcept {
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
}

// Sample `index` of `count` in pixel (x, y): one sample is the pixel centre; more are jittered
// within the cells of a stratified grid. Times are stratified too, each pixel visiting the time
// strata in a rotated order so that position and time are not correlated across pixels.
inline PixelSample pixel_sample(int x, int y, int index, int count, int columns) noexcept {
  const std::uint64_t pixel = pixel_key(x, y);
  const auto sample = static_cast<std::uint64_t>(index);
  const auto n = static_cast<std::uint64_t>(count);
  const std::uint64_t time_stratum = (sample + mix_bits(pixel) % n) % n;
  const float time = (static_cast<float>(time_stratum) + hashed_unit(pixel, sample, 2)) / static_cast<float>(count);
  if (count == 1) return {0.5f, 0.5f, time};
  const int rows = (count + columns - 1) / columns;
  const float cell_x = static_cast<float>(index % columns);
  const float cell_y = static_cast<float>(index / columns);
  return {(cell_x + hashed_unit(pixel, sample, 0)) / static_cast<float>(columns),
          (cell_y + hashed_unit(pixel, sample, 1)) / static_cast<float>(rows), time};
}

}  // namespace pace::render
