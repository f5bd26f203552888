#pragma once
// Decoding fuzzer bytes into the numbers and choices a hostile caller could pass: mostly ordinary
// values, often the edge cases (0, -0, ±inf, NaN, DBL_MAX, denormals), sometimes raw bit patterns.
// Shared by the fuzz targets; it knows nothing of pace.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <fuzzer/FuzzedDataProvider.h>

namespace pace::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : provider_(data, size) {}

  bool empty() { return provider_.remaining_bytes() == 0; }

  // Any double, weighted towards the values that break numerical code.
  double number() {
    const auto kind = provider_.ConsumeIntegralInRange<int>(0, 15);
    switch (kind) {
      case 0: return std::bit_cast<double>(provider_.ConsumeIntegral<std::uint64_t>());
      case 1: return special();
      case 2: return provider_.ConsumeFloatingPoint<double>();  // anywhere in ±DBL_MAX
      case 3: return provider_.ConsumeFloatingPointInRange<double>(-1e-6, 1e-6);
      default: return ordinary();
    }
  }

  // A finite double of ordinary size (scene-like values: frames, metres, slopes).
  double ordinary() {
    if (provider_.ConsumeBool()) return provider_.ConsumeIntegralInRange<int>(-64, 64) * 0.25;
    return provider_.ConsumeFloatingPointInRange<double>(-1000.0, 1000.0);
  }

  // A strictly positive step, sometimes tiny or huge, sometimes (rarely) not a step at all.
  double step() {
    switch (provider_.ConsumeIntegralInRange<int>(0, 9)) {
      case 0: return number();
      case 1: return std::numeric_limits<double>::denorm_min() * provider_.ConsumeIntegralInRange<int>(1, 8);
      case 2: return provider_.ConsumeFloatingPointInRange<double>(1e-12, 1e-6);
      case 3: return provider_.ConsumeFloatingPointInRange<double>(1e6, 1e300);
      default: return provider_.ConsumeIntegralInRange<int>(1, 16) * 0.5;
    }
  }

  double special() {
    static constexpr double values[] = {0.0,
                                        -0.0,
                                        1.0,
                                        -1.0,
                                        std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::max(),
                                        -std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::denorm_min(),
                                        -std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::epsilon(),
                                        1e308,
                                        1e-308,
                                        9007199254740993.0};
    return values[provider_.ConsumeIntegralInRange<std::size_t>(0, std::size(values) - 1)];
  }

  template <class Int>
  Int integer(Int low, Int high) {
    return provider_.ConsumeIntegralInRange<Int>(low, high);
  }
  bool flag() { return provider_.ConsumeBool(); }

  // An enum value, now and then one past the last valid one (the code must reject it).
  template <class Enum>
  Enum choice(int valid_count) {
    return static_cast<Enum>(provider_.ConsumeIntegralInRange<int>(0, valid_count));
  }

 private:
  FuzzedDataProvider provider_;
};

// A failed property: print what and where, then abort so that libFuzzer records the input.
[[noreturn]] inline void fail(const char* what, double detail = 0.0) {
  std::fprintf(stderr, "fuzz property violated: %s (%.17g)\n", what, detail);
  std::abort();
}

inline void require_not_nan(double x, const char* what) {
  if (std::isnan(x)) fail(what, x);
}
inline void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) fail(what, x);
}

}  // namespace pace::fuzz
