#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include "pace/base/closest_match.h"
#include "py_pace.h"

namespace pace::python {
namespace {

// Below this many values one thread is quicker than starting others.
constexpr std::size_t serial_count = 4096;

std::string shape_text(const py::array& array) {
  std::string text;
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return "(" + text + (array.ndim() == 1 ? ",)" : ")");
}

bool is_plain_number(const py::handle& input) {
  return py::isinstance<py::float_>(input) || py::isinstance<py::int_>(input) ||
         (py::isinstance<py::array>(input) && py::array(py::reinterpret_borrow<py::object>(input)).ndim() == 0);
}

DoubleArray as_doubles(const py::handle& input, const std::string& what) {
  DoubleArray array = DoubleArray::ensure(input);  // empty when NumPy cannot read it as numbers
  if (!array) throw base::InputError(fmt::format("{}: expected a number or an array of numbers", what));
  return array;
}

}  // namespace

void for_each_index(std::size_t count, const std::function<void(std::size_t)>& body) {
  if (count < serial_count) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, serial_count / 4),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                    });
}

py::object map_scalar(const py::object& input, const std::function<double(double)>& f) {
  if (is_plain_number(input)) return py::float_(f(input.cast<double>()));
  const DoubleArray in = as_doubles(input, "argument");
  py::array_t<double> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const double* from = in.data();
  double* to = out.mutable_data();
  const auto count = static_cast<std::size_t>(in.size());
  {
    py::gil_scoped_release unlocked;
    for_each_index(count, [&](std::size_t i) { to[i] = f(from[i]); });
  }
  return out;
}

py::object map_point(const py::object& input, const std::function<glm::dvec3(double)>& f) {
  const bool scalar = is_plain_number(input);
  DoubleArray in = scalar ? DoubleArray(std::vector<py::ssize_t>{}) : as_doubles(input, "argument");
  if (scalar) *in.mutable_data() = input.cast<double>();
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  shape.push_back(3);
  py::array_t<double> out(shape);
  const double* from = in.data();
  double* to = out.mutable_data();
  const auto count = static_cast<std::size_t>(in.size());
  {
    py::gil_scoped_release unlocked;
    for_each_index(count, [&](std::size_t i) {
      const glm::dvec3 p = f(from[i]);
      to[3 * i] = p.x;
      to[3 * i + 1] = p.y;
      to[3 * i + 2] = p.z;
    });
  }
  return out;
}

std::vector<glm::dvec3> points_from(const py::handle& input, const std::string& what) {
  const DoubleArray array = as_doubles(input, what);
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw base::InputError(
        fmt::format("{}: expected a list of [x, y, z] or an (N, 3) array, got shape {}", what, shape_text(array)));
  }
  std::vector<glm::dvec3> points(static_cast<std::size_t>(array.shape(0)));
  const double* from = array.data();
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {from[3 * i], from[3 * i + 1], from[3 * i + 2]};
  return points;
}

std::vector<double> numbers_from(const py::handle& input, const std::string& what) {
  const DoubleArray array = as_doubles(input, what);
  if (array.ndim() != 1)
    throw base::InputError(fmt::format("{}: expected a list or a 1-D array, got shape {}", what, shape_text(array)));
  return {array.data(), array.data() + array.size()};
}

void unknown_choice(const std::string& argument, const std::string& word, const std::vector<std::string>& names) {
  throw base::InputError(base::unknown_value_message(argument, word, names));
}

py::array_t<double> array_of(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> array_of(const std::vector<glm::dvec3>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* to = out.mutable_data();
  for (const glm::dvec3& p : points) {
    *to++ = p.x;
    *to++ = p.y;
    *to++ = p.z;
  }
  return out;
}

py::array_t<double> array_of(const std::vector<glm::dvec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* to = out.mutable_data();
  for (const glm::dvec2& p : points) {
    *to++ = p.x;
    *to++ = p.y;
  }
  return out;
}

}  // namespace pace::python
