// The summary `aislebench run` prints: the scenario and the files as the user named them, and
// after --resume a speed of the episodes this invocation ran, saying how many came from the
// journal (they took no time here).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"
#include "tool/run_summary.hpp"

namespace ab::cli {
namespace {

std::vector<EpisodeRow> rowsOf(const std::vector<double>& sim_times_s) {
  std::vector<EpisodeRow> rows;
  for (std::size_t i = 0; i < sim_times_s.size(); ++i) {
    EpisodeRow r;
    r.episode = static_cast<int>(i);
    r.metrics.assign(metricRegistry().size(), NAN);
    r.metrics[static_cast<std::size_t>(metricIndex("sim_time_s"))] = sim_times_s[i];
    rows.push_back(r);
  }
  return rows;
}

TEST(CliRunSummary, NamesTheScenarioAndFilesAsGiven) {
  const ScenarioSet set = loadScenarioText("episodes: 2\n", "/abs/path/to/scenarios/ci.yaml");
  std::ostringstream out;
  printRunSummary(out, "ci", set, rowsOf({100, 100}), {2.0, 2, 200.0}, {"out.csv", "out.csv.json"});
  EXPECT_EQ(out.str().rfind("Summary of ci (1 configuration):\n", 0), 0u) << out.str();
  EXPECT_EQ(out.str().find("/abs/path"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("wall time 2.0 s for 2 episodes (100 simulated s per wall s)\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("results: out.csv; manifest: out.csv.json\n"), std::string::npos);
}

TEST(CliRunSummary, AfterResumeTheSpeedIsThatOfTheEpisodesRunNow) {
  const ScenarioSet set = loadScenarioText("episodes: 4\n", "<test>");
  std::ostringstream out;
  // 4 rows of 100 s each, 3 from the journal: 100 simulated s in 2 wall s, not 400.
  printRunSummary(out, "x.yaml", set, rowsOf({100, 100, 100, 100}), {2.0, 1, 100.0},
                  {"o.csv", "o.csv.json"});
  EXPECT_NE(out.str().find("wall time 2.0 s for 1 episodes run now (50 simulated s per wall s); "
                           "3 came from the journal\n"),
            std::string::npos)
      << out.str();
}

}  // namespace
}  // namespace ab::cli
