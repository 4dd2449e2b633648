// What `run`, `render`, `replay` and `reach` share: the scenario named on the command line
// loaded with its --set overrides and plugins (the registry they fill outlives the scenarios),
// and one episode of it picked by --config and --episode, with the same errors for all four.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "batch/plugins/plugin_registry.hpp"
#include "sim/scenario/load.hpp"

namespace ab::cli {

// The command line's scenario arguments.
struct ScenarioArgs {
  std::string scenario;              // a file, a shipped name, or "" (the built-in store)
  std::vector<std::string> sets;     // --set a.b.c=value, applied after `load.overrides`
  std::vector<std::string> plugins;  // --plugin FILE
};

struct CommandScenario {
  std::unique_ptr<PluginRegistry> registry;  // the built-ins and the plugins' parts
  ScenarioSet set;
};

// Loads `args.scenario` (a shipped name resolved; a missing file is bad input) with `load`'s
// options and overrides, then the --set ones. With `yaml_text`, that text is the scenario
// (a Webots world converted), read as if from `args.scenario`.
CommandScenario loadCommandScenario(const ScenarioArgs& args, LoadOptions load = {},
                                    const std::string* yaml_text = nullptr);

// Configuration `config` of `set` with episode `episode` in range, else an InputError naming
// --config or --episode and the range.
const Scenario& pickEpisode(const ScenarioSet& set, int config, int episode);

}  // namespace ab::cli
