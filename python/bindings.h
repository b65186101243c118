// The parts of the Python module `whirl`: module.cc defines it with the functions,
// results.cc the result classes, overrides.cc the overrides={...} reading.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace whirl::python {

// overrides={key: value}: Python values (bool, int, float, str, list, dict) or strings read
// like --set, to "KEY=VALUE" texts; also accepts a list of "KEY=VALUE" strings.
std::vector<std::string> override_texts(const pybind11::handle& overrides);

void bind_results(pybind11::module_& m);

}  // namespace whirl::python
