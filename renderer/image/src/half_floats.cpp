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
#endif

}  // namespace

void floats_to_halves(const float* floats, std::uint16_t* halves, std::size_t count) noexcept {
#if defined(__x86_64__)
  static const bool has_f16c = __builtin_cpu_supports("avx") && cpu_has_f16c();
  if (has_f16c) {
    halves_by_f16c(floats, halves, count);
    return;
  }
#endif
  halves_by_imath(floats, halves, count);
}

}  // namespace pace::image
