// The short summary `aislebench run` prints when a batch is done: per configuration the
// episodes by status, blocks collected against blocks reachable (median and mean), collisions
// and drift, then the wall time, the simulation speed and where the CSV and manifest went.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/batch/episode_row.hpp"
#include "core/scenario/scenario.hpp"

namespace ab::cli {

struct RunFiles {
  std::string csv, manifest;
};

void printRunSummary(std::ostream& out, const ScenarioSet& set, const std::vector<EpisodeRow>& rows,
                     double wall_s, const RunFiles& files);

}  // namespace ab::cli
