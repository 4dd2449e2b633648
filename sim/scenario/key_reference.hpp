// The reference of every scenario key (`aislebench list keys`): type, unit, default, range and
// one line of meaning. Keys, types, defaults and ranges come from the schema tables that parse
// and validate the files, so the reference cannot drift from what the loader accepts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ab {

struct KeyInfo {
  std::string key;           // dotted; a world list's entry keys as world.walls[].size_m
  std::string type;          // number, whole number, true | false, name, list of 2 numbers, ...
  std::string unit;          // from the key's unit suffix (_m, _rad_s, ...); "" when none
  std::string default_text;  // the value a file that does not set the key gets
  std::string range;         // "> 0", "in [0, 1]", the allowed names; "" when any
  std::string meaning;
};

// Every key, in schema order. With `prefix` only those equal to it or under it ("control",
// "robot.wheels").
std::vector<KeyInfo> keyReference(const std::string& prefix = "");

// The unit a key's name carries (robot.wheels.tau_left_s: s), "" when none.
std::string unitOfKey(std::string_view key);

// The meaning line of a key, "" when it has none (key_meanings.cpp), and every key that has one.
std::string_view keyMeaning(std::string_view key);
std::vector<std::string_view> describedKeys();

}  // namespace ab
