// `.py` plugins in the tool; see python_plugins.hpp.
#include "bench/cli/python_plugins.hpp"

#ifdef AB_WITH_PYTHON
#include "python/src/python_host.hpp"
#endif

namespace ab::cli {

void enablePythonPlugins(PluginRegistry& registry) {
#ifdef AB_WITH_PYTHON
  registry.setScriptLoader(python::loadPythonPluginInTool);
#else
  (void)registry;
#endif
}

}  // namespace ab::cli
