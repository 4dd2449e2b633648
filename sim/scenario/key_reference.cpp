// The key reference from the schema tables; see key_reference.hpp.
#include "sim/scenario/key_reference.hpp"

#include <array>

#include "robot/api/components.hpp"
#include "sim/scenario/fields.hpp"

namespace ab {
namespace {

// The world lists and the table of one entry, bound to a scratch element.
struct WorldEntries {
  BoxObstacle box;
  ShelfUnit shelf;
  Block block;
  Item item;
  Table entries(const std::string& list) {
    const std::string p = list + "[]";
    if (list == "world.walls" || list == "world.tables") return boxFields(box, p);
    if (list == "world.shelves") return shelfFields(shelf, p);
    if (list == "world.blocks") return blockFields(block, p);
    if (list == "world.items") return itemFields(item, p);
    return {};
  }
};

std::string shortened(std::string text) {
  constexpr std::size_t kMax = 40;  // long defaults (routes, world lists) are in the files
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

bool under(const std::string& key, const std::string& prefix) {
  return prefix.empty() || key == prefix ||
         (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
          (key[prefix.size()] == '.' || key[prefix.size()] == '['));
}

// A key that names a registered component: "name", with the built-ins' names when they are few
// (the planners are many: `list components` has them all, a plugin's too).
std::string componentChoices(const std::string& key) {
  constexpr std::size_t kMaxListed = 6;
  std::string choices;
  forEachTable(builtinComponents(), [&](const TableKeys& keys, const auto& table) {
    if (key != keys.name_key) return;
    if (table.entries().size() > kMaxListed) {
      choices = "a registered name (list components)";
      return;
    }
    for (const auto& e : table.entries()) choices += (choices.empty() ? "" : " | ") + e.name;
  });
  return choices;
}

KeyInfo infoOf(const Field& f) {
  KeyInfo info;
  info.key = f.key;
  info.type = f.type;
  info.unit = unitOfKey(f.key);
  info.default_text = shortened(f.text());
  const std::string registered = componentChoices(f.key);
  if (!registered.empty()) {
    info.type = "name";
    info.range = registered;
  } else if (!f.choices.empty()) {
    info.range = f.choices;
  } else if (f.type.find("number") != std::string::npos) {
    const std::string range = f.check.describe();
    info.range = range == "any number" ? "" : range;
  }
  info.meaning = std::string(keyMeaning(f.key));
  return info;
}

}  // namespace

std::string unitOfKey(std::string_view key) {
  // Longest suffix first: _rad_s before _s, _n_per_m before _m.
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 15> kUnits{{
      {"_n_per_m_s", "N s/m"},
      {"_n_per_m", "N/m"},
      {"_kg_m2", "kg m^2"},
      {"_rad_s2", "rad/s^2"},
      {"_rad_s", "rad/s"},
      {"_m_s2", "m/s^2"},
      {"_m_s", "m/s"},
      {"_rad", "rad"},
      {"_deg", "deg"},
      {"_hz", "Hz"},
      {"_kg", "kg"},
      {"_px", "px"},
      {"_n", "N"},
      {"_m", "m"},
      {"_s", "s"},
  }};
  const std::size_t dot = key.rfind('.');
  const std::string_view leaf = dot == std::string_view::npos ? key : key.substr(dot + 1);
  for (const auto& [suffix, unit] : kUnits)
    if (leaf.size() > suffix.size() && leaf.substr(leaf.size() - suffix.size()) == suffix)
      return std::string(unit);
  return "";
}

std::vector<KeyInfo> keyReference(const std::string& prefix) {
  Scenario defaults;  // the tables bind to it; text() reads the defaults
  WorldEntries scratch;
  std::vector<KeyInfo> keys;
  for (const Field& f : scenarioFields(defaults)) {
    if (under(f.key, prefix)) keys.push_back(infoOf(f));
    for (const Field& e : scratch.entries(f.key)) {
      if (!under(e.key, prefix)) continue;
      KeyInfo info = infoOf(e);
      info.default_text = e.required ? "(required)" : info.default_text;
      keys.push_back(std::move(info));
    }
  }
  return keys;
}

}  // namespace ab
