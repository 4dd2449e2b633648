// run --check-determinism: the batch's rows from a second pass (other workers, reverse order)
// against the first, cell by cell as the CSV prints them, so a component that reads a clock,
// device entropy or shared state is named by the first episode and column it changed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

struct RowDifference {
  int config = 0;
  int episode = 0;
  std::string column;
  std::string first;   // the cell in the first pass
  std::string second;  // and in the second
};

// The first cell (in CSV order) where the two passes' rows differ, or nullopt when every byte
// is the same. Both are in (config, episode) order, as runBatch returns them.
std::optional<RowDifference> firstDifference(const ScenarioSet& set,
                                             const std::vector<EpisodeRow>& first,
                                             const std::vector<EpisodeRow>& second);

}  // namespace ab
