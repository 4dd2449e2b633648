// A command's component registry: the built-ins plus every plugin it loads, from --plugin or
// from a scenario's `plugins:` list, each library file once, in load order (the manifest lists
// them so).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "batch/plugins/plugins.hpp"
#include "sim/scenario/load.hpp"

namespace ab {

class PluginRegistry {
 public:
  PluginRegistry() : components_(componentsWithBuiltins()) {}
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads the library (see loadPlugin) unless the same file is loaded already. A `.py` file goes
  // to the script loader (an embedded Python interpreter registers what the file defines).
  void load(const std::string& path);
  using ScriptLoader = std::function<LoadedPlugin(const std::string& path, Components&)>;
  void setScriptLoader(ScriptLoader loader) { script_loader_ = std::move(loader); }
  // Adds a plugin the caller loaded itself (components registered from Python) to the record.
  void record(LoadedPlugin plugin) { loaded_.push_back(std::move(plugin)); }
  // The registry to add to directly (Python components registered by name).
  Components& mutableComponents() { return components_; }
  // Points `options` at this registry (its components, its load() for `plugins:` lists); the
  // registry must outlive the scenarios loaded with them.
  void bind(LoadOptions& options);

  const Components& components() const { return components_; }
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }

 private:
  Components components_;
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::string> files_;  // canonical path of each loaded library
  ScriptLoader script_loader_;
};

}  // namespace ab
