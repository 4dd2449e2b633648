// Reading YAML values for the scenario loader: where a node came from (file line or --set),
// strict scalar conversions and range checks, each failure an InputError naming file:line:key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace ab {

// An allowed numeric range. Open bounds let "positive" and "0 < ratio" be said exactly.
struct Check {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;
  bool hi_open = false;

  bool ok(double v) const;
  std::string describe() const;  // e.g. "> 0", "in [0, 1]"
};
Check anyValue();
Check positive();     // > 0
Check nonNegative();  // >= 0
Check probability();  // in [0, 1]
Check atLeast(double lo);
Check closed(double lo, double hi);

// Where a value was written: file and line, for the error messages of checks made after parsing.
struct Location {
  std::string file;
  int line = 0;
};

// Where a subtree came from when it is not the main file: a --set value (no lines) or a base
// file (its own lines).
struct Origin {
  std::string file;
  bool has_lines = true;
};

// The state shared by one parse: the source name, the subtrees that came from elsewhere (so
// their errors name "--set" or the base file), the draws found so far and where each key was read.
struct ParseState {
  std::string file;
  std::vector<std::pair<YAML::Node, Origin>> origins;  // first match wins
  std::vector<ParamDraw> draws;
  std::map<std::string, Location> locations;

  Location where(const std::string& key) const;  // {file, 0} for keys the file does not set
};

// A view of the parse positioned at one subtree, with that subtree's origin.
class Reader {
 public:
  explicit Reader(ParseState& state) : state_(&state), origin_{state.file, true} {}

  // The reader for a child node: switches origin when the child was registered in `origins`.
  Reader child(const YAML::Node& node) const;

  std::string file() const;
  int line(const YAML::Node& node) const;  // 1-based; 0 for --set values and created nodes
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const;

  double real(const YAML::Node& node, const std::string& key, const Check& check) const;
  int integer(const YAML::Node& node, const std::string& key, const Check& check) const;
  std::uint64_t unsignedInt(const YAML::Node& node, const std::string& key) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  std::string text(const YAML::Node& node, const std::string& key) const;
  // A sequence of exactly `n` numbers (n = 0: any non-empty length).
  std::vector<double> reals(const YAML::Node& node, const std::string& key, const Check& check,
                            std::size_t n) const;

  void addDraw(ParamDraw draw) const { state_->draws.push_back(std::move(draw)); }
  void record(const std::string& key, const YAML::Node& node) const;

 private:
  ParseState* state_;
  Origin origin_;
};

// Shortest round-trip decimal text of a number (locale independent; canonical for digests).
std::string numberText(double v);

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ab
