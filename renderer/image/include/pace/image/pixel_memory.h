#pragma once
// Memory for pixel buffers (image.h's PixelBuffer). A frame-sized buffer is written whole every
// frame, so what costs is not the allocation but touching fresh pages: each 4 KiB page faulted in
// costs ~5 us here (a virtual machine), 3,600 of them for a 1280x720 RGBA float frame, ~18 ms, as
// much as tracing it. So buffers of a huge page (2 MiB) or more are huge-page aligned and advised
// as transparent huge pages (one fault per 2 MiB where the kernel grants them), and a few freed
// ones are kept mapped for the next frame instead of being returned to the kernel. Smaller buffers
// come from the ordinary heap, 64-byte aligned (a packet row of pixels is one cache line).

#include <cstddef>

namespace pace::image {

// At least `bytes` bytes, 64-byte aligned, uninitialised; throws std::bad_alloc.
[[nodiscard]] void* allocate_pixel_memory(std::size_t bytes);

// Returns memory from allocate_pixel_memory(bytes), with the same `bytes`.
void free_pixel_memory(void* memory, std::size_t bytes) noexcept;

}  // namespace pace::image
