#pragma once
// The PNG file layout (PNG specification, 3rd edition, 5.2-5.3): the signature, then chunks of a
// 4-byte big-endian length, a 4-byte type, the data and the CRC-32 of type and data. Written by
// png_encoding.cpp, checked by frame_file_check.cpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace pace::image {

inline constexpr std::array<unsigned char, 8> png_signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Appends a chunk's length (0 for now) and type; returns where its data starts. Then append the
// data and close it with end_png_chunk.
std::size_t begin_png_chunk(std::vector<unsigned char>& file, std::string_view type);

// Writes the length of the chunk whose data starts at `data_at` (its data being the rest of
// `file`) and appends its CRC-32. Throws std::length_error past PNG's 2^31 - 1 bytes a chunk.
void end_png_chunk(std::vector<unsigned char>& file, std::size_t data_at);

// A whole chunk.
void append_png_chunk(std::vector<unsigned char>& file, std::string_view type, const unsigned char* data,
                      std::size_t size);

// Appends `value` big-endian, as every PNG integer is.
void append_big_endian_32(std::vector<unsigned char>& bytes, std::uint32_t value);

}  // namespace pace::image
