// Merging shard CSVs and their manifests; see merge.hpp.
#include "batch/results/merge.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "batch/results/result_csv.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

using nlohmann::ordered_json;

int parseIndex(const CsvTable& table, std::size_t row, std::size_t column) {
  const std::string& text = table.rows[row][column];
  int value = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0)
    throw InputError(table.source, table.lines[row], table.header[column],
                     "expected a whole number >= 0, got '" + text + "'");
  return value;
}

struct Located {
  std::size_t shard = 0;
  std::size_t row = 0;
};

std::string where(const std::vector<CsvTable>& shards, const Located& at) {
  return shards[at.shard].source + ":" + std::to_string(shards[at.shard].lines[at.row]);
}

std::string rowName(RowRef ref) {
  return "config " + std::to_string(ref.config) + " episode " + std::to_string(ref.episode);
}

ordered_json readManifest(const std::string& csv_path) {
  const std::string path = manifestPath(csv_path);
  try {
    return ordered_json::parse(readTextFile(path));
  } catch (const ordered_json::exception& e) {
    throw InputError(path, 0, "", std::string("not a valid manifest: ") + e.what());
  }
}

// The rows the shards' manifests promise, after checking the shards belong together.
std::vector<RowRef> expectedRows(const std::vector<std::string>& inputs,
                                 const std::vector<ordered_json>& manifests) {
  const ordered_json& first = manifests.front();
  std::set<int> shard_indices;
  int shard_count = 0;
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    const ordered_json& m = manifests[i];
    const std::string path = manifestPath(inputs[i]);
    for (const char* key : {"scenario", "configs", "episode"}) {
      if (!m.contains(key)) throw InputError(path, 0, key, "missing from the manifest");
      if (m[key] != first[key])
        throw InputError(path, 0, key,
                         "differs from " + manifestPath(inputs.front()) +
                             "; these shards are not from the same run");
    }
    int index = 1, count = 1;
    if (m.contains("shard") && m["shard"].is_object()) {
      index = m["shard"].value("index", 1);
      count = m["shard"].value("count", 1);
    }
    if (i == 0) shard_count = count;
    if (count != shard_count)
      throw InputError(
          path, 0, "shard",
          "shard " + std::to_string(index) + "/" + std::to_string(count) +
              " does not split like the first shard (N = " + std::to_string(shard_count) + ")");
    if (!shard_indices.insert(index).second)
      throw InputError(
          path, 0, "shard",
          "shard " + std::to_string(index) + "/" + std::to_string(count) + " given twice");
  }
  for (int k = 1; k <= shard_count; ++k)
    if (!shard_indices.count(k))
      throw InputError(inputs.front(), 0, "shard",
                       "shard " + std::to_string(k) + "/" + std::to_string(shard_count) +
                           " is missing from the merge");
  std::optional<int> only_episode;
  if (first["episode"].is_number_integer()) only_episode = first["episode"].get<int>();
  std::vector<RowRef> rows;
  for (const ordered_json& config : first["configs"]) {
    const int c = config.value("config", 0);
    const int episodes = config.value("episodes", 0);
    for (int e = 0; e < episodes; ++e)
      if (!only_episode || e == *only_episode) rows.push_back({c, e});
  }
  return rows;
}

}  // namespace

std::string mergeResultTables(const std::vector<CsvTable>& shards,
                              const std::optional<std::vector<RowRef>>& expected) {
  if (shards.empty()) throw InputError("merge", 0, "", "no input files");
  const CsvTable& first = shards.front();
  for (const CsvTable& shard : shards) {
    if (shard.header == first.header) continue;
    std::size_t i = 0;
    while (i < shard.header.size() && i < first.header.size() && shard.header[i] == first.header[i])
      ++i;
    const std::string column = i < shard.header.size() ? shard.header[i] : "";
    throw InputError(
        shard.source, 1, column,
        "header differs from " + first.source + "'s (column " + std::to_string(i + 1) + ")");
  }
  const std::size_t config_col = first.requireColumn("config");
  const std::size_t episode_col = first.requireColumn("episode");

  // (config, episode) -> where it came from; std::map sorts numerically.
  std::map<std::pair<int, int>, Located> rows;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (std::size_t r = 0; r < shards[s].rows.size(); ++r) {
      const RowRef ref{parseIndex(shards[s], r, config_col), parseIndex(shards[s], r, episode_col)};
      const auto [it, inserted] = rows.emplace(std::pair{ref.config, ref.episode}, Located{s, r});
      if (!inserted)
        throw InputError(
            shards[s].source, shards[s].lines[r], "",
            "duplicate row " + rowName(ref) + " (also at " + where(shards, it->second) + ")");
    }
  }

  if (expected) {
    std::set<std::pair<int, int>> want;
    for (const RowRef& ref : *expected) want.insert({ref.config, ref.episode});
    for (const auto& [key, at] : rows)
      if (!want.count(key))
        throw InputError(shards[at.shard].source, shards[at.shard].lines[at.row], "",
                         "row " + rowName({key.first, key.second}) +
                             " is not part of the run the manifests describe");
    for (const auto& key : want)
      if (!rows.count(key))
        throw InputError(
            first.source, 0, "",
            "row " + rowName({key.first, key.second}) + " is missing from every shard");
  } else {
    std::map<int, int> last_episode;
    for (const auto& [key, at] : rows) last_episode[key.first] = key.second;
    const int configs = rows.empty() ? 0 : rows.rbegin()->first.first + 1;
    for (int c = 0; c < configs; ++c) {
      if (!last_episode.count(c))
        throw InputError(first.source, 0, "",
                         "config " + std::to_string(c) + " is missing from every shard");
      for (int e = 0; e <= last_episode[c]; ++e)
        if (!rows.count({c, e}))
          throw InputError(first.source, 0, "",
                           "row " + rowName({c, e}) + " is missing from every shard");
    }
  }

  // Re-quoting with the writer's csvField reproduces the writer's bytes exactly.
  std::string text = csvLine(first.header) + "\n";
  for (const auto& [key, at] : rows) text += csvLine(shards[at.shard].rows[at.row]) + "\n";
  return text;
}

void mergeResultFiles(const std::vector<std::string>& inputs, const std::string& output,
                      const std::vector<std::string>& command_line) {
  if (inputs.empty()) throw InputError("merge", 0, "", "no input files");
  std::vector<CsvTable> shards;
  for (const std::string& path : inputs) shards.push_back(readCsvFile(path));

  bool all_manifests = true;
  for (const std::string& path : inputs)
    all_manifests = all_manifests && std::filesystem::is_regular_file(manifestPath(path));
  std::vector<ordered_json> manifests;
  std::optional<std::vector<RowRef>> expected;
  if (all_manifests) {
    for (const std::string& path : inputs) manifests.push_back(readManifest(path));
    expected = expectedRows(inputs, manifests);
  }

  const std::string text = mergeResultTables(shards, expected);
  writeFileAtomically(output, text);
  if (all_manifests) {
    ordered_json merged = manifests.front();
    merged["command_line"] = command_line;
    merged["shard"] = nullptr;
    merged.erase("batch_key");  // a shard's resume key; the merged file is no run to resume
    merged["merged_from"] = inputs;
    std::size_t rows = 0;
    for (const CsvTable& shard : shards) rows += shard.rows.size();
    merged["rows"] = rows;
    writeFileAtomically(manifestPath(output), merged.dump(2) + "\n");
  }
}

}  // namespace ab
