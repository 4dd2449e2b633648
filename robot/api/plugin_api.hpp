// The plugin entry point: a shared library that adds components to aislebench's registries.
// A plugin links aislebench::robot and says, in one of its sources,
//
//   AISLEBENCH_PLUGIN("my-lab-controllers 1.2", [](ab::PluginRegistrar& r) {
//     r.addController({"my_pid", "PID heading control", {{"kp", "1/s", 2.0, 0.0, 50.0, "gain"}},
//                      [](const ab::ControllerContext& k) { return std::make_unique<MyPid>(k); }});
//   })
//
// and is loaded with `aislebench run --plugin path/libmine.so` or `plugins: [path]` in a
// scenario. The tool refuses a library whose ABI version differs from its own (the interfaces
// changed), one without the entry point, and a name that is already registered.
#pragma once

#include <string>
#include <utility>

#include "robot/api/components.hpp"

// Bumped whenever a type that crosses the plugin boundary changes.
#define AISLEBENCH_PLUGIN_ABI 7

namespace ab {

// What a plugin's register function is handed: additions go to the run's registry, marked as
// the plugin's (the manifest and `list components` name it).
class PluginRegistrar {
 public:
  PluginRegistrar(Components& components, std::string origin)
      : components_(components), origin_(std::move(origin)) {}

  void addMission(MissionTable::Entry e) { add(components_.missions, std::move(e)); }
  void addProgram(ProgramTable::Entry e) { add(components_.programs, std::move(e)); }
  void addController(ControllerTable::Entry e) { add(components_.controllers, std::move(e)); }
  void addPlanner(PlannerTable::Entry e) { add(components_.planners, std::move(e)); }
  void addLocalizer(LocalizerTable::Entry e) { add(components_.localizers, std::move(e)); }
  void addDetector(DetectorTable::Entry e) { add(components_.detectors, std::move(e)); }
  void addSmoother(SmootherTable::Entry e) { add(components_.smoothers, std::move(e)); }
  void addExplorationStrategy(ExplorationTable::Entry e) {
    add(components_.explorers, std::move(e));
  }

 private:
  template <class Table>
  void add(Table& table, typename Table::Entry entry) {
    entry.origin = origin_;
    table.add(std::move(entry));
  }

  Components& components_;
  std::string origin_;
};

using PluginRegisterFn = void (*)(PluginRegistrar&);

}  // namespace ab

// Defines the three C symbols the loader looks up: the ABI version, the plugin's self-declared
// version text and its register function.
#define AISLEBENCH_PLUGIN(version_text, ...)                                   \
  extern "C" int aislebench_plugin_abi() { return AISLEBENCH_PLUGIN_ABI; }     \
  extern "C" const char* aislebench_plugin_version() { return version_text; }  \
  extern "C" void aislebench_plugin_register(ab::PluginRegistrar& registrar) { \
    (__VA_ARGS__)(registrar);                                                  \
  }
