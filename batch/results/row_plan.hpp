// Which (config, episode) rows a run computes: all of them in (config, episode) order, one
// shard of them (--shard K/N) or one episode of every config (--episode K).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace ab {

struct RowRef {
  int config = 0;
  int episode = 0;
  friend bool operator==(const RowRef&, const RowRef&) = default;
};

// --shard K/N: the rows whose global index i (position in allRows) has i % N == K - 1.
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  friend bool operator==(const Shard&, const Shard&) = default;
};

struct RowSelection {
  Shard shard;                 // 1/1 = every row
  std::optional<int> episode;  // --episode K: only rows with this (0-based) episode index
};

// Parses "K/N" with 1 <= K <= N; throws InputError("--shard", 0, "", ...) otherwise.
Shard parseShard(const std::string& text);

// Every row of the set, config-major: config 0 episodes 0..n-1, then config 1, ... Episodes are
// numbered from 0, as the CSV's episode column and --episode count them.
std::vector<RowRef> allRows(const ScenarioSet& set);

// The rows a selection keeps, in allRows order. Throws InputError when --episode K names an
// episode no config has, or the shard is malformed.
std::vector<RowRef> selectRows(const ScenarioSet& set, const RowSelection& selection);

}  // namespace ab
