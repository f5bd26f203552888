#include "json_locations.h"

#include <vector>

#include "pace/base/json_text.h"

namespace pace::scene {

std::string escape_pointer_token(std::string_view key) {
  std::string token;
  token.reserve(key.size());
  for (char c : key) {
    if (c == '~')
      token += "~0";
    else if (c == '/')
      token += "~1";
    else
      token += c;
  }
  return token;
}

SourceLocation JsonLocations::at_offset(std::string_view text, std::size_t offset) noexcept {
  const base::TextPlace place = base::place_in_text(text, offset);
  return {place.line, place.column};
}

namespace {

// One open container during the scan.
struct Frame {
  std::string pointer;  // of the container itself
  bool is_object = false;
  std::size_t next_index = 0;  // arrays: index of the next element
  std::string pending_key;     // objects: key whose value comes next
};

}  // namespace

JsonLocations::JsonLocations(std::string_view text) {
  std::vector<Frame> stack;
  SourceLocation here{1, 1};
  auto advance = [&](char c) {
    if (c == '\n') {
      ++here.line;
      here.column = 1;
    } else {
      ++here.column;
    }
  };
  // The pointer of a value that starts now, inside the innermost container.
  auto value_pointer = [&]() -> std::string {
    if (stack.empty()) return "";
    Frame& top = stack.back();
    if (top.is_object) return top.pointer + "/" + escape_pointer_token(top.pending_key);
    return top.pointer + "/" + std::to_string(top.next_index++);
  };

  bool expecting_key = false;  // inside an object, after '{' or ','
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ':') {
      advance(c);
      continue;
    }
    if (c == ',') {
      expecting_key = !stack.empty() && stack.back().is_object;
      advance(c);
      continue;
    }
    if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
      expecting_key = false;
      advance(c);
      continue;
    }
    if (c == '"') {
      // A string: a key, or a value.
      const SourceLocation start = here;
      std::string decoded;
      advance(c);
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) {
          advance(text[i]);
          ++i;
        }
        decoded += text[i];
        advance(text[i]);
      }
      if (i < text.size()) advance(text[i]);
      if (expecting_key) {
        stack.back().pending_key = decoded;  // escapes other than \" \\ are rare in keys; good enough
        expecting_key = false;
      } else {
        starts_.emplace(value_pointer(), start);
      }
      continue;
    }
    // A value that is not a string: object, array, number, true, false, null.
    const std::string pointer = value_pointer();
    starts_.emplace(pointer, here);
    if (c == '{' || c == '[') {
      stack.push_back(Frame{pointer, c == '{', 0, {}});
      expecting_key = (c == '{');
      advance(c);
      continue;
    }
    // A scalar: skip to its end.
    while (i < text.size()) {
      const char d = text[i];
      if (d == ',' || d == '}' || d == ']' || d == ' ' || d == '\n' || d == '\t' || d == '\r') break;
      advance(d);
      ++i;
    }
    --i;
  }
}

SourceLocation JsonLocations::find(const std::string& pointer) const {
  const auto it = starts_.find(pointer);
  return it == starts_.end() ? SourceLocation{} : it->second;
}

}  // namespace pace::scene
