// A command's component registry; see plugin_registry.hpp.
#include "batch/plugins/plugin_registry.hpp"

#include <algorithm>
#include <filesystem>

#include "robot/api/input_error.hpp"

namespace ab {

void PluginRegistry::load(const std::string& path) {
  std::error_code ec;
  const std::string file = std::filesystem::weakly_canonical(path, ec).string();
  if (!ec && std::find(files_.begin(), files_.end(), file) != files_.end()) return;
  if (std::filesystem::path(path).extension() == ".py") {
    if (!script_loader_)
      throw InputError(path, 0, "plugin",
                       "a Python plugin needs aislebench built with Python "
                       "(cmake -DAISLEBENCH_PYTHON=ON, Debian's pybind11-dev and python3-dev)");
    loaded_.push_back(script_loader_(path, components_));
  } else {
    loaded_.push_back(loadPlugin(path, components_));
  }
  files_.push_back(ec ? path : file);
}

void PluginRegistry::bind(LoadOptions& options) {
  options.components = &components_;
  options.load_plugin = [this](const std::string& path) { load(path); };
}

}  // namespace ab
