// The tool's embedded interpreter; see python_host.hpp.
#include "python/src/python_host.hpp"

#include <pybind11/embed.h>

#include <filesystem>
#include <system_error>

#include "python/src/bindings.hpp"
#include "python/src/python_plugin_file.hpp"

#ifndef AB_PYTHON_DIR
#define AB_PYTHON_DIR ""
#endif
#ifndef AB_PYTHON_INSTALL_DIR
#define AB_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
#endif

// Built in: `import _aislebench` in the tool finds this before any extension module on the path.
PYBIND11_EMBEDDED_MODULE(_aislebench, m) { ab::python::defineModule(m); }

namespace py = pybind11;

namespace ab::python {
namespace {

void startInterpreter() {
  if (Py_IsInitialized()) return;
  py::initialize_interpreter(false);  // no signal handlers: Ctrl-C stays the tool's
  {
    // The pure-Python package: where cmake --install put it beside the tool (PREFIX/bin/..),
    // else the build tree's.
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path installed = exe.parent_path().parent_path() / AB_PYTHON_INSTALL_DIR;
    py::list path = py::module_::import("sys").attr("path");
    if (fs::is_regular_file(fs::path(AB_PYTHON_DIR) / "aislebench" / "__init__.py", ec))
      path.insert(0, AB_PYTHON_DIR);
    if (!exe.empty() && fs::is_regular_file(installed / "aislebench" / "__init__.py", ec))
      path.insert(0, installed.string());
  }
  PyEval_SaveThread();  // release the GIL: calls into Python take it (python_trampolines.hpp)
}

}  // namespace

LoadedPlugin loadPythonPluginInTool(const std::string& path, Components& components) {
  startInterpreter();
  return loadPythonFile(path, components);
}

}  // namespace ab::python
