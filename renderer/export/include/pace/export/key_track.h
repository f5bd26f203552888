#pragma once
// The keys of one animated property as pace export and pace retime write them (one type for both,
// one sampler writer: key_sampler.h), and the one rule that puts frame n at n / fps seconds.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace pace::render {

// What a track animates: glTF's target path (and so its output accessor's type).
enum class KeyedPath { translation, rotation, scale, weights };

// Keys at increasing times: `width` numbers per key — 3 for translation and scale, 4 for a
// rotation (x, y, z, w, glTF's order), one per morph target for weights.
struct KeyTrack {
  KeyedPath path = KeyedPath::translation;
  int width = 3;
  bool step = false;                 // STEP interpolation: values only, no tangents
  std::vector<double> times;         // frames, increasing
  std::vector<double> values;        // width per key
  std::vector<double> in_tangents;   // width per key, per frame; empty for STEP
  std::vector<double> out_tangents;  // width per key, per frame; empty for STEP

  [[nodiscard]] std::size_t size() const noexcept { return times.size(); }
};

// Frame n (t in frames) as a key time: n / fps seconds, computed in double and rounded down to a
// 32-bit float (glTF's only float type): the largest float at or below the exact time. A reader
// sampling at exactly n / fps (in double, or as t · fps frames) is then at or after the key, never
// an ulp before it, so a STEP key already holds at its own frame (to nearest, about half of them
// would land an ulp after n / fps and show the previous key there).
[[nodiscard]] inline float key_seconds(double t, double fps) noexcept {
  const double exact = t / fps;
  const auto nearest = static_cast<float>(exact);
  return static_cast<double>(nearest) > exact ? std::nextafter(nearest, -std::numeric_limits<float>::infinity())
                                              : nearest;
}

// That stored time back in frames: where a player reading the file sees the key.
[[nodiscard]] inline double stored_frame_time(double t, double fps) noexcept {
  return static_cast<double>(key_seconds(t, fps)) * fps;
}

}  // namespace pace::render
