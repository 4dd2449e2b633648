// The registry of result columns: every metric the tool writes, with unit, definition, which
// direction is better and how it is printed. The CSV, `list metrics`, compare and check read it.
#pragma once

#include <span>
#include <string_view>

namespace ab {

enum class Better { Higher, Lower, Neither };

struct MetricInfo {
  std::string_view name;        // CSV column, lower snake case with unit suffix
  std::string_view unit;
  Better better;
  int decimals;                 // fixed-point digits in the CSV
  std::string_view definition;
};

// In CSV column order.
std::span<const MetricInfo> metricRegistry();

// Index of `name` in metricRegistry(), or -1.
int metricIndex(std::string_view name);

}  // namespace ab
