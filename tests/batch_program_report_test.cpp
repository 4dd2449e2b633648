// The reporting interface (robot/api/robot_report.hpp) from a user's side: a program that is
// not the built-in stack reports a map, block beliefs and a plan and is scored on them
// (map_accuracy, the block-map columns, the plan columns); a program that reports nothing
// leaves those columns empty; a program that gives up (failure()) is an error row that keeps
// its scores.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "batch/runner/batch_runner.hpp"
#include "robot/mapping/true_map.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// Stands still and reports, as program.params say: its map (1 = the store plan it was given
// rastered at 0.1 m, 2 = every cell free), block beliefs (the blocks in `blocks`, and one
// more in a wall) and one straight plan; give_up_at_s > 0: fails after that time.
class Reporter final : public RobotProgram {
 public:
  Reporter(const ProgramContext& c, std::vector<BlockBelief> blocks)
      : k_(c.knowledge), p_(c.params), blocks_(std::move(blocks)) {}
  void begin(SensorPort&, const RunStart&) override {}
  void step(SensorPort& sensors, CommandSink&) override { t_s_ = sensors.time_s(); }
  bool finished() const override { return t_s_ >= 2.0; }
  std::string failure() const override {
    const double at = p_.get("give_up_at_s");
    return at > 0.0 && t_s_ >= at ? "no way on" : "";
  }
  void report(StepReport& out) const override { out.world_pose = k_.start; }
  void reportBeliefs(BeliefReport& out) const override {
    if (p_.get("report") == 0.0) return;
    const GridGeometry g = floorGeometry(k_.store, 0.1);
    CellMap map{g, std::vector<Cell>(g.cells(), Cell::Free)};
    if (p_.get("map") == 1.0) {
      const BinaryGrid plan = rasterizeWorld(k_.store, g);
      for (std::size_t i = 0; i < map.cells.size(); ++i)
        if (plan.occupied[i]) map.cells[i] = Cell::Occupied;
    }
    out.map = std::move(map);
    out.blocks = blocks_;
    out.blocks->push_back(
        {{k_.store.walls.at(0).center_m[0], k_.store.walls.at(0).center_m[1], 0.5}});
    PlanReport plan;
    plan.start_m = {k_.start.x_m, k_.start.y_m};
    plan.goal_m = plan.start_m + Eigen::Vector2d(0.5, 0.0);
    plan.solved = true;
    plan.raw_path_m = plan.smoothed_path_m = {plan.start_m, plan.goal_m};
    plan.iterations = 7;
    out.plans = std::vector<PlanReport>{plan};
  }

 private:
  const RobotKnowledge& k_;
  const ComponentParams& p_;
  std::vector<BlockBelief> blocks_;
  double t_s_ = 0.0;
};

class ProgramReportTest : public ::testing::Test {
 protected:
  EpisodeRow run(const std::string& params) {
    Components components = componentsWithBuiltins();
    std::vector<BlockBelief> truth;  // the first two true blocks, as if the program found them
    components.programs.add(
        {"reporter",
         "reports a map, blocks and a plan (test)",
         {{"report", "", 1.0, 0.0, 1.0, "report beliefs"},
          {"map", "", 1.0, 1.0, 2.0, "1 = the store plan, 2 = all free"},
          {"give_up_at_s", "s", 0.0, 0.0, 10.0, "fail after this time, 0 = never"}},
         [&truth](const ProgramContext& c) { return std::make_unique<Reporter>(c, truth); }});
    LoadOptions options;
    options.components = &components;
    const ScenarioSet set = loadScenarioText("base: " AB_SOURCE_DIR
                                             "/scenarios/reference-waypoints.yaml\n"
                                             "program: {name: reporter, params: {" +
                                                 params + "}}\n",
                                             "t.yaml", options);
    const Scenario& s = set.configs.at(0);
    world_ = s.world;
    for (int i = 0; i < 2; ++i) {
      const Vec3& c = world_.blocks.at(i).center_m;
      truth.push_back({{c[0], c[1], c[2]}});
    }
    return runEpisode(s, 0, 0, false).row;
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }
  World world_;
};

TEST_F(ProgramReportTest, AUsersMapAndBlocksAreScored) {
  const EpisodeRow row = run("map: 1");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  // The store plan rastered as the episode rasters the truth: every observed cell agrees.
  EXPECT_DOUBLE_EQ(metric(row, "map_accuracy"), 1.0);
  EXPECT_DOUBLE_EQ(metric(row, "map_missed_obstacle_rate"), 0.0);
  EXPECT_EQ(metric(row, "blocks_mapped"), 2.0);
  EXPECT_EQ(metric(row, "block_map_false_entries"), 1.0);
  EXPECT_NEAR(metric(row, "block_loc_err_mean_m"), 0.0, 1e-12);
  EXPECT_EQ(metric(row, "detections_tp"), 0.0);  // blocks reported, no frame examined
  // Its plan is graded against the exact shortest path on the store plan.
  EXPECT_EQ(metric(row, "plans"), 1.0);
  EXPECT_EQ(metric(row, "plan_failures"), 0.0);
  EXPECT_DOUBLE_EQ(metric(row, "path_length_m"), 0.5);
  EXPECT_GT(metric(row, "path_optimal_m"), 0.0);
  EXPECT_EQ(metric(row, "planner_iterations"), 7.0);
  // No odometry reported: the odometry columns stay empty, the pose belief is scored.
  EXPECT_TRUE(std::isnan(metric(row, "drift_final_m")));
  EXPECT_TRUE(std::isfinite(metric(row, "loc_ate_rmse_m")));
}

TEST_F(ProgramReportTest, AWrongMapScoresWhatItGetsWrong) {
  const EpisodeRow row = run("map: 2");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  const BinaryGrid truth = rasterizeWorld(world_, floorGeometry(world_, 0.1));
  double occupied = 0.0;
  for (std::uint8_t o : truth.occupied) occupied += o;
  const double cells = static_cast<double>(truth.occupied.size());
  ASSERT_GT(occupied, 0.0);
  EXPECT_DOUBLE_EQ(metric(row, "map_accuracy"), 1.0 - occupied / cells);
  EXPECT_DOUBLE_EQ(metric(row, "map_missed_obstacle_rate"), 1.0);
}

TEST_F(ProgramReportTest, WhatIsNotReportedIsNotScored) {
  const EpisodeRow row = run("report: 0");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  for (const char* column : {"map_accuracy", "blocks_mapped", "detections_tp", "plans"})
    EXPECT_TRUE(std::isnan(metric(row, column))) << column;
  EXPECT_EQ(metric(row, "blocks_total"), static_cast<double>(world_.blocks.size()));
}

TEST_F(ProgramReportTest, AProgramThatGivesUpIsAnErrorRowWithItsScores) {
  const EpisodeRow row = run("give_up_at_s: 1");
  EXPECT_EQ(row.status, EpisodeStatus::Error);
  EXPECT_EQ(row.message, "robot program 'reporter': no way on");
  EXPECT_NEAR(metric(row, "sim_time_s"), 1.0, 0.05);
  EXPECT_DOUBLE_EQ(metric(row, "map_accuracy"), 1.0);
}

}  // namespace
}  // namespace ab
