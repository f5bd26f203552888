#pragma once
// The keys of one animated property as pace export and pace retime write them (one type for both,
// one sampler writer: key_sampler.h), and the one rule that puts frame n at n / fps seconds.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace pace::exporter {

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

// Frame n (t in frames) as a key time: n / fps seconds rounded down to a 32-bit float (glTF's only
// float type): the largest float s with s <= t / fps and s · fps <= t (both in double; for whole
// frame rates they agree). A reader sampling at exactly n / fps in double (three.js), or at frame
// n after multiplying the stored seconds by fps (pace's own reader), is then at or after the key,
// never an ulp before it, so a STEP key already holds at its own frame (to nearest, about half of
// them would land an ulp after n / fps and show the previous key there).
[[nodiscard]] inline float key_seconds(double t, double fps) noexcept {
  auto seconds = static_cast<float>(t / fps);
  // At most two steps down: the float below the nearest is half an ulp or more below t / fps.
  for (int step = 0; step < 2 && (static_cast<double>(seconds) > t / fps || static_cast<double>(seconds) * fps > t);
       ++step)
    seconds = std::nextafter(seconds, -std::numeric_limits<float>::infinity());
  return seconds;
}

// That stored time back in frames: where a player reading the file sees the key (pace retime
// evaluates keys there). key_seconds gives back the same float for it, so storing a time twice
// does not move it.
[[nodiscard]] inline double stored_frame_time(double t, double fps) noexcept {
  const float seconds = key_seconds(t, fps);
  double frames = static_cast<double>(seconds) * fps;
  // The product may round a hair short of seconds · fps; a few doubles up it gives back `seconds`.
  for (int step = 0; step < 4 && static_cast<double>(seconds) > frames / fps; ++step)
    frames = std::nextafter(frames, std::numeric_limits<double>::infinity());
  return frames;
}

}  // namespace pace::exporter
