#include "exr_zip.h"

#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace::image {

namespace {

// One segment of raw (starting at an even position of the chunk) into its places in both halves of
// the split: for each pair k, evens_out[k] = segment[2k] - its predecessor + 128 and odds_out[k] =
// segment[2k + 1] - its predecessor + 128, where pair 0's predecessors are `before_even` and
// `before_odd` (the previous segment's last pair); an odd length's unpaired last byte goes to
// evens_out[pairs]. Scalar, pairs [begin, end) only.
void predict_pairs_scalar(const unsigned char* segment, std::size_t bytes, std::size_t begin, std::size_t end,
                          unsigned char before_even, unsigned char before_odd, unsigned char* evens_out,
                          unsigned char* odds_out) noexcept {
  for (std::size_t k = begin; k < end; ++k) {
    const unsigned char even_before = k == 0 ? before_even : segment[2 * k - 2];
    evens_out[k] = static_cast<unsigned char>(segment[2 * k] - even_before + 128u);
    if (2 * k + 1 < bytes) {
      const unsigned char odd_before = k == 0 ? before_odd : segment[2 * k - 1];
      odds_out[k] = static_cast<unsigned char>(segment[2 * k + 1] - odd_before + 128u);
    }
  }
}

#if defined(__SSE2__)
// Both halves of the split in one pass, sixteen pairs of raw bytes at a time: for k in [0, pairs)
// (pairs a multiple of 16) evens_out[k] = raw[2k] - raw[2k - 2] + 128 and odds_out[k] = raw[2k + 1]
// - raw[2k - 1] + 128, where raw[-2] = before_even and raw[-1] = before_odd.
void predict_pairs_sse2(const unsigned char* raw, std::size_t pairs, unsigned char before_even,
                        unsigned char before_odd, unsigned char* evens_out, unsigned char* odds_out) noexcept {
  const __m128i low_bytes = _mm_set1_epi16(0x00ff);
  const __m128i bias = _mm_set1_epi8(static_cast<char>(-128));
  // Only the top lane of the "block before" counts: the previous segment's last byte of each half.
  __m128i last_evens = _mm_insert_epi16(_mm_setzero_si128(), before_even << 8, 7);
  __m128i last_odds = _mm_insert_epi16(_mm_setzero_si128(), before_odd << 8, 7);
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

#if defined(__x86_64__)
// predict_pairs_sse2's work 32 pairs at a time (pairs a multiple of 32), on CPUs with AVX2: the
// predictor is most of a Cryptomatte chunk's packing time. packus works within each 128-bit lane,
// so each result is put back in order by a 64-bit permute.
__attribute__((target("avx2"))) void predict_pairs_avx2(const unsigned char* raw, std::size_t pairs,
                                                        unsigned char before_even, unsigned char before_odd,
                                                        unsigned char* evens_out, unsigned char* odds_out) noexcept {
  const __m256i low_bytes = _mm256_set1_epi16(0x00ff);
  const __m256i bias = _mm256_set1_epi8(static_cast<char>(-128));
  __m256i last_evens = _mm256_insert_epi8(_mm256_setzero_si256(), static_cast<char>(before_even), 31);
  __m256i last_odds = _mm256_insert_epi8(_mm256_setzero_si256(), static_cast<char>(before_odd), 31);
  for (std::size_t k = 0; k < pairs; k += 32) {
    const __m256i low = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(raw + 2 * k));
    const __m256i high = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(raw + 2 * k + 32));
    const __m256i evens = _mm256_permute4x64_epi64(
        _mm256_packus_epi16(_mm256_and_si256(low, low_bytes), _mm256_and_si256(high, low_bytes)), 0xd8);
    const __m256i odds =
        _mm256_permute4x64_epi64(_mm256_packus_epi16(_mm256_srli_epi16(low, 8), _mm256_srli_epi16(high, 8)), 0xd8);
    // Each byte's predecessor: the 32 bytes before it, from [last block's high lane, this block's low lane].
    const __m256i evens_before = _mm256_alignr_epi8(evens, _mm256_permute2x128_si256(last_evens, evens, 0x21), 15);
    const __m256i odds_before = _mm256_alignr_epi8(odds, _mm256_permute2x128_si256(last_odds, odds, 0x21), 15);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(evens_out + k),
                        _mm256_add_epi8(_mm256_sub_epi8(evens, evens_before), bias));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(odds_out + k),
                        _mm256_add_epi8(_mm256_sub_epi8(odds, odds_before), bias));
    last_evens = evens;
    last_odds = odds;
  }
}

bool use_avx2() noexcept {
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  return has_avx2;
}
#endif

void predict_segment(const unsigned char* segment, std::size_t bytes, unsigned char before_even,
                     unsigned char before_odd, unsigned char* evens_out, unsigned char* odds_out) noexcept {
  const std::size_t pairs = bytes / 2;
  std::size_t vector_pairs = 0;
#if defined(__x86_64__)
  if (use_avx2()) {
    vector_pairs = pairs / 32 * 32;
    if (vector_pairs > 0) predict_pairs_avx2(segment, vector_pairs, before_even, before_odd, evens_out, odds_out);
  }
#endif
#if defined(__SSE2__)
  const std::size_t sse2_pairs = (pairs - vector_pairs) / 16 * 16;
  if (sse2_pairs > 0) {
    const unsigned char* rest = segment + 2 * vector_pairs;
    predict_pairs_sse2(rest, sse2_pairs, vector_pairs == 0 ? before_even : rest[-2],
                       vector_pairs == 0 ? before_odd : rest[-1], evens_out + vector_pairs, odds_out + vector_pairs);
    vector_pairs += sse2_pairs;
  }
#endif
  predict_pairs_scalar(segment, bytes, vector_pairs, (bytes + 1) / 2, before_even, before_odd, evens_out, odds_out);
}

// The two bytes whose predecessor is not the pair before, once the segments were predicted with a
// zero "pair before" the chunk: predicted[0] is raw[0] itself, and the first odd byte's predecessor
// is the last even byte of the chunk.
void fix_boundary_bytes(unsigned char* predicted, std::size_t size, unsigned char last_even) noexcept {
  if (size == 0) return;
  predicted[0] = static_cast<unsigned char>(predicted[0] - 128u);
  if (size >= 2) predicted[(size + 1) / 2] = static_cast<unsigned char>(predicted[(size + 1) / 2] - last_even);
}

}  // namespace

ExrZipCompressor::ExrZipCompressor(int level) : deflate_(level) {}

void ExrZipCompressor::begin(std::size_t size) {
  if (predicted_.size() < size) predicted_.resize(size);
  size_ = size;
  added_ = 0;
  last_pair_[0] = last_pair_[1] = 0;
}

void ExrZipCompressor::add(const unsigned char* segment, std::size_t bytes) noexcept {
  if (bytes == 0) return;
  const std::size_t pair = added_ / 2;
  predict_segment(segment, bytes, last_pair_[0], last_pair_[1], predicted_.data() + pair,
                  predicted_.data() + (size_ + 1) / 2 + pair);
  added_ += bytes;
  if (bytes % 2 == 1) {
    last_pair_[0] = segment[bytes - 1];  // the chunk's unpaired last byte: its last even one
  } else {
    last_pair_[0] = segment[bytes - 2];
    last_pair_[1] = segment[bytes - 1];
  }
}

std::size_t ExrZipCompressor::finish(unsigned char* out) {
  if (size_ == 0) return 0;
  fix_boundary_bytes(predicted_.data(), size_, last_pair_[0]);
  // 0 when the stream does not fit: room for one byte less than raw = "smaller".
  return deflate_.compress(predicted_.data(), size_, out, size_ - 1);
}

void ExrZipCompressor::restore_raw(unsigned char* out) const noexcept {
  // Undoes the differences (a running sum) and the split (evens to even places, odds to odd ones).
  const std::size_t evens = (size_ + 1) / 2;
  unsigned char split = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    split = i == 0 ? predicted_[0] : static_cast<unsigned char>(split + predicted_[i] - 128u);
    out[i < evens ? 2 * i : 2 * (i - evens) + 1] = split;
  }
}

}  // namespace pace::image
