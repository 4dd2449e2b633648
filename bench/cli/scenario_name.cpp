// Resolving a scenario argument; see scenario_name.hpp.
#include "bench/cli/scenario_name.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/robot/input_error.hpp"
#include "core/scenario/load.hpp"
#include "core/scenario/value_aliases.hpp"

namespace ab::cli {
namespace {

namespace fs = std::filesystem;

// The scenario's name field, or "" when the file does not load (list shows those as invalid).
std::string nameOf(const std::string& path) {
  try {
    const ScenarioSet set = loadScenario(path);
    return set.configs.empty() ? "" : set.configs.front().name;
  } catch (const std::exception&) {
    return "";
  }
}

std::vector<fs::path> shippedFiles(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::string resolveScenario(const std::string& argument, const std::string& shipped_dir) {
  if (argument.empty() || fs::exists(argument)) return argument;
  // A shipped scenario's old path or name (seed-waypoints) is the renamed file.
  if (const std::string renamed = renamedScenarioPath(argument); renamed != argument)
    return renamed;
  const std::vector<fs::path> files = shippedFiles(shipped_dir);
  // A path-like argument (with a directory or an extension) names a file that is missing.
  const bool path_like =
      argument.find('/') != std::string::npos || fs::path(argument).has_extension();
  if (!path_like) {
    const std::string stem = canonicalValue(kScenarioNameKey, argument);
    for (const fs::path& f : files)
      if (f.stem() == stem) return f.string();
    std::vector<std::string> matches;
    for (const fs::path& f : files)
      if (nameOf(f.string()) == argument) matches.push_back(f.string());
    if (matches.size() == 1) return matches.front();
    if (matches.empty() && nameOf("") == argument) return "";
    if (matches.size() > 1) {
      std::string list;
      for (const std::string& m : matches) list += (list.empty() ? "" : ", ") + m;
      throw InputError(
          argument, 0, "",
          "several shipped scenarios have this name: " + list + "; give the file instead");
    }
  }
  std::string names;
  for (const fs::path& f : files) names += (names.empty() ? "" : ", ") + f.stem().string();
  throw InputError(argument, 0, "",
                   "no such file" +
                       std::string(path_like ? "" : ", and no shipped scenario has this name") +
                       " (shipped: " + names + "; 'aislebench list scenarios' shows them)");
}

}  // namespace ab::cli
