#pragma once
// A mesh's per-vertex data at a hit: Embree's barycentric (u, v) weight a triangle's corners
// (1 − u − v), u and v, in the order its indices list them.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pace::trace {

// `values` (one per vertex) at barycentric (u, v) of triangle `triangle` of `indices`.
template <class T>
[[gnu::always_inline]] inline T at_barycentric(const std::vector<T>& values, const std::vector<std::uint32_t>& indices,
                                               std::uint32_t triangle, float u, float v) noexcept {
  const std::uint32_t* corners = &indices[3 * static_cast<std::size_t>(triangle)];
  return (1.0f - u - v) * values[corners[0]] + u * values[corners[1]] + v * values[corners[2]];
}

}  // namespace pace::trace
