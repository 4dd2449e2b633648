// The command line tool's Python: an interpreter embedded on first use (the first `.py`
// plugin), with the `_aislebench` bindings built in, so `--plugin my_controller.py` works
// without a separate Python process. The interpreter then lives until the process ends, like a
// loaded shared library; the GIL is free between calls so the worker threads can take it.
#pragma once

#include <string>

#include "batch/plugins/plugins.hpp"

namespace ab::python {

LoadedPlugin loadPythonPluginInTool(const std::string& path, Components& components);

}  // namespace ab::python
