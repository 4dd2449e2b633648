// Loading the command line's scenario and picking one episode; see command_scenario.hpp.
#include "tool/command_scenario.hpp"

#include "batch/results/build_info.hpp"
#include "batch/results/file_io.hpp"
#include "robot/api/input_error.hpp"
#include "sim/scenario/scenario_name.hpp"
#include "tool/python_plugins.hpp"

namespace ab::cli {

CommandScenario loadCommandScenario(const ScenarioArgs& args, LoadOptions load,
                                    const std::string* yaml_text) {
  for (const std::string& set : args.sets) load.overrides.push_back(parseOverride(set));
  CommandScenario loaded{std::make_unique<PluginRegistry>(), {}};
  enablePythonPlugins(*loaded.registry);
  for (const std::string& path : args.plugins) loaded.registry->load(path);
  loaded.registry->bind(load);
  if (yaml_text) {
    loaded.set = loadScenarioText(*yaml_text, args.scenario, load);
    return loaded;
  }
  const std::string file = resolveScenario(args.scenario, scenarioDir());
  // A missing or unreadable file is bad input (exit 2) whatever the loader makes of it.
  if (!file.empty()) (void)readTextFile(file);
  loaded.set = loadScenario(file, load);
  return loaded;
}

const Scenario& pickEpisode(const ScenarioSet& set, int config, int episode) {
  const int configs = static_cast<int>(set.configs.size());
  if (config < 0 || config >= configs)
    throw InputError("--config", 0, "",
                     "config " + std::to_string(config) + " is beyond the scenario's " +
                         std::to_string(configs) + " configurations (0.." +
                         std::to_string(configs - 1) + ")");
  const Scenario& s = set.configs[static_cast<std::size_t>(config)];
  if (episode < 0 || episode >= s.episodes)
    throw InputError("--episode", 0, "",
                     "episode " + std::to_string(episode) + " is beyond the scenario's " +
                         std::to_string(s.episodes) + " episodes (0.." +
                         std::to_string(s.episodes - 1) + ")");
  return s;
}

}  // namespace ab::cli
