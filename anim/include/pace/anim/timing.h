#pragma once
// Timing by parameter: a timing curve u(t) maps time (frames) to the parameter u of motion curves,
// so a channel shows x(u(t)). Retiming moves when a position is reached, never which positions
// exist: x(u(t)) always lies on x's own trace.
//
// A TimingRegistry holds the global timing (identity unless set) and named timing curves that a
// group of channels shares; a channel may also carry its own (TimingBinding).

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/anim/curve.h"
#include "pace/anim/side.h"

namespace pace::anim {

class ParameterTiming {
 public:
  // The identity u(t) = t.
  ParameterTiming() = default;
  // u as a curve of time in frames; its extrapolation decides u outside the curve's knots.
  explicit ParameterTiming(Curve parameter_of_time) : curve_(std::move(parameter_of_time)) {}

  [[nodiscard]] static ParameterTiming identity() { return ParameterTiming(); }

  // u(t). Never throws, never NaN (a NaN t gives the curve's start value, or NaN → 0 for identity).
  [[nodiscard]] double parameter_at(double t) const noexcept {
    if (!curve_) return std::isnan(t) ? 0.0 : t;
    return curve_->value(t);
  }

  // du/dt at t (u per frame), the one-sided limit from `side` where the timing curve has a kink.
  [[nodiscard]] double parameter_rate(double t, Side side) const noexcept {
    if (!curve_) return 1.0;
    return curve_->evaluate(t, side).slope;
  }

  [[nodiscard]] bool is_identity() const noexcept { return !curve_.has_value(); }
  // The timing curve, or nullptr for the identity.
  [[nodiscard]] const Curve* curve() const noexcept { return curve_ ? &*curve_ : nullptr; }

 private:
  std::optional<Curve> curve_;
};

// Which timing one channel follows: its own, or a shared one by name (empty name = global).
struct TimingBinding {
  std::string shared_name;
  std::optional<ParameterTiming> own;  // when set, wins over shared_name
};

class TimingRegistry {
 public:
  // The empty name is the global timing; setting it replaces the global timing.
  void set(std::string name, ParameterTiming timing);
  // Removes a named timing; returns whether it existed. The global one cannot be removed (an
  // empty name resets it to the identity instead).
  bool remove(std::string_view name);

  [[nodiscard]] const ParameterTiming& global() const noexcept { return global_; }
  [[nodiscard]] bool contains(std::string_view name) const noexcept;
  // The timing of that name; throws std::invalid_argument naming an unknown name (check scene
  // references here, at load time, not per frame).
  [[nodiscard]] const ParameterTiming& find(std::string_view name) const;
  // The binding's own timing, or the shared one it names.
  [[nodiscard]] const ParameterTiming& resolve(const TimingBinding& binding) const;
  // Registered names, sorted, without the global one.
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  ParameterTiming global_;
  std::map<std::string, ParameterTiming, std::less<>> named_;
};

}  // namespace pace::anim
