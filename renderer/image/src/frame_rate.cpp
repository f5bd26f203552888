#include "pace/image/frame_rate.h"

#include <charconv>
#include <cmath>
#include <numeric>
#include <system_error>

#include <fmt/core.h>

#include "pace/base/input_error.h"

namespace pace::image {
namespace {

FrameRate reduced(long long numerator, long long denominator) noexcept {
  const long long divisor = std::gcd(numerator, denominator);
  return {static_cast<int>(numerator / divisor), static_cast<int>(denominator / divisor)};
}

}  // namespace

std::optional<FrameRate> checked_frame_rate(long long numerator, long long denominator) noexcept {
  if (numerator < 1 || denominator < 1 || numerator > max_frame_rate_term || denominator > max_frame_rate_term)
    return std::nullopt;
  const FrameRate rate = reduced(numerator, denominator);
  if (rate.fps() > max_fps) return std::nullopt;
  return rate;
}

namespace {

std::optional<long long> whole_number(std::string_view text) noexcept {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<FrameRate> frame_rate_from_text(const std::string& text) noexcept {
  const std::size_t slash = text.find('/');
  if (slash != std::string::npos) {
    const auto numerator = whole_number(std::string_view(text).substr(0, slash));
    const auto denominator = whole_number(std::string_view(text).substr(slash + 1));
    if (!numerator || !denominator) return std::nullopt;
    return checked_frame_rate(*numerator, *denominator);
  }
  if (const auto whole = whole_number(text)) return checked_frame_rate(*whole, 1);
  double fps = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), fps);
  if (error != std::errc{} || end != text.data() + text.size() || !(fps > 0) || fps > max_fps) return std::nullopt;
  const FrameRate rate = frame_rate_from_fps(fps);
  return checked_frame_rate(rate.numerator, rate.denominator);
}

FrameRate frame_rate_from_fps(double fps) noexcept {
  const double whole = std::round(fps);
  if (std::abs(fps - whole) < 1e-6) return reduced(static_cast<long long>(whole), 1);
  const double ntsc = std::round(fps * 1.001);
  if (std::abs(fps * 1001.0 - ntsc * 1000.0) < 1e-3) return reduced(static_cast<long long>(ntsc) * 1000, 1001);
  return reduced(std::llround(fps * 1000.0), 1000);
}

FrameRate parse_frame_rate(const std::string& text) {
  if (const auto rate = frame_rate_from_text(text)) return *rate;
  throw base::InputError(
      fmt::format("frame rate \"{}\": expected frames per second as N, N/D or a decimal, more than 0 "
                  "and at most {} (e.g. 24 or 24000/1001)",
                  text, max_fps));
}

std::string format_frame_rate(FrameRate rate) {
  return rate.denominator == 1 ? fmt::format("{}", rate.numerator)
                               : fmt::format("{}/{}", rate.numerator, rate.denominator);
}

}  // namespace pace::image
