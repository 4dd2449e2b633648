// An RFC 4180 CSV reader for result files (merge, and later compare/check): a header and rows
// of strings. Malformed input is an InputError naming file, line and column.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ab {

struct CsvTable {
  std::string source;  // file name, for error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each has header.size() fields
  std::vector<int> lines;                      // 1-based line on which each row starts

  // Index of a column, or -1.
  int columnIndex(std::string_view name) const;
  // Index of a column; throws InputError(source, 1, name, "missing column") when absent.
  std::size_t requireColumn(std::string_view name) const;
};

// Parses CSV text. Accepts LF and CRLF line ends and quoted fields spanning lines; the last
// line may lack its line end. Throws InputError on: an empty input, an unterminated quote, a
// quote inside an unquoted field, text after a closing quote, a row with too few or too many
// fields (naming the first missing column, or saying how many fields came).
CsvTable parseCsv(std::string_view text, const std::string& source);

// Reads and parses a file; an unreadable file is an InputError.
CsvTable readCsvFile(const std::string& path);

}  // namespace ab
