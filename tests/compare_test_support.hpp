// Synthetic result CSVs for the compare tests: a builder for the result file layout
// (config, params..., episode, seed, status, metrics..., message) with known values.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analysis/compare/run_table.hpp"
#include "batch/results/csv_reader.hpp"

namespace ab::testing_support {

// "prefix" + i, appended in place (GCC 12 warns falsely on "literal" + std::string temporaries).
inline std::string seedName(const std::string& prefix, int i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

class CsvBuilder {
 public:
  CsvBuilder(std::vector<std::string> params, std::vector<std::string> metrics)
      : params_(std::move(params)), metrics_(std::move(metrics)) {}

  // NaN values become empty cells.
  CsvBuilder& row(const std::vector<std::string>& param_values, const std::string& seed,
                  const std::vector<double>& values, const std::string& status = "ok") {
    std::string line = "0,";
    for (const std::string& p : param_values) line += p + ",";
    line += std::to_string(rows_) + "," + seed + "," + status;
    for (double v : values) {
      line += ",";
      if (!std::isnan(v)) line += std::to_string(v);
    }
    line += std::string(",") + (status == "ok" ? "" : "stopped") + "\n";
    text_ += line;
    ++rows_;
    return *this;
  }

  std::string text() const {
    std::string header = "config";
    for (const std::string& p : params_) header += "," + p;
    header += ",episode,seed,status";
    for (const std::string& m : metrics_) header += "," + m;
    return header + ",message\n" + text_;
  }

  RunTable table(const std::string& name,
                 std::optional<std::string> digest = std::string("00ce99ff626b2d37")) const {
    return runFromCsv(parseCsv(text(), name), std::move(digest));
  }

 private:
  std::vector<std::string> params_, metrics_;
  std::string text_;
  int rows_ = 0;
};

}  // namespace ab::testing_support
