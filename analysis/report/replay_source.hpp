// Where a report's replays come from: the scenario a run was made from, rebuilt from the run's
// manifest (its scenario file, --set overrides, seed and episode count), and which episodes to
// re-simulate (by default the worst by blocks collected and every error or timeout).
#pragma once

#include <string>
#include <vector>

#include "analysis/compare/run_table.hpp"
#include "batch/plugins/plugin_registry.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// Loads the scenario of the run at `csv_path` from its manifest. Throws InputError naming the
// manifest when it is missing or unreadable, and when the scenario loaded now has another digest
// than the one the run recorded (the file changed since: the replay would not be that episode).
// The plugins the run loaded are loaded into `registry` (which must outlive the set), each
// checked against the sha256 the run recorded.
ScenarioSet scenarioOfRun(const std::string& csv_path, PluginRegistry& registry);

// The `worst` rows with the fewest blocks collected among those that ended ok (ties in file
// order), then every row whose status is not ok, in file order; at most `limit` rows in all, so
// a batch of many timeouts does not cost a re-simulation each. Past the limit the cut-short rows
// kept are the errors before the timeouts, each kind spread over the configurations (every
// configuration's first, then every one's second, ...): the worst rows come first.
std::vector<std::size_t> defaultReplayRows(const RunTable& run, std::size_t worst = 5,
                                           std::size_t limit = static_cast<std::size_t>(-1));

// Rows named by "K" (episode K of every configuration) or "C:K" (configuration C, episode K).
// Throws InputError naming --replay for a malformed item or one that matches no row.
std::vector<std::size_t> selectReplayRows(const RunTable& run,
                                          const std::vector<std::string>& items);

}  // namespace ab
