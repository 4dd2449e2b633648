// A command's component registry; see plugin_registry.hpp.
#include "core/batch/plugin_registry.hpp"

#include <algorithm>
#include <filesystem>

namespace ab {

void PluginRegistry::load(const std::string& path) {
  std::error_code ec;
  const std::string file = std::filesystem::weakly_canonical(path, ec).string();
  if (!ec && std::find(files_.begin(), files_.end(), file) != files_.end()) return;
  loaded_.push_back(loadPlugin(path, components_));
  files_.push_back(ec ? path : file);
}

void PluginRegistry::bind(LoadOptions& options) {
  options.components = &components_;
  options.load_plugin = [this](const std::string& path) { load(path); };
}

}  // namespace ab
