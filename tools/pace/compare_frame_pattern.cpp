#include "compare_frame_pattern.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

namespace pace::cli {
namespace {

struct FrameToken {
  std::size_t position = 0;  // index of the token's first character
  std::size_t length = 0;    // characters the token occupies
  int pad_width = 0;         // digits the frame is zero-padded to
};

// The token starting at `at`, if one does.
std::optional<FrameToken> token_at(std::string_view text, std::size_t at) noexcept {
  const char c = text[at];
  if (c == '#' || c == '@') {
    std::size_t end = at;
    while (end < text.size() && text[end] == c) ++end;
    const int run = static_cast<int>(end - at);
    const int width = (c == '#' && run == 1) ? 4 : run;
    return FrameToken{at, end - at, width};
  }
  if (c == '%') {
    // "%d" or "%0Nd"; "%5d" pads with spaces in printf, which no renderer writes, so it is text.
    std::size_t end = at + 1;
    int width = 0;
    if (end < text.size() && text[end] == '0') {
      ++end;
      const std::size_t digits_begin = end;
      while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
      if (end == digits_begin) return std::nullopt;
      std::from_chars(text.data() + digits_begin, text.data() + end, width);
    }
    if (end < text.size() && text[end] == 'd') return FrameToken{at, end + 1 - at, width};
  }
  return std::nullopt;
}

std::vector<FrameToken> find_tokens(std::string_view text) noexcept {
  std::vector<FrameToken> tokens;
  for (std::size_t i = 0; i < text.size();) {
    if (const auto token = token_at(text, i)) {
      tokens.push_back(*token);
      i += token->length;
    } else {
      ++i;
    }
  }
  return tokens;
}

std::string padded_frame(int frame, int pad_width) {
  if (pad_width <= 1) return fmt::format("{}", frame);
  return fmt::format("{:0{}d}", frame, pad_width);
}

// "-12" or "0042" as an int; nullopt for anything else (or too many digits for an int).
std::optional<int> parse_frame_digits(std::string_view digits) noexcept {
  const std::size_t sign = (!digits.empty() && digits.front() == '-') ? 1 : 0;
  if (digits.size() == sign || digits.size() - sign > 9) return std::nullopt;
  for (std::size_t i = sign; i < digits.size(); ++i)
    if (digits[i] < '0' || digits[i] > '9') return std::nullopt;
  int frame = 0;
  std::from_chars(digits.data() + sign, digits.data() + digits.size(), frame);
  return sign ? -frame : frame;
}

}  // namespace

FramePattern::FramePattern(std::string pattern) : pattern_(std::move(pattern)) {
  const auto tokens = find_tokens(pattern_);
  if (tokens.empty())
    throw std::invalid_argument(fmt::format(
        "frame pattern \"{}\" has no frame token ('#', '@' or %0Nd)", pattern_));
  if (tokens.size() > 1)
    throw std::invalid_argument(fmt::format(
        "frame pattern \"{}\" has {} frame tokens; it must have exactly one", pattern_,
        tokens.size()));
  const FrameToken& token = tokens.front();
  prefix_ = pattern_.substr(0, token.position);
  suffix_ = pattern_.substr(token.position + token.length);
  pad_width_ = token.pad_width;
  if (suffix_.find('/') != std::string::npos)
    throw std::invalid_argument(fmt::format(
        "frame pattern \"{}\": the frame token must be in the file name, not a directory",
        pattern_));
}

bool FramePattern::has_frame_token(std::string_view text) noexcept {
  return !find_tokens(text).empty();
}

std::string FramePattern::path_for(int frame) const {
  return prefix_ + padded_frame(frame, pad_width_) + suffix_;
}

std::vector<int> FramePattern::frames_on_disk() const {
  namespace fs = std::filesystem;
  const std::size_t slash = prefix_.rfind('/');
  const fs::path directory = slash == std::string::npos ? fs::path(".")
                             : slash == 0               ? fs::path("/")
                                                        : fs::path(prefix_.substr(0, slash));
  const std::string name_prefix =
      slash == std::string::npos ? prefix_ : prefix_.substr(slash + 1);

  std::vector<int> frames;
  std::error_code error;
  fs::directory_iterator entries(directory, error);
  if (error) return frames;
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= name_prefix.size() + suffix_.size()) continue;
    if (name.compare(0, name_prefix.size(), name_prefix) != 0) continue;
    if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) continue;
    const std::string_view digits = std::string_view(name).substr(
        name_prefix.size(), name.size() - name_prefix.size() - suffix_.size());
    const auto frame = parse_frame_digits(digits);
    if (!frame || padded_frame(*frame, pad_width_) != digits) continue;
    if (!entry.is_regular_file(error)) continue;
    frames.push_back(*frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace pace::cli
