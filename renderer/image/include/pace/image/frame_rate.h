#pragma once
// Frame rates as exact rationals (24/1, 24000/1001), as image files (FramesPerSecond) and movie
// containers store them: the one conversion from a scene's fps, the one parser of --fps, and the
// rate a rendered frame records
// (read back by image_input.h).

#include <optional>
#include <string>

namespace pace::image {

struct FrameRate {
  int numerator = 24;   // frames ...
  int denominator = 1;  // ... per this many seconds; the fraction is in lowest terms

  [[nodiscard]] double fps() const noexcept { return static_cast<double>(numerator) / denominator; }
  friend bool operator==(const FrameRate&, const FrameRate&) = default;
};

// The largest numerator or denominator a rate may have, and the largest rate in frames per second
// (a scene's fps is at most this too).
inline constexpr int max_frame_rate_term = 10'000'000;
inline constexpr double max_fps = 10'000;

// A scene's fps as a rational: whole rates exactly, NTSC rates (N·1000/1001, e.g. 23.976…) as
// such, anything else to a thousandth; in lowest terms. `fps` must be positive and finite.
FrameRate frame_rate_from_fps(double fps) noexcept;

// "24", "24000/1001" or a decimal ("12.5", taken as frame_rate_from_fps does). Throws InputError
// naming `text` unless the rate is positive, at most max_fps, with terms up to max_frame_rate_term.
FrameRate parse_frame_rate(const std::string& text);

// "24" for a whole rate, "24000/1001" otherwise: what PNG frames store as text.
std::string format_frame_rate(FrameRate rate);

// A recorded rate checked as parse_frame_rate checks it: its terms (reduced), or "N", "N/D" or a
// decimal; nothing when it is out of range or malformed (what image_input.h's read_frame_rate reads).
std::optional<FrameRate> checked_frame_rate(long long numerator, long long denominator) noexcept;
std::optional<FrameRate> frame_rate_from_text(const std::string& text) noexcept;

}  // namespace pace::image
