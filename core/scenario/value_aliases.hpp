// Old spellings of scenario values that keep working: one table of (key, alias, primary name),
// applied wherever a value is read (file, base file, --set and matrix values alike) and by the
// scenario-name lookup of `run NAME`, so a script written with an old spelling stays valid and
// gives the same results as the primary name.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace ab {

struct ValueAlias {
  std::string_view key;    // dotted scenario key, or kScenarioNameKey for shipped file stems
  std::string_view alias;  // the accepted old spelling
  std::string_view name;   // the primary name it stands for
};

// The key under which shipped scenario file stems (`run NAME`, scenarios/NAME.yaml) have aliases.
inline constexpr std::string_view kScenarioNameKey = "scenario";

std::span<const ValueAlias> valueAliases();

// The primary name for `value` of `key`: `value` itself unless the table lists it as an alias.
std::string canonicalValue(std::string_view key, std::string_view value);

// A scenario file path whose stem is an old name (scenarios/seed-waypoints.yaml): the renamed
// file in the same directory when `path` is missing and that file exists; else `path`.
std::string renamedScenarioPath(const std::string& path);

// "seed = hit_count" style list of the aliases of `key` ("" when it has none), for messages.
std::string aliasesOf(std::string_view key);

}  // namespace ab
