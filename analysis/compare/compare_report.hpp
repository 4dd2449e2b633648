// The compare command's output formats: an aligned text table for a terminal, Markdown for a
// pull request, CSV (one line per configuration and metric) and JSON.
//
// Rows whose status is not ok (timeout, error) count only through the derived status_ok rate,
// compared like any 0/1 metric (McNemar when paired): their other cells are left out, because an
// episode cut short did not measure the task. A candidate that fails more episodes thus shows as
// worse on status_ok even when its surviving episodes look better.
#pragma once

#include <string>

#include "analysis/compare/run_compare.hpp"

namespace ab {

enum class ReportFormat { Text, Markdown, Csv, Json };

// "text", "md", "csv", "json"; anything else is an InputError naming --format.
ReportFormat parseReportFormat(const std::string& name);

std::string compareReport(const RunComparison& comparison, ReportFormat format);

}  // namespace ab
