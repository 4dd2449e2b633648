// A Python exception crossing into C++: the episode's error row carries its last line
// ("ValueError: wheel speed out of range"), as traceback.format_exception_only prints it.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace ab::python {

// Call with the GIL held (inside the catch of py::error_already_set).
inline std::runtime_error pythonFailure(pybind11::error_already_set& e) {
  namespace py = pybind11;
  std::string line;
  try {
    const py::list lines =
        py::module_::import("traceback").attr("format_exception_only")(e.type(), e.value());
    for (const py::handle l : lines) {
      std::string text = py::str(l);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
      if (!text.empty())
        line = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    }
  } catch (const py::error_already_set&) {
    line = e.what();
  }
  return std::runtime_error("Python " + line);
}

}  // namespace ab::python
