// Resolving a scenario argument; see scenario_name.hpp.
#include "sim/scenario/scenario_name.hpp"

#include <algorithm>
#include <filesystem>

#include "robot/api/input_error.hpp"
#include "sim/scenario/value_aliases.hpp"
#include "sim/scenario/yaml_reader.hpp"

namespace ab {

namespace fs = std::filesystem;

std::vector<std::string> shippedScenarioNames(const std::string& shipped_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(shipped_dir, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".yaml")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());  // directory order is not stable across systems
  return names;
}

std::string resolveScenario(const std::string& argument, const std::string& shipped_dir) {
  if (argument.empty() || fs::exists(argument)) return argument;
  // A shipped scenario's old path (scenarios/seed-waypoints.yaml) is the renamed file.
  if (const std::string renamed = renamedScenarioPath(argument); renamed != argument)
    return renamed;
  const std::vector<std::string> names = shippedScenarioNames(shipped_dir);
  // A path-like argument (with a directory or an extension) names a file that is missing.
  const bool path_like =
      argument.find('/') != std::string::npos || fs::path(argument).has_extension();
  std::string hint;
  if (!path_like) {
    // Old spellings (seed-waypoints, grocery-ci) read as the name they became.
    const std::string name = canonicalValue(kScenarioNameKey, argument);
    if (std::find(names.begin(), names.end(), name) != names.end())
      return (fs::path(shipped_dir) / (name + ".yaml")).string();
    hint = nearest(argument, names);
  } else {
    hint = nearest(fs::path(argument).stem().string(), names);
    if (!hint.empty()) hint = (fs::path(argument).parent_path() / (hint + ".yaml")).string();
    if (!hint.empty() && !fs::exists(hint)) hint.clear();
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(argument, 0, "",
                   "no such file" +
                       std::string(path_like ? "" : ", and no shipped scenario has this name") +
                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                       "; shipped: " + list + " ('aislebench list scenarios' shows them)");
}

}  // namespace ab
