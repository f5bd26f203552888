#include "exr_zip.h"

#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace::image {

namespace {

// The split bytes' differences: out[i] = split[i] - split[i - 1] + 128 for i >= 1, where split is
// the even bytes of raw then the odd ones; out[0] = split[0]. Scalar, any range [begin, end).
void predict_scalar(const unsigned char* raw, std::size_t size, std::size_t begin, std::size_t end,
                    unsigned char* out) noexcept {
  const std::size_t evens = (size + 1) / 2;
  const auto split = [&](std::size_t i) noexcept { return i < evens ? raw[2 * i] : raw[2 * (i - evens) + 1]; };
  for (std::size_t i = begin; i < end; ++i)
    out[i] = i == 0 ? raw[0] : static_cast<unsigned char>(split(i) - split(i - 1) + 128u);
}

#if defined(__SSE2__)
// One half of the split (the even bytes of raw from `first`, or the odd ones), its differences
// sixteen at a time: split[i] for i in [1, count) from raw[2 i + first] and the byte before it.
void predict_half_sse2(const unsigned char* raw, std::size_t size, std::size_t first, std::size_t count,
                       unsigned char* out) noexcept {
  const __m128i low_bytes = _mm_set1_epi16(0x00ff);
  const __m128i bias = _mm_set1_epi8(static_cast<char>(-128));
  std::size_t i = 1;
  for (; i + 16 <= count && 2 * i + first + 32 <= size; i += 16) {  // the loads end inside raw
    // split[i - 1 .. i + 15) and split[i .. i + 16): the same 32 raw bytes, shifted by one pair.
    const unsigned char* at = raw + 2 * i + first;
    const __m128i now0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(at));
    const __m128i now1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(at + 16));
    const __m128i before0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(at - 2));
    const __m128i before1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(at + 14));
    const __m128i now = _mm_packus_epi16(_mm_and_si128(now0, low_bytes), _mm_and_si128(now1, low_bytes));
    const __m128i before = _mm_packus_epi16(_mm_and_si128(before0, low_bytes), _mm_and_si128(before1, low_bytes));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_add_epi8(_mm_sub_epi8(now, before), bias));
  }
  for (; i < count; ++i) out[i] = static_cast<unsigned char>(raw[2 * i + first] - raw[2 * i + first - 2] + 128u);
}
#endif

}  // namespace

void exr_zip_predict(const unsigned char* raw, std::size_t size, unsigned char* predicted) noexcept {
#if defined(__SSE2__)
  const std::size_t evens = (size + 1) / 2;
  const std::size_t odds = size / 2;
  if (size >= 64) {
    predict_half_sse2(raw, size, 0, evens - (size % 2), predicted);  // the last even byte of an odd size: below
    predict_half_sse2(raw, size, 1, odds, predicted + evens);
    predict_scalar(raw, size, 0, 1, predicted);
    if (size % 2 != 0) predict_scalar(raw, size, evens - 1, evens, predicted);
    predict_scalar(raw, size, evens, evens + 1, predicted);  // the first odd byte follows the last even one
    return;
  }
#endif
  predict_scalar(raw, size, 0, size, predicted);
}

ExrZipCompressor::ExrZipCompressor(int level) : deflate_(level) {}

std::size_t ExrZipCompressor::compress(const unsigned char* raw, std::size_t size, unsigned char* out) {
  if (size == 0) return 0;
  if (predicted_.size() < size) predicted_.resize(size);
  exr_zip_predict(raw, size, predicted_.data());
  // 0 when the stream does not fit: room for one byte less than raw = "smaller".
  return deflate_.compress(predicted_.data(), size, out, size - 1);
}

}  // namespace pace::image
