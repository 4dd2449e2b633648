// `aislebench list metrics|planners|scenarios|components`: the CSV's metric columns with unit,
// better direction and definition; the planners with optimality and determinism; the built-in
// scenario and the scenario files shipped in the source tree.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench/cli/build_info.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/python_plugins.hpp"
#include "core/batch/plugin_registry.hpp"
#include "core/batch/plugins.hpp"
#include "core/planning/planner_registry.hpp"
#include "core/robot/components.hpp"
#include "core/robot/input_error.hpp"
#include "core/scenario/load.hpp"
#include "core/score/metrics.hpp"

namespace ab::cli {
namespace {

std::string betterName(Better better) {
  switch (better) {
    case Better::Higher:
      return "higher";
    case Better::Lower:
      return "lower";
    case Better::Neither:
      return "-";
  }
  return "-";
}

void printTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], row[i].size());
    }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(width[i] - row[i].size() + 2, ' ');
    }
    std::cout << line << "\n";
  }
}

int listMetrics() {
  std::vector<std::vector<std::string>> rows = {{"NAME", "UNIT", "BETTER", "DEFINITION"}};
  for (const MetricInfo& m : metricRegistry())
    rows.push_back({std::string(m.name), std::string(m.unit), betterName(m.better),
                    std::string(m.definition)});
  printTable(rows);
  return kExitOk;
}

int listPlanners() {
  std::vector<std::vector<std::string>> rows = {
      {"NAME", "OMPL", "ASYMPTOTICALLY_OPTIMAL", "DETERMINISTIC", "NOTE"}};
  for (const PlannerInfo& p : plannerRegistry())
    rows.push_back({std::string(p.name), std::string(p.ompl_name),
                    p.asymptotically_optimal ? "yes" : "no",
                    p.deterministic ? "yes" : "no (refused)", std::string(p.note)});
  printTable(rows);
  return kExitOk;
}

// One line per scenario: name, configs x episodes, where it comes from. A file that does not
// load is listed with its error instead (listing should not fail because of one bad file).
std::vector<std::string> describe(const std::string& path, const std::string& shown) {
  try {
    const ScenarioSet set = loadScenario(path);
    const std::string name = set.configs.empty() ? "" : set.configs.front().name;
    const int episodes = set.configs.empty() ? 0 : set.configs.front().episodes;
    return {name, std::to_string(set.configs.size()) + " x " + std::to_string(episodes), shown};
  } catch (const std::exception& e) {
    return {"(invalid)", "-", shown + "  " + e.what()};
  }
}

int listScenarios() {
  std::vector<std::vector<std::string>> rows = {{"NAME", "CONFIGS x EPISODES", "SOURCE"}};
  rows.push_back(describe("", "built-in (aislebench run with no SCENARIO)"));
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scenarioDir(), ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml"))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());  // directory order is not stable across systems
  for (const std::string& file : files) rows.push_back(describe(file, file));
  printTable(rows);
  if (ec) std::cerr << "aislebench: cannot read " << scenarioDir() << ": " << ec.message() << "\n";
  return kExitOk;
}

// Every registered component: kind, name, where it comes from, its one-line summary and its
// own parameters (<section>.params.NAME) with unit, default and range.
int listComponents(const std::vector<std::string>& plugin_paths) {
  PluginRegistry registry;  // libraries and .py files, as run loads them
  enablePythonPlugins(registry);
  for (const std::string& path : plugin_paths) registry.load(path);
  const Components& components = registry.components();
  std::vector<std::vector<std::string>> rows = {{"KIND", "NAME", "FROM", "WHAT"}};
  std::vector<std::vector<std::string>> params = {
      {"COMPONENT", "PARAMETER", "UNIT", "DEFAULT", "RANGE", "MEANING"}};
  const auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  forEachTable(components, [&](const TableKeys& keys, const auto& table) {
    for (const auto& e : table.entries()) {
      rows.push_back(
          {std::string(keys.kind) + " (" + keys.name_key + ")", e.name, e.origin, e.summary});
      for (const ParamSpec& p : e.params)
        params.push_back({e.name, std::string(keys.params_key) + "." + p.name,
                          p.unit.empty() ? "-" : p.unit, number(p.default_value),
                          "[" + number(p.min) + ", " + number(p.max) + "]", p.meaning});
    }
  });
  printTable(rows);
  std::cout << "\nThe built-in components take their settings from their section's keys "
               "(control.*, mapping.*, planner.*, ...; `aislebench run --help`, "
               "scenarios/grocery.yaml).\n";
  if (params.size() > 1) {
    std::cout << "\nComponent parameters:\n";
    printTable(params);
  }
  return kExitOk;
}

// `list` alone: what can be listed, one line each, from the option's own "a | b | c" text.
int listListables(const CLI::Option& what) {
  const std::vector<std::pair<std::string, std::string>> known = {
      {"metrics", "the result CSV's metric columns: unit, better direction, definition"},
      {"planners", "the path planners: OMPL name, optimality, determinism"},
      {"scenarios", "the built-in store and the shipped scenario files, by the names run takes"},
      {"components", "the registered components and their parameters"}};
  std::vector<std::vector<std::string>> rows;
  std::string names = what.get_description();
  for (std::size_t start = 0; start < names.size();) {
    std::size_t end = names.find('|', start);
    if (end == std::string::npos) end = names.size();
    std::string name = names.substr(start, end - start);
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    std::string text;
    for (const auto& [k, v] : known)
      if (k == name) text = v;
    if (!name.empty()) rows.push_back({"  aislebench list " + name, text});
    start = end + 1;
  }
  std::cout << "What aislebench can list:\n";
  printTable(rows);
  return kExitOk;
}

}  // namespace

Command addListCommand(CLI::App& app, const Context&) {
  auto what = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "list", "List the metric columns, planners, shipped scenarios or registered components");
  auto plugins = std::make_shared<std::vector<std::string>>();
  sub->add_option("what", *what, "metrics | planners | scenarios | components")
      ->check(CLI::IsMember({"metrics", "planners", "scenarios", "components"}));
  sub->add_option("--plugin", *plugins, "With components: also list what this plugin adds")
      ->type_name("LIB.so");
  return {sub, [what, sub, plugins] {
            if (what->empty()) return listListables(*sub->get_option("what"));
            if (*what == "metrics") return listMetrics();
            if (*what == "planners") return listPlanners();
            if (*what == "components") return listComponents(*plugins);
            return listScenarios();
          }};
}

}  // namespace ab::cli
