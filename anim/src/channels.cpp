#include "pace/anim/channels.h"

#include <cmath>
#include <stdexcept>

#include "number_text.h"

namespace pace::anim {

ScalarChannel::ScalarChannel(double constant, std::string timing_name)
    : timing(std::move(timing_name)), source_(constant) {
  if (!std::isfinite(constant))
    throw std::invalid_argument("channel constant " + detail::number_text(constant) + " is not finite");
}

ScalarChannel::ScalarChannel(Curve curve, std::string timing_name)
    : timing(std::move(timing_name)), source_(std::move(curve)) {}

double ScalarChannel::evaluate(double u) const noexcept {
  if (const Curve* c = curve()) return c->value(u);
  return std::get<double>(source_);
}

CurveSample ScalarChannel::evaluate(double u, Side side) const noexcept {
  if (const Curve* c = curve()) return c->evaluate(u, side);
  return {std::get<double>(source_), 0.0};
}

Vec3Channel::Vec3Channel(glm::dvec3 constant, std::string timing_name)
    : timing(std::move(timing_name)),
      components_{ScalarChannel(constant.x), ScalarChannel(constant.y), ScalarChannel(constant.z)} {}

Vec3Channel::Vec3Channel(ScalarChannel x, ScalarChannel y, ScalarChannel z, std::string timing_name)
    : timing(std::move(timing_name)), components_{std::move(x), std::move(y), std::move(z)} {}

glm::dvec3 Vec3Channel::evaluate(double u) const noexcept {
  return {components_[0].evaluate(u), components_[1].evaluate(u), components_[2].evaluate(u)};
}

Vec3Sample Vec3Channel::evaluate(double u, Side side) const noexcept {
  Vec3Sample sample{};
  for (int axis = 0; axis < 3; ++axis) {
    const CurveSample component = components_[axis].evaluate(u, side);
    sample.value[axis] = component.value;
    sample.slope[axis] = component.slope;
  }
  return sample;
}

bool Vec3Channel::is_constant() const noexcept {
  return components_[0].is_constant() && components_[1].is_constant() && components_[2].is_constant();
}

}  // namespace pace::anim
