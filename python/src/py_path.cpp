// pace.anim.Path: a space curve x(u) with its arc-length table, measured once when it is made.

#include <optional>
#include <utility>

#include "pace/anim/curve_names.h"
#include "pace/anim/path.h"
#include "pace/anim/path_arc_length.h"
#include "py_pace.h"

namespace pace::python {
namespace {

class PyPath {
 public:
  PyPath(const std::string& type, const py::object& points, const py::object& tangents, const py::object& params,
         double tolerance)
      : path_(make_path(type, points, tangents, params)), table_(measure(path_, tolerance)) {}

  [[nodiscard]] const anim::Path& path() const noexcept { return path_; }
  [[nodiscard]] const anim::ArcLengthTable& table() const noexcept { return table_; }

 private:
  static anim::Path make_path(const std::string& type, const py::object& points_input, const py::object& tangents,
                              const py::object& params_input) {
    const std::size_t kind = choice_index("Path: type", type, anim::path_type_names);
    std::vector<glm::dvec3> points = points_from(points_input, "Path: points");
    std::vector<double> params;
    if (!params_input.is_none()) {
      if (kind == 2) throw base::InputError("Path: params: a bspline's parameters are 0, 1, ..., n - 3; give none");
      params = numbers_from(params_input, "Path: params");
    }
    if (kind == 1 && tangents.is_none()) throw base::InputError("Path: tangents: a hermite path needs them");
    if (kind != 1 && !tangents.is_none()) throw base::InputError("Path: tangents: only a hermite path takes them");
    return built_from_arguments("Path", [&] {
      if (kind == 0) return anim::Path::catmull_rom(std::move(points), std::move(params));
      if (kind == 1)
        return anim::Path::hermite(std::move(points), points_from(tangents, "Path: tangents"), std::move(params));
      return anim::Path::bspline(std::move(points));
    });
  }

  static anim::ArcLengthTable measure(const anim::Path& path, double tolerance) {
    anim::ArcLengthOptions options;
    options.relative_tolerance = tolerance;
    options.inverse_relative_tolerance = tolerance;
    return built_from_arguments("Path: tolerance", [&] {
      options.validate();
      return anim::measure_arc_length(path, options);
    });
  }

  anim::Path path_;
  anim::ArcLengthTable table_;
};

}  // namespace

void register_path(py::module_& anim) {
  const double default_tolerance = anim::ArcLengthOptions{}.relative_tolerance;
  py::class_<PyPath>(anim, "Path", R"(A space curve x(u), as a scene file's "path" (docs/scene-format.md).

type: "catmull-rom" (interpolates the points, C1), "hermite" (interpolates them with the given
tangents dx/du) or "bspline" (clamped uniform cubic, C2, at least 4 control points).
points: a list of [x, y, z] or an (N, 3) array, scene units. params: u at each point (strictly
increasing; default 0, 1, 2, ...). tolerance: relative error of the arc length s(u) and of its
inverse u(s) (adaptive Gauss-Legendre quadrature); the table is measured once, here.
Every evaluator takes a float or an array and returns the same shape (points: shape + (3,)).)")
      .def(py::init<const std::string&, const py::object&, const py::object&, const py::object&, double>(),
           py::arg("type"), py::arg("points"), py::arg("tangents") = py::none(), py::arg("params") = py::none(),
           py::arg("tolerance") = default_tolerance)
      .def(
          "point",
          [](const PyPath& self, const py::object& u) {
            return map_point(u, [&](double v) { return self.path().position(v); });
          },
          py::arg("u"), "x(u), scene units; u is clamped to [u_begin, u_end]")
      .def(
          "tangent",
          [](const PyPath& self, const py::object& u) {
            return map_point(u, [&](double v) { return self.path().derivative(v); });
          },
          py::arg("u"), "dx/du, scene units per unit of u (one-sided at the ends)")
      .def(
          "length", [](const PyPath& self) { return self.table().length(); }, "the arc length, scene units")
      .def(
          "distance",
          [](const PyPath& self, const py::object& u) {
            return map_scalar(u, [&](double v) { return self.table().length_at_parameter(v); });
          },
          py::arg("u"), "s(u): arc length from u_begin to u, scene units")
      .def(
          "param",
          [](const PyPath& self, const py::object& s) {
            return map_scalar(s, [&](double v) { return self.table().parameter_at_length(v); });
          },
          py::arg("s"), "u(s): the parameter at arc length s (scene units, clamped to [0, length()])")
      .def(
          "point_at_distance",
          [](const PyPath& self, const py::object& s) {
            return map_point(s, [&](double v) { return self.path().position(self.table().parameter_at_length(v)); });
          },
          py::arg("s"), "x(u(s)): the point at arc length s along the path, scene units")
      .def_property_readonly("u_begin", [](const PyPath& self) { return self.path().u_begin(); })
      .def_property_readonly("u_end", [](const PyPath& self) { return self.path().u_end(); });
}

}  // namespace pace::python
