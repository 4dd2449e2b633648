// A result CSV read for comparison: its swept-parameter columns, its metric columns (plus the
// derived status_ok), one record per row, and the scenario digest from its manifest.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/results/csv_reader.hpp"

namespace ab {

// The derived 0/1 metric "the episode ended by itself": 1 for status ok, 0 for timeout/error.
inline constexpr const char* kStatusOkMetric = "status_ok";

struct RunRow {
  std::vector<std::string> params;  // aligned with RunTable::parameters
  std::string config;               // the config and episode columns, as written
  std::string episode;
  std::string seed;  // the seed column, as written
  std::string status;
  std::string message;  // the message column ("" without one)
  // Aligned with RunTable::metrics; NaN = empty cell. A row whose status is not ok has NaN in
  // every metric but status_ok: an episode the watchdog or an error cut short did not measure
  // the task, so it counts only through status_ok (see compare_report for the reasoning).
  std::vector<double> values;
  int line = 0;
};

struct RunTable {
  std::string path;
  std::optional<std::string> digest;    // scenario digest from PATH.json, when present
  // The plugins the run loaded (PATH.json's "plugins"): file name and sha256 of each.
  std::vector<std::pair<std::string, std::string>> plugins;
  std::vector<std::string> parameters;  // columns between config and episode
  std::vector<std::string> metrics;     // status_ok, then the columns between status and message
  std::vector<RunRow> rows;

  int metricColumn(const std::string& name) const;  // index in metrics, or -1
};

// Builds the table from parsed CSV text. Throws InputError naming file, line and column for a
// missing config/episode/seed/status column or a metric cell that is not a number.
RunTable runFromCsv(const CsvTable& csv, std::optional<std::string> digest);

// Reads PATH and, when it exists, its manifest PATH.json (a manifest that is not valid JSON or
// lacks scenario.digest is an InputError).
RunTable loadRun(const std::string& path);

// Rows grouped by their values of `columns` (a subset of the table's parameters), in order of
// first appearance: the configuration key and the row indices.
struct RowGroup {
  std::vector<std::string> key;
  std::vector<std::size_t> rows;
};
std::vector<RowGroup> groupRows(const RunTable& table, const std::vector<std::string>& columns);

// Why two runs cannot be compared (different scenario digests, parameter columns or metric
// columns), one sentence each; empty when they can.
std::vector<std::string> incompatibilities(const RunTable& base, const RunTable& candidate);

// Throws InputError listing the incompatibilities unless there are none or `force` is set.
void requireComparable(const RunTable& base, const RunTable& candidate, bool force);

}  // namespace ab
