// Cell-by-cell comparison of two passes of a batch; see determinism_check.hpp.
#include "batch/runner/determinism_check.hpp"

#include <sstream>

#include "batch/results/csv_reader.hpp"
#include "batch/results/result_csv.hpp"

namespace ab {

std::optional<RowDifference> firstDifference(const ScenarioSet& set,
                                             const std::vector<EpisodeRow>& first,
                                             const std::vector<EpisodeRow>& second) {
  const CsvTable a = parseCsv(resultCsv(set, first), "first pass");
  const CsvTable b = parseCsv(resultCsv(set, second), "second pass");
  const std::size_t config = a.requireColumn("config"), episode = a.requireColumn("episode");
  for (std::size_t r = 0; r < a.rows.size() || r < b.rows.size(); ++r) {
    if (r >= a.rows.size() || r >= b.rows.size())
      return RowDifference{0, static_cast<int>(r), "(row count)", std::to_string(a.rows.size()),
                           std::to_string(b.rows.size())};
    for (std::size_t c = 0; c < a.header.size(); ++c) {
      if (a.rows[r][c] == b.rows[r][c]) continue;
      return RowDifference{std::stoi(a.rows[r][config]), std::stoi(a.rows[r][episode]), a.header[c],
                           a.rows[r][c], b.rows[r][c]};
    }
  }
  return std::nullopt;
}

}  // namespace ab
