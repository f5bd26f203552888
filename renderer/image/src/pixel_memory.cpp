#include "pace/image/pixel_memory.h"

#include <sys/mman.h>

#include <cstdint>
#include <mutex>
#include <new>
#include <vector>

namespace pace::image {
namespace {

constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;  // x86-64's transparent huge page
constexpr std::size_t cache_line_bytes = 64;
// Freed huge-page blocks kept for reuse: the frames a sequence has in flight (one tracing, two
// queued, one being written: sequence/frame_writer.h) plus a pass plane.
constexpr std::size_t kept_blocks = 5;
// And at most this much memory kept (so 5 blocks of 1280x720 RGBA floats, fewer larger ones): a
// long-lived process (pace serve) holds no more than this after a render.
constexpr std::size_t kept_bytes_limit = std::size_t{128} << 20;

std::size_t round_up(std::size_t bytes, std::size_t to) noexcept { return (bytes + to - 1) / to * to; }

struct Block {
  void* memory;
  std::size_t bytes;  // a multiple of huge_page_bytes
};

// Freed blocks, newest last.
struct KeptBlocks {
  std::mutex mutex;
  std::vector<Block> blocks;

  void* take(std::size_t bytes) noexcept {
    const std::lock_guard lock(mutex);
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) {
      if (it->bytes != bytes) continue;
      void* memory = it->memory;
      blocks.erase(std::next(it).base());
      return memory;
    }
    return nullptr;
  }

  // False when full: the caller unmaps the block.
  bool keep(Block block) noexcept {
    const std::lock_guard lock(mutex);
    std::size_t kept_bytes = block.bytes;
    for (const Block& kept_block : blocks) kept_bytes += kept_block.bytes;
    if (blocks.size() >= kept_blocks || kept_bytes > kept_bytes_limit) return false;
    try {
      blocks.push_back(block);
    } catch (const std::bad_alloc&) {
      return false;
    }
    return true;
  }
};

KeptBlocks& kept() {
  static auto* const blocks = new KeptBlocks;  // never destroyed: static images may be freed after it would be
  return *blocks;
}

// `bytes` (a multiple of huge_page_bytes) of fresh anonymous memory, huge-page aligned.
void* map_huge_aligned(std::size_t bytes) {
  const std::size_t mapped = bytes + huge_page_bytes;
  void* start = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (start == MAP_FAILED) throw std::bad_alloc();
  const auto address = reinterpret_cast<std::uintptr_t>(start);
  const std::uintptr_t aligned = round_up(address, huge_page_bytes);
  if (aligned > address) munmap(start, aligned - address);
  const std::uintptr_t end = aligned + bytes;
  if (address + mapped > end) munmap(reinterpret_cast<void*>(end), address + mapped - end);
  void* memory = reinterpret_cast<void*>(aligned);
  madvise(memory, bytes, MADV_HUGEPAGE);  // advice: without transparent huge pages, 4 KiB pages
  return memory;
}

// Under AddressSanitizer every buffer comes from the heap, where it checks the bounds of accesses.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool heap_only = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool heap_only = true;
#else
constexpr bool heap_only = false;
#endif
#else
constexpr bool heap_only = false;
#endif

bool from_heap(std::size_t bytes) noexcept { return heap_only || bytes < huge_page_bytes; }

}  // namespace

void* allocate_pixel_memory(std::size_t bytes) {
  if (from_heap(bytes)) return ::operator new (bytes, std::align_val_t{cache_line_bytes});
  const std::size_t rounded = round_up(bytes, huge_page_bytes);
  if (void* memory = kept().take(rounded)) return memory;
  return map_huge_aligned(rounded);
}

void free_pixel_memory(void* memory, std::size_t bytes) noexcept {
  if (memory == nullptr) return;
  if (from_heap(bytes)) {
    ::operator delete (memory, std::align_val_t{cache_line_bytes});
    return;
  }
  const std::size_t rounded = round_up(bytes, huge_page_bytes);
  if (!kept().keep({memory, rounded})) munmap(memory, rounded);
}

}  // namespace pace::image
