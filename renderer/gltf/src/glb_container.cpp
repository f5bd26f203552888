#include "glb_container.h"

#include <fmt/core.h>

namespace pace::gltf {
namespace {

constexpr std::uint32_t json_chunk = 0x4E4F534A;  // "JSON", little-endian
constexpr std::uint32_t bin_chunk = 0x004E4942;   // "BIN\0"
constexpr std::size_t header_bytes = 12;
constexpr std::size_t chunk_header_bytes = 8;

std::uint32_t little_endian_u32(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 | std::uint32_t(bytes[at + 2]) << 16 |
         std::uint32_t(bytes[at + 3]) << 24;
}

}  // namespace

bool is_glb(std::span<const std::uint8_t> bytes) noexcept {
  return bytes.size() >= 4 && bytes[0] == 'g' && bytes[1] == 'l' && bytes[2] == 'T' && bytes[3] == 'F';
}

GlbChunks split_glb(std::span<const std::uint8_t> bytes, const LoadContext& context) {
  if (bytes.size() < header_bytes + chunk_header_bytes) {
    context.fail("GLB header",
                 fmt::format("truncated: {} bytes, fewer than the 20 of a header and a chunk header", bytes.size()));
  }
  const std::uint32_t version = little_endian_u32(bytes, 4);
  if (version != 2) context.fail("GLB header", fmt::format("version {}; pace reads binary glTF version 2", version));
  const std::uint32_t length = little_endian_u32(bytes, 8);
  if (length != bytes.size()) {
    context.fail("GLB header",
                 fmt::format("{}: the header declares {} bytes but the file has {}",
                             length > bytes.size() ? "truncated" : "trailing bytes", length, bytes.size()));
  }
  const std::uint64_t json_length = little_endian_u32(bytes, 12);
  if (little_endian_u32(bytes, 16) != json_chunk) {
    context.fail("GLB chunk 0 (byte 12)", "expected the JSON chunk first");
  }
  const std::uint64_t json_end = header_bytes + chunk_header_bytes + json_length;
  if (json_length == 0 || json_end > bytes.size()) {
    context.fail("GLB chunk 0 (byte 12)", fmt::format("truncated: the JSON chunk declares {} bytes, {} are there",
                                                      json_length, bytes.size() - header_bytes - chunk_header_bytes));
  }
  GlbChunks chunks;
  chunks.json = bytes.subspan(header_bytes + chunk_header_bytes, json_length);
  if (json_end == bytes.size()) return chunks;

  // A BIN chunk: 8 bytes of header and a payload padded to 4 bytes.
  const std::string place = fmt::format("GLB chunk 1 (byte {})", json_end);
  if (json_end + chunk_header_bytes > bytes.size()) {
    context.fail(place, fmt::format("truncated: {} bytes after the JSON chunk, fewer than a chunk header",
                                    bytes.size() - json_end));
  }
  const std::uint64_t bin_length = little_endian_u32(bytes, json_end);
  if (little_endian_u32(bytes, json_end + 4) != bin_chunk) context.fail(place, "expected the BIN chunk");
  if (bin_length < 4 || bin_length % 4 != 0) {
    context.fail(place, fmt::format("the BIN chunk's length {} is not a positive multiple of 4", bin_length));
  }
  if (json_end + chunk_header_bytes + bin_length > bytes.size()) {
    context.fail(place, fmt::format("truncated: the BIN chunk declares {} bytes, {} are there", bin_length,
                                    bytes.size() - json_end - chunk_header_bytes));
  }
  chunks.bin = bytes.subspan(json_end + chunk_header_bytes, bin_length);
  return chunks;
}

}  // namespace pace::gltf
