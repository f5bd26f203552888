#pragma once
// The frames of a sequence on disk: a frame pattern (sequence_pattern.h) and either a frame list
// ("1-48x2,60") or every frame found. What `pace sheet`, `gif`, `movie`, `review --from` and
// `speed --from-frames` read; frames are listed first and read one at a time.

#include <string>
#include <vector>

namespace pace::image {

struct SequenceFrame {
  int frame = 0;
  std::string path;
};

// The frames of `pattern`: those of `frame_list` ("1-48x2,60") when not empty, else every frame
// found on disk. Throws base::InputError naming the pattern or the list when it is malformed,
// when no frame is found, or when a listed frame's file does not exist (naming it).
std::vector<SequenceFrame> list_sequence(const std::string& pattern, const std::string& frame_list);

}  // namespace pace::image
