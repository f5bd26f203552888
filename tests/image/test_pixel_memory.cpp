// Pixel memory (pace/image/pixel_memory.h): every buffer 64-byte aligned, so that a 4-pixel packet
// row of RGBA floats (64 bytes at a multiple of 4 pixels) is one cache line; every byte usable;
// and a frame-sized buffer freed and asked for again is the same memory, not fresh pages.
#include <cstdint>
#include <cstring>

#include <catch2/catch.hpp>

#include "pace/image/image.h"
#include "pace/image/pixel_memory.h"

using namespace pace::image;

namespace {

std::uintptr_t pointer_address(const void* memory) { return reinterpret_cast<std::uintptr_t>(memory); }

}  // namespace

TEST_CASE("pixel memory is 64-byte aligned and usable to its last byte, small and frame-sized", "[pixel_memory]") {
  const std::size_t frame = 4 * sizeof(float) * 1280 * 720;  // 14,745,600 bytes
  for (const std::size_t bytes : {std::size_t{1}, std::size_t{100}, (std::size_t{2} << 20) - 1, std::size_t{2} << 20,
                                  (std::size_t{2} << 20) + 1, frame}) {
    INFO(bytes << " bytes");
    auto* memory = static_cast<unsigned char*>(allocate_pixel_memory(bytes));
    REQUIRE(memory != nullptr);
    CHECK(pointer_address(memory) % 64 == 0);
    std::memset(memory, 0xA5, bytes);
    CHECK(memory[0] == 0xA5);
    CHECK(memory[bytes - 1] == 0xA5);
    free_pixel_memory(memory, bytes);
  }
}

TEST_CASE("a frame's pixel buffer is aligned for its packet rows", "[pixel_memory]") {
  const Image image = make_image_for_overwrite(1280, 720);
  CHECK(pointer_address(image.rgba.data()) % 64 == 0);
  CHECK(image.rgba.size() == 4u * 1280u * 720u);
}

#if !defined(__SANITIZE_ADDRESS__)  // under AddressSanitizer every buffer is the heap's
TEST_CASE("a frame-sized buffer freed and asked for again is the same memory", "[pixel_memory]") {
  const std::size_t frame = 4 * sizeof(float) * 1280 * 720;
  void* first = allocate_pixel_memory(frame);
  CHECK(pointer_address(first) % (std::size_t{2} << 20) == 0);  // huge-page aligned
  free_pixel_memory(first, frame);
  void* second = allocate_pixel_memory(frame);
  CHECK(second == first);
  free_pixel_memory(second, frame);
}
#endif
