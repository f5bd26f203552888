// The sample pattern: one sample is the pixel centre; n samples are one per cell of the
// stratified grid and one per time stratum, in [0, 1); pure functions of pixel and index.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <catch2/catch.hpp>

#include "sample_pattern.h"

using pace::trace::SamplePattern;

TEST_CASE("one sample is the pixel centre", "[samples]") {
  const SamplePattern pattern(1);
  const SamplePattern::Pixel pixel = pattern.pixel(17, 4);
  CHECK(pattern.offset_x(pixel, 0) == 0.5f);
  CHECK(pattern.offset_y(pixel, 0) == 0.5f);
  const float time = pattern.time(pixel, 0);
  CHECK(time >= 0.0f);
  CHECK(time < 1.0f);
}

TEST_CASE("n samples cover each cell of the grid and each time stratum once", "[samples]") {
  for (const int count : {4, 7, 16, 30}) {
    INFO(count << " samples");
    const SamplePattern pattern(count);
    const int columns = static_cast<int>(std::ceil(std::sqrt(count)));
    const int rows = (count + columns - 1) / columns;
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {5, 9}, {639, 359}, {-3, 12}}) {
      const SamplePattern::Pixel pixel = pattern.pixel(x, y);
      std::set<int> cells, strata;
      for (int i = 0; i < count; ++i) {
        const float dx = pattern.offset_x(pixel, i), dy = pattern.offset_y(pixel, i), t = pattern.time(pixel, i);
        REQUIRE(dx >= 0.0f);
        REQUIRE(dx < 1.0f);
        REQUIRE(dy >= 0.0f);
        REQUIRE(dy < 1.0f);
        REQUIRE(t >= 0.0f);
        REQUIRE(t < 1.0f);
        // Sample i lies in column i % columns, row i / columns.
        CHECK(static_cast<int>(dx * columns) == i % columns);
        CHECK(static_cast<int>(dy * rows) == i / columns);
        cells.insert(static_cast<int>(dx * columns) + columns * static_cast<int>(dy * rows));
        strata.insert(static_cast<int>(t * count));
      }
      CHECK(static_cast<int>(cells.size()) == count);
      CHECK(static_cast<int>(strata.size()) == count);
    }
  }
}

TEST_CASE("samples are pure functions of pixel and index", "[samples]") {
  const SamplePattern a(9), b(9);
  CHECK(a.offset_x(a.pixel(3, 4), 5) == b.offset_x(b.pixel(3, 4), 5));
  CHECK(a.time(a.pixel(3, 4), 5) == b.time(b.pixel(3, 4), 5));
  CHECK(a.offset_x(a.pixel(3, 4), 5) != a.offset_x(a.pixel(4, 3), 5));  // pixels differ
}

TEST_CASE("permute is a permutation of 0 to n - 1 for every seed", "[samples]") {
  for (const std::uint32_t n : {1u, 2u, 3u, 7u, 16u, 100u, 1024u}) {
    for (const std::uint32_t seed : {0u, 1u, 0x9e3779b9u, 0xffffffffu, 12345u}) {
      std::vector<bool> seen(n, false);
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = pace::trace::permute(i, n, seed);
        REQUIRE(j < n);
        REQUIRE_FALSE(seen[j]);
        seen[j] = true;
      }
    }
  }
}

TEST_CASE("time is not correlated with the position within a pixel", "[samples]") {
  // Per pixel of 64 samples, the correlation of time with the sample's row: a permutation of the
  // strata gives |r| about 1 / sqrt(64) on average; visiting them in a rotated order (i + k) mod 64
  // would give about 0.38 (a sawtooth against a ramp).
  const SamplePattern pattern(64);
  double total = 0;
  int pixels = 0;
  for (int x = 0; x < 40; ++x) {
    for (int y = 0; y < 40; ++y, ++pixels) {
      const SamplePattern::Pixel pixel = pattern.pixel(x, y);
      double sum_t = 0, sum_y = 0, sum_ty = 0, sum_tt = 0, sum_yy = 0;
      for (int i = 0; i < 64; ++i) {
        const double t = pattern.time(pixel, i), dy = pattern.offset_y(pixel, i);
        sum_t += t, sum_y += dy, sum_ty += t * dy, sum_tt += t * t, sum_yy += dy * dy;
      }
      const double covariance = sum_ty / 64 - (sum_t / 64) * (sum_y / 64);
      const double variances =
          (sum_tt / 64 - (sum_t / 64) * (sum_t / 64)) * (sum_yy / 64 - (sum_y / 64) * (sum_y / 64));
      total += std::abs(covariance / std::sqrt(variances));
    }
  }
  CHECK(total / pixels < 0.2);
}
