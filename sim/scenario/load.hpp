// Reading scenario files: YAML -> validated, matrix-expanded ScenarioSet. Every problem is an
// InputError naming file, line and key; unknown keys are errors.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/api/input_error.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// One `--set a.b.c=value` from the command line; value is parsed as YAML (so lists work).
struct Override {
  std::string key;
  std::string value;
};

// Parses "a.b.c=value"; throws InputError(file "--set", line 0, key) when malformed.
Override parseOverride(const std::string& text);

struct LoadOptions {
  std::vector<Override> overrides;    // applied in order, after the file, before the matrix
  std::optional<std::uint64_t> seed;  // --seed wins over the file's seed
  std::optional<int> episodes;        // -n wins over the file's episodes
  // The registry component names and parameters are checked against (nullptr: the built-ins).
  // It must outlive the loaded scenarios.
  const Components* components = nullptr;
  // Loads one library of the scenario's `plugins:` list into `components` (the caller's
  // registry; batch/plugins/plugins.hpp). Called once per listed path, a relative one taken from
  // the directory of the file that lists it, before any configuration is parsed. Without it, a
  // scenario that lists plugins is an error.
  std::function<void(const std::string& path)> load_plugin;
};

// path empty = the built-in grocery store (scenarios/grocery.yaml compiled into the tool).
//
// Order of resolution: the file (with its `base: other.yaml` chain merged in: keys the file does
// not set come from the base, maps merge key by key, lists and `matrix` are replaced whole; a
// relative base path is relative to the including file; `base: builtin` is the compiled-in
// store), then the --set overrides in order, then
// each matrix combination (configurations in the cartesian product in file order, last key
// fastest), then --seed / -n. Each configuration is then parsed and validated on its own.
//
// ScenarioSet::digest identifies the TASK being measured, not the robot: 16 hex digits of 64-bit
// FNV-1a over the canonical "key=value" text (sim/scenario/digest.hpp) of each configuration's
// seed and its world, mission, sim, score and randomize keys (block layout and start jitter;
// the per-episode robot draws are robot settings and excluded), distinct texts only, in order.
// So runs that differ only in robot, control or odometry settings, episode count or a sweep
// over those keys share a digest; any change to the store, the route, the steps or the scoring
// changes it.
ScenarioSet loadScenario(const std::string& path, const LoadOptions& options = {});

// Parses YAML text as if read from `source_name` (tests, the built-in store).
ScenarioSet loadScenarioText(const std::string& yaml_text, const std::string& source_name,
                             const LoadOptions& options = {});

// The text of scenarios/grocery.yaml as compiled into the tool.
std::string_view builtinGroceryYaml();

}  // namespace ab
