// What `run`, `render`, `replay` and `reach` accept as SCENARIO: a YAML file path, or a shipped
// scenario by its name, the file name without .yaml that `aislebench list scenarios` prints
// (ci, reference-waypoints). One set of names for the list, the lookup and its errors.
#pragma once

#include <string>
#include <vector>

namespace ab {

// The shipped scenarios' names in `shipped_dir` (the stems of its .yaml files), sorted.
std::vector<std::string> shippedScenarioNames(const std::string& shipped_dir);

// The file to load ("" = the built-in store). An argument that is neither an existing path nor
// a shipped name (or an old spelling of one) is bad input: an InputError naming it, the nearest
// shipped name when one is close ("did you mean") and the shipped names.
// `shipped_dir` is where the shipped scenarios live (the tool passes scenarioDir()).
std::string resolveScenario(const std::string& argument, const std::string& shipped_dir);

}  // namespace ab
