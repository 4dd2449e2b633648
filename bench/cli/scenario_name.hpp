// What `run` and `render` accept as SCENARIO: a YAML file path, or a shipped scenario by the
// NAME `aislebench list scenarios` prints or by its file name without .yaml (ci, autonomous).
#pragma once

#include <string>

namespace ab::cli {

// The file to load ("" = the built-in store, which `list scenarios` names too). An argument
// that is neither an existing path nor a shipped scenario is bad input (InputError naming it
// and the shipped names).
// `shipped_dir` is where the shipped scenarios live (the tool passes scenarioDir()).
std::string resolveScenario(const std::string& argument, const std::string& shipped_dir);

}  // namespace ab::cli
