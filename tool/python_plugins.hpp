// `.py` plugins in the tool: a registry that hands them to the embedded interpreter (builds
// with AISLEBENCH_PYTHON; without it a .py plugin is an input error saying so).
#pragma once

#include "batch/plugins/plugin_registry.hpp"

namespace ab::cli {

void enablePythonPlugins(PluginRegistry& registry);

// Whether the registry loaded a .py plugin.
bool loadsPythonPlugins(const PluginRegistry& registry);

}  // namespace ab::cli
