#pragma once
// The review page's pass picker: what it shows of EXR frames that carry passes (`pace render
// --aov`, docs/images.md), inlined in the page, because a file:// page cannot read pixels back from
// image files (a canvas that draws one is tainted). Per frame, 8-bit planes, each row stored as
// differences from the pixel on its left (PNG's "Sub" filter), zlib-compressed, base64:
//  - depth: 0 where nothing is hit (Z not finite), else 1 + round(254 · (far − Z) / (far − near))
//    with near and far the least and greatest finite Z of the WHOLE sequence (near white, far dark);
//  - motion: round(255 · |motion| / the greatest |motion| of the whole sequence);
//  - normal: three planes, round(255 · (0.5 + 0.5 · N)) of N.X, N.Y, N.Z;
//  - matte: per Cryptomatte rank in use, three planes: the object (1 + its index in the sorted
//    names of the manifests, 0 for none or an ID no manifest names; low byte, then high byte) and
//    round(255 · coverage).
// docs/review.md describes the picker.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pace::review {

// One frame of the review and its file.
struct PassSource {
  int frame = 0;
  std::string path;
};

// At most this many names are told apart (the matte's object planes are 16-bit).
inline constexpr std::size_t max_matte_objects = 65535;

// What the previews keep of the frames read, at most, until the whole sequence's ranges are known:
// per pixel Z and |motion| as floats and each covered Cryptomatte rank's ID and coverage (6 bytes),
// about 6 MB a 640×360 frame with every pass. Frames past it are read a second time instead.
inline constexpr std::size_t default_kept_pass_bytes = std::size_t{512} << 20;

// The picker's data for `frames` (#review-data "passes"): null when they are not EXR or the first
// has none of the passes. Which passes there are comes from the first frame; every frame must have
// them and be width × height, else base::InputError naming the file and what it lacks. Each frame
// is read once while what it keeps fits in `kept_bytes_limit`, the rest twice; the data is the same.
nlohmann::json pass_previews_json(const std::vector<PassSource>& frames, int width, int height,
                                  std::size_t kept_bytes_limit = default_kept_pass_bytes);

}  // namespace pace::review
