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

// Old spellings of scenario keys: a key, or any key under it, renamed to the same place under
// `name` (mapping.seed.cap reads as mapping.hit_count.cap). Applied to file keys, --set and
// matrix keys; the swept column is named by the primary key.
struct KeyAlias {
  std::string_view alias;  // the old dotted key
  std::string_view name;   // the key it became
};
std::span<const KeyAlias> keyAliases();

// `key` with an old prefix replaced by the key it became; `key` itself when it has none.
std::string canonicalKey(std::string_view key);

}  // namespace ab
