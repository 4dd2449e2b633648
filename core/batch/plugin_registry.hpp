// A command's component registry: the built-ins plus every plugin it loads, from --plugin or
// from a scenario's `plugins:` list, each library file once, in load order (the manifest lists
// them so).
#pragma once

#include <string>
#include <vector>

#include "core/batch/plugins.hpp"
#include "core/scenario/load.hpp"

namespace ab {

class PluginRegistry {
 public:
  PluginRegistry() : components_(componentsWithBuiltins()) {}
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads the library (see loadPlugin) unless the same file is loaded already.
  void load(const std::string& path);
  // Points `options` at this registry (its components, its load() for `plugins:` lists); the
  // registry must outlive the scenarios loaded with them.
  void bind(LoadOptions& options);

  const Components& components() const { return components_; }
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }

 private:
  Components components_;
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::string> files_;  // canonical path of each loaded library
};

}  // namespace ab
