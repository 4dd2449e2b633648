// The plan_queries mission through the episode API: every query planned and scored against the
// exact optimum, the other columns left unmeasured, and the same CSV bytes for 1 and 2 workers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "batch/results/result_csv.hpp"
#include "batch/runner/batch_runner.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

ScenarioSet queriesSet(const std::string& extra) {
  return loadScenarioText("base: " AB_SOURCE_DIR
                          "/scenarios/grocery.yaml\n"
                          "mission: {strategy: plan_queries, queries: {count: 4}}\n"
                          "planner: {name: rrtconnect, smoother: shortcut}\n" +
                              extra,
                          "t.yaml");
}

double metric(const EpisodeRow& row, const char* name) {
  return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
}

TEST(BatchPlanQueries, EpisodePlansEveryQueryAgainstTheOptimum) {
  const ScenarioSet set = queriesSet("");
  const EpisodeOutput out = runEpisode(set.configs.at(0), 0, 0, true);
  const EpisodeRow& row = out.row;
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  EXPECT_EQ(metric(row, "plans"), 4.0);
  EXPECT_EQ(metric(row, "plan_failures"), 0.0);
  EXPECT_GE(metric(row, "path_ratio"), 1.0 - 1e-6);
  EXPECT_EQ(metric(row, "plans_below_optimal"), 0.0);
  EXPECT_GT(metric(row, "planner_iterations"), 0.0);
  // Each goal is at least 3 m from its start, so the optimum totals at least 12 m.
  EXPECT_GE(metric(row, "path_optimal_m"), 12.0);
  // Not driven, not picked, not mapped: empty cells, as for any column an episode does not measure.
  for (const char* unmeasured : {"sim_time_s", "distance_m", "drift_final_m", "blocks_collected",
                                 "blocks_total", "map_accuracy", "detections_tp"})
    EXPECT_TRUE(std::isnan(metric(row, unmeasured))) << unmeasured;
  // The trace keeps each plan (render --what plans, --ompl-log); query k starts at goal k - 1.
  ASSERT_EQ(out.trace.plans.size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) {
    const PlanResult& before = out.trace.plans[k - 1].plan;
    const PlanResult& now = out.trace.plans[k].plan;
    EXPECT_EQ(now.smoothed_path_m.front(), before.smoothed_path_m.back());
    EXPECT_EQ(out.trace.plans[k].ompl.at("solved BOOLEAN"), "1");
  }
}

TEST(BatchPlanQueries, CsvIsTheSameForOneAndTwoWorkers) {
  const ScenarioSet set = queriesSet("episodes: 3\nmatrix: {planner.smoother: [none, bspline]}\n");
  BatchOptions serial, parallel;
  serial.jobs = 1;
  parallel.jobs = 2;
  const std::string a = resultCsv(set, runBatch(set, runEpisode, serial).rows);
  const std::string b = resultCsv(set, runBatch(set, runEpisode, parallel).rows);
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 7);  // header + 2 configs x 3 episodes
  EXPECT_EQ(a.find(",error,"), std::string::npos) << a;
}

}  // namespace
}  // namespace ab
