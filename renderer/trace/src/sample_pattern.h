#pragma once
// Where in a pixel, and when in the shutter interval, each sample is taken. Pure functions of
// the pixel coordinates and the sample index, so images do not depend on thread scheduling.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pace::trace {

// A well-mixed 64-bit hash (splitmix64 finaliser).
constexpr std::uint64_t mix_bits(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t pixel_key(int x, int y) noexcept {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

// The top 24 bits of a hash as a number in [0, 1): exact in float.
constexpr float unit_from_bits(std::uint64_t h) noexcept { return static_cast<float>(h >> 40) * (1.0f / 16777216.0f); }

// A permutation of [0, n), one for each seed: an invertible hash of the smallest power-of-two
// range holding n, walked until it lands below n (cycle walking; under two steps on average).
constexpr std::uint32_t permute(std::uint32_t index, std::uint32_t n, std::uint32_t seed) noexcept {
  std::uint32_t mask = n - 1;
  mask |= mask >> 1, mask |= mask >> 2, mask |= mask >> 4, mask |= mask >> 8, mask |= mask >> 16;
  const std::uint32_t shift = (std::bit_width(mask) + 1) / 2;  // half the bits, rounded up
  do {                                                         // each step is a bijection of [0, mask]
    index = ((index ^ seed) * 0x9e3779b1u) & mask;
    index ^= index >> shift;
    index = (index * (seed | 1u) + (seed >> 16)) & mask;
    index ^= index >> shift;
  } while (index >= n);
  return index;
}

// The sample positions and times of a frame with `count` samples per pixel. One sample is the
// pixel centre; more are jittered within the cells of a stratified grid of columns x rows cells
// (columns = ceil(sqrt(count)), rows = ceil(count / columns); sample i in column i % columns,
// row i / columns). Times are stratified too: each pixel visits the time strata in an order of
// its own (permute), so that time is correlated neither with the position within the pixel nor
// across pixels. The jitter of sample i of pixel p in dimension d (0: x, 1: y, 2: time) is the top
// 24 bits of mix(key(p) * golden ^ mix(4 i + d)); the pixel-independent half is computed once here.
class SamplePattern {
 public:
  // What every sample of one pixel shares.
  struct Pixel {
    std::uint64_t hash;       // pixel_key(x, y) times the golden ratio constant
    std::uint32_t time_seed;  // which order of the time strata this pixel visits
  };

  explicit SamplePattern(int count) : count_(count), columns_(columns_for(count)), rows_(0) {
    rows_ = (count_ + columns_ - 1) / columns_;
    sample_hashes_.resize(static_cast<std::size_t>(count_));
    for (std::size_t i = 0; i < sample_hashes_.size(); ++i)
      for (std::uint64_t d = 0; d < 3; ++d) sample_hashes_[i][d] = mix_bits(i * 4 + d);
  }

  [[nodiscard]] int count() const noexcept { return count_; }

  [[nodiscard]] Pixel pixel(int x, int y) const noexcept {
    const std::uint64_t key = pixel_key(x, y);
    return {key * 0x9e3779b97f4a7c15ULL, static_cast<std::uint32_t>(mix_bits(key))};
  }

  // Offset of sample `index` from the pixel's top-left corner, pixels, in [0, 1)^2.
  [[nodiscard]] float offset_x(const Pixel& pixel, int index) const noexcept {
    if (count_ == 1) return 0.5f;
    return (static_cast<float>(index % columns_) + jitter(pixel, index, 0)) / static_cast<float>(columns_);
  }
  [[nodiscard]] float offset_y(const Pixel& pixel, int index) const noexcept {
    if (count_ == 1) return 0.5f;
    return (static_cast<float>(index / columns_) + jitter(pixel, index, 1)) / static_cast<float>(rows_);
  }
  // Fraction of the shutter interval, [0, 1).
  [[nodiscard]] float time(const Pixel& pixel, int index) const noexcept {
    const std::uint32_t stratum =
        permute(static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(count_), pixel.time_seed);
    return (static_cast<float>(stratum) + jitter(pixel, index, 2)) / static_cast<float>(count_);
  }

 private:
  static int columns_for(int count) noexcept {
    return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  }
  [[nodiscard]] float jitter(const Pixel& pixel, int index, int dimension) const noexcept {
    return unit_from_bits(
        mix_bits(pixel.hash ^ sample_hashes_[static_cast<std::size_t>(index)][static_cast<std::size_t>(dimension)]));
  }

  int count_;
  int columns_;
  int rows_;
  std::vector<std::array<std::uint64_t, 3>> sample_hashes_;
};

}  // namespace pace::trace
