// `aislebench list metrics|planners|scenarios|components|keys`: the CSV's metric columns with
// unit, better direction and definition; the planners with optimality and determinism; the
// shipped scenarios by the names run takes; the components; every scenario key.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "batch/plugins/plugin_registry.hpp"
#include "batch/plugins/plugins.hpp"
#include "batch/results/build_info.hpp"
#include "robot/api/components.hpp"
#include "robot/api/input_error.hpp"
#include "robot/planning/planner_registry.hpp"
#include "sim/scenario/key_reference.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/scenario_name.hpp"
#include "sim/scenario/yaml_reader.hpp"
#include "sim/score/metrics.hpp"
#include "tool/commands.hpp"
#include "tool/python_plugins.hpp"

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

// One line per shipped scenario: its name (what run takes), configs x episodes, its file in the
// shipped directory and what it is for (the file's first comment line). A file that does not
// load is listed with its error instead (listing should not fail because of one bad file).
std::vector<std::string> describe(const std::string& dir, const std::string& name) {
  const std::string file = name + ".yaml";
  const std::string path = (std::filesystem::path(dir) / file).string();
  try {
    const ScenarioSet set = loadScenario(path);
    const int episodes = set.configs.empty() ? 0 : set.configs.front().episodes;
    return {name, std::to_string(set.configs.size()) + " x " + std::to_string(episodes),
            name == "grocery" ? file + " (built in: run with no SCENARIO)" : file};
  } catch (const std::exception& e) {
    return {name, "-", file + "  (invalid) " + e.what()};
  }
}

// Relative names only, so the listing reads the same for every checkout and prefix.
int listScenarios() {
  const std::string dir = scenarioDir();
  std::vector<std::vector<std::string>> rows = {{"NAME", "CONFIGS x EPISODES", "FILE"}};
  for (const std::string& name : shippedScenarioNames(dir)) rows.push_back(describe(dir, name));
  printTable(rows);
  std::cout << "\nThe files are in the shipped scenario directory (scenarios/ in the source tree, "
               "PREFIX/share/aislebench/scenarios when installed).\n";
  if (rows.size() == 1) std::cerr << "aislebench: no scenario files in " << dir << "\n";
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
               "(control.*, mapping.*, planner.*, ...): 'aislebench list keys control' lists "
               "them with type, unit, default and range.\n";
  if (params.size() > 1) {
    std::cout << "\nComponent parameters:\n";
    printTable(params);
  }
  return kExitOk;
}

// Every scenario key (or those under `prefix`) with type, unit, default, range and meaning,
// from the schema tables the loader validates against.
int listKeys(const std::string& prefix) {
  const std::vector<KeyInfo> keys = keyReference(prefix);
  if (keys.empty()) {
    // Suggest among the keys' first parts as deep as the prefix (robot.whels: robot.wheels).
    const auto depth = std::count(prefix.begin(), prefix.end(), '.');
    std::vector<std::string> all;
    for (const KeyInfo& k : keyReference()) {
      std::size_t end = 0;
      for (long d = 0; d <= depth && end != std::string::npos; ++d)
        end = k.key.find('.', end == 0 && d == 0 ? 0 : end + 1);
      all.push_back(k.key.substr(0, end));
    }
    const std::string hint = nearest(prefix, all);
    throw InputError("list keys", 0, prefix,
                     "no scenario key is or starts with this" +
                         (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)") +
                         "; 'aislebench list keys' lists them all");
  }
  std::vector<std::vector<std::string>> rows = {
      {"KEY", "TYPE", "UNIT", "DEFAULT", "RANGE", "MEANING"}};
  const auto dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  for (const KeyInfo& k : keys)
    rows.push_back({k.key, k.type, dash(k.unit), dash(k.default_text), dash(k.range), k.meaning});
  printTable(rows);
  return kExitOk;
}

// `list` alone: what can be listed, one line each, from the option's own "a | b | c" text.
int listListables(const CLI::Option& what) {
  const std::vector<std::pair<std::string, std::string>> known = {
      {"metrics", "the result CSV's metric columns: unit, better direction, definition"},
      {"planners", "the path planners: OMPL name, optimality, determinism"},
      {"scenarios", "the built-in store and the shipped scenario files, by the names run takes"},
      {"components", "the registered components and their parameters"},
      {"keys", "every scenario key: type, unit, default, range, meaning (list keys PREFIX: some)"}};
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
  CLI::App* sub = app.add_subcommand("list",
                                     "List the metric columns, planners, shipped scenarios, "
                                     "registered components or scenario keys");
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto prefix = std::make_shared<std::string>();
  sub->add_option("what", *what, "metrics | planners | scenarios | components | keys")
      ->check(CLI::IsMember({"metrics", "planners", "scenarios", "components", "keys"}));
  sub->add_option("prefix", *prefix,
                  "With keys: only the keys under this one (control, robot.wheels)");
  sub->add_option("--plugin", *plugins, "With components: also list what this plugin adds")
      ->type_name("LIB.so");
  return {sub, [what, sub, plugins, prefix] {
            if (!prefix->empty() && *what != "keys")
              throw InputError("list " + *what, 0, *prefix, "a prefix goes with 'list keys' only");
            if (what->empty()) return listListables(*sub->get_option("what"));
            if (*what == "metrics") return listMetrics();
            if (*what == "planners") return listPlanners();
            if (*what == "components") return listComponents(*plugins);
            if (*what == "keys") return listKeys(*prefix);
            return listScenarios();
          }};
}

}  // namespace ab::cli
