// End-to-end test of the autonomous pick mission (scenarios/autonomous.yaml) through the built
// tool: one episode explores the store, maps the blocks with the camera, plans with OMPL and
// grasps by IK; its row must show blocks in the basket, exact-reference planner scores and a
// map that passes the 0.97 accuracy bar, and --ompl-log must hold one run per plan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "batch/results/csv_reader.hpp"

namespace {

namespace fs = std::filesystem;

TEST(E2eAutonomous, OneEpisodeCollectsBlocksWithScoredPlans) {
  const fs::path dir = fs::temp_directory_path() / ("ab_auto_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path csv = dir / "auto.csv", log = dir / "auto.log";
  const std::string cmd = std::string("'") + AB_TOOL + "' run '" + AB_SOURCE_DIR +
                          "/scenarios/autonomous.yaml' -n 1 -j 1 -o '" + csv.string() +
                          "' --ompl-log '" + log.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const ab::CsvTable t = ab::readCsvFile(csv.string());
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& row = t.rows[0];
  auto num = [&](const char* name) { return std::stod(row[t.requireColumn(name)]); };
  EXPECT_EQ(row[t.requireColumn("status")], "ok");
  // Seed-fixed, so these are exact for this build; the bounds leave room for behaviour changes
  // that keep the mission working. Over the shipped 50 seeds the mission collects 7.92 of the 8
  // reachable blocks on average, median 8 (this episode: 8); 7 is the lowest typical episode.
  EXPECT_GE(num("blocks_collected"), 7.0);
  EXPECT_EQ(num("blocks_total"), 10.0);
  // The two blocks 0.3 and 0.4 m deep: the forearm meets the board they stand on.
  EXPECT_EQ(num("blocks_reachable"), 8.0);
  EXPECT_GE(num("blocks_mapped"), 9.0);
  EXPECT_GE(num("map_coverage"), 0.95);
  EXPECT_GE(num("map_accuracy"), 0.97);
  const double plans = num("plans");
  EXPECT_GE(plans, 10.0);
  EXPECT_EQ(num("plan_failures"), 0.0);
  EXPECT_EQ(num("plans_below_optimal"), 0.0);
  EXPECT_GE(num("path_ratio"), 1.0 - 1e-6);
  // The mean over plans of path length / optimal length: over the shipped 50 seeds its median
  // is 1.37 and its maximum 2.02 (this episode 2.00; 18 of the 50 episodes are above 1.5).
  EXPECT_LT(num("path_ratio"), 2.5);
  EXPECT_GT(num("path_min_clearance_m"), 0.272);  // the footprint never overlaps an obstacle
  // The OMPL log: one run per plan under the planner's OMPL class.
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("RRTConnect"), std::string::npos);
  EXPECT_NE(s.find(std::to_string(static_cast<int>(plans)) + " runs\n"), std::string::npos)
      << s.substr(0, 800);
  fs::remove_all(dir);
}

}  // namespace
