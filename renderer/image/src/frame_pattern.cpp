#include "pace/image/frame_pattern.h"

#include <cctype>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/input_error.h"

namespace pace::image {
namespace {

// A '#' alone means the customary four digits; a run of n means n digits.
constexpr int lone_hash_digits = 4;

// A printf conversion "%d" or "%0Nd" starting at pattern[at] == '%'.
struct PrintfConversion {
  std::size_t length = 0;  // characters consumed, including '%' and 'd'
  int width = 0;           // zero-padding width, 0 = none
  bool is_literal_percent = false;
};

PrintfConversion parse_printf(const std::string& pattern, std::size_t at) {
  std::size_t cursor = at + 1;
  if (cursor < pattern.size() && pattern[cursor] == '%') return {2, 0, true};
  int width = 0;
  bool zero_padded = false;
  if (cursor < pattern.size() && pattern[cursor] == '0') {
    zero_padded = true;
    ++cursor;
  }
  while (cursor < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[cursor])) && width < 100) {
    width = width * 10 + (pattern[cursor] - '0');
    ++cursor;
  }
  const bool well_formed =
      cursor < pattern.size() && pattern[cursor] == 'd' && (zero_padded ? width > 0 : width == 0) && width <= 32;
  if (!well_formed) {
    const std::size_t shown_end = std::min(pattern.size(), cursor + 1);
    throw base::InputError(
        fmt::format("frame pattern \"{}\": unsupported '%' sequence \"{}\" at position {} (use %d, %0Nd or %%)",
                    pattern, pattern.substr(at, shown_end - at), at));
  }
  return {cursor + 1 - at, width, false};
}

std::size_t run_length(const std::string& pattern, std::size_t at) {
  std::size_t end = at;
  while (end < pattern.size() && pattern[end] == pattern[at]) ++end;
  return end - at;
}

std::string padded(int frame, int width) { return fmt::format("{:0{}d}", frame, width); }

}  // namespace

std::string expand_frame_pattern(const std::string& pattern, int frame) {
  std::string out;
  out.reserve(pattern.size() + 8);
  std::size_t at = 0;
  while (at < pattern.size()) {
    const char c = pattern[at];
    if (c == '#' || c == '@') {
      const std::size_t run = run_length(pattern, at);
      const int digits = (c == '#' && run == 1) ? lone_hash_digits : static_cast<int>(run);
      out += padded(frame, digits);
      at += run;
    } else if (c == '%') {
      const PrintfConversion conversion = parse_printf(pattern, at);
      out += conversion.is_literal_percent ? std::string("%") : padded(frame, conversion.width);
      at += conversion.length;
    } else {
      out += c;
      ++at;
    }
  }
  return out;
}

bool has_frame_placeholder(const std::string& pattern) {
  bool found = false;
  std::size_t at = 0;
  while (at < pattern.size()) {
    const char c = pattern[at];
    if (c == '#' || c == '@') {
      found = true;
      ++at;
    } else if (c == '%') {
      const PrintfConversion conversion = parse_printf(pattern, at);  // validates every sequence
      found = found || !conversion.is_literal_percent;
      at += conversion.length;
    } else {
      ++at;
    }
  }
  return found;
}

}  // namespace pace::image
