// `aislebench plot`: per-metric pictures of one or more runs, as PNG files in a folder.
#pragma once

#include <string>
#include <vector>

#include "core/compare/run_table.hpp"
#include "core/compare/strip_plot.hpp"

namespace ab {

// The distribution plot of one metric: a category per (run, configuration).
StripPlot distributionPlot(const std::vector<RunTable>& runs, const std::string& metric);

// The paired-difference plot of one metric: per configuration and per run after the first, the
// per-seed differences (run - first run) over the seeds both have.
StripPlot differencePlot(const std::vector<RunTable>& runs, const std::string& metric);

// Writes DIR/<metric>.png for every metric of the first run that is not 0/1 and has values, and
// with two or more runs DIR/<metric>_diff.png. Creates DIR. Returns the files written, in order.
// A file that cannot be written is an InputError.
std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs, const std::string& dir);

}  // namespace ab
