#include "half_floats.h"

#include <Imath/half.h>
#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace pace::image {
namespace {

void halves_by_imath(const float* floats, std::uint16_t* halves, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) halves[i] = Imath::half(floats[i]).bits();
}

// Pixels [begin, end) of rgba_to_half_planes().
void rgba_planes_by_imath(const float* floats, std::uint16_t* const planes[4], std::size_t begin,
                          std::size_t end) noexcept {
  for (std::size_t i = begin; i < end; ++i)
    for (std::size_t c = 0; c < 4; ++c) planes[c][i] = Imath::half(floats[4 * i + c]).bits();
}

#if defined(__x86_64__)
// CPUID leaf 1, ECX bit 29 (bit_F16C): asked directly, since clang 14's __builtin_cpu_supports does
// not know "f16c" (GCC's does).
bool cpu_has_f16c() noexcept {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  return __get_cpuid(1, &eax, &ebx, &ecx, &edx) != 0 && (ecx & bit_F16C) != 0;
}

__attribute__((target("avx,f16c"))) void halves_by_f16c(const float* floats, std::uint16_t* halves,
                                                        std::size_t count) noexcept {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m128i eight = _mm256_cvtps_ph(_mm256_loadu_ps(floats + i), _MM_FROUND_TO_NEAREST_INT);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(halves + i), eight);
  }
  halves_by_imath(floats + i, halves + i, count - i);
}

__attribute__((target("avx,f16c"))) void rgba_planes_by_f16c(const float* floats, std::uint16_t* const planes[4],
                                                             std::size_t count) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    __m128 r = _mm_loadu_ps(floats + 4 * i), g = _mm_loadu_ps(floats + 4 * i + 4);
    __m128 b = _mm_loadu_ps(floats + 4 * i + 8), a = _mm_loadu_ps(floats + 4 * i + 12);
    _MM_TRANSPOSE4_PS(r, g, b, a);  // now four pixels' R, G, B and A
    _mm_storel_epi64(reinterpret_cast<__m128i*>(planes[0] + i), _mm_cvtps_ph(r, _MM_FROUND_TO_NEAREST_INT));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(planes[1] + i), _mm_cvtps_ph(g, _MM_FROUND_TO_NEAREST_INT));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(planes[2] + i), _mm_cvtps_ph(b, _MM_FROUND_TO_NEAREST_INT));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(planes[3] + i), _mm_cvtps_ph(a, _MM_FROUND_TO_NEAREST_INT));
  }
  rgba_planes_by_imath(floats, planes, i, count);
}

bool use_f16c() noexcept {
  static const bool has_f16c = __builtin_cpu_supports("avx") && cpu_has_f16c();
  return has_f16c;
}
#endif

}  // namespace

void floats_to_halves(const float* floats, std::uint16_t* halves, std::size_t count) noexcept {
#if defined(__x86_64__)
  if (use_f16c()) {
    halves_by_f16c(floats, halves, count);
    return;
  }
#endif
  halves_by_imath(floats, halves, count);
}

void rgba_to_half_planes(const float* floats, std::uint16_t* const planes[4], std::size_t count) noexcept {
#if defined(__x86_64__)
  if (use_f16c()) {
    rgba_planes_by_f16c(floats, planes, count);
    return;
  }
#endif
  rgba_planes_by_imath(floats, planes, 0, count);
}

}  // namespace pace::image
