// Where a report's replays go: the first few may be embedded in the page; every other one is a
// side file DIR/replays/R-C-E.js that the page loads when its episode is opened, so the page's
// size does not grow with the number of replays, and each is written as soon as it is simulated
// so the report holds one replay in memory at a time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace ab {

struct StoredReplay {
  std::string file;       // relative to the page ("replays/0-1-7.js"); "" when embedded
  std::string embedded;   // the replay's JSON, safe inside a <script> element; "" in a side file
  std::size_t bytes = 0;  // of the JSON
};

// The side file of episode `episode` of configuration `config` of run `run`, relative to the page.
std::string replayFileName(std::size_t run, int config, int episode);

// Removes the side files a previous report left in `dir`/replays (names replayFileName gives),
// so the folder holds only the replays of the page written now.
void clearReplayFiles(const std::filesystem::path& dir);

// The script a side file holds: a call that hands the replay to the page,
// `aislebenchReplay("KEY", {...});`. A <script src> loads from a file:// page, where fetch()
// of a sibling file is refused.
std::string replayScript(const std::string& key, const std::string& json);

// Keeps `replay` in memory when `embed`, else writes its side file under `dir` (throws
// InputError naming the file when it cannot).
StoredReplay storeReplay(const std::filesystem::path& dir, const std::string& key,
                         const std::string& file, const nlohmann::json& replay, bool embed);

}  // namespace ab
