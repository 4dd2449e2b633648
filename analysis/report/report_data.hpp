// The data behind the report page, as one JSON object: every run's rows (parameters, episode,
// seed, status, metric values) with the metrics' units and directions, the comparison of each
// later run against the first (the `compare` report's JSON, rliable summaries included) and
// where the replays the page animates are (embedded or a side file), keyed "run:config:episode".
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/compare/run_compare.hpp"
#include "analysis/compare/run_table.hpp"
#include "analysis/report/replay_files.hpp"

namespace ab {

struct ReportInput {
  std::vector<RunTable> runs;                   // the first is the reference of the comparisons
  std::vector<RunComparison> compared;          // runs[0] against runs[i], i >= 1
  std::map<std::string, StoredReplay> replays;  // key: replayKey()
  std::vector<std::string> notes;               // e.g. why replays are missing
};

std::string replayKey(std::size_t run, const std::string& config, const std::string& episode);

nlohmann::json reportData(const ReportInput& input);

}  // namespace ab
