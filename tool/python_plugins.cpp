// `.py` plugins in the tool; see python_plugins.hpp.
#include "tool/python_plugins.hpp"

#include <filesystem>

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

bool loadsPythonPlugins(const PluginRegistry& registry) {
  for (const LoadedPlugin& p : registry.loaded())
    if (std::filesystem::path(p.path).extension() == ".py") return true;
  return false;
}

}  // namespace ab::cli
