// The component registries: each kind of replaceable part (the mission, the whole robot
// program, the built-in stack's controller, planner, path smoother, localiser, exploration
// strategy and block detector) is a table from a name to a factory and the parameter schema the
// part declares.
// The built-in parts are registered the same way a plugin registers its own (no dispatch by
// enum): a scenario names a part by string (`control.controller: my_pid`) and gives it its
// parameters (`control.params: {kp: 2.0}`). A Components object is built once, before any
// scenario is loaded, and then only read (shared by every worker).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "robot/api/block_detector.hpp"
#include "robot/api/component_params.hpp"
#include "robot/api/controller.hpp"
#include "robot/api/exploration_strategy.hpp"
#include "robot/api/localizer.hpp"
#include "robot/api/mission.hpp"
#include "robot/api/path_smoother.hpp"
#include "robot/api/planner.hpp"
#include "robot/api/robot_program.hpp"

namespace ab {

template <class Made, class Context>
struct ComponentEntry {
  std::string name;               // the scenario spelling, e.g. "bearing"
  std::string summary;            // one line for `aislebench list components`
  std::vector<ParamSpec> params;  // the part's own parameters (<section>.params.*)
  std::function<std::unique_ptr<Made>(const Context&)> make;
  std::string origin = "built-in";  // or the path of the plugin that registered it
};

template <class Made, class Context>
class ComponentTable {
 public:
  using Entry = ComponentEntry<Made, Context>;

  // Makes the part `name` (registered: the scenario was checked at load) from `context`. What
  // its factory throws, or a factory that makes nothing, is a std::runtime_error naming it:
  // "<kind> '<name>': <what>", which becomes the episode's error row.
  std::unique_ptr<Made> make(const std::string& kind, const std::string& name,
                             const Context& context) const {
    const Entry* entry = find(name);
    if (!entry) throw std::logic_error("unknown " + kind + " '" + name + "'");
    std::unique_ptr<Made> made;
    try {
      made = entry->make(context);
    } catch (const std::exception& e) {
      throw std::runtime_error(kind + " '" + name + "': " + e.what());
    }
    if (!made) throw std::runtime_error(kind + " '" + name + "' made nothing");
    return made;
  }

  // Throws std::invalid_argument when the name is taken (by a built-in or another plugin).
  void add(Entry entry) {
    if (const Entry* old = find(entry.name))
      throw std::invalid_argument("component name '" + entry.name + "' is already registered by " +
                                  old->origin);
    if (entry.name.empty() || !entry.make)
      throw std::invalid_argument("a component needs a name and a factory");
    entries_.push_back(std::move(entry));
  }
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  // "a, b, c": the registered names in registration order, for error messages.
  std::string names() const {
    std::string s;
    for (const Entry& e : entries_) s += (s.empty() ? "" : ", ") + e.name;
    return s;
  }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

using ControllerTable = ComponentTable<Controller, ControllerContext>;
using ProgramTable = ComponentTable<RobotProgram, ProgramContext>;
using PlannerTable = ComponentTable<Planner, PlannerContext>;
using LocalizerTable = ComponentTable<Localizer, LocalizerContext>;
using DetectorTable = ComponentTable<BlockDetector, BlockDetectorContext>;
using MissionTable = ComponentTable<Mission, MissionContext>;
using SmootherTable = ComponentTable<PathSmoother, SmootherContext>;
using ExplorationTable = ComponentTable<ExplorationStrategy, ExplorationContext>;

struct Components {
  MissionTable missions;        // mission.strategy, mission.params: what an episode asks
  ProgramTable programs;        // program.name, program.params: the whole robot software
  ControllerTable controllers;  // control.controller, control.params (the built-in stack's)
  PlannerTable planners;        // planner.name, planner.params (the built-in stack's)
  LocalizerTable localizers;    // localization.method, localization.params (the stack's)
  DetectorTable detectors;      // perception.detector, perception.params (the stack's)
  SmootherTable smoothers;      // planner.smoother, planner.smoother_params (the stack's)
  ExplorationTable explorers;   // exploration.strategy, exploration.params (the stack's)
};

// What each table is called and which scenario keys name a part of it and give its parameters.
struct TableKeys {
  const char* kind;        // "controller"
  const char* name_key;    // "control.controller"
  const char* params_key;  // "control.params"
};

// Calls f(keys, table) for every table, in a fixed order (listings, plugin reports).
template <class Fn>
void forEachTable(const Components& c, Fn&& f) {
  f(TableKeys{"mission", "mission.strategy", "mission.params"}, c.missions);
  f(TableKeys{"robot program", "program.name", "program.params"}, c.programs);
  f(TableKeys{"controller", "control.controller", "control.params"}, c.controllers);
  f(TableKeys{"planner", "planner.name", "planner.params"}, c.planners);
  f(TableKeys{"path smoother", "planner.smoother", "planner.smoother_params"}, c.smoothers);
  f(TableKeys{"localizer", "localization.method", "localization.params"}, c.localizers);
  f(TableKeys{"exploration strategy", "exploration.strategy", "exploration.params"}, c.explorers);
  f(TableKeys{"block detector", "perception.detector", "perception.params"}, c.detectors);
}

// The mission a mission section names (registered: checked when the scenario was loaded).
inline std::unique_ptr<Mission> makeMission(const MissionParams& mission,
                                            const Components& components) {
  return components.missions.make("mission", mission.strategy, {mission, mission.params});
}

// The built-in components only (bearing, pure_pursuit, ...): made once, never changed.
// Defined by the built-in stack (robot/stack/builtin_components.cpp).
const Components& builtinComponents();

// A fresh registry holding the built-ins, for plugins to add to.
Components componentsWithBuiltins();

}  // namespace ab
