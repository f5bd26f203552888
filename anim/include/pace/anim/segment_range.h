#pragma once
#include <cstddef>

namespace pace::anim {

// Segments [first, last] (inclusive) whose shape an edit changed. Segment i joins knot (or point) i
// and i + 1. An edit that changed no segment returns an empty range (last < first).
struct SegmentRange {
  std::size_t first;
  std::size_t last;

  constexpr bool empty() const noexcept { return last < first; }
  constexpr bool contains(std::size_t segment) const noexcept { return first <= segment && segment <= last; }
  static constexpr SegmentRange none() noexcept { return {1, 0}; }
};

}  // namespace pace::anim
