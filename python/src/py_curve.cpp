// pace.anim.Curve: a scalar curve v(t) through knots, as a scene file's scalar channel.

#include <fmt/core.h>

#include "pace/anim/curve.h"
#include "pace/anim/curve_names.h"
#include "py_pace.h"

namespace pace::python {
namespace {

// [(t, v), ...] or [(t, v, slope), ...] (a list or an (N, 2) / (N, 3) array); a given slope makes
// the knot's rule user.
std::vector<anim::Knot> knots_from(const py::handle& input, anim::SlopeRule rule, anim::Interpolation interpolation) {
  const DoubleArray array = DoubleArray::ensure(input);
  if (!array || array.ndim() != 2 || (array.shape(1) != 2 && array.shape(1) != 3))
    throw base::InputError("Curve: knots: expected [(t, value), ...] or [(t, value, slope), ...]");
  const auto width = static_cast<std::size_t>(array.shape(1));
  std::vector<anim::Knot> knots(static_cast<std::size_t>(array.shape(0)));
  const double* from = array.data();
  for (std::size_t i = 0; i < knots.size(); ++i) {
    anim::Knot& knot = knots[i];
    knot.time = from[width * i];
    knot.value = from[width * i + 1];
    knot.rule = rule;
    knot.interpolation = interpolation;
    if (width == 3) {
      knot.rule = anim::SlopeRule::user;
      knot.in_slope = knot.out_slope = from[width * i + 2];
    }
  }
  return knots;
}

anim::Curve make_curve(const py::object& knots, const std::string& slopes, const std::string& interpolation,
                       const std::string& extrapolation) {
  const auto rule = static_cast<anim::SlopeRule>(choice_index("Curve: slopes", slopes, anim::slope_rule_names));
  const auto segments =
      static_cast<anim::Interpolation>(choice_index("Curve: interpolation", interpolation, anim::interpolation_names));
  const auto outside =
      static_cast<anim::Extrapolation>(choice_index("Curve: extrapolation", extrapolation, anim::extrapolation_names));
  return built_from_arguments("Curve",
                              [&] { return anim::Curve(knots_from(knots, rule, segments), outside, outside); });
}

}  // namespace

void register_curve(py::module_& anim) {
  py::class_<anim::Curve>(anim, "Curve", R"(A scalar curve v(t) through knots, as a scene file's scalar channel.

knots: [(t, value), ...] or [(t, value, slope), ...], t strictly increasing (frames, or any unit:
slopes are d value / d t in it). slopes: the rule for knots without a slope, "catmull-rom",
"flat", "linear" or "monotone" (Fritsch-Carlson: never overshoots). interpolation: "hermite",
"linear" or "step", of every segment. extrapolation: "held" or "linear", before the first and
after the last knot.)")
      .def(py::init(&make_curve), py::arg("knots"), py::arg("slopes") = std::string(anim::slope_rule_names[0]),
           py::arg("interpolation") = std::string(anim::interpolation_names[0]),
           py::arg("extrapolation") = std::string(anim::extrapolation_names[0]))
      .def(
          "value",
          [](const anim::Curve& self, const py::object& t) {
            return map_scalar(t, [&](double v) { return self.value(v); });
          },
          py::arg("t"), "v(t)")
      .def(
          "slope",
          [](const anim::Curve& self, const py::object& t) {
            return map_scalar(t, [&](double v) { return self.evaluate(v).slope; });
          },
          py::arg("t"), "dv/dt, value units per unit of t")
      .def_property_readonly("start_time", &anim::Curve::start_time)
      .def_property_readonly("end_time", &anim::Curve::end_time);
}

}  // namespace pace::python
