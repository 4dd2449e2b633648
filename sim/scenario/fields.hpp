// The scenario schema as tables of fields: one entry per YAML key, bound to the struct member it
// fills. The same tables parse files, check --set and matrix keys, apply per-episode draws and
// write the canonical text behind the digest, so no key is described twice.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/value_aliases.hpp"
#include "sim/scenario/yaml_reader.hpp"

namespace ab {

struct Field {
  std::string key;  // full dotted key, e.g. "robot.wheels.tau_left_s" or "world.walls[2].size_m"
  std::function<void(const YAML::Node&, const Reader&)> read;  // parse, check, store
  std::function<std::string()> text;                           // canonical text of the value
  bool required = false;   // only inside list entries (a wall needs its size)
  double* real = nullptr;  // numeric robot keys: where a per-episode draw lands
  int* integer = nullptr;
  Check check;  // the range for numbers, for reads and draws alike
  // What the key takes and, for names, the allowed ones: `aislebench list keys` prints them.
  std::string type;
  std::string choices;  // "a | b | c" for an enum, "" otherwise
};
using Table = std::vector<Field>;

// Leaf builders. `drawable`: the key may be given as {uniform: [lo, hi]} (robot keys).
Field realField(std::string key, double& ref, Check check, bool drawable = false);
Field intField(std::string key, int& ref, Check check, bool drawable = false);
Field boolField(std::string key, bool& ref);
Field seedField(std::string key, std::uint64_t& ref);
Field textField(std::string key, std::string& ref);
Field realsField(std::string key, std::vector<double>& ref, Check check);  // non-empty list
// A component's parameters, {name: number, ...}: stored as written (each name's line recorded
// under key.name) and checked against the component's schema after parsing. Its Field::type is
// kComponentParamsType (how the loader knows key.name is one parameter).
inline constexpr const char* kComponentParamsType = "map of name: number";
Field componentParamsField(std::string key, ComponentParams& ref);
template <std::size_t N>
Field arrayField(std::string key, std::array<double, N>& ref, Check check);
// A name from one of the robot software's tables (mapping.rule, arm.strategy): the text, which
// must be one of `names`; an unknown one is an error listing them.
Field nameField(std::string key, std::string& ref, std::vector<std::string> names);
// An enum spelled as text.
template <class E>
Field enumField(std::string key, E& ref, std::vector<std::pair<std::string, E>> names);

// Section tables, bound to `s`.
Table robotFields(RobotParams& robot);  // keys "robot.*"
Table worldFields(World& world);        // keys "world.*"
Table scenarioFields(Scenario& s);      // every key of a scenario file, robot and world included
Table cameraFields(CameraSim& c);       // keys "robot.sensors.camera.*" (part of robotFields)
Table perceptionFields(PerceptionParams& p);  // "perception.*"
Table mappingFields(MappingParams& m, LocalizationParams& l, ExplorationParams& e);
Table plannerFields(PlannerParams& p);                     // "planner.*"
Table armFields(ArmParams& a, ArmPhysicsParams& physics);  // "arm.*"

// Entries of one list in world: (bound to one element, keys prefixed by e.g. "world.walls[0]").
Table boxFields(BoxObstacle& b, const std::string& prefix);
Table shelfFields(ShelfUnit& u, const std::string& prefix);
Table blockFields(Block& b, const std::string& prefix);
Table itemFields(Item& it, const std::string& prefix);

const Field* findField(const Table& table, const std::string& key);
// True when `key` names a group of keys (a prefix of some key followed by '.').
bool isGroup(const Table& table, const std::string& key);
// The names directly under `prefix` ("" = top level), for suggestions.
std::vector<std::string> childNames(const Table& table, const std::string& prefix);

// ---- template definitions ----

template <std::size_t N>
Field arrayField(std::string key, std::array<double, N>& ref, Check check) {
  Field f;
  f.key = key;
  f.check = check;
  f.type = "list of " + std::to_string(N) + " numbers";
  f.read = [&ref, key, check](const YAML::Node& n, const Reader& r) {
    const std::vector<double> v = r.reals(n, key, check, N);
    for (std::size_t i = 0; i < N; ++i) ref[i] = v[i];
  };
  f.text = [&ref] {
    std::string s = "[";
    for (std::size_t i = 0; i < N; ++i) {
      if (i) s += ',';
      s += numberText(ref[i]);  // piece by piece: GCC 12 warns (-Wrestrict) on a + chain here
    }
    return s + "]";
  };
  return f;
}

template <class E>
Field enumField(std::string key, E& ref, std::vector<std::pair<std::string, E>> names) {
  Field f;
  f.key = key;
  f.type = "name";
  for (const auto& [name, value] : names) f.choices += (f.choices.empty() ? "" : " | ") + name;
  f.read = [&ref, key, names](const YAML::Node& n, const Reader& r) {
    const std::string s = r.text(n, key);
    std::string allowed;
    for (const auto& [name, value] : names) {
      if (name == s) {
        ref = value;
        return;
      }
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
    const std::string old = aliasesOf(key);
    r.fail(n, key,
           "unknown value '" + s + "'; allowed: " + allowed +
               (old.empty() ? std::string() : " (old spellings: " + old + ")"));
  };
  f.text = [&ref, names] {
    for (const auto& [name, value] : names) {
      if (value == ref) return name;
    }
    return std::string("?");
  };
  return f;
}

}  // namespace ab
