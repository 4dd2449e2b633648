// The alias tables of scenario values and keys; see value_aliases.hpp. The old spellings named
// the reference project's methods by "seed", which also means a random seed everywhere else.
#include "sim/scenario/value_aliases.hpp"

#include <array>
#include <filesystem>

namespace ab {
namespace {

constexpr std::array<ValueAlias, 7> kAliases{{
    // The reference project's occupancy rule: every lidar hit adds to its cell, capped.
    {"mapping.rule", "seed", "hit_count"},
    // The reference project's smoother: drops a waypoint that makes no progress to the goal.
    {"planner.smoother", "seed", "goal_progress"},
    // The reference project's detector: a fixed RGB box around the targets' yellow.
    {"perception.detector", "seed", "rgb_box"},
    // The reference project's run: its waypoints, presets and wheel lag.
    {kScenarioNameKey, "seed-waypoints", "reference-waypoints"},
    // The name fields these files had, when a shipped scenario went by two names.
    {kScenarioNameKey, "grocery-ci", "ci"},
    {kScenarioNameKey, "grocery-autonomous", "autonomous"},
    {kScenarioNameKey, "grocery-planners", "planners"},
}};

constexpr std::array<KeyAlias, 1> kKeyAliases{{
    // The hit-count rule's constants, once named after the reference project.
    {"mapping.seed", "mapping.hit_count"},
}};

}  // namespace

std::span<const ValueAlias> valueAliases() { return kAliases; }

std::span<const KeyAlias> keyAliases() { return kKeyAliases; }

std::string canonicalKey(std::string_view key) {
  for (const KeyAlias& a : kKeyAliases) {
    if (key.substr(0, a.alias.size()) != a.alias) continue;
    const std::string_view rest = key.substr(a.alias.size());
    if (rest.empty() || rest.front() == '.') return std::string(a.name) + std::string(rest);
  }
  return std::string(key);
}

std::string canonicalValue(std::string_view key, std::string_view value) {
  for (const ValueAlias& a : kAliases) {
    if (a.key == key && a.alias == value) return std::string(a.name);
  }
  return std::string(value);
}

std::string renamedScenarioPath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty() || fs::exists(path, ec)) return path;
  const fs::path p(path);
  const std::string stem = canonicalValue(kScenarioNameKey, p.stem().string());
  if (stem == p.stem().string()) return path;
  const fs::path renamed = p.parent_path() / (stem + p.extension().string());
  return fs::exists(renamed, ec) ? renamed.string() : path;
}

std::string aliasesOf(std::string_view key) {
  std::string out;
  for (const ValueAlias& a : kAliases) {
    if (a.key != key) continue;
    out += (out.empty() ? "" : ", ") + std::string(a.alias) + " = " + std::string(a.name);
  }
  return out;
}

}  // namespace ab
