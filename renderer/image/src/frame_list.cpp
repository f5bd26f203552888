#include "pace/image/frame_list.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

#include "pace/base/input_error.h"

namespace pace::image {
namespace {

// Safety valve: "1-2000000000" would otherwise allocate gigabytes.
constexpr long long max_frames_in_list = 10'000'000;

std::string_view trimmed(std::string_view text) noexcept {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

// Reads an optionally negative integer at the front of `text`, advancing it.
std::optional<int> take_int(std::string_view& text) noexcept {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end == text.data()) return std::nullopt;
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return value;
}

[[noreturn]] void fail(const std::string& spec, std::string_view item, std::string_view why) {
  throw base::InputError(fmt::format("frame list \"{}\": item \"{}\": {}", spec, item, why));
}

void append_item(const std::string& spec, std::string_view item, std::vector<int>& frames) {
  if (item.empty()) fail(spec, item, "empty item (expected N, A-B or A-BxS)");
  std::string_view rest = item;
  const std::optional<int> first = take_int(rest);
  if (!first) fail(spec, item, "expected a frame number");
  int last = *first;
  int step = 1;
  if (!rest.empty() && rest.front() == '-') {
    rest.remove_prefix(1);
    const std::optional<int> end = take_int(rest);
    if (!end) fail(spec, item, "expected a frame number after '-'");
    last = *end;
    if (!rest.empty() && (rest.front() == 'x' || rest.front() == 'X')) {
      rest.remove_prefix(1);
      const std::optional<int> by = take_int(rest);
      if (!by) fail(spec, item, "expected a step after 'x'");
      step = *by;
    }
  }
  if (!rest.empty()) fail(spec, item, fmt::format("unexpected \"{}\"", rest));
  if (last < *first) fail(spec, item, "reversed range (start after end)");
  if (step < 1) fail(spec, item, "step must be at least 1");
  const long long count = (static_cast<long long>(last) - *first) / step + 1;
  if (count + static_cast<long long>(frames.size()) > max_frames_in_list) {
    fail(spec, item, fmt::format("more than {} frames", max_frames_in_list));
  }
  for (long long frame = *first; frame <= last; frame += step) frames.push_back(static_cast<int>(frame));
}

}  // namespace

std::vector<int> parse_frame_list(const std::string& spec) {
  if (trimmed(spec).empty()) throw base::InputError("frame list is empty");
  std::vector<int> frames;
  std::string_view remaining = spec;
  while (true) {
    const std::size_t comma = remaining.find(',');
    append_item(spec, trimmed(remaining.substr(0, comma)), frames);
    if (comma == std::string_view::npos) break;
    remaining.remove_prefix(comma + 1);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::string format_frame_list(const std::vector<int>& frames) {
  std::string list;
  std::size_t i = 0;
  while (i < frames.size()) {
    // The longest run from frames[i] with one step; a step in 64 bits, as frames may span all ints.
    std::size_t end = i + 1;
    const long long step = end < frames.size() ? static_cast<long long>(frames[end]) - frames[i] : 0;
    while (end < frames.size() && static_cast<long long>(frames[end]) - frames[end - 1] == step) ++end;
    const std::size_t length = end - i;
    if (!list.empty()) list += ',';
    if (length >= 2 && step == 1) {
      list += fmt::format("{}-{}", frames[i], frames[end - 1]);
    } else if (length >= 3) {
      list += fmt::format("{}-{}x{}", frames[i], frames[end - 1], step);
    } else {
      list += fmt::format("{}", frames[i]);
      end = i + 1;
    }
    i = end;
  }
  return list;
}

}  // namespace pace::image
