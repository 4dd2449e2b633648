// Fuzz target: the RFC 4180 reader behind compare, check and merge (parseCsv). Every parsed
// table must be rectangular: each row as wide as the header, with a line number.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "batch/results/csv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const ab::CsvTable t =
        ab::parseCsv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    if (t.rows.size() != t.lines.size()) std::abort();
    for (const auto& row : t.rows)
      if (row.size() != t.header.size()) std::abort();
  } catch (const std::exception&) {
  }
  return 0;
}
