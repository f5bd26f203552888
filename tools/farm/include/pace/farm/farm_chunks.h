#pragma once
// A frame list cut into chunks, one farm task each: the arithmetic on its own, pure.

#include <vector>

namespace pace::farm {

struct FarmChunk {
  int index = 0;            // 0, 1, 2, … in frame order: the array task that renders it
  std::vector<int> frames;  // ascending
};

// `frames` (ascending, distinct, any spacing: "1-48x2,60") in order, `size` frames to a chunk; the
// last chunk holds what is left (1 to `size` frames). Throws std::invalid_argument unless size >= 1.
std::vector<FarmChunk> split_into_chunks(const std::vector<int>& frames, int size);

// The indices of the chunks that hold any of `frames` (ascending, distinct), ascending.
std::vector<int> chunks_holding(const std::vector<FarmChunk>& chunks, const std::vector<int>& frames);

}  // namespace pace::farm
