#include "compare_frame_list.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

namespace pace::cli {
namespace {

[[noreturn]] void throw_bad_item(std::string_view item, std::string_view reason) {
  throw std::invalid_argument(fmt::format("frame list item \"{}\": {}", item, reason));
}

// Reads an optionally negative integer at the start of `text`, advancing past it.
int read_integer(std::string_view& text, std::string_view item) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) throw_bad_item(item, "number out of range");
  if (error != std::errc{}) throw_bad_item(item, "expected a frame number");
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return value;
}

// Most frames one item may expand to: guards against "0-2000000000" exhausting memory.
constexpr long long max_frames_per_item = 10'000'000;

void append_item(std::string_view item, std::vector<int>& frames) {
  std::string_view rest = item;
  const int first = read_integer(rest, item);
  if (rest.empty()) {
    frames.push_back(first);
    return;
  }
  if (rest.front() != '-') throw_bad_item(item, "expected '-' between range ends");
  rest.remove_prefix(1);
  const int last = read_integer(rest, item);
  int step = 1;
  if (!rest.empty()) {
    if (rest.front() != 'x') throw_bad_item(item, "expected 'x' before the step");
    rest.remove_prefix(1);
    step = read_integer(rest, item);
    if (!rest.empty()) throw_bad_item(item, "unexpected characters after the step");
    if (step <= 0) throw_bad_item(item, "step must be positive");
  }
  if (last < first) throw_bad_item(item, "range ends before it starts");
  const long long count = (static_cast<long long>(last) - first) / step + 1;
  if (count > max_frames_per_item) throw_bad_item(item, "range has too many frames");
  for (long long frame = first; frame <= last; frame += step) frames.push_back(static_cast<int>(frame));
}

}  // namespace

std::vector<int> parse_frame_list(std::string_view list) {
  std::vector<int> frames;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    std::string_view item = list.substr(begin, comma - begin);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.empty()) throw std::invalid_argument(fmt::format("frame list \"{}\" has an empty item", list));
    append_item(item, frames);
    begin = comma + 1;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace pace::cli
