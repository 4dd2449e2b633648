// Reading scenario files: YAML -> validated, matrix-expanded ScenarioSet. Every problem is an
// InputError naming file, line and key; unknown keys are errors.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/input_error.hpp"
#include "core/scenario/scenario.hpp"

namespace ab {

// One `--set a.b.c=value` from the command line; value is parsed as YAML (so lists work).
struct Override {
  std::string key;
  std::string value;
};

// Parses "a.b.c=value"; throws InputError(file "--set", line 0, key) when malformed.
Override parseOverride(const std::string& text);

struct LoadOptions {
  std::vector<Override> overrides;        // applied in order, after the file, before the matrix
  std::optional<std::uint64_t> seed;      // --seed wins over the file's seed
  std::optional<int> episodes;            // -n wins over the file's episodes
};

// path empty = the built-in grocery store (scenarios/grocery.yaml compiled into the tool).
ScenarioSet loadScenario(const std::string& path, const LoadOptions& options = {});

// Parses YAML text as if read from `source_name` (tests, the built-in store).
ScenarioSet loadScenarioText(const std::string& yaml_text, const std::string& source_name,
                             const LoadOptions& options = {});

// The text of scenarios/grocery.yaml as compiled into the tool.
std::string_view builtinGroceryYaml();

}  // namespace ab
