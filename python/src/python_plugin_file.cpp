// Loading a .py plugin; see python_plugin_file.hpp.
#include "python/src/python_plugin_file.hpp"

#include <pybind11/stl.h>

#include "python/src/python_components.hpp"
#include "python/src/python_failure.hpp"
#include "robot/api/input_error.hpp"

namespace py = pybind11;

namespace ab::python {

LoadedPlugin loadPythonFile(const std::string& path, Components& components) {
  LoadedPlugin out;
  out.path = path;
  out.sha256 = fileSha256(path);
  py::gil_scoped_acquire gil;
  py::tuple loaded;
  try {
    loaded = py::module_::import("aislebench._plugin_files").attr("load_file")(path);
  } catch (py::error_already_set& e) {
    throw InputError(path, 0, "plugin", pythonFailure(e).what());
  }
  out.version = loaded[0].cast<std::string>();
  for (const py::handle r : loaded[1].cast<py::list>()) {
    const auto kind = r.attr("kind").cast<std::string>();
    const auto name = r.attr("name").cast<std::string>();
    try {
      addPythonComponent(components, kind, name, r.attr("summary").cast<std::string>(),
                         r.attr("param_specs")().cast<std::vector<ParamSpec>>(), r.attr("factory"),
                         path);
    } catch (const std::invalid_argument& e) {
      throw InputError(path, 0, "plugin", e.what());
    }
    // Named as `list components` and a library's record name them.
    const std::string listed = kind == "program"    ? "robot program"
                               : kind == "detector" ? "block detector"
                                                    : kind;
    out.components.push_back(listed + " " + name);
  }
  if (out.components.empty())
    throw InputError(path, 0, "plugin",
                     "registers no component (aislebench.register(...) or a decorator)");
  return out;
}

}  // namespace ab::python
