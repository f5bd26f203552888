// Errors across the boundary: pace's bad input (base::InputError, SceneError and gltf::AssetError
// among them) becomes pace.InputError, the ValueError subclass __init__.py defines, carrying the
// file, JSON pointer and line:column where pace knows them and the message `pace` prints; any
// other exception of pace's is its own fault and becomes RuntimeError.

#include <cctype>
#include <exception>
#include <optional>

#include "pace/gltf/asset_error.h"
#include "pace/scene/scene_error.h"
#include "py_pace.h"

namespace pace::python {
namespace {

struct Place {
  py::object file = py::none();
  py::object pointer = py::none();
  py::object line = py::none();
  py::object column = py::none();
};

// A message may quote the user's bytes, which need not be UTF-8 (a file's invalid text): those
// show as \xNN escapes rather than failing the conversion.
py::str text_of(const std::string& text) {
  PyObject* decoded = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "backslashreplace");
  if (decoded == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(decoded);
}

py::object text_or_none(const std::string& text) { return text.empty() ? py::none() : py::object(text_of(text)); }

// An asset's place is a JSON pointer ("/accessors/0"), a line:column of its JSON ("2:25") or a
// part of a GLB ("GLB header").
void read_asset_place(const std::string& place, Place& where) {
  if (!place.empty() && place.front() == '/') {
    where.pointer = text_of(place);
    return;
  }
  const std::size_t colon = place.find(':');
  const auto digits = [](const std::string& text) {
    if (text.empty()) return false;
    for (const char c : text)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
  };
  if (colon != std::string::npos && digits(place.substr(0, colon)) && digits(place.substr(colon + 1))) {
    where.line = py::int_(std::stoi(place.substr(0, colon)));
    where.column = py::int_(std::stoi(place.substr(colon + 1)));
  }
}

// The package holding this extension: "pace", or another name where a copy of the package lives
// inside another one (the Blender add-on's pace_timing.pace).
std::string& package_name() {
  static std::string name = "pace";
  return name;
}

void raise_input_error(const std::string& message, const Place& where) {
  const py::object input_error = py::module_::import(package_name().c_str()).attr("InputError");
  const py::object error =
      input_error(text_of(message), py::arg("file") = where.file, py::arg("pointer") = where.pointer,
                  py::arg("line") = where.line, py::arg("column") = where.column);
  PyErr_SetObject(input_error.ptr(), error.ptr());
}

}  // namespace

void register_errors(py::module_& module) {
  const std::string name = py::str(module.attr("__name__"));  // "pace._pace" as imported
  if (const std::size_t dot = name.rfind('.'); dot != std::string::npos) package_name() = name.substr(0, dot);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (a wrong argument type, ...): its translator raises them
    } catch (const py::error_already_set&) {
      throw;
    } catch (const scene::SceneError& e) {
      Place where{text_or_none(e.file()), text_or_none(e.pointer())};
      if (e.location().line > 0) {
        where.line = py::int_(e.location().line);
        where.column = py::int_(e.location().column);
      }
      raise_input_error(e.what(), where);
    } catch (const gltf::AssetError& e) {
      Place where{text_or_none(e.file())};
      read_asset_place(e.place(), where);
      raise_input_error(e.what(), where);
    } catch (const base::InputError& e) {
      raise_input_error(e.what(), Place{});
    } catch (const std::exception& e) {
      PyErr_SetObject(PyExc_RuntimeError, text_of(e.what()).ptr());
    }
  });
}

}  // namespace pace::python
