// `aislebench merge`: shard CSVs -> one CSV byte-identical to the unsharded run. Headers must
// match; rows are sorted by (config, episode); a duplicate or missing row is an InputError.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/results/csv_reader.hpp"
#include "batch/results/row_plan.hpp"

namespace ab {

// Merges parsed shards. `expected` lists every row the merged file must have (from the shard
// manifests); without it, configs 0..max and, per config, episodes 0..max must all be present.
std::string mergeResultTables(const std::vector<CsvTable>& shards,
                              const std::optional<std::vector<RowRef>>& expected);

// Reads the shard CSVs and, when every shard has one, their manifests (SHARD.csv.json): they
// must agree on scenario digest, configs and episodes, and their shards must cover 1..N once
// each. Writes `output` atomically, and a merged manifest beside it when the shards had them.
void mergeResultFiles(const std::vector<std::string>& inputs, const std::string& output,
                      const std::vector<std::string>& command_line);

}  // namespace ab
