// overrides={...} of load_case as the "KEY=VALUE" texts of the case reader (--set).
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "bindings.h"

namespace py = pybind11;

namespace whirl::python {
namespace {

std::string toml_string(const std::string& s) {
  std::string quoted = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// A Python value as a TOML value; a string at the top is kept as given (read like --set:
// a TOML value or a bare string), inside lists and tables it is a TOML string.
std::string toml_value(const py::handle& v, bool top) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return top ? v.cast<std::string>() : toml_string(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    std::string text;
    for (auto item : v.cast<py::dict>())
      text += (text.empty() ? "" : ", ") + py::str(item.first).cast<std::string>() + " = " +
              toml_value(item.second, false);
    return "{" + text + "}";
  }
  if (py::isinstance<py::sequence>(v)) {
    std::string text;
    for (auto item : v.cast<py::sequence>()) text += (text.empty() ? "" : ", ") + toml_value(item, false);
    return "[" + text + "]";
  }
  // numpy scalars and other numbers
  if (py::hasattr(v, "__float__")) return toml_value(py::float_(v.cast<double>()), top);
  throw py::type_error("override value " + py::repr(v).cast<std::string>() +
                       ": expected bool, int, float, str, list or dict");
}

}  // namespace

std::vector<std::string> override_texts(const py::handle& overrides) {
  std::vector<std::string> texts;
  if (overrides.is_none()) return texts;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto item : overrides.cast<py::dict>())
      texts.push_back(py::str(item.first).cast<std::string>() + "=" + toml_value(item.second, true));
    return texts;
  }
  if (py::isinstance<py::str>(overrides))
    throw py::type_error("overrides: expected a dict {key: value} or a list of 'KEY=VALUE' strings");
  return overrides.cast<std::vector<std::string>>();
}

}  // namespace whirl::python
