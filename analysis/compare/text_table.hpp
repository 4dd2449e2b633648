// Plain-text tables for the terminal (columns padded to their widest cell, numbers and text
// alike left-aligned, two spaces between columns) and rows of Markdown tables.
#pragma once

#include <string>
#include <vector>

namespace ab {

// Each row is a list of cells; rows may have different lengths. Lines end in "\n" and carry no
// trailing spaces.
std::string alignedTable(const std::vector<std::vector<std::string>>& rows);

// One row of a Markdown table: "| a | b |\n".
std::string markdownRow(const std::vector<std::string>& cells);

// snprintf with a format and one double, as a string ("%.4g", "%+.1f%%", ...).
std::string formatNumber(const char* format, double value);

}  // namespace ab
