#include "pace/farm/farm_chunks.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pace::farm {

std::vector<FarmChunk> split_into_chunks(const std::vector<int>& frames, int size) {
  if (size < 1) throw std::invalid_argument("chunk size " + std::to_string(size) + ": expected at least 1 frame");
  std::vector<FarmChunk> chunks;
  const auto chunk = static_cast<std::size_t>(size);
  for (std::size_t first = 0; first < frames.size(); first += chunk) {
    const std::size_t end = std::min(frames.size(), first + chunk);
    chunks.push_back({static_cast<int>(chunks.size()), std::vector<int>(frames.begin() + static_cast<long>(first),
                                                                        frames.begin() + static_cast<long>(end))});
  }
  return chunks;
}

std::vector<int> chunks_holding(const std::vector<FarmChunk>& chunks, const std::vector<int>& frames) {
  std::vector<int> indices;
  for (const FarmChunk& chunk : chunks) {
    const bool holds = std::any_of(chunk.frames.begin(), chunk.frames.end(),
                                   [&](int frame) { return std::binary_search(frames.begin(), frames.end(), frame); });
    if (holds) indices.push_back(chunk.index);
  }
  return indices;
}

}  // namespace pace::farm
