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
// Both halves of the split in one pass, sixteen pairs of raw bytes at a time: for k in [1, pairs)
// (pairs a multiple of 16) the even bytes' differences evens_out[k] = raw[2k] - raw[2k - 2] + 128 and
// the odd bytes' odds_out[k] = raw[2k + 1] - raw[2k - 1] + 128. Lane 0 of the first block is left
// for the caller (its predecessor is not in its half).
void predict_pairs_sse2(const unsigned char* raw, std::size_t pairs, unsigned char* evens_out,
                        unsigned char* odds_out) noexcept {
  const __m128i low_bytes = _mm_set1_epi16(0x00ff);
  const __m128i bias = _mm_set1_epi8(static_cast<char>(-128));
  __m128i last_evens = _mm_setzero_si128();
  __m128i last_odds = _mm_setzero_si128();
  for (std::size_t k = 0; k < pairs; k += 16) {
    const __m128i low = _mm_loadu_si128(reinterpret_cast<const __m128i*>(raw + 2 * k));
    const __m128i high = _mm_loadu_si128(reinterpret_cast<const __m128i*>(raw + 2 * k + 16));
    const __m128i evens = _mm_packus_epi16(_mm_and_si128(low, low_bytes), _mm_and_si128(high, low_bytes));
    const __m128i odds = _mm_packus_epi16(_mm_srli_epi16(low, 8), _mm_srli_epi16(high, 8));
    // Each byte's predecessor in its half: this block shifted up one lane, the last block's top lane first.
    const __m128i evens_before = _mm_or_si128(_mm_slli_si128(evens, 1), _mm_srli_si128(last_evens, 15));
    const __m128i odds_before = _mm_or_si128(_mm_slli_si128(odds, 1), _mm_srli_si128(last_odds, 15));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(evens_out + k), _mm_add_epi8(_mm_sub_epi8(evens, evens_before), bias));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(odds_out + k), _mm_add_epi8(_mm_sub_epi8(odds, odds_before), bias));
    last_evens = evens;
    last_odds = odds;
  }
}
#endif

}  // namespace

void exr_zip_predict(const unsigned char* raw, std::size_t size, unsigned char* predicted) noexcept {
#if defined(__SSE2__)
  const std::size_t evens = (size + 1) / 2;
  const std::size_t vector_pairs = size / 2 / 16 * 16;
  if (vector_pairs > 0) {
    predict_pairs_sse2(raw, vector_pairs, predicted, predicted + evens);
    predict_scalar(raw, size, 0, 1, predicted);
    predict_scalar(raw, size, vector_pairs, evens, predicted);  // with an odd size's unpaired last even byte
    predict_scalar(raw, size, evens, evens + 1, predicted);     // the first odd byte follows the last even one
    predict_scalar(raw, size, evens + vector_pairs, size, predicted);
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
