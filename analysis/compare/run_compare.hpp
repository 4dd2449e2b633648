// Comparing two runs: rows matched by configuration (the swept parameter values) and, within a
// configuration, by episode seed; every metric compared per configuration.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/compare/metric_compare.hpp"
#include "analysis/compare/rliable.hpp"
#include "analysis/compare/run_table.hpp"

namespace ab {

struct GroupComparison {
  std::vector<std::pair<std::string, std::string>> config;  // (parameter, value)
  std::size_t base_rows = 0, candidate_rows = 0, paired_rows = 0;
  // Rows that timed out or failed: their metrics are empty, so they are left out of every
  // metric's n and count only through status_ok.
  std::size_t base_timeout = 0, base_error = 0, candidate_timeout = 0, candidate_error = 0;
  std::vector<MetricComparison> metrics;
  std::string note;  // e.g. "only in the base run"
};

struct RunComparison {
  std::string base_path, candidate_path;
  CompareSettings settings;
  std::vector<GroupComparison> groups;
  std::vector<std::string> notes;  // forced incompatibilities, missing manifests
  // rliable's summaries of blocks collected over the seed pairs of every configuration, when
  // both runs have the column.
  std::optional<RliableSummary> rliable;
};

// The metric the rliable summaries are made for: the task's score.
inline constexpr const char* kRliableMetric = "blocks_collected";

// Per configuration of both runs, the values of `metric` paired by seed (pairs where either side
// did not measure it are dropped).
std::vector<PairedStratum> pairedStrata(const RunTable& base, const RunTable& candidate,
                                        const std::string& metric);

// "a=1, b=x", or "all rows" for a run without swept parameters.
std::string configLabel(const std::vector<std::pair<std::string, std::string>>& config);

// The values of `metric` in the given rows of a table, with their seeds.
std::vector<SeededValue> seededValues(const RunTable& table, const std::vector<std::size_t>& rows,
                                      int metric);

// Compares every configuration present in either run (base order first) on every metric of
// either run (base order first). Configurations are matched on the parameter columns both runs
// have. Call requireComparable first; this records the incompatibilities it finds as notes.
RunComparison compareRuns(const RunTable& base, const RunTable& candidate,
                          const CompareSettings& settings);

// True when any metric of any configuration is worse.
bool anyWorse(const RunComparison& comparison);

}  // namespace ab
