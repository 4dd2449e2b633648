// One run summarised per configuration (`aislebench summarize`): for each group of rows with
// the same swept-parameter values, the row counts by status and each metric's mean (and, for
// path_ratio, median) over the rows that measured it, as Markdown or CSV.
#pragma once

#include <string>
#include <vector>

#include "analysis/compare/run_table.hpp"

namespace ab {

// The metrics summarize prints when not told which: those the run measured in at least one row,
// by area (mission with blocks_collected first, drift, tracking, map, vision, planning).
std::vector<std::string> defaultSummaryMetrics(const RunTable& table);

struct MetricSummary {
  double mean = 0.0;    // over the group's measured (non-NaN) values; NaN when none
  double median = 0.0;  // likewise; the mean of the two middle values for an even count
  std::size_t measured = 0;
};

struct ConfigSummary {
  std::vector<std::string> key;  // aligned with RunSummary::parameters
  std::size_t ok = 0, timeout = 0, error = 0;
  std::vector<MetricSummary> metrics;  // aligned with RunSummary::metrics
};

struct RunSummary {
  std::vector<std::string> parameters;  // the run's swept-parameter columns
  std::vector<std::string> metrics;
  std::vector<ConfigSummary> configs;  // in order of first appearance in the run
};

// Throws InputError (the run's file, "--metrics") for a metric the run has no column for.
RunSummary summarizeRun(const RunTable& table, const std::vector<std::string>& metrics);

// The table: parameter columns, ok, timeout, error, then "<metric> mean" per metric and
// "<metric> median" after path_ratio's mean. Empty cells in CSV (NaN, as in result CSVs), "-"
// in Markdown. How many rows each mean used: "(n=K)" after a Markdown mean over fewer than all
// the configuration's rows (with a note under the table), a "<metric> n" column in CSV.
std::string summaryMarkdown(const RunSummary& summary);
std::string summaryCsv(const RunSummary& summary);

}  // namespace ab
