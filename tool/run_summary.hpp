// The short summary `aislebench run` prints when a batch is done: per configuration the
// episodes by status, blocks collected against blocks reachable (median and mean), collisions
// and drift, then the wall time, the simulation speed and where the CSV and manifest went, all
// named as the user gave them.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

struct RunFiles {
  std::string csv, manifest;
};

// What this invocation computed: after --resume, the rows it ran (not those from the journal),
// so the speed is that of the work timed.
struct RunSpeed {
  double wall_s = 0.0;
  std::size_t computed_rows = 0;
  double computed_sim_s = 0.0;
};

// `shown`: the scenario as the user named it (a name or the path typed), never a resolved path.
void printRunSummary(std::ostream& out, const std::string& shown, const ScenarioSet& set,
                     const std::vector<EpisodeRow>& rows, const RunSpeed& speed,
                     const RunFiles& files);

}  // namespace ab::cli
